// Kinema's preview page (docs/PREVIEW.md): plays the served export with three.js's
// GLTFLoader and AnimationMixer as an app would, and exposes window.kinema for scripts:
//   await kinema.ready                  resolves when the file is loaded (rejects on error)
//   kinema.entries()                    [{ name, kind: 'clip' | 'graph', duration }]
//   kinema.setTime(seconds, name)       poses the scene at that time of a clip or graph
//                                       (names are looked up among the clips first);
//                                       { fineStep } as a third argument: the mixer step
//                                       inside warped crossfades (default 1e-5 s)
//   kinema.pose()                       the animated nodes in kinema-cli sample --json's
//                                       node shape, one value each instead of a list
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const PATHS = new Set(['translation', 'rotation', 'scale', 'weights']);
// Mixer steps inside warped crossfades for setTime (docs/threejs-recipe.md): three.js
// applies a warp's time scale per update, so its clip time approaches Kinema's exact
// integral as steps get shorter (the error is about ramp slope * step / 2 per second of fade).
const FINE_STEP = 1e-5;
const $ = (id) => document.getElementById(id);

let resolveReady;
let rejectReady;
const ready = new Promise((resolve, reject) => { resolveReady = resolve; rejectReady = reject; });
ready.catch(() => {});

const state = { gltf: null, json: null, root: null, byIndex: new Map(), entries: [], current: null, time: 0,
    playing: false, dirty: true, mixer: null, graph: null, renderer: null, scene: null, camera: null, controls: null };

// Plays a blend-graph recipe (docs/threejs-recipe.md): the actions in order, fades when
// their time comes through schedule(mixer.time) after each update.
function applyRecipe(mixer, root, clips, recipe) {
    const byName = new Map(clips.map((clip) => [clip.name, clip]));
    const actions = recipe.actions.map((spec) => {
        const source = byName.get(spec.clip);
        if (!source) throw new Error(`the glTF has no animation named "${spec.clip}"`);
        let clip = source.clone();  // one action per clip object: clone for each entry
        let mode = THREE.NormalAnimationBlendMode;
        if (spec.blendMode === 'additive') {
            clip = THREE.AnimationUtils.makeClipAdditive(clip, spec.referenceTime, clip, 1);
            mode = THREE.AdditiveAnimationBlendMode;
        }
        const action = mixer.clipAction(clip, root, mode);
        action.setLoop(THREE[spec.loop], Infinity);
        action.clampWhenFinished = spec.clampWhenFinished;
        action.timeScale = spec.timeScale;
        action.startAt(mixer.time + spec.startAt);
        action.setEffectiveWeight(spec.fade && spec.fade.type === 'in' ? 0 : spec.weight);
        action.play();
        return action;
    });
    const pending = new Set(recipe.actions.map((spec, i) => (spec.fade ? i : -1)).filter((i) => i >= 0));
    const warped = new Map(recipe.crossFades.map((c) => [c.to, c]));
    return (time) => {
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
}

// glTF node indices the given animations target (the nodes kinema-cli sample reports).
function animatedNodes(animationIndices) {
    const nodes = new Set();
    for (const a of animationIndices)
        for (const c of state.json.animations[a].channels || [])
            if (c.target && c.target.node !== undefined && PATHS.has(c.target.path)) nodes.add(c.target.node);
    return [...nodes].sort((x, y) => x - y);
}

function findEntry(name) {
    return state.entries.find((e) => e.kind === 'clip' && e.name === name) || state.entries.find((e) => e.name === name);
}

function stopMixers() {
    for (const mixer of [state.mixer, state.graph && state.graph.mixer]) {
        if (!mixer) continue;
        mixer.stopAllAction();  // gives the bound properties back their original values
        mixer.uncacheRoot(state.root);
    }
    state.mixer = null;
    state.graph = null;
}

// A clip as the conformance tests sample it: LoopOnce, clamped at the end, the action
// reset before mixer.setTime (which keeps an action's paused/enabled state otherwise).
function poseClip(entry, t) {
    if (!state.mixer || state.mixer.entry !== entry) {
        stopMixers();
        state.mixer = new THREE.AnimationMixer(state.root);
        state.mixer.entry = entry;
        const action = state.mixer.clipAction(entry.clip);
        action.setLoop(THREE.LoopOnce, 1);
        action.clampWhenFinished = true;
        state.mixer.action = action;
    }
    state.mixer.action.reset().play();
    state.mixer.setTime(t);
}

// A graph: the recipe played from mixer time 0, landing exactly on every fade's start
// and in `fineStep` steps inside warped fades. `fresh` rebuilds it (setTime from a script,
// or going back in time); playback advances the running mixer frame by frame, as an app.
function poseGraph(entry, t, fresh, fineStep) {
    let g = state.graph;
    if (fresh || !g || g.entry !== entry || t < g.mixer.time) {
        stopMixers();
        const mixer = new THREE.AnimationMixer(state.root);
        const recipe = entry.recipe;
        const schedule = applyRecipe(mixer, state.root, state.gltf.animations, recipe);
        const starts = recipe.actions.filter((a) => a.fade).map((a) => a.fade.start);
        const windows = recipe.crossFades.map((c) => [Math.fround(c.start), Math.fround(c.start + c.duration)]);
        g = state.graph = { entry, mixer, schedule, windows, stops: [...new Set([...starts, ...windows.flat()])].sort((a, b) => a - b) };
        schedule(0);
        mixer.update(0);  // the pose at time 0 (before any update the scene is at rest)
    }
    const advance = (to) => {
        while (g.mixer.time < to - 1e-12) {
            const now = g.mixer.time;
            let next = to;
            for (const stop of g.stops) if (stop > now + 1e-12 && stop < next) next = stop;
            if (g.windows.some(([w0, w1]) => now >= w0 - 1e-12 && now < w1)) next = Math.min(next, now + fineStep);
            g.mixer.update(next - now);
            g.schedule(g.mixer.time + 1e-12);
        }
    };
    for (const stop of g.stops) if (stop <= t) advance(stop);
    advance(t);
}

function poseAt(entry, t, fresh, fineStep = Infinity) {
    if (entry.kind === 'clip') poseClip(entry, t);
    else poseGraph(entry, t, fresh, fineStep);
    state.current = entry;
    state.time = t;
    state.dirty = true;
    showTime();
}

function setTime(seconds, name, options = {}) {
    if (!state.gltf) throw new Error('kinema.setTime: the preview has not loaded yet (await kinema.ready)');
    const entry = name === undefined ? state.current : findEntry(name);
    if (!entry) throw new Error(`kinema.setTime: no clip or graph named "${name}"`);
    if (typeof seconds !== 'number' || !Number.isFinite(seconds)) throw new Error(`kinema.setTime: time ${seconds} is not a number`);
    setPlaying(false);
    poseAt(entry, seconds, true, options.fineStep ?? FINE_STEP);
    return pose();  // drawn on the next animation frame
}

function morphOf(o) {
    if (!o) return undefined;
    if (o.morphTargetInfluences) return o;
    return o.isGroup ? o.children.find((c) => c.morphTargetInfluences) : undefined;
}

function pose() {
    const entry = state.current;
    if (!entry) return { name: '', time: 0, nodes: [] };
    const nodes = entry.nodes.map((n) => {
        const o = state.byIndex.get(n);
        const out = { index: n, name: (state.json.nodes[n] && state.json.nodes[n].name) || '',
            translation: o.position.toArray(), rotation: o.quaternion.toArray(), scale: o.scale.toArray() };
        const m = morphOf(o);
        if (m && m.morphTargetInfluences.length) out.weights = Array.from(m.morphTargetInfluences);
        return out;
    });
    return { name: entry.name, kind: entry.kind, time: state.time, nodes };
}

// ---- the page around it ----

function showTime() {
    const d = state.current ? state.current.duration : 0;
    $('time').max = String(d > 0 ? d : 1);
    $('time').value = String(state.time);
    $('clock').textContent = `${state.time.toFixed(3)} / ${d.toFixed(3)} s`;
    if (state.current) $('clip').value = String(state.entries.indexOf(state.current));
}

function setPlaying(on) {
    state.playing = on && !!state.current;
    $('play').textContent = state.playing ? 'Pause' : 'Play';
}

// Draws only when something changed, so an idle page costs nothing.
function render() {
    if (!state.renderer || !state.dirty) return;
    state.dirty = false;
    if (state.links) {  // parent-child links follow the pose
        state.root.updateMatrixWorld(true);
        const p = state.links.geometry.attributes.position;
        state.linkPairs.forEach(([a, b], i) => {
            p.setXYZ(2 * i, ...a.getWorldPosition(new THREE.Vector3()).toArray());
            p.setXYZ(2 * i + 1, ...b.getWorldPosition(new THREE.Vector3()).toArray());
        });
        p.needsUpdate = true;
    }
    state.renderer.render(state.scene, state.camera);
}

function frame(now, last) {
    const dt = Math.min((now - last) / 1000, 0.1);
    if (state.playing) {
        const d = state.current.duration;
        let t = state.time + dt;
        const wrapped = d > 0 && t > d;
        if (wrapped) t = t % d;
        poseAt(state.current, d > 0 ? t : 0, wrapped);
    }
    render();
    requestAnimationFrame((next) => frame(next, now));
}

function buildView() {
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x26282b);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.2));
    const key = new THREE.DirectionalLight(0xffffff, 2);
    key.position.set(3, 5, 4);
    scene.add(key);
    scene.add(state.root);
    // Nodes without a mesh as axes, skins as bones, sized to the scene.
    state.root.updateMatrixWorld(true);
    const box = new THREE.Box3().setFromObject(state.root);
    for (const o of state.byIndex.values()) box.expandByPoint(o.getWorldPosition(new THREE.Vector3()));
    const size = box.isEmpty() ? 1 : Math.max(box.getSize(new THREE.Vector3()).length(), 1e-3);
    const center = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
    for (const o of state.byIndex.values()) if (!o.isMesh && !morphOf(o) && !o.isBone) o.add(new THREE.AxesHelper(size / 10));
    state.root.traverse((o) => { if (o.isSkinnedMesh) scene.add(new THREE.SkeletonHelper(o.skeleton.bones[0].parent || o)); });
    // Every node joined to its parent node by a thin grey line, so a rig reads as a figure.
    const nodes = new Set(state.byIndex.values());
    state.linkPairs = [...nodes].filter((o) => nodes.has(o.parent)).map((o) => [o.parent, o]);
    if (state.linkPairs.length) {
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.Float32BufferAttribute(new Float32Array(state.linkPairs.length * 6), 3));
        state.links = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x9a9a9a }));
        state.links.frustumCulled = false;
        scene.add(state.links);
    }
    const grid = new THREE.GridHelper(Math.pow(10, Math.ceil(Math.log10(size))), 10, 0x666666, 0x3a3a3a);
    scene.add(grid);
    const camera = new THREE.PerspectiveCamera(45, 1, size / 1000, size * 100);
    camera.position.copy(center).add(new THREE.Vector3(1, 0.7, 1.4).normalize().multiplyScalar(size * 1.6));
    state.scene = scene;
    state.camera = camera;
    try {
        state.renderer = new THREE.WebGLRenderer({ antialias: true });
    } catch (error) {
        $('note').textContent = `WebGL is not available here, so nothing is drawn; kinema.setTime and kinema.pose still work.\n${error.message || error}`;
        return;
    }
    state.renderer.setPixelRatio(window.devicePixelRatio);
    $('view').appendChild(state.renderer.domElement);
    state.controls = new OrbitControls(camera, state.renderer.domElement);
    state.controls.target.copy(center);
    state.controls.update();
    state.controls.addEventListener('change', () => { state.dirty = true; });
    const resize = () => {
        const w = $('view').clientWidth;
        const h = $('view').clientHeight;
        state.renderer.setSize(w, h);
        camera.aspect = w / Math.max(h, 1);
        camera.updateProjectionMatrix();
        state.dirty = true;
    };
    window.addEventListener('resize', resize);
    resize();
}

function buildControls() {
    const select = $('clip');
    state.entries.forEach((e, i) => {
        const option = document.createElement('option');
        option.value = String(i);
        option.textContent = e.kind === 'graph' ? `graph: ${e.name}` : e.name;
        select.appendChild(option);
    });
    select.addEventListener('change', () => poseAt(state.entries[Number(select.value)], 0, true));
    $('play').addEventListener('click', () => setPlaying(!state.playing));
    $('time').addEventListener('input', () => {
        setPlaying(false);
        if (state.current) poseAt(state.current, Number($('time').value), false);
    });
    window.addEventListener('keydown', (e) => {
        if (e.code === 'Space' && e.target.tagName !== 'SELECT') {
            setPlaying(!state.playing);
            e.preventDefault();
        }
    });
}

async function main() {
    const manifest = await (await fetch('/preview.json')).json();
    const gltf = await new GLTFLoader().loadAsync('/scene.glb');
    state.gltf = gltf;
    state.json = gltf.parser.json;
    for (const [object, a] of gltf.parser.associations)
        if (object && object.isObject3D && a && a.nodes !== undefined && !state.byIndex.has(a.nodes)) state.byIndex.set(a.nodes, object);
    // One root over every scene, so tracks bind to nodes of any scene (as the tests do).
    state.root = new THREE.Group();
    for (const s of gltf.scenes) state.root.add(s);
    gltf.animations.forEach((clip, a) => {
        state.entries.push({ kind: 'clip', name: clip.name, duration: clip.duration, clip, nodes: animatedNodes([a]) });
    });
    if (manifest.graph) {
        const used = manifest.graph.recipe.actions.map((spec) => gltf.animations.findIndex((c) => c.name === spec.clip));
        state.entries.push({ kind: 'graph', name: manifest.graph.name, duration: manifest.graph.duration,
            recipe: manifest.graph.recipe, nodes: animatedNodes(used.filter((i) => i >= 0)) });
    }
    buildView();
    buildControls();
    const version = manifest.three ? `three.js r${manifest.three.split('.')[1]}` : 'three.js';
    $('info').textContent = version;
    $('title').textContent = manifest.title || '';
    if (state.renderer) $('note').textContent = state.entries.length ? '' : 'This document has no clips.';
    const start = manifest.start ? findEntry(manifest.start) : state.entries[0];
    if (start) {
        poseAt(start, 0, true);
        setPlaying(true);
    }
    requestAnimationFrame((now) => frame(now, now));
    resolveReady(true);
}

window.kinema = { ready, setTime, pose, entries: () => state.entries.map(({ name, kind, duration }) => ({ name, kind, duration })), error: null };
main().catch((error) => {
    window.kinema.error = String(error && error.message ? error.message : error);
    $('note').textContent = `The preview could not load: ${window.kinema.error}`;
    rejectReady(error);
});
