#!/usr/bin/python3
"""Test of scripts/psx_figures.py: renders a small point set colored by a label property, from an
ASCII and from a binary little-endian PLY, and a mesh; checks that each PNG was written, decodes,
and shows the label colors (the points were drawn, in the colors of their labels).

usage: check_figure.py SCRIPTS_DIR WORK_DIR
"""
import os
import struct
import sys

sys.path.insert(0, sys.argv[1])
import numpy as np  # noqa: E402
import psx_figures  # noqa: E402
from matplotlib import image  # noqa: E402

work = sys.argv[2]
os.makedirs(work, exist_ok=True)
# Two squares of 400 points each at z = 0 and z = 1, labelled 0 and 1.
points = [(i / 19.0, j / 19.0, float(layer), layer) for layer in (0, 1) for i in range(20) for j in range(20)]
header = "ply\nformat %s 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\n" \
         "property int label\nend_header\n"
ascii_path = os.path.join(work, "labels_ascii.ply")
with open(ascii_path, "w") as f:
    f.write(header % ("ascii", len(points)))
    f.writelines("%g %g %g %d\n" % p for p in points)
binary_path = os.path.join(work, "labels_binary.ply")
with open(binary_path, "wb") as f:
    f.write((header % ("binary_little_endian", len(points))).encode())
    f.write(b"".join(struct.pack("<dddi", *p) for p in points))
mesh_path = os.path.join(work, "square.off")
with open(mesh_path, "w") as f:
    f.write("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")

xyz, properties = psx_figures.read_point_file(binary_path)
assert xyz.shape == (800, 3) and properties["label"].tolist() == [p[3] for p in points], "binary PLY misread"
ascii_xyz, _ = psx_figures.read_point_file(ascii_path)
assert np.allclose(ascii_xyz, xyz), "ASCII and binary PLY differ"

expected = [np.array(c) for c in psx_figures.label_colors([0, 1])]
for source in (ascii_path, binary_path):
    png = psx_figures.render(source, os.path.splitext(source)[0] + ".png", "label")
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n", png + ": not a PNG"
    pixels = image.imread(png)[:, :, :3]
    for color in expected:
        near = np.all(np.abs(pixels - color) < 0.02, axis=2).sum()
        assert near >= 50, "%s: label color %s on %d pixels only" % (png, color, near)
    print("ok:", png, pixels.shape)
png = psx_figures.render(mesh_path, os.path.join(work, "square.png"), "mesh")
pixels = image.imread(png)[:, :, :3]
assert (np.abs(pixels - 1.0).sum(axis=2) > 0.3).sum() > 500, png + ": the face is not drawn"
print("ok:", png)
