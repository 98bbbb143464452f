// Renders a GLB with three.js in headless Chromium and checks the picture.
//
//   node render_gltf.mjs FILE.glb OUT.png [--time T] [--deps CACHE_DIR]
//
// A tiny HTTP server on 127.0.0.1 (ephemeral port) serves a page, the GLB and the
// installed three package; the page imports three and its GLTFLoader through an
// import map, poses the animation with an AnimationMixer at time T (default: the
// middle of the longest animation; clamped to its time range), and renders one
// 800 x 600 frame.
//
// The fixed view: vertical field of view 35 degrees, looking at the centre C of
// the scene's bounding box (world, glTF Y-up) from the direction (0.6, 0.5, 1.0)
// normalized, i.e. from front-right and above in odyn's Z-up frame (x forward, y
// left), at distance 1.15 R / sin(17.5 deg), R = half the box's diagonal, so
// the box's bounding sphere fits the picture. White background, ambient light
// plus a directional light from above the camera.
//
// The bounding box comes from three's Box3.setFromObject (not precise): the box
// of each mesh's geometry bounds, which GLTFLoader takes from the POSITION
// accessors' min/max. Its eight corners, projected by the camera, give the box on
// the screen where the model must be.
//
// Fails (exit 1) on a page error, a console error, a failed request, an empty
// scene, a blank picture (< 2% non-white pixels), drawn pixels outside the
// projected box (4 px slack), or drawn pixels spanning < 50% of its width or
// height. Prints the numbers it measured.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { parseArgs, nodeModulesDir, runMain } from './deps.mjs';
import { launch, watchPage } from './browser.mjs';
import { decodePng, measure, nearColour, checkPicture } from './png.mjs';

const WIDTH = 800;
const HEIGHT = 600;

const PAGE = `<!doctype html>
<html><head><meta charset="utf-8"><title>odyn glTF render check</title>
<style>html, body { margin: 0; background: #fff; } canvas { display: block; }</style>
<script type="importmap">
{ "imports": { "three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/" } }
</script></head>
<body><canvas id="view"></canvas>
<script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

window.odynRender = async (width, height, requestedTime) => {
  // Fetched here rather than by GLTFLoader.loadAsync: its streaming progress reader
  // makes Chromium report the request as aborted (net::ERR_ABORTED) now and then.
  const response = await fetch('/model.glb');
  const gltf = await new GLTFLoader().parseAsync(await response.arrayBuffer(), '');
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(gltf.scene);

  const clips = gltf.animations;
  const duration = clips.length ? Math.max(...clips.map((c) => c.duration)) : 0;
  const time = Math.min(duration, Math.max(0, requestedTime ?? duration / 2));
  if (clips.length) {
    const mixer = new THREE.AnimationMixer(gltf.scene);
    for (const clip of clips) {
      // Play once and hold the last pose: by default the mixer loops, and t = end
      // would show the first frame.
      const action = mixer.clipAction(clip);
      action.setLoop(THREE.LoopOnce, 1);
      action.clampWhenFinished = true;
      action.play();
    }
    mixer.setTime(time);
  }
  scene.updateMatrixWorld(true);

  const box = new THREE.Box3().setFromObject(gltf.scene);
  let meshes = 0;
  gltf.scene.traverse((o) => { if (o.isMesh) meshes++; });
  const result = { time, duration, meshes, clips: clips.length, nodes: gltf.parser.json.nodes?.length ?? 0 };
  if (box.isEmpty()) return { ...result, empty: true };

  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2 || 1;
  const fov = 35;
  const camera = new THREE.PerspectiveCamera(fov, width / height, radius / 100, radius * 100);
  const distance = 1.15 * radius / Math.sin(THREE.MathUtils.degToRad(fov / 2));
  const direction = new THREE.Vector3(0.6, 0.5, 1.0).normalize();
  camera.position.copy(centre).addScaledVector(direction, distance);
  camera.lookAt(centre);
  camera.updateMatrixWorld(true);

  scene.add(new THREE.AmbientLight(0xffffff, 1.0));
  const sun = new THREE.DirectionalLight(0xffffff, 2.5);
  sun.position.copy(camera.position).add(new THREE.Vector3(0, 2 * radius, 0));
  sun.target.position.copy(centre);
  scene.add(sun, sun.target);

  const canvas = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height);
  renderer.render(scene, camera);

  // The box on the screen: the eight corners projected, in canvas pixels (y down).
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let k = 0; k < 8; k++) {
    const p = new THREE.Vector3(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y,
                                k & 4 ? box.max.z : box.min.z).project(camera);
    const sx = (p.x + 1) / 2 * width, sy = (1 - p.y) / 2 * height;
    x0 = Math.min(x0, sx); x1 = Math.max(x1, sx); y0 = Math.min(y0, sy); y1 = Math.max(y1, sy);
  }
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const r3 = (v) => v.toArray().map((c) => +c.toFixed(3));
  return {
    ...result,
    box: { min: r3(box.min), max: r3(box.max) },
    camera: { position: r3(camera.position), target: r3(centre), fov, distance: +distance.toFixed(3) },
    screenBox: { x0, y0, x1, y1 },
    triangles: renderer.info.render.triangles,
    gl: gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER),
  };
};
window.odynReady = true;
</script></body></html>`;

// Serves the page, the model and the three package; nothing else, GET only.
function startServer(glbPath, threeDir) {
  const types = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json' };
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://localhost');
    const send = (status, type, body) => {
      const bytes = Buffer.from(body);
      res.writeHead(status, { 'content-type': type, 'content-length': bytes.length, 'cache-control': 'no-store' });
      res.end(bytes);
    };
    if (req.method !== 'GET') return send(405, 'text/plain', 'GET only');
    if (url.pathname === '/') return send(200, 'text/html; charset=utf-8', PAGE);
    if (url.pathname === '/model.glb') return send(200, 'model/gltf-binary', fs.readFileSync(glbPath));
    if (url.pathname === '/favicon.ico') return send(204, 'image/x-icon', '');
    if (url.pathname.startsWith('/three/')) {
      const file = path.resolve(threeDir, '.' + decodeURIComponent(url.pathname.slice('/three'.length)));
      if (file.startsWith(threeDir + path.sep) && fs.existsSync(file) && fs.statSync(file).isFile()) {
        return send(200, types[path.extname(file)] || 'application/octet-stream', fs.readFileSync(file));
      }
    }
    send(404, 'text/plain', 'not found');
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

runMain('render_gltf', async () => {
  const { positional, options } = parseArgs(process.argv.slice(2), ['time']);
  if (positional.length !== 2) throw new Error('usage: node render_gltf.mjs FILE.glb OUT.png [--time T] [--deps CACHE_DIR]');
  const [glbPath, outPng] = positional.map((p) => path.resolve(p));
  let time = null;
  if (options.time !== undefined) {
    time = Number(options.time);
    if (!Number.isFinite(time)) throw new Error(`--time ${options.time} is not a number`);
  }
  if (!fs.existsSync(glbPath)) throw new Error(`${glbPath} does not exist`);
  const modules = nodeModulesDir(options);
  const started = Date.now();

  const server = await startServer(glbPath, path.join(modules, 'three'));
  const browser = await launch(modules);
  const failures = [];
  let result = null, png = null, problems = [], notes = [];
  try {
    const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
    ({ problems, notes } = watchPage(page));
    await page.goto(`http://127.0.0.1:${server.address().port}/`, { waitUntil: 'load', timeout: 30000 });
    await page.waitForFunction(() => window.odynReady === true, null, { timeout: 30000 });
    try {
      result = await page.evaluate(([w, h, t]) => window.odynRender(w, h, t), [WIDTH, HEIGHT, time]);
    } catch (err) {
      // three.js refused the file: report its message (first line, not its stack).
      failures.push(`three.js could not load or render the file: ${String(err.message).split('\n')[0]}`);
    }
    if (result && !result.empty) png = await page.locator('#view').screenshot({ type: 'png', timeout: 30000 });
  } finally {
    await browser.close();
    server.close();
  }
  failures.unshift(...problems);
  for (const n of notes) console.log(`render_gltf: ${n}`);

  if (result) {
    console.log(`render_gltf: ${glbPath} at t = ${result.time} s of ${result.duration} s: ` +
                `${result.nodes} nodes, ${result.meshes} meshes, ${result.clips} animations`);
    if (result.empty) failures.push('the scene is empty (no mesh, no bounding box)');
  }
  if (result && result.gl) {
    console.log(`render_gltf: WebGL renderer ${result.gl}, ${result.triangles} triangles drawn`);
    console.log(`render_gltf: bounding box min ${result.box.min} max ${result.box.max}; ` +
                `camera at ${result.camera.position} looking at ${result.camera.target}, fov ${result.camera.fov}`);
  }
  if (png) {
    fs.writeFileSync(outPng, png);
    const img = decodePng(png);
    if (img.width !== WIDTH || img.height !== HEIGHT) failures.push(`screenshot is ${img.width} x ${img.height}, not ${WIDTH} x ${HEIGHT}`);
    const m = measure(img, nearColour([255, 255, 255], 8));
    const { failures: pictureFailures, numbers } = checkPicture(m, result.screenBox);
    failures.push(...pictureFailures);
    console.log(`render_gltf: picture ${outPng}: ${JSON.stringify(numbers)}`);
  } else {
    fs.rmSync(outPng, { force: true }); // no stale picture from an earlier run
  }
  console.log(`render_gltf: took ${((Date.now() - started) / 1000).toFixed(2)} s`);
  if (failures.length) {
    for (const f of failures) console.log(`render_gltf: FAIL: ${f}`);
    return 1;
  }
  console.log('render_gltf: PASS');
  return 0;
});
