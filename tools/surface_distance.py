#!/usr/bin/env python3
"""How far apart two robots' link surfaces are: for each link the two robot folders share, points
sampled uniformly on one link's visual meshes (area-weighted), their distance to the other's
triangles, both ways; median and 90th percentile, millimetres. Both in the link frames (the same
kinematics assumed). Debian's Python with numpy (/usr/bin/python3):

    /usr/bin/python3 tools/surface_distance.py robots/irb120_cad robots/irb120 [POINTS]

Binary and ASCII STL only (the bundled robots' format), seeded: the same numbers every time.
"""
import os
import struct
import sys
import xml.etree.ElementTree as ET

import numpy as np


def load_stl(path):
    data = open(path, "rb").read()
    n = struct.unpack("<I", data[80:84])[0] if len(data) >= 84 else 0
    if 84 + 50 * n == len(data):
        rec = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
        return np.frombuffer(data[84:], dtype=rec, count=n)["v"].astype(np.float64)
    v = [[float(x) for x in line.split()[1:4]] for line in data.decode().splitlines()
         if line.split()[:1] == ["vertex"]]
    return np.array(v).reshape(-1, 3, 3)


def link_meshes(folder):
    """Link name -> triangles of its visual meshes (link frame; origins must be identity)."""
    urdf = [f for f in os.listdir(folder) if f.endswith(".urdf")]
    if len(urdf) != 1:
        sys.exit(f"surface_distance: {folder}: expected one .urdf, found {len(urdf)}")
    pkg = os.path.basename(os.path.normpath(folder))
    out = {}
    for link in ET.parse(os.path.join(folder, urdf[0])).getroot().findall("link"):
        tris = []
        for mesh in link.findall("visual/geometry/mesh"):
            name = mesh.get("filename")
            rel = name.split(f"package://{pkg}/", 1)[-1] if name.startswith("package://") else name
            tris.append(load_stl(os.path.join(folder, rel)))
        if tris:
            out[link.get("name")] = np.concatenate(tris)
    return out


def sample(tris, n, rng):
    area = np.linalg.norm(np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]), axis=1) / 2
    t = tris[rng.choice(len(tris), n, p=area / area.sum())]
    r1, r2 = np.sqrt(rng.random(n)), rng.random(n)
    return ((1 - r1)[:, None] * t[:, 0] + (r1 * (1 - r2))[:, None] * t[:, 1]
            + (r1 * r2)[:, None] * t[:, 2])


def distance(points, tris):
    """Each point's distance to the nearest triangle (Ericson's closest point, vectorised)."""
    best = np.full(len(points), np.inf)
    p = points[:, None]
    safe = lambda x: np.where(np.abs(x) < 1e-30, 1e-30, x)
    for k in range(0, len(tris), 64):
        t = tris[k:k + 64]
        a, b, c = t[:, 0][None], t[:, 1][None], t[:, 2][None]
        ab, ac = b - a, c - a
        d1, d2 = (ab * (p - a)).sum(-1), (ac * (p - a)).sum(-1)
        d3, d4 = (ab * (p - b)).sum(-1), (ac * (p - b)).sum(-1)
        d5, d6 = (ab * (p - c)).sum(-1), (ac * (p - c)).sum(-1)
        va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
        den = safe(va + vb + vc)
        q = a + ab * (vb / den)[..., None] + ac * (vc / den)[..., None]  # inside the face
        edge_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
        q = np.where(edge_ab[..., None], a + ab * (d1 / safe(d1 - d3))[..., None], q)
        edge_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
        q = np.where(edge_ac[..., None], a + ac * (d2 / safe(d2 - d6))[..., None], q)
        edge_bc = (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0)
        q = np.where(edge_bc[..., None],
                     b + (c - b) * ((d4 - d3) / safe((d4 - d3) + (d5 - d6)))[..., None], q)
        q = np.where(((d1 <= 0) & (d2 <= 0))[..., None], a, q)
        q = np.where(((d3 >= 0) & (d4 <= d3))[..., None], b, q)
        q = np.where(((d6 >= 0) & (d5 <= d6))[..., None], c, q)
        best = np.minimum(best, np.linalg.norm(p - q, axis=-1).min(1))
    return best


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    a, b = link_meshes(sys.argv[1]), link_meshes(sys.argv[2])
    n = int(sys.argv[3]) if len(sys.argv) == 4 else 2000
    rng = np.random.default_rng(1)
    print(f"| link | {sys.argv[1]} -> {sys.argv[2]}: median / p90 [mm] | back: median / p90 [mm] |")
    print("|---|---|---|")
    for link in [l for l in a if l in b]:
        ab = distance(sample(a[link], n, rng), b[link]) * 1e3
        ba = distance(sample(b[link], n, rng), a[link]) * 1e3
        print(f"| {link} | {np.median(ab):.1f} / {np.percentile(ab, 90):.1f} | "
              f"{np.median(ba):.1f} / {np.percentile(ba, 90):.1f} |")


if __name__ == "__main__":
    main()
