#!/usr/bin/env python3
"""Writes the bad-input corpus (tests/hardening/corpus/<reader>/...): small hand-made files,
each broken in one way a corrupted download or a hostile file would be. Files named fuzz_* are
inputs the fuzzers found, kept as found (this script does not write them). The message each must
give is in corpus.tsv, asserted by bad_input_corpus_test.cpp. Deterministic: rerun after editing
and commit the files (they are the fuzzers' seeds too).

    python3 tests/hardening/make_corpus.py
"""
import json
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def put(reader, name, data):
    d = os.path.join(ROOT, reader)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def project(**extra):
    doc = {"format": "coif-project", "version": "1.0"}
    doc.update(extra)
    return json.dumps(doc, indent=1)


# --- PNG helpers ---------------------------------------------------------------------------
def chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))


def png(width, height, color_type=2, bit_depth=8, idat=None, crc_ok=True):
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[color_type]
    if idat is None:
        raw = b"".join(b"\0" + b"\x80" * (width * channels) for _ in range(height))
        idat = zlib.compress(raw)
    head = chunk(b"IHDR", ihdr)
    if not crc_ok:
        head = head[:-4] + b"\0\0\0\0"
    return b"\x89PNG\r\n\x1a\n" + head + chunk(b"IDAT", idat) + chunk(b"IEND", b"")


GOOD_PNG = png(8, 8)


# --- project files -------------------------------------------------------------------------
def projects():
    put("project", "empty.coif", "")
    put("project", "whitespace.coif", "  \n\t\n")
    put("project", "truncated.coif", project(name="cut")[:-9])
    put("project", "not_json.coif", "format = coif-project\n")
    put("project", "top_level_array.coif", "[1, 2, 3]\n")
    put("project", "no_format.coif", json.dumps({"version": "1.0"}))
    put("project", "wrong_format.coif", json.dumps({"format": "coif-template", "version": "1.0"}))
    put("project", "no_version.coif", json.dumps({"format": "coif-project"}))
    put("project", "version_number.coif", json.dumps({"format": "coif-project", "version": 1.0}))
    put("project", "version_2.coif", json.dumps({"format": "coif-project", "version": "2.0"}))
    # The crash of issue #16: nesting that overflowed the stack, as arrays and as objects.
    put("project", "deep_arrays.coif",
        '{"format": "coif-project", "version": "1.0", "x": ' + "[" * 200000 + "]" * 200000 + "}")
    put("project", "deep_objects.coif",
        '{"format": "coif-project", "version": "1.0", "x": ' + '{"a":' * 5000 + "1" + "}" * 5000 + "}")
    # Brackets inside strings do not count toward the nesting depth; an unterminated string does not hide them.
    put("project", "deep_after_string.coif",
        '{"format": "coif-project", "version": "1.0", "s": "[[[\\"]]]", "x": ' + "[" * 300 + "]" * 300 + "}")
    put("project", "huge_number.coif", '{"format": "coif-project", "version": "1.0", "seed": 1e400}')
    put("project", "nan_literal.coif", '{"format": "coif-project", "version": "1.0", "seed": NaN}')
    put("project", "views_object.coif", project(views={"photo": "front.png"}))
    put("project", "stroke_point_string.coif",
        project(views=[{"photo": "front.png", "side": "front",
                        "strokes": [{"points": [[1, 2], "12"]}]}]))
    put("project", "missing_photo.coif", project(views=[{"photo": "no_such_photo.png", "side": "front"}]))
    put("project", "bad_side.coif", project(views=[{"photo": "front.png", "side": "fornt"}]))
    put("project", "strand_count_huge.coif", project(parameters={"growth": {"strand_count": 10**12}}))
    put("project", "cell_size_zero.coif", project(volume={"cell_size": 0}))
    put("project", "head_mesh_missing.coif", project(head={"kind": "mesh", "mesh": "no_head.obj"}))
    put("project", "utf16.coif", "\ufeff".encode("utf-16-le") + project().encode("utf-16-le"))
    put("project", "binary_garbage.coif", bytes(range(256)) * 4)
    put("project", "front.png", GOOD_PNG)


# --- strand files --------------------------------------------------------------------------
def hair_header(strands, points, flags, segments=1, info=b""):
    h = b"HAIR" + struct.pack("<IIII", strands, points, flags, segments)
    h += struct.pack("<fff fff".replace(" ", ""), 1.0, 0.0, 1.0, 1.0, 1.0, 1.0)
    return h + info.ljust(88, b"\0")


def hair_files():
    put("hair", "empty.hair", b"")
    put("hair", "bad_magic.hair", b"RIAH" + hair_header(1, 2, 2)[4:] + struct.pack("<6f", 0, 0, 0, 0, 1, 0))
    put("hair", "short_header.hair", hair_header(1, 2, 2)[:60])
    put("hair", "strands_2_31.hair", hair_header(2**31, 2**31, 2) + struct.pack("<6f", 0, 0, 0, 0, 1, 0))
    put("hair", "points_truncated.hair", hair_header(1, 100, 2) + struct.pack("<6f", 0, 0, 0, 0, 1, 0))
    put("hair", "no_points_flag.hair", hair_header(1, 2, 0))
    segs = struct.pack("<H", 5)  # says 6 points, the header says 2
    put("hair", "segments_mismatch.hair", hair_header(1, 2, 3) + segs + struct.pack("<6f", 0, 0, 0, 0, 1, 0))
    put("hair", "nan_point.hair", hair_header(1, 2, 2) + struct.pack("<6f", 0, float("nan"), 0, 0, 1, 0))
    put("hair", "reserved_flags.hair", hair_header(1, 2, 2 | 1 << 9) + struct.pack("<6f", 0, 0, 0, 0, 1, 0))


def data_files():
    put("data", "empty.data", b"")
    put("data", "negative_count.data", struct.pack("<i", -5))
    put("data", "count_2_31.data", struct.pack("<i", 2**31 - 1) + struct.pack("<i", 2) + struct.pack("<6f", 0, 0, 0, 0, 1, 0))
    put("data", "points_truncated.data", struct.pack("<ii", 1, 1000) + struct.pack("<6f", 0, 0, 0, 0, 1, 0))
    put("data", "negative_points.data", struct.pack("<ii", 1, -3))
    put("data", "inf_point.data", struct.pack("<ii", 1, 2) + struct.pack("<6f", 0, float("inf"), 0, 0, 1, 0))
    put("data", "trailing_bytes.data", struct.pack("<ii", 1, 2) + struct.pack("<6f", 0, 0, 0, 0, 1, 0) + b"junk")


def gltf_doc(**over):
    doc = {"asset": {"version": "2.0"},
           "buffers": [{"byteLength": 24, "uri": "data:application/octet-stream;base64,"
                        "AAAAAAAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
           "bufferViews": [{"buffer": 0, "byteLength": 24}],
           "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3",
                          "min": [0, 0, 0], "max": [0, 1, 0]}],
           "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 1}]}],
           "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    for k, v in over.items():
        doc[k] = v
    return json.dumps(doc)


def glb(json_bytes, bin_bytes=b"", total=None, version=2):
    jpad = json_bytes + b" " * (-len(json_bytes) % 4)
    out = struct.pack("<II", len(jpad), 0x4E4F534A) + jpad
    if bin_bytes:
        bpad = bin_bytes + b"\0" * (-len(bin_bytes) % 4)
        out += struct.pack("<II", len(bpad), 0x004E4942) + bpad
    length = 12 + len(out) if total is None else total
    return struct.pack("<III", 0x46546C67, version, length) + out


def gltf_files():
    put("gltf", "empty.gltf", b"")
    put("gltf", "not_json.gltf", "glTF but not JSON {")
    put("gltf", "no_meshes.gltf", gltf_doc(meshes=[]))
    put("gltf", "triangles.gltf", gltf_doc(meshes=[{"primitives": [{"attributes": {"POSITION": 0}, "mode": 4}]}]))
    put("gltf", "accessor_past_buffer.gltf",
        gltf_doc(accessors=[{"bufferView": 0, "componentType": 5126, "count": 1000, "type": "VEC3"}]))
    put("gltf", "external_uri.gltf",
        gltf_doc(buffers=[{"byteLength": 24, "uri": "../../../../etc/shadow"}]))
    put("gltf", "deep_extras.gltf", gltf_doc(extras=json.loads("[" * 100 + "]" * 100)).replace(
        "[" * 100 + "]" * 100, "[" * 100000 + "]" * 100000))
    put("gltf", "bad_magic.glb", b"GLTF" + glb(gltf_doc().encode())[4:])
    put("gltf", "length_lies.glb", glb(gltf_doc().encode(), total=10**9))
    put("gltf", "version_1.glb", glb(gltf_doc().encode(), version=1))
    put("gltf", "truncated.glb", glb(gltf_doc().encode())[:40])


# --- photos and fields ---------------------------------------------------------------------
def photos():
    put("photo", "big_60000.png", png(60000, 60000, idat=zlib.compress(b"\0" * 64)))
    put("photo", "text.png", "this is a text file with a .png name\n")
    put("photo", "empty.png", b"")
    put("photo", "zero_size.png", png(0, 0, idat=zlib.compress(b"")))
    put("photo", "truncated.png", GOOD_PNG[:50])
    put("photo", "bad_idat.png", png(8, 8, idat=b"\x78\x9c" + b"\xff" * 30))
    put("photo", "gif.png", b"GIF89a" + b"\0" * 20)
    put("photo", "bmp.jpg", b"BM" + b"\0" * 40)
    put("photo", "jpeg_truncated.jpg", b"\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01\x00\x00")
    put("photo", "tiff_header_only.tif", b"II*\x00\x08\x00\x00\x00\x00\x00")
    put("photo", "exr_header_only.exr", b"\x76\x2f\x31\x01\x02\x00\x00\x00")
    # Found by fuzz_photo: OpenEXR allocated a string attribute's declared size (1.9 GB).
    put("photo", "exr_huge_attribute.exr", EXR_HUGE_ATTRIBUTE)
    # Found by fuzz_photo: libpng allocated a text chunk's declared length (1.7 GB).
    put("photo", "png_huge_text_chunk.png", GOOD_PNG[:33] + struct.pack(">I", 0x69696969) + b"tEXt"
        + b"Comment\0hello" + GOOD_PNG[33:])
    # Found by fuzz_field: OpenEXR's C++ reader sized its line buffers by a huge data window.
    put("photo", "exr_huge_window.exr", exr_header(data_window=(0, 0, 99999, 99999)))


def exr_attribute(name, type_name, value):
    return name.encode() + b"\0" + type_name.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr_header(data_window=(0, 0, 3, 3)):
    """A single-part scanline OpenEXR header (one half channel "Y"), no pixel data."""
    box = struct.pack("<4i", *data_window)
    return (b"\x76\x2f\x31\x01\x02\x00\x00\x00"
            + exr_attribute("channels", "chlist", b"Y\0" + struct.pack("<iB3xii", 1, 0, 1, 1) + b"\0")
            + exr_attribute("compression", "compression", b"\x00")
            + exr_attribute("dataWindow", "box2i", box)
            + exr_attribute("displayWindow", "box2i", box)
            + exr_attribute("lineOrder", "lineOrder", b"\x00")
            + exr_attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0))
            + exr_attribute("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0))
            + exr_attribute("screenWindowWidth", "float", struct.pack("<f", 1.0))
            + b"\0")


# An OpenEXR header whose first attribute, a string, declares 0x70000000 bytes in a 40-byte file.
EXR_HUGE_ATTRIBUTE = (b"\x76\x2f\x31\x01\x02\x00\x00\x00" + b"comments\0string\0"
                      + struct.pack("<i", 0x70000000) + b"hello\0\0")


def fields():
    put("field", "png_field.png", GOOD_PNG)
    put("field", "text.exr", "not an EXR\n")
    put("field", "truncated.tif", b"II*\x00\x08\x00\x00\x00\x00\x00")
    # Found by fuzz_field: the same OpenEXR string attribute as photo/exr_huge_attribute.exr.
    put("field", "exr_huge_attribute.exr", EXR_HUGE_ATTRIBUTE)
    # corpus/field/fuzz_exr_unknown_attribute.exr is fuzz_field's input as found (not written
    # here): OpenEXR's C++ reader allocated 1.8 GB for an attribute of an unknown type where a
    # walk of the declared sizes finds nothing wrong; OpenEXR's core library refuses it.


# --- templates -----------------------------------------------------------------------------
def template(**over):
    doc = {"format": "coif-template", "version": "1.0", "name": "t", "description": "",
           "generator": "plane",
           "params": {"center": [0, 0, 0], "radius": [5, 10], "angle": [0, 90], "rows": 4, "columns": 4}}
    doc.update(over)
    return json.dumps(doc)


def templates():
    put("template", "empty.json", "")
    put("template", "wrong_format.json", template(format="coif-project"))
    put("template", "unknown_generator.json", template(generator="spiral"))
    put("template", "rows_string.json", template(params={"center": [0, 0, 0], "radius": [5, 10],
                                                         "angle": [0, 90], "rows": "4", "columns": 4}))
    put("template", "deep.json", '{"format": "coif-template", "version": "1.0", "name": "t", "x": '
        + "[" * 100000 + "]" * 100000 + "}")
    put("template", "mesh_index_out_of_range.json", template(
        generator="mesh", params={"vertices": [0, 0, 0, 1, 0, 0, 0, 1, 0], "triangles": [0, 1, 7],
                                  "flow": [0, -1, 0, 0, -1, 0, 0, -1, 0]}))
    # Found by fuzz_template: a number beyond a double threw out_of_range past parse_template.
    put("template", "number_overflow.json", '{"format": "coif-template", "version": 1e999}')


# --- head meshes ---------------------------------------------------------------------------
def heads():
    put("head", "empty.obj", "")
    put("head", "open_triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    put("head", "face_index_out_of_range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    put("head", "nan_vertex.obj", "v 0 nan 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n")
    put("head", "text.ply", "ply\nformat ascii 1.0\nelement vertex 100000000000\nend_header\n")
    put("head", "unknown.fbx", "Kaydara FBX Binary\0")
    put("head", "stl_count_lies.stl", b"\0" * 80 + struct.pack("<I", 10**9) + b"\0" * 50)
    # Found by fuzz_head: OpenMesh's PLY reader segfaulted on a property before any element.
    put("head", "ply_property_first.ply",
        "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nend_header\n0\n")
    # Found by fuzz_head: OpenMesh's OFF reader reserved 11 GB for a header without counts.
    put("head", "off_no_counts.off", "OFF v 8 00\n")
    put("head", "off_count_lies.off", "OFF\n100000000 1 0\n0 0 0\n")
    # Found by fuzz_head: OpenMesh's PLY reader looped forever on a format line that runs on.
    put("head", "ply_format_runs_on.ply", "ply\nformat ascii element vertex 1\nend_header\n0\n")
    put("head", "ply_unknown_keyword.ply",
        "ply\nformat ascii 1.0\nelemnt vertex 3\nproperty float x\nend_header\n0\n1\n2\n")


# --- `coif check` on projects whose files are bad: what `coif build` would refuse ----------
def checks():
    view = lambda photo: [{"photo": photo, "side": "front"}]
    put("check", "photo_60000.coif", project(views=view("../photo/big_60000.png")))
    put("check", "photo_text.coif", project(views=view("../photo/text.png")))
    put("check", "photo_dev_zero.coif", project(views=view("/dev/zero")))
    put("check", "photo_missing.coif", project(views=view("no_such_photo.png")))
    put("check", "photo_gif.coif", project(views=view("../photo/gif.png")))
    put("check", "length_map_text.coif",
        project(parameters={"growth": {"length_map": "../photo/text.png"}}))


if __name__ == "__main__":
    checks()
    projects()
    hair_files()
    data_files()
    gltf_files()
    photos()
    fields()
    templates()
    heads()
