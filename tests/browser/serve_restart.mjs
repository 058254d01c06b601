// `ambient serve`'s page when its server goes and another comes on the same port, in Debian's
// chromium: the page dims its picture and says the server is gone (no live-looking panels);
// a restarted server on that port (the same token, from a file) is a new session, and the page
// says so instead of showing it as if it were the same. Also: a closed tab is no error in the
// log, and the favicon request is no 404.
// Usage: node serve_restart.mjs AMBIENT SOURCE_DIR WORK_DIR
import fs from 'node:fs';
import { checkStopped, fail, launchChromium, loadChromium, ok, sleep, startServer, status, stopServer, waitStatus, withToken } from './lib.mjs';

const [ambient, src, work] = process.argv.slice(2);
const chromium = await loadChromium();
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });
fs.writeFileSync(work + '/token', 'restart-test-token-0123\n');
const args = ['--paused', '--out', work + '/out', '--token-file', work + '/token'];
const scene = src + '/scenes/beanie_passive.toml';

let a = await startServer(ambient, scene, work + '/a', args), b = null, browser = null;
try {
  const favicon = await fetch(withToken(a, '/favicon.ico'));
  if (favicon.status === 204) ok('the favicon request gets 204, not 404');
  else fail('the favicon request got ' + favicon.status);
  browser = await launchChromium(chromium, work + '/chromium-profile', 800, 480);
  const page = await browser.newPage();
  await page.goto(a.url);
  await page.waitForFunction(() => window.ambient && window.ambient.frames > 0, null, { timeout: 30000 });
  const port = new URL(a.url).port;

  // the server goes: the page dims and says so
  const stopped = await stopServer(a);
  if (stopped.code === 143) ok(`the first server stopped (exit 143, ${stopped.ms} ms)`);
  else fail(`the first server stopped with ${stopped.code} ${stopped.signal || ''} after ${stopped.ms} ms`);
  await page.waitForFunction(() => document.body.classList.contains('offline'), null, { timeout: 10000 }).catch(() => {});
  const gone = await page.evaluate(() => ({ offline: document.body.classList.contains('offline'),
                                             text: document.getElementById('state').textContent,
                                             hidden: document.getElementById('state').hidden }));
  if (gone.offline && /server is gone/.test(gone.text) && !gone.hidden) ok(`the server stopped: the page dims and says "${gone.text.slice(0, 40)}…"`);
  else fail('the server stopped, the page shows ' + JSON.stringify(gone));

  // another server on the port, the same token: a new session, not shown as the old one
  b = await startServer(ambient, scene, work + '/b', [...args, '--port', port]);
  await page.waitForFunction(() => window.ambient.stale, null, { timeout: 20000 }).catch(() => {});
  const restarted = await page.evaluate(() => ({ stale: window.ambient.stale, text: document.getElementById('state').textContent,
                                                  offline: document.body.classList.contains('offline') }));
  if (restarted.stale && restarted.offline && /new session/.test(restarted.text)) ok('a restarted server: the page says it is a new session');
  else fail('a restarted server: ' + JSON.stringify(restarted));
  const s = await waitStatus(b, (x) => x.clients === 0, 10000);
  if (s.clients === 0) ok('the page left the new session alone (0 clients)');
  else fail(`${s.clients} clients on the new server`);
  await page.close();
  await sleep(500);
  const log = fs.readFileSync(a.log, 'utf8') + fs.readFileSync(b.log, 'utf8');
  if (!/reset by peer|Broken pipe|not connected/.test(log)) ok('closed tabs and lost servers log no errors');
  else fail('the log calls an ordinary leave an error: ' + log.match(/.*(reset by peer|Broken pipe|not connected).*/)[0]);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
  if (a) await stopServer(a);
  if (b) checkStopped(await stopServer(b));
}
if (!process.exitCode) console.log('all checks passed');
