// Samples an AnimationClip the way a three.js app shows it: through an AnimationMixer,
// one action at weight 1, read back from the scene graph. Each sample resets the action
// first, because AnimationMixer.setTime keeps paused/enabled/loop state from the previous
// call (threejs-semantics.md §3). LoopOnce with clampWhenFinished, so clip time is the
// sample time clamped to [0, clip.duration] and the end pose holds after the end.
import { THREE } from './three_node.mjs';

// The three.js property a glTF channel path animates.
export const PROPERTY_OF_PATH = { translation: 'position', rotation: 'quaternion', scale: 'scale' };

// `read()` returns whatever should be recorded for one sample (for example node
// transforms); the result is one read() per time, in order.
export function sampleClip(root, clip, times, read) {
    const mixer = new THREE.AnimationMixer(root);
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    const samples = times.map((t) => {
        action.reset();
        mixer.setTime(t);
        return read();
    });
    mixer.stopAllAction();
    mixer.uncacheRoot(root);
    return samples;
}
