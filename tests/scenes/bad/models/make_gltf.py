#!/usr/bin/env python3
"""Writes the malformed glTF corpus beside this script (tests/malformed.rs reads it through the
scene files in tests/scenes/bad and tests/scenes/fallback). Run it again after changing a case."""
import json, struct

# One triangle: 3 float positions (36 bytes), 3 u16 indices (6 bytes, padded to 8).
positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
indices = struct.pack("<3H", 0, 1, 2) + b"\0\0"
bad_indices = struct.pack("<3H", 0, 1, 7) + b"\0\0"
with open("tri.bin", "wb") as f:
    f.write(positions + indices)
with open("tri-bad-index.bin", "wb") as f:
    f.write(positions + bad_indices)


def doc(bin_uri="tri.bin", count=3, component=5126, mode=None, required=None, images=None,
        length=44):
    prim = {"attributes": {"POSITION": 0}, "indices": 1}
    if mode is not None:
        prim["mode"] = mode
    if images:
        prim["material"] = 0
    d = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [prim]}],
        "buffers": [{"uri": bin_uri, "byteLength": length}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": component, "count": count, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
    }
    if required:
        d["extensionsUsed"] = required
        d["extensionsRequired"] = required
    if images:
        d["images"] = [{"uri": u} for u in images]
        d["textures"] = [{"source": 0}]
        d["materials"] = [{"name": "m", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    return d


def write(name, d):
    with open(name, "w") as f:
        json.dump(d, f, indent=1)


write("accessor-bounds.gltf", doc(count=30))
write("missing-buffer.gltf", doc(bin_uri="nothere.bin"))
write("index-range.gltf", doc(bin_uri="tri-bad-index.bin"))
write("component-type.gltf", doc(component=5121))
write("points.gltf", doc(mode=0))
write("extension.gltf", doc(required=["KHR_draco_mesh_compression"]))
write("buffer-length.gltf", doc(length=3_000_000_000))
write("missing-image.gltf", doc(images=["nothere.png"]))

# A .glb: header, JSON chunk, BIN chunk; then broken copies.
body = dict(doc())
body["buffers"] = [{"byteLength": 44}]
js = json.dumps(body).encode()
js += b" " * (-len(js) % 4)
binary = positions + indices
glb = b"glTF" + struct.pack("<II", 2, 12 + 8 + len(js) + 8 + len(binary))
glb += struct.pack("<I", len(js)) + b"JSON" + js + struct.pack("<I", len(binary)) + b"BIN\0" + binary
with open("truncated.glb", "wb") as f:
    f.write(glb[: len(glb) // 2])
# The header's total length claims 2 GB.
with open("huge-length.glb", "wb") as f:
    f.write(glb[:8] + struct.pack("<I", 0x7FFF0000) + glb[12:])
