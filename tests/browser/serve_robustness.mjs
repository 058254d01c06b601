// `ambient serve` under abuse, from raw sockets: garbage bytes, oversized HTTP, truncated and
// huge WebSocket messages, unknown and binary messages, a flood of input events, many connects
// and disconnects, more clients than allowed, an H.264 client that stops reading. After each
// the server is up and answers; at the end its memory is about where it started, nothing was
// written outside its output directory, and a fresh client still gets frames. A non-local bind (127.0.0.2) without the token refuses
// the page and the socket (403); SIGINT stops it within a second.
// Usage: node serve_robustness.mjs AMBIENT SOURCE_DIR WORK_DIR
import fs from 'node:fs';
import net from 'node:net';
import crypto from 'node:crypto';
import { checkStopped, fail, ok, rssKb, sleep, startServer, status, stopServer, waitStatus } from './lib.mjs';
import { wsConnect, frame, text } from './ws_raw.mjs';

const [ambient, src, work] = process.argv.slice(2);
fs.rmSync(work, { recursive: true, force: true });
const cwd = work + '/cwd', out = work + '/out';
fs.mkdirSync(cwd, { recursive: true });
const scene = src + '/scenes/beanie_passive.toml';
const RSS_GROWTH_KB = 40 * 1024;  // allowed growth over the whole abuse (allocator slack)

// bytes to the port on a fresh connection, then wait for the server to close it (or 2 s)
function rawSend(port, bytes, host = '127.0.0.1') {
  return new Promise((resolve) => {
    const s = net.connect(port, host, () => s.write(bytes));
    let reply = '';
    s.on('data', (d) => { reply += d.toString('latin1'); });
    s.on('error', () => {});
    s.on('close', () => resolve(reply));
    setTimeout(() => { s.destroy(); resolve(reply); }, 2000);
  });
}

// the server answers /status within 2 s
async function responsive(server, what) {
  const t0 = Date.now();
  try {
    const s = await Promise.race([status(server), sleep(2000).then(() => null)]);
    if (s) return ok(`${what}: the server answers (${Date.now() - t0} ms)`), s;
  } catch (e) { /* below */ }
  fail(`${what}: the server does not answer`);
  return null;
}

// a client that waits for its first binary frame (the JPEG after a 16-byte header)
async function getsAFrame(port, ms = 10000) {
  const c = await wsConnect(port, WS);
  if (c.status !== 101) return false;
  c.socket.write(text('r 320 200 1'));
  const t0 = Date.now();
  while (Date.now() - t0 < ms && !c.messages.some((m) => m.opcode === 2)) await sleep(50);
  const f = c.messages.find((m) => m.opcode === 2);
  c.socket.destroy();
  return f && f.data[12] === 0 && f.data[16] === 0xff && f.data[17] === 0xd8;  // kind JPEG, its SOI marker
}

// under AddressSanitizer (scripts/test --sanitize) freed memory waits in a quarantine of 256 MB
// before it is reused, which would read as growth: the server gets a small one, so the same
// allowance holds
const env = process.env.ASAN_OPTIONS ? { ...process.env, ASAN_OPTIONS: process.env.ASAN_OPTIONS + ':quarantine_size_mb=8' } : process.env;
const server = await startServer(ambient, scene, cwd, ['--out', out], env);
const port = Number(new URL(server.url).port);
const WS = '/ws?token=' + server.token;  // the socket's path with the token, as scripts give it
const HOST = `Host: 127.0.0.1:${port}\r\n`;
try {
  // warm up: one client for a while (fonts, buffers), then the memory before
  if (await getsAFrame(port)) ok('a client gets JPEG frames');
  else fail('no frame for a fresh client');
  await waitStatus(server, (s) => s.clients === 0);
  const rss0 = rssKb(server.proc.pid);

  // garbage on the TCP port: random bytes, a header over the limit, a body over the limit
  for (let i = 0; i < 10; i++) await rawSend(port, crypto.randomBytes(1000 + i * 5000));
  await rawSend(port, 'GET / HTTP/1.1\r\n' + HOST + 'X-Big: ' + 'a'.repeat(20000) + '\r\n\r\n');
  const body = await rawSend(port, 'POST /?token=' + server.token + ' HTTP/1.1\r\n' + HOST + 'Content-Length: 100000\r\n\r\n' + 'b'.repeat(100000));
  if (body.includes('200 OK')) fail('a 100 kB body was accepted');
  await responsive(server, 'garbage bytes and oversized requests');
  const traversal = await rawSend(port, `GET /files/../serve.log?token=${server.token} HTTP/1.1\r\n${HOST}Connection: close\r\n\r\n`);
  const encoded = await rawSend(port, `GET /files/%2e%2e%2fcwd.log?token=${server.token} HTTP/1.1\r\n${HOST}Connection: close\r\n\r\n`);
  if (traversal.startsWith('HTTP/1.1 404') && encoded.startsWith('HTTP/1.1 404')) ok('downloads never leave the output directory (404)');
  else fail('a download path left the output directory: ' + traversal.slice(0, 40) + ' / ' + encoded.slice(0, 40));

  // WebSocket abuse on one connection that must survive it: unknown types, binary, a message
  // over 4 KiB (dropped), then a ping it still answers
  let before = await status(server);
  const c = await wsConnect(port, WS);
  if (c.status !== 101) fail('no WebSocket upgrade: ' + c.status);
  for (const m of ['zz 1 2', 'q', '', 'm 1', 'k NoSuchKey 1', 'r 99999 99999 1', 'e ../x 1', '\u0000\u0001'])
    c.socket.write(text(m));
  c.socket.write(frame(2, crypto.randomBytes(300)));
  c.socket.write(text('e beanie.1.phi ' + '9'.repeat(8000)));
  c.socket.write(text('p 7'));
  const t0 = Date.now();
  while (Date.now() - t0 < 5000 && !c.messages.some((m) => m.opcode === 1 && /"ack","id":7|"id":7/.test(m.data.toString()))
         && !c.messages.some((m) => m.opcode === 2 && m.data.readUInt32LE(4) === 7)) await sleep(50);
  const answered = c.messages.some((m) => (m.opcode === 1 && m.data.toString().includes('"id":7')) ||
                                          (m.opcode === 2 && m.data.readUInt32LE(4) === 7));
  let after = await status(server);
  if (answered && !c.closed) ok(`bad messages dropped (${after.refused - before.refused} refused), the connection lives on`);
  else fail(`after bad messages: answered ${answered}, closed ${c.closed}, refused ${after.refused - before.refused}`);

  // a flood of input events: the excess is dropped, the server keeps answering
  before = after;
  let flood = '';
  for (let i = 0; i < 5000; i++) flood += text('m ' + (i % 600) + ' ' + (i % 300)).toString('latin1');
  c.socket.write(Buffer.from(flood, 'latin1'));
  const during = await responsive(server, 'a flood of 5000 input events');
  await sleep(1000);
  after = await status(server);
  if (after.rate_dropped > before.rate_dropped) ok(`the flood was rate-limited (${after.rate_dropped - before.rate_dropped} events dropped)`);
  else fail('no event of the flood was dropped');
  c.socket.destroy();

  // truncated, huge and invalid WebSocket messages: that connection goes, the server stays
  const t = await wsConnect(port, WS);
  t.socket.write(frame(1, 'm 1 2', { claim: 1000 }).subarray(0, 20));
  t.socket.destroy();
  const h = await wsConnect(port, WS);
  h.socket.write(frame(1, Buffer.alloc(100000, 0x61), { claim: 100000 }));
  const ht0 = Date.now();
  while (!h.closed && Date.now() - ht0 < 5000) await sleep(50);
  if (h.closed) ok('a 100 kB WebSocket message closes that connection');
  else fail('a 100 kB WebSocket message was read');
  h.socket.destroy();
  const utf = await wsConnect(port, WS);
  utf.socket.write(frame(1, Buffer.from([0xff, 0xfe, 0x80])));  // a text frame that is no UTF-8
  await sleep(300);
  if (utf.closed) ok('a text frame that is not UTF-8 closes that connection (RFC 6455)');
  utf.socket.destroy();
  const lie = await wsConnect(port, WS);
  lie.socket.write(frame(1, 'x', { claim: 2 ** 40 }).subarray(0, 14));
  await sleep(300);
  lie.socket.destroy();
  await responsive(server, 'truncated and huge WebSocket messages');

  // many connects and disconnects, and more clients at once than allowed
  for (let i = 0; i < 150; i++) {
    const x = await wsConnect(port, WS);
    if (i % 3 === 0) x.socket.write(text('m 10 10'));
    x.socket.destroy();
  }
  const many = [];
  for (let i = 0; i < 12; i++) many.push(await wsConnect(port, WS));
  await sleep(500);
  const upgraded = many.filter((x) => x.status === 101 && !x.closed).length;
  const refused = many.filter((x) => x.status === 503).length;
  if (upgraded <= 8 && refused >= 4) ok(`12 clients at once: ${upgraded} served, ${refused} refused (503)`);
  else fail(`12 clients at once: ${upgraded} served, ${refused} refused`);
  many.forEach((x) => x.socket.destroy());
  const s = await waitStatus(server, (st) => st.clients === 0, 10000);
  if (s.clients === 0) ok('every vanished client was cleaned up (0 clients)');
  else fail(`${s.clients} clients left after all disconnected`);

  // an H.264 client that stops reading while the picture keeps changing (the Help panel on and
  // off): its chain fills and is dropped, and an IDR is asked for; reading again, it gets an
  // IDR after what was already on its way
  const slow = await wsConnect(port, WS);
  slow.socket.write(text('r 640 360 1'));
  slow.socket.write(text('c h264'));
  await sleep(500);
  slow.socket.pause();
  const toggle = setInterval(() => { slow.socket.write(text('k H 1')); slow.socket.write(text('k H 0')); }, 40);
  let st = await waitStatus(server, (x) => x.key_requests > 0, 30000);
  clearInterval(toggle);
  const seen = slow.messages.length;
  slow.socket.resume();
  await sleep(3000);
  const kinds = slow.messages.slice(seen).filter((m) => m.opcode === 2).map((m) => m.data[12]);
  if (st.key_requests > 0 && kinds.includes(2)) ok(`a stalled H.264 client: ${st.key_requests} IDR asked for, an IDR among the ${kinds.length} frames after`);
  else fail(`a stalled H.264 client: ${st.key_requests} IDRs asked for, frame kinds after it read again: ${kinds.join(' ')}`);
  slow.socket.destroy();
  st = await waitStatus(server, (x) => x.h264_clients === 0, 10000);
  if (st.h264_clients !== 0) fail(`${st.h264_clients} H.264 clients after it left`);

  // names of --out: one with a space and a Greek letter downloads (percent-decoded); one that
  // is not UTF-8 is left out of the list (one log line), and the list still reaches the page
  fs.writeFileSync(out + '/run 2 \u03c6.png', 'png');
  fs.writeFileSync(Buffer.concat([Buffer.from(out + '/latin1-'), Buffer.from([0xe9]), Buffer.from('.png')]), 'png');
  const lister = await wsConnect(port, WS);
  const lt0 = Date.now();
  const listed = () => lister.messages.filter((m) => m.opcode === 1).map((m) => m.data.toString()).find((t) => t.includes('run 2'));
  while (!listed() && Date.now() - lt0 < 5000) await sleep(100);
  let names = [];
  try { names = JSON.parse(listed()).files.map((f) => f.name); } catch (e) { /* below */ }
  if (names.includes('run 2 \u03c6.png') && !names.some((n) => n.startsWith('latin1-')) && !lister.closed)
    ok(`the page's list: ${names.join(', ')} (the name that is not UTF-8 left out)`);
  else fail(`the page's list: ${JSON.stringify(names)}, closed ${lister.closed}`);
  lister.socket.destroy();
  const dl = await fetch(server.base + '/files/run%202%20%CF%86.png?token=' + server.token);
  if (dl.status === 200 && /filename\*=UTF-8''run%202%20%CF%86\.png/.test(dl.headers.get('content-disposition')))
    ok('a name with a space and a Greek letter downloads, named as it is');
  else fail(`download of 'run 2 \u03c6.png': ${dl.status} ${dl.headers.get('content-disposition')}`);
  const skippedLines = fs.readFileSync(server.log, 'utf8').split('\n').filter((l) => l.includes('not offered for download')).length;
  if (skippedLines === 1) ok('the name that is not UTF-8: one log line');
  else fail(`the name that is not UTF-8: ${skippedLines} log lines`);

  // still serving, memory flat, nothing outside the output directory
  if (await getsAFrame(port)) ok('after all that a fresh client gets frames');
  else fail('no frame for a fresh client after the abuse');
  await waitStatus(server, (st) => st.clients === 0);
  await sleep(500);
  const rss1 = rssKb(server.proc.pid);
  if (rss1 - rss0 <= RSS_GROWTH_KB) ok(`memory flat: RSS ${(rss0 / 1024).toFixed(0)} -> ${(rss1 / 1024).toFixed(0)} MB`);
  else fail(`RSS grew from ${(rss0 / 1024).toFixed(0)} to ${(rss1 / 1024).toFixed(0)} MB`);
  const written = fs.readdirSync(cwd);
  if (written.length === 0) ok('nothing written outside the output directory');
  else fail('written outside the output directory: ' + written.join(', '));
} catch (e) {
  fail(e.stack || String(e));
} finally {
  checkStopped(await stopServer(server));
}

// a non-local bind: the token, or 403 for the page and the socket
const exposed = await startServer(ambient, scene, work + '/cwd2', ['--bind', '127.0.0.2', '--out', out]);
try {
  const u = new URL(exposed.url);
  if (!exposed.token || exposed.token.length < 16) fail('no token in the URL of a non-local bind: ' + exposed.url);
  const page = await fetch(u.origin + '/');
  const sock = await wsConnect(Number(u.port), '/ws', '127.0.0.2');
  const wrong = await fetch(u.origin + '/status?token=' + 'x'.repeat(32));
  const right = await fetch(exposed.url);
  sock.socket.destroy();
  if (page.status === 403 && sock.status === 403 && wrong.status === 403) ok('--bind 127.0.0.2 without the token: 403 for the page, the socket and a wrong token');
  else fail(`without the token: page ${page.status}, socket ${sock.status}, wrong token ${wrong.status}`);
  if (right.status === 200) ok('with the token in the URL the page loads');
  else fail('with the token: ' + right.status);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  checkStopped(await stopServer(exposed, 'SIGINT'), 'SIGINT');
}
if (!process.exitCode) console.log('all checks passed');
