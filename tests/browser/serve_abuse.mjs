// `ambient serve` against clients that hold its slots, from raw sockets on this machine (one
// address, as every local attacker has): 64 connections that send their request one byte a
// second, 8 WebSocket clients that send a ping every 5 s and never read, and 10 000 edits of
// unique unknown keys of 128 bytes. Through each the server answers a normal page within a
// second; the non-readers are closed and their slots go to a new client; the refused keys
// grow neither the memory (RSS within 20 MB of its start) nor the log (the client's budget).
// Usage: node serve_abuse.mjs AMBIENT SOURCE_DIR WORK_DIR
import fs from 'node:fs';
import net from 'node:net';
import { checkStopped, fail, ok, rssKb, sleep, startServer, status, stopServer, waitStatus, withToken } from './lib.mjs';
import { text, wsConnect } from './ws_raw.mjs';

const [ambient, src, work] = process.argv.slice(2);
fs.rmSync(work, { recursive: true, force: true });
const RSS_GROWTH_KB = 20 * 1024;

// the page and /status, each within a second; resolves to the slower one's ms or Infinity
async function pageAnswers(server) {
  const t0 = Date.now();
  try {
    const timeout = sleep(1000).then(() => null);
    const page = await Promise.race([fetch(withToken(server, '/')), timeout]);
    const s = await Promise.race([fetch(withToken(server, '/status')), timeout]);
    if (page && page.status === 200 && s && s.status === 200) return Date.now() - t0;
  } catch (e) { /* below */ }
  return Infinity;
}

// a client that sends its request's header one byte a second (slowloris)
function slowClient(port, token) {
  const request = `GET /status?token=${token} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nX-Pad: ${'a'.repeat(200)}\r\n\r\n`;
  const c = { closed: false };
  c.socket = net.connect(port, '127.0.0.1');
  c.socket.on('error', () => {});
  c.socket.on('close', () => { c.closed = true; });
  let i = 0;
  c.timer = setInterval(() => { if (!c.closed) c.socket.write(request[i++ % request.length]); }, 1000);
  c.stop = () => { clearInterval(c.timer); c.socket.destroy(); };
  return c;
}

// the server's log lines so far
const logLines = (server) => fs.readFileSync(server.log, 'utf8').split('\n').length;

const env = process.env.ASAN_OPTIONS ? { ...process.env, ASAN_OPTIONS: process.env.ASAN_OPTIONS + ':quarantine_size_mb=8' } : process.env;
const server = await startServer(ambient, src + '/scenes/beanie_passive.toml', work + '/cwd', ['--out', work + '/out', '--width', '640', '--height', '360'], env);
const port = Number(new URL(server.url).port), WS = '/ws?token=' + server.token;
const slow = [], deaf = [];
try {
  // warm up: a client for a while, then the memory before
  const warm = await wsConnect(port, WS);
  warm.socket.write(text('r 640 360 1'));
  await sleep(2000);
  warm.socket.destroy();
  await waitStatus(server, (s) => s.clients === 0);
  const rss0 = rssKb(server.proc.pid);

  // 64 slow connections: a normal page still gets in (the oldest slow one makes room)
  for (let i = 0; i < 64; i++) slow.push(slowClient(port, server.token));
  await sleep(2500);
  let ms = await pageAnswers(server);
  if (ms < 1000) ok(`64 slow connections: the page answers in ${ms} ms`);
  else fail('64 slow connections: the page does not answer within a second');
  let s = await status(server);
  ok(`(${s.connections} connections open, ${s.connections_evicted} made room, ${s.connections_refused} refused)`);
  await sleep(4000);  // past the 5 s header timeout: every slow one is gone
  const alive = slow.filter((c) => !c.closed).length;
  if (alive === 0) ok('every slow connection was closed by the header timeout or made room');
  else fail(`${alive} slow connections still open after 6.5 s`);
  slow.forEach((c) => c.stop());

  // 8 clients that never read while the picture changes (playing): each is closed once its
  // writes stall for the write timeout (10 s), and a new client gets a slot
  for (let i = 0; i < 8; i++) {
    const c = await wsConnect(port, WS);
    c.socket.write(text('r 640 360 1'));
    c.socket.pause();
    c.ping = setInterval(() => c.socket.write(text('p ' + Date.now() % 100000)), 5000);
    deaf.push(c);
  }
  s = await waitStatus(server, (x) => x.clients === 8, 5000);
  if (s.clients === 8) ok('8 clients that never read hold the 8 slots');
  const refused = await wsConnect(port, WS);
  if (refused.status === 503) ok('a 9th client gets 503 while they hold them');
  else fail('a 9th client got ' + refused.status);
  refused.socket.destroy();
  ms = await pageAnswers(server);
  if (ms < 1000) ok(`with every slot held the page answers in ${ms} ms`);
  else fail('with every slot held the page does not answer within a second');
  s = await waitStatus(server, (x) => x.clients_timed_out >= 8 && x.clients === 0, 40000);
  if (s.clients_timed_out >= 8 && s.clients === 0) ok(`the non-readers were closed (${s.clients_timed_out} timed out)`);
  else fail(`non-readers: ${s.clients_timed_out} timed out, ${s.clients} clients left`);
  const fresh = await wsConnect(port, WS);
  if (fresh.status === 101) ok('a new client gets a slot');
  else fail('a new client got ' + fresh.status);
  fresh.socket.destroy();
  deaf.forEach((c) => { clearInterval(c.ping); c.socket.destroy(); });

  // 10 000 edits of unique unknown 128-byte keys, from 5 clients at their allowed rate
  const lines0 = logLines(server);
  const editors = [];
  for (let i = 0; i < 5; i++) editors.push(await wsConnect(port, WS));
  for (let k = 0; k < 2000; k += 100) {
    for (const [i, c] of editors.entries()) {
      let batch = '';
      for (let j = k; j < k + 100; j++) batch += text(`e k${i}_${j}_${'x'.repeat(120)}`.slice(0, 128) + ' 1').toString('latin1');
      c.socket.write(Buffer.from(batch, 'latin1'));
    }
    await sleep(450);  // 100 in 0.45 s: under 250 a second
  }
  await sleep(2000);
  s = await status(server);
  const applied = s.events_applied;
  ms = await pageAnswers(server);
  if (ms < 1000) ok(`after 10 000 refused keys (${s.rate_dropped} over the rate) the page answers in ${ms} ms`);
  else fail('after 10 000 refused keys the page does not answer within a second');
  const lines = logLines(server) - lines0;
  if (lines < 1000) ok(`the refused edits logged ${lines} lines, within the clients' budget`);
  else fail(`the refused edits logged ${lines} lines`);
  if (applied > 5000) ok(`${applied} events applied`);
  else fail(`only ${applied} events applied: the edits did not reach the session`);
  editors.forEach((c) => c.socket.destroy());

  await waitStatus(server, (x) => x.clients === 0);
  await sleep(1000);
  const rss1 = rssKb(server.proc.pid);
  if (rss1 - rss0 <= RSS_GROWTH_KB) ok(`memory: RSS ${(rss0 / 1024).toFixed(1)} -> ${(rss1 / 1024).toFixed(1)} MB`);
  else fail(`RSS grew from ${(rss0 / 1024).toFixed(1)} to ${(rss1 / 1024).toFixed(1)} MB`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  slow.forEach((c) => c.stop());
  deaf.forEach((c) => { clearInterval(c.ping); c.socket.destroy(); });
  checkStopped(await stopServer(server));
}
if (!process.exitCode) console.log('all checks passed');
