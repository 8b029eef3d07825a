"""Cem Yuksel's .hair format, read and written with numpy (no bpy, so plain Python tests it too).

The layout is the one Coif writes and reads (include/coif/io/cy_hair.h): a 128-byte little-endian
header ("HAIR", uint32 strands, uint32 points, uint32 flags, uint32 default segments, float default
thickness, float default transparency, float[3] default colour, char[88] file info), then, each
only when its flag bit is set: uint16 segments[S] (points - 1), float points[P][3], float
thickness[P], float transparency[P], float colour[P][3]. Thickness is the fibre's diameter.

Coif's files say their frame in the info field ("Coif 0.1.0: 1 unit = 1 cm, +y up"); other .hair
files (Cem Yuksel's published models) do not, and the caller's frame is used for them.
"""

import os
import re

import numpy as np

SEGMENTS_BIT = 1 << 0
POINTS_BIT = 1 << 1
THICKNESS_BIT = 1 << 2
TRANSPARENCY_BIT = 1 << 3
COLOR_BIT = 1 << 4
HEADER_BYTES = 128
MAX_POINTS_PER_STRAND = 65536  # segments are uint16

_FRAME_RE = re.compile(r"^Coif\b.*?1 unit = ([0-9.eE+-]+) cm, \+([yz]) up")


class HairFileError(Exception):
    """A file that is not .hair hair or is damaged; the message names the file and the fix."""


class HairData:
    """Strands in Coif's frame (cm, +y up), stored like Blender's curves.

    offsets   #S+1 int32, strand i owns points [offsets[i], offsets[i+1])
    positions #P x 3 float32, cm
    radius    #P float32, half the fibre's width, cm
    color     #P x 3 float32 linear RGB, or None
    """

    def __init__(self, offsets, positions, radius, color=None, info="", is_coif=True):
        self.offsets = offsets
        self.positions = positions
        self.radius = radius
        self.color = color
        self.info = info
        self.is_coif = is_coif
        self.warnings = []

    @property
    def strand_count(self):
        return len(self.offsets) - 1

    @property
    def point_count(self):
        return len(self.positions)

    def sizes(self):
        return np.diff(self.offsets)


def _flag_names(flags):
    names = ["segments", "points", "thickness", "transparency", "colour"]
    found = [n for i, n in enumerate(names) if flags & (1 << i)]
    return ", ".join(found) if found else "none"


def frame_of_info(info):
    """(cm per unit, up axis 'Y' or 'Z') from a Coif info field, or None for other files."""
    m = _FRAME_RE.match(info)
    if not m:
        return None
    try:
        cm = float(m.group(1))
    except ValueError:
        return None
    if not (cm > 0 and np.isfinite(cm)):
        return None
    return cm, m.group(2).upper()


def to_coif(points, cm_per_unit, up):
    """File coordinates -> Coif's (cm, +y up); Z-up files map as coif (x, y, z) = file (x, z, -y)."""
    p = np.asarray(points, dtype=np.float32)
    if up == "Z":
        p = np.stack([p[:, 0], p[:, 2], -p[:, 1]], axis=1)
    return (p * np.float32(cm_per_unit)).astype(np.float32)


def decode_hair(data, name, cm_per_unit=1.0, up="Y"):
    """Parses .hair bytes; `name` names the file in messages. `cm_per_unit` and `up` give the frame
    of files that do not say theirs (anything not written by Coif)."""
    b = memoryview(data)
    if len(b) < HEADER_BYTES:
        raise HairFileError(
            f"{name}: the file is {len(b)} bytes, shorter than the 128-byte .hair header: "
            "the file is truncated or is not a .hair file")
    if bytes(b[:4]) != b"HAIR":
        raise HairFileError(f'{name}: does not start with "HAIR": not a Cem Yuksel .hair file '
                            "(Coif writes one with `coif build PROJECT --out NAME.hair`)")
    S, P, flags, default_segments = (int(v) for v in np.frombuffer(b, "<u4", 4, 4))
    default_thickness = float(np.frombuffer(b, "<f4", 1, 20)[0])
    raw_info = bytes(b[40:128]).split(b"\0")[0]
    info = raw_info.decode("utf-8", "replace")
    if not flags & POINTS_BIT:
        raise HairFileError(f"{name}: the header's flags (0x{flags:x}: {_flag_names(flags)}) say the "
                            "file has no points array, so it holds no hair geometry")
    warnings = []
    if flags >> 5:
        warnings.append(f"{name}: reserved header flag bits 0x{flags & ~31:x} are set; ignoring them")

    need = HEADER_BYTES + (2 * S if flags & SEGMENTS_BIT else 0) + 12 * P
    need += 4 * P if flags & THICKNESS_BIT else 0
    need += 4 * P if flags & TRANSPARENCY_BIT else 0
    need += 12 * P if flags & COLOR_BIT else 0
    if len(b) < need:
        raise HairFileError(
            f"{name}: declares {S} strands and {P} points (arrays: {_flag_names(flags)}), which need "
            f"{need} bytes, but the file ends at byte {len(b)}: the file is truncated")
    if len(b) > need:
        warnings.append(f"{name}: {len(b) - need} bytes after the last array are ignored")

    at = HEADER_BYTES
    if flags & SEGMENTS_BIT:
        counts = np.frombuffer(b, "<u2", S, at).astype(np.int64) + 1
        at += 2 * S
        if int(counts.sum()) != P:
            raise HairFileError(f"{name}: the segments array adds up to {int(counts.sum())} points but "
                                f"the header declares {P}: the file is damaged")
    else:
        if S * (default_segments + 1) != P:
            raise HairFileError(
                f"{name}: without a segments array every strand has the default {default_segments} "
                f"segments, so {S} strands need {S * (default_segments + 1)} points, but the header "
                f"declares {P}: the file is damaged")
        counts = np.full(S, default_segments + 1, dtype=np.int64)

    points = np.frombuffer(b, "<f4", 3 * P, at).reshape(P, 3)
    at += 12 * P
    if flags & THICKNESS_BIT:
        thickness = np.frombuffer(b, "<f4", P, at)
        at += 4 * P
    else:
        thickness = np.full(P, default_thickness, dtype=np.float32)
    if flags & TRANSPARENCY_BIT:
        at += 4 * P
    color = np.frombuffer(b, "<f4", 3 * P, at).reshape(P, 3) if flags & COLOR_BIT else None

    if not np.isfinite(points).all():
        bad = int(np.flatnonzero(~np.isfinite(points).all(axis=1))[0])
        raise HairFileError(f"{name}: point {bad} is not a finite number: the file is damaged")
    if not (np.isfinite(thickness).all() and (thickness >= 0).all()):
        bad = int(np.flatnonzero(~(np.isfinite(thickness) & (thickness >= 0)))[0])
        raise HairFileError(f"{name}: point {bad} has a negative or NaN thickness: the file is damaged")

    frame = frame_of_info(info)
    is_coif = frame is not None
    if is_coif:
        cm_per_unit, up = frame

    # Coif strands have 2 or more points; a single point is no curve for the hair tools either.
    keep = counts >= 2
    if not keep.all():
        warnings.append(f"{name}: dropped {int((~keep).sum())} strands of a single point")
        point_keep = np.repeat(keep, counts)
        points, thickness = points[point_keep], thickness[point_keep]
        color = color[point_keep] if color is not None else None
        counts = counts[keep]
    offsets = np.zeros(len(counts) + 1, dtype=np.int32)
    np.cumsum(counts, out=offsets[1:])

    hair = HairData(offsets, to_coif(points, cm_per_unit, up),
                    (0.5 * thickness * cm_per_unit).astype(np.float32),
                    None if color is None else np.array(color, dtype=np.float32), info, is_coif)
    hair.warnings = warnings
    return hair


def read_hair(path, cm_per_unit=1.0, up="Y", max_bytes=1 << 30):
    name = os.path.basename(path)
    try:
        size = os.path.getsize(path)
    except OSError as e:
        raise HairFileError(f"{path}: cannot open the file ({e.strerror})") from None
    if size > max_bytes:
        raise HairFileError(f"{name}: the file is {size} bytes, more than the {max_bytes}-byte limit")
    with open(path, "rb") as f:
        data = f.read()
    return decode_hair(data, name, cm_per_unit, up)


def encode_hair(offsets, positions_cm, radius_cm, color=None, info="Coif Blender add-on"):
    """.hair bytes in Coif's frame (1 unit = 1 cm, +y up), like Coif's own writer: the segments
    array only when strands differ in length, thickness always, colour when given."""
    offsets = np.asarray(offsets, dtype=np.int64)
    positions_cm = np.asarray(positions_cm, dtype="<f4").reshape(-1, 3)
    radius_cm = np.asarray(radius_cm, dtype="<f4").ravel()
    S, P = len(offsets) - 1, len(positions_cm)
    counts = np.diff(offsets)
    if S < 1 or offsets[0] != 0 or offsets[-1] != P or (counts < 0).any():
        raise HairFileError(f"the strand offsets ({S} strands) do not cover the {P} points")
    if (counts < 2).any():
        i = int(np.flatnonzero(counts < 2)[0])
        raise HairFileError(f"strand {i} has {int(counts[i])} point(s); Coif strands need 2 or more: "
                            "delete it or give it more points")
    if (counts > MAX_POINTS_PER_STRAND).any():
        i = int(np.flatnonzero(counts > MAX_POINTS_PER_STRAND)[0])
        raise HairFileError(f"strand {i} has {int(counts[i])} points, but .hair stores point counts "
                            f"as 16-bit numbers (at most {MAX_POINTS_PER_STRAND} a strand): resample it")
    if len(radius_cm) != P:
        raise HairFileError(f"{len(radius_cm)} radii for {P} points")
    if not (np.isfinite(positions_cm).all() and np.isfinite(radius_cm).all()):
        raise HairFileError("a point's position or radius is not a finite number")
    uniform = bool((counts == counts[0]).all())
    flags = POINTS_BIT | THICKNESS_BIT | (0 if uniform else SEGMENTS_BIT)
    if color is not None:
        color = np.asarray(color, dtype="<f4").reshape(-1, 3)
        flags |= COLOR_BIT
    thickness = (2.0 * radius_cm).astype("<f4")

    header = bytearray(HEADER_BYTES)
    header[0:4] = b"HAIR"
    np.frombuffer(header, "<u4", 4, 4)[:] = [S, P, flags, int(counts[0]) - 1 if uniform else 0]
    head_f = np.frombuffer(header, "<f4", 5, 20)
    head_f[0] = thickness[0]
    head_f[1] = 0.0
    head_f[2:5] = color[0] if color is not None else 0.0
    text = f"{info}: 1 unit = 1 cm, +y up".encode("utf-8")[:87]
    header[40:40 + len(text)] = text
    parts = [bytes(header)]
    if not uniform:
        parts.append((counts - 1).astype("<u2").tobytes())
    parts.append(positions_cm.tobytes())
    parts.append(thickness.tobytes())
    if color is not None:
        parts.append(color.tobytes())
    return b"".join(parts)


def write_hair(path, offsets, positions_cm, radius_cm, color=None, info="Coif Blender add-on"):
    """Writes atomically: a temporary file in the same folder, then a rename, so a failed write
    never damages the previous file."""
    data = encode_hair(offsets, positions_cm, radius_cm, color, info)
    tmp = f"{path}.tmp{os.getpid()}"
    try:
        with open(tmp, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except OSError as e:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise HairFileError(f"{path}: cannot write the file ({e.strerror})") from None
    return len(data)
