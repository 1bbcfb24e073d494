// three.js's side of the import-export fixed-point test (fixed_point_test.cpp): plays two
// glTF files through GLTFLoader + AnimationMixer and says how far apart they play.
//
// Request: { pairs: [{ a: FILE, b: FILE }], n: SAMPLES }
// Response: [{ units, degrees, compared, missing: [...], error }], one per pair: the largest
// per-component difference of position, scale and morph weights and the largest angle
// between the quaternions (q and -q agree) of every node each animation of `a` moves, at n
// times over the animation's duration (and the same times for the animation of `b` with
// the same index and name). `missing` names what one file has and the other not.
import { serve } from './lib/harness.mjs';
import { loadGltfFile, objectsByNodeIndex, THREE } from './lib/three_node.mjs';
import { sampleClip } from './lib/mixer_sample.mjs';

const PATHS = new Set(['translation', 'rotation', 'scale', 'weights']);

async function play(file, n) {
    const gltf = await loadGltfFile(file);
    const json = gltf.parser.json;
    const byIndex = objectsByNodeIndex(gltf);
    const root = new THREE.Group();
    for (const scene of gltf.scenes) root.add(scene);
    return gltf.animations.map((clip, a) => {
        const channels = (json.animations[a].channels || []).filter((c) => c.target && c.target.node !== undefined && PATHS.has(c.target.path));
        const nodes = [...new Set(channels.map((c) => c.target.node))].sort((x, y) => x - y);
        const times = Array.from({ length: n }, (_, i) => (n === 1 ? 0 : (clip.duration * i) / (n - 1)));
        const objects = nodes.map((node) => byIndex.get(node));
        const morphOf = (o) => (o && o.morphTargetInfluences ? o : o && o.isGroup ? o.children.find((c) => c.morphTargetInfluences) : undefined);
        const samples = sampleClip(root, clip, times, () => objects.map((o) => {
            const m = morphOf(o);
            return o ? { t: o.position.toArray(), r: o.quaternion.toArray(), s: o.scale.toArray(), w: m ? Array.from(m.morphTargetInfluences) : [] } : null;
        }));
        return { name: clip.name, duration: clip.duration, nodes, samples };
    });
}

function compare(pa, pb) {
    const out = { units: 0, degrees: 0, compared: 0, missing: [] };
    if (pa.length !== pb.length) out.missing.push(`${pa.length} animations against ${pb.length}`);
    for (let c = 0; c < Math.min(pa.length, pb.length); c++) {
        const a = pa[c], b = pb[c];
        if (a.name !== b.name || a.duration !== b.duration || a.nodes.join() !== b.nodes.join()) {
            out.missing.push(`animation ${c}: "${a.name}" (${a.duration} s, nodes ${a.nodes}) against "${b.name}" (${b.duration} s, nodes ${b.nodes})`);
            continue;
        }
        a.samples.forEach((sa, i) => sa.forEach((va, k) => {
            const vb = b.samples[i][k];
            if (!va || !vb) return;
            for (const key of ['t', 's', 'w'])
                va[key].forEach((x, j) => { out.units = Math.max(out.units, Math.abs(x - vb[key][j])); });
            // The angle between unit quaternions, 2 atan2(|a - b|, |a + b|) with b on a's
            // hemisphere: exactly 0 for equal ones (2 acos(a . b) is not, near 1).
            const sign = va.r.reduce((s, x, j) => s + x * vb.r[j], 0) < 0 ? -1 : 1;
            const minus = Math.hypot(...va.r.map((x, j) => x - sign * vb.r[j]));
            const plus = Math.hypot(...va.r.map((x, j) => x + sign * vb.r[j]));
            out.degrees = Math.max(out.degrees, (2 * Math.atan2(minus, plus) * 180) / Math.PI);
            out.compared++;
        }));
    }
    return out;
}

serve(async (request) => {
    const results = [];
    for (const pair of request.pairs) {
        try {
            results.push(compare(await play(pair.a, request.n), await play(pair.b, request.n)));
        } catch (error) {
            results.push({ error: String(error && error.message ? error.message : error) });
        }
    }
    return results;
});
