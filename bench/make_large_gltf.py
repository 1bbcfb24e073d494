#!/usr/bin/env python3
"""Writes the "21 MB glTF" of docs/PERFORMANCE.md "Large documents": 30 nodes, each with
translation, rotation (quaternion) and scale samplers of 18,000 LINEAR keys (5 minutes at
60 fps), seeded random walks, as OUT.gltf + OUT.bin (21.7 MB of binary data).

    bench/make_large_gltf.py /tmp/big.gltf
    kinema-cli import /tmp/big.gltf -o /tmp/big.kinema
"""
import json
import math
import os
import random
import struct
import sys

NODES, KEYS, FPS = 30, 18000, 60.0


def main(out):
    rng = random.Random(13)
    base = os.path.splitext(out)[0]
    bin_name = os.path.basename(base) + ".bin"
    blob = bytearray()
    views, accessors = [], []

    def add(values, kind, count, minmax=None):
        offset = len(blob)
        blob.extend(struct.pack("<%df" % len(values), *values))
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(values) * 4})
        a = {"bufferView": len(views) - 1, "componentType": 5126, "count": count, "type": kind}
        if minmax:
            a["min"], a["max"] = minmax
        accessors.append(a)
        return len(accessors) - 1

    times = [k / FPS for k in range(KEYS)]
    t_acc = add(times, "SCALAR", KEYS, ([times[0]], [struct.unpack("<f", struct.pack("<f", times[-1]))[0]]))
    nodes, channels, samplers = [], [], []
    for n in range(NODES):
        nodes.append({"name": "n%d" % n})
        pos, rot, scl = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0]
        tv, rv, sv = [], [], []
        for _ in range(KEYS):
            for i in range(3):
                pos[i] += rng.uniform(-0.01, 0.01)
                rot[i] += rng.uniform(-0.017, 0.017)
                scl[i] = max(0.1, scl[i] + rng.uniform(-0.002, 0.002))
            tv += pos
            sv += scl
            # Euler XYZ half angles to a unit quaternion (x, y, z, w).
            cx, sx = math.cos(rot[0] / 2), math.sin(rot[0] / 2)
            cy, sy = math.cos(rot[1] / 2), math.sin(rot[1] / 2)
            cz, sz = math.cos(rot[2] / 2), math.sin(rot[2] / 2)
            rv += [sx * cy * cz + cx * sy * sz, cx * sy * cz - sx * cy * sz, cx * cy * sz + sx * sy * cz, cx * cy * cz - sx * sy * sz]
        for path, values, kind in (("translation", tv, "VEC3"), ("rotation", rv, "VEC4"), ("scale", sv, "VEC3")):
            samplers.append({"input": t_acc, "output": add(values, kind, KEYS), "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1, "target": {"node": n, "path": path}})
    gltf = {
        "asset": {"version": "2.0", "generator": "bench/make_large_gltf.py"},
        "scene": 0, "scenes": [{"nodes": list(range(NODES))}], "nodes": nodes,
        "animations": [{"name": "take", "channels": channels, "samplers": samplers}],
        "buffers": [{"uri": bin_name, "byteLength": len(blob)}],
        "bufferViews": views, "accessors": accessors,
    }
    with open(base + ".bin", "wb") as f:
        f.write(blob)
    with open(out, "w") as f:
        json.dump(gltf, f)
    print("%s: %d nodes x TRS x %d keys, %d bytes of binary data" % (out, NODES, KEYS, len(blob)))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_large_gltf.py OUT.gltf")
    main(sys.argv[1])
