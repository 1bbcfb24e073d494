// three.js's playback of a glTF file, printed in the shape of `kinema-cli sample --json`:
//   node sample_gltf.mjs FILE (--n N | --times T1,T2,...) [--clip NAME]
// Every animation is played alone through an AnimationMixer (LoopOnce, clampWhenFinished,
// action.reset() before each mixer.setTime), and every node it animates is read back from
// the scene graph: local position, quaternion, scale and morph weights. "index" is the
// glTF node index, through GLTFLoader's parser.associations.
import { loadGltfFile, objectsByNodeIndex, THREE } from './lib/three_node.mjs';
import { sampleClip } from './lib/mixer_sample.mjs';

function parseArgs(argv) {
    const args = { file: undefined, n: undefined, times: undefined, clip: undefined };
    for (let i = 0; i < argv.length; i++) {
        const a = argv[i];
        if (a === '--n') args.n = Number(argv[++i]);
        else if (a === '--times') args.times = argv[++i].split(',').map(Number);
        else if (a === '--clip') args.clip = argv[++i];
        else if (args.file === undefined) args.file = a;
        else throw new Error(`unexpected argument ${a}`);
    }
    if (!args.file || (args.n === undefined) === (args.times === undefined))
        throw new Error('usage: node sample_gltf.mjs FILE (--n N | --times T1,T2,...) [--clip NAME]');
    return args;
}

const PATHS = new Set(['translation', 'rotation', 'scale', 'weights']);

async function main() {
    const args = parseArgs(process.argv.slice(2));
    const gltf = await loadGltfFile(args.file);
    const json = gltf.parser.json;
    const byIndex = objectsByNodeIndex(gltf);
    // One root over every scene, so tracks bind to nodes of any scene.
    const root = new THREE.Group();
    for (const scene of gltf.scenes) root.add(scene);
    const out = { clips: [] };
    gltf.animations.forEach((clip, a) => {
        if (args.clip !== undefined && clip.name !== args.clip) return;
        const channels = (json.animations[a].channels || []).filter((c) => c.target && c.target.node !== undefined && PATHS.has(c.target.path));
        const nodes = [...new Set(channels.map((c) => c.target.node))].sort((x, y) => x - y);
        const duration = clip.duration;
        const times = args.times ?? Array.from({ length: args.n }, (_, i) => (args.n === 1 ? 0 : (duration * i) / (args.n - 1)));
        const objects = nodes.map((n) => byIndex.get(n));
        const morphOf = (o) => (o && o.morphTargetInfluences ? o : o && o.isGroup ? o.children.find((c) => c.morphTargetInfluences) : undefined);
        const samples = sampleClip(root, clip, times, () => objects.map((o) => {
            const m = morphOf(o);
            return {
                t: o ? o.position.toArray() : null,
                r: o ? o.quaternion.toArray() : null,
                s: o ? o.scale.toArray() : null,
                w: m ? Array.from(m.morphTargetInfluences) : [],
            };
        }));
        out.clips.push({
            name: clip.name,
            duration,
            times,
            nodes: nodes.map((n, i) => {
                const entry = {
                    index: n,
                    name: (json.nodes[n] && json.nodes[n].name) || '',
                    translation: samples.map((s) => s[i].t),
                    rotation: samples.map((s) => s[i].r),
                    scale: samples.map((s) => s[i].s),
                };
                if (samples.length && samples[0][i].w.length) entry.weights = samples.map((s) => s[i].w);
                return entry;
            }),
        });
    });
    process.stdout.write(JSON.stringify(out) + '\n');
}

main().catch((error) => {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
});
