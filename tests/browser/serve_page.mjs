// `ambient serve` in Debian's chromium (playwright-core, no browser download): the page loads
// and shows a frame at the viewport's size; Space starts playing and the frames change; a drag
// on a parameter slider edits the session; the canvas matches the session's own frame within
// the JPEG tolerance; closing the tab leaves no client behind; SIGTERM stops the server within
// a second. Usage: node serve_page.mjs AMBIENT SOURCE_DIR WORK_DIR [SCREENSHOT.png]
import fs from 'node:fs';
import { execFileSync } from 'node:child_process';
import { fail, ok, sleep, startServer, status, waitStatus, stopServer } from './lib.mjs';

const [ambient, src, work, screenshotOut] = process.argv.slice(2);
const CHROMIUM = '/usr/bin/chromium';
// missing parts skip the test on a developer's machine, but fail it in CI (CI=true), where
// scripts/test installed them and a skip would hide a broken install
const SKIP = process.env.CI ? 1 : 77;
let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (e) {
  console.log('skipped: playwright-core is not installed (npm ci in tests/browser)');
  process.exit(SKIP);
}
if (!fs.existsSync(CHROMIUM)) {
  console.log('skipped: ' + CHROMIUM + ' is not installed');
  process.exit(SKIP);
}
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

// JPEG tolerance of the canvas against the session's frame: a channel may differ by up to
// 48 levels at a pixel (edges of text and lines ring), and at most 0.1 % of the pixels by more
// (measured at quality 85: 0.005 % over 48, max 77, PSNR 39 dB)
const MAX_ABS = 48, MAX_FRACTION = 0.001;

const server = await startServer(ambient, src + '/scenes/beanie_passive.toml', work, ['--paused', '--out', work + '/out']);
let browser = null;
try {
  // a fresh profile (playwright passes it as --user-data-dir)
  browser = await chromium.launchPersistentContext(work + '/chromium-profile', {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1024, height: 600 }, deviceScaleFactor: 1,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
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
  let settled = false, seen = '';
  for (let i = 0; i < 40 && !settled; i++) {
    const a = await status(server);
    await sleep(500);
    const b = await status(server);
    const shown = await page.evaluate(() => window.ambient.lastFrame);
    settled = a.last_frame === b.last_frame && shown === b.last_frame;
    seen = `frames ${a.last_frame} -> ${b.last_frame}, shown ${shown}, t ${b.t}, playing ${b.playing}, ` +
           `complete ${b.complete}, generation ${b.generation}`;
  }
  if (!settled) {
    // two frames of the session half a second apart, to see what keeps changing
    for (const name of ['unsettled_a', 'unsettled_b']) {
      const f = await fetch(server.base + '/frame.png');
      fs.writeFileSync(`${work}/${name}.png`, Buffer.from(await f.arrayBuffer()));
      await sleep(500);
    }
    fail('the frames never settled after pausing: ' + seen + ` (${work}/unsettled_a.png, unsettled_b.png)`);
  }
  const png = await fetch(server.base + '/frame.png');
  fs.writeFileSync(work + '/session_frame.png', Buffer.from(await png.arrayBuffer()));
  await page.locator('#view').screenshot({ path: work + '/canvas.png' });
  await page.screenshot({ path: work + '/page.png' });
  if (screenshotOut) fs.copyFileSync(work + '/page.png', screenshotOut);
  try {
    execFileSync(ambient, ['compare', work + '/session_frame.png', work + '/canvas.png', '--max-abs', String(MAX_ABS),
                           '--max-fraction', String(MAX_FRACTION), '--diff', work + '/canvas_diff.png'], { stdio: 'pipe' });
    ok(`the canvas matches the session's frame (JPEG tolerance: ${MAX_ABS} levels, ${MAX_FRACTION * 100} % of pixels)`);
  } catch (e) {
    fail('the canvas differs from the session frame: ' + (e.stdout || '') + (e.stderr || ''));
  }

  // closing the tab: the server forgets the client
  await page.close();
  s = await waitStatus(server, (st) => st.clients === 0, 10000);
  if (s.clients === 0) ok('closing the tab leaves 0 clients');
  else fail(`${s.clients} clients after the tab closed`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
  const r = await stopServer(server);
  if (r.ms > 1000) fail(`SIGTERM took ${r.ms} ms to stop the server`);
  else ok(`SIGTERM stopped the server in ${r.ms} ms (exit ${r.code})`);
}
if (!process.exitCode) console.log('all checks passed');
