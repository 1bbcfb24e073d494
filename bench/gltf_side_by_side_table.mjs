// node bench/gltf_side_by_side_table.mjs THREEJS.json KINEMA.json... : the table of
// bench/gltf_side_by_side.sh from bench/threejs_gltf_parse.mjs's output and kinema-bench's
// --benchmark_out JSON (every repetition kept). Medians over the repetitions; MB is 10^6
// bytes; a ratio is Kinema's throughput over three.js's (above 1: Kinema is faster),
// which is three.js's median time over Kinema's, on wall time and (in brackets) CPU time.
import { readFileSync } from 'node:fs';

const [threeFile, ...kinemaFiles] = process.argv.slice(2);
const three = JSON.parse(readFileSync(threeFile, 'utf8'));

function median(values) {
    const s = [...values].sort((a, b) => a - b);
    const m = s.length >> 1;
    return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

// kinema-bench repetitions by benchmark name, times in ms.
const runs = new Map();
for (const file of kinemaFiles) {
    for (const b of JSON.parse(readFileSync(file, 'utf8')).benchmarks) {
        if (b.run_type !== 'iteration') continue;
        if (b.time_unit !== 'ms') throw new Error(`${b.name}: expected ms, got ${b.time_unit}`);
        if (!runs.has(b.run_name)) runs.set(b.run_name, { ms: [], cpu_ms: [], bytes: b.file_bytes, keys: [] });
        const r = runs.get(b.run_name);
        r.ms.push(b.real_time / b.iterations);
        r.cpu_ms.push(b.cpu_time / b.iterations);
        if (b.keys !== undefined) r.keys.push(b.keys * b.real_time / 1e3);  // keys/s back to keys
    }
}
// By the benchmark's name; its run name adds the settings (iterations:1/process_time/real_time).
const kinema = (name) => {
    for (const [runName, r] of runs) if (runName === name || runName.startsWith(`${name}/`)) return r;
    throw new Error(`no ${name} in the kinema-bench output`);
};

const rows = [];
// A row; `vs`: the three.js results this one is compared with.
function row(label, r, keys, vs = []) {
    const ms = median(r.ms), cpu = median(r.cpu_ms);
    rows.push([
        label,
        (ms / 1e3).toFixed(2),
        `${(Math.min(...r.ms) / 1e3).toFixed(2)}–${(Math.max(...r.ms) / 1e3).toFixed(2)}`,
        (cpu / 1e3).toFixed(2),
        (r.bytes / 1e6 / (ms / 1e3)).toFixed(1),
        keys ? (keys / 1e6 / (ms / 1e3)).toFixed(2) : '',
        ...vs.map((v) => `${(median(v.ms) / ms).toFixed(3)} (${(median(v.cpu_ms) / cpu).toFixed(3)})`),
    ]);
}
const keys = three.keys;
const parse = { ...three.parse, bytes: three.bytes }, readParse = { ...three.read_parse, bytes: three.bytes };
const imp = kinema('BM_GltfImport');
const exp = kinema('BM_GltfExport');
const write = kinema('BM_GltfWriteAtomically');
for (const r of [imp, exp])
    if (r.keys.some((k) => Math.abs(k - keys) > 0.5 + 1e-6 * keys))
        throw new Error(`kinema-bench counted ${r.keys[0]} keys, three.js ${keys}`);
if (imp.bytes !== three.bytes) throw new Error(`kinema-bench read ${imp.bytes} bytes, three.js ${three.bytes}`);

row(`three.js ${three.three} GLTFLoader.parse`, parse, keys);
row('three.js readFileSync + parse', readParse, keys);
row('Kinema importGltf (reads the file)', imp, keys, [parse, readParse]);
row('Kinema exportGltf (fsync, rename)', exp, keys);
row('  of which: writeFileAtomically', write, 0);
for (const r of rows) while (r.length < 8) r.push('');

const header = ['', 'median s', 'range s', 'CPU s', 'MB/s', 'M keys/s', 'Kinema/parse', 'Kinema/read+parse'];
const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
const line = (cells) => cells.map((c, i) => (i === 0 ? c.padEnd(widths[i]) : c.padStart(widths[i]))).join('  ');
console.log(`${(three.bytes / 1e6).toFixed(1)} MB .glb, ${keys.toLocaleString('en')} glTF keys; ` +
            `repetitions: three.js ${three.repetitions}, import ${imp.ms.length}, export ${exp.ms.length}, write ${write.ms.length}`);
console.log(line(header));
for (const r of rows) console.log(line(r));
console.log('Kinema/parse, Kinema/read+parse: Kinema\'s throughput over three.js\'s, from the medians of this run ' +
            '(wall time; CPU time in brackets). Above 1: Kinema is faster.');
console.log(`The write is ${(100 * median(write.ms) / median(exp.ms)).toFixed(1)}% of the export's median wall time ` +
            `(${(100 * median(write.cpu_ms) / median(exp.cpu_ms)).toFixed(1)}% of its CPU time).`);
