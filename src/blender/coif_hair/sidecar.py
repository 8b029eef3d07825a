"""The sidecar `coif build --out NAME.hair` writes (include/coif/io/hair_sidecar.h): NAME.hair.json
with the hair colour and counts, and NAME.head.ply, the head with the scalp uv. No bpy here.
"""

import json
import os

import numpy as np

from .hair_file import HairFileError

SIDECAR_FORMAT = "coif-hair-sidecar"
SIDECAR_VERSION = 1

# The PLY header Coif writes, property by property: anything else is not Coif's head.
_VERTEX_PROPERTIES = ["float x", "float y", "float z", "float nx", "float ny", "float nz",
                      "float s", "float t"]
_FACE_PROPERTIES = ["list uchar uint vertex_indices", "uchar scalp"]
_VERTEX_DTYPE = np.dtype([("p", "<f4", 3), ("n", "<f4", 3), ("uv", "<f4", 2)])
_FACE_DTYPE = np.dtype([("count", "u1"), ("v", "<u4", 3), ("scalp", "u1")])


class HeadData:
    """The head in Coif's frame: positions #V x 3 cm, normals #V x 3, uv #V x 2 (scalp uv),
    triangles #T x 3 (counter-clockwise = front), scalp #T bool."""

    def __init__(self, positions, normals, uv, triangles, scalp):
        self.positions, self.normals, self.uv = positions, normals, uv
        self.triangles, self.scalp = triangles, scalp


class Sidecar:
    def __init__(self, path, hair_color, strand_count, point_count, project, head_path):
        self.path = path
        self.hair_color = hair_color
        self.strand_count = strand_count
        self.point_count = point_count
        self.project = project
        self.head_path = head_path


def sidecar_path(hair_path):
    return hair_path + ".json"


def _field(j, key, kind, name):
    if key not in j:
        raise HairFileError(f"{name}: the key \"{key}\" is missing: the sidecar is damaged; "
                            "rebuild with `coif build`")
    v = j[key]
    if kind == "int" and not (isinstance(v, int) and not isinstance(v, bool) and v >= 0):
        raise HairFileError(f"{name}: \"{key}\" must be a whole number >= 0, found {v!r}")
    if kind == "str" and not isinstance(v, str):
        raise HairFileError(f"{name}: \"{key}\" must be a string, found {v!r}")
    return v


def read_sidecar(hair_path):
    """The sidecar beside a .hair file, or None when there is none. Errors name the file and key."""
    path = sidecar_path(hair_path)
    if not os.path.exists(path):
        return None
    name = os.path.basename(path)
    try:
        with open(path, "r", encoding="utf-8") as f:
            j = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise HairFileError(f"{name}: not readable JSON ({e}): rebuild with `coif build` or delete "
                            "the sidecar to import the hair alone") from None
    if not isinstance(j, dict) or j.get("format") != SIDECAR_FORMAT:
        raise HairFileError(f"{name}: \"format\" is not \"{SIDECAR_FORMAT}\": not a Coif sidecar; "
                            "rename it or delete it to import the hair alone")
    version = _field(j, "version", "int", name)
    if version > SIDECAR_VERSION:
        raise HairFileError(f"{name}: sidecar version {version} is newer than this add-on reads "
                            f"({SIDECAR_VERSION}): update the Coif add-on")
    if j.get("units") != "cm" or j.get("up") != "+y":
        raise HairFileError(f"{name}: \"units\" and \"up\" must be \"cm\" and \"+y\" (Coif's frame), "
                            f"found {j.get('units')!r} and {j.get('up')!r}")
    color = j.get("hair_color")
    if not (isinstance(color, list) and len(color) == 3 and
            all(isinstance(c, (int, float)) and not isinstance(c, bool) and 0 <= c <= 1 for c in color)):
        raise HairFileError(f"{name}: \"hair_color\" must be [r, g, b] with each in [0, 1], "
                            f"found {color!r}")
    head_path = None
    if "head" in j:
        head = j["head"]
        if not isinstance(head, dict):
            raise HairFileError(f"{name}: \"head\" must be an object")
        file = _field(head, "file", "str", name + ": head")
        # Only a file beside the sidecar: a name never reaches outside its folder.
        if os.path.basename(file) != file or file in ("", ".", ".."):
            raise HairFileError(f"{name}: head.file {file!r} must be a file name in the sidecar's "
                                "folder, without a path")
        head_path = os.path.join(os.path.dirname(path), file)
    return Sidecar(path, tuple(float(c) for c in color), _field(j, "strand_count", "int", name),
                   _field(j, "point_count", "int", name), j.get("project", ""), head_path)


def read_head_ply(path):
    """Reads the head PLY Coif writes beside a .hair file; anything else is refused by name."""
    name = os.path.basename(path)
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise HairFileError(f"{path}: cannot open the head mesh ({e.strerror}); rebuild with "
                            "`coif build` or delete the sidecar to import the hair alone") from None
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply\n") or end < 0:
        raise HairFileError(f"{name}: not a PLY file (no \"ply\" line or no \"end_header\")")
    lines = [ln.strip() for ln in data[:end].decode("ascii", "replace").split("\n")]
    lines = [ln for ln in lines[1:] if ln and not ln.startswith("comment")]
    try:
        assert lines[0] == "format binary_little_endian 1.0"
        kw, el, vcount = lines[1].split()
        assert (kw, el) == ("element", "vertex")
        V = int(vcount)
        vprops = [ln.removeprefix("property ") for ln in lines[2:2 + len(_VERTEX_PROPERTIES)]]
        assert vprops == _VERTEX_PROPERTIES
        kw, el, fcount = lines[2 + len(_VERTEX_PROPERTIES)].split()
        assert (kw, el) == ("element", "face")
        T = int(fcount)
        fprops = [ln.removeprefix("property ") for ln in lines[3 + len(_VERTEX_PROPERTIES):]]
        assert fprops == _FACE_PROPERTIES
    except (AssertionError, ValueError, IndexError):
        raise HairFileError(f"{name}: the PLY header is not the head Coif writes (binary vertices "
                            "x y z nx ny nz s t, faces of 3 indices with a scalp flag): rebuild "
                            "with `coif build`") from None
    at = end + len(b"end_header\n")
    need = V * _VERTEX_DTYPE.itemsize + T * _FACE_DTYPE.itemsize
    if len(data) - at != need:
        raise HairFileError(f"{name}: the header declares {V} vertices and {T} faces ({need} bytes), "
                            f"but {len(data) - at} bytes follow it: the file is damaged")
    verts = np.frombuffer(data, _VERTEX_DTYPE, V, at)
    faces = np.frombuffer(data, _FACE_DTYPE, T, at + V * _VERTEX_DTYPE.itemsize)
    if V == 0 or T == 0 or (faces["count"] != 3).any() or (faces["v"] >= V).any():
        raise HairFileError(f"{name}: a face is not a triangle of existing vertices: the file is damaged")
    if not (np.isfinite(verts["p"]).all() and np.isfinite(verts["uv"]).all()):
        raise HairFileError(f"{name}: a vertex is not a finite number: the file is damaged")
    return HeadData(np.array(verts["p"]), np.array(verts["n"]), np.array(verts["uv"]),
                    np.array(faces["v"], dtype=np.int32), faces["scalp"] != 0)


def update_counts(hair_path, strand_count, point_count):
    """After a .hair is written over a Coif build, its sidecar (when there is one) gets the new
    counts, so the head and colour still come with it instead of a "different builds" refusal.
    Returns whether there was a sidecar to update."""
    path = sidecar_path(hair_path)
    if not os.path.exists(path):
        return False
    read_sidecar(hair_path)  # refuses a sidecar that is not Coif's before touching it
    with open(path, "r", encoding="utf-8") as f:
        j = json.load(f)
    j["strand_count"], j["point_count"] = int(strand_count), int(point_count)
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(j, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)
    return True
