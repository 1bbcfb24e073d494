// Blends several hand-made clips on one node with three.js r187's AnimationMixer, for
// tests/conformance/mixer_blend_test.cpp: PropertyMixer's weighted accumulation (lerp for
// position, slerpFlat for quaternion), the rest-pose fill when the weights sum below 1,
// and additive actions. Request:
//   { scenarios: [{
//       rest: { position: [x, y, z], quaternion: [x, y, z, w] },
//       clips: [{ position: track, quaternion: track }],   // track: { interpolation:
//                                                           //   'LINEAR'|'STEP', times, values }
//       actions: [{ clip: index, weight, additive: bool }], // played in this order
//       times: [t, ...] }] }
// Every action plays LoopOnce with clampWhenFinished, so each clip is evaluated at the
// sample time clamped to [0, its duration]. Response:
//   { scenarios: [{ durations: [per clip], samples: [{ position, quaternion } per time] }] }
import { serve } from './lib/harness.mjs';
import { THREE } from './lib/three_node.mjs';

const INTERPOLATION = { LINEAR: THREE.InterpolateLinear, STEP: THREE.InterpolateDiscrete };

function makeTrack(Type, name, track) {
    const interpolation = INTERPOLATION[track.interpolation];
    if (interpolation === undefined) throw new Error(`bad interpolation "${track.interpolation}"`);
    return new Type(name, track.times, track.values, interpolation);
}

function runScenario(scenario, index) {
    const root = new THREE.Object3D();
    const node = new THREE.Object3D();
    node.name = 'node';
    root.add(node);
    node.position.fromArray(scenario.rest.position);
    node.quaternion.fromArray(scenario.rest.quaternion);

    const clips = scenario.clips.map((clip, c) => new THREE.AnimationClip(`s${index}c${c}`, -1, [
        makeTrack(THREE.VectorKeyframeTrack, 'node.position', clip.position),
        makeTrack(THREE.QuaternionKeyframeTrack, 'node.quaternion', clip.quaternion),
    ]));

    const mixer = new THREE.AnimationMixer(root);
    const actions = scenario.actions.map((spec) => {
        const clip = clips[spec.clip];
        if (!clip) throw new Error(`scenario ${index}: no clip ${spec.clip}`);
        const mode = spec.additive ? THREE.AdditiveAnimationBlendMode : THREE.NormalAnimationBlendMode;
        const action = mixer.clipAction(clip, root, mode);
        action.setLoop(THREE.LoopOnce, 1);
        action.clampWhenFinished = true;
        action.setEffectiveWeight(spec.weight);
        action.play();  // activation order is the accumulation order
        return action;
    });

    const samples = scenario.times.map((t) => {
        for (const action of actions) action.reset();
        mixer.setTime(t);
        return { position: node.position.toArray(), quaternion: node.quaternion.toArray() };
    });
    return { durations: clips.map((clip) => clip.duration), samples };
}

serve((request) => ({ scenarios: request.scenarios.map(runScenario) }));
