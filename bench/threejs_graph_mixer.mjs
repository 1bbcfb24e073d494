// three.js r187's AnimationMixer doing what bench/graph_bench.cpp's graph does, on the
// same clips (kinema-graph-fixture's glTF): walk fading out and run fading in over the
// clip's duration (re-armed at each loop, as the graph's fade covers the whole clip) and
// "wave" made additive (reference frame 0) at weight 0.5; and, beside it, walk alone.
// Prints JSON: ns per node-sample (mixer.update at 60 fps / nodes), median of runs.
//   node bench/threejs_graph_mixer.mjs FIXTURE.glb [FRAMES] [RUNS]
import { loadGltfFile, THREE } from '../tests/conformance/lib/three_node.mjs';

const [file, framesArg, runsArg] = process.argv.slice(2);
const frames = Number(framesArg || 3000), runs = Number(runsArg || 5);
const gltf = await loadGltfFile(file);
const root = new THREE.Group();
for (const scene of gltf.scenes) root.add(scene);
const nodes = gltf.parser.json.nodes.length;
const clip = (name) => gltf.animations.find((c) => c.name === name);

function measure(setup) {
    const mixer = new THREE.AnimationMixer(root);
    const rearm = setup(mixer);
    const duration = clip('walk').duration;
    let loopStart = 0;
    const step = () => {
        mixer.update(1 / 60);
        if (mixer.time - loopStart > duration) {
            loopStart = mixer.time;
            rearm();
        }
    };
    for (let i = 0; i < 300; i++) step();  // warm up the JIT
    const times = [];
    for (let r = 0; r < runs; r++) {
        const t0 = process.hrtime.bigint();
        for (let i = 0; i < frames; i++) step();
        times.push(Number(process.hrtime.bigint() - t0) / frames / nodes);
    }
    mixer.stopAllAction();
    mixer.uncacheRoot(root);
    times.sort((a, b) => a - b);
    return times[Math.floor(times.length / 2)];
}

const blend = measure((mixer) => {
    const walk = mixer.clipAction(clip('walk').clone(), root);
    const run = mixer.clipAction(clip('run').clone(), root);
    const wave = THREE.AnimationUtils.makeClipAdditive(clip('wave').clone(), 0, undefined, 1);
    const layer = mixer.clipAction(wave, root, THREE.AdditiveAnimationBlendMode);
    const d = clip('walk').duration;
    const arm = () => {
        walk.enabled = true;
        walk.setEffectiveWeight(1);
        run.setEffectiveWeight(1);
        walk.fadeOut(d);
        run.fadeIn(d);
    };
    for (const a of [walk, run]) a.play();
    layer.setEffectiveWeight(0.5).play();
    arm();
    return arm;
});
const single = measure((mixer) => {
    mixer.clipAction(clip('walk').clone(), root).play();
    return () => {};
});
console.log(JSON.stringify({ nodes, frames, runs, crossfadeAdditiveNsPerNode: blend, singleClipNsPerNode: single }));
