// Keyframe reduction against glTF-Transform's resample(), as three.js plays both (issue 13;
// lib/reduce_compare.mjs has the measuring and the tolerance mapping):
//   node reduce_vs_resample.mjs generate OUT.glb
//       writes the dense 60 fps bake of smooth motion (made without Kinema)
//   node reduce_vs_resample.mjs corners OUT.glb C
//       writes one LINEAR track with two corners of C (lib/reduce_compare.mjs writeCorners)
//   node reduce_vs_resample.mjs lower-bound IN --tolerance E [--inside N]
//       prints the fewest keys any file needs to play IN within E (keyLowerBound)
//   node reduce_vs_resample.mjs tolerances E
//       prints the `kinema-cli reduce` options that hold resample()'s tolerance E
//   node reduce_vs_resample.mjs compare IN --kinema REDUCED --tolerance E [--resampled OUT] [--inside N] [--until-held]
//       runs resample() on IN at E (into OUT, or a temporary file), then measures REDUCED
//       and resample()'s output against IN as three.js plays them, at every key time of IN
//       and N points inside each interval (default 7), and prints one JSON object.
//       --until-held: also resample() at E/2, E/4, ... until three.js plays its output
//       within E ("resampleHeld": the keys it needs to hold the tolerance).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import * as path from 'node:path';

import {
    holds, keyLowerBound, kinemaTolerances, measureAgainst, resampleFile, resampleUntilHeld, sharpCorners, writeCorners, writeDenseMotion,
} from './lib/reduce_compare.mjs';
import { loadGltfFile } from './lib/three_node.mjs';

const usage = 'usage: node reduce_vs_resample.mjs (generate OUT.glb | corners OUT.glb C | lower-bound IN --tolerance E [--inside N] | tolerances E | compare IN --kinema REDUCED --tolerance E [--resampled OUT] [--inside N] [--until-held])';

function tolerance(text) {
    const e = Number(text);
    if (!(e > 0) || !Number.isFinite(e)) throw new Error(`tolerance "${text}": must be a positive number`);
    return e;
}

async function compare(argv) {
    const args = { input: undefined, kinema: undefined, tolerance: undefined, resampled: undefined, inside: 7, untilHeld: false };
    for (let i = 0; i < argv.length; i++) {
        const a = argv[i];
        if (a === '--kinema') args.kinema = argv[++i];
        else if (a === '--tolerance') args.tolerance = tolerance(argv[++i]);
        else if (a === '--resampled') args.resampled = argv[++i];
        else if (a === '--inside') args.inside = Number(argv[++i]);
        else if (a === '--until-held') args.untilHeld = true;
        else if (args.input === undefined) args.input = a;
        else throw new Error(`unexpected argument ${a}\n${usage}`);
    }
    if (!args.input || !args.kinema || args.tolerance === undefined || !(args.inside >= 4)) throw new Error(usage);
    const scratch = args.resampled ? undefined : mkdtempSync(path.join(tmpdir(), 'kinema-resample-'));
    try {
        const resampled = args.resampled ?? path.join(scratch, 'resampled.glb');
        await resampleFile(args.input, resampled, args.tolerance);
        const m = await measureAgainst(args.input, [args.kinema, resampled], args.inside);
        const held = args.untilHeld ? await resampleUntilHeld(args.input, path.join(path.dirname(resampled), `${path.basename(resampled, path.extname(resampled))}-held.glb`), args.tolerance, args.inside) : undefined;
        return {
            tolerance: args.tolerance,
            kinemaTolerances: kinemaTolerances(args.tolerance),
            pointsInsideEachInterval: args.inside,
            input: { ...m.input, ...sharpCorners(m.source.animations, args.tolerance), ...(args.inside % 2 === 1 ? keyLowerBound(m.source.animations, args.tolerance, args.inside) : {}) },
            timesPerAnimation: m.timesPerAnimation,
            kinema: { ...m.results[0], held: holds(m.results[0], args.tolerance) },
            resample: { ...m.results[1], held: holds(m.results[1], args.tolerance) },
            ...(args.untilHeld ? { resampleHeld: held ?? null } : {}),
        };
    } finally {
        if (scratch) rmSync(scratch, { recursive: true, force: true });
    }
}

async function main() {
    const [command, ...rest] = process.argv.slice(2);
    let out;
    if (command === 'generate' && rest.length === 1) {
        await writeDenseMotion(rest[0]);
        out = { output: rest[0] };
    } else if (command === 'corners' && rest.length === 2) {
        await writeCorners(rest[0], Number(rest[1]));
        out = { output: rest[0] };
    } else if (command === 'lower-bound' && (rest.length === 3 || rest.length === 5) && rest[1] === '--tolerance' && (rest.length === 3 || rest[3] === '--inside')) {
        const gltf = await loadGltfFile(rest[0]);
        out = keyLowerBound(gltf.animations, tolerance(rest[2]), rest.length === 5 ? Number(rest[4]) : 15);
    } else if (command === 'tolerances' && rest.length === 1) {
        out = kinemaTolerances(tolerance(rest[0]));
    } else if (command === 'compare') {
        out = await compare(rest);
    } else {
        throw new Error(usage);
    }
    process.stdout.write(JSON.stringify(out) + '\n');
}

main().catch((error) => {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
});
