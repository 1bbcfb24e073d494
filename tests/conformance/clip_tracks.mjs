// The keyframe tracks three.js builds from a glTF file, as GLTFLoader gives them to
// AnimationMixer: node clip_tracks.mjs FILE
// prints {"clips": [{"name", "tracks": [{"node": glTF node index, "property": "position" |
// "quaternion" | "scale" | "morphTargetInfluences", "interpolation": three.js's
// InterpolateDiscrete/Linear/Smooth constant or GLTFLoader's cubic-spline interpolant
// name, "times": [...], "values": [...]}]}]}: exactly the numbers three.js plays.
import { loadGltfFile, objectsByNodeIndex, THREE } from './lib/three_node.mjs';

async function main() {
    const file = process.argv[2];
    if (!file) throw new Error('usage: node clip_tracks.mjs FILE');
    const gltf = await loadGltfFile(file);
    const nodeOf = new Map();
    for (const [index, object] of objectsByNodeIndex(gltf)) {
        nodeOf.set(object.uuid, index);
        if (object.name) nodeOf.set(object.name, index);
    }
    const clips = gltf.animations.map((clip) => ({
        name: clip.name,
        tracks: clip.tracks.map((track) => {
            const parsed = THREE.PropertyBinding.parseTrackName(track.name);
            return {
                node: nodeOf.has(parsed.nodeName) ? nodeOf.get(parsed.nodeName) : -1,
                property: parsed.propertyName,
                interpolation: track.createInterpolant ? track.createInterpolant.name || String(track.getInterpolation()) : '',
                times: Array.from(track.times),
                values: Array.from(track.values),
            };
        }),
    }));
    process.stdout.write(JSON.stringify({ clips }) + '\n');
}

main().catch((e) => {
    console.error(e.stack || String(e));
    process.exit(1);
});
