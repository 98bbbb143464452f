// Validates a GLB with the Khronos glTF validator (npm gltf-validator), then
// checks what the validator does not and an odyn animation needs.
//
//   node validate_gltf.mjs FILE.glb [--deps CACHE_DIR]
//
// Exit 1 on:
//  * any validator error (warnings and infos are printed, not fatal);
//  * no node, no mesh primitive, or no animation: an empty but well-formed file
//    must not pass as an odyn animation;
//  * faces turned the wrong way. glTF front faces are counter-clockwise, and
//    viewers cull the back ones, so a writer that winds triangles the wrong way
//    shows the inside of its shapes; the validator accepts that. A triangle whose
//    winding disagrees with its NORMAL vertices is an error, and so is a
//    primitive with most of its faces pointing towards its own centre (odyn's
//    shapes are convex; this bound leaves room for concave meshes).
import fs from 'node:fs';
import { parseArgs, nodeModulesDir, requireFrom, runMain } from './deps.mjs';

// The JSON and BIN chunks of a GLB, or null if the header is not one (the
// validator has then already reported why).
function glbChunks(bytes) {
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20 || dv.getUint32(0, true) !== 0x46546c67 || dv.getUint32(16, true) !== 0x4e4f534a) return null;
  const length = dv.getUint32(12, true);
  let json;
  try {
    json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
  } catch {
    return null;
  }
  const binAt = 20 + length;
  const bin = binAt + 8 <= bytes.length && dv.getUint32(binAt + 4, true) === 0x004e4942
    ? new DataView(bytes.buffer, bytes.byteOffset + binAt + 8, dv.getUint32(binAt, true)) : null;
  return { json, bin };
}

// An accessor's values as numbers (only called on a file the validator passed).
function readAccessor(json, bin, index) {
  const a = json.accessors[index];
  const view = json.bufferViews[a.bufferView];
  const n = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[a.type];
  const [size, read] = {
    5126: [4, (o) => bin.getFloat32(o, true)], 5125: [4, (o) => bin.getUint32(o, true)],
    5123: [2, (o) => bin.getUint16(o, true)], 5121: [1, (o) => bin.getUint8(o)],
  }[a.componentType];
  const stride = view.byteStride || size * n;
  const base = (view.byteOffset || 0) + (a.byteOffset || 0);
  const out = new Float64Array(a.count * n);
  for (let i = 0; i < a.count; i++) for (let k = 0; k < n; k++) out[i * n + k] = read(base + i * stride + k * size);
  return out;
}

// Counts, per triangle primitive, the faces whose winding disagrees with NORMAL
// and the faces that point towards the primitive's centroid.
function checkWinding(json, bin) {
  const failures = [];
  let triangles = 0, againstNormal = 0;
  (json.meshes || []).forEach((mesh, m) => mesh.primitives.forEach((prim, p) => {
    if ((prim.mode ?? 4) !== 4 || prim.attributes.POSITION === undefined) return;
    const pos = readAccessor(json, bin, prim.attributes.POSITION);
    const nrm = prim.attributes.NORMAL !== undefined ? readAccessor(json, bin, prim.attributes.NORMAL) : null;
    const idx = prim.indices !== undefined ? readAccessor(json, bin, prim.indices)
      : Float64Array.from({ length: pos.length / 3 }, (_, i) => i); // unindexed: 0, 1, 2, ...
    const centre = [0, 0, 0];
    for (let i = 0; i < pos.length; i++) centre[i % 3] += pos[i] / (pos.length / 3);
    let inward = 0, wrong = 0, count = 0;
    for (let t = 0; t + 2 < idx.length; t += 3) {
      const [a, b, c] = [3 * idx[t], 3 * idx[t + 1], 3 * idx[t + 2]];
      const e1 = [0, 1, 2].map((k) => pos[b + k] - pos[a + k]);
      const e2 = [0, 1, 2].map((k) => pos[c + k] - pos[a + k]);
      const face = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
      const area2 = Math.hypot(...face);
      if (area2 < 1e-12) continue; // degenerate: the validator reports those itself
      count++;
      if (nrm) {
        const dot = [0, 1, 2].reduce((s, k) => s + face[k] * (nrm[a + k] + nrm[b + k] + nrm[c + k]), 0);
        if (dot < 0) wrong++;
      }
      const out = [0, 1, 2].reduce((s, k) => s + face[k] * ((pos[a + k] + pos[b + k] + pos[c + k]) / 3 - centre[k]), 0);
      if (out < 0) inward++;
    }
    triangles += count;
    againstNormal += wrong;
    const where = `mesh ${m} "${mesh.name ?? ''}" primitive ${p}`;
    if (wrong) failures.push(`${where}: ${wrong} of ${count} triangles are wound against their NORMAL`);
    if (count && inward > count / 2) failures.push(`${where}: ${inward} of ${count} triangles face inwards (clockwise winding?)`);
  }));
  return { failures, triangles, againstNormal };
}

runMain('validate_gltf', async () => {
  const { positional, options } = parseArgs(process.argv.slice(2), []);
  if (positional.length !== 1) throw new Error('usage: node validate_gltf.mjs FILE.glb [--deps CACHE_DIR]');
  const file = positional[0];
  const validator = requireFrom(nodeModulesDir(options))('gltf-validator');
  const started = Date.now();

  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: file,
    format: 'glb',        // odyn writes GLB only; a JSON file here is a mistake
    maxIssues: 0,         // unlimited: print every error
    writeTimestamp: false,
  });

  const issues = report.issues;
  const info = report.info || {};
  console.log(`validate_gltf: ${file} (${bytes.length} bytes), validator ${report.validatorVersion}`);
  console.log(`validate_gltf: errors ${issues.numErrors}, warnings ${issues.numWarnings}, ` +
              `infos ${issues.numInfos}, hints ${issues.numHints}`);
  const severityName = ['error', 'warning', 'info', 'hint'];
  for (const m of issues.messages) {
    console.log(`validate_gltf:   ${severityName[m.severity] ?? m.severity} ${m.code} at ${m.pointer ?? '?'}: ${m.message}`);
  }
  // The validator's report counts animations and draw calls but not nodes: read
  // the node array from the GLB's JSON chunk directly.
  const chunks = glbChunks(bytes);
  const nodeCount = chunks?.json?.nodes?.length ?? 0;
  console.log(`validate_gltf: nodes ${nodeCount}, materials ${info.materialCount ?? 0}, ` +
              `animations ${info.animationCount ?? 0}, draw calls ${info.drawCallCount ?? 0}, ` +
              `vertices ${info.totalVertexCount ?? 0}, triangles ${info.totalTriangleCount ?? 0}, ` +
              `generator "${info.generator ?? ''}"`);

  const failures = [];
  if (issues.numErrors > 0) failures.push(`${issues.numErrors} validator error(s)`);
  if (!(nodeCount > 0)) failures.push('no node');
  if (!(info.drawCallCount > 0)) failures.push('no mesh primitive');
  if (!(info.animationCount > 0)) failures.push('no animation');
  if (issues.numErrors === 0 && chunks?.bin) {
    const w = checkWinding(chunks.json, chunks.bin);
    console.log(`validate_gltf: winding: ${w.triangles} triangles, ${w.againstNormal} wound against NORMAL`);
    failures.push(...w.failures);
  }
  console.log(`validate_gltf: took ${((Date.now() - started) / 1000).toFixed(2)} s`);
  if (failures.length) {
    for (const f of failures) console.log(`validate_gltf: FAIL: ${f}`);
    return 1;
  }
  console.log('validate_gltf: PASS');
  return 0;
});
