#!/usr/bin/env python3
"""Writes the bundled example project (assets/examples/long_straight/long_straight.coif) with
strokes traced along the reference hairstyle that the example's photos show.

An artist traces strokes along the hair in each photo; here the strokes follow real strands of the
reference hairstyle (reference/reference.coif, built by `coif build`), picked by where their roots
sit on the scalp and projected into each view's photo with the alignment that
scripts/make-example.sh used. Standard library only.

Usage: make-example-strokes.py REFERENCE.glb OUT.coif
"""
import json
import math
import struct
import sys

SIZE = 640                    # photo pixels (make-example.sh)
SCALE = 48.0 / SIZE           # cm per pixel
TRANSLATION = (-24.0, 14.0)   # head-view cm of pixel (0, 0)
POINTS = 6                    # control points per stroke

# Head-view axes of each side (u to the image's right, v up), as sketch/view_frame.h defines them.
SIDES = {
    "front": lambda p: (p[0], p[1]),
    "left": lambda p: (-p[2], p[1]),
    "back": lambda p: (-p[0], p[1]),
}

# Per view, the surfaces to sketch: each a list of root azimuths in degrees (0 = the face, 90 =
# the subject's left, 180 = the back), neighbouring strokes of one guide surface.
PLAN = {
    "front": [[-60.0, -45.0], [70.0, 85.0]],
    "left": [[95.0, 110.0], [125.0, 140.0]],
    "back": [[140.0, 160.0], [200.0, 220.0]],
}


def read_glb_strands(path):
    data = open(path, "rb").read()
    magic, _, _ = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF", path + ": not a .glb file"
    json_len, _ = struct.unpack_from("<I4s", data, 12)
    gltf = json.loads(data[20:20 + json_len])
    bin_start = 20 + json_len + 8
    prim = gltf["meshes"][0]["primitives"][0]

    def accessor(index):
        acc = gltf["accessors"][index]
        view = gltf["bufferViews"][acc["bufferView"]]
        offset = bin_start + view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        comps = {"SCALAR": 1, "VEC3": 3}[acc["type"]]
        fmt = {5126: "f", 5125: "I"}[acc["componentType"]]
        flat = struct.unpack_from("<%d%s" % (acc["count"] * comps, fmt), data, offset)
        return [flat[i:i + comps] for i in range(0, len(flat), comps)]

    positions = [tuple(100.0 * c for c in p) for p in accessor(prim["attributes"]["POSITION"])]
    pairs = [i[0] for i in accessor(prim["indices"])]
    # Coif writes each strand's segments in order, so a strand ends where a segment does not
    # continue from the previous one.
    strands, current = [], []
    for k in range(0, len(pairs), 2):
        a, b = pairs[k], pairs[k + 1]
        if not current or current[-1] != a:
            if current:
                strands.append([positions[i] for i in current])
            current = [a]
        current.append(b)
    strands.append([positions[i] for i in current])
    return strands


def azimuth(p):
    return math.degrees(math.atan2(p[0], p[2]))


def pick(strands, target):
    """The longest strand among those rooted high on the scalp nearest the target azimuth."""
    def angle_gap(s):
        return abs((azimuth(s[0]) - target + 180.0) % 360.0 - 180.0)
    high = [s for s in strands if s[0][1] > 4.0]
    near = sorted(high, key=angle_gap)[:12]
    return max(near, key=lambda s: sum(math.dist(a, b) for a, b in zip(s, s[1:])))


def above_shoulders(strand, lowest=-17.0):
    """The strand from its root until it first drops below `lowest` cm (where hair meets the
    shoulders and turns aside): strokes trace the hair's fall, not where it piles up."""
    for i, p in enumerate(strand):
        if p[1] < lowest:
            return strand[:max(i, 2)]
    return strand


def resample(strand, count):
    lengths = [0.0]
    for a, b in zip(strand, strand[1:]):
        lengths.append(lengths[-1] + math.dist(a, b))
    out, j = [], 0
    for i in range(count):
        target = lengths[-1] * i / (count - 1)
        while j + 2 < len(lengths) and lengths[j + 1] < target:
            j += 1
        t = (target - lengths[j]) / max(lengths[j + 1] - lengths[j], 1e-12)
        out.append(tuple(a + t * (b - a) for a, b in zip(strand[j], strand[j + 1])))
    return out


def to_pixel(uv):
    return [round((uv[0] - TRANSLATION[0]) / SCALE, 1), round((TRANSLATION[1] - uv[1]) / SCALE, 1)]


def main():
    strands = read_glb_strands(sys.argv[1])
    views, surfaces = [], []
    for side, groups in PLAN.items():
        strokes = []
        for group in groups:
            refs = []
            for az in group:
                points = resample(above_shoulders(pick(strands, az)), POINTS)
                strokes.append({"points": [to_pixel(SIDES[side](p)) for p in points],
                                "kind": "hermite", "snap": True})
                refs.append({"view": len(views), "stroke": len(strokes) - 1})
            surfaces.append({"strokes": refs, "samples": 24})
        views.append({
            "photo": side + ".png", "side": side,
            "alignment": {"scale": SCALE, "rotation": 0.0, "translation": list(TRANSLATION)},
            "strokes": strokes,
        })
    project = {
        "format": "coif-project",
        "version": "1.0",
        "name": "long straight",
        "head": {"kind": "canonical"},
        "views": views,
        "surfaces": surfaces,
        # The sketched surfaces shape the sides and the back; the long_straight template holds
        # the rest of the volume, as an artist combines templates with strokes.
        "templates": [{"name": "long_straight",
                       "transform": {"translate": [0, 0, 0], "rotate": [0, 0, 0],
                                     "scale": [1, 1, 1]},
                       "params": {}}],
        # The paper's volume pruning: the cells in front of the face are deleted, so the field
        # flows around the face and strands stop at the brow (bangs) instead of falling across it.
        "volume": {"cell_size": 1.0, "bounds": {"mode": "auto", "margin": 3.0},
                   "edits": [{"op": "select_box", "mode": "add",
                              "min": [-6.0, -17.0, 3.5], "max": [6.0, 4.0, 30.0]},
                             {"op": "delete_selected"}]},
        "parameters": {
            "growth": {"strand_count": 30000, "sampling": "jittered", "length": 38.0,
                       "points_per_strand": 48, "root_radius": 0.006, "tip_radius": 0.002},
        },
        "seeds": {"project": 20240611},
        "styling": [
            # Bangs point-cut at the brow: each strand ends up to 1.5 cm above the plane
            # (cut.h, feather), a soft edge rather than a blunt line.
            {"tool": "cut", "params": {"mode": "plane", "plane_point": [0, 2.5, 0],
                                       "plane_normal": [0, 1, 0], "feather": 1.5}, "seed": 17,
             "selection": {"kind": "box", "min": [-7.5, 0, 2], "max": [7.5, 14, 14]}},
            {"tool": "wisps", "params": {"k": 300, "strength": 0.35}, "seed": 11},
            {"tool": "perturb", "params": {"force": "noise", "amplitude": 0.02}, "seed": 5},
            # The weight of the hair pulls the curl straight except in the last
            # stiffness * roller_radius = 8 cm: loose curls at the tips of the long hair (the
            # strands that reach below the shoulders; a box selects strands with a point in it).
            {"tool": "curl", "params": {"model": "gravity", "roller_radius": 0.5,
                                        "stiffness": 16.0}, "seed": 13,
             "selection": {"kind": "box", "min": [-40, -60, -40], "max": [40, -20, 40]}},
        ],
    }
    with open(sys.argv[2], "w") as f:
        json.dump(project, f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    main()
