#!/usr/bin/env node
/*
 * ifc-export.mjs — Plumb's IFC exporter (Node.js + web-ifc).
 *
 * Usage:   node ifc-export.mjs INPUT.ifc OUTPUT.bin
 * Exit:    0 on success (one summary line on stdout);
 *          2 on failure (one line on stderr: "ifc-export: <file>: <reason>").
 *
 * Reads an IFC-SPF (STEP) file with web-ifc and writes the PLMIFC01 interchange
 * file that Plumb's C++ side reads.
 *
 * ---------------------------------------------------------------------------
 * PLMIFC01 format (all integers/floats little-endian, no padding)
 *   char[8]  magic             "PLMIFC01"
 *   u32      jsonByteLength
 *   u8[]     json              UTF-8 JSON, jsonByteLength bytes:
 *     { "schema": "IFC4",            // GetModelSchema(), e.g. IFC2X3, IFC4, IFC4X3
 *       "lengthUnitM": 0.001,        // IFC length unit in metres (information only:
 *                                    //  positions below are already in metres)
 *       "skippedGeometries": 0,      // placed geometries dropped as unusable
 *       "elements": [                // index in this array = elementIndex below
 *         { "expressId": 123, "globalId": "...", "type": "IfcWall",
 *           "name": "...",           // "" when missing
 *           "storey": "...",         // containing IfcBuildingStorey name, "" if none
 *           "isSpace": false,
 *           "longName": "",          // IfcSpace.LongName ("" for non-spaces)
 *           "volumeM3": -1 } ] }     // IfcSpace volume in m^3, -1 if unknown/non-space
 *   u32      meshCount
 *   meshCount x {
 *     u32      elementIndex
 *     u32      vertexCount
 *     u32      triangleCount
 *     f64[3*vertexCount]   positions x,y,z — metres, IFC world frame (Z up),
 *                          NOT re-centred
 *     u32[3*triangleCount] indices, 0-based into this record's vertices,
 *                          counter-clockwise seen from outside (outward normals)
 *   }
 * This exporter writes exactly one mesh record per element (all of the
 * element's placed geometries merged); every listed element has one record.
 * ---------------------------------------------------------------------------
 *
 * What is exported: every product web-ifc's StreamAllMeshes yields (it skips
 * IfcSpace and IfcOpeningElement), plus every IfcSpace (StreamAllMeshesWithTypes).
 * Openings are not exported (web-ifc already subtracts them from their hosts).
 * Storey: via IfcRelContainedInSpatialStructure, walking up IfcRelAggregates /
 * IfcRelNests (spaces, stair flights, curtain-wall parts...) and, as a last
 * resort, door/window -> opening -> host wall. Space volume: IfcQuantityVolume
 * (Net > Gross > other), else an IfcVolumeMeasure property (Revit psets),
 * converted with the quantity's unit or the project's volume unit.
 *
 * Coordinate frame, checked on the test models: web-ifc scales geometry to
 * metres (its applyLinearScalingFactor default) and then applies its fixed
 * "Z-up -> Y-up" normalisation, webifc = (x, z, -y). With
 * COORDINATE_TO_ORIGIN=false the coordination matrix is identity (no shift).
 * We undo the normalisation with the proper rotation IFC = (wx, -wz, wy)
 * (determinant +1, so triangle winding is unchanged). Evidence: storey
 * elevations match element bottoms on Z, slabs are thin along Z, window/door
 * IfcLocalPlacement origins composed by hand land on their mesh corners in X
 * and Y, mm models (IfcOpenHouse, example) come out in metres, and triangle
 * winding agrees with web-ifc's vertex normals (and closed shells have
 * positive signed volume, see check-output.mjs).
 */

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import vm from 'node:vm';

const require = createRequire(import.meta.url);
const TOOL = 'ifc-export';
const MAGIC = 'PLMIFC01';

// ---------------------------------------------------------------------------
// Failure handling: one line on stderr, exit code 2, never a stack trace.

class ExportError extends Error {}

let currentInput = null;
function fail(reason) {
  const msg = String(reason).replace(/\s+/g, ' ').trim() || 'unknown error';
  process.stderr.write(currentInput == null ? `${TOOL}: ${msg}\n` : `${TOOL}: ${currentInput}: ${msg}\n`);
  process.exit(2);
}
process.on('uncaughtException', (e) => fail(`internal error: ${e?.message ?? e}`));
process.on('unhandledRejection', (e) => fail(`internal error: ${e?.message ?? e}`));

// ---------------------------------------------------------------------------
// web-ifc loading. web-ifc's wasm module prints its own diagnostics through
// console.log/console.error, which it binds while Init() runs; route them
// through a filter so they are counted (reported in the summary) instead of
// mixed into our output.

// web-ifc's API is a 6 MB script whose compilation takes most of a small export (~0.4 s of
// ~0.5 s). Its V8 code cache is kept in the user's cache folder, keyed by the package file and
// the Node version, and rebuilt whenever V8 rejects it; any cache problem falls back to a plain
// require.
function cacheFolder() {
  const base = process.env.XDG_CACHE_HOME || path.join(os.homedir(), '.cache');
  return path.join(base, 'plumb');
}

function requireWithCodeCache(id) {
  const file = require.resolve(id);
  const stat = fs.statSync(file);
  const key = `${id}-${stat.size}-${Math.trunc(stat.mtimeMs)}-${process.version}-${process.arch}`;
  const cacheFile = path.join(cacheFolder(), `${key.replace(/[^A-Za-z0-9.-]/g, '_')}.v8cache`);
  let cachedData;
  try {
    cachedData = fs.readFileSync(cacheFile);
  } catch {
    cachedData = undefined;
  }
  const source = fs.readFileSync(file, 'utf8');
  const wrapper = `(function (exports, require, module, __filename, __dirname) {${source}\n})`;
  const script = new vm.Script(wrapper, { filename: file, cachedData });
  const module = { exports: {} };
  script.runInThisContext().call(module.exports, module.exports, createRequire(file), module, file,
    path.dirname(file));
  if (cachedData === undefined || script.cachedDataRejected) {
    try {
      fs.mkdirSync(cacheFolder(), { recursive: true });
      const temporary = `${cacheFile}.${process.pid}.tmp`;
      fs.writeFileSync(temporary, script.createCachedData());
      fs.renameSync(temporary, cacheFile);
    } catch {
      // A read-only home only costs the compile time.
    }
  }
  return module.exports;
}

let WebIFC;
try {
  try {
    WebIFC = requireWithCodeCache('web-ifc');
  } catch (e) {
    if (e?.code === 'MODULE_NOT_FOUND') throw e;
    WebIFC = require('web-ifc');
  }
} catch (e) {
  fail(`cannot load the web-ifc package (run "npm ci" in ${path.dirname(new URL(import.meta.url).pathname)}): ${e.message}`);
}

const webIfcMessages = new Map(); // message (ids stripped) -> count
function installWebIfcLogFilter() {
  for (const level of ['log', 'warn', 'error']) {
    const original = console[level].bind(console);
    console[level] = (...args) => {
      const text = args.map(String).join(' ');
      if (text.startsWith('[WEB-IFC]') || text.startsWith('ERROR: ') || text.startsWith('WARN: ')) {
        const key = text.replace(/[#\s]*\d+\s*$/, '').trim();
        webIfcMessages.set(key, (webIfcMessages.get(key) ?? 0) + 1);
        return;
      }
      original(...args);
    };
  }
}

// ---------------------------------------------------------------------------
// Small accessors for web-ifc's line objects (unflattened GetLine results).

/** Express ID of a reference handle ({type: 5, value: id}), or null. */
function ref(h) {
  if (typeof h === 'number') return h;
  if (h && typeof h === 'object' && h.type === 5 && typeof h.value === 'number') return h.value;
  return null;
}
/** String value of an IfcLabel/IfcText/... attribute, "" when missing. */
function str(a) {
  if (a == null) return '';
  const v = typeof a === 'object' ? a.value : a;
  return v == null ? '' : String(v);
}
/** Numeric value of a measure attribute, or NaN. */
function num(a) {
  if (a == null) return NaN;
  const v = typeof a === 'object' ? a.value : a;
  return typeof v === 'number' ? v : parseFloat(v);
}
function list(a) {
  if (a == null) return [];
  return Array.isArray(a) ? a : [a];
}

// ---------------------------------------------------------------------------
// Units.

const SI_PREFIX = {
  EXA: 1e18, PETA: 1e15, TERA: 1e12, GIGA: 1e9, MEGA: 1e6, KILO: 1e3, HECTO: 1e2,
  DECA: 1e1, DECI: 1e-1, CENTI: 1e-2, MILLI: 1e-3, MICRO: 1e-6, NANO: 1e-9,
  PICO: 1e-12, FEMTO: 1e-15, ATTO: 1e-18,
};
const SI_POWER = { METRE: 1, SQUARE_METRE: 2, CUBIC_METRE: 3 };

/** Factor converting a value in the given IfcNamedUnit to SI (m, m^2, m^3). */
function unitToSI(api, modelID, unitID, depth = 0) {
  if (unitID == null || depth > 8) return null;
  const u = api.GetLine(modelID, unitID);
  if (!u) return null;
  if (u.type === WebIFC.IFCSIUNIT) {
    const prefix = u.Prefix ? SI_PREFIX[str(u.Prefix)] ?? 1 : 1;
    const power = SI_POWER[str(u.Name)] ?? 1;
    return prefix ** power;
  }
  if (u.type === WebIFC.IFCCONVERSIONBASEDUNIT || u.type === WebIFC.IFCCONVERSIONBASEDUNITWITHOFFSET) {
    const mwu = api.GetLine(modelID, ref(u.ConversionFactor));
    const value = num(mwu?.ValueComponent);
    const base = unitToSI(api, modelID, ref(mwu?.UnitComponent), depth + 1);
    return Number.isFinite(value) && base != null ? value * base : null;
  }
  return null;
}

/** {length, volume}: project unit factors to m and m^3 (from IfcProject.UnitsInContext). */
function readProjectUnits(api, modelID, projectID) {
  const result = { length: null, volume: null };
  const project = api.GetLine(modelID, projectID);
  const assignment = api.GetLine(modelID, ref(project?.UnitsInContext));
  for (const h of list(assignment?.Units)) {
    const id = ref(h);
    if (id == null) continue;
    const u = api.GetLine(modelID, id);
    const kind = str(u?.UnitType);
    if (kind === 'LENGTHUNIT' && result.length == null) result.length = unitToSI(api, modelID, id);
    if (kind === 'VOLUMEUNIT' && result.volume == null) result.volume = unitToSI(api, modelID, id);
  }
  return result;
}

// ---------------------------------------------------------------------------
// Spatial structure: element -> containing IfcBuildingStorey name.

/**
 * Builds a child -> parent map from the spatial/decomposition relationships, in
 * priority order (the first relationship found for a child wins):
 *   IfcRelContainedInSpatialStructure (element in storey/space/building),
 *   IfcRelAggregates (storey->space, stair->flight, curtain wall->parts),
 *   IfcRelNests, and as a last resort door/window -> opening -> host wall
 *   (IfcRelFillsElement / IfcRelVoidsElement).
 */
function buildParentMap(api, modelID) {
  const parent = new Map();
  const rels = [
    [WebIFC.IFCRELCONTAINEDINSPATIALSTRUCTURE, 'RelatedElements', 'RelatingStructure'],
    [WebIFC.IFCRELAGGREGATES, 'RelatedObjects', 'RelatingObject'],
    [WebIFC.IFCRELNESTS, 'RelatedObjects', 'RelatingObject'],
    [WebIFC.IFCRELFILLSELEMENT, 'RelatedBuildingElement', 'RelatingOpeningElement'],
    [WebIFC.IFCRELVOIDSELEMENT, 'RelatedOpeningElement', 'RelatingBuildingElement'],
  ];
  for (const [typeCode, childKey, parentKey] of rels) {
    if (typeCode == null) continue;
    for (const relID of api.GetLineIDsWithType(modelID, typeCode)) {
      let rel;
      try { rel = api.GetLine(modelID, relID); } catch { continue; }
      const p = ref(rel?.[parentKey]);
      if (p == null) continue;
      for (const c of list(rel[childKey])) {
        const cid = ref(c);
        if (cid != null && cid !== p && !parent.has(cid)) parent.set(cid, p);
      }
    }
  }
  return parent;
}

function makeStoreyResolver(api, modelID, parent, lengthUnitM) {
  const storeyName = new Map(); // storey id -> name
  for (const id of api.GetLineIDsWithType(modelID, WebIFC.IFCBUILDINGSTOREY)) {
    const s = api.GetLine(modelID, id);
    let name = str(s?.Name) || str(s?.LongName);
    if (!name) {
      // Unnamed storeys happen in real files: name them by elevation so they stay distinct.
      const elevation = Number(s?.Elevation?.value);
      name = Number.isFinite(elevation)
        ? `Storey at ${elevation * lengthUnitM >= 0 ? '+' : ''}${(elevation * lengthUnitM).toFixed(2)} m`
        : `Storey #${id}`;
    }
    storeyName.set(id, name);
  }
  const cache = new Map();
  return (id) => {
    const seen = [];
    let cur = id, found = '';
    for (let depth = 0; cur != null && depth < 64; depth++) {
      if (cache.has(cur)) { found = cache.get(cur); break; }
      if (storeyName.has(cur)) { found = storeyName.get(cur); break; }
      seen.push(cur);
      cur = parent.get(cur);
      if (seen.includes(cur)) break; // cyclic relationships: give up
    }
    for (const s of seen) cache.set(s, found);
    return found;
  };
}

// ---------------------------------------------------------------------------
// Space volumes.

/** Preference among several volume values attached to one space. */
function volumeNameRank(name) {
  if (/net/i.test(name)) return 3;            // NetVolume, Netto-Volumen
  if (/gross|brutto/i.test(name)) return 2;   // GrossVolume, Brutto-Volumen
  if (/vol/i.test(name)) return 1;            // Volume, Volumen
  return 0;
}

/**
 * Map space id -> volume in m^3 for the given spaces. Sources, best first:
 * IfcQuantityVolume in an IfcElementQuantity (Qto), then an
 * IfcPropertySingleValue holding an IfcVolumeMeasure (e.g. Revit's
 * "PSet_Revit_Dimensions.Volume"). Values use the quantity's own Unit if given,
 * else the project's volume unit (else the length unit cubed).
 */
function readSpaceVolumes(api, modelID, spaceIDs, projectVolumeToM3) {
  const best = new Map(); // space -> {rank, m3}
  if (spaceIDs.size === 0) return new Map();
  const offer = (spaces, rank, value, unitID) => {
    if (!Number.isFinite(value) || value < 0) return;
    const f = unitID != null ? unitToSI(api, modelID, unitID) ?? projectVolumeToM3 : projectVolumeToM3;
    for (const s of spaces) {
      const prev = best.get(s);
      if (!prev || rank > prev.rank) best.set(s, { rank, m3: value * f });
    }
  };
  for (const relID of api.GetLineIDsWithType(modelID, WebIFC.IFCRELDEFINESBYPROPERTIES)) {
    let rel;
    try { rel = api.GetLine(modelID, relID); } catch { continue; }
    const spaces = list(rel?.RelatedObjects).map(ref).filter((id) => spaceIDs.has(id));
    if (spaces.length === 0) continue;
    // IFC4 allows an IfcPropertySetDefinitionSet (a list) here.
    for (const defID of list(rel.RelatingPropertyDefinition).map(ref)) {
      if (defID == null) continue;
      const def = api.GetLine(modelID, defID);
      if (def?.type === WebIFC.IFCELEMENTQUANTITY) {
        for (const qID of list(def.Quantities).map(ref)) {
          const q = qID != null ? api.GetLine(modelID, qID) : null;
          if (q?.type !== WebIFC.IFCQUANTITYVOLUME) continue;
          offer(spaces, 10 + volumeNameRank(str(q.Name)), num(q.VolumeValue), ref(q.Unit));
        }
      } else if (def?.type === WebIFC.IFCPROPERTYSET) {
        for (const pID of list(def.HasProperties).map(ref)) {
          const p = pID != null ? api.GetLine(modelID, pID) : null;
          if (p?.type !== WebIFC.IFCPROPERTYSINGLEVALUE) continue;
          const v = p.NominalValue;
          if (!v || String(v.name).toUpperCase() !== 'IFCVOLUMEMEASURE') continue;
          offer(spaces, volumeNameRank(str(p.Name)), num(v), ref(p.Unit));
        }
      }
    }
  }
  return new Map([...best].map(([k, v]) => [k, v.m3]));
}

// ---------------------------------------------------------------------------
// Geometry.

/**
 * Turns one placed geometry into positions (Float64Array, IFC frame, metres)
 * and triangle indices (Uint32Array). Returns EMPTY for pieces without
 * triangles (e.g. a wall's "Axis" polyline representation: not an error) and
 * null if the piece is unusable (counted as skipped).
 * `stats` accumulates the winding check against web-ifc's vertex normals.
 */
const EMPTY = Symbol('empty');
function convertPiece(api, modelID, placed, stats) {
  const T = placed.flatTransformation; // column-major 4x4, web-ifc frame, metres
  const g = api.GetGeometry(modelID, placed.geometryExpressID);
  let v, ix;
  try {
    v = api.GetVertexArray(g.GetVertexData(), g.GetVertexDataSize());   // x y z nx ny nz
    ix = api.GetIndexArray(g.GetIndexData(), g.GetIndexDataSize());
  } finally {
    g.delete?.();
  }
  if (v.length === 0 && ix.length === 0) return EMPTY;
  const vertexCount = Math.floor(v.length / 6);
  if (vertexCount === 0 || ix.length < 3 || ix.length % 3 !== 0 || v.length % 6 !== 0) return null;
  if (!T || T.length !== 16 || !T.every(Number.isFinite)) return null;

  // M = C * T, where C maps web-ifc (x, y, z) -> IFC (x, -z, y). Rows of M:
  const m = [
    T[0], T[4], T[8], T[12],
    -T[2], -T[6], -T[10], -T[14],
    T[1], T[5], T[9], T[13],
  ];
  // Normals transform with the inverse transpose (cofactor matrix / det).
  const c00 = m[5] * m[10] - m[6] * m[9], c01 = m[6] * m[8] - m[4] * m[10], c02 = m[4] * m[9] - m[5] * m[8];
  const c10 = m[2] * m[9] - m[1] * m[10], c11 = m[0] * m[10] - m[2] * m[8], c12 = m[1] * m[8] - m[0] * m[9];
  const c20 = m[1] * m[6] - m[2] * m[5], c21 = m[2] * m[4] - m[0] * m[6], c22 = m[0] * m[5] - m[1] * m[4];
  const det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  if (!(Math.abs(det) > 1e-300)) return null;

  const pos = new Float64Array(vertexCount * 3);
  const nrm = new Float64Array(vertexCount * 3);
  for (let i = 0; i < vertexCount; i++) {
    const x = v[i * 6], y = v[i * 6 + 1], z = v[i * 6 + 2];
    const nx = v[i * 6 + 3], ny = v[i * 6 + 4], nz = v[i * 6 + 5];
    pos[i * 3] = m[0] * x + m[1] * y + m[2] * z + m[3];
    pos[i * 3 + 1] = m[4] * x + m[5] * y + m[6] * z + m[7];
    pos[i * 3 + 2] = m[8] * x + m[9] * y + m[10] * z + m[11];
    nrm[i * 3] = c00 * nx + c01 * ny + c02 * nz;
    nrm[i * 3 + 1] = c10 * nx + c11 * ny + c12 * nz;
    nrm[i * 3 + 2] = c20 * nx + c21 * ny + c22 * nz;
  }
  for (let i = 0; i < pos.length; i++) if (!Number.isFinite(pos[i])) return null;

  const idx = new Uint32Array(ix.length);
  const mirror = det < 0; // a mirroring placement reverses winding: swap to keep CCW-outward
  for (let t = 0; t < ix.length; t += 3) {
    const a = ix[t], b = mirror ? ix[t + 2] : ix[t + 1], c = mirror ? ix[t + 1] : ix[t + 2];
    if (a >= vertexCount || b >= vertexCount || c >= vertexCount) return null;
    idx[t] = a; idx[t + 1] = b; idx[t + 2] = c;
    // Winding check: geometric normal vs. sum of web-ifc's (transformed) vertex normals.
    const ux = pos[b * 3] - pos[a * 3], uy = pos[b * 3 + 1] - pos[a * 3 + 1], uz = pos[b * 3 + 2] - pos[a * 3 + 2];
    const wx = pos[c * 3] - pos[a * 3], wy = pos[c * 3 + 1] - pos[a * 3 + 1], wz = pos[c * 3 + 2] - pos[a * 3 + 2];
    const gx = uy * wz - uz * wy, gy = uz * wx - ux * wz, gz = ux * wy - uy * wx;
    const d = gx * (nrm[a * 3] + nrm[b * 3] + nrm[c * 3])
      + gy * (nrm[a * 3 + 1] + nrm[b * 3 + 1] + nrm[c * 3 + 1])
      + gz * (nrm[a * 3 + 2] + nrm[b * 3 + 2] + nrm[c * 3 + 2]);
    if (d > 0) stats.agree++; else if (d < 0) stats.disagree++; else stats.degenerate++;
  }
  if (mirror) stats.mirrored++;
  return { pos, idx };
}

function mergePieces(pieces) {
  if (pieces.length === 1) return pieces[0];
  let nv = 0, ni = 0;
  for (const p of pieces) { nv += p.pos.length; ni += p.idx.length; }
  const pos = new Float64Array(nv), idx = new Uint32Array(ni);
  let ov = 0, oi = 0;
  for (const p of pieces) {
    pos.set(p.pos, ov);
    const base = ov / 3;
    for (let i = 0; i < p.idx.length; i++) idx[oi + i] = p.idx[i] + base;
    ov += p.pos.length; oi += p.idx.length;
  }
  return { pos, idx };
}

// ---------------------------------------------------------------------------
// Input checks: reject things that are not IFC-SPF before web-ifc sees them.

function checkInputBytes(bytes) {
  if (bytes.length === 0) throw new ExportError('file is empty');
  if (bytes[0] === 0x50 && bytes[1] === 0x4b) throw new ExportError('looks like a ZIP archive (.ifczip); unzip it first');
  const head = bytes.subarray(0, 512).toString('latin1').replace(/^\uFEFF|^\xEF\xBB\xBF/, '').trimStart();
  if (head.startsWith('<')) throw new ExportError('looks like XML (ifcXML is not supported); export IFC-SPF (.ifc)');
  if (!head.startsWith('ISO-10303-21')) throw new ExportError('not an IFC file (no "ISO-10303-21;" STEP header)');
  const header = bytes.subarray(0, 65536).toString('latin1');
  const dataAt = header.indexOf('DATA;');
  const schemaAt = header.indexOf('FILE_SCHEMA');
  if (schemaAt < 0 || (dataAt >= 0 && schemaAt > dataAt)) throw new ExportError('STEP header has no FILE_SCHEMA');
  const schemaName = /FILE_SCHEMA\s*\(\s*\(\s*'([^']*)'/.exec(header.slice(schemaAt))?.[1] ?? '';
  if (!/^IFC/i.test(schemaName)) throw new ExportError(`not an IFC model (STEP schema "${schemaName}")`);
  const tail = bytes.subarray(Math.max(0, bytes.length - 4096)).toString('latin1');
  if (!tail.includes('END-ISO-10303-21')) throw new ExportError('file looks truncated (no "END-ISO-10303-21;" at the end)');
}

// ---------------------------------------------------------------------------
// Output.

function writeOutput(outPath, header, records) {
  const json = Buffer.from(JSON.stringify(header), 'utf8');
  const littleEndian = os.endianness() === 'LE';
  const u32 = (...vals) => {
    const b = Buffer.alloc(4 * vals.length);
    vals.forEach((x, i) => b.writeUInt32LE(x, 4 * i));
    return b;
  };
  const bytesOf = (typed, swap) => {
    const b = Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength);
    return littleEndian ? b : Buffer.from(b)[swap]();
  };
  const tmp = `${outPath}.tmp-${process.pid}`;
  let fd = null;
  try {
    fd = fs.openSync(tmp, 'w');
    fs.writeSync(fd, Buffer.from(MAGIC, 'ascii'));
    fs.writeSync(fd, u32(json.length));
    fs.writeSync(fd, json);
    fs.writeSync(fd, u32(records.length));
    for (const r of records) {
      fs.writeSync(fd, u32(r.elementIndex, r.pos.length / 3, r.idx.length / 3));
      fs.writeSync(fd, bytesOf(r.pos, 'swap64'));
      fs.writeSync(fd, bytesOf(r.idx, 'swap32'));
    }
    fs.closeSync(fd);
    fd = null;
    fs.renameSync(tmp, outPath);
  } catch (e) {
    if (fd != null) try { fs.closeSync(fd); } catch { /* ignore */ }
    try { fs.unlinkSync(tmp); } catch { /* nothing to remove */ }
    throw new ExportError(`cannot write output ${outPath}: ${e.code ?? e.message}`);
  }
}

// ---------------------------------------------------------------------------

async function main() {
  const args = process.argv.slice(2);
  if (args.length !== 2) {
    fail('usage: node ifc-export.mjs INPUT.ifc OUTPUT.bin');
  }
  const [inPath, outPath] = args;
  currentInput = inPath;
  const t0 = process.hrtime.bigint();

  let bytes;
  try {
    bytes = fs.readFileSync(inPath);
  } catch (e) {
    throw new ExportError(`cannot read file: ${e.code === 'ENOENT' ? 'no such file' : e.code ?? e.message}`);
  }
  checkInputBytes(bytes);

  installWebIfcLogFilter();
  const api = new WebIFC.IfcAPI();
  // Load the Node wasm build from the installed package, wherever we run from.
  api.SetWasmPath(path.dirname(require.resolve('web-ifc')) + path.sep, true);
  await api.Init();
  api.SetLogLevel(WebIFC.LogLevel.LOG_LEVEL_ERROR);

  let modelID;
  try {
    modelID = api.OpenModel(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength),
      { COORDINATE_TO_ORIGIN: false });
  } catch (e) {
    throw new ExportError(`web-ifc could not parse the file (${e?.message ?? e})`);
  }
  bytes = null;
  if (modelID == null || modelID < 0) throw new ExportError('web-ifc could not open the model (unsupported or malformed STEP data)');

  const schema = String(api.GetModelSchema(modelID) ?? '');
  const projects = api.GetLineIDsWithType(modelID, WebIFC.IFCPROJECT);
  if (projects.size() === 0) throw new ExportError(`no IfcProject found (schema "${schema}") — not a usable IFC model`);
  const units = readProjectUnits(api, modelID, projects.get(0));
  const lengthUnitM = units.length ?? 1;
  const volumeUnitM3 = units.volume ?? lengthUnitM ** 3;

  // --- geometry: products (StreamAllMeshes skips IfcSpace and IfcOpeningElement),
  //     then spaces explicitly.
  const pieces = new Map(); // expressID -> [{pos, idx}]
  const order = [];         // expressIDs in stream order
  const spaceIDs = new Set();
  const stats = { agree: 0, disagree: 0, degenerate: 0, mirrored: 0 };
  let skipped = 0, empty = 0;
  const onMesh = (isSpace) => (mesh) => {
    const id = mesh.expressID;
    if (isSpace) spaceIDs.add(id);
    const geoms = mesh.geometries;
    for (let i = 0; i < geoms.size(); i++) {
      let piece = null;
      try { piece = convertPiece(api, modelID, geoms.get(i), stats); } catch { piece = null; }
      if (piece === EMPTY) { empty++; continue; }
      if (!piece) { skipped++; continue; }
      if (!pieces.has(id)) { pieces.set(id, []); order.push(id); }
      pieces.get(id).push(piece);
    }
  };
  try {
    api.StreamAllMeshes(modelID, onMesh(false));
    api.StreamAllMeshesWithTypes(modelID, [WebIFC.IFCSPACE], onMesh(true));
  } catch (e) {
    throw new ExportError(`web-ifc failed while generating geometry (${e?.message ?? e})`);
  }

  // --- metadata
  const storeyOf = makeStoreyResolver(api, modelID, buildParentMap(api, modelID), lengthUnitM);
  const volumes = readSpaceVolumes(api, modelID, spaceIDs, volumeUnitM3);
  const elements = [];
  const records = [];
  let triangles = 0;
  for (const id of order) {
    let line = null;
    try { line = api.GetLine(modelID, id); } catch { line = null; }
    const isSpace = spaceIDs.has(id);
    const type = api.GetNameFromTypeCode(line?.type ?? api.GetLineType(modelID, id)) || '';
    const vol = volumes.get(id);
    elements.push({
      expressId: id,
      globalId: str(line?.GlobalId),
      type,
      name: str(line?.Name),
      storey: storeyOf(id),
      isSpace,
      longName: isSpace ? str(line?.LongName) : '',
      volumeM3: isSpace && vol != null ? vol : -1,
    });
    const merged = mergePieces(pieces.get(id));
    records.push({ elementIndex: elements.length - 1, ...merged });
    triangles += merged.idx.length / 3;
  }
  api.CloseModel(modelID);

  writeOutput(outPath, { schema, lengthUnitM, skippedGeometries: skipped, elements }, records);

  const seconds = Number(process.hrtime.bigint() - t0) / 1e9;
  const checked = stats.agree + stats.disagree;
  const agreePct = checked ? (100 * stats.agree / checked).toFixed(2) : 'n/a';
  let webIfcNotes = 0;
  for (const n of webIfcMessages.values()) webIfcNotes += n;
  const firstNote = webIfcMessages.size ? ` (e.g. "${[...webIfcMessages.keys()][0]}")` : '';
  process.stdout.write(
    `${TOOL}: ${inPath} -> ${outPath}: ${schema}, unit ${lengthUnitM} m, ${elements.length} elements ` +
    `(${elements.filter((e) => e.isSpace).length} spaces), ${triangles} triangles, ${skipped} skipped geometries ` +
    `(+${empty} without triangles), ` +
    `winding vs web-ifc normals ${agreePct}% agree, web-ifc messages ${webIfcNotes}${firstNote}, ` +
    `${seconds.toFixed(2)} s\n`);
}

main().catch((e) => fail(e instanceof ExportError ? e.message : `internal error: ${e?.message ?? e}`));
