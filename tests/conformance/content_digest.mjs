// Everything in a glTF file that is not animation, as three.js's GLTFLoader sees it,
// printed as JSON so two files can be compared whatever their accessor numbering:
//   node content_digest.mjs FILE
// Per glTF node index: name, local matrix, userData (extras, unknown extensions), camera,
// light, and for meshes every primitive's geometry (each attribute's decoded values hashed
// with SHA-256, morph targets, index), material (every property three.js set from the
// file, textures by index with their sampler settings), skin (bones by node index, inverse
// bind matrices, bind matrix). Images as SHA-256 of their bytes. Animations are left out on
// purpose: an export rewrites them.
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import * as path from 'node:path';

import { decodeDataUri, loadGltfFile, THREE } from './lib/three_node.mjs';

function sha256(bytes) {
    return createHash('sha256').update(Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength)).digest('hex');
}

// Attribute values read through three.js's accessors (so interleaved and sparse data read
// as the renderer would), hashed as float64.
function attributeDigest(attribute) {
    const n = attribute.count * attribute.itemSize;
    const values = new Float64Array(n);
    for (let i = 0; i < attribute.count; i++)
        for (let c = 0; c < attribute.itemSize; c++) values[i * attribute.itemSize + c] = attribute.getComponent(i, c);
    const array = attribute.isInterleavedBufferAttribute ? attribute.data.array : attribute.array;
    return {
        count: attribute.count,
        itemSize: attribute.itemSize,
        normalized: attribute.normalized,
        arrayType: array.constructor.name,
        sha256: sha256(values),
    };
}

function geometryDigest(geometry) {
    const attributes = {};
    for (const [name, attribute] of Object.entries(geometry.attributes)) attributes[name] = attributeDigest(attribute);
    const morph = {};
    for (const [name, list] of Object.entries(geometry.morphAttributes)) morph[name] = list.map(attributeDigest);
    return {
        attributes,
        morphAttributes: morph,
        morphTargetsRelative: geometry.morphTargetsRelative,
        index: geometry.index ? attributeDigest(geometry.index) : null,
        groups: geometry.groups,
        userData: geometry.userData,
    };
}

// Plain values and three.js math types as JSON; object references other than textures are
// left out (they are digested where they are owned).
function valueDigest(value, associations) {
    if (value === null || value === undefined) return null;
    if (typeof value === 'number' || typeof value === 'string' || typeof value === 'boolean') return value;
    if (value.isColor) return [value.r, value.g, value.b];
    if (value.isVector2 || value.isVector3 || value.isVector4 || value.isEuler || value.isMatrix3 || value.isMatrix4 || value.isQuaternion)
        return value.toArray();
    if (value.isTexture) {
        const assoc = associations.get(value);
        return {
            texture: assoc ? assoc.textures : null,
            channel: value.channel,
            offset: value.offset.toArray(),
            repeat: value.repeat.toArray(),
            rotation: value.rotation,
            wrapS: value.wrapS,
            wrapT: value.wrapT,
            magFilter: value.magFilter,
            minFilter: value.minFilter,
            flipY: value.flipY,
            colorSpace: value.colorSpace,
            userData: value.userData,
        };
    }
    if (Array.isArray(value)) return value.map((v) => valueDigest(v, associations));
    return undefined;
}

const SKIP = new Set(['uuid', 'id', 'version', '_listeners']);

function materialDigest(material, associations) {
    const out = { type: material.type, userData: material.userData };
    for (const key of Object.keys(material)) {
        if (SKIP.has(key) || key.startsWith('_') || key === 'userData') continue;
        const v = valueDigest(material[key], associations);
        if (v !== undefined) out[key] = v;
    }
    return out;
}

function nodeIndexOf(object, associations) {
    const a = associations.get(object);
    return a && a.nodes !== undefined ? a.nodes : null;
}

function objectDigest(object, associations) {
    object.updateMatrix();
    const out = {
        type: object.type,
        name: object.name,
        matrix: object.matrix.toArray(),
        userData: object.userData,
        children: object.children.map((c) => nodeIndexOf(c, associations) ?? `(${c.type} ${c.name})`),
    };
    if (object.isMesh || object.isLine || object.isPoints) {
        out.geometry = geometryDigest(object.geometry);
        const materials = Array.isArray(object.material) ? object.material : [object.material];
        out.material = materials.map((m) => materialDigest(m, associations));
        out.materialIndex = materials.map((m) => (associations.get(m) || {}).materials ?? null);
        if (object.morphTargetInfluences) out.morphTargetInfluences = object.morphTargetInfluences;
        if (object.morphTargetDictionary) out.morphTargetDictionary = object.morphTargetDictionary;
    }
    if (object.isSkinnedMesh) {
        out.skin = {
            bones: object.skeleton.bones.map((b) => nodeIndexOf(b, associations)),
            boneInverses: object.skeleton.boneInverses.map((m) => m.toArray()),
            bindMatrix: object.bindMatrix.toArray(),
        };
    }
    if (object.isCamera) {
        out.camera = {};
        for (const key of ['fov', 'aspect', 'near', 'far', 'left', 'right', 'top', 'bottom', 'zoom'])
            if (object[key] !== undefined) out.camera[key] = object[key];
    }
    if (object.isLight) out.light = { color: valueDigest(object.color), intensity: object.intensity, distance: object.distance, angle: object.angle, penumbra: object.penumbra, decay: object.decay };
    // A mesh node with several primitives: its children are the primitives.
    out.objects = object.children.filter((c) => nodeIndexOf(c, associations) === null).map((c) => objectDigest(c, associations));
    return out;
}

function imageBytes(json, image, file, buffers) {
    if (image.bufferView !== undefined) return buffers.get(image.bufferView);
    if (image.uri === undefined) return new Uint8Array();
    if (image.uri.startsWith('data:')) return new Uint8Array(decodeDataUri(image.uri));
    return readFileSync(path.join(path.dirname(path.resolve(file)), decodeURIComponent(image.uri)));
}

async function main() {
    const file = process.argv[2];
    if (!file) throw new Error('usage: node content_digest.mjs FILE');
    const gltf = await loadGltfFile(file);
    const { json, associations } = gltf.parser;

    const nodes = {};
    for (const [object] of associations) {
        const index = object && object.isObject3D ? nodeIndexOf(object, associations) : null;
        if (index !== null && nodes[index] === undefined) nodes[index] = objectDigest(object, associations);
    }

    const views = new Map();
    for (const image of json.images || [])
        if (image.bufferView !== undefined && !views.has(image.bufferView))
            views.set(image.bufferView, new Uint8Array(await gltf.parser.getDependency('bufferView', image.bufferView)));
    const images = (json.images || []).map((image) => ({
        name: image.name ?? null,
        mimeType: image.mimeType ?? null,
        sha256: sha256(imageBytes(json, image, file, views)),
        extras: image.extras ?? null,
    }));

    const strip = (list) => (list || []).map((o) => o);
    const out = {
        asset: { ...json.asset, generator: undefined },
        extensionsUsed: [...(json.extensionsUsed || [])].sort(),
        extensionsRequired: [...(json.extensionsRequired || [])].sort(),
        extras: json.extras ?? null,
        scene: json.scene ?? null,
        scenes: (gltf.scenes || []).map((s) => ({ name: s.name, userData: s.userData, nodes: s.children.map((c) => nodeIndexOf(c, associations)) })),
        nodes,
        textures: strip(json.textures),
        samplers: strip(json.samplers),
        images,
        counts: {
            nodes: (json.nodes || []).length,
            meshes: (json.meshes || []).length,
            materials: (json.materials || []).length,
            skins: (json.skins || []).length,
            cameras: (json.cameras || []).length,
            images: (json.images || []).length,
        },
    };
    process.stdout.write(JSON.stringify(out));
}

main().catch((error) => {
    process.stderr.write(`content_digest.mjs: ${error.stack || error}\n`);
    process.exit(1);
});
