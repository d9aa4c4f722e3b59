#!/usr/bin/python3
"""Headless figures of point sets and meshes (matplotlib, Agg): the one renderer of the project.

A point set (PLY, ASCII or binary; XYZ; OFF) is drawn colored by any per-point property: a
continuous one (curvature, a feature measure) on a blue-to-yellow scale clipped to its 2nd-98th
percentiles, a label (proxy, feature class, neighborhood size; integer PLY types, or --labels)
in distinct flat colors. A mesh (OFF) is drawn as flat-shaded faces, one color per face.

usage:
  psx_figures.py POINTS OUT.png [--property NAME] [--labels] [--mesh MESH.off] [--title TEXT]
  psx_figures.py MESH.off OUT.png --mesh-only [--title TEXT]
  psx_figures.py --jobs FILE     one figure per line: POINTS<TAB>OUT.png<TAB>PROPERTY|-<TAB>TITLE
                                 (a POINTS ending in .off with PROPERTY "mesh" draws the mesh)

As a module: read_point_file(), read_off(), draw_points(), draw_mesh(), frame(), label_colors().
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

PALETTE = plt.get_cmap("tab20").colors
FEW_LABELS = plt.get_cmap("tab10").colors

PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
             "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
             "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply(path):
    """The vertex properties of a PLY file as {name: array}, and its faces (lists of indices)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise ValueError(path + ": not a PLY file")
    body = data.index(b"\n", end) + 1
    elements, form = [], "ascii"
    for line in data[:end].decode("ascii", "replace").splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "format":
            form = words[1]
        elif words[0] == "element":
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property":
            if words[1] == "list":
                elements[-1][2].append((words[4], ("list", words[2], words[3])))
            else:
                elements[-1][2].append((words[2], words[1]))
    vertices, faces = {}, []
    if form == "ascii":
        tokens = data[body:].split()
        at = 0
        for name, count, properties in elements:
            rows = []
            for _ in range(count):
                row = []
                for _, kind in properties:
                    if isinstance(kind, tuple):
                        k = int(tokens[at])
                        row.append([int(t) for t in tokens[at + 1:at + 1 + k]])
                        at += 1 + k
                    else:
                        row.append(float(tokens[at]))
                        at += 1
                rows.append(row)
            if name in ("vertex", "vertices"):
                for c, (prop, kind) in enumerate(properties):
                    vertices[prop] = np.array([r[c] for r in rows], dtype=np.dtype(PLY_TYPES[kind]))
            elif name == "face":
                faces = [r[0] for r in rows]
        return vertices, faces
    order = "<" if form == "binary_little_endian" else ">"
    at = body
    for name, count, properties in elements:
        if all(not isinstance(kind, tuple) for _, kind in properties):
            dtype = np.dtype([(prop, order + PLY_TYPES[kind]) for prop, kind in properties])
            table = np.frombuffer(data, dtype=dtype, count=count, offset=at)
            at += count * dtype.itemsize
            if name in ("vertex", "vertices"):
                vertices = {prop: table[prop].astype(table[prop].dtype.newbyteorder("="))
                            for prop, _ in properties}
            continue
        for _ in range(count):  # elements with lists (faces): item by item
            row = []
            for _, kind in properties:
                if isinstance(kind, tuple):
                    size_type = np.dtype(order + PLY_TYPES[kind[1]])
                    item_type = np.dtype(order + PLY_TYPES[kind[2]])
                    k = int(np.frombuffer(data, size_type, 1, at)[0])
                    at += size_type.itemsize
                    row.append(np.frombuffer(data, item_type, k, at).tolist())
                    at += k * item_type.itemsize
                else:
                    at += np.dtype(PLY_TYPES[kind]).itemsize
            if name == "face":
                faces.append(row[0])
    return vertices, faces


def read_off(path):
    """Vertices (n x 3) and polygons of an OFF file (comments and blank lines skipped)."""
    with open(path) as f:
        tokens = [t for line in f for t in line.split("#")[0].split()]
    if not tokens or not tokens[0].endswith("OFF"):
        raise ValueError(path + ": not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    per_vertex = 6 if tokens[0] == "NOFF" else 3
    at = 4
    vertices = np.array(tokens[at:at + per_vertex * nv], dtype=float).reshape(nv, per_vertex)[:, :3]
    at += per_vertex * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[at])
        faces.append([int(t) for t in tokens[at + 1:at + 1 + k]])
        at += 1 + k
    return vertices, faces


def read_point_file(path):
    """Positions (n x 3) and the other per-point properties ({name: array}) of PLY, XYZ or OFF."""
    extension = os.path.splitext(path)[1].lower()
    if extension == ".ply":
        vertices, _ = read_ply(path)
        xyz = np.column_stack([vertices.pop(c).astype(float) for c in ("x", "y", "z")])
        return xyz, vertices
    if extension == ".off":
        return read_off(path)[0], {}
    with open(path) as f:
        first = f.readline()
    names = first.lstrip("#").split()[3:] if first.startswith("#") else []
    data = np.loadtxt(path, ndmin=2, comments="#")
    if not names and data.shape[1] == 6:
        names = ["nx", "ny", "nz"]
    return data[:, :3], {name: data[:, 3 + c] for c, name in enumerate(names)}


def label_colors(labels):
    """Distinct flat colors: up to 10 labels straight from tab10; more from tab20, with
    neighboring labels (often neighboring regions) far apart in the palette; -1 light gray."""
    labels = np.asarray(labels).astype(int)
    unassigned = (0.8, 0.8, 0.8, 1.0)  # label -1: a VSA point in no proxy
    if len(labels) and labels.min() >= -1 and labels.max() < 10:
        return [FEW_LABELS[label] if label >= 0 else unassigned for label in labels]
    return [PALETTE[(7 * label) % len(PALETTE)] if label >= 0 else unassigned for label in labels]


def shaded(color, normal, light=np.array([0.4, -0.5, 0.77])):
    length = np.linalg.norm(normal)
    lambert = abs(np.dot(normal, light)) / length if length > 0 else 1.0
    return tuple(np.clip(np.array(color[:3]) * (0.45 + 0.55 * lambert), 0, 1))


def draw_mesh(axis, vertices, faces):
    """Faces in flat palette colors, shaded by their (Newell) normals."""
    polygons, colors = [], []
    for index, face in enumerate(faces):
        corners = vertices[face]
        normal = np.zeros(3)
        for k in range(len(face)):  # Newell's normal: right for non-convex faces too
            normal += np.cross(corners[k], corners[(k + 1) % len(face)])
        polygons.append(corners)
        colors.append(shaded(PALETTE[(7 * index) % len(PALETTE)], normal))
    axis.add_collection3d(Poly3DCollection(polygons, facecolors=colors, edgecolors="k", linewidths=0.3))


def draw_points(axis, xyz, values=None, labels=False):
    """Points colored by values (continuous or labels; NaN drawn light gray), with a colorbar."""
    size = min(12.0, max(1.0, 40000.0 / max(len(xyz), 1)))
    if values is None:
        axis.scatter(xyz[:, 0], xyz[:, 1], xyz[:, 2], c="0.35", s=size, linewidths=0)
        return None
    values = np.asarray(values, dtype=float)
    finite = np.isfinite(values)
    axis.scatter(xyz[~finite, 0], xyz[~finite, 1], xyz[~finite, 2], c="0.85", s=size, linewidths=0)
    if labels:
        # No depth shading: a label's color stays the one of its legend.
        axis.scatter(xyz[finite, 0], xyz[finite, 1], xyz[finite, 2], c=label_colors(values[finite]), s=size,
                     linewidths=0, depthshade=False)
        return None
    low, high = np.percentile(values[finite], [2, 98]) if finite.any() else (0.0, 1.0)
    return axis.scatter(xyz[finite, 0], xyz[finite, 1], xyz[finite, 2], c=values[finite], cmap="viridis",
                        vmin=low, vmax=high if high > low else low + 1e-12, s=size, linewidths=0)


def frame(axis, low, high):
    """Equal scales on the box [low, high] (flat axes padded), seen from above the front right."""
    pad = np.where(high > low, 0.0, 0.01 * max(float(np.max(high - low)), 1e-9))
    low, high = low - pad, high + pad
    axis.set_xlim(low[0], high[0])
    axis.set_ylim(low[1], high[1])
    axis.set_zlim(low[2], high[2])
    axis.set_box_aspect(high - low)
    axis.view_init(elev=20, azim=-60)
    axis.set_axis_off()


def render(points_path, png, prop=None, labels=None, mesh_path=None, title=None):
    """One figure: the points colored by prop (or the mesh alone, for points_path ending in .off
    with prop "mesh"), next to the mesh of mesh_path if given. Returns png."""
    mesh_only = prop == "mesh" and points_path.lower().endswith(".off")
    panels = [] if mesh_only else ["points"]
    if mesh_path or mesh_only:
        panels.append("mesh")
    fig = plt.figure(figsize=(4.2 * len(panels), 4.2))
    low = high = None
    if not mesh_only:
        xyz, properties = read_point_file(points_path)
        if prop not in (None, "", "-") and prop not in properties:
            raise KeyError("%s has no property '%s' (it has: %s)" % (points_path, prop, " ".join(properties)))
        values = properties.get(prop) if prop not in (None, "", "-") else None
        if labels is None:
            labels = values is not None and values.dtype.kind in "iu"
        axis = fig.add_subplot(1, len(panels), 1, projection="3d")
        scale = draw_points(axis, xyz, values, labels)
        if scale is not None:
            fig.colorbar(scale, ax=axis, shrink=0.6, pad=0.02)
        low, high = xyz.min(axis=0), xyz.max(axis=0)
        frame(axis, low, high)
        axis.set_title(prop if values is not None else "%d points" % len(xyz), fontsize=9)
    if "mesh" in panels:
        vertices, faces = read_off(mesh_path or points_path)
        axis = fig.add_subplot(1, len(panels), len(panels), projection="3d")
        if faces:
            draw_mesh(axis, vertices, faces)
        if low is None:
            low, high = vertices.min(axis=0), vertices.max(axis=0)
        frame(axis, low, high)
        axis.set_title("%d faces" % len(faces), fontsize=9)
    fig.suptitle(title or os.path.splitext(os.path.basename(png))[0], fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(png, dpi=80)
    plt.close(fig)
    return png


def main(arguments):
    if not arguments or arguments[0] in ("-h", "--help"):
        sys.exit(__doc__)
    if arguments[0] == "--jobs":
        with open(arguments[1]) as f:
            for line in f:
                if line.strip():
                    fields = line.rstrip("\n").split("\t") + ["", ""]
                    print("wrote", render(fields[0], fields[1], fields[2], title=fields[3] or None))
        return
    points_path, png = arguments[0], arguments[1]
    options = {"--property": None, "--mesh": None, "--title": None}
    flags = set()
    rest = arguments[2:]
    while rest:
        name = rest.pop(0)
        if name in ("--labels", "--mesh-only"):
            flags.add(name)
        elif name in options and rest:
            options[name] = rest.pop(0)
        else:
            sys.exit("psx_figures.py: unknown or incomplete option " + name + "\n" + __doc__)
    prop = "mesh" if "--mesh-only" in flags else options["--property"]
    print("wrote", render(points_path, png, prop, True if "--labels" in flags else None, options["--mesh"],
                          options["--title"]))


if __name__ == "__main__":
    main(sys.argv[1:])
