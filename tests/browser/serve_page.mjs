// `ambient serve` in Debian's chromium (playwright-core, no browser download): the page loads
// and shows a frame at the viewport's size; Space starts playing and the frames change; a drag
// on a parameter slider edits the session; the canvas matches the session's own frame within
// the JPEG tolerance; closing the tab leaves no client behind; SIGTERM stops the server within
// a second. Usage: node serve_page.mjs AMBIENT SOURCE_DIR WORK_DIR [SCREENSHOT.png]
import fs from 'node:fs';
import { checkStopped, compareCanvas, fail, launchChromium, loadChromium, ok, startServer, status, stopServer, waitSettled, waitStatus } from './lib.mjs';

const [ambient, src, work, screenshotOut] = process.argv.slice(2);
const chromium = await loadChromium();
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

// JPEG tolerance of the canvas against the session's frame: a channel may differ by up to
// 48 levels at a pixel (edges of text and lines ring), and at most 0.1 % of the pixels by more
// (measured at quality 85 on the canvas's own pixels, Debian chromium 156, 5 runs: 0.03-0.05 % over
// 48, max 84-89, PSNR 38.4-38.9 dB; the text of the panels rings most)
const MAX_ABS = 48, MAX_FRACTION = 0.001;

const server = await startServer(ambient, src + '/scenes/beanie_passive.toml', work, ['--paused', '--out', work + '/out']);
let browser = null;
try {
  browser = await launchChromium(chromium, work + '/chromium-profile', 1024, 600);
  const page = await browser.newPage();
  await page.goto(server.url);
  await page.waitForFunction(() => window.ambient && window.ambient.frames > 0, null, { timeout: 30000 });
  ok('the first frame arrived');

  // the session renders at the viewport's size
  let s = await waitStatus(server, (x) => x.width === 1024 && x.height === 600 && x.clients === 1);
  if (s.width === 1024 && s.height === 600) ok('the session renders at the viewport size 1024x600');
  else fail(`the session renders at ${s.width}x${s.height}, not the viewport's 1024x600`);
  if (s.clients !== 1) fail(`${s.clients} clients, expected 1`);
  await page.waitForFunction(() => window.ambient.width === 1024, null, { timeout: 20000 });

  // Space plays: time advances and new frames arrive
  const t0 = s.t, frames0 = await page.evaluate(() => window.ambient.lastFrame);
  await page.mouse.move(500, 300);
  await page.keyboard.press('Space');
  s = await waitStatus(server, (x) => x.playing && x.t > t0 + 0.5);
  if (s.playing && s.t > t0 + 0.5) ok(`Space plays (t ${t0.toFixed(2)} -> ${s.t.toFixed(2)} s)`);
  else fail(`Space did not play: playing ${s.playing}, t ${t0} -> ${s.t}`);
  await page.waitForFunction((f) => window.ambient.lastFrame > f + 5, frames0, { timeout: 20000 }).catch(() => {});
  const frames1 = await page.evaluate(() => window.ambient.lastFrame);
  if (frames1 > frames0 + 5) ok(`the frames change while playing (${frames1 - frames0} new)`);
  else fail(`only ${frames1 - frames0} new frames while playing`);

  // a drag on a parameter slider of the Scene panel edits the session
  s = await status(server);
  const key = Object.keys(s.widgets).find((k) => /^(beanie|platform|drive)\./.test(k));
  if (!key) throw new Error('no scene parameter slider in ' + JSON.stringify(Object.keys(s.widgets)));
  const [x, y, w, h] = s.widgets[key];
  const gen0 = s.generation;
  await page.mouse.move(x + w * 0.5, y + h / 2);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + w * (0.5 + 0.03 * i), y + h / 2);
  await page.mouse.up();
  s = await waitStatus(server, (st) => st.edits[key] !== undefined && st.generation > gen0);
  if (s.edits[key] !== undefined && s.generation > gen0) ok(`dragging the ${key} slider edited it to ${s.edits[key]} (run ${s.generation})`);
  else fail(`dragging ${key} changed nothing: edits ${JSON.stringify(s.edits)}, generation ${gen0} -> ${s.generation}`);

  // Space right after the drag pauses (the session test TheKeysWorkOneFrameAfterASliderDrag
  // has the case that once failed here on a busy machine); then, paused and settled, the
  // canvas shows the session's own frame
  await page.keyboard.press('Space');
  s = await waitStatus(server, (st) => !st.playing, 5000);
  if (!s.playing) ok('Space right after the slider drag pauses');
  else fail('Space right after the slider drag did not pause');
  s = await waitStatus(server, (st) => !st.playing && st.complete, 60000);
  const unsettled = await waitSettled(server, page, work);
  if (unsettled) fail('the frames never settled after pausing: ' + unsettled);
  await page.screenshot({ path: work + '/page.png' });
  if (screenshotOut) fs.copyFileSync(work + '/page.png', screenshotOut);
  const differs = await compareCanvas(ambient, server, page, work, 'jpeg', MAX_ABS, MAX_FRACTION);
  if (!differs) ok(`the canvas matches the session's frame (JPEG tolerance: ${MAX_ABS} levels, ${MAX_FRACTION * 100} % of pixels)`);
  else fail('the canvas differs from the session frame: ' + differs);

  // closing the tab: the server forgets the client
  await page.close();
  s = await waitStatus(server, (st) => st.clients === 0, 10000);
  if (s.clients === 0) ok('closing the tab leaves 0 clients');
  else fail(`${s.clients} clients after the tab closed`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
  checkStopped(await stopServer(server));
}
if (!process.exitCode) console.log('all checks passed');
