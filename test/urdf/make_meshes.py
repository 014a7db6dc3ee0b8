#!/usr/bin/env python3
"""Writes the binary STL boxes of gripper_arm.urdf into meshes/ (run from anywhere):
   python3 test/urdf/make_meshes.py"""
import os
import struct

# name: size x, y, z [m]; each box is centred on its link frame's origin.
BOXES = {"upper_arm": (0.05, 0.05, 0.30), "forearm": (0.04, 0.04, 0.25)}


def write_box(path, size):
    corner = [tuple(s / 2 * (1 if (i >> k) & 1 else -1) for k, s in enumerate(size)) for i in range(8)]
    # Two outward-facing triangles per face; vertex i has bit k set where coordinate k is +.
    quads = [(0, 4, 6, 2), (1, 3, 7, 5), (0, 1, 5, 4), (2, 6, 7, 3), (0, 2, 3, 1), (4, 5, 7, 6)]
    triangles = [t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))]
    with open(path, "wb") as f:
        f.write(b"gail_vr test mesh".ljust(80, b" "))
        f.write(struct.pack("<I", len(triangles)))
        for tri in triangles:
            f.write(struct.pack("<3f", 0.0, 0.0, 0.0))  # normals: MuJoCo computes its own
            for v in tri:
                f.write(struct.pack("<3f", *corner[v]))
            f.write(b"\0\0")


if __name__ == "__main__":
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "meshes")
    os.makedirs(out, exist_ok=True)
    for name, size in BOXES.items():
        write_box(os.path.join(out, name + ".stl"), size)
        print(os.path.join(out, name + ".stl"))
