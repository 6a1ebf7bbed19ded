#!/usr/bin/env node
/*
 * check-output.mjs — reads a PLMIFC01 file written by ifc-export.mjs back,
 * validates its structure and prints a summary:
 *   element / space / mesh / triangle counts, overall bounding box (m, IFC
 *   frame, Z up), per-storey element count and lowest Z, a few spaces (name,
 *   long name, stated volume vs. volume of the space's mesh), and a winding
 *   check expecting counter-clockwise-from-outside triangles:
 *     vertices are welded by position and each mesh is split into connected
 *     shells; a shell is "closed" when every edge is used equally often in
 *     both directions (closed and consistently oriented). A closed shell is
 *     wound outward iff its signed volume (divergence theorem) is positive,
 *     and then every one of its triangles is. Reported: fraction of triangles
 *     in closed shells that are outward; triangles of open / inconsistently
 *     oriented shells cannot be judged this way and are counted separately.
 *
 * Usage: node check-output.mjs OUTPUT.bin [--spaces N]
 * Exit:  0 if the file is well formed, 2 otherwise (one line on stderr).
 */

import fs from 'node:fs';

const args = process.argv.slice(2);
const file = args.find((a) => !a.startsWith('--'));
const spacesToShow = args.includes('--spaces') ? Number(args[args.indexOf('--spaces') + 1]) || 0 : 5;
function fail(msg) {
  process.stderr.write(`check-output: ${file ?? '(no file)'}: ${msg}\n`);
  process.exit(2);
}
if (!file) fail('usage: node check-output.mjs OUTPUT.bin [--spaces N]');

let buf;
try { buf = fs.readFileSync(file); } catch (e) { fail(`cannot read: ${e.message}`); }
let off = 0;
const need = (n, what) => { if (off + n > buf.length) fail(`truncated while reading ${what} at byte ${off}`); };
const u32 = (what) => { need(4, what); const v = buf.readUInt32LE(off); off += 4; return v; };

need(8, 'magic');
if (buf.toString('ascii', 0, 8) !== 'PLMIFC01') fail('bad magic (expected PLMIFC01)');
off = 8;
const jsonLen = u32('json length');
need(jsonLen, 'json');
let header;
try { header = JSON.parse(buf.toString('utf8', off, off + jsonLen)); } catch (e) { fail(`bad JSON: ${e.message}`); }
off += jsonLen;
const elements = header.elements;
if (!Array.isArray(elements)) fail('JSON has no elements array');

const meshCount = u32('mesh count');
const box = { min: [Infinity, Infinity, Infinity], max: [-Infinity, -Infinity, -Infinity] };
const hasMesh = new Uint8Array(elements.length);
const meshVolume = new Float64Array(elements.length);   // summed signed volume per element
const elemMinZ = new Float64Array(elements.length).fill(Infinity);
let triangles = 0, vertices = 0;
let outTris = 0, inTris = 0, openTris = 0;  // triangles in closed outward / closed inward / open meshes
const inwardMeshes = [];

for (let r = 0; r < meshCount; r++) {
  const ei = u32('elementIndex'), nv = u32('vertexCount'), nt = u32('triangleCount');
  if (ei >= elements.length) fail(`mesh ${r}: element index ${ei} out of range`);
  need(nv * 24 + nt * 12, `mesh ${r} data`);
  const p = new Float64Array(nv * 3);
  for (let i = 0; i < nv * 3; i++) p[i] = buf.readDoubleLE(off + i * 8);
  off += nv * 24;
  const ix = new Uint32Array(nt * 3);
  for (let i = 0; i < nt * 3; i++) {
    ix[i] = buf.readUInt32LE(off + i * 4);
    if (ix[i] >= nv) fail(`mesh ${r}: index ${ix[i]} >= vertexCount ${nv}`);
  }
  off += nt * 12;
  hasMesh[ei] = 1;
  triangles += nt; vertices += nv;

  let cx = 0, cy = 0, cz = 0;
  for (let i = 0; i < nv; i++) {
    const x = p[i * 3], y = p[i * 3 + 1], z = p[i * 3 + 2];
    if (!Number.isFinite(x + y + z)) fail(`mesh ${r}: non-finite position`);
    box.min[0] = Math.min(box.min[0], x); box.max[0] = Math.max(box.max[0], x);
    box.min[1] = Math.min(box.min[1], y); box.max[1] = Math.max(box.max[1], y);
    box.min[2] = Math.min(box.min[2], z); box.max[2] = Math.max(box.max[2], z);
    elemMinZ[ei] = Math.min(elemMinZ[ei], z);
    cx += x; cy += y; cz += z;
  }
  cx /= nv || 1; cy /= nv || 1; cz /= nv || 1;

  // Signed volume relative to the mesh centroid (numerically stable far from the origin).
  let vol = 0;
  for (let t = 0; t < nt * 3; t += 3) {
    const a = ix[t] * 3, b = ix[t + 1] * 3, c = ix[t + 2] * 3;
    const ax = p[a] - cx, ay = p[a + 1] - cy, az = p[a + 2] - cz;
    const bx = p[b] - cx, by = p[b + 1] - cy, bz = p[b + 2] - cz;
    const qx = p[c] - cx, qy = p[c + 1] - cy, qz = p[c + 2] - cz;
    vol += (ax * (by * qz - bz * qy) - ay * (bx * qz - bz * qx) + az * (bx * qy - by * qx)) / 6;
  }
  meshVolume[ei] += vol;

  // Closedness: weld vertices (0.01 mm grid); a shell is closed and
  // consistently oriented when every directed edge a->b is matched by as many b->a.
  const weld = new Map(), wid = new Uint32Array(nv);
  for (let i = 0; i < nv; i++) {
    const k = `${Math.round(p[i * 3] * 1e5)},${Math.round(p[i * 3 + 1] * 1e5)},${Math.round(p[i * 3 + 2] * 1e5)}`;
    let w = weld.get(k);
    if (w === undefined) { w = weld.size; weld.set(k, w); }
    wid[i] = w;
  }
  // Judge each connected component (shell) on its own: union-find over welded vertices.
  const parent = new Int32Array(weld.size).map((_, i) => i);
  const find = (x) => { while (parent[x] !== x) { parent[x] = parent[parent[x]]; x = parent[x]; } return x; };
  for (let t = 0; t < nt * 3; t += 3) {
    const r0 = find(wid[ix[t]]);
    parent[find(wid[ix[t + 1]])] = r0;
    parent[find(wid[ix[t + 2]])] = r0;
  }
  const comps = new Map(); // root -> {tris, vol, edges: Map("lo,hi" -> #lo->hi minus #hi->lo)}
  for (let t = 0; t < nt * 3; t += 3) {
    const w = [wid[ix[t]], wid[ix[t + 1]], wid[ix[t + 2]]];
    const root = find(w[0]);
    let comp = comps.get(root);
    if (!comp) { comp = { tris: 0, vol: 0, edges: new Map() }; comps.set(root, comp); }
    comp.tris++;
    if (w[0] === w[1] || w[1] === w[2] || w[0] === w[2]) continue; // degenerate after welding
    const a = ix[t] * 3, b = ix[t + 1] * 3, c = ix[t + 2] * 3;
    const ax = p[a] - cx, ay = p[a + 1] - cy, az = p[a + 2] - cz;
    const bx = p[b] - cx, by = p[b + 1] - cy, bz = p[b + 2] - cz;
    const qx = p[c] - cx, qy = p[c + 1] - cy, qz = p[c + 2] - cz;
    comp.vol += (ax * (by * qz - bz * qy) - ay * (bx * qz - bz * qx) + az * (bx * qy - by * qx)) / 6;
    for (let e = 0; e < 3; e++) {
      const u = w[e], v = w[(e + 1) % 3];
      const k = u < v ? `${u},${v}` : `${v},${u}`;
      comp.edges.set(k, (comp.edges.get(k) ?? 0) + (u < v ? 1 : -1));
    }
  }
  for (const comp of comps.values()) {
    let closed = comp.edges.size > 0;
    for (const d of comp.edges.values()) if (d !== 0) { closed = false; break; }
    if (!closed) openTris += comp.tris;
    else if (comp.vol > 0) outTris += comp.tris;
    else { inTris += comp.tris; if (!inwardMeshes.includes(ei)) inwardMeshes.push(ei); }
  }
}
if (off !== buf.length) fail(`${buf.length - off} trailing bytes after last mesh`);

const missing = elements.filter((_, i) => !hasMesh[i]).length;
const spaces = elements.map((e, i) => [e, i]).filter(([e]) => e.isSpace);
const pct = (a, b) => (b ? (100 * a / b).toFixed(2) + '%' : 'n/a');
const f3 = (v) => v.toFixed(3);

console.log(`file:       ${file} (${buf.length} bytes)`);
console.log(`schema:     ${header.schema}, lengthUnitM ${header.lengthUnitM}, skippedGeometries ${header.skippedGeometries}`);
console.log(`elements:   ${elements.length} (${spaces.length} spaces), meshes ${meshCount}, vertices ${vertices}, triangles ${triangles}` +
  (missing ? `, WARNING ${missing} elements without mesh` : ''));
console.log(`bbox (m):   min ${box.min.map(f3).join(', ')}  max ${box.max.map(f3).join(', ')}  ` +
  `size ${box.max.map((v, i) => f3(v - box.min[i])).join(' x ')}`);
console.log(`winding:    outward ${pct(outTris, outTris + inTris)} of ${outTris + inTris} triangles in closed shells ` +
  `(${inTris} inward); ${openTris} triangles (${pct(openTris, triangles)}) in open/inconsistent shells not judged` +
  (inwardMeshes.length ? `; inward: ${inwardMeshes.slice(0, 5).map((i) => `#${elements[i].expressId} ${elements[i].type}`).join(', ')}` : ''));

const storeys = new Map();
elements.forEach((e, i) => {
  const s = storeys.get(e.storey) ?? { n: 0, zs: [] };
  s.n++; if (Number.isFinite(elemMinZ[i])) s.zs.push(elemMinZ[i]);
  storeys.set(e.storey, s);
});
for (const [name, s] of storeys) {
  s.zs.sort((a, b) => a - b);
  const median = s.zs.length ? s.zs[Math.floor(s.zs.length / 2)] : NaN;
  console.log(`storey:     ${JSON.stringify(name)}: ${s.n} elements, lowest z ${f3(s.zs[0] ?? NaN)}, median element min z ${f3(median)}`);
}
for (const [e, i] of spaces.slice(0, spacesToShow)) {
  console.log(`space:      #${e.expressId} ${JSON.stringify(e.name)} / ${JSON.stringify(e.longName)} storey ${JSON.stringify(e.storey)} ` +
    `volumeM3 ${e.volumeM3 < 0 ? -1 : e.volumeM3.toFixed(3)}, mesh volume ${meshVolume[i].toFixed(3)}`);
}
