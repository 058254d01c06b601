// Shared by the browser test and the robustness test: start `ambient serve` on a free port,
// read its URL, fetch /status, and stop it by pid. Node's own modules only.
import { spawn } from 'node:child_process';
import fs from 'node:fs';

export function fail(message) {
  console.error('FAIL: ' + message);
  process.exitCode = 1;
}
export const ok = (message) => console.log('ok: ' + message);
export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// starts `ambient serve SCENE --port 0 ARGS...` in `dir` (its log beside it, DIR.log);
// resolves to { proc, url, base, token, log }
export function startServer(ambient, scene, dir, args = []) {
  fs.mkdirSync(dir, { recursive: true });
  const proc = spawn(ambient, ['serve', scene, '--port', '0', ...args], { cwd: dir, stdio: ['ignore', 'pipe', 'pipe'] });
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

export async function status(server) {
  const r = await fetch(server.base + '/status' + (server.token ? '?token=' + server.token : ''));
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
    if (server.proc.exitCode !== null) return resolve({ code: server.proc.exitCode, ms: 0 });
    const t0 = Date.now();
    const kill = setTimeout(() => server.proc.kill('SIGKILL'), 10000);
    server.proc.once('exit', (code, signal) => { clearTimeout(kill); resolve({ code, signal, ms: Date.now() - t0 }); });
    server.proc.kill(signal);
  });
}

// the process' resident memory, kB
export function rssKb(pid) {
  const m = fs.readFileSync(`/proc/${pid}/status`, 'utf8').match(/VmRSS:\s+(\d+)/);
  return m ? Number(m[1]) : 0;
}
