// Tests of png.mjs that need no browser and no package: the decoder on PNGs
// encoded here with every scanline filter and colour type, and the picture
// checks on synthetic pictures that must pass or fail.
//
//   node --test tests/visual/png_selftest.mjs
import test from 'node:test';
import assert from 'node:assert/strict';
import zlib from 'node:zlib';
import { decodePng, measure, nearColour, nearSegment, checkPicture } from './png.mjs';

const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});
function crc32(buf) {
  let c = 0xffffffff;
  for (const b of buf) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}
function chunk(type, data) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'latin1');
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
  return Buffer.concat([head, data, crc]);
}

// Encodes pixels (channels per pixel as the colour type says), row y with
// filter filters[y % filters.length].
function encodePng(width, height, colorType, px, filters, palette) {
  const channels = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 }[colorType];
  const stride = width * channels;
  const raw = Buffer.alloc((stride + 1) * height);
  for (let y = 0; y < height; y++) {
    const f = filters[y % filters.length];
    raw[y * (stride + 1)] = f;
    for (let i = 0; i < stride; i++) {
      const x = px[y * stride + i];
      const a = i >= channels ? px[y * stride + i - channels] : 0;
      const b = y > 0 ? px[(y - 1) * stride + i] : 0;
      const c = i >= channels && y > 0 ? px[(y - 1) * stride + i - channels] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][f];
      raw[y * (stride + 1) + 1 + i] = (x - pred) & 0xff;
    }
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8;
  ihdr[9] = colorType;
  const parts = [Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]), chunk('IHDR', ihdr)];
  if (palette) parts.push(chunk('PLTE', Buffer.from(palette)));
  // Two IDAT chunks: the decoder must join them.
  const z = zlib.deflateSync(raw);
  parts.push(chunk('IDAT', z.subarray(0, z.length >> 1)), chunk('IDAT', z.subarray(z.length >> 1)), chunk('IEND', Buffer.alloc(0)));
  return Buffer.concat(parts);
}

function noise(n, seed) {
  const out = new Uint8Array(n);
  let s = seed;
  for (let i = 0; i < n; i++) { s = (s * 1103515245 + 12345) >>> 0; out[i] = s >>> 24; }
  return out;
}

test('decoder: every filter type and colour type', () => {
  const w = 13, h = 11;
  for (const colorType of [0, 2, 3, 4, 6]) {
    const channels = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 }[colorType];
    let px = noise(w * h * channels, 7 + colorType);
    const palette = colorType === 3 ? noise(256 * 3, 99) : null;
    for (const filters of [[0], [1], [2], [3], [4], [0, 1, 2, 3, 4]]) {
      const img = decodePng(encodePng(w, h, colorType, px, filters, palette));
      assert.equal(img.width, w);
      assert.equal(img.height, h);
      for (let k = 0; k < w * h; k++) {
        const s = k * channels;
        const want = {
          0: [px[s], px[s], px[s], 255], 4: [px[s], px[s], px[s], px[s + 1]],
          2: [px[s], px[s + 1], px[s + 2], 255], 6: [px[s], px[s + 1], px[s + 2], px[s + 3]],
          3: palette ? [palette[3 * px[s]], palette[3 * px[s] + 1], palette[3 * px[s] + 2], 255] : null,
        }[colorType];
        assert.deepEqual(Array.from(img.data.subarray(4 * k, 4 * k + 4)), want, `type ${colorType} filters ${filters} pixel ${k}`);
      }
    }
  }
});

test('decoder: rejects what is not an 8-bit PNG', () => {
  assert.throws(() => decodePng(Buffer.from('not a png at all')), /not a PNG/);
  const png = encodePng(2, 2, 2, new Uint8Array(12), [0]);
  png[8 + 8 + 8] = 16; // IHDR bit depth
  assert.throws(() => decodePng(png), /bit depth/);
});

// A white 200 x 100 picture with a grey rectangle [x0, x1) x [y0, y1).
function picture(rect) {
  const w = 200, h = 100, data = new Uint8Array(w * h * 4).fill(255);
  if (rect) {
    for (let y = rect.y0; y < rect.y1; y++) for (let x = rect.x0; x < rect.x1; x++) data.set([90, 90, 90, 255], 4 * (y * w + x));
  }
  return { width: w, height: h, data };
}

test('checks: a picture inside and across its box passes', () => {
  const m = measure(picture({ x0: 50, y0: 20, x1: 150, y1: 80 }), nearColour([255, 255, 255]));
  assert.equal(m.count, 100 * 60);
  assert.deepEqual(m.box, { x0: 50, y0: 20, x1: 150, y1: 80 });
  assert.deepEqual(checkPicture(m, { x0: 49, y0: 19, x1: 151, y1: 81 }).failures, []);
});

test('checks: blank, outside, too small and off-picture fail', () => {
  const bg = nearColour([255, 255, 255]);
  const blank = checkPicture(measure(picture(null), bg), { x0: 10, y0: 10, x1: 100, y1: 90 }).failures;
  assert.match(blank.join(), /blank picture/);
  const outside = checkPicture(measure(picture({ x0: 50, y0: 20, x1: 150, y1: 80 }), bg), { x0: 60, y0: 20, x1: 150, y1: 80 }).failures;
  assert.match(outside.join(), /outside the projected box/);
  const small = checkPicture(measure(picture({ x0: 50, y0: 20, x1: 90, y1: 80 }), bg), { x0: 50, y0: 20, x1: 150, y1: 80 }).failures;
  assert.match(small.join(), /cover 0.4 x 1 of the projected box/);
  const off = checkPicture(measure(picture({ x0: 50, y0: 20, x1: 150, y1: 80 }), bg), { x0: 300, y0: 20, x1: 400, y1: 80 }).failures;
  assert.match(off.join(), /not on the picture/);
});

test('checks: the grid and its blends with the background are background', () => {
  const isBg = nearSegment([244, 246, 248], [208, 214, 222]);
  assert.ok(isBg(244, 246, 248));
  assert.ok(isBg(208, 214, 222));
  assert.ok(isBg(226, 230, 235)); // half way
  assert.ok(!isBg(200, 40, 30));  // a red body
  assert.ok(!isBg(60, 60, 65));   // a dark tyre
});
