// A small PNG decoder and the picture checks shared by render_gltf.mjs and
// check_report.mjs.
//
// Our own decoder (zlib from Node, the five scanline filters here) rather than a
// package, so that a check of what the browser drew depends on nothing the
// browser also uses. Handles what a screenshot can be: 8-bit, non-interlaced,
// grey / grey+alpha / RGB / RGBA / palette.
import zlib from 'node:zlib';

const SIGNATURE = Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]);

export function decodePng(buf) {
  if (buf.length < 8 || !buf.subarray(0, 8).equals(SIGNATURE)) throw new Error('not a PNG file');
  let pos = 8;
  let header = null;
  let palette = null;
  const idat = [];
  while (pos + 8 <= buf.length) {
    const length = buf.readUInt32BE(pos);
    const type = buf.toString('latin1', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + length);
    if (data.length !== length) throw new Error(`PNG chunk ${type} is truncated`);
    pos += 12 + length; // length, type, data, CRC
    if (type === 'IHDR') {
      header = {
        width: data.readUInt32BE(0), height: data.readUInt32BE(4), bitDepth: data[8],
        colorType: data[9], interlace: data[12],
      };
    } else if (type === 'PLTE') {
      palette = data;
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
  }
  if (!header) throw new Error('PNG has no IHDR chunk');
  const { width, height, bitDepth, colorType, interlace } = header;
  const channels = { 0: 1, 2: 3, 3: 1, 4: 2, 6: 4 }[colorType];
  if (!channels) throw new Error(`PNG colour type ${colorType} is not valid`);
  if (bitDepth !== 8) throw new Error(`PNG bit depth ${bitDepth} is not supported (8 only)`);
  if (interlace !== 0) throw new Error('interlaced PNG is not supported');
  if (colorType === 3 && !palette) throw new Error('palette PNG without PLTE chunk');

  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  if (raw.length < (stride + 1) * height) throw new Error('PNG image data is too short');
  const px = new Uint8Array(stride * height);
  const bpp = channels; // bytes per pixel at 8 bits: the left neighbour's distance
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = y * stride;
    const up = out - stride; // previous row in px; only read when y > 0
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? px[out + i - bpp] : 0;
      const b = y > 0 ? px[up + i] : 0;
      const c = i >= bpp && y > 0 ? px[up + i - bpp] : 0;
      let pred;
      switch (filter) {
        case 0: pred = 0; break;
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) >> 1; break;
        case 4: { // Paeth: the neighbour closest to a + b - c
          const p = a + b - c;
          const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw new Error(`PNG row ${y} has unknown filter type ${filter}`);
      }
      px[out + i] = (src[i] + pred) & 0xff;
    }
  }

  // Expand to RGBA so that the checks see one format.
  const rgba = new Uint8Array(width * height * 4);
  for (let k = 0; k < width * height; k++) {
    let r, g, b, alpha = 255;
    const s = k * channels;
    switch (colorType) {
      case 0: r = g = b = px[s]; break;
      case 4: r = g = b = px[s]; alpha = px[s + 1]; break;
      case 2: r = px[s]; g = px[s + 1]; b = px[s + 2]; break;
      case 6: r = px[s]; g = px[s + 1]; b = px[s + 2]; alpha = px[s + 3]; break;
      case 3: r = palette[3 * px[s]]; g = palette[3 * px[s] + 1]; b = palette[3 * px[s] + 2]; break;
    }
    rgba.set([r, g, b, alpha], 4 * k);
  }
  return { width, height, data: rgba };
}

// Counts the pixels that are not background and their bounding box.
// isBackground(r, g, b) decides per pixel; a transparent pixel is background.
export function measure(img, isBackground) {
  let count = 0;
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let y = 0; y < img.height; y++) {
    for (let x = 0; x < img.width; x++) {
      const k = 4 * (y * img.width + x);
      const d = img.data;
      if (d[k + 3] === 0 || isBackground(d[k], d[k + 1], d[k + 2])) continue;
      count++;
      if (x < x0) x0 = x;
      if (x > x1) x1 = x;
      if (y < y0) y0 = y;
      if (y > y1) y1 = y;
    }
  }
  const total = img.width * img.height;
  return {
    count, total, fraction: count / total, width: img.width, height: img.height,
    box: count ? { x0, y0, x1: x1 + 1, y1: y1 + 1 } : null, // x1, y1 exclusive
  };
}

// Background: within `tolerance` (per channel) of one colour.
export function nearColour(rgb, tolerance = 8) {
  return (r, g, b) => Math.abs(r - rgb[0]) <= tolerance && Math.abs(g - rgb[1]) <= tolerance &&
    Math.abs(b - rgb[2]) <= tolerance;
}

// Background: on the segment between two colours (a page colour and the colour of
// lines drawn on it, with every antialiased blend of the two), within `tolerance`.
export function nearSegment(rgbA, rgbB, tolerance = 10) {
  const d = [rgbB[0] - rgbA[0], rgbB[1] - rgbA[1], rgbB[2] - rgbA[2]];
  const dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] || 1;
  return (r, g, b) => {
    const v = [r - rgbA[0], g - rgbA[1], b - rgbA[2]];
    const t = Math.min(1, Math.max(0, (v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / dd));
    const e = [v[0] - t * d[0], v[1] - t * d[1], v[2] - t * d[2]];
    return e[0] * e[0] + e[1] * e[1] + e[2] * e[2] <= tolerance * tolerance;
  };
}

// The picture checks: enough drawn pixels, and (given the box where the scene
// must be, in image pixels) drawn pixels inside it and spread over most of it.
// Returns a list of failure messages (empty: pass) and the numbers measured.
export function checkPicture(m, expected, limits = {}) {
  const minFraction = limits.minFraction ?? 0.02;
  const slack = limits.slack ?? 4;
  const minCover = limits.minCover ?? 0.5;
  const failures = [];
  const numbers = { drawnPixels: m.count, drawnFraction: +m.fraction.toFixed(4), drawnBox: m.box };
  if (m.fraction < minFraction) {
    failures.push(`blank picture: ${(100 * m.fraction).toFixed(2)}% drawn pixels < ${100 * minFraction}%`);
  }
  if (expected && m.box) {
    const b = m.box, e = expected;
    numbers.expectedBox = { x0: +e.x0.toFixed(1), y0: +e.y0.toFixed(1), x1: +e.x1.toFixed(1), y1: +e.y1.toFixed(1) };
    if (b.x0 < e.x0 - slack || b.y0 < e.y0 - slack || b.x1 > e.x1 + slack || b.y1 > e.y1 + slack) {
      failures.push(`drawn pixels ${fmtBox(b)} reach outside the projected box ${fmtBox(e)} (slack ${slack} px)`);
    }
    // Cover: the part of the expected box, clipped to the image, that the drawn
    // pixels span, along x and along y.
    const ew = Math.min(e.x1, m.width) - Math.max(e.x0, 0);
    const eh = Math.min(e.y1, m.height) - Math.max(e.y0, 0);
    numbers.coverX = +((b.x1 - b.x0) / ew).toFixed(3);
    numbers.coverY = +((b.y1 - b.y0) / eh).toFixed(3);
    if (!(ew > 0 && eh > 0)) {
      failures.push(`the projected box ${fmtBox(e)} is not on the picture`);
    } else if (numbers.coverX < minCover || numbers.coverY < minCover) {
      failures.push(`drawn pixels cover ${numbers.coverX} x ${numbers.coverY} of the projected box, < ${minCover}`);
    }
  } else if (expected && !m.box) {
    failures.push('nothing drawn inside the projected box');
  }
  return { failures, numbers };
}

function fmtBox(b) {
  return `[${b.x0.toFixed(0)}..${b.x1.toFixed(0)}] x [${b.y0.toFixed(0)}..${b.y1.toFixed(0)}]`;
}
