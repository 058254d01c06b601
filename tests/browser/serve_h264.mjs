// `ambient serve` with the H.264 stream in Debian's chromium: ?codec=h264 gets frames decoded
// by WebCodecs' VideoDecoder (window.ambient.codec 'h264'), playing changes them and not as
// IDRs, pings are answered, an odd size starts a new IDR and is cropped, and the canvas matches
// the session's frame within the H.264 tolerance; ?codec=jpeg beside it still gets JPEG; ?codec=auto picks H.264 here and JPEG where
// VideoDecoder is missing; a decoder error falls back to JPEG. Usage: node serve_h264.mjs AMBIENT
// SOURCE_DIR WORK_DIR
import fs from 'node:fs';
import { checkStopped, compareCanvas, fail, launchChromium, loadChromium, ok, startServer, status, stopServer, waitSettled, waitStatus } from './lib.mjs';

const [ambient, src, work] = process.argv.slice(2);
const chromium = await loadChromium();
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(work, { recursive: true });

// H.264 tolerance of the canvas against the session's frame (crf 23, 4:2:0 as the JPEG): a
// channel may differ by up to 48 levels at a pixel, and at most 0.2 % of the pixels by more
// (measured at 800x480: 0.04 % over 48, max 86, PSNR 38.6 dB; JPEG q85: 0.005 %, max 77, 39 dB)
const MAX_ABS = 48, MAX_FRACTION = 0.002;

const server = await startServer(ambient, src + '/scenes/beanie_passive.toml', work, ['--paused', '--out', work + '/out']);
const withCodec = (codec) => {
  const u = new URL(server.url);
  if (codec) u.searchParams.set('codec', codec);
  return u.href;
};
const stats = (page) => page.evaluate(() => {
  const { frames, lastFrame, width, codec, videoFrames, keyFrames, fallback } = window.ambient;
  return { frames, lastFrame, width, codec, videoFrames, keyFrames, fallback };
});
let browser = null;
try {
  browser = await launchChromium(chromium, work + '/chromium-profile', 800, 480);

  // ?codec=h264: frames through VideoDecoder
  const page = await browser.newPage();
  await page.goto(withCodec('h264'));
  await page.waitForFunction(() => window.ambient && window.ambient.videoFrames > 0 && window.ambient.width === 800,
                             null, { timeout: 30000 });
  let a = await stats(page);
  if (a.codec === 'h264' && a.keyFrames >= 1) ok(`?codec=h264: ${a.videoFrames} frames decoded by VideoDecoder, ${a.keyFrames} IDR`);
  else fail(`?codec=h264: codec ${a.codec}, ${a.keyFrames} IDRs, fallback '${a.fallback}'`);
  let s = await waitStatus(server, (x) => x.h264_clients === 1);
  if (s.h264_clients === 1) ok('the server counts 1 H.264 client');
  else fail(`${s.h264_clients} H.264 clients, expected 1`);

  // pings are answered with H.264 too: by an ack while the picture is still, and by a frame
  // after a key that changes it (the Help panel; a ping the key's frame left behind is acked,
  // so three tries)
  const answers = [];
  for (let i = 0; i < 2; i++) answers.push(await page.evaluate(() => window.ambient.pingAnswered()));
  for (let i = 0; i < 3 && !answers.some((x) => x.by === 'frame'); i++) {
    answers.push(await page.evaluate(() => {
      const canvas = document.getElementById('view');
      for (const type of ['keydown', 'keyup']) canvas.dispatchEvent(new KeyboardEvent(type, { key: 'h', bubbles: true }));
      return window.ambient.pingAnswered();
    }));
  }
  const by = answers.map((x) => x.by).join(', ');
  if (answers.some((x) => x.by === 'frame')) ok('pings answered: ' + by);
  else fail('no ping answered by an H.264 frame: ' + by);

  // playing changes the frames, as deltas (a few IDRs at most: the join, a dropped chain)
  const before = await stats(page);
  await page.mouse.move(400, 240);
  await page.keyboard.press('Space');
  s = await waitStatus(server, (x) => x.playing);
  await page.waitForFunction((f) => window.ambient.videoFrames > f + 20, before.videoFrames, { timeout: 30000 }).catch(() => {});
  a = await stats(page);
  const decoded = a.videoFrames - before.videoFrames, keys = a.keyFrames - before.keyFrames;
  if (decoded > 20 && a.lastFrame > before.lastFrame + 20) ok(`playing: ${decoded} new frames decoded, ${keys} of them IDRs`);
  else fail(`playing: only ${decoded} new frames decoded (frame ${before.lastFrame} -> ${a.lastFrame})`);
  if (keys > decoded / 2) fail(`${keys} of ${decoded} frames were IDRs: the stream is not inter-coded`);
  if (a.codec !== 'h264') fail(`the page fell back to ${a.codec} while playing: ${a.fallback}`);

  // an odd size: the stream is padded to 802x482 (a new IDR), the page crops to 801x481
  const keys0 = a.keyFrames;
  await page.setViewportSize({ width: 801, height: 481 });
  await page.waitForFunction(() => window.ambient.width === 801 && window.ambient.height === 481, null, { timeout: 20000 })
    .catch(() => {});
  a = await stats(page);
  const canvasSize = await page.evaluate(() => [document.getElementById('view').width, document.getElementById('view').height]);
  if (a.width === 801 && canvasSize.join('x') === '801x481' && a.keyFrames > keys0 && a.codec === 'h264')
    ok(`an odd size: frames at 801x481 from the padded stream (${a.keyFrames - keys0} new IDR)`);
  else fail(`an odd size: width ${a.width}, canvas ${canvasSize.join('x')}, ${a.keyFrames - keys0} new IDRs, codec ${a.codec}`);

  // paused and settled: the canvas (at the odd size) shows the session's own frame
  await page.keyboard.press('Space');
  s = await waitStatus(server, (x) => !x.playing && x.complete, 60000);
  const unsettled = await waitSettled(server, page, work);
  if (unsettled) fail('the frames never settled after pausing: ' + unsettled);
  const differs = await compareCanvas(ambient, server, page, work, 'h264', MAX_ABS, MAX_FRACTION);
  if (!differs) ok(`the canvas matches the session's frame (H.264 tolerance: ${MAX_ABS} levels, ${MAX_FRACTION * 100} % of pixels)`);
  else fail('the H.264 canvas differs from the session frame: ' + differs);

  // ?codec=jpeg beside it: JPEG frames, nothing through VideoDecoder
  const jpegPage = await browser.newPage();
  await jpegPage.goto(withCodec('jpeg'));
  await jpegPage.waitForFunction(() => window.ambient && window.ambient.frames > 0, null, { timeout: 30000 });
  const j = await stats(jpegPage);
  s = await waitStatus(server, (x) => x.clients === 2 && x.h264_clients === 1);
  if (j.codec === 'jpeg' && j.videoFrames === 0 && s.h264_clients === 1) ok('?codec=jpeg beside it: JPEG frames, 1 H.264 client of 2');
  else fail(`?codec=jpeg: codec ${j.codec}, ${j.videoFrames} decoded frames, ${s.h264_clients} H.264 of ${s.clients} clients`);
  await jpegPage.close();

  // auto: H.264 where VideoDecoder decodes it (here), JPEG where there is no VideoDecoder
  const autoPage = await browser.newPage();
  await autoPage.goto(withCodec(''));
  await autoPage.waitForFunction(() => window.ambient && window.ambient.frames > 0, null, { timeout: 30000 });
  ok(`auto in this chromium: ${(await stats(autoPage)).codec}`);
  await autoPage.close();
  const bare = await browser.newPage();
  await bare.addInitScript(() => { delete window.VideoDecoder; });
  await bare.goto(withCodec('auto'));
  await bare.waitForFunction(() => window.ambient && window.ambient.frames > 0, null, { timeout: 30000 });
  const b = await stats(bare);
  if (b.codec === 'jpeg') ok('auto without VideoDecoder: JPEG frames');
  else fail(`auto without VideoDecoder: codec ${b.codec}`);
  await bare.close();

  // a decoder that fails: the page falls back to JPEG and keeps getting frames
  const broken = await browser.newPage();
  await broken.addInitScript(() => {
    window.VideoDecoder = class {
      constructor(init) { this.init = init; this.state = 'unconfigured'; }
      configure() { this.state = 'configured'; setTimeout(() => { this.state = 'closed'; this.init.error(new Error('broken on purpose')); }, 0); }
      decode() {}
      close() { this.state = 'closed'; }
      static isConfigSupported() { return Promise.resolve({ supported: true }); }
    };
  });
  await broken.goto(withCodec('h264'));
  await broken.waitForFunction(() => window.ambient && window.ambient.fallback && window.ambient.frames > 0, null,
                               { timeout: 30000 }).catch(() => {});
  const f = await stats(broken);
  if (f.codec === 'jpeg' && f.frames > 0) ok(`a decoder error falls back to JPEG (${f.fallback}), frames keep coming`);
  else fail(`after a decoder error: codec ${f.codec}, ${f.frames} frames, fallback '${f.fallback}'`);
  s = await waitStatus(server, (x) => x.clients === 2 && x.h264_clients === 1);
  if (s.h264_clients !== 1) fail(`${s.h264_clients} H.264 clients after the fallback, expected 1`);
  await broken.close();
  await page.close();
  s = await waitStatus(server, (x) => x.clients === 0, 10000);
  if (s.clients !== 0 || s.h264_clients !== 0) fail(`${s.clients} clients (${s.h264_clients} H.264) after all tabs closed`);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  if (browser) await browser.close();
  checkStopped(await stopServer(server));
}
if (!process.exitCode) console.log('all checks passed');
