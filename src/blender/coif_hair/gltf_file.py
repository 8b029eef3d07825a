"""Coif's glTF hair (.glb, or .gltf with its .bin), read with numpy (no bpy). Coif writes
(src/io/gltf.cpp): a mesh "hair", one LINES primitive whose indices are the pairs (p, p+1) of
every segment, strand after strand, POSITION in metres, _WIDTH (diameter, metres), optional
COLOR_0, extras {"coif": {"strand_count", "point_count", "units": "m", "width": "diameter"}}; and a
mesh "head" (TRIANGLES, POSITION, NORMAL, indices). glTF is +y up, so only the units change.
The strands are rebuilt from the index pairs; a file laid out otherwise is refused by name.
"""

import base64
import json
import os
import struct

import numpy as np

from .hair_file import HairData, HairFileError
from .sidecar import HeadData

_COMPONENTS = {5126: "<f4", 5125: "<u4", 5123: "<u2", 5121: "u1"}
_WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def _load(path):
    """(json document, list of buffer bytes) from a .glb or .gltf."""
    name = os.path.basename(path)
    with open(path, "rb") as f:
        data = f.read()
    if path.lower().endswith(".glb"):
        if len(data) < 20 or data[:4] != b"glTF":
            raise HairFileError(f'{name}: does not start with "glTF": not a binary glTF file')
        version, length = struct.unpack_from("<II", data, 4)
        if version != 2 or length > len(data):
            raise HairFileError(f"{name}: glTF version {version}, {length} bytes declared, {len(data)} "
                                "in the file: not a complete glTF 2.0 file")
        at, doc, bins = 12, None, []
        while at + 8 <= length:
            size, kind = struct.unpack_from("<II", data, at)
            chunk = data[at + 8:at + 8 + size]
            if len(chunk) != size:
                raise HairFileError(f"{name}: a chunk runs past the end of the file: it is truncated")
            if kind == 0x4E4F534A:
                doc = chunk
            elif kind == 0x004E4942:
                bins.append(chunk)
            at += 8 + size
        if doc is None:
            raise HairFileError(f"{name}: no JSON chunk: the file is damaged")
    else:
        doc, bins = data, None
    try:
        j = json.loads(doc.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise HairFileError(f"{name}: the glTF JSON does not parse ({e})") from None
    buffers = []
    for i, b in enumerate(j.get("buffers", [])):
        uri = b.get("uri")
        if uri is None:
            if not bins:
                raise HairFileError(f"{name}: buffers[{i}] has no uri and there is no BIN chunk")
            buffers.append(bins[0])
        elif uri.startswith("data:"):
            buffers.append(base64.b64decode(uri.split(",", 1)[-1]))
        else:
            # Only a file beside the .gltf, as Coif writes it (coif::io refuses the same).
            if os.path.basename(uri) != uri or uri in (".", ".."):
                raise HairFileError(f"{name}: buffers[{i}].uri {uri!r} points outside the file's folder")
            try:
                with open(os.path.join(os.path.dirname(path), uri), "rb") as f:
                    buffers.append(f.read())
            except OSError as e:
                raise HairFileError(f"{name}: buffers[{i}].uri {uri}: {e.strerror}") from None
    return j, buffers


def _accessor(j, buffers, index, name, what):
    try:
        a = j["accessors"][index]
        view = j["bufferViews"][a["bufferView"]]
        buf = buffers[view.get("buffer", 0)]
        dtype = _COMPONENTS[a["componentType"]]
        width = _WIDTHS[a["type"]]
        count = int(a["count"])
    except (KeyError, IndexError, TypeError):
        raise HairFileError(f"{name}: the {what} accessor is missing or incomplete") from None
    if view.get("byteStride", 0) not in (0, np.dtype(dtype).itemsize * width):
        raise HairFileError(f"{name}: the {what} accessor is interleaved; Coif's files are not")
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    nbytes = count * width * np.dtype(dtype).itemsize
    if start + nbytes > min(len(buf), view.get("byteOffset", 0) + view["byteLength"]):
        raise HairFileError(f"{name}: the {what} accessor runs past its buffer: the file is damaged")
    arr = np.frombuffer(buf, dtype, count * width, start)
    return arr.reshape(count, width) if width > 1 else arr


def _mesh(j, mesh_name):
    for m in j.get("meshes", []):
        if m.get("name") == mesh_name and m.get("primitives"):
            return m
    return None


def read_gltf(path):
    """(HairData in Coif's frame, HeadData without uv or None) from a Coif glTF file."""
    name = os.path.basename(path)
    try:
        j, buffers = _load(path)
    except OSError as e:
        raise HairFileError(f"{path}: cannot open the file ({e.strerror})") from None
    mesh = _mesh(j, "hair")
    if mesh is None or "coif" not in (mesh.get("extras") or {}):
        raise HairFileError(f"{name}: no mesh \"hair\" with Coif's extras: not hair Coif exported "
                            "(write it with `coif build PROJECT --out NAME.glb`)")
    prim = mesh["primitives"][0]
    if prim.get("mode") != 1 or "indices" not in prim or "POSITION" not in prim.get("attributes", {}):
        raise HairFileError(f"{name}: the hair primitive is not indexed LINES with POSITION")
    attrs = prim["attributes"]
    pos = _accessor(j, buffers, attrs["POSITION"], name, "hair POSITION")
    P = len(pos)
    width = (_accessor(j, buffers, attrs["_WIDTH"], name, "hair _WIDTH") if "_WIDTH" in attrs
             else np.full(P, 0.00007, np.float32))
    idx = _accessor(j, buffers, prim["indices"], name, "hair indices").astype(np.int64)
    if len(width) != P or len(idx) % 2 or len(idx) == 0:
        raise HairFileError(f"{name}: the hair's widths, points and index pairs do not agree")
    first, second = idx[0::2], idx[1::2]
    if (second != first + 1).any() or second.max() >= P:
        raise HairFileError(f"{name}: the hair's lines are not the segments (p, p+1) of strands as "
                            "Coif writes them")
    starts = np.flatnonzero(np.concatenate([[True], first[1:] != second[:-1]]))
    begin = first[starts]
    end = np.concatenate([second[starts[1:] - 1], [second[-1]]]) + 1
    if begin[0] != 0 or end[-1] != P or (begin[1:] != end[:-1]).any():
        raise HairFileError(f"{name}: the hair's strands do not cover its points in order")
    offsets = np.concatenate([begin, [P]]).astype(np.int32)
    extras = mesh["extras"]["coif"]
    if extras.get("strand_count") not in (None, len(begin)) or extras.get("point_count") not in (None, P):
        raise HairFileError(f"{name}: extras.coif says {extras.get('strand_count')} strands and "
                            f"{extras.get('point_count')} points, the lines hold {len(begin)} and {P}")
    if not (np.isfinite(pos).all() and np.isfinite(width).all()):
        raise HairFileError(f"{name}: a point is not a finite number: the file is damaged")
    color = None
    if "COLOR_0" in attrs:
        c = _accessor(j, buffers, attrs["COLOR_0"], name, "hair COLOR_0")
        if c.dtype == np.float32 and len(c) == P:
            color = np.array(c[:, :3], dtype=np.float32)
    hair = HairData(offsets, (pos * np.float32(100.0)).astype(np.float32),
                    (width * np.float32(50.0)).astype(np.float32), color, "glTF", True)

    head = None
    hm = _mesh(j, "head")
    if hm is not None:
        hp = hm["primitives"][0]
        ha = hp.get("attributes", {})
        if hp.get("mode", 4) != 4 or "POSITION" not in ha or "indices" not in hp:
            raise HairFileError(f"{name}: the head primitive is not indexed TRIANGLES with POSITION")
        v = _accessor(j, buffers, ha["POSITION"], name, "head POSITION")
        n = (_accessor(j, buffers, ha["NORMAL"], name, "head NORMAL") if "NORMAL" in ha
             else np.zeros_like(v))
        t = _accessor(j, buffers, hp["indices"], name, "head indices").astype(np.int64)
        if len(t) % 3 or (t >= len(v)).any():
            raise HairFileError(f"{name}: the head's triangles use vertices it does not have")
        head = HeadData((v * np.float32(100.0)).astype(np.float32), np.array(n, np.float32), None,
                        t.reshape(-1, 3).astype(np.int32), np.zeros(len(t) // 3, bool))
    return hair, head
