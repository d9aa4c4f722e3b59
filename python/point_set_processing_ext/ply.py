"""PLY point sets as numpy arrays: the files the psx command reads and writes.

read_ply(path) returns the vertex properties as a dict of 1-d arrays, in file order;
write_ply(path, properties) writes such a dict as binary little-endian PLY. Only the vertex
element is read (points, with any scalar properties: x y z, nx ny nz, labels, measures);
binary files can be opened as memory maps (mmap=True), so a large cloud is read in slices.
"""
import numpy as np

_TYPES = {
    "char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1",
    "short": "i2", "int16": "i2", "ushort": "u2", "uint16": "u2",
    "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
    "float": "f4", "float32": "f4", "double": "f8", "float64": "f8",
}
_NAMES = {"i1": "char", "u1": "uchar", "i2": "short", "u2": "ushort", "i4": "int", "u4": "uint",
          "f4": "float", "f8": "double"}


class PlyHeader:
    """The parsed header: format, vertex count, the vertex dtype and where the data starts."""

    def __init__(self, path):
        with open(path, "rb") as stream:
            if stream.readline().strip() != b"ply":
                raise ValueError("%s: not a PLY file" % path)
            self.format, self.count, fields, element = None, None, [], None
            while True:
                line = stream.readline()
                if not line:
                    raise ValueError("%s: the PLY header does not end" % path)
                words = line.decode("ascii", "replace").split()
                if not words or words[0] in ("comment", "obj_info"):
                    continue
                if words[0] == "format":
                    self.format = words[1]
                elif words[0] == "element":
                    element = words[1]
                    if element == "vertex":
                        self.count = int(words[2])
                    elif self.count is None:
                        raise ValueError("%s: elements before the vertices are not supported" % path)
                elif words[0] == "property" and element == "vertex":
                    if words[1] == "list":
                        raise ValueError("%s: list properties of vertices are not supported" % path)
                    fields.append((words[2], _TYPES[words[1]]))
                elif words[0] == "end_header":
                    break
            self.data_offset = stream.tell()
        if self.count is None or self.format is None:
            raise ValueError("%s: no vertex element" % path)
        if self.format not in ("ascii", "binary_little_endian", "binary_big_endian"):
            raise ValueError("%s: unknown PLY format %s" % (path, self.format))
        order = ">" if self.format == "binary_big_endian" else "<"
        self.dtype = np.dtype([(name, order + code) for name, code in fields])


def read_ply(path, mmap=False):
    """The vertex properties of a PLY file: {name: (n,) array}, in file order.

    mmap=True maps a binary file instead of reading it (slices read only their rows).
    """
    header = PlyHeader(path)
    if header.format == "ascii":
        with open(path, "rb") as stream:
            stream.seek(header.data_offset)
            rows = np.loadtxt(stream, max_rows=header.count, ndmin=2,
                              usecols=range(len(header.dtype.names)))
        return {name: rows[:, i].astype(header.dtype[name]) for i, name in enumerate(header.dtype.names)}
    if mmap:
        table = np.memmap(path, dtype=header.dtype, mode="r", offset=header.data_offset, shape=(header.count,))
    else:
        with open(path, "rb") as stream:
            stream.seek(header.data_offset)
            table = np.fromfile(stream, dtype=header.dtype, count=header.count)
    if table.shape[0] != header.count:
        raise ValueError("%s: %d vertices announced, %d read" % (path, header.count, table.shape[0]))
    return {name: table[name] for name in header.dtype.names}


def write_ply(path, properties):
    """Writes {name: (n,) array} as the vertex element of a binary little-endian PLY file.

    The columns keep their dtypes (int8 to float64); all must have the same length.
    """
    names = list(properties)
    columns = [np.asarray(properties[name]) for name in names]
    count = len(columns[0]) if columns else 0
    if any(column.ndim != 1 or len(column) != count for column in columns):
        raise ValueError("every property must be a 1-d array of the same length")
    dtype = np.dtype([(name, "<" + column.dtype.str[1:]) for name, column in zip(names, columns)])
    table = np.empty(count, dtype=dtype)
    for name, column in zip(names, columns):
        table[name] = column
    with open(path, "wb") as stream:
        stream.write(_header(dtype, count))
        table.tofile(stream)


def create_ply(path, dtype, count):
    """Creates a binary little-endian PLY file of `count` vertices of the structured `dtype`
    (little-endian fields), its data zero until written, e.g. through a memory map, by parts.
    Returns the offset of the vertex data."""
    head = _header(np.dtype(dtype), count)
    with open(path, "wb") as stream:
        stream.write(head)
        stream.truncate(len(head) + np.dtype(dtype).itemsize * count)
    return len(head)


def _header(dtype, count):
    lines = ["ply", "format binary_little_endian 1.0", "element vertex %d" % count]
    lines += ["property %s %s" % (_NAMES[dtype[name].str[1:]], name) for name in dtype.names]
    lines.append("end_header")
    return ("\n".join(lines) + "\n").encode("ascii")


def points_of(properties):
    """(n, 3) float64 positions of a read_ply dict."""
    return np.column_stack([properties["x"], properties["y"], properties["z"]]).astype(np.float64)


def normals_of(properties):
    """(n, 3) float64 normals of a read_ply dict, or None without nx ny nz."""
    if not all(name in properties for name in ("nx", "ny", "nz")):
        return None
    return np.column_stack([properties["nx"], properties["ny"], properties["nz"]]).astype(np.float64)
