#!/usr/bin/python3
"""Copies a robot folder with every binary STL mesh midpoint-subdivided.

    /usr/bin/python3 tools/subdivide_robot.py SRC DST LEVELS

Each level splits every triangle into four at its edges' midpoints: the same shape, with
4^LEVELS times the triangles and facets smaller than a pixel, as a CAD export gives them. It
measures what the renderer's cost does with the triangle count (docs/performance.md, "Meshes
with many triangles"). DST must end in SRC's folder name (e.g. /tmp/x16/irb120), so that the
URDF's package:// paths resolve to the copy. Only binary STL is handled; other files are copied
as they are.
"""
import os
import shutil
import struct
import sys


def read_stl(path):
    data = open(path, 'rb').read()
    if len(data) < 84:
        raise ValueError(f'{path}: not a binary STL (shorter than its 84-byte header)')
    n = struct.unpack('<I', data[80:84])[0]
    if len(data) < 84 + 50 * n:
        raise ValueError(f'{path}: not a binary STL ({n} triangles need {84 + 50 * n} bytes, the file has {len(data)})')
    tris = []
    for i in range(n):
        v = struct.unpack('<12f', data[84 + 50 * i:84 + 50 * i + 48])
        tris.append((v[0:3], v[3:6], v[6:9], v[9:12]))
    return data[:80], tris


def subdivide(tris):
    out = []
    mid = lambda a, b: tuple((a[k] + b[k]) / 2 for k in range(3))
    for n, a, b, c in tris:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(n, a, ab, ca), (n, ab, b, bc), (n, ca, bc, c), (n, ab, bc, ca)]
    return out


def main(argv):
    if len(argv) != 4 or not argv[3].isdigit():
        sys.stderr.write(__doc__)
        return 2
    src, dst, levels = os.path.normpath(argv[1]), os.path.normpath(argv[2]), int(argv[3])
    if os.path.basename(src) != os.path.basename(dst):
        sys.stderr.write(f"subdivide_robot: DST must end in '{os.path.basename(src)}' (package:// paths), got {dst}\n")
        return 2
    if not os.path.isdir(src):
        sys.stderr.write(f'subdivide_robot: no folder {src}\n')
        return 2
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst)
    total = 0
    for root, _, files in os.walk(dst):
        for f in sorted(files):
            if not f.lower().endswith('.stl'):
                continue
            path = os.path.join(root, f)
            try:
                header, tris = read_stl(path)
            except ValueError as e:
                sys.stderr.write(f'subdivide_robot: {e}\n')
                return 1
            for _ in range(levels):
                tris = subdivide(tris)
            with open(path, 'wb') as o:
                o.write(header)
                o.write(struct.pack('<I', len(tris)))
                for n, a, b, c in tris:
                    o.write(struct.pack('<12fH', *n, *a, *b, *c, 0))
            total += len(tris)
    print(f'{dst}: {total} triangles')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
