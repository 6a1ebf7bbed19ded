// What That Open Company's @thatopen/components (BCFTopics.load, the reader of many web BIM
// tools) sees of a BCF archive, printed as JSON: {reader, error, topics: [{guid, title, status,
// selection, coloured, camera: {viewPoint, direction} in the BCF frame (Z up), snapshotBytes}]}.
// Usage: node read-with-thatopen.mjs ARCHIVE
import fs from 'fs';
import * as OBC from '@thatopen/components';

const out = { reader: '@thatopen/components', error: null, topics: [] };
// three.js is Y up: the reader turned BCF's (x, y, z) into (x, z, -y).
const toBcf = (p) => (p ? [p.x, -p.z, p.y] : null);
try {
  const components = new OBC.Components();
  const topicsComponent = components.get(OBC.BCFTopics);
  topicsComponent.setup();
  const viewpoints = components.get(OBC.Viewpoints);
  const { topics } = await topicsComponent.load(new Uint8Array(fs.readFileSync(process.argv[2])));
  for (const t of topics) {
    const views = [...t.viewpoints].map((id) => viewpoints.list.get(id)).filter(Boolean);
    const first = views[0];
    const snapshot = first && first.snapshot ? viewpoints.snapshots.get(first.snapshot) : null;
    out.topics.push({
      guid: t.guid,
      title: t.title,
      status: t.status,
      selection: first ? [...first.selectionComponents] : [],
      coloured: first ? [...first.componentColors.values()].flatMap((g) => [...g]) : [],
      camera: first && first.camera
        ? { viewPoint: toBcf(first.camera.camera_view_point),
            direction: toBcf(first.camera.camera_direction) }
        : null,
      snapshotBytes: snapshot ? snapshot.length : 0,
    });
  }
} catch (e) {
  out.error = String((e && e.message) || e);
}
console.log(JSON.stringify(out));
process.exit(0);
