// ambient serve's page: shows the session's frames on a canvas at the viewport's size times
// the device pixel ratio, and sends the mouse, wheel, keys and text back as one-line messages
// (src/web/messages.h). Frames come as JPEG or, where the browser decodes it with WebCodecs,
// as an H.264 stream (?codec=jpeg|h264|auto, default auto). No build step, no library.
'use strict';
(() => {
  const canvas = document.getElementById('view');
  const ctx = canvas.getContext('2d');
  const stateEl = document.getElementById('state');
  const filesEl = document.getElementById('files');
  // the access token came in the URL; the server gave it back as a cookie (HttpOnly, so no
  // script reads it), which the socket and the downloads carry: it leaves the address bar,
  // the history and the bookmarks
  const query = new URLSearchParams(location.search);
  if (query.has('token')) {
    query.delete('token');
    history.replaceState(null, '', location.pathname + (query.toString() ? '?' + query : '') + location.hash);
  }

  // what tests and the benchmark read (window.ambient)
  // (codec: 'jpeg' or 'h264', the frames in use; videoFrames: those VideoDecoder gave)
  const stats = { frames: 0, lastFrame: 0, width: 0, height: 0, ack: 0, connected: false, client: 0, files: [], stale: false,
                  codec: '', videoFrames: 0, keyFrames: 0, fallback: '' };
  window.ambient = stats;

  // pings waiting for their answer: a frame drawn on the canvas, or an ack when the picture
  // did not change (benchmarks measure input to picture with these)
  let waiting = [];
  // (arrived: when the answering message came, ms of performance.now())
  function answer(ack, by, arrived) {
    if (ack > stats.ack) stats.ack = ack;
    const now = performance.now();
    waiting = waiting.filter((w) => (w.id <= ack ? (w.resolve({ by, ms: now - w.t0, arrived_ms: arrived - w.t0 }), false) : true));
  }

  let ws = null;
  const send = (m) => { if (ws && ws.readyState === 1) ws.send(m); };

  // --- the canvas follows the viewport (times devicePixelRatio)
  let sentSize = '';
  function resize() {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(16, Math.min(4096, Math.round(canvas.clientWidth * dpr)));
    const h = Math.max(16, Math.min(4096, Math.round(canvas.clientHeight * dpr)));
    const size = w + ' ' + h + ' ' + dpr.toFixed(3);
    if (size === sentSize) return;
    sentSize = size;
    send('r ' + size);
  }
  window.addEventListener('resize', resize);

  // --- frames: 16-byte header (frame number, ping answered, width, height, kind: 0 JPEG,
  // 1 H.264, 2 H.264 IDR; src/web/ws_client.h), then the JPEG or the H.264 access unit
  function frame(buffer, arrived = performance.now()) {
    const head = new DataView(buffer, 0, 16);
    const f = { number: head.getUint32(0, true), ack: head.getUint32(4, true), w: head.getUint16(8, true),
                h: head.getUint16(10, true), kind: head.getUint8(12), arrived };
    if (f.kind === 0) jpeg(buffer, f);
    else if (stats.codec === 'h264') h264(new Uint8Array(buffer, 16), f);
  }
  // a picture on the canvas: its size, the counts, the pings it answers
  function drawn(image, f, sw, sh) {
    if (canvas.width !== f.w || canvas.height !== f.h) { canvas.width = f.w; canvas.height = f.h; }
    ctx.drawImage(image, 0, 0, sw, sh, 0, 0, sw, sh);
    stats.frames++; stats.lastFrame = f.number; stats.width = f.w; stats.height = f.h;
    answer(f.ack, 'frame', f.arrived);
  }

  // JPEG: decoded one at a time, the newest waiting wins
  let decoding = false, pending = null;
  function jpeg(buffer, f) {
    if (decoding) { pending = { buffer, f }; return; }
    decoding = true;
    createImageBitmap(new Blob([new Uint8Array(buffer, 16)], { type: 'image/jpeg' })).then((bitmap) => {
      drawn(bitmap, f, f.w, f.h);
      bitmap.close();
    }).catch(() => {}).finally(() => {
      decoding = false;
      if (pending) { const p = pending; pending = null; jpeg(p.buffer, p.f); }
    });
  }

  // H.264: every frame in order through one VideoDecoder (annexb: no description), configured
  // at each IDR from its SPS; the server sends nothing it could not decode (a lost frame means
  // a wait for the next IDR there). A decoder error falls back to JPEG.
  let decoder = null, decoderCodec = '';
  const inFlight = new Map();  // frame number (the chunk's timestamp) -> its header
  function h264(data, f) {
    if (f.kind === 2) {
      stats.keyFrames++;
      const codec = spsCodec(data);
      if (codec && (!decoder || codec !== decoderCodec)) configure(codec);
    }
    if (!decoder || decoder.state !== 'configured') return;  // waits for an IDR
    inFlight.set(f.number, f);
    decoder.decode(new EncodedVideoChunk({ type: f.kind === 2 ? 'key' : 'delta', timestamp: f.number, data }));
  }
  function configure(codec) {
    if (decoder && decoder.state !== 'closed') decoder.close();
    decoderCodec = codec;
    decoder = new VideoDecoder({
      output: (vf) => {
        const f = inFlight.get(vf.timestamp);
        inFlight.delete(vf.timestamp);
        // the stream's size is even: the picture is its top-left corner
        if (f && stats.codec === 'h264') { stats.videoFrames++; drawn(vf, f, f.w, f.h); }
        vf.close();
      },
      error: (e) => fallback('VideoDecoder: ' + e.message),
    });
    try {
      decoder.configure({ codec, optimizeForLatency: true, hardwareAcceleration: 'no-preference' });
    } catch (e) {
      fallback('VideoDecoder.configure: ' + e.message);
    }
  }
  // 'avc1.PPCCLL' from the first SPS (NAL type 7) of an access unit: profile, constraints, level
  function spsCodec(d) {
    const hex = (b) => b.toString(16).padStart(2, '0');
    for (let i = 0; i + 6 < d.length; i++) {
      if (d[i] === 0 && d[i + 1] === 0 && d[i + 2] === 1 && (d[i + 3] & 31) === 7)
        return 'avc1.' + hex(d[i + 4]) + hex(d[i + 5]) + hex(d[i + 6]);
    }
    return '';
  }
  function fallback(why) {
    if (stats.codec !== 'h264') return;
    stats.codec = 'jpeg';
    stats.fallback = why;
    console.warn('ambient: H.264 failed, frames as JPEG from now on (' + why + ')');
    if (decoder && decoder.state !== 'closed') decoder.close();
    decoder = null;
    inFlight.clear();
    send('c jpeg');
  }

  // the codec this page asks for: H.264 where WebCodecs decodes the stream's profile (x264's
  // superfast preset codes High profile), else JPEG; ?codec=h264 skips the check
  async function chooseCodec() {
    const wanted = (new URLSearchParams(location.search).get('codec') || 'auto').toLowerCase();
    if (wanted === 'jpeg' || typeof VideoDecoder === 'undefined') return 'jpeg';
    if (wanted === 'h264') return 'h264';
    try {
      return (await VideoDecoder.isConfigSupported({ codec: 'avc1.640028', optimizeForLatency: true })).supported ? 'h264' : 'jpeg';
    } catch (e) {
      return 'jpeg';
    }
  }

  function notice(json) {
    let m;
    try { m = JSON.parse(json); } catch (e) { return; }
    if (m.type === 'hello') hello(m);
    else if (m.type === 'ack') answer(m.id, 'ack', performance.now());
    else if (m.type === 'edit' && !m.ok) stateEl.textContent = m.key + ': ' + m.error;
    else if (m.type === 'files') showFiles(m.files);
  }

  // --- the session this page shows: a reconnect to a restarted server (a new session, maybe
  // another scene) is not shown as if it were the same; the page says so and stays still
  let sessionId = '';
  function hello(m) {
    stats.client = m.client;
    if (!sessionId) sessionId = m.session;
    if (m.session === sessionId) return;
    stats.stale = true; stats.connected = false;
    document.body.classList.add('offline');
    stateEl.textContent = 'the server was restarted: this is a new session. Reload the page to see it.';
    ws.onclose = null;
    ws.close();
  }

  // --- downloads: the output directory's files; a new or rewritten one is offered first
  let known = null;
  function showFiles(files) {
    const fresh = known ? files.filter((f) => !known.some((k) => k.name === f.name && k.mtime === f.mtime)) : [];
    known = files;
    stats.files = files.map((f) => f.name);
    filesEl.replaceChildren();
    filesEl.hidden = files.length === 0;
    const list = fresh.length ? fresh : files.slice(-3);
    if (fresh.length) filesEl.append('new: ');
    else if (files.length) filesEl.append('downloads: ');
    list.forEach((f, i) => {
      const a = document.createElement('a');
      a.href = 'files/' + encodeURIComponent(f.name);
      a.download = f.name;
      a.textContent = f.name;
      if (i) filesEl.append(' · ');
      filesEl.append(a);
    });
  }

  // --- input: positions in the frame's pixels
  function at(e) {
    const r = canvas.getBoundingClientRect();
    const sx = (canvas.width || 1) / (r.width || 1), sy = (canvas.height || 1) / (r.height || 1);
    return ((e.clientX - r.left) * sx).toFixed(1) + ' ' + ((e.clientY - r.top) * sy).toFixed(1);
  }
  let mods = '0 0 0 0';
  function modifiers(e) {
    const m = [e.ctrlKey, e.shiftKey, e.altKey, e.metaKey].map((b) => (b ? 1 : 0)).join(' ');
    if (m !== mods) { mods = m; send('o ' + m); }
  }
  const buttonOf = (b) => (b === 2 ? 1 : b === 1 ? 2 : 0);
  canvas.addEventListener('mousemove', (e) => send('m ' + at(e)));
  canvas.addEventListener('mousedown', (e) => {
    canvas.focus(); modifiers(e); send('m ' + at(e)); send('b ' + buttonOf(e.button) + ' 1'); e.preventDefault();
  });
  window.addEventListener('mouseup', (e) => { modifiers(e); send('b ' + buttonOf(e.button) + ' 0'); });
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  canvas.addEventListener('wheel', (e) => {
    // one notch per 100 px of pixel scrolling (a mouse wheel's click), lines as notches
    const k = e.deltaMode === 1 ? 1 / 3 : e.deltaMode === 2 ? 3 : 1 / 100;
    const clamp = (v) => Math.max(-100, Math.min(100, v)).toFixed(3);
    send('m ' + at(e));
    send('w ' + clamp(-e.deltaX * k) + ' ' + clamp(-e.deltaY * k));
    e.preventDefault();
  }, { passive: false });

  // KeyboardEvent.key -> the server's name of the key: keys.js, generated at build time from
  // the C++ key table (src/viewer/keys.h)
  const keyName = (e) => ambientKeys[e.key] || null;
  canvas.addEventListener('keydown', (e) => {
    modifiers(e);
    const k = keyName(e);
    if (k) send('k ' + k + ' 1');
    // printable characters as text, unless a shortcut (Ctrl/Cmd) is held
    if (e.key.length === 1 && !e.ctrlKey && !e.metaKey) send('t ' + e.key.codePointAt(0));
    if (k || e.key.length === 1) e.preventDefault();
  });
  canvas.addEventListener('keyup', (e) => {
    modifiers(e);
    const k = keyName(e);
    if (k) { send('k ' + k + ' 0'); e.preventDefault(); }
  });

  // --- the connection, again after a break
  function connect() {
    const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host +
                location.pathname.replace(/[^/]*$/, '') + 'ws';
    ws = new WebSocket(url);
    ws.binaryType = 'arraybuffer';
    ws.onopen = () => {
      stats.connected = true; stateEl.textContent = 'connected'; sentSize = ''; resize();
      document.body.classList.remove('offline');
      if (decoder && decoder.state !== 'closed') decoder.close();
      decoder = null;  // a new connection starts with an IDR
      send('c ' + stats.codec);
    };
    ws.onmessage = (e) => (typeof e.data === 'string' ? notice(e.data) : frame(e.data));
    ws.onclose = (e) => {
      stats.connected = false;
      // the picture is dimmed and the panels take no input: nothing looks live that is not
      document.body.classList.add('offline');
      stateEl.textContent = 'the server is gone' + (e.reason ? ' (' + e.reason + ')' : '') +
                            '; reconnecting… (a restarted server has a new token: open the URL it prints)';
      setTimeout(connect, 1000);
    };
  }
  // a ping the next frame (or an ack) answers: how long input takes to show (benchmarks)
  let pingId = 0;
  window.ambient.ping = () => { send('p ' + (++pingId)); return pingId; };
  // sends a ping; resolves to { by: 'frame' | 'ack', ms, arrived_ms } once the page has drawn
  // its answer (ms) and since the answer arrived (arrived_ms), both from the ping
  window.ambient.pingAnswered = () => {
    const t0 = performance.now(), id = window.ambient.ping();
    return new Promise((resolve) => waiting.push({ id, t0, resolve }));
  };
  window.ambient.send = send;
  chooseCodec().then((codec) => { stats.codec = codec; connect(); });
  canvas.focus();
  setInterval(() => { stateEl.hidden = stats.connected; }, 2000);
})();
