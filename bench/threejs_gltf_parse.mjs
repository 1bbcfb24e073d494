// node --expose-gc bench/threejs_gltf_parse.mjs FILE.glb [--repetitions N]
//
// Times three.js's GLTFLoader.parse (through tests/conformance/lib/three_node.mjs's
// loadGltf, the conformance tests' Node setup) of one .glb, N times (default 5), and
// prints one JSON object: the file's size, its glTF keys as three.js counts them (the
// sum of KeyframeTrack.times.length over every clip), and wall and CPU times in ms (CPU:
// process.cpuUsage, user + system, every thread of the process) of
// - parse: loadGltf(ArrayBuffer) until its promise resolves; the file is read before;
// - read_parse: readFileSync of the file, then the same parse (importGltf reads the file
//   too, so this is the like-for-like line).
// The median of each gives MB/s (10^6 bytes) and keys/s. With --expose-gc, a full GC
// runs before each timing so one repetition's garbage is not collected in the next.
import { readFileSync, statSync } from 'node:fs';
import { performance } from 'node:perf_hooks';

import { THREE, loadGltf } from '../tests/conformance/lib/three_node.mjs';

function median(values) {
    const s = [...values].sort((a, b) => a - b);
    const m = s.length >> 1;
    return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

function keysOf(gltf) {
    let keys = 0;
    for (const clip of gltf.animations) for (const track of clip.tracks) keys += track.times.length;
    return keys;
}

// readFileSync gives a large file a Buffer of its own: its ArrayBuffer is the file, no
// copy needed (loadGltf would copy a Buffer).
function toArrayBuffer(bytes) {
    if (bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength) return bytes.buffer;
    return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}

// Wall and CPU ms of `run()` (a promise), and its result's glTF keys.
async function timed(run) {
    const cpu0 = process.cpuUsage(), t0 = performance.now();
    const gltf = await run();
    const wall = performance.now() - t0, cpu = process.cpuUsage(cpu0);
    return { keys: keysOf(gltf), wall, cpu: (cpu.user + cpu.system) / 1e3 };
}

const args = process.argv.slice(2);
const file = args.find((a) => !a.startsWith('--'));
const r = args.indexOf('--repetitions');
const repetitions = r >= 0 ? Number(args[r + 1]) : 5;
if (!file || !(repetitions >= 1)) {
    console.error('usage: node --expose-gc bench/threejs_gltf_parse.mjs FILE.glb [--repetitions N]');
    process.exit(2);
}
const bytes = statSync(file).size;
const gc = globalThis.gc ?? (() => {});

let keys = 0;
const parse = { ms: [], cpu_ms: [] }, readParse = { ms: [], cpu_ms: [] };
const record = (into, t) => {
    into.ms.push(t.wall);
    into.cpu_ms.push(t.cpu);
    return t.keys;
};
for (let i = 0; i < repetitions; ++i) {
    let data = toArrayBuffer(readFileSync(file));
    gc();
    keys = record(parse, await timed(() => loadGltf(data)));
    data = null;
    gc();
    if (record(readParse, await timed(() => loadGltf(toArrayBuffer(readFileSync(file))))) !== keys)
        throw new Error('the two parses disagree on the key count');
}

const summary = ({ ms, cpu_ms }) => {
    const m = median(ms);
    return { ms, cpu_ms, median_ms: m, median_cpu_ms: median(cpu_ms), mb_per_s: bytes / 1e6 / (m / 1e3), keys_per_s: keys / (m / 1e3) };
};
console.log(JSON.stringify({
    file, bytes, keys, repetitions, three: 'r' + THREE.REVISION, node: process.version, gc: globalThis.gc !== undefined,
    parse: summary(parse), read_parse: summary(readParse),
}, null, 1));
