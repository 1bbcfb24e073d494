// three.js's side of the three.js JSON import test (tests/conformance/three_json_import_test.cpp).
//
//   node three_json_import.mjs generate DIR
//     Writes clips made by three.js r187 itself, as a user saves them:
//       DIR/clips.json   [AnimationClip.toJSON(clip), ...]: vector, number, quaternion,
//                        boolean tracks in Discrete, Linear and Smooth, bone tracks
//                        (.bones[name].prop), morph tracks by index and whole-array,
//                        material properties, a repeated key time (a step), Euler .rotation
//       DIR/single.json  one clip object (not an array)
//       DIR/scene.json   object.toJSON() of a scene (ObjectLoader format): nested groups, a
//                        mesh with named morph targets and a material, the clips in
//                        scene.animations, tracks naming nodes by name, by uuid and
//                        morph targets by name
//
//   node three_json_import.mjs sample FILE --info INFO.json --times T,... --loop MODE [--clip NAME] [--report EXPORT-REPORT.json]
//     (--report: name the nodes as `kinema-cli export --format three-json --json` named them)
//     Plays every clip of FILE (a clip file, bound to a scene built from `kinema-cli info
//     --json` of Kinema's import: one object per node, by name; bones in the root's
//     skeleton; a mesh with morph targets where the node has weights; a material where a
//     track names one) or of an ObjectLoader file (ObjectLoader.parse, nodes in
//     depth-first pre-order) through an AnimationMixer, one action at a time, and prints
//     the shape of `kinema-cli sample --json` with `properties` added per node.
//     MODE: once (LoopOnce: ZeroSlope ends), once-curvature (LoopOnce with
//     zeroSlopeAtStart/End false: ZeroCurvature ends), repeat-first (LoopRepeat, first
//     round: ZeroSlope start, WrapAround end), repeat-middle (LoopRepeat, sampled one
//     round later: WrapAround at both ends).
//
//   node three_json_import.mjs parse-names NAMES.json
//     PropertyBinding.parseTrackName of each name: the parsed fields, or null when it throws.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';

import * as THREE from 'three';

const readJson = (file) => JSON.parse(readFileSync(file, 'utf8'));

function rng(seed) {
    let a = seed >>> 0;
    return () => {
        a = (a + 0x6d2b79f5) >>> 0;
        let t = a;
        t = Math.imul(t ^ (t >>> 15), t | 1);
        t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
        return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
    };
}

function randomTimes(r, n, start = 0) {
    const times = [];
    let t = start + r() * 0.2;
    for (let i = 0; i < n; i++) {
        times.push(t);
        t += 0.05 + r() * 0.5;
    }
    return times;
}
const values = (r, count, lo, hi) => Array.from({ length: count }, () => lo + r() * (hi - lo));
function quats(r, n) {
    const out = [];
    for (let i = 0; i < n; i++) {
        const q = new THREE.Quaternion(r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5).normalize();
        if (r() < 0.3) q.set(-q.x, -q.y, -q.z, -q.w);  // sign flips between keys
        out.push(q.x, q.y, q.z, q.w);
    }
    return out;
}

const D = THREE.InterpolateDiscrete, L = THREE.InterpolateLinear, S = THREE.InterpolateSmooth;

function generatedClips(r) {
    const V = THREE.VectorKeyframeTrack, N = THREE.NumberKeyframeTrack, Q = THREE.QuaternionKeyframeTrack;
    const tracks = [];
    for (const [i, interp] of [D, L, S].entries()) {
        const name = ['arm', 'leg', 'head'][i];
        for (const n of [1, 2, 3, 7]) {
            const times = randomTimes(r, n);
            const node = `${name}${n}`;
            tracks.push(new V(`${node}.position`, times, values(r, 3 * n, -2, 2), interp));
            tracks.push(new V(`${node}.scale`, randomTimes(r, n), values(r, 3 * n, 0.5, 2), interp));
            tracks.push(new Q(`${node}.quaternion`, randomTimes(r, n), quats(r, n), interp));
        }
        tracks.push(new V(`euler${i}.rotation`, randomTimes(r, 5), values(r, 15, -4, 4), interp));
        tracks.push(new N(`face.morphTargetInfluences[${i}]`, randomTimes(r, 6), values(r, 6, 0, 1), interp));
        tracks.push(new N(`lamp.material.opacity`.replace('lamp', `lamp${i}`), randomTimes(r, 5), values(r, 5, 0, 1), interp));
    }
    tracks.push(new N('blend.morphTargetInfluences', randomTimes(r, 4), values(r, 8, 0, 1), S));  // whole array, 2 targets
    tracks.push(new THREE.BooleanKeyframeTrack('lamp0.visible', [0.1, 0.4, 0.9], [true, false, true]));
    // A step written as three.js JSON writes one: two keys at one time.
    tracks.push(new V('stepper.position', [0, 0.5, 0.5, 1.2], [0, 0, 0, 0, 0, 0, 1, 2, 3, 1, 2, 3], L));
    tracks.push(new Q('.bones[hip].quaternion', randomTimes(r, 6), quats(r, 6), L));
    tracks.push(new V('.bones[hip].position', randomTimes(r, 5), values(r, 15, -1, 1), S));
    tracks.push(new V('.bones[knee].position', randomTimes(r, 4), values(r, 12, -1, 1), D));
    const first = new THREE.AnimationClip('all', -1, tracks);
    const second = new THREE.AnimationClip('short', 1.5, [
        new V('arm3.position', randomTimes(r, 3), values(r, 9, -1, 1), S),
        new Q('leg2.quaternion', randomTimes(r, 4), quats(r, 4), L),
    ]);
    return [first, second];
}

function generatedScene(r) {
    const scene = new THREE.Scene();
    scene.name = 'stage';
    const body = new THREE.Group();
    body.name = 'body';
    body.position.set(0.5, 1, -0.25);
    body.quaternion.setFromEuler(new THREE.Euler(0.3, -0.2, 0.9));
    body.scale.set(1, 2, 0.5);
    scene.add(body);
    const arm = new THREE.Object3D();
    arm.name = 'arm';
    arm.position.set(0, 0.7, 0);
    body.add(arm);
    const hand = new THREE.Object3D();
    hand.name = 'hand';
    hand.position.set(0, 0.4, 0.1);
    arm.add(hand);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
    geometry.morphAttributes.position = ['smile', 'blink', 'frown'].map((name) => {
        const a = new THREE.Float32BufferAttribute([0, 0, 0, 0, 0, 0, 0, 0, 0], 3);
        a.name = name;
        return a;
    });
    const face = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial());
    face.name = 'face';
    face.morphTargetInfluences[1] = 0.25;
    body.add(face);
    const unnamed = new THREE.Object3D();  // bound by uuid only
    unnamed.position.set(1, 2, 3);
    scene.add(unnamed);
    const V = THREE.VectorKeyframeTrack, N = THREE.NumberKeyframeTrack, Q = THREE.QuaternionKeyframeTrack;
    const clip = new THREE.AnimationClip('scene-clip', -1, [
        new V('arm.position', randomTimes(r, 5), values(r, 15, -1, 1), S),
        new Q('hand.quaternion', randomTimes(r, 5), quats(r, 5), L),
        new V('body.scale', randomTimes(r, 4), values(r, 12, 0.5, 2), D),
        new N('face.morphTargetInfluences[blink]', randomTimes(r, 5), values(r, 5, 0, 1), S),
        new N('face.morphTargetInfluences[2]', randomTimes(r, 3), values(r, 3, 0, 1), L),
        new N('face.material.opacity', randomTimes(r, 4), values(r, 4, 0, 1), L),
        new V(`${unnamed.uuid}.position`, randomTimes(r, 4), values(r, 12, -3, 3), L),
        new V('nobody.position', [0, 1], [0, 0, 0, 1, 1, 1]),  // binds to nothing
    ]);
    scene.animations.push(clip);
    return scene.toJSON();
}

function generate(dir) {
    mkdirSync(dir, { recursive: true });
    const r = rng(15);
    const clips = generatedClips(r);
    writeFileSync(`${dir}/clips.json`, JSON.stringify(clips.map((c) => THREE.AnimationClip.toJSON(c))));
    writeFileSync(`${dir}/single.json`, JSON.stringify(THREE.AnimationClip.toJSON(clips[1])));
    writeFileSync(`${dir}/scene.json`, JSON.stringify(generatedScene(r)));
}

// The scene a clip file plays on: Kinema's imported scene, node by node, by name.
function sceneFromInfo(info, json, report) {
    // With an export report: nodes named as the export named them in its tracks.
    const exportNames = new Map();
    if (report) for (const t of report.tracks) if (!t.skipped) exportNames.set(t.node, THREE.PropertyBinding.parseTrackName(t.trackName).nodeName);
    const root = new THREE.Object3D();
    const clips = Array.isArray(json) ? json : [json];
    const boneNames = new Set(), materialNodes = new Set();
    for (const c of clips)
        for (const t of c.tracks) {
            const p = THREE.PropertyBinding.parseTrackName(t.name);
            if (p.objectName === 'bones') boneNames.add(p.objectIndex);
            if (p.objectName === 'material') materialNodes.add(p.nodeName);
        }
    const objects = info.nodes.map((n) => {
        let o;
        if (boneNames.has(n.name)) o = new THREE.Bone();
        else if (n.weights.length || materialNodes.has(n.name)) {
            const g = new THREE.BufferGeometry();
            g.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0], 3));
            if (n.weights.length) g.morphAttributes.position = n.weights.map(() => new THREE.Float32BufferAttribute([0, 0, 0], 3));
            o = new THREE.Mesh(g, new THREE.MeshStandardMaterial());
            n.weights.forEach((w, i) => (o.morphTargetInfluences[i] = w));
        } else o = new THREE.Object3D();
        o.name = exportNames.get(n.index) ?? n.name;
        o.position.fromArray(n.translation);
        o.quaternion.fromArray(n.rotation);
        o.scale.fromArray(n.scale);
        return o;
    });
    info.nodes.forEach((n, i) => (n.parent === null ? root : objects[n.parent]).add(objects[i]));
    root.skeleton = new THREE.Skeleton(objects.filter((o) => o.isBone));
    return { root, objects, clips: clips.map((c) => THREE.AnimationClip.parse(c)) };
}

function sceneFromObjectLoader(json) {
    const root = new THREE.ObjectLoader().parse(json);
    const objects = [];
    root.traverse((o) => objects.push(o));  // depth-first pre-order, as Kinema numbers the nodes
    return { root, objects, clips: root.animations };
}

function play(root, clip, times, mode, read) {
    const mixer = new THREE.AnimationMixer(root);
    const action = mixer.clipAction(clip);
    if (mode === 'once' || mode === 'once-curvature') {
        action.setLoop(THREE.LoopOnce, 1);
        action.clampWhenFinished = true;
        if (mode === 'once-curvature') action.zeroSlopeAtStart = action.zeroSlopeAtEnd = false;
    } else {
        action.setLoop(THREE.LoopRepeat, Infinity);
    }
    action.play();
    const shift = mode === 'repeat-middle' ? clip.duration : 0;
    const out = times.map((t) => {
        action.reset();
        mixer.setTime(t + shift);
        return read();
    });
    mixer.stopAllAction();
    mixer.uncacheRoot(root);
    return out;
}

function sample(file, infoFile, times, mode, only, reportFile) {
    const json = readJson(file);
    const objectLoader = !Array.isArray(json) && json.metadata && json.metadata.type === 'Object';
    const { root, objects, clips } = objectLoader ? sceneFromObjectLoader(json) : sceneFromInfo(readJson(infoFile), json, reportFile && readJson(reportFile));
    const out = { clips: [] };
    for (const clip of clips) {
        if (only !== undefined && clip.name !== only) continue;
        const propertyNodes = new Map();  // node index -> property paths this clip's tracks animate
        for (const t of clip.tracks) {
            const p = THREE.PropertyBinding.parseTrackName(t.name);
            const node = THREE.PropertyBinding.findNode(root, p.nodeName);
            const index = objects.indexOf(node);
            if (index < 0) continue;
            if (p.objectName === 'material') {
                if (!propertyNodes.has(index)) propertyNodes.set(index, new Set());
                propertyNodes.get(index).add(`.material.${p.propertyName}`);
            } else if (p.propertyName === 'visible') {
                if (!propertyNodes.has(index)) propertyNodes.set(index, new Set());
                propertyNodes.get(index).add('.visible');
            }
        }
        const indices = objects.map((_, i) => i);
        const samples = play(root, clip, times, mode, () => indices.map((i) => {
            const o = objects[i];
            const props = {};
            for (const path of propertyNodes.get(i) ?? []) props[path] = path === '.visible' ? (o.visible ? 1 : 0) : o.material[path.slice(10)];
            return { t: o.position.toArray(), r: o.quaternion.toArray(), s: o.scale.toArray(), w: o.morphTargetInfluences ? [...o.morphTargetInfluences] : [], p: props };
        }));
        out.clips.push({
            name: clip.name,
            duration: clip.duration,
            times,
            nodes: indices.map((i) => {
                const e = {
                    index: i,
                    name: objects[i].name,
                    translation: samples.map((s) => s[i].t),
                    rotation: samples.map((s) => s[i].r),
                    scale: samples.map((s) => s[i].s),
                };
                if (samples.length && samples[0][i].w.length) e.weights = samples.map((s) => s[i].w);
                if (propertyNodes.has(i)) e.properties = Object.fromEntries([...propertyNodes.get(i)].map((path) => [path, samples.map((s) => s[i].p[path])]));
                return e;
            }),
        });
    }
    return out;
}

function parseNames(file) {
    return readJson(file).map((name) => {
        try {
            const p = THREE.PropertyBinding.parseTrackName(name);
            return { nodeName: p.nodeName ?? null, objectName: p.objectName ?? null, objectIndex: p.objectIndex ?? null, propertyName: p.propertyName, propertyIndex: p.propertyIndex ?? null };
        } catch {
            return null;
        }
    });
}

const [command, ...rest] = process.argv.slice(2);
const option = (name) => {
    const i = rest.indexOf(name);
    return i < 0 ? undefined : rest[i + 1];
};
try {
    if (command === 'generate') generate(rest[0]);
    else if (command === 'sample')
        process.stdout.write(JSON.stringify(sample(rest[0], option('--info'), option('--times').split(',').map(Number), option('--loop') ?? 'once', option('--clip'), option('--report'))) + '\n');
    else if (command === 'parse-names') process.stdout.write(JSON.stringify(parseNames(rest[0])) + '\n');
    else throw new Error('usage: node three_json_import.mjs generate DIR | sample FILE [--info INFO.json] --times T,... [--loop MODE] | parse-names NAMES.json');
} catch (error) {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
}
