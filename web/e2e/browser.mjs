// Opens the playground in Debian's chromium (software WebGL2 through SwiftShader) and drives
// it as a person would; crates/sdfc-web/tests/browser.rs runs this and checks what it saw.
//
//   node web/e2e/browser.mjs PLAN.json OUT_DIR
//
// PLAN: {url, chromium, width, height, tasks: ["task1", ...], renderers: ["webgl2", ...],
//        base, fixed, typed: {line, text}}.
// OUT_DIR receives one PNG per captured canvas and results.json with what the page showed.
import { chromium } from "playwright-core";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const [planPath, out] = process.argv.slice(2);
const plan = JSON.parse(readFileSync(planPath, "utf8"));
const TIMEOUT = 120_000;

// A fresh profile every run, so no cache or earlier state changes what is seen.
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), "sdfc-chromium-")), {
  executablePath: plan.chromium,
  headless: true,
  timeout: TIMEOUT,
  viewport: { width: 1200, height: 800 },
  deviceScaleFactor: 1,
  args: [
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--no-sandbox",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
  ],
});
const results = { console: [], tasks: {}, renderers: {}, edit: {}, share: {} };

const b64url = (text) => Buffer.from(text, "utf8").toString("base64url");
const size = `width=${plan.width}&height=${plan.height}`;

async function open(query) {
  const page = await context.newPage();
  page.on("console", (m) => {
    if (m.type() === "error" || m.type() === "warning") results.console.push(`${query}: ${m.text()}`);
  });
  page.on("pageerror", (e) => results.console.push(`${query}: ${e.message}`));
  await page.goto(`${plan.url}/${query}`, { timeout: TIMEOUT });
  await page.waitForFunction(() => document.documentElement.dataset.ready === "1" || document.documentElement.dataset.state === "fatal", null, { timeout: TIMEOUT });
  const fatal = await page.locator("#fatal").textContent();
  if (fatal) throw new Error(`${query}: ${fatal}`);
  return page;
}

async function capture(page, name) {
  const url = await page.evaluate(() => window.sdfcPlayground.capture());
  writeFileSync(join(out, `${name}.png`), Buffer.from(url.split(",")[1], "base64"));
  results.renderers[name] = await page.evaluate(() => document.documentElement.dataset.renderer);
}

const stats = (page) => page.evaluate(() => ({ ...window.sdfcPlayground.state.stats }));
const programs = (page) => page.evaluate(() => Number(document.documentElement.dataset.programs ?? 0));

try {
  // (a) every task embedded at the plan's size, through each renderer.
  for (const renderer of plan.renderers) {
    for (const task of plan.tasks) {
      const page = await open(`?example=${task}&embed=1&${size}&renderer=${renderer}`);
      await capture(page, `${task}-${renderer}`);
      results.tasks[`${task}-${renderer}`] = await stats(page);
      await page.close();
    }
  }

  // (b) a typed syntax error is listed at its LINE:COLUMN and the picture stays; (c) a fix
  // redraws it.
  const page = await open(`?${size}&paused=1&renderer=webgl2#ron=${b64url(plan.base)}`);
  await capture(page, "before");
  await page.locator(".cm-content").click();
  await page.keyboard.press("Control+Home");
  for (let i = 1; i < plan.typed.line; i++) await page.keyboard.press("ArrowDown");
  await page.keyboard.press("End");
  await page.keyboard.type(plan.typed.text);
  await page.waitForFunction(() => document.documentElement.dataset.state === "error", null, { timeout: TIMEOUT });
  results.edit.broken_text = await page.evaluate(() => window.sdfcPlayground.text());
  results.edit.errors = await page.locator("#errors li").allTextContents();
  results.edit.marks = await page.locator(".cm-lintRange-error").count();
  await capture(page, "during");
  const before = await programs(page);
  await page.keyboard.press("Control+A");
  await page.keyboard.insertText(plan.fixed);
  await page.waitForFunction((n) => Number(document.documentElement.dataset.programs) > n && document.documentElement.dataset.state === "ok", before, { timeout: TIMEOUT });
  // One more animation frame, so the capture is of the running loop and not only the sync draw.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  results.edit.fixed_text = await page.evaluate(() => window.sdfcPlayground.text());
  results.edit.errors_after_fix = await page.locator("#errors li").count();
  results.edit.stats = await stats(page);
  await capture(page, "fixed");

  // (d) the page's Share link, and a hand-made #ron= link, reproduce the scene.
  await page.locator("#share").click();
  await page.waitForFunction(() => location.hash.startsWith("#z="), null, { timeout: TIMEOUT });
  const hash = await page.evaluate(() => location.hash);
  results.share.link_hash_length = hash.length;
  await page.close();
  const full = await open(hash);
  results.share.text = await full.evaluate(() => window.sdfcPlayground.text());
  await full.close();
  const shared = await open(`?embed=1&${size}${hash}`);
  await capture(shared, "shared");
  await shared.close();
  const plain = await open(`?embed=1&${size}#ron=${b64url(plan.fixed)}`);
  await capture(plain, "ron");
  await plain.close();
} finally {
  writeFileSync(join(out, "results.json"), JSON.stringify(results, null, 2));
  await context.close();
}
