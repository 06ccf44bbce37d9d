#!/usr/bin/env python3
"""Writes scenarios/terrain/rough.png, the heightfield of scenarios/rough.yaml: a 16-bit greyscale
PNG of 65 x 97 samples (5 cm apart over 4.8 m x 3.2 m) of smooth bumps of +-4 cm, which fade in over
x in [0.3, 0.6] m (the robot starts on the flat part) with the scenario's origin [-1.6, -1.6] and
height_range [-0.04, 0.04]. Standard library only (zlib for the PNG stream)."""
import math
import os
import struct
import zlib

ROWS, COLS, SPACING = 65, 97, 0.05
ORIGIN_X, ORIGIN_Y, AMPLITUDE = -1.6, -1.6, 0.04


def height(x, y):
    bumps = (math.sin(7.1 * x + 0.3) * math.cos(5.3 * y - 0.7) + 0.6 * math.sin(11.7 * x - 4.1 * y + 1.1)) / 1.6
    fade = min(max((x - 0.3) / 0.3, 0.0), 1.0)
    return AMPLITUDE * fade * max(-1.0, min(1.0, bumps))


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def main():
    rows = []
    for r in range(ROWS):  # the file's first row is the far edge, y = origin_y + size_y
        y = ORIGIN_Y + (ROWS - 1 - r) * SPACING
        values = [round((height(ORIGIN_X + c * SPACING, y) + AMPLITUDE) / (2 * AMPLITUDE) * 65535) for c in range(COLS)]
        rows.append(b"\x00" + b"".join(struct.pack(">H", v) for v in values))
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", COLS, ROWS, 16, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9)) + chunk(b"IEND", b"")
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenarios", "terrain", "rough.png")
    with open(out, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main()
