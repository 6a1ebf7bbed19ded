#!/usr/bin/env python3
"""Writes seed inputs for fuzz_recording_reader (tests/fuzz/FuzzRecordingReader.cpp) into a folder.

An input is: 2 bytes (little-endian) extrinsics length, 3 bytes poses length, the extrinsics text,
the poses text ("Depth Long Throw_rig2world.txt") and a "Depth Long Throw.tar". The seeds are a
whole two-frame recording (ustar, GNU and pax archives) and small ones whose images are cut, so
that the fuzzer starts from every branch of the reader.
"""
import io
import os
import struct
import sys
import tarfile

T0 = 133300000000000000  # FILETIME, in 2023
PIXELS = 320 * 288
IDENTITY = "1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1"


def archive(entries, fmt):
    out = io.BytesIO()
    with tarfile.open(fileobj=out, mode="w", format=fmt) as tar:
        for name, data in entries:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
    return out.getvalue()


def pgm(samples):
    return b"P5\n320 288\n65535\n" + samples


def seed(extrinsics, poses, tar):
    e, p = extrinsics.encode(), poses.encode()
    return struct.pack("<H", len(e)) + len(p).to_bytes(3, "little") + e + p + tar


def main(folder):
    os.makedirs(folder, exist_ok=True)
    times = [T0, T0 + 2000000]
    poses = "".join(f"{t},{IDENTITY}\n" for t in times)
    whole = bytes(range(256)) * (2 * PIXELS // 256)
    seeds = {
        "whole-ustar": [(f"{t}.pgm", pgm(whole)) for t in times] +
                       [(f"{times[0]}_ab.pgm", pgm(whole))],
        "long-names-gnu": [("d/" * 60 + f"{times[0]}.pgm", pgm(whole))],
        "long-names-pax": [("p/" * 60 + f"{times[1]}.pgm", pgm(whole))],
        "cut-image": [(f"{times[0]}.pgm", pgm(b"\x01" * 64)), ("notes.txt", b"x")],
        "bad-header": [(f"{times[0]}.pgm", b"P5\n319 288\n65535\n" + b"\x00" * 32)],
    }
    formats = {"long-names-gnu": tarfile.GNU_FORMAT, "long-names-pax": tarfile.PAX_FORMAT}
    for name, entries in seeds.items():
        tar = archive(entries, formats.get(name, tarfile.USTAR_FORMAT))
        with open(os.path.join(folder, name), "wb") as f:
            f.write(seed(IDENTITY, poses, tar))
    with open(os.path.join(folder, "bad-poses"), "wb") as f:
        f.write(seed(IDENTITY, f"{T0},1,2,nan\n{T0},{IDENTITY}\n", archive([], tarfile.USTAR_FORMAT)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tests/fuzz/corpus/fuzz_recording_reader")
