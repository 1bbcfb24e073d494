// three.js's playback of a `kinema-cli export --format three-json` file, and checks of the
// file's format against three.js itself.
//
//   node sample_three_json.mjs CLIPS.json --scene INFO.json --report REPORT.json (--n N | --times T1,T2,...) [--clip NAME]
//     Loads the file as a user does (JSON.parse, then json.map((c) => THREE.AnimationClip.parse(c));
//     parse is a static method that calls `new this`, so it cannot be passed to map bare),
//     builds the document's scene as Object3Ds from `kinema-cli info --json` (hierarchy and
//     rest TRS and weights; each node named as its tracks name it, read back with
//     PropertyBinding.parseTrackName, and a MeshStandardMaterial or a plain number where a
//     property track points), plays every clip alone through an AnimationMixer (LoopOnce,
//     clampWhenFinished, action.reset() before each mixer.setTime) and prints the shape of
//     `kinema-cli sample --json`, with each node's property values added:
//       {"clips": [{"name", "duration", "times", "nodes": [{"index", "name", "translation",
//         "rotation", "scale", "weights"?, "properties"?: {PATH: [v, ...]}}]}],
//        "formatProblems": [...]}
//     formatProblems lists every difference between the file and what
//     AnimationClip.toJSON writes for the clip the file parses to (fields, their order,
//     values after Float32Array).
//
//   node sample_three_json.mjs CLIPS.json --gltf FILE.glb --report REPORT.json
//     Loads Kinema's glTF export of the same document with GLTFLoader and checks that every
//     track's node name finds (PropertyBinding.findNode) the object of the glTF node the
//     report says it animates: {"checked": n, "mismatches": [...]}.
import { readFileSync } from 'node:fs';

import { loadGltfFile, objectsByNodeIndex, THREE } from './lib/three_node.mjs';
import { sampleClip } from './lib/mixer_sample.mjs';

function parseArgs(argv) {
    const args = { file: undefined, scene: undefined, gltf: undefined, report: undefined, n: undefined, times: undefined, clip: undefined };
    for (let i = 0; i < argv.length; i++) {
        const a = argv[i];
        if (a === '--scene') args.scene = argv[++i];
        else if (a === '--gltf') args.gltf = argv[++i];
        else if (a === '--report') args.report = argv[++i];
        else if (a === '--n') args.n = Number(argv[++i]);
        else if (a === '--times') args.times = argv[++i].split(',').map(Number);
        else if (a === '--clip') args.clip = argv[++i];
        else if (args.file === undefined) args.file = a;
        else throw new Error(`unexpected argument ${a}`);
    }
    const sampling = args.scene !== undefined && (args.n === undefined) !== (args.times === undefined);
    if (!args.file || !args.report || (args.gltf === undefined) === (args.scene === undefined) || (args.scene !== undefined && !sampling))
        throw new Error('usage: node sample_three_json.mjs CLIPS.json --report REPORT.json (--scene INFO.json (--n N | --times T,...) [--clip NAME] | --gltf FILE.glb)');
    return args;
}

const readJson = (file) => JSON.parse(readFileSync(file, 'utf8'));

// The file's clip objects against AnimationClip.toJSON of what they parse to.
function formatProblems(json, clips) {
    const problems = [];
    if (!Array.isArray(json)) return ['the file is not a JSON array of clips'];
    json.forEach((c, i) => {
        const at = `clip ${i} (${c.name})`;
        const expected = THREE.AnimationClip.toJSON(clips[i]);
        if (JSON.stringify(Object.keys(c)) !== JSON.stringify(Object.keys(expected)))
            problems.push(`${at}: fields ${Object.keys(c)}, toJSON writes ${Object.keys(expected)}`);
        for (const key of ['name', 'duration', 'uuid', 'blendMode', 'userData'])
            if (c[key] !== expected[key]) problems.push(`${at}: ${key} ${JSON.stringify(c[key])}, toJSON ${JSON.stringify(expected[key])}`);
        if (!/^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$/.test(c.uuid)) problems.push(`${at}: uuid ${c.uuid} is not shaped like MathUtils.generateUUID's`);
        if (c.tracks.length !== expected.tracks.length) {
            problems.push(`${at}: ${c.tracks.length} tracks, toJSON ${expected.tracks.length}`);
            return;
        }
        c.tracks.forEach((t, k) => {
            const e = expected.tracks[k];
            const tat = `${at}, track ${t.name}`;
            if (JSON.stringify(Object.keys(t)) !== JSON.stringify(Object.keys(e)))
                problems.push(`${tat}: fields ${Object.keys(t)}, toJSON writes ${Object.keys(e)}`);
            for (const key of ['name', 'interpolation', 'type'])
                if (t[key] !== e[key]) problems.push(`${tat}: ${key} ${t[key]}, toJSON ${e[key]}`);
            for (const key of ['times', 'values']) {
                const same = t[key].length === e[key].length && t[key].every((v, j) => Math.fround(v) === e[key][j]);
                if (!same) problems.push(`${tat}: ${key} differ from toJSON's after Float32Array`);
            }
            if (t.values.length % t.times.length !== 0) problems.push(`${tat}: ${t.values.length} values for ${t.times.length} times`);
        });
    });
    return problems;
}

// The property a path names under an object: ".material.emissiveIntensity" -> [material, "emissiveIntensity"].
function propertyHolder(object, path, create) {
    const parts = path.slice(1).split('.');
    if (parts.length === 2 && parts[0] === 'material') {
        if (!object.material && create) object.material = new THREE.MeshStandardMaterial();
        if (object.material && !(parts[1] in object.material) && create) object.material[parts[1]] = 0;
        return [object.material, parts[1]];
    }
    if (parts.length === 1) {
        if (!(parts[0] in object) && create) object[parts[0]] = 0;
        return [object, parts[0]];
    }
    throw new Error(`the harness builds no object for the property path ${path}`);
}

// Node index -> the node name its tracks bind by, from the export report.
function trackNodeNames(report) {
    const names = new Map();
    for (const t of report.tracks) {
        if (t.skipped) continue;
        const name = THREE.PropertyBinding.parseTrackName(t.trackName).nodeName;
        if (names.has(t.node) && names.get(t.node) !== name) throw new Error(`node ${t.node} is named both ${names.get(t.node)} and ${name}`);
        names.set(t.node, name);
    }
    const seen = new Map();
    for (const [node, name] of names) {
        if (seen.has(name)) throw new Error(`nodes ${seen.get(name)} and ${node} are both named ${name}`);
        seen.set(name, node);
    }
    return names;
}

function sample(args, json, clips) {
    const info = readJson(args.scene);
    const report = readJson(args.report);
    const names = trackNodeNames(report);
    const root = new THREE.Group();
    const objects = info.nodes.map((n) => {
        const o = new THREE.Object3D();
        o.name = names.get(n.index) ?? '';  // unanimated nodes bind nothing
        o.position.fromArray(n.translation);
        o.quaternion.fromArray(n.rotation);
        o.scale.fromArray(n.scale);
        if (n.weights.length) o.morphTargetInfluences = [...n.weights];
        return o;
    });
    info.nodes.forEach((n, i) => (n.parent === null ? root : objects[n.parent]).add(objects[i]));
    const out = { clips: [], formatProblems: formatProblems(json, clips) };
    for (const infoClip of info.clips) {
        if (args.clip !== undefined && infoClip.name !== args.clip) continue;
        const clip = clips.find((c) => c.name === infoClip.name);
        if (!clip) throw new Error(`clip ${infoClip.name} is not in the file`);
        const nodes = [...new Set(infoClip.tracks.filter((t) => t.node >= 0).map((t) => t.node))].sort((x, y) => x - y);
        const properties = new Map(nodes.map((n) => [n, []]));
        for (const t of infoClip.tracks) {
            if (t.node < 0) continue;
            const o = objects[t.node];
            if (t.kind === 'weights' && !(o.morphTargetInfluences && o.morphTargetInfluences.length >= t.curveKeys.length))
                o.morphTargetInfluences = Array.from({ length: t.curveKeys.length }, (_, w) => (o.morphTargetInfluences && o.morphTargetInfluences[w]) || 0);
            if (t.kind === 'property') {
                propertyHolder(o, t.property, true);
                if (!properties.get(t.node).includes(t.property)) properties.get(t.node).push(t.property);
            }
        }
        const times = args.times ?? Array.from({ length: args.n }, (_, i) => (args.n === 1 ? 0 : (clip.duration * i) / (args.n - 1)));
        const samples = sampleClip(root, clip, times, () => nodes.map((n) => {
            const o = objects[n];
            return {
                t: o.position.toArray(),
                r: o.quaternion.toArray(),
                s: o.scale.toArray(),
                w: o.morphTargetInfluences ? [...o.morphTargetInfluences] : [],
                p: properties.get(n).map((path) => {
                    const [holder, key] = propertyHolder(o, path, false);
                    return holder[key];
                }),
            };
        }));
        out.clips.push({
            name: clip.name,
            duration: clip.duration,
            times,
            nodes: nodes.map((n, i) => {
                const entry = {
                    index: n,
                    name: info.nodes[n].name,
                    translation: samples.map((s) => s[i].t),
                    rotation: samples.map((s) => s[i].r),
                    scale: samples.map((s) => s[i].s),
                };
                if (samples.length && samples[0][i].w.length) entry.weights = samples.map((s) => s[i].w);
                const paths = properties.get(n);
                if (paths.length) entry.properties = Object.fromEntries(paths.map((path, k) => [path, samples.map((s) => s[i].p[k])]));
                return entry;
            }),
        });
    }
    return out;
}

async function checkBinding(args, clips) {
    const report = readJson(args.report);
    const gltf = await loadGltfFile(args.gltf);
    const byIndex = objectsByNodeIndex(gltf);
    const root = new THREE.Group();
    for (const scene of gltf.scenes) root.add(scene);
    const nodeOf = new Map(report.tracks.filter((t) => !t.skipped).map((t) => [`${t.clip}\u0000${t.trackName}`, t.node]));
    const out = { checked: 0, mismatches: [] };
    for (const clip of clips)
        for (const track of clip.tracks) {
            const node = nodeOf.get(`${clip.name}\u0000${track.name}`);
            const found = THREE.PropertyBinding.findNode(root, THREE.PropertyBinding.parseTrackName(track.name).nodeName);
            out.checked++;
            if (node === undefined) out.mismatches.push(`${clip.name}: ${track.name} is not in the report`);
            else if (found !== byIndex.get(node))
                out.mismatches.push(`${clip.name}: ${track.name} finds ${found ? `"${found.name}"` : 'nothing'}, not glTF node ${node}`);
        }
    return out;
}

async function main() {
    const args = parseArgs(process.argv.slice(2));
    const json = readJson(args.file);
    // What the export's documentation tells a user to do.
    const clips = json.map((c) => THREE.AnimationClip.parse(c));
    const out = args.gltf !== undefined ? await checkBinding(args, clips) : sample(args, json, clips);
    process.stdout.write(JSON.stringify(out) + '\n');
}

main().catch((error) => {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
});
