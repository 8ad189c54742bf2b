// The page in a real browser (tests/web/browser_test.sh): the site served from this process
// on a free localhost port, Debian's Chromium, headless, WebGL 2 on its software renderer,
// driven by puppeteer-core.
//   node browser_test.mjs SITE_DIR SHADELAB_CLI LESSONS_DIR SCREENSHOT_DIR [--measure]
// Opens lesson 10 at a question step by its address, checks that the page shows what
// `shadelab lesson show` prints for that step (title, narration, question, choices), answers
// two questions as a student would (a click on a choice, keys typing a number, a tap on a
// button, PageDown), reloads and finds the progress kept, checks the address follows the
// step, opens a scene at a named step and the explorer, takes screenshots, and fails on any
// console error. --measure adds the time to the first frame and the frame times of ?bench=N.
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import path from "node:path";
import puppeteer from "puppeteer-core";

const [site, cli, lessons, shots] = process.argv.slice(2, 6);

// The static site, as any static host serves it.
const types = { ".html": "text/html; charset=utf-8", ".js": "text/javascript", ".wasm": "application/wasm",
                ".data": "application/octet-stream", ".md": "text/markdown; charset=utf-8" };
const server = http.createServer((req, res) => {
  const file = path.join(site, decodeURIComponent(new URL(req.url, "http://x").pathname).replace(/\/$/, "/index.html"));
  if (!file.startsWith(site) || !fs.existsSync(file) || fs.statSync(file).isDirectory()) {
    res.writeHead(404); res.end(); return;
  }
  res.writeHead(200, { "Content-Type": types[path.extname(file)] || "application/octet-stream" });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const base = `http://127.0.0.1:${server.address().port}`;
const measure = process.argv.includes("--measure");
const lesson10 = path.join(lessons, "10_gouraud_triangle.json");
let passed = 0, failed = 0;
function check(ok, what) {
  if (ok) { passed++; console.log("ok   " + what); }
  else { failed++; console.log("FAIL " + what); }
}
const squash = (s) => s.replace(/\s+/g, "");

// What `shadelab lesson show` prints for a step: its title, narration, question, and its
// choices as [id, label] ("1) v0  on screen at (9.6, 28.8)"; the panel shows the label).
function lesson_show(step, lang) {
  const out = execFileSync(cli, ["lesson", "show", lesson10, "--step", String(step), "--lang", lang],
                           { encoding: "utf8" });
  const lines = out.split("\n");
  const title = lines[0].replace(/^[^:]*:\s*/, "").replace(/\s+\[.*\]$/, "");
  const narration = lines[1].trim();
  const q = lines.findIndex((l) => /^(Question|問題):$/.test(l));
  const prompt = q >= 0 ? lines[q + 1].trim() : "";
  const choices = [];
  for (let i = q + 2; q >= 0 && /^\s+\d+\) /.test(lines[i]); ++i)
    choices.push(lines[i].trim().match(/^\d+\)\s+(\S+)\s+(.*)$/).slice(1));  // [id, label]
  return { title, narration, prompt, choices };
}

const browser = await puppeteer.launch({
  executablePath: "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         "--ignore-gpu-blocklist", "--window-size=1600,1000"],
});
const errors = [];
async function open(context, query, viewport = { width: 1600, height: 1000, deviceScaleFactor: 1 }) {
  const page = await context.newPage();
  await page.setViewport(viewport);
  page.on("console", (m) => { if (m.type() === "error") errors.push(query + ": " + m.text()); });
  page.on("pageerror", (e) => errors.push(query + ": " + e.message));
  const t0 = Date.now();
  await page.goto(base + "/" + query, { waitUntil: "load" });
  const first = await page.evaluate(() => window.shadelab.firstFrame);  // its times
  page.loadMs = Date.now() - t0;
  page.firstFrameMs = first;
  return page;
}
const dump = (page) => page.evaluate(() => window.shadelab.dump());
const item = (d, re) => d.items.find((i) => re.test(i.label));
async function click(page, d, re, how = "mouse") {
  const i = item(d, re);
  if (!i) throw new Error("no widget " + re + " in the page; it shows: " + d.items.map((x) => x.label).join(" | "));
  const x = i.x + i.w / 2, y = i.y + i.h / 2;
  if (how === "tap") await page.touchscreen.tap(x, y);
  else await page.mouse.click(x, y);
  return dump(page);  // a frame later: the click is taken
}

try {
  const student = await browser.createBrowserContext();  // a student's own storage

  // --- lesson 10, step 2, in English: what the page shows is what `lesson show` prints ----
  let page = await open(student, "?lesson=10&step=2&lang=en",
                        { width: 1600, height: 1000, deviceScaleFactor: 1, hasTouch: true });
  let d = await dump(page);
  const en2 = lesson_show(2, "en");
  check(d.lesson && d.lesson.step === 2, "?lesson=10&step=2 opens lesson 10 at step 2");
  for (const [what, text] of [["title", en2.title], ["narration", en2.narration], ["question", en2.prompt]])
    check(squash(d.text).includes(squash(text)), `the page shows the step's ${what} as lesson show prints it: "${text}"`);
  const radios = d.items.filter((i) => /##c\d+$/.test(i.label)).map((i) => i.label.replace(/##c\d+$/, ""));
  check(JSON.stringify(radios.map(squash)) === JSON.stringify(en2.choices.map((c) => squash(c[1]))),
        "the choices are lesson show's: " + radios.join(" | "));
  check(d.canvas.width === 1600 && d.canvas.height === 1000, "the canvas fills the 1600 × 1000 tab");

  // y_p = 14.5 lies between v2 (y 3.6) and v1 (y 25.2): vertex 1, on both crossed edges, is v2.
  const v2 = en2.choices.findIndex((c) => c[0] === "v2");
  d = await click(page, d, new RegExp("##c" + v2 + "$"));
  d = await click(page, d, /^Check$/);
  check(/right|correct/i.test(d.text), "a click on v2, then Check: the page says it is right");
  check(d.lesson.summary.startsWith("1/"), "the progress counts one question answered right: " + d.lesson.summary);

  // Next by touch, to step 3: x_a, typed with the keys.
  d = await click(page, d, /^Next/, "tap");
  check(d.lesson.step === 3, "a tap on Next shows step 3");
  check(d.address.startsWith("?lesson=10&step=3"), "the address follows the step: " + d.address);
  const en3 = lesson_show(3, "en");
  check(squash(d.text).includes(squash(en3.prompt)), "step 3 asks lesson show's question: " + en3.prompt);
  d = await click(page, d, /^##answer$/);
  await page.keyboard.type("33.067", { delay: 30 });
  d = await dump(page);
  d = await click(page, d, /^Check$/);
  check(d.lesson.summary.startsWith("2/"), "x_a = 33.067 typed with the keys is right: " + d.lesson.summary);
  await page.keyboard.press("PageDown");
  d = await dump(page);
  check(d.lesson.step === 4, "PageDown goes on to step 4");

  // --- reload: the progress was kept in the browser's storage --------------------------------
  await page.close();
  page = await open(student, "?lesson=10&lang=en");
  d = await dump(page);
  check(d.lesson.summary.startsWith("2/"), "after a reload the progress is kept: " + d.lesson.summary);
  check(d.lesson.reached >= 4, "after a reload the steps reached are kept: " + d.lesson.reached);
  await page.close();

  // --- Japanese, the lesson's question step; the player at a scanline; the explorer --------
  const ja = await browser.createBrowserContext();
  page = await open(ja, "?lesson=10&step=3&lang=ja");
  d = await dump(page);
  const ja3 = lesson_show(3, "ja");
  for (const [what, text] of [["title", ja3.title], ["narration", ja3.narration], ["question", ja3.prompt]])
    check(squash(d.text).includes(squash(text)), `in Japanese the page shows lesson show's ${what}: "${text}"`);
  await page.screenshot({ path: path.join(shots, "web-lesson10-ja.png") });
  await page.close();

  page = await open(ja, "?scene=single_triangle&seek=scanline%2014%20of%20triangle%200&lang=en");
  d = await dump(page);
  check(d.tab === "player" && d.address.includes("seek=scanline%2014%20of%20triangle%200"),
        "?scene=…&seek=scanline 14 of triangle 0 opens the player there: " + d.address);
  await page.screenshot({ path: path.join(shots, "web-player-scanline.png") });
  await page.keyboard.press("ArrowRight");
  d = await dump(page);
  check(d.address.includes("seek=scanline%2015%20of%20triangle%200"),
        "→ steps to the next scanline, 15: " + d.address);
  await page.close();

  page = await open(ja, "?tab=explorer&lang=ja%2Ben", { width: 1280, height: 800, deviceScaleFactor: 2 });
  d = await dump(page);
  check(d.tab === "explorer", "?tab=explorer opens the explorer");
  check(d.canvas.width === 2560 && d.canvas.height === 1600 && d.canvas.dpr === 2,
        "at devicePixelRatio 2 the canvas has twice the pixels: " + JSON.stringify(d.canvas));
  await page.screenshot({ path: path.join(shots, "web-explorer.png") });
  await page.close();

  if (measure) {
    page = await open(await browser.createBrowserContext(), "?lesson=10&step=5&lang=ja");
    const f = page.firstFrameMs;
    console.log(`measure: first frame ${f.at_ms.toFixed(0)} ms after navigation: the program started at ${f.main_ms.toFixed(0)} ms, the frame took ${f.frame_ms.toFixed(0)} ms, of it the font atlas ${f.fonts_ms.toFixed(0)} ms`);
    await page.close();
    page = await open(ja, "?scene=four_spheres&bench=300");
    page.on("console", (m) => { if (/^(bench:|  )/.test(m.text())) console.log("measure: " + m.text()); });
    const b = await page.evaluate(() => window.shadelab.bench);
    const q = (v, p) => { const s = [...v].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };
    const scrub = b.scrub_ms.slice(3), work = b.build_ms.slice(3);
    console.log(`measure: scrubbing four spheres, ${scrub.length} frames: median ${q(scrub, 0.5).toFixed(1)} ms, p99 ${q(scrub, 0.99).toFixed(1)} ms; of it the player's work and the UI's build (CPU) median ${q(work, 0.5).toFixed(1)} ms, p99 ${q(work, 0.99).toFixed(1)} ms; n changed and re-traced: median ${q(b.change_ms, 0.5).toFixed(1)} ms`);
    await page.close();
    page = await open(ja, "?tab=explorer&bench=100");
    const e = await page.evaluate(() => window.shadelab.bench);
    console.log(`measure: the explorer alone, ${e.scrub_ms.length - 3} frames: median ${q(e.scrub_ms.slice(3), 0.5).toFixed(1)} ms, of it the UI's build (CPU) ${q(e.build_ms.slice(3), 0.5).toFixed(1)} ms`);
    await page.close();
  }
} catch (e) {
  failed++;
  console.log("FAIL " + (e.stack || e));
}
check(errors.length === 0, "no console errors" + (errors.length ? ":\n  " + errors.join("\n  ") : ""));
await browser.close();
server.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
