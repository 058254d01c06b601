// `ambient serve` against a hostile web page, in Debian's chromium: a second local server
// serves an "attacker" page on another port, whose script tries the session's WebSocket
// (without the token, and with it as though it had leaked), a fetch of /status, a download
// from /files/, and the page itself in an iframe. All are refused, and the session's /status
// shows no client joined. Then DNS rebinding (a request whose Host is the attacker's name)
// gets 403 on every path. A control first: the session's own page, in the same browser,
// connects (so the checks would see a hole). Usage: node serve_hostile.mjs AMBIENT SOURCE_DIR WORK_DIR
import fs from 'node:fs';
import http from 'node:http';
import { checkStopped, fail, launchChromium, loadChromium, ok, sleep, startServer, status, stopServer, waitStatus } from './lib.mjs';

const [ambient, src, work] = process.argv.slice(2);
const chromium = await loadChromium();
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work + '/out', { recursive: true });
fs.writeFileSync(work + '/out/result.png', 'an export the attacker wants');

// the attacker's page: every attempt's outcome goes into window.results
function attackerPage(port, token) {
  const target = `127.0.0.1:${port}`;
  return `<!doctype html><title>attacker</title><body><script>
  window.results = {};
  const done = (name, value) => { window.results[name] = value; };
  function socket(name, url) {
    const ws = new WebSocket(url);
    const t = setTimeout(() => { done(name, 'no answer'); ws.close(); }, 5000);
    ws.onopen = () => { clearTimeout(t); done(name, 'open'); ws.send('e simulate.t_end 30'); };
    ws.onerror = () => { clearTimeout(t); if (!(name in window.results)) done(name, 'refused'); };
  }
  socket('ws_plain', 'ws://${target}/ws');
  socket('ws_leaked_token', 'ws://${target}/ws?token=${token}');
  async function get(name, path) {
    try { const r = await fetch('http://${target}' + path); done(name, 'read ' + r.status); }
    catch (e) { done(name, 'refused'); }
  }
  get('fetch_status', '/status?token=${token}');
  get('fetch_file', '/files/result.png?token=${token}');
  get('fetch_cookie', '/status');
  const frame = document.createElement('iframe');
  frame.src = 'http://${target}/?token=${token}';
  document.body.append(frame);
  </script></body>`;
}

// one GET with the given Host header; resolves to the status code
function getWithHost(port, path, host) {
  return new Promise((resolve) => {
    const req = http.request({ host: '127.0.0.1', port, path, headers: { Host: host } }, (res) => { res.resume(); resolve(res.statusCode); });
    req.on('error', () => resolve(0));
    req.end();
  });
}

const server = await startServer(ambient, src + '/scenes/beanie_passive.toml', work + '/cwd', ['--paused', '--out', work + '/out']);
const port = Number(new URL(server.url).port);
let attacker = null, browser = null;
try {
  attacker = http.createServer((req, res) => { res.setHeader('Content-Type', 'text/html'); res.end(attackerPage(port, server.token)); });
  await new Promise((r) => attacker.listen(0, '127.0.0.1', r));
  const evil = `http://127.0.0.1:${attacker.address().port}/`;
  browser = await launchChromium(chromium, work + '/chromium-profile', 800, 480);

  // the attacker's page first, with no session page open
  const page = await browser.newPage();
  await page.goto(evil);
  await page.waitForFunction(() => Object.keys(window.results).length >= 5, null, { timeout: 20000 });
  await sleep(2000);  // the iframe's page, had it loaded, would connect by now
  const results = await page.evaluate(() => window.results);
  for (const [name, outcome] of Object.entries(results)) {
    if (outcome === 'refused') ok(`the attacker's ${name}: refused`);
    else fail(`the attacker's ${name}: ${outcome}`);
  }
  let s = await status(server);
  if (s.clients === 0 && s.clients_joined === 0) ok('no client joined the session');
  else fail(`a client joined: ${s.clients} now, ${s.clients_joined} in all`);
  if (s.origin_refused >= 2) ok(`${s.origin_refused} requests refused for their Origin`);
  else fail(`only ${s.origin_refused} requests refused for their Origin`);
  if (s.edits['simulate.t_end'] === undefined) ok('the session was not edited');
  else fail('the attacker edited simulate.t_end');
  await page.close();

  // the control: the session's own page connects in the same browser
  const own = await browser.newPage();
  await own.goto(server.url);
  s = await waitStatus(server, (x) => x.clients === 1, 20000);
  if (s.clients === 1) ok('the session\'s own page connects (the control)');
  else fail('the session\'s own page did not connect: the refusals above prove nothing');
  const address = await own.evaluate(() => location.href);
  if (!address.includes('token=')) ok('the token left the address bar (' + address + ')');
  else fail('the token stayed in the address bar: ' + address);
  // after a reload the page connects with its cookie alone
  await own.reload();
  s = await waitStatus(server, (x) => x.clients === 1 && x.clients_joined === 2, 20000);
  if (s.clients_joined === 2) ok('reloaded, the page connects again with its cookie');
  else fail(`reloaded: ${s.clients_joined} clients joined in all, expected 2`);
  await own.close();

  // DNS rebinding: the attacker's name pointed at 127.0.0.1, on every path, token or not
  const t = '?token=' + server.token;
  const codes = [];
  for (const path of ['/', '/status' + t, '/frame.png' + t, '/files/result.png' + t, '/client.js', '/ws' + t])
    codes.push(await getWithHost(port, path, `evil.example:${port}`));
  if (codes.every((c) => c === 403)) ok('a foreign Host gets 403 on every path (DNS rebinding)');
  else fail('a foreign Host: ' + codes.join(' '));
  if (await getWithHost(port, '/status' + t, `localhost:${port}`) === 200) ok('Host localhost is served');
  else fail('Host localhost is not served');
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
  if (attacker) attacker.close();
  checkStopped(await stopServer(server));
}
if (!process.exitCode) console.log('all checks passed');
