import { chromium } from "playwright-core";
const b = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--use-angle=swiftshader","--enable-unsafe-swiftshader","--no-sandbox"] });
const p = await b.newPage({ viewport: { width: 1280, height: 800 } });
p.on("console", (m) => console.log("console:", m.text()));
await p.goto(process.argv[2]);
await p.waitForTimeout(4000);
if (process.argv[4]) { await p.locator(".cm-content").click(); await p.keyboard.press("Control+End"); await p.keyboard.type(process.argv[4]); await p.waitForTimeout(1500); }
await p.screenshot({ path: process.argv[3] });
await b.close();
