// Keyframe reduction side by side (issue 13): glTF-Transform's resample() and a file that
// `kinema-cli reduce` wrote, both measured against their input as three.js plays them
// (GLTFLoader + AnimationMixer, lib/mixer_sample.mjs). Used by reduce_vs_resample.mjs
// (the conformance test's script) and bench/reduce_side_by_side.sh.
//
// The tolerance mapping (docs/REDUCE.md, "Against glTF-Transform"): resample(tolerance e)
// keeps a key when one component of the value differs by more than e from the lerp (or,
// for rotations, the slerp of the quaternions) of the last kept key and the next input
// key. Kinema is given the bound that implies it everywhere: positions, scales and weights
// within e as a distance (a distance of e bounds every component by e), rotations within
// the angle 4 asin(e / 2), whose quaternions are e apart (|q1 - q2| = 2 sin(angle / 4)).
import { statSync } from 'node:fs';

import { NodeIO } from '@gltf-transform/core';
import { resample } from '@gltf-transform/functions';

import { buildAnimationGltf } from './gltf_build.mjs';
import { sampleClip } from './mixer_sample.mjs';
import { loadGltfFile, objectsByNodeIndex, THREE } from './three_node.mjs';

// Kinema's tolerances for resample()'s `e`, as `kinema-cli reduce` options.
export function kinemaTolerances(e) {
    const degrees = (4 * Math.asin(e / 2) * 180) / Math.PI;
    return { position: e, scale: e, weight: e, rotationDeg: degrees };
}

// A dense bake of smooth motion, written without Kinema: 4 sets of translation, rotation
// (three.js's Quaternion.setFromEuler of smooth angles) and scale, LINEAR keys at 60 fps
// for 6 s (361 keys a channel), each of the 12 channels on a node of its own
// (gltf_build.mjs).
export async function writeDenseMotion(file) {
    const rate = 60, seconds = 6, n = rate * seconds + 1;
    const times = Array.from({ length: n }, (_, i) => i / rate);
    const channels = [];
    const q = new THREE.Quaternion(), e = new THREE.Euler();
    for (let j = 1; j <= 4; j++) {
        const f = 0.3 + 0.2 * j;
        const t = [], r = [], s = [];
        for (const x of times) {
            t.push(Math.sin(f * x), 0.5 * Math.cos(1.7 * f * x), 0.2 * x + 0.1 * Math.sin(2.3 * f * x));
            e.set(0.4 * Math.sin(f * x), 0.8 * Math.sin(0.5 * x + j), 0.3 * Math.cos(1.3 * f * x), 'XYZ');
            r.push(...q.setFromEuler(e).toArray());
            s.push(1 + 0.2 * Math.sin(0.7 * f * x), 1 + 0.1 * Math.cos(1.1 * f * x), 1);
        }
        channels.push({ path: 'translation', interpolation: 'LINEAR', times, values: t });
        channels.push({ path: 'rotation', interpolation: 'LINEAR', times, values: r });
        channels.push({ path: 'scale', interpolation: 'LINEAR', times, values: s });
    }
    const gltf = buildAnimationGltf(channels, 'dense60');
    const io = new NodeIO();
    const doc = await io.readJSON({ json: gltf, resources: {} });
    await io.write(file, doc);
}

// One LINEAR translation of 11 keys 0.25 s apart, flat in y up to key 3, rising at a
// constant slope to key 7 and flat again: two corners, at keys 3 and 7, each standing
// `corner` from the chord of its neighbours (corner = 0.25 * slope / 2), and no other.
export async function writeCorners(file, corner) {
    const dt = 0.25, slope = (2 * corner) / dt;
    const times = Array.from({ length: 11 }, (_, i) => i * dt);
    const values = times.flatMap((t, i) => [0.5 * t, slope * dt * (Math.min(Math.max(i, 3), 7) - 3), 0]);
    const gltf = buildAnimationGltf([{ path: 'translation', interpolation: 'LINEAR', times, values }], 'corners');
    const io = new NodeIO();
    const doc = await io.readJSON({ json: gltf, resources: {} });
    await io.write(file, doc);
}

// glTF-Transform's resample() at tolerance e, from `input` to `output` (.glb or .gltf).
export async function resampleFile(input, output, e) {
    const io = new NodeIO();
    const doc = await io.read(input);
    await doc.transform(resample({ tolerance: e }));
    await io.write(output, doc);
}

const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };
const COMPONENT_BYTES = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };

// Keys (every sampler's key times, summed), the file's bytes and the bytes of the
// animation accessors (each counted once, as tightly packed).
export function keysAndBytes(file, json) {
    let keys = 0;
    const used = new Set();
    for (const animation of json.animations || []) {
        for (const sampler of animation.samplers) {
            keys += json.accessors[sampler.input].count;
            used.add(sampler.input);
            used.add(sampler.output);
        }
    }
    let animationBytes = 0;
    for (const a of used) {
        const accessor = json.accessors[a];
        animationBytes += accessor.count * COMPONENTS[accessor.type] * COMPONENT_BYTES[accessor.componentType];
    }
    return { keys, bytes: statSync(file).size, animationBytes };
}

// The times to measure an animation at: every key time of the input's clip and `inside`
// evenly spaced points inside each interval between them.
export function denseTimes(clip, inside) {
    const keyTimes = [...new Set(clip.tracks.flatMap((track) => Array.from(track.times)))].sort((a, b) => a - b);
    const times = [];
    keyTimes.forEach((t, i) => {
        times.push(t);
        if (i + 1 === keyTimes.length) return;
        for (let k = 1; k <= inside; k++) times.push(t + ((keyTimes[i + 1] - t) * k) / (inside + 1));
    });
    return times;
}

function distance(a, b) {
    let sum = 0;
    for (let i = 0; i < a.length; i++) sum += (a[i] - b[i]) ** 2;
    return Math.sqrt(sum);
}

// The angle between two rotations, 4 atan2(|a - b|, |a + b|) with b on a's hemisphere: it
// stays exact for tiny angles, where 2 acos |a.b| reads float noise as 0.02 degrees.
// Also the largest component of a - b: resample()'s own measure.
function rotationError(a, b) {
    const sign = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] < 0 ? -1 : 1;
    let minus = 0, plus = 0, component = 0;
    for (let i = 0; i < 4; i++) {
        minus += (a[i] - sign * b[i]) ** 2;
        plus += (a[i] + sign * b[i]) ** 2;
        component = Math.max(component, Math.abs(a[i] - sign * b[i]));
    }
    return { degrees: (4 * Math.atan2(Math.sqrt(minus), Math.sqrt(plus)) * 180) / Math.PI, component };
}

function samplesOf(gltf, animation, nodes, times) {
    const byIndex = objectsByNodeIndex(gltf);
    const root = new THREE.Group();
    for (const scene of gltf.scenes) root.add(scene);
    const objects = nodes.map((n) => byIndex.get(n));
    const clip = gltf.animations[animation];
    const morphOf = (o) => (o.morphTargetInfluences ? o : o.isGroup ? o.children.find((c) => c.morphTargetInfluences) : undefined);
    return sampleClip(root, clip, times, () => objects.map((o) => {
        const m = o && morphOf(o);
        return o ? { t: o.position.toArray(), r: o.quaternion.toArray(), s: o.scale.toArray(), w: m ? Array.from(m.morphTargetInfluences) : [] } : null;
    }));
}

// How sharp the corners of a LINEAR bake are, as a count of interior keys of the input's
// LINEAR tracks whose corner (the key's distance from the chord of its two neighbours at
// its time; for rotations the angle to the slerp) exceeds 8 times the tolerance: a smooth
// curve that runs between the keys and the chords departs by about a quarter of the
// corner from the LINEAR playback on each side, so no cubic can hold E across a corner of
// 8 E, and the corner's key must stay (keyLowerBound below makes this a proof, counting
// the keys any output needs; docs/REDUCE.md).
export function sharpCorners(clips, e) {
    const limits = kinemaTolerances(e);
    let interior = 0, sharp = 0;
    const q0 = new THREE.Quaternion(), q1 = new THREE.Quaternion(), q = new THREE.Quaternion();
    for (const clip of clips) {
        for (const track of clip.tracks) {
            if (track.getInterpolation() !== THREE.InterpolateLinear) continue;
            const n = track.getValueSize(), t = track.times, v = track.values;
            const rotation = track.name.endsWith('.quaternion');
            for (let k = 1; k + 1 < t.length; k++) {
                interior++;
                const s = (t[k] - t[k - 1]) / (t[k + 1] - t[k - 1]);
                let corner;
                if (rotation) {
                    q0.fromArray(v, (k - 1) * 4);
                    q1.fromArray(v, (k + 1) * 4);
                    q.slerpQuaternions(q0, q1, s);
                    corner = rotationError(q.toArray(), Array.from(v.slice(k * 4, k * 4 + 4))).degrees;
                } else {
                    let sum = 0;
                    for (let c = 0; c < n; c++) sum += (v[(k - 1) * n + c] * (1 - s) + v[(k + 1) * n + c] * s - v[k * n + c]) ** 2;
                    corner = Math.sqrt(sum);
                }
                if (corner > 8 * (rotation ? limits.rotationDeg : e)) sharp++;
            }
        }
    }
    return { interiorKeys: interior, sharpCorners: sharp };
}

// A proven lower bound on the keys of any file that plays every LINEAR translation, scale
// and weights track of `clips` within `e` (plus `slack` for float32 storage) at every key
// time and at the midpoint of every interval (measured when `inside` is odd).
//
// Between two of its keys (and before the first, after the last) a channel of any output
// plays one cubic polynomial in time per component: LINEAR and CUBICSPLINE segments and
// STEP holds are all of degree 3 or less. The fourth divided difference of a polynomial of
// degree 3 or less over five distinct times is 0, and it is a linear form in the five
// values, f[x0..x4] = sum_i f(x_i) / prod_{j != i} (x_i - x_j). An output within e' of the
// input at the five times therefore has |f_in[x0..x4]| <= e' sum_i 1 / |prod_{j != i}
// (x_i - x_j)|. Where the input's divided difference over a key, its two neighbours and the
// two midpoints (all measured times) exceeds that, the output needs a key inside (x0, x4].
// The fewest keys that stab every such span of a track's components is found greedily by
// right ends (exact for intervals), and every channel needs one key at least. Rotations
// count one key each: slerp is no polynomial, so this bound says nothing about them.
export function keyLowerBound(clips, e, inside, slack = 2e-6) {
    if (inside % 2 !== 1) throw new Error(`keyLowerBound: ${inside} points inside an interval miss its midpoint`);
    const bound = e + slack;
    let keys = 0, channels = 0;
    for (const clip of clips) {
        for (const track of clip.tracks) {
            channels++;
            const t = track.times, v = track.values, n = track.getValueSize();
            const spans = [];
            if (track.getInterpolation() === THREE.InterpolateLinear && !track.name.endsWith('.quaternion')) {
                for (let k = 1; k + 1 < t.length; k++) {
                    const x = [t[k - 1], (t[k - 1] + t[k]) / 2, t[k], (t[k] + t[k + 1]) / 2, t[k + 1]];
                    const w = x.map((xi, i) => x.reduce((p, xj, j) => (j === i ? p : p * (xi - xj)), 1));
                    const allowed = bound * w.reduce((sum, wi) => sum + 1 / Math.abs(wi), 0);
                    for (let c = 0; c < n; c++) {
                        const at = (i) => v[i * n + c];
                        const f = [at(k - 1), (at(k - 1) + at(k)) / 2, at(k), (at(k) + at(k + 1)) / 2, at(k + 1)];
                        const dd = f.reduce((sum, fi, i) => sum + fi / w[i], 0);
                        if (Math.abs(dd) > allowed) {
                            spans.push([x[0], x[4]]);
                            break;
                        }
                    }
                }
            }
            spans.sort((a, b) => a[1] - b[1]);
            let stabs = 0, last = -Infinity;
            for (const [from, to] of spans) {
                if (last > from && last <= to) continue;
                stabs++;
                last = to;
            }
            keys += Math.max(1, stabs);
        }
    }
    return { keyLowerBound: keys, channels };
}

// Measures each of `outputs` against `input` as three.js plays them: every animation of
// the input, at its key times and `inside` points inside each interval, every node it
// animates. Animations are matched by index (and must carry the same name), nodes by glTF
// node index. Returns per output the largest errors and where the largest happened.
export async function measureAgainst(input, outputs, inside = 7) {
    const source = await loadGltfFile(input);
    const json = source.parser.json;
    const results = [];
    const wanted = new Map();  // the input's samples per animation, taken once
    let sampled = 0;
    for (const file of outputs) {
        const out = await loadGltfFile(file);
        const worst = { position: 0, rotationDeg: 0, quatComponent: 0, scale: 0, weights: 0, where: {} };
        const note = (what, value, where) => {
            if (value > worst[what]) {
                worst[what] = value;
                worst.where[what] = where;
            }
        };
        if (out.animations.length !== source.animations.length)
            throw new Error(`${file}: ${out.animations.length} animations, ${input} has ${source.animations.length}`);
        source.animations.forEach((clip, a) => {
            if (out.animations[a].name !== clip.name) throw new Error(`${file}: animation ${a} is "${out.animations[a].name}", ${input} has "${clip.name}"`);
            const nodes = [...new Set((json.animations[a].channels || []).map((c) => c.target && c.target.node).filter((n) => n !== undefined))];
            const times = denseTimes(clip, inside);
            sampled = Math.max(sampled, times.length);
            if (!wanted.has(a)) wanted.set(a, samplesOf(source, a, nodes, times));
            const want = wanted.get(a);
            const got = samplesOf(out, a, nodes, times);
            times.forEach((t, k) => nodes.forEach((node, i) => {
                const w = want[k][i], g = got[k][i];
                if (!w) return;
                if (!g) throw new Error(`${file}: node ${node} is missing`);
                const where = { animation: a, node, time: t };
                note('position', distance(w.t, g.t), where);
                const r = rotationError(w.r, g.r);
                note('rotationDeg', r.degrees, where);
                note('quatComponent', r.component, where);
                note('scale', distance(w.s, g.s), where);
                if (w.w.length) note('weights', distance(w.w, g.w), where);
            }));
        });
        results.push({ file, ...keysAndBytes(file, out.parser.json), ...worst });
    }
    return { input: { file: input, ...keysAndBytes(input, json) }, source, timesPerAnimation: sampled, results };
}

// Float32 storage in glTF and the mixer's float math, allowed on top of a tolerance.
export const FLOAT_SLACK = { units: 2e-6, degrees: 2e-4 };

// Whether a measured result holds Kinema's tolerances for resample()'s e.
export function holds(result, e) {
    const k = kinemaTolerances(e);
    return result.position <= k.position + FLOAT_SLACK.units && result.scale <= k.scale + FLOAT_SLACK.units &&
        result.weights <= k.weight + FLOAT_SLACK.units && result.rotationDeg <= k.rotationDeg + FLOAT_SLACK.degrees;
}

// resample() at e, e/2, e/4, ... (at most `halvings` times) until three.js plays its
// output within e: the keys resample() needs to hold the tolerance it is given.
export async function resampleUntilHeld(input, output, e, inside, halvings = 12) {
    for (let k = 0; k <= halvings; k++) {
        const tried = e / 2 ** k;
        await resampleFile(input, output, tried);
        const m = await measureAgainst(input, [output], inside);
        if (holds(m.results[0], e)) return { tolerance: tried, ...m.results[0] };
    }
    return undefined;
}
