#!/usr/bin/env python3
"""Shrinks a .plumbpack into a seed for fuzz_pack_reader (tests/fuzz/FuzzPackReader.cpp).

Keeps the first two workspaces with their first 24 probes and 24 items of every level's arrays,
writes the arrays again in order, 8-byte aligned, and the header's content size and SHA-256 (the
layout is in engine/headset/pack/PackFormat.h). The seed is a real pack in every field but size.
  tools/fuzz/pack-seed.py PACK OUT
"""
import hashlib
import json
import struct
import sys

ITEM_BYTES = {"points": 12, "normals": 12, "elements": 4, "fpfh": 33}
KEEP = 24


def pad8(data):
    return data + b"\0" * (-len(data) % 8)


def main(pack_path, out_path):
    raw = open(pack_path, "rb").read()
    header, content = raw[:64], raw[64:]
    manifest_size = struct.unpack("<Q", content[:8])[0]
    manifest = json.loads(content[8:8 + manifest_size])
    chunks = []  # (manifest setter, bytes)

    def keep(ref_setter, offset, count, item):
        chunks.append((ref_setter, content[offset:offset + min(count, KEEP) * item]))

    manifest["workspaces"] = manifest["workspaces"][:2]
    for ws in manifest["workspaces"]:
        probes = ws["probes"]
        keep(lambda at, p=probes: p.update(offset=at, count=min(p["count"], KEEP)),
             probes["offset"], probes["count"], 12)
        for level in ws["levels"].values():
            for key, item in ITEM_BYTES.items():
                if key in level:
                    keep(lambda at, lv=level, k=key: lv.__setitem__(k, at),
                         level[key], level["count"], item)
            level["count"] = min(level["count"], KEEP)
    # The manifest's size depends on the offsets it holds: lay out until it settles.
    for _ in range(4):
        text = json.dumps(manifest, separators=(",", ":")).encode()
        at = len(pad8(struct.pack("<Q", len(text)) + text))
        for setter, data in chunks:
            setter(at)
            at += len(pad8(data))
    text = json.dumps(manifest, separators=(",", ":")).encode()
    body = pad8(struct.pack("<Q", len(text)) + text) + b"".join(pad8(d) for _, d in chunks)
    head = header[:16] + struct.pack("<Q", len(body)) + hashlib.sha256(body).digest() + header[56:64]
    open(out_path, "wb").write(head + body)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
