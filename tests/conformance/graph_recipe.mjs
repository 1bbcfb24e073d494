// Plays blend-graph recipes on exported glTF files with three.js r187's AnimationMixer,
// for tests/conformance/graph_recipe_test.cpp. Request:
//   { scenarios: [{ file: "x.glb", recipe: {...}, times: [t ascending], fineStep: s }] }
// The mixer is stepped from 0 through the sample times, landing exactly on each fade's
// start (where the recipe's crossFadeTo/fadeIn/fadeOut are called, as an app would) and
// in steps of at most `fineStep` inside warped fades: three.js applies a warp's time
// scale per frame at the frame's end time, so its clip time converges to the integral of
// the warp ramp (what Kinema evaluates) as frames get shorter. Response:
//   { scenarios: [{ samples: [{ nodes: { index: { translation, rotation, scale } } }] }] }
import { serve } from './lib/harness.mjs';
import { loadGltfFile, objectsByNodeIndex, THREE } from './lib/three_node.mjs';
import { applyRecipe } from './lib/three_recipe.mjs';

async function runScenario(s) {
    const gltf = await loadGltfFile(s.file);
    const root = new THREE.Group();
    for (const scene of gltf.scenes) root.add(scene);
    const byIndex = objectsByNodeIndex(gltf);
    const mixer = new THREE.AnimationMixer(root);
    const { schedule } = applyRecipe(mixer, root, gltf.animations, s.recipe);
    const starts = [...new Set(s.recipe.actions.filter((a) => a.fade).map((a) => a.fade.start))];
    const windows = s.recipe.crossFades.map((c) => [Math.fround(c.start), Math.fround(c.start + c.duration)]);
    const stops = [...new Set([...starts, ...windows.flat()])].sort((a, b) => a - b);
    schedule(0);
    const advance = (to) => {
        while (mixer.time < to - 1e-12) {
            const now = mixer.time;
            let next = to;
            for (const stop of stops) if (stop > now + 1e-12 && stop < next) next = stop;
            if (windows.some(([w0, w1]) => now >= w0 - 1e-12 && now < w1)) next = Math.min(next, now + s.fineStep);
            mixer.update(next - now);
            schedule(mixer.time + 1e-12);
        }
    };
    const samples = s.times.map((t) => {
        for (const stop of stops) if (stop <= t) advance(stop);
        advance(t);
        const nodes = {};
        for (const [index, object] of byIndex)
            nodes[index] = { translation: object.position.toArray(), rotation: object.quaternion.toArray(), scale: object.scale.toArray() };
        return { nodes };
    });
    return { samples };
}

serve(async (request) => {
    const scenarios = [];
    for (const s of request.scenarios) scenarios.push(await runScenario(s));
    return { scenarios };
});
