"""Shared pieces of the README picture scripts: an RGB canvas written as PNG (zlib only) and the
colours of render/palette.cpp."""
import struct
import zlib

GROUP_COLOURS = [(230, 159, 0), (86, 180, 233), (0, 158, 115), (240, 228, 66)]  # Okabe-Ito


class Canvas:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.rows = [[255, 255, 255] * w for _ in range(h)]

    def put(self, px, py, col):
        if 0 <= px < self.w and 0 <= py < self.h:
            self.rows[py][3 * px:3 * px + 3] = list(col)

    def disc(self, cx, cy, rp, col):
        for py in range(int(cy - rp), int(cy + rp) + 1):
            dy = py + 0.5 - cy
            if rp * rp - dy * dy < 0:
                continue
            half = (rp * rp - dy * dy) ** 0.5
            for px in range(int(cx - half), int(cx + half) + 1):
                self.put(px, py, col)

    def save(self, path):
        raw = b"".join(b"\x00" + bytes(r) for r in self.rows)

        def chunk(tag, data):
            c = struct.pack(">I", len(data)) + tag + data
            return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

        with open(path, "wb") as f:
            f.write(b"\x89PNG\r\n\x1a\n")
            f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", self.w, self.h, 8, 2, 0, 0, 0)))
            f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
            f.write(chunk(b"IEND", b""))
