// The serve benchmark measured from the page (a benchmark, not a test: it prints numbers and
// fails only when it cannot measure). `ambient serve` on a scene, Debian's chromium on its page
// at WIDTHxHEIGHT, then, inside the page:
//   - input to its frame: a key that toggles the Help panel, sent through the page's own key
//     handler, then a ping; the time until the page has drawn the frame that answers the ping
//     (median and 95th percentile of INPUTS);
//   - frames/s: frames drawn on the canvas in SECONDS of playing.
// Usage: node serve_bench.mjs AMBIENT SCENE WORK_DIR [WIDTH HEIGHT SECONDS INPUTS]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fail, sleep, startServer, waitStatus, stopServer } from './lib.mjs';

const [ambientArg, sceneArg, work, width = '1280', height = '720', seconds = '10', inputs = '40'] = process.argv.slice(2);
// the server runs in a directory of its own: paths from here
const ambient = path.resolve(ambientArg), scene = path.resolve(sceneArg);
const W = Number(width), H = Number(height);
let chromium;
try {
  ({ chromium } = await import('playwright-core'));
} catch (e) {
  console.error('serve_bench: playwright-core is not installed (npm ci in tests/browser)');
  process.exit(2);
}
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

const load = () => os.loadavg().map((x) => x.toFixed(2)).join(' ');
const loadBefore = load();
const server = await startServer(ambient, scene, work + '/serve', ['--paused', '--out', work + '/out']);
let browser = null;
try {
  browser = await chromium.launchPersistentContext(work + '/chromium-profile', {
    executablePath: '/usr/bin/chromium', headless: true, viewport: { width: W, height: H }, deviceScaleFactor: 1,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  const page = await browser.newPage();
  await page.goto(server.url);
  await page.waitForFunction((w) => window.ambient && window.ambient.width === w, W, { timeout: 60000 });
  await waitStatus(server, (s) => s.complete, 60000);
  await sleep(1000);

  // input to its frame, from the page
  const latency = await page.evaluate(async (n) => {
    const canvas = document.getElementById('view');
    const key = (type) => canvas.dispatchEvent(new KeyboardEvent(type, { key: 'h', bubbles: true, cancelable: true }));
    const out = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      key('keydown');
      key('keyup');
      const a = await window.ambient.pingAnswered();
      out.push({ ms: performance.now() - t0, arrived: a.arrived_ms + (performance.now() - t0 - a.ms), by: a.by });
      await new Promise((r) => setTimeout(r, 100));
    }
    return out;
  }, Number(inputs));
  const ms = latency.map((x) => x.ms).sort((a, b) => a - b);
  const byFrame = latency.filter((x) => x.by === 'frame').length;
  const arrived = latency.map((x) => x.arrived).sort((a, b) => a - b);
  const median = ms[Math.floor(ms.length / 2)], p95 = ms[Math.min(ms.length - 1, Math.floor(ms.length * 0.95))];

  // frames drawn while playing
  await page.evaluate(() => document.getElementById('view').dispatchEvent(new KeyboardEvent('keydown', { key: ' ', bubbles: true })));
  await page.evaluate(() => document.getElementById('view').dispatchEvent(new KeyboardEvent('keyup', { key: ' ', bubbles: true })));
  await waitStatus(server, (s) => s.playing, 10000);
  await sleep(1000);
  const fps = await page.evaluate(async (s) => {
    const f0 = window.ambient.frames, t0 = performance.now();
    await new Promise((r) => setTimeout(r, s * 1000));
    return (window.ambient.frames - f0) / ((performance.now() - t0) / 1000);
  }, Number(seconds));

  console.log(`serve (page): ${scene.split('/').pop()} ${W}x${H}, chromium: ${fps.toFixed(1)} frames/s drawn; ` +
              `input to its frame: median ${median.toFixed(0)} ms, p95 ${p95.toFixed(0)} ms ` +
              `(its message arrived after ${arrived[Math.floor(arrived.length / 2)].toFixed(0)} ms median) ` +
              `(${ms.length} inputs, ${byFrame} answered by a frame${byFrame < ms.length ? ', the others by an ack: ' +
                'their picture was sent before the ping arrived' : ''}); load ${loadBefore} -> ${load()}`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
  await stopServer(server);
}
