// The playground's browser figures for docs/performance.md ("Browser"), under the same
// chromium and SwiftShader as the browser test:
//
//   sh web/build.sh && (cd web/dist && python3 -m http.server 8000 --bind 127.0.0.1) &
//   node web/e2e/figures.mjs http://127.0.0.1:8000 [RUNS]
//
// For each task: the compile time (text to GLSL ES in WebAssembly) and WebGL2's link time,
// median of RUNS page loads (the first compile of a page runs on V8's baseline wasm code);
// then RUNS edits (a space typed at the end of the text): the compile time again, now warm,
// and the edit -> new frame latency, debounce included; frames per second at 640x480 with
// time running.
import { chromium } from "playwright-core";
import { mkdtempSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const [url, runsArg] = process.argv.slice(2);
const RUNS = Number(runsArg ?? 5);
const TASKS = ["task1", "task2", "task3", "task4", "task5", "task6"];
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), "sdfc-figures-")), {
  executablePath: "/usr/bin/chromium",
  headless: true,
  viewport: { width: 1400, height: 900 },
  deviceScaleFactor: 1,
  args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run"],
});

async function open(query) {
  const page = await context.newPage();
  await page.goto(`${url}/${query}`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "1");
  return page;
}
const stats = (page) => page.evaluate(() => ({ ...window.sdfcPlayground.state.stats }));

console.log("| scene | first compile ms | WebGL2 link ms | compile on edit ms | edit → frame ms | fps at 640×480 |");
console.log("| --- | ---: | ---: | ---: | ---: | ---: |");
for (const task of TASKS) {
  const compile = [];
  const link = [];
  for (let i = 0; i < RUNS; i++) {
    const page = await open(`?example=${task}&width=640&height=480&paused=1`);
    const s = await stats(page);
    compile.push(s.compileMs);
    link.push(s.linkMs);
    await page.close();
  }
  const page = await open(`?example=${task}&width=640&height=480&paused=1`);
  const latency = [];
  const warm = [];
  await page.locator(".cm-content").click();
  for (let i = 0; i < RUNS; i++) {
    const before = await page.evaluate(() => Number(document.documentElement.dataset.programs));
    await page.keyboard.press("Control+End");
    await page.keyboard.type(" ");
    await page.waitForFunction((n) => Number(document.documentElement.dataset.programs) > n, before);
    const s = await stats(page);
    latency.push(s.editToFrameMs);
    warm.push(s.compileMs);
  }
  await page.close();
  const running = await open(`?example=${task}&width=640&height=480`);
  await running.waitForTimeout(6000);
  const fps = (await stats(running)).fps;
  await running.close();
  const f = (x) => x.toFixed(1);
  console.log(`| ${task} | ${f(median(compile))} | ${f(median(link))} | ${f(median(warm))} | ${f(median(latency))} | ${fps.toFixed(1)} |`);
}
await context.close();
