// The HTML report of `ambient snapshot check` in Debian's chromium (playwright-core), opened
// from the file system: a failing case shows its expected, actual and diff images (a screenshot
// is kept), listed before the passing one; the toggle flips the picture from expected to
// actual (pixels compared with the PNGs by `ambient compare`) and the slider blends.
// Usage: node snapshot_report.mjs AMBIENT SOURCE_DIR WORK_DIR
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { fail, launchChromium, loadChromium, ok } from './lib.mjs';

const [ambient, src, work] = process.argv.slice(2);
const chromium = await loadChromium();
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

// two small cases: goldens written, then one override changed so that it fails
const manifest = work + '/snapshots.toml';
const write = (m) => fs.writeFileSync(manifest, `[snapshot]
dir = "golden"
[[case]]
name = "steady"
scene = "${src}/scenes/beanie_passive.toml"
at = 2
width = 160
height = 90
[[case]]
name = "changed"
scene = "${src}/scenes/beanie_passive.toml"
at = 8
width = 160
height = 90
set = ["platform.M=${m}"]
`);
write(2);
execFileSync(ambient, ['snapshot', 'update', manifest], { cwd: work });
write(4);
const check = spawnSync(ambient, ['snapshot', 'check', manifest, '--report', work + '/report'], { cwd: work });
if (check.status === 1) ok('check fails with exit 1');
else fail(`check exited ${check.status}: ${check.stdout}${check.stderr}`);

// pixels of a screenshot against a PNG, as `ambient compare` judges them (exit 0: match)
const matches = (png, ref) => spawnSync(ambient, ['compare', ref, png, '--max-abs', '8', '--max-fraction', '0.01']).status === 0;

let browser = null;
try {
  browser = await launchChromium(chromium, work + '/chromium-profile', 1200, 900);
  const page = await browser.newPage();
  await page.goto('file://' + work + '/report/index.html');
  await page.waitForLoadState('load');

  // the failing case comes first, with its three images loaded
  const first = await page.evaluate(() => document.querySelector('section.case').id);
  if (first === 'case-changed') ok('the failing case is listed first');
  else fail('the first case is ' + first);
  const loaded = await page.evaluate(() => ['expected', 'actual', 'diff'].map((r) => {
    const img = document.querySelector('#case-changed .images img.' + r);
    return img && img.complete && img.naturalWidth === 160 && img.naturalHeight === 90;
  }));
  if (loaded.every(Boolean)) ok('expected, actual and diff images of 160x90 are shown');
  else fail('images loaded: ' + JSON.stringify(loaded));
  await page.locator('#case-changed').screenshot({ path: work + '/failing_case.png' });
  ok('screenshot of the failing case: ' + work + '/failing_case.png');
  const boxes = await page.evaluate(() => [...document.querySelectorAll('#case-changed .images img')].map((i) => i.getBoundingClientRect().top));
  if (boxes.length === 3 && Math.max(...boxes) - Math.min(...boxes) < 2) ok('the three images are side by side');
  else fail('image tops: ' + JSON.stringify(boxes));

  // the flip shows the expected picture, then the actual one after the toggle
  // the picture's own 160x90 pixels, at whole-pixel coordinates
  const r = await page.evaluate(() => { const b = document.querySelector('#case-changed img.under').getBoundingClientRect(); return { x: b.x, y: b.y }; });
  const clip = { x: Math.round(r.x), y: Math.round(r.y), width: 160, height: 90 };
  const stack = { screenshot: (o) => page.screenshot({ ...o, clip }) };
  const state = () => page.evaluate(() => document.querySelector('#case-changed .flip').dataset.showing);
  await stack.screenshot({ path: work + '/flip_before.png' });
  const golden = work + '/golden/changed.png', actual = work + '/report/changed.actual.png';
  if ((await state()) === 'expected' && matches(work + '/flip_before.png', golden) && !matches(work + '/flip_before.png', actual))
    ok('before the toggle the flip shows the expected picture');
  else fail('before the toggle: state ' + (await state()) + ', pixels do not match the golden');
  await page.click('#case-changed button.toggle');
  await stack.screenshot({ path: work + '/flip_after.png' });
  if ((await state()) === 'actual' && matches(work + '/flip_after.png', actual) && !matches(work + '/flip_after.png', golden))
    ok('after the toggle the flip shows the actual picture');
  else fail('after the toggle: state ' + (await state()) + ', pixels do not match the actual image');

  // the slider blends: half way, neither picture alone
  await page.evaluate(() => {
    const slider = document.querySelector('#case-changed input.blend');
    slider.value = 50;
    slider.dispatchEvent(new Event('input', { bubbles: true }));
  });
  const opacity = await page.evaluate(() => getComputedStyle(document.querySelector('#case-changed img.over')).opacity);
  if ((await state()) === 'blend' && Number(opacity) === 0.5) ok('the slider at 50 blends the two (opacity 0.5)');
  else fail(`slider: state ${await state()}, opacity ${opacity}`);
} catch (e) {
  fail(String(e.stack || e));
} finally {
  if (browser) await browser.close();
}
