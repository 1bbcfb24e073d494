// What three.js's GLTFLoader makes of a file's meshes, for the subdivision tests:
//   node mesh_counts.mjs FILE
// {"meshes": [{"mesh", "primitive", "vertices", "triangles", "points", "edges", "skinned",
//   "morphTargets", "weightSums": [min, max]}]} per primitive in file order. "points" and
// "edges" count distinct positions and distinct undirected edges between them (positions
// compared exactly), so a seam's split vertices count once, as in the surface's topology.
import { loadGltfFile } from './lib/three_node.mjs';

async function main() {
    const file = process.argv[2];
    if (!file) throw new Error('usage: node mesh_counts.mjs FILE');
    const gltf = await loadGltfFile(file);
    const out = { meshes: [] };
    const json = gltf.parser.json;
    for (let m = 0; m < (json.meshes || []).length; m++) {
        const loaded = await gltf.parser.getDependency('mesh', m);
        const parts = loaded.isGroup ? loaded.children : [loaded];
        parts.forEach((object, p) => {
            const g = object.geometry;
            const pos = g.getAttribute('position');
            const key = (i) => `${pos.getX(i)},${pos.getY(i)},${pos.getZ(i)}`;
            const point = new Map();
            for (let i = 0; i < pos.count; i++) if (!point.has(key(i))) point.set(key(i), point.size);
            const index = g.getIndex();
            const corner = (k) => (index ? index.getX(k) : k);
            const triangles = (index ? index.count : pos.count) / 3;
            const edges = new Set();
            for (let t = 0; t < triangles; t++)
                for (let e = 0; e < 3; e++) {
                    const a = point.get(key(corner(3 * t + e))), b = point.get(key(corner(3 * t + ((e + 1) % 3))));
                    edges.add(a < b ? `${a}-${b}` : `${b}-${a}`);
                }
            const w = g.getAttribute('skinWeight');
            let lo = Infinity, hi = -Infinity;
            if (w) for (let i = 0; i < w.count; i++) {
                const s = w.getX(i) + w.getY(i) + w.getZ(i) + w.getW(i);
                lo = Math.min(lo, s);
                hi = Math.max(hi, s);
            }
            out.meshes.push({
                mesh: m, primitive: p, vertices: pos.count, triangles, points: point.size, edges: edges.size,
                skinned: !!object.isSkinnedMesh, morphTargets: (g.morphAttributes.position || []).length,
                weightSums: w ? [lo, hi] : null,
            });
        });
    }
    process.stdout.write(JSON.stringify(out) + '\n');
}

main().catch((error) => {
    process.stderr.write(`${error && error.stack ? error.stack : error}\n`);
    process.exit(1);
});
