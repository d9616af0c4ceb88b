// Opens the bridge's live page in headless Chromium and takes a screenshot of the team as the
// page drew it: Chromium is driven over its DevTools protocol (through `ws`), the page is let
// draw until it has drawn FRAMES world states, then frozen (window.rdhView.freeze(), which
// returns what it drew last, in page pixels) and captured at once, so the pixels and the
// positions are of the same world state.
//   node page_check.mjs URL PNG FRAMES
// Prints the status bar's text as "bar TEXT", what was drawn as "drawn EPISODE STEP RETURN", and
// each entity as "entity KIND_NAME X Y COVERED" (COVERED 1 when an entity drawn later covers
// its centre), then a spot of the canvas no entity covers as "background X Y 0".
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import WebSocket from "ws";

const [url, png, framesWanted = "20"] = process.argv.slice(2);
const profile = mkdtempSync(join(tmpdir(), "rdh_chromium_"));
const chromium = spawn("chromium", [
  "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
  "--force-device-scale-factor=1", "--window-size=640,700", "--remote-debugging-port=0",
  `--user-data-dir=${profile}`, url,
], { stdio: ["ignore", "ignore", "pipe"] });
let ending = false;
const done = (code, why) => {
  if (ending) return;
  ending = true;
  if (why) console.log(`FAIL: ${why}`);
  chromium.kill("SIGKILL");
  setTimeout(() => { rmSync(profile, { recursive: true, force: true }); process.exit(code); }, 300);
};
setTimeout(() => done(1, "no screenshot within 60 s"), 60000);

const browser = await new Promise((resolve) => {
  let err = "";
  chromium.stderr.on("data", (d) => {
    err += d;
    const m = /DevTools listening on (ws:\/\/\S+)/.exec(err);
    if (m) resolve(m[1]);
  });
  chromium.on("exit", (code) => done(1, `chromium exited (${code}): ${err.slice(-400)}`));
});
const port = new URL(browser).port;
let page;
for (let i = 0; i < 100 && !page; i++) {
  const targets = await (await fetch(`http://127.0.0.1:${port}/json/list`)).json();
  page = targets.find((t) => t.type === "page" && t.url.startsWith(url));
  if (!page) await new Promise((r) => setTimeout(r, 100));
}
if (!page) done(1, "the page never opened");

const cdp = new WebSocket(page.webSocketDebuggerUrl);
await new Promise((r) => cdp.on("open", r));
let next = 1;
const pending = new Map();
cdp.on("message", (raw) => {
  const m = JSON.parse(raw);
  if (m.id && pending.has(m.id)) {
    pending.get(m.id)(m);
    pending.delete(m.id);
  }
});
const call = (method, params = {}) => new Promise((resolve) => {
  const id = next++;
  pending.set(id, resolve);
  cdp.send(JSON.stringify({ id, method, params }));
});
const evaluate = async (expression) =>
  (await call("Runtime.evaluate", { expression, returnByValue: true })).result?.result?.value;

// A viewport of 640 x 680 CSS pixels at one device pixel each: the page's 48-pixel status bar
// over its 600-pixel canvas.
await call("Emulation.setDeviceMetricsOverride", { width: 640, height: 680, deviceScaleFactor: 1, mobile: false });
let frames = 0;
for (let i = 0; i < 400 && frames < Number(framesWanted); i++) {
  frames = (await evaluate("window.rdhView ? window.rdhView.frames : 0")) ?? 0;
  await new Promise((r) => setTimeout(r, 100));
}
if (frames < Number(framesWanted)) done(1, `the page drew ${frames} world states in 40 s`);
const drawn = await evaluate("window.rdhView.freeze()");
// The bar's text without its colour key (#key).
const bar = await evaluate("[...document.getElementById('bar').childNodes].filter((n) => n.id !== 'key').map((n) => n.textContent).join(' ')");
const shot = await call("Page.captureScreenshot", { format: "png" });
writeFileSync(png, Buffer.from(shot.result.data, "base64"));

const names = ["agent", "prey", "landmark", "obstacle"];
console.log(`bar ${bar.replace(/\s+/g, " ")}`);
console.log(`drawn ${drawn.episode} ${drawn.step} ${drawn.episode_return.toFixed(1)}`);
// drawn.entities is in drawing order: a later one covers an earlier one where they overlap.
drawn.entities.forEach((e, i) => {
  const covered = drawn.entities.slice(i + 1).some((o) => (o.x - e.x) ** 2 + (o.y - e.y) ** 2 < (o.r + 1) ** 2);
  console.log(`entity ${names[e.kind] ?? "other"} ${Math.round(e.x)} ${Math.round(e.y)} ${covered ? 1 : 0}`);
});
const c = drawn.canvas;
for (const [x, y] of [[c.left + 6, c.top + 6], [c.left + c.size - 6, c.top + 6],
                      [c.left + 6, c.top + c.size - 6], [c.left + c.size - 6, c.top + c.size - 6]]) {
  if (drawn.entities.every((e) => (e.x - x) ** 2 + (e.y - y) ** 2 > (e.r + 3) ** 2)) {
    console.log(`background ${Math.round(x)} ${Math.round(y)} 0`);
    break;
  }
}
done(0);
