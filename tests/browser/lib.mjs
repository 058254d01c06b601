// Shared by the browser tests and the benchmark: start `ambient serve` on a free port, read its
// URL, fetch /status, stop it by pid; open Debian's chromium; compare the canvas with the
// session's frame. Node's own modules only (playwright-core is imported when asked for).
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';

export function fail(message) {
  console.error('FAIL: ' + message);
  process.exitCode = 1;
}
export const ok = (message) => console.log('ok: ' + message);
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// starts `ambient serve SCENE --port 0 ARGS...` (ARGS may name a --port of their own) in `dir`
// with `env` (its log beside it, DIR.log); resolves to { proc, url, base, token, log }
export function startServer(ambient, scene, dir, args = [], env = process.env) {
  fs.mkdirSync(dir, { recursive: true });
  const port = args.includes('--port') ? [] : ['--port', '0'];
  const proc = spawn(ambient, ['serve', scene, ...port, ...args], { cwd: dir, env, stdio: ['ignore', 'pipe', 'pipe'] });
  const logPath = dir + '.log';
  const log = fs.createWriteStream(logPath);
  proc.stderr.pipe(log);
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error('no URL from ambient serve in 60 s: ' + out)), 60000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/open (http:\/\/\S+)/);
      if (m) {
        clearTimeout(timer);
        const url = new URL(m[1]);
        resolve({ proc, url: m[1], base: url.origin, token: url.searchParams.get('token'), log: logPath });
      }
    });
    proc.on('exit', (code) => { clearTimeout(timer); reject(new Error('ambient serve exited ' + code + ': ' + out)); });
  });
}

// the server's URL of `path` with its token (as scripts carry it)
export const withToken = (server, path) => server.base + path + (server.token ? (path.includes('?') ? '&' : '?') + 'token=' + server.token : '');

export async function status(server) {
  const r = await fetch(withToken(server, '/status'));
  return r.json();
}

// waits until pred(status) holds, at most ms; returns the last status
export async function waitStatus(server, pred, ms = 20000) {
  const t0 = Date.now();
  let s = await status(server);
  while (!pred(s) && Date.now() - t0 < ms) {
    await sleep(100);
    s = await status(server);
  }
  return s;
}

// SIGTERM (or `signal`) by pid; resolves to { code, signal, ms } once it exited (SIGKILL after 10 s)
export function stopServer(server, signal = 'SIGTERM') {
  return new Promise((resolve) => {
    if (server.proc.exitCode !== null || server.proc.signalCode !== null)
      return resolve({ code: server.proc.exitCode, signal: server.proc.signalCode, ms: 0 });
    const t0 = Date.now();
    const kill = setTimeout(() => server.proc.kill('SIGKILL'), 10000);
    server.proc.once('exit', (code, signal) => { clearTimeout(kill); resolve({ code, signal, ms: Date.now() - t0 }); });
    server.proc.kill(signal);
  });
}

// a stop by `signal` (stopServer's result) was clean: the exit code of the signal (143 for
// SIGTERM, 130 for SIGINT; not a crash on the way out) within a second
export function checkStopped(r, signal = 'SIGTERM') {
  const want = signal === 'SIGINT' ? 130 : 143;
  if (r.code === want && r.ms <= 1000) ok(`${signal} stopped the server in ${r.ms} ms (exit ${r.code})`);
  else fail(`${signal}: the server ended with exit ${r.code}${r.signal ? ' by ' + r.signal : ''} after ${r.ms} ms (expected ${want} within 1 s)`);
}

// the process' resident memory, kB
export function rssKb(pid) {
  const m = fs.readFileSync(`/proc/${pid}/status`, 'utf8').match(/VmRSS:\s+(\d+)/);
  return m ? Number(m[1]) : 0;
}

export const CHROMIUM = '/usr/bin/chromium';

// playwright-core's chromium, or the process ends skipped (77) when it or Debian's chromium is
// missing on a developer's machine; in CI (CI=true, where scripts/test installed them) it fails
export async function loadChromium() {
  const skip = (why) => {
    console.log('skipped: ' + why);
    process.exit(process.env.CI ? 1 : 77);
  };
  try {
    const { chromium } = await import('playwright-core');
    if (!fs.existsSync(CHROMIUM)) skip(CHROMIUM + ' is not installed');
    return chromium;
  } catch (e) {
    skip('playwright-core is not installed (npm ci in tests/browser)');
  }
}

// Debian's chromium, headless, at width x height CSS px (device scale 1), with a fresh profile
// in `dir` (playwright passes it as --user-data-dir)
export function launchChromium(chromium, dir, width, height) {
  return chromium.launchPersistentContext(dir, {
    executablePath: CHROMIUM, headless: true, viewport: { width, height }, deviceScaleFactor: 1,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
}

// waits until the session's frames stop changing and the page shows the last one; returns
// '' when settled, else what was seen (and leaves two session frames in `work` to compare)
export async function waitSettled(server, page, work) {
  let seen = '';
  for (let i = 0; i < 40; i++) {
    const a = await status(server);
    await sleep(500);
    const b = await status(server);
    const shown = await page.evaluate(() => window.ambient.lastFrame);
    if (a.last_frame === b.last_frame && shown === b.last_frame) return '';
    seen = `frames ${a.last_frame} -> ${b.last_frame}, shown ${shown}, t ${b.t}, playing ${b.playing}, ` +
           `complete ${b.complete}, generation ${b.generation}`;
  }
  for (const name of ['unsettled_a', 'unsettled_b']) {
    const f = await fetch(withToken(server, '/frame.png'));
    fs.writeFileSync(`${work}/${name}.png`, Buffer.from(await f.arrayBuffer()));
    await sleep(500);
  }
  return seen + ` (${work}/unsettled_a.png, unsettled_b.png)`;
}

// the page's canvas (read back from the canvas element) against the session's /frame.png with `ambient compare` (NAME_session.png,
// NAME_canvas.png, NAME_diff.png in `work`); '' when they match, else compare's output
export async function compareCanvas(ambient, server, page, work, name, maxAbs, maxFraction) {
  const png = await fetch(withToken(server, '/frame.png'));
  fs.writeFileSync(`${work}/${name}_session.png`, Buffer.from(await png.arrayBuffer()));
  // the canvas' own pixels (its backing store as PNG), not a screenshot of the page: the
  // page's badges and links float over the canvas and are no part of the frame
  const dataUrl = await page.evaluate(() => document.getElementById('view').toDataURL('image/png'));
  fs.writeFileSync(`${work}/${name}_canvas.png`, Buffer.from(dataUrl.slice(dataUrl.indexOf(',') + 1), 'base64'));
  try {
    execFileSync(ambient, ['compare', `${work}/${name}_session.png`, `${work}/${name}_canvas.png`, '--max-abs', String(maxAbs),
                           '--max-fraction', String(maxFraction), '--diff', `${work}/${name}_diff.png`], { stdio: 'pipe' });
    return '';
  } catch (e) {
    return String(e.stdout || '') + String(e.stderr || '') || String(e);
  }
}
