// Builds small animated glTF 2.0 documents in memory: one node per channel, one animation,
// float32 accessors in a single data: URI buffer. Used to feed hand-made samplers to
// three.js's GLTFLoader exactly as a file would.
const COMPONENTS = { translation: 3, rotation: 4, scale: 3 };
const TYPES = { 3: 'VEC3', 4: 'VEC4' };
const INTERPOLATIONS = new Set(['STEP', 'LINEAR', 'CUBICSPLINE']);
const FLOAT = 5126;

function check(condition, message) {
    if (!condition) throw new Error(message);
}

// channels: [{ path: 'translation'|'rotation'|'scale', interpolation: 'STEP'|'LINEAR'|
// 'CUBICSPLINE', times: [t0, ...], values: [...] }]. `values` is the sampler output as glTF
// lays it out: one element per key, or [in-tangent, value, out-tangent] per key for
// CUBICSPLINE. Numbers are stored as float32. Node i is named `n<i>` and channel i targets it.
export function buildAnimationGltf(channels, animationName = 'conformance') {
    const accessors = [], bufferViews = [], samplers = [], targets = [], chunks = [];
    let byteLength = 0;

    function addAccessor(numbers, type, count, withBounds) {
        const data = Float32Array.from(numbers);
        bufferViews.push({ buffer: 0, byteOffset: byteLength, byteLength: data.byteLength });
        const accessor = { bufferView: bufferViews.length - 1, componentType: FLOAT, count, type };
        if (withBounds) {
            accessor.min = [Math.min(...data)];
            accessor.max = [Math.max(...data)];
        }
        accessors.push(accessor);
        chunks.push(Buffer.from(data.buffer));
        byteLength += data.byteLength;  // float32 data keeps every view 4-byte aligned
        return accessors.length - 1;
    }

    channels.forEach((channel, i) => {
        const size = COMPONENTS[channel.path];
        check(size !== undefined, `channel ${i}: unsupported path "${channel.path}"`);
        check(INTERPOLATIONS.has(channel.interpolation), `channel ${i}: bad interpolation "${channel.interpolation}"`);
        const n = channel.times.length;
        const perKey = channel.interpolation === 'CUBICSPLINE' ? 3 : 1;
        check(n > 0, `channel ${i}: no keys`);
        check(channel.values.length === n * perKey * size,
            `channel ${i}: ${channel.values.length} output numbers for ${n} keys of ${perKey} x ${size}`);
        const input = addAccessor(channel.times, 'SCALAR', n, true);
        const output = addAccessor(channel.values, TYPES[size], n * perKey, false);
        samplers.push({ input, output, interpolation: channel.interpolation });
        targets.push({ sampler: i, target: { node: i, path: channel.path } });
    });

    const buffer = Buffer.concat(chunks);
    return {
        asset: { version: '2.0', generator: 'kinema conformance tests' },
        scene: 0,
        scenes: [{ nodes: channels.map((_, i) => i) }],
        nodes: channels.map((_, i) => ({ name: `n${i}` })),
        animations: [{ name: animationName, samplers, channels: targets }],
        accessors,
        bufferViews,
        buffers: [{ byteLength: buffer.byteLength, uri: `data:application/octet-stream;base64,${buffer.toString('base64')}` }],
    };
}
