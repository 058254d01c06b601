// The serve benchmark measured from the page (a benchmark, not a test: it prints numbers and
// fails only when it cannot measure). `ambient serve` on a scene, Debian's chromium on its page
// at WIDTHxHEIGHT, then, inside the page:
//   - input to its frame: a key that toggles the Help panel, sent through the page's own key
//     handler, then a ping; the time until the page has drawn the frame that answers the ping
//     (median and 95th percentile of INPUTS);
//   - frames/s: frames drawn on the canvas in SECONDS of playing, and kB a frame received;
// with the page's CODEC (jpeg, h264 or auto: ?codec= of the page).
// Usage: node serve_bench.mjs AMBIENT SCENE WORK_DIR [WIDTH HEIGHT SECONDS INPUTS CODEC]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fail, launchChromium, sleep, startServer, waitStatus, stopServer } from './lib.mjs';

const [ambientArg, sceneArg, work, width = '1280', height = '720', seconds = '10', inputs = '40', codec = 'jpeg'] =
  process.argv.slice(2);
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
  browser = await launchChromium(chromium, work + '/chromium-profile', W, H);
  const page = await browser.newPage();
  const url = new URL(server.url);
  url.searchParams.set('codec', codec);
  // bytes of the frames the page receives (binary WebSocket messages)
  await page.addInitScript(() => {
    window.frameBytes = 0;
    window.frameMessages = 0;
    const Real = window.WebSocket;
    window.WebSocket = class extends Real {
      constructor(...a) {
        super(...a);
        this.addEventListener('message', (e) => { if (typeof e.data !== 'string') window.frameBytes += e.data.byteLength, window.frameMessages++; });
      }
    };
  });
  await page.goto(url.href);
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
  const { fps, received, kB, keys, used } = await page.evaluate(async (s) => {
    const a = window.ambient, f0 = a.frames, b0 = window.frameBytes, m0 = window.frameMessages, k0 = a.keyFrames;
    const t0 = performance.now();
    await new Promise((r) => setTimeout(r, s * 1000));
    const m = window.frameMessages - m0;
    const s1 = (performance.now() - t0) / 1000;
    return { fps: (a.frames - f0) / s1, received: m / s1, kB: m ? (window.frameBytes - b0) / m / 1024 : 0,
             keys: a.keyFrames - k0, used: a.codec };
  }, Number(seconds));

  console.log(`serve (page): ${scene.split('/').pop()} ${W}x${H}, chromium, ${used}` +
              (used === 'h264' ? ` (${keys} IDRs)` : '') + `: ${fps.toFixed(1)} frames/s drawn of ${received.toFixed(1)} received, ${kB.toFixed(1)} kB a frame; ` +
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
