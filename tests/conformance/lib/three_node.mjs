// three.js r187's GLTFLoader in plain Node 20 (no DOM), for sampling animations.
//
// What Node lacks and how it is replaced (shared/research/threejs-semantics.md, appendix):
// - `self`: GLTFParser.loadImageSource reads `self.URL`, so it is aliased to globalThis;
// - FileLoader needs fetch streams and ProgressEvent: buffers are read here instead, data:
//   URIs decoded and other URIs read from disk relative to the .gltf's folder;
// - TextureLoader needs a DOM image: textures become empty THREE.Texture objects, which
//   animation sampling never reads.
import { readFileSync } from 'node:fs';
import * as path from 'node:path';

import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

if (globalThis.self === undefined) globalThis.self = globalThis;

export { THREE };

// Decodes a data: URI (base64 or percent-encoded) into an ArrayBuffer.
export function decodeDataUri(uri) {
    const comma = uri.indexOf(',');
    if (comma < 0) throw new Error(`malformed data URI: ${uri.slice(0, 40)}...`);
    const header = uri.slice(5, comma);
    const payload = uri.slice(comma + 1);
    const bytes = header.endsWith(';base64')
        ? Buffer.from(payload, 'base64')
        : Buffer.from(decodeURIComponent(payload), 'latin1');
    return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}

function readUri(url) {
    if (url.startsWith('data:')) return decodeDataUri(url);
    const bytes = readFileSync(decodeURIComponent(url));
    return bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
}

// Stands in for parser.fileLoader (a FileLoader with responseType 'arraybuffer').
class NodeFileLoader {
    load(url, onLoad, _onProgress, onError) {
        let data;
        try {
            data = readUri(url);
        } catch (error) {
            if (onError) onError(error);
            else throw error;
            return;
        }
        onLoad(data);
    }
    setRequestHeader() { return this; }
    setPath() { return this; }
}

// Stands in for parser.textureLoader (a TextureLoader, which needs an HTMLImageElement).
class NullTextureLoader {
    load(_url, onLoad) {
        const texture = new THREE.Texture();
        if (onLoad) onLoad(texture);
        return texture;
    }
    setCrossOrigin() { return this; }
    setWithCredentials() { return this; }
    setRequestHeader() { return this; }
    setPath() { return this; }
}

function nodeEnvironmentPlugin(parser) {
    parser.fileLoader = new NodeFileLoader();
    parser.textureLoader = new NullTextureLoader();
    return { name: 'KINEMA_node_environment' };
}

// Loads a glTF with three.js's GLTFLoader.
// `data`: an ArrayBuffer/Buffer/Uint8Array holding .gltf text or a .glb, a JSON string, or
// a parsed glTF JSON object. `baseDir`: the folder external buffer URIs are relative to.
// Resolves to GLTFLoader's result ({ scene, animations, parser, ... }).
export function loadGltf(data, baseDir = '.') {
    let input = data;
    if (ArrayBuffer.isView(input)) {
        input = input.buffer.slice(input.byteOffset, input.byteOffset + input.byteLength);
    } else if (typeof input === 'object' && !(input instanceof ArrayBuffer)) {
        input = JSON.stringify(input);  // the parser must not share the caller's object
    }
    const loader = new GLTFLoader();
    loader.register(nodeEnvironmentPlugin);
    const resourcePath = baseDir.endsWith(path.sep) || baseDir.endsWith('/') ? baseDir : baseDir + '/';
    return new Promise((resolve, reject) => loader.parse(input, resourcePath, resolve, reject));
}

// Loads a .gltf or .glb file from disk; external buffers resolve next to it.
export function loadGltfFile(file) {
    return loadGltf(readFileSync(file), path.dirname(path.resolve(file)));
}

// The three.js object GLTFLoader made for each glTF node index (through
// parser.associations), so samples from three.js and Kinema line up node by node. Works
// for files without a scene too: every loaded node is in the associations map.
export function objectsByNodeIndex(gltf) {
    const byIndex = new Map();
    for (const [object, association] of gltf.parser.associations) {
        if (object && object.isObject3D && association && association.nodes !== undefined && !byIndex.has(association.nodes))
            byIndex.set(association.nodes, object);
    }
    return byIndex;
}
