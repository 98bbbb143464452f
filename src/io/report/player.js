/* odyn report player: plays the glTF binary (GLB) animation of `odyn animate`
 * on a 2D canvas, with no library, so that a report page works offline from a
 * file:// URL with nothing installed.
 *
 * Contract with the page that `odyn report` writes (index.html):
 *
 *   <canvas id="odyn-view" width="800" height="450"></canvas>
 *   <script type="application/octet-stream" id="odyn-glb">BASE64 OF THE .glb<\/script>
 *   <script>  ...this file, inline...  <\/script>
 *   <script>
 *     odynPlayer(document.getElementById('odyn-view'),
 *                odynBase64ToArrayBuffer(document.getElementById('odyn-glb').textContent));
 *   <\/script>
 *
 * (End tags are written <\/script> here because this file must never contain the
 * real one, nor an HTML comment opener: it is pasted into a script element.)
 * The call comes after the canvas and the data element in the document. The
 * base64 text may contain line breaks. The player puts its controls (play/pause,
 * a time slider, the time) in a <div class="odyn-controls"> right after the
 * canvas. It starts playing, looping. It draws in the canvas's own pixel size,
 * scaled by devicePixelRatio when the canvas is laid out.
 *
 * odynPlayer returns a handle, also kept as canvas.odynPlayer, with play(),
 * pause(), seek(t) and info() (time, duration, triangles drawn, their box on the
 * canvas in canvas pixels, the background and grid colours: tests use these).
 * Every drawn frame increments canvas.dataset.odynFrames. A file it cannot read
 * is not thrown on: its message goes to console.error and onto the canvas, and
 * odynPlayer returns null.
 *
 * What it reads: the layout odyn writes (tests/visual/make_sample_glb.py is the
 * reference): float and uint8/16/32 accessors, the node tree (TRS or matrix),
 * triangle primitives (mode 4) with a material's baseColorFactor, and
 * animations of translation/rotation/scale, LINEAR (rotations slerped) or STEP.
 */
'use strict';

function odynBase64ToArrayBuffer(text) {
  const bin = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

function odynPlayer(canvas, glb) {
  const BACKGROUND = [244, 246, 248];
  const GRID = [208, 214, 222];
  const FOV = 35 * Math.PI / 180;   // the same view as tests/visual/render_gltf.mjs
  const ctx = canvas.getContext('2d');
  let model;
  try {
    model = parseGlb(glb);
  } catch (err) {
    const message = 'odyn player: cannot read the animation: ' + (err && err.message ? err.message : err);
    console.error(message);
    ctx.fillStyle = '#b00020';
    ctx.font = '14px sans-serif';
    ctx.fillText(message, 10, 24);
    return null;
  }

  // ------------------------------------------------------------ GLB reading
  function parseGlb(buffer) {
    const dv = new DataView(buffer);
    if (buffer.byteLength < 20 || dv.getUint32(0, true) !== 0x46546c67) throw new Error('not a GLB file');
    if (dv.getUint32(4, true) !== 2) throw new Error('not glTF 2.0');
    let json = null, bin = null;
    for (let pos = 12; pos + 8 <= Math.min(dv.getUint32(8, true), buffer.byteLength);) {
      const length = dv.getUint32(pos, true), type = dv.getUint32(pos + 4, true);
      if (pos + 8 + length > buffer.byteLength) throw new Error('truncated chunk');
      if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, pos + 8, length)));
      else if (type === 0x004e4942) bin = new DataView(buffer, pos + 8, length);
      pos += 8 + length;
    }
    if (!json) throw new Error('no JSON chunk');
    const sizes = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT4: 16 };
    const readers = {
      5126: [4, (o) => bin.getFloat32(o, true)], 5125: [4, (o) => bin.getUint32(o, true)],
      5123: [2, (o) => bin.getUint16(o, true)], 5121: [1, (o) => bin.getUint8(o)],
    };
    // Read through a DataView, element by element: it honours byteStride and
    // needs no alignment, and odyn's files are small enough for it.
    function accessor(index) {
      const a = json.accessors[index];
      const view = json.bufferViews[a.bufferView];
      const [bytes, read] = readers[a.componentType] || [];
      if (!read || !sizes[a.type] || !bin) throw new Error('accessor ' + index + ' is not readable');
      const n = sizes[a.type], stride = view.byteStride || bytes * n;
      const base = (view.byteOffset || 0) + (a.byteOffset || 0);
      if (base + stride * (a.count - 1) + bytes * n > bin.byteLength) throw new Error('accessor ' + index + ' overruns the buffer');
      const out = new Float64Array(a.count * n);
      for (let i = 0; i < a.count; i++) {
        for (let k = 0; k < n; k++) out[i * n + k] = read(base + i * stride + k * bytes);
      }
      return out;
    }
    const nodes = (json.nodes || []).map((n) => ({
      children: n.children || [], mesh: n.mesh, matrix: n.matrix,
      t: n.translation || [0, 0, 0], r: n.rotation || [0, 0, 0, 1], s: n.scale || [1, 1, 1],
    }));
    const meshes = (json.meshes || []).map((m) => m.primitives.filter((p) => (p.mode ?? 4) === 4).map((p) => {
      const positions = accessor(p.attributes.POSITION);
      let indices = p.indices !== undefined ? accessor(p.indices) : null;
      if (!indices) {   // unindexed: vertices 0, 1, 2, ... in order
        indices = new Float64Array(positions.length / 3);
        for (let i = 0; i < indices.length; i++) indices[i] = i;
      }
      const material = (json.materials || [])[p.material];
      const colour = (material && material.pbrMetallicRoughness && material.pbrMetallicRoughness.baseColorFactor) || [1, 1, 1, 1];
      return { positions, indices, colour };
    }));
    const channels = [];
    let duration = 0;
    const animation = (json.animations || [])[0];
    for (const c of animation ? animation.channels : []) {
      const s = animation.samplers[c.sampler];
      if (!c.target || c.target.node === undefined || !['translation', 'rotation', 'scale'].includes(c.target.path)) continue;
      const times = accessor(s.input), values = accessor(s.output);
      const width = c.target.path === 'rotation' ? 4 : 3;
      channels.push({ node: c.target.node, path: c.target.path, times, values, width,
                      interpolation: s.interpolation || 'LINEAR' });
      duration = Math.max(duration, times[times.length - 1] || 0);
    }
    // Without a scene, draw the nodes that are nobody's child.
    const scene = (json.scenes || [])[json.scene || 0];
    const roots = scene ? scene.nodes || [] : nodes.map((_, i) => i).filter((i) => !nodes.some((n) => n.children.includes(i)));
    return { nodes, meshes, channels, duration, roots };
  }

  // ------------------------------------------------------------ animation
  function sample(ch, t, out) {
    const { times, values, width } = ch;
    // CUBICSPLINE keeps (in-tangent, value, out-tangent) per key: use the values.
    const stride = ch.interpolation === 'CUBICSPLINE' ? 3 * width : width;
    const skip = ch.interpolation === 'CUBICSPLINE' ? width : 0;
    let lo = 0, hi = times.length - 1;
    if (t <= times[0]) hi = 0;
    else if (t >= times[hi]) lo = hi;
    else while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (times[mid] <= t) lo = mid; else hi = mid; }
    const a = lo * stride + skip, b = hi * stride + skip;
    const u = hi === lo || ch.interpolation === 'STEP' ? 0 : (t - times[lo]) / (times[hi] - times[lo]);
    if (width === 4) return slerp(values, a, b, u, out);
    for (let k = 0; k < 3; k++) out[k] = values[a + k] + u * (values[b + k] - values[a + k]);
    return out;
  }

  function slerp(v, a, b, u, out) {
    let dot = v[a] * v[b] + v[a + 1] * v[b + 1] + v[a + 2] * v[b + 2] + v[a + 3] * v[b + 3];
    const sign = dot < 0 ? -1 : 1;   // the short way round: q and -q are the same rotation
    dot *= sign;
    let wa = 1 - u, wb = u * sign;
    if (dot < 0.9995) {               // nearly parallel: the nlerp below is exact enough
      const angle = Math.acos(dot), s = Math.sin(angle);
      wa = Math.sin((1 - u) * angle) / s;
      wb = sign * Math.sin(u * angle) / s;
    }
    let n = 0;
    for (let k = 0; k < 4; k++) { out[k] = wa * v[a + k] + wb * v[b + k]; n += out[k] * out[k]; }
    n = Math.sqrt(n) || 1;
    for (let k = 0; k < 4; k++) out[k] /= n;
    return out;
  }

  // Column-major 4x4, as glTF stores matrices.
  function compose(t, q, s) {
    const [x, y, z, w] = q;
    return [
      (1 - 2 * (y * y + z * z)) * s[0], 2 * (x * y + w * z) * s[0], 2 * (x * z - w * y) * s[0], 0,
      2 * (x * y - w * z) * s[1], (1 - 2 * (x * x + z * z)) * s[1], 2 * (y * z + w * x) * s[1], 0,
      2 * (x * z + w * y) * s[2], 2 * (y * z - w * x) * s[2], (1 - 2 * (x * x + y * y)) * s[2], 0,
      t[0], t[1], t[2], 1];
  }

  function multiply(a, b) {
    const out = new Array(16);
    for (let c = 0; c < 4; c++) {
      for (let r = 0; r < 4; r++) {
        out[c * 4 + r] = a[r] * b[c * 4] + a[4 + r] * b[c * 4 + 1] + a[8 + r] * b[c * 4 + 2] + a[12 + r] * b[c * 4 + 3];
      }
    }
    return out;
  }

  // The world position of every vertex at time t, and their bounding box. Each
  // node keeps its own copy of its mesh's vertices: nodes may share a mesh.
  function poseScene(t) {
    const pose = model.nodes.map((n) => ({ t: n.t.slice(), r: n.r.slice(), s: n.s.slice() }));
    for (const ch of model.channels) {
      if (pose[ch.node]) sample(ch, t, ch.path === 'translation' ? pose[ch.node].t : ch.path === 'rotation' ? pose[ch.node].r : pose[ch.node].s);
    }
    const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    const visit = (index, parent, depth) => {
      const node = model.nodes[index];
      if (!node || depth > 64) return;   // guards against a cyclic node tree
      const local = node.matrix || compose(pose[index].t, pose[index].r, pose[index].s);
      const m = multiply(parent, local);
      for (const prim of node.mesh !== undefined ? model.meshes[node.mesh] || [] : []) {
        const p = prim.positions;
        if (!node.world) node.world = new Map();
        if (!node.world.has(prim) || node.world.get(prim).length !== p.length) node.world.set(prim, new Float64Array(p.length));
        const w = node.world.get(prim);
        for (let i = 0; i < p.length; i += 3) {
          for (let k = 0; k < 3; k++) {
            w[i + k] = m[k] * p[i] + m[4 + k] * p[i + 1] + m[8 + k] * p[i + 2] + m[12 + k];
            min[k] = Math.min(min[k], w[i + k]);
            max[k] = Math.max(max[k], w[i + k]);
          }
        }
        drawn.push({ prim, world: w });
      }
      for (const child of node.children) visit(child, m, depth + 1);
    };
    const drawn = [];
    model.roots.forEach((r) => visit(r, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], 0));
    return { min, max, empty: !(min[0] <= max[0]), drawn };
  }

  // ------------------------------------------------------------ the camera
  // Fixed size from frame 0 (so that the view does not breathe), following the
  // centre of the scene (so that a car that drives a kilometre stays in view;
  // the ground grid shows the motion). Drag to orbit, wheel to zoom.
  const box0 = poseScene(0);
  const radius = box0.empty ? 1 : Math.max(1e-3, Math.hypot(box0.max[0] - box0.min[0], box0.max[1] - box0.min[1], box0.max[2] - box0.min[2]) / 2);
  const ground = box0.empty ? 0 : box0.min[1];
  let budget = 30000;   // triangles, beyond which splitting stops (speed)
  model.meshes.forEach((prims) => prims.forEach((p) => { budget -= p.indices.length / 3; }));
  model.meshes.forEach((prims) => prims.forEach((p) => subdivide(p, radius / 6)));

  // The painter's algorithm sorts whole triangles, so the long triangles of a
  // box's face can be drawn over a small part standing on that face. Splitting
  // every triangle longer than a fraction of the scene's size bounds the error.
  function subdivide(prim, maxEdge) {
    const p = Array.from(prim.positions), idx = prim.indices, out = [], stack = [];
    for (let t = 0; t + 2 < idx.length; t += 3) stack.push([idx[t], idx[t + 1], idx[t + 2], 0]);
    const len = (i, j) => Math.hypot(p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]);
    while (stack.length) {
      const [a, b, c, depth] = stack.pop();
      const ab = len(a, b), bc = len(b, c), ca = len(c, a), longest = Math.max(ab, bc, ca);
      if (longest <= maxEdge || depth >= 12 || budget <= 0) { out.push(a, b, c); continue; }
      // Halve the longest edge (x, y); both halves keep the winding.
      const [x, y, z] = ab === longest ? [a, b, c] : bc === longest ? [b, c, a] : [c, a, b];
      const m = p.length / 3;
      for (let k = 0; k < 3; k++) p.push((p[3 * x + k] + p[3 * y + k]) / 2);
      stack.push([x, m, z, depth + 1], [m, y, z, depth + 1]);
      budget--;
    }
    prim.positions = Float64Array.from(p);
    prim.indices = out;
  }
  const view = { azimuth: Math.atan2(0.6, 1.0), elevation: Math.asin(0.5 / Math.hypot(0.6, 0.5, 1.0)), zoom: 1 };

  function camera(box, width, height) {
    const target = box.empty ? [0, 0, 0] : [0, 1, 2].map((k) => (box.min[k] + box.max[k]) / 2);
    const distance = view.zoom * 1.15 * radius / Math.sin(FOV / 2);
    const ce = Math.cos(view.elevation);
    const z = [ce * Math.sin(view.azimuth), Math.sin(view.elevation), ce * Math.cos(view.azimuth)]; // from target to eye
    const eye = target.map((c, k) => c + distance * z[k]);
    const x = normalize([z[2], 0, -z[0]]);   // up (0, 1, 0) cross z: glTF is Y-up
    const y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]];
    return { eye, x, y, z, target, near: distance / 50, focal: height / 2 / Math.tan(FOV / 2), cx: width / 2, cy: height / 2 };
  }

  function normalize(v) {
    const n = Math.hypot(v[0], v[1], v[2]) || 1;
    return [v[0] / n, v[1] / n, v[2] / n];
  }

  function toCamera(cam, px, py, pz, out, i) {
    const dx = px - cam.eye[0], dy = py - cam.eye[1], dz = pz - cam.eye[2];
    out[i] = dx * cam.x[0] + dy * cam.x[1] + dz * cam.x[2];
    out[i + 1] = dx * cam.y[0] + dy * cam.y[1] + dz * cam.y[2];
    out[i + 2] = dx * cam.z[0] + dy * cam.z[1] + dz * cam.z[2];   // < 0 in front of the eye
  }

  const sx = (cam, c, i) => cam.cx + cam.focal * c[i] / -c[i + 2];
  const sy = (cam, c, i) => cam.cy - cam.focal * c[i + 1] / -c[i + 2];

  // Canvas colours are sRGB; material colours and shading are linear.
  const srgb = (c) => Math.round(255 * Math.pow(Math.min(1, Math.max(0, c)), 1 / 2.2));
  const css = (rgb) => 'rgb(' + rgb.join(',') + ')';

  // ------------------------------------------------------------ drawing
  const state = { time: 0, playing: model.duration > 0, frames: 0, triangles: 0, screenBox: null, last: null, frame: 0 };

  function drawGrid(cam) {
    // Lines fixed in the world around the target, clipped at the near plane.
    const spacing = Math.pow(10, Math.floor(Math.log10(radius * 0.8)));
    const reach = Math.ceil(2 * view.zoom * 1.15 * radius / Math.sin(FOV / 2) / spacing);
    const gx = Math.round(cam.target[0] / spacing), gz = Math.round(cam.target[2] / spacing);
    const a = new Float64Array(3), b = new Float64Array(3);
    ctx.strokeStyle = css(GRID);
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let i = -reach; i <= reach; i++) {
      for (const along of [0, 2]) {
        const fixed = (along === 0 ? gz + i : gx + i) * spacing;
        const from = ((along === 0 ? gx : gz) - reach) * spacing, to = ((along === 0 ? gx : gz) + reach) * spacing;
        if (along === 0) { toCamera(cam, from, ground, fixed, a, 0); toCamera(cam, to, ground, fixed, b, 0); }
        else { toCamera(cam, fixed, ground, from, a, 0); toCamera(cam, fixed, ground, to, b, 0); }
        const za = a[2] + cam.near, zb = b[2] + cam.near;   // <= 0: in front of the near plane
        if (za > 0 && zb > 0) continue;
        // Cut the part behind the near plane off the end that is there.
        const [keep, cut, u] = za > 0 ? [b, a, za / (za - zb)] : [a, b, zb > 0 ? zb / (zb - za) : 0];
        for (let k = 0; k < 3; k++) cut[k] += u * (keep[k] - cut[k]);
        ctx.moveTo(sx(cam, a, 0), sy(cam, a, 0));
        ctx.lineTo(sx(cam, b, 0), sy(cam, b, 0));
      }
    }
    ctx.stroke();
  }

  function draw() {
    const width = canvas.width, height = canvas.height;
    const box = poseScene(state.time);
    const cam = camera(box, width, height);
    ctx.fillStyle = css(BACKGROUND);
    ctx.fillRect(0, 0, width, height);
    drawGrid(cam);

    // Light from above and behind the viewer's left shoulder, in camera axes,
    // so that whatever side one orbits to is lit.
    const lc = normalize([-0.4, 0.8, 0.6]);
    const light = [0, 1, 2].map((k) => lc[0] * cam.x[k] + lc[1] * cam.y[k] + lc[2] * cam.z[k]);
    const tris = [];
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (const { prim, world: w } of box.drawn) {
      const c = new Float64Array(w.length), idx = prim.indices;
      for (let i = 0; i < w.length; i += 3) toCamera(cam, w[i], w[i + 1], w[i + 2], c, i);
      for (let t = 0; t + 2 < idx.length; t += 3) {
        const i0 = 3 * idx[t], i1 = 3 * idx[t + 1], i2 = 3 * idx[t + 2];
        // A triangle reaching behind the near plane is dropped whole: the
        // camera stands well outside the model, so this does not happen there.
        if (c[i0 + 2] > -cam.near || c[i1 + 2] > -cam.near || c[i2 + 2] > -cam.near) continue;
        const p = [sx(cam, c, i0), sy(cam, c, i0), sx(cam, c, i1), sy(cam, c, i1), sx(cam, c, i2), sy(cam, c, i2)];
        // glTF front faces are counter-clockwise; on a y-down canvas that is
        // a negative signed area. Back faces are hidden behind front ones.
        if ((p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1]) >= 0) continue;
        const e1 = [w[i1] - w[i0], w[i1 + 1] - w[i0 + 1], w[i1 + 2] - w[i0 + 2]];
        const e2 = [w[i2] - w[i0], w[i2 + 1] - w[i0 + 1], w[i2 + 2] - w[i0 + 2]];
        const n = normalize([e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]);
        const lambert = 0.35 + 0.65 * Math.max(0, n[0] * light[0] + n[1] * light[1] + n[2] * light[2]);
        const colour = css([0, 1, 2].map((k) => srgb(prim.colour[k] * lambert)));
        tris.push({ depth: c[i0 + 2] + c[i1 + 2] + c[i2 + 2], p, colour });
        for (let k = 0; k < 6; k += 2) {
          x0 = Math.min(x0, p[k]); x1 = Math.max(x1, p[k]); y0 = Math.min(y0, p[k + 1]); y1 = Math.max(y1, p[k + 1]);
        }
      }
    }
    // Painter's algorithm: farthest first (most negative camera z).
    tris.sort((a, b) => a.depth - b.depth);
    ctx.lineWidth = 1;   // the stroke in the fill colour closes the hairline seams between triangles
    ctx.lineJoin = 'round';
    for (const t of tris) {
      ctx.beginPath();
      ctx.moveTo(t.p[0], t.p[1]);
      ctx.lineTo(t.p[2], t.p[3]);
      ctx.lineTo(t.p[4], t.p[5]);
      ctx.closePath();
      ctx.fillStyle = ctx.strokeStyle = t.colour;
      ctx.fill();
      ctx.stroke();
    }
    state.triangles = tris.length;
    state.screenBox = tris.length ? { x0, y0, x1, y1 } : null;
    state.frames++;
    canvas.dataset.odynFrames = String(state.frames);
    controls.update();
  }

  // ------------------------------------------------------------ controls
  const controls = (() => {
    const bar = document.createElement('div');
    bar.className = 'odyn-controls';
    bar.style.cssText = 'display:flex;align-items:center;gap:8px;margin:4px 0;font:13px sans-serif';
    const button = document.createElement('button');
    button.type = 'button';
    const slider = document.createElement('input');
    slider.type = 'range';
    slider.min = '0';
    slider.max = String(model.duration);
    slider.step = String(model.duration / 1000 || 1);
    slider.style.flex = '1';
    const readout = document.createElement('span');
    readout.style.fontVariantNumeric = 'tabular-nums';
    button.disabled = slider.disabled = !(model.duration > 0);
    button.addEventListener('click', () => (state.playing ? handle.pause() : handle.play()));
    slider.addEventListener('input', () => handle.seek(Number(slider.value)));
    bar.append(button, slider, readout);
    if (canvas.offsetWidth > 0) bar.style.width = canvas.offsetWidth + 'px';   // as wide as the picture
    canvas.insertAdjacentElement('afterend', bar);
    return {
      update() {
        button.textContent = state.playing ? 'Pause' : 'Play';
        slider.value = String(state.time);
        readout.textContent = 't = ' + state.time.toFixed(3) + ' s / ' + model.duration.toFixed(3) + ' s';
      },
    };
  })();

  let dragging = null;
  canvas.addEventListener('pointerdown', (e) => { dragging = [e.clientX, e.clientY]; canvas.setPointerCapture(e.pointerId); });
  canvas.addEventListener('pointerup', () => { dragging = null; });
  canvas.addEventListener('pointermove', (e) => {
    if (!dragging) return;
    view.azimuth -= (e.clientX - dragging[0]) * 0.01;
    view.elevation = Math.min(1.5, Math.max(-1.5, view.elevation + (e.clientY - dragging[1]) * 0.01));
    dragging = [e.clientX, e.clientY];
    if (!state.playing) safeDraw();
  });
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    view.zoom = Math.min(20, Math.max(0.1, view.zoom * Math.exp(e.deltaY * 0.001)));
    if (!state.playing) safeDraw();
  }, { passive: false });

  // A drawing error stops the player with a message instead of one per frame.
  function safeDraw() {
    try {
      draw();
      return true;
    } catch (err) {
      state.playing = false;
      console.error('odyn player: cannot draw: ' + (err && err.message ? err.message : err));
      return false;
    }
  }

  function tick(now) {
    if (state.last !== null) state.time = (state.time + (now - state.last) / 1000) % model.duration;
    state.last = now;
    if (safeDraw() && state.playing) state.frame = requestAnimationFrame(tick);
  }

  const handle = {
    play() {
      if (!(model.duration > 0) || state.playing) return;
      state.playing = true;
      state.last = null;
      state.frame = requestAnimationFrame(tick);
    },
    pause() { state.playing = false; cancelAnimationFrame(state.frame); safeDraw(); },
    seek(t) { state.time = Math.min(model.duration, Math.max(0, Number(t) || 0)); if (!state.playing) safeDraw(); },
    info() {
      return { time: state.time, duration: model.duration, playing: state.playing, frames: state.frames,
               triangles: state.triangles, screenBox: state.screenBox, width: canvas.width, height: canvas.height,
               background: BACKGROUND.slice(), grid: GRID.slice() };
    },
  };
  canvas.odynPlayer = handle;

  // Draw at the size the canvas is shown at, in device pixels.
  const dpr = window.devicePixelRatio || 1;
  if (canvas.clientWidth > 0 && canvas.clientHeight > 0) {
    canvas.width = Math.round(canvas.clientWidth * dpr);
    canvas.height = Math.round(canvas.clientHeight * dpr);
  }
  if (safeDraw() && state.playing) state.frame = requestAnimationFrame(tick);
  return handle;
}
