// node bench/reduce_side_by_side_table.mjs RESULTS.jsonl
// The table of bench/reduce_side_by_side.sh: one line per file and tolerance, from the
// JSON lines tests/conformance/reduce_vs_resample.mjs compare printed.
import { readFileSync } from 'node:fs';
import * as path from 'node:path';

const rows = readFileSync(process.argv[2], 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));

const g = (x) => (x === 0 ? '0' : x.toPrecision(2));
const errors = (r) => `${g(r.position)} / ${g(r.rotationDeg)} / ${g(r.scale)}${r.weights ? ` / w ${g(r.weights)}` : ''}`;
const ratio = (a, b) => (a > 0 ? (b / a).toFixed(1) : '-');

const header = ['file', 'E', 'keys in', 'corners > 8E', 'Kinema', 'resample', 'resample/Kinema', 'resample held (E\')', 'bytes in / Kinema / resample', 'anim bytes Kinema / resample',
    'Kinema err pos/deg/scale', 'held', 'resample err pos/deg/scale', 'held'];
const lines = rows.map((r) => {
    const h = r.resampleHeld;
    return [
        path.basename(r.input.file, '.glb'), String(r.tolerance), String(r.input.keys), `${r.input.sharpCorners} of ${r.input.interiorKeys}`, String(r.kinema.keys), String(r.resample.keys),
        ratio(r.kinema.keys, r.resample.keys),
        h ? `${h.keys} (${h.tolerance.toPrecision(3)})` : h === null ? 'never' : '-',
        `${r.input.bytes} / ${r.kinema.bytes} / ${r.resample.bytes}`, `${r.kinema.animationBytes} / ${r.resample.animationBytes}`,
        errors(r.kinema), r.kinema.held ? 'yes' : 'NO', errors(r.resample), r.resample.held ? 'yes' : 'NO',
    ];
});
const widths = header.map((h, i) => Math.max(h.length, ...lines.map((l) => l[i].length)));
const show = (cells) => '| ' + cells.map((c, i) => c.padEnd(widths[i])).join(' | ') + ' |';
console.log(show(header));
console.log('|' + widths.map((w) => '-'.repeat(w + 2)).join('|') + '|');
for (const l of lines) console.log(show(l));
console.log('\nErrors: the largest three.js plays against the input, at every input key and ' +
    `${rows.length ? rows[0].pointsInsideEachInterval : '?'} points inside each input interval: position (units), rotation (degrees), scale; ` +
    '"held": within E for distances and 4 asin(E/2) for rotations, plus float32 slack (2e-6, 2e-4 degrees). ' +
    '"corners > 8E": interior keys of LINEAR input tracks that stand further than 8 E from the chord of their neighbours, which no smooth fit passes within E (a heuristic lower bound: docs/REDUCE.md).');
