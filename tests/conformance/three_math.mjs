// three.js r187's rotation math on batches of inputs, for tests/conformance/*_test.cpp.
// Request (every key optional; each answer is an array in the same order):
//   eulerToQuat:  [{ angles: [x, y, z], order }]  -> [[x, y, z, w]]  Quaternion.setFromEuler
//   quatToEuler:  [{ q: [x, y, z, w], order }]    -> [[x, y, z]]     Euler.setFromQuaternion
//   quatToMatrix: [[x, y, z, w]]                  -> [[m11, m12, m13, m21, ..., m33]]
//                                                    Matrix4.makeRotationFromQuaternion
//   matrixToQuat: [[m11, m12, m13, m21, ..., m33]] -> [[x, y, z, w]]
//                                                    Quaternion.setFromRotationMatrix
//   slerpFlat:    [{ a: [x, y, z, w], b: [...], t }] -> [[x, y, z, w]]
//                                                    Quaternion.slerpFlat on Float64Arrays
// Matrices travel row-major (m[row][col], as kinema::Mat3); three stores them column-major.
import { serve, plain } from './lib/harness.mjs';
import { THREE } from './lib/three_node.mjs';

const ORDERS = new Set(['XYZ', 'YZX', 'ZXY', 'XZY', 'YXZ', 'ZYX']);

function checkOrder(order) {
    if (!ORDERS.has(order)) throw new Error(`unknown Euler order "${order}"`);
    return order;
}

const quatArray = (q) => [q.x, q.y, q.z, q.w];

function rowMajor3(matrix4) {
    const te = matrix4.elements;  // column-major 4x4
    const rows = [];
    for (let r = 0; r < 3; ++r)
        for (let c = 0; c < 3; ++c) rows.push(te[c * 4 + r]);
    return rows;
}

function eulerToQuat({ angles, order }) {
    const euler = new THREE.Euler(angles[0], angles[1], angles[2], checkOrder(order));
    return quatArray(new THREE.Quaternion().setFromEuler(euler));
}

function quatToEuler({ q, order }) {
    const euler = new THREE.Euler().setFromQuaternion(new THREE.Quaternion(...q), checkOrder(order));
    return [euler.x, euler.y, euler.z];
}

function quatToMatrix(q) {
    return rowMajor3(new THREE.Matrix4().makeRotationFromQuaternion(new THREE.Quaternion(...q)));
}

function matrixToQuat(m) {
    // Matrix4.set takes its arguments row by row.
    const matrix4 = new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
    return quatArray(new THREE.Quaternion().setFromRotationMatrix(matrix4));
}

function slerpFlat({ a, b, t }) {
    const dst = new Float64Array(4);
    THREE.Quaternion.slerpFlat(dst, 0, Float64Array.from(a), 0, Float64Array.from(b), 0, t);
    return plain(dst);
}

const OPERATIONS = { eulerToQuat, quatToEuler, quatToMatrix, matrixToQuat, slerpFlat };

serve((request) => {
    const response = {};
    for (const [name, inputs] of Object.entries(request)) {
        const operation = OPERATIONS[name];
        if (!operation) throw new Error(`unknown operation "${name}"`);
        response[name] = inputs.map(operation);
    }
    return response;
});
