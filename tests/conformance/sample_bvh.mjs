// three.js's playback of a BVH file, in the shape of `kinema-cli sample --json`:
//   node sample_bvh.mjs FILE.bvh --times T1,T2,...
// BVHLoader.parse (r187) as a user calls it, its clip played through an AnimationMixer on a
// group holding the skeleton's root bone (LoopOnce, clampWhenFinished, action.reset() before
// each mixer.setTime). "index" is the bone's place in skeleton.bones: the file's joints and
// End Sites in depth-first pre-order, which is how Kinema numbers the nodes.
import { readFileSync } from 'node:fs';

import * as THREE from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

import { sampleClip } from './lib/mixer_sample.mjs';

const argv = process.argv.slice(2);
try {
    const file = argv[0];
    const times = argv[argv.indexOf('--times') + 1].split(',').map(Number);
    const { skeleton, clip } = new BVHLoader().parse(readFileSync(file, 'utf8'));
    const root = new THREE.Group();
    root.add(skeleton.bones[0]);
    const bones = skeleton.bones;
    const animated = bones.map((b, i) => i).filter((i) => bones[i].name !== 'ENDSITE');
    const samples = sampleClip(root, clip, times, () => animated.map((i) => ({
        t: bones[i].position.toArray(), r: bones[i].quaternion.toArray(), s: bones[i].scale.toArray(),
    })));
    const nodes = animated.map((i, k) => ({
        index: i,
        name: bones[i].name,
        translation: samples.map((s) => s[k].t),
        rotation: samples.map((s) => s[k].r),
        scale: samples.map((s) => s[k].s),
    }));
    process.stdout.write(JSON.stringify({ clips: [{ name: clip.name, duration: clip.duration, times, nodes }] }) + '\n');
} catch (error) {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
}
