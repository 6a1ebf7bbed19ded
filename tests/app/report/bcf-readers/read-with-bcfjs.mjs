// What @parametricos/bcf-js (a BCF 2.1 and 3.0 reader for the web) sees of a BCF archive,
// printed as JSON in the same form as read-with-thatopen.mjs.
// Usage: node read-with-bcfjs.mjs ARCHIVE 2.1|3.0
import fs from 'fs';
import { createRequire } from 'module';

const require = createRequire(import.meta.url);
const version = process.argv[3];
const { BcfReader } = require(`@parametricos/bcf-js/dist/${version === '2.1' ? '2.1' : '3.0'}`);
const out = { reader: '@parametricos/bcf-js', error: null, topics: [] };
const point = (p) => (p ? [Number(p.x), Number(p.y), Number(p.z)] : null);
// The reader catches its own failures and logs them: they are the error.
const logged = [];
console.log = (...a) => logged.push(a.join(' '));
console.error = (...a) => logged.push(a.map(String).join(' '));
try {
  const reader = new BcfReader();
  await reader.read(new Uint8Array(fs.readFileSync(process.argv[2])));
  if (!reader.project) throw new Error(logged.join(' ') || 'no project read');
  for (const markup of reader.markups) {
    const view = (markup.viewpoints || [])[0];
    const components = (view && view.components) || {};
    const camera = view && (view.perspective_camera || view.orthogonal_camera);
    const snapshot = view && view.snapshot ? reader.getEntry(`${markup.topic.guid}/${view.snapshot}`) : null;
    out.topics.push({
      guid: markup.topic.guid,
      title: markup.topic.title,
      status: markup.topic.topic_status,
      selection: (components.selection || []).map((c) => c.ifc_guid),
      coloured: (components.coloring || []).flatMap((c) => c.components.map((x) => x.ifc_guid)),
      camera: camera ? { viewPoint: point(camera.camera_view_point),
                         direction: point(camera.camera_direction) } : null,
      snapshotBytes: snapshot ? (await snapshot.arrayBuffer()).byteLength : 0,
    });
  }
} catch (e) {
  out.error = String((e && e.message) || e);
}
process.stdout.write(JSON.stringify(out) + '\n');
