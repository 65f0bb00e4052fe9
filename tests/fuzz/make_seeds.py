#!/usr/bin/env python3
"""Writes the glTF seed corpus (text .gltf with a data-URI buffer, and a .glb) into a folder.

Its output is committed in tests/fuzz/seeds/gltf/; rerun it there after changing it.

The JSON and OBJ seeds are small hand-written files in tests/fuzz/seeds/; glTF seeds carry binary
buffers, so they are made here from first principles rather than copied from any asset.
Usage: make_seeds.py OUT_FOLDER
"""
import base64
import json
import os
import struct
import sys


def triangle_buffer():
    """Three float32 VEC3 positions, three float32 VEC3 normals, three uint16 indices (+pad)."""
    positions = [0, 0, 0, 1, 0, 0, 0, 1, 0]
    normals = [0, 0, 1] * 3
    data = struct.pack("<9f", *positions) + struct.pack("<9f", *normals)
    data += struct.pack("<3H", 0, 1, 2) + b"\0\0"
    return data


def document(buffer_entry, with_material):
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [
            {"mesh": 0, "translation": [0, 0, -2], "scale": [1, 2, 1]},
            {"camera": 0, "translation": [0, 0, 3]},
        ],
        "cameras": [{"type": "perspective",
                     "perspective": {"yfov": 0.8, "znear": 0.1, "aspectRatio": 1.5}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
        "buffers": [buffer_entry],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 36},
            {"buffer": 0, "byteOffset": 72, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }
    if with_material:
        doc["materials"] = [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1],
                                                      "metallicFactor": 0.5}}]
        doc["meshes"][0]["primitives"][0]["material"] = 0
        doc["extensionsUsed"] = ["KHR_lights_punctual"]
        doc["extensions"] = {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1, 1, 1], "intensity": 5}]}}
        doc["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}},
                             "translation": [1, 2, 3]})
        doc["scenes"][0]["nodes"].append(2)
    return doc


def glb(doc, binary):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    chunks += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    data = triangle_buffer()
    uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    seeds = {
        "triangle.gltf": json.dumps(document({"byteLength": len(data), "uri": uri}, False)),
        "lit.gltf": json.dumps(document({"byteLength": len(data), "uri": uri}, True)),
    }
    for name, text in seeds.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)
    for name, lit in (("triangle.glb", False), ("lit.glb", True)):
        with open(os.path.join(out, name), "wb") as f:
            f.write(glb(document({"byteLength": len(data)}, lit), data))


if __name__ == "__main__":
    main()
