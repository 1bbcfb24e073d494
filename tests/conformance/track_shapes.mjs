// The KeyframeTracks three.js's GLTFLoader makes of a file, without playing them:
//   node track_shapes.mjs FILE  ->  {"tracks": [{"name", "times", "values", "valueSize"}]}
// (three.js r187 can loop forever playing tracks whose values do not fit their times.)
import { loadGltfFile } from './lib/three_node.mjs';

const gltf = await loadGltfFile(process.argv[2]);
const tracks = [];
for (const clip of gltf.animations)
    for (const t of clip.tracks) tracks.push({ name: t.name, times: t.times.length, values: t.values.length, valueSize: t.getValueSize() });
process.stdout.write(JSON.stringify({ tracks }));
