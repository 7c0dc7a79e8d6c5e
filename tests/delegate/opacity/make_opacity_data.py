#!/usr/bin/env python3
"""Writes the opacity test data (tests/delegate/opacity_test.cpp):

half_cutout.png   8 x 8 RGBA, red everywhere; the left half (columns 0-3) has alpha 0, the
                  right half alpha 255: cut out on the left, opaque on the right.
alpha_modes.gltf  an orthographic camera at z = 5 looking down -Z (2 units high) over three
                  unit quads and no lights:
                    Ground  (3 x 3 at z = -1): OPAQUE, baseColorFactor (0, 0, 1, 0.25): the
                            alpha is ignored, it renders opaque;
                    Mask    (x in [-1, 0] at z = 0): MASK, alphaCutoff 0.5, baseColorTexture
                            half_cutout.png: the ground shows through its left half;
                    Blend   (x in [0, 1] at z = 0): BLEND, baseColorFactor (0, 1, 0, 0.5).
Run it from this folder; the files are committed.
"""

import base64
import json
import struct
import zlib


def png_rgba(width, height, pixel):
    rows = b"".join(
        b"\0" + b"".join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) +
            chunk(b"IEND", b""))


def quad_buffer():
    positions = [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)]
    normals = [(0, 0, 1)] * 4
    uvs = [(0, 1), (1, 1), (1, 0), (0, 0)]  # glTF's v runs down the image
    indices = [0, 1, 2, 0, 2, 3]
    data = b"".join(struct.pack("<3f", *p) for p in positions)
    data += b"".join(struct.pack("<3f", *n) for n in normals)
    data += b"".join(struct.pack("<2f", *t) for t in uvs)
    data += struct.pack("<6H", *indices) + b"\0\0"
    return data


def gltf():
    data = quad_buffer()
    views = [(0, 48, 34962), (48, 48, 34962), (96, 32, 34962), (128, 12, 34963)]
    primitive = {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3}
    return {
        "asset": {"version": "2.0", "generator": "make_opacity_data.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2, 3]}],
        "nodes": [
            {"name": "Camera", "camera": 0, "translation": [0, 0, 5]},
            {"name": "Ground", "mesh": 0, "translation": [0, 0, -1], "scale": [3, 3, 1]},
            {"name": "Mask", "mesh": 1, "translation": [-0.5, 0, 0]},
            {"name": "Blend", "mesh": 2, "translation": [0.5, 0, 0]},
        ],
        "cameras": [{"type": "orthographic",
                     "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 100}}],
        "meshes": [{"name": name, "primitives": [dict(primitive, material=i)]}
                   for i, name in enumerate(["Ground", "Mask", "Blend"])],
        "materials": [
            {"name": "Ground", "pbrMetallicRoughness": {
                "baseColorFactor": [0, 0, 1, 0.25], "metallicFactor": 0, "roughnessFactor": 1}},
            {"name": "Mask", "alphaMode": "MASK", "alphaCutoff": 0.5, "pbrMetallicRoughness": {
                "baseColorTexture": {"index": 0}, "metallicFactor": 0, "roughnessFactor": 1}},
            {"name": "Blend", "alphaMode": "BLEND", "pbrMetallicRoughness": {
                "baseColorFactor": [0, 1, 0, 0.5], "metallicFactor": 0, "roughnessFactor": 1}},
        ],
        "textures": [{"source": 0, "sampler": 0}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728}],
        "images": [{"uri": "half_cutout.png"}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": n, "target": t}
                        for o, n, t in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-0.5, -0.5, 0], "max": [0.5, 0.5, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
    }


if __name__ == "__main__":
    with open("half_cutout.png", "wb") as f:
        f.write(png_rgba(8, 8, lambda x, y: (255, 0, 0, 0 if x < 4 else 255)))
    with open("alpha_modes.gltf", "w") as f:
        json.dump(gltf(), f, indent=1)
        f.write("\n")
