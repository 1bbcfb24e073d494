// Plays a Kinema blend-graph recipe (kinema-cli export --graph NAME --format three-recipe)
// with three.js's AnimationMixer: the code docs/threejs-recipe.md shows, used as is by the
// conformance tests. `clips` are the exported glTF's animations (gltf.animations).
import { THREE } from './three_node.mjs';

// Makes the recipe's actions on `mixer` and returns { actions, schedule }: call
// schedule(mixer.time) after every mixer.update (and once before the first) to start the
// fades when their time comes.
export function applyRecipe(mixer, root, clips, recipe) {
    const byName = new Map(clips.map((clip) => [clip.name, clip]));
    const actions = recipe.actions.map((spec) => {
        const source = byName.get(spec.clip);
        if (!source) throw new Error(`the glTF has no animation named "${spec.clip}"`);
        // A clone per action: mixer.clipAction returns one action per clip object.
        let clip = source.clone();
        let mode = THREE.NormalAnimationBlendMode;
        if (spec.blendMode === 'additive') {
            // Reference frame in seconds: referenceFrame / fps with fps = 1.
            clip = THREE.AnimationUtils.makeClipAdditive(clip, spec.referenceTime, clip, 1);
            mode = THREE.AdditiveAnimationBlendMode;
        }
        const action = mixer.clipAction(clip, root, mode);
        action.setLoop(THREE[spec.loop], Infinity);
        action.clampWhenFinished = spec.clampWhenFinished;
        action.timeScale = spec.timeScale;
        action.startAt(mixer.time + spec.startAt);
        // A fading-in action waits at weight 0 until its fade starts.
        action.setEffectiveWeight(spec.fade && spec.fade.type === 'in' ? 0 : spec.weight);
        action.play();  // play order is the mixer's accumulation order
        return action;
    });
    const pending = new Set(recipe.actions.map((spec, i) => (spec.fade ? i : -1)).filter((i) => i >= 0));
    const warped = new Map(recipe.crossFades.map((c) => [c.to, c]));
    const schedule = (time) => {
        for (const i of [...pending]) {
            const spec = recipe.actions[i];
            if (time < spec.fade.start) continue;
            pending.delete(i);
            if (spec.fade.type === 'in') actions[i].setEffectiveWeight(spec.weight);
            const cross = warped.get(i);
            if (cross) {
                pending.delete(cross.from);
                actions[cross.from].crossFadeTo(actions[i], cross.duration, true);
            } else if (!recipe.crossFades.some((c) => c.from === i)) {
                if (spec.fade.type === 'in') actions[i].fadeIn(spec.fade.duration);
                else actions[i].fadeOut(spec.fade.duration);
            }
        }
    };
    return { actions, schedule };
}
