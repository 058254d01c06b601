// A WebSocket client written out by hand over a TCP socket (node:net), so the robustness test
// can send what no browser would: truncated frames, lengths that lie, binary garbage.
import net from 'node:net';
import crypto from 'node:crypto';

// connects and upgrades; resolves to { socket, status (HTTP code), messages: [] } where
// messages collects the server's frames as { opcode, data }
export function wsConnect(port, path = '/ws', host = '127.0.0.1') {
  return new Promise((resolve) => {
    const socket = net.connect(port, host);
    const c = { socket, status: 0, messages: [], closed: false, buffer: Buffer.alloc(0) };
    socket.on('error', () => {});
    socket.on('close', () => { c.closed = true; if (!c.status) resolve(c); });
    socket.on('connect', () => {
      socket.write(`GET ${path} HTTP/1.1\r\nHost: ${host}:${port}\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n` +
                   `Sec-WebSocket-Key: ${crypto.randomBytes(16).toString('base64')}\r\nSec-WebSocket-Version: 13\r\n\r\n`);
    });
    socket.on('data', (d) => {
      c.buffer = Buffer.concat([c.buffer, d]);
      if (!c.status) {
        const end = c.buffer.indexOf('\r\n\r\n');
        if (end < 0) return;
        c.status = Number(c.buffer.subarray(0, end).toString().split(' ')[1]);
        c.buffer = c.buffer.subarray(end + 4);
        resolve(c);
      }
      parseFrames(c);
    });
  });
}

function parseFrames(c) {
  for (;;) {
    const b = c.buffer;
    if (b.length < 2) return;
    let len = b[1] & 127, at = 2;
    if (len === 126) { if (b.length < 4) return; len = b.readUInt16BE(2); at = 4; }
    else if (len === 127) { if (b.length < 10) return; len = Number(b.readBigUInt64BE(2)); at = 10; }
    if (b.length < at + len) return;
    c.messages.push({ opcode: b[0] & 15, data: b.subarray(at, at + len) });
    c.buffer = b.subarray(at + len);
  }
}

// one frame, masked as a client's must be; `claim` lies about the length when given
export function frame(opcode, payload, { claim, fin = true } = {}) {
  const data = Buffer.isBuffer(payload) ? payload : Buffer.from(payload);
  const len = claim ?? data.length;
  const head = [(fin ? 0x80 : 0) | opcode];
  if (len < 126) head.push(0x80 | len);
  else if (len < 65536) head.push(0x80 | 126, len >> 8, len & 255);
  else {
    head.push(0x80 | 127);
    const big = Buffer.alloc(8);
    big.writeBigUInt64BE(BigInt(len));
    head.push(...big);
  }
  const mask = crypto.randomBytes(4);
  const masked = Buffer.from(data);
  for (let i = 0; i < masked.length; i++) masked[i] ^= mask[i & 3];
  return Buffer.concat([Buffer.from(head), mask, masked]);
}

export const text = (s) => frame(1, s);
