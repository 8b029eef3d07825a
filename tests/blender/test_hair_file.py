"""The add-on's file layer without Blender (python3 + numpy): .hair encode/decode round trips and
refusals, the sidecar and head PLY checks, coif build's progress parsing.

Run: python3 tests/blender/test_hair_file.py   (ctest: blender.file_layer)
"""

import json
import os
import struct
import sys
import tempfile
import types
import unittest

try:
    import numpy as np
except ImportError:
    print("numpy not found for this python3: the add-on's file tests are skipped "
          "(scripts/install-deps.sh installs python3-numpy)")
    sys.exit(77)

ADDON = os.path.join(os.path.dirname(__file__), "..", "..", "src", "blender", "coif_hair")
# The package's __init__ needs bpy; a bare package object lets its bpy-free modules import.
pkg = types.ModuleType("coif_hair")
pkg.__path__ = [os.path.abspath(ADDON)]
sys.modules["coif_hair"] = pkg
from coif_hair import coif_build, gltf_file, hair_file, sidecar  # noqa: E402
from coif_hair.hair_file import HairFileError  # noqa: E402


def random_strands(rng, S, uniform):
    counts = np.full(S, 7) if uniform else rng.integers(2, 40, S)
    offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
    P = int(offsets[-1])
    pos = rng.normal(0, 10, (P, 3)).astype(np.float32)
    radius = rng.uniform(0.001, 0.01, P).astype(np.float32)
    return offsets, pos, radius


class HairFile(unittest.TestCase):
    def test_round_trip_keeps_every_value(self):
        rng = np.random.default_rng(7)
        for uniform in (True, False):
            offsets, pos, radius = random_strands(rng, 50, uniform)
            color = rng.uniform(0, 1, (len(pos), 3)).astype(np.float32)
            data = hair_file.encode_hair(offsets, pos, radius, color)
            h = hair_file.decode_hair(data, "x.hair")
            self.assertTrue(h.is_coif)
            np.testing.assert_array_equal(h.offsets, offsets)
            np.testing.assert_array_equal(h.positions, pos)
            np.testing.assert_allclose(h.radius, radius, rtol=1e-6)
            np.testing.assert_array_equal(h.color, color)
            # The segments array is written only when strands differ in length (as Coif does).
            flags = struct.unpack_from("<I", data, 12)[0]
            self.assertEqual(bool(flags & hair_file.SEGMENTS_BIT), not uniform)

    def test_info_field_gives_the_frame(self):
        self.assertEqual(hair_file.frame_of_info("Coif 0.1.0: 1 unit = 1 cm, +y up"), (1.0, "Y"))
        self.assertEqual(hair_file.frame_of_info("Coif 0.1.0: 1 unit = 100 cm, +z up"), (100.0, "Z"))
        self.assertIsNone(hair_file.frame_of_info("Cem Yuksel hair model"))
        self.assertIsNone(hair_file.frame_of_info("Coif: 1 unit = -2 cm, +y up"))

    def test_foreign_files_use_the_callers_frame(self):
        rng = np.random.default_rng(3)
        offsets, pos, radius = random_strands(rng, 4, True)
        data = bytearray(hair_file.encode_hair(offsets, pos, radius))
        data[40:128] = b"\0" * 88  # no info: not a Coif file
        h = hair_file.decode_hair(bytes(data), "y.hair", cm_per_unit=2.0, up="Z")
        self.assertFalse(h.is_coif)
        # Z-up files: coif (x, y, z) = file (x, z, -y), scaled to cm.
        np.testing.assert_allclose(h.positions[:, 0], 2 * pos[:, 0])
        np.testing.assert_allclose(h.positions[:, 1], 2 * pos[:, 2])
        np.testing.assert_allclose(h.positions[:, 2], -2 * pos[:, 1])
        np.testing.assert_allclose(h.radius, 2 * radius, rtol=1e-6)

    def test_damaged_files_are_refused_by_name(self):
        rng = np.random.default_rng(5)
        offsets, pos, radius = random_strands(rng, 10, False)
        good = hair_file.encode_hair(offsets, pos, radius)
        cases = {
            "truncated": good[:-5],
            "shorter than the 128-byte": good[:60],
            'does not start with "HAIR"': b"\x89PNG\r\n\x1a\n" + good[8:],
        }
        bad_sum = bytearray(good)
        struct.pack_into("<H", bad_sum, 128, 30000)
        cases["adds up to"] = bytes(bad_sum)
        nan = bytearray(good)
        seg_bytes = 2 * 10
        struct.pack_into("<f", nan, 128 + seg_bytes + 12 * 3, float("nan"))
        cases["point 3 is not a finite number"] = bytes(nan)
        no_points = bytearray(good)
        struct.pack_into("<I", no_points, 12, hair_file.THICKNESS_BIT)
        cases["no points array"] = bytes(no_points)
        for words, data in cases.items():
            with self.assertRaises(HairFileError, msg=words) as e:
                hair_file.decode_hair(data, "broken.hair")
            self.assertIn("broken.hair", str(e.exception))
            self.assertIn(words, str(e.exception))

    def test_single_point_strands_are_dropped_with_a_warning(self):
        data = bytearray(128)
        data[0:4] = b"HAIR"
        struct.pack_into("<4I", data, 4, 2, 4, hair_file.SEGMENTS_BIT | hair_file.POINTS_BIT, 0)
        struct.pack_into("<f", data, 20, 0.01)
        data += struct.pack("<2H", 0, 2) + np.arange(12, dtype="<f4").tobytes()
        h = hair_file.decode_hair(bytes(data), "one.hair")
        self.assertEqual(h.strand_count, 1)
        self.assertEqual(h.point_count, 3)
        np.testing.assert_array_equal(h.positions[0], [3, 4, 5])
        self.assertTrue(any("single point" in w for w in h.warnings))

    def test_export_refuses_what_hair_cannot_hold(self):
        pos = np.zeros((3, 3), np.float32)
        with self.assertRaisesRegex(HairFileError, "strand 1 has 1 point"):
            hair_file.encode_hair([0, 2, 3], pos, np.ones(3))
        with self.assertRaisesRegex(HairFileError, "16-bit"):
            hair_file.encode_hair([0, 70000], np.zeros((70000, 3)), np.ones(70000))
        with self.assertRaisesRegex(HairFileError, "finite"):
            hair_file.encode_hair([0, 3], np.full((3, 3), np.inf), np.ones(3))

    def test_write_is_atomic_and_reads_back(self):
        rng = np.random.default_rng(11)
        offsets, pos, radius = random_strands(rng, 20, False)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "out.hair")
            hair_file.write_hair(path, offsets, pos, radius)
            self.assertEqual(os.listdir(d), ["out.hair"])
            np.testing.assert_array_equal(hair_file.read_hair(path).positions, pos)


def write_ply(path, V=4, faces=None, extra=b"", header_props=None):
    faces = faces if faces is not None else [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]
    props = header_props or ["float x", "float y", "float z", "float nx", "float ny", "float nz",
                             "float s", "float t"]
    head = "ply\nformat binary_little_endian 1.0\ncomment test\nelement vertex %d\n" % V
    head += "".join("property %s\n" % p for p in props)
    head += "element face %d\nproperty list uchar uint vertex_indices\nproperty uchar scalp\n" % len(faces)
    head += "end_header\n"
    body = b"".join(struct.pack("<8f", v, 0, 0, 0, 1, 0, 0.1 * v, 0.5) for v in range(V))
    body += b"".join(struct.pack("<B3IB", 3, *f, i % 2) for i, f in enumerate(faces))
    with open(path, "wb") as f:
        f.write(head.encode() + body + extra)


class Sidecar(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.hair = os.path.join(self.dir.name, "h.hair")
        self.doc = {"format": "coif-hair-sidecar", "version": 1, "hair": "h.hair", "units": "cm",
                    "up": "+y", "strand_count": 3, "point_count": 30, "hair_color": [0.1, 0.2, 0.3],
                    "head": {"file": "h.head.ply", "vertex_count": 4, "triangle_count": 4}}

    def tearDown(self):
        self.dir.cleanup()

    def write(self, doc):
        with open(self.hair + ".json", "w") as f:
            json.dump(doc, f)

    def test_absent_sidecar_is_none(self):
        self.assertIsNone(sidecar.read_sidecar(self.hair))

    def test_reads_colour_counts_and_head(self):
        self.write(self.doc)
        write_ply(os.path.join(self.dir.name, "h.head.ply"))
        s = sidecar.read_sidecar(self.hair)
        self.assertEqual(s.hair_color, (0.1, 0.2, 0.3))
        self.assertEqual((s.strand_count, s.point_count), (3, 30))
        head = sidecar.read_head_ply(s.head_path)
        self.assertEqual(head.positions.shape, (4, 3))
        self.assertEqual(head.triangles.tolist()[3], [1, 2, 3])
        self.assertEqual(head.scalp.tolist(), [False, True, False, True])
        np.testing.assert_allclose(head.uv[:, 0], [0, 0.1, 0.2, 0.3], rtol=1e-6)

    def test_bad_sidecars_name_the_key(self):
        cases = [({"format": "other"}, '"format"'), ({"version": 2}, "newer"),
                 ({"hair_color": [2, 0, 0]}, "hair_color"), ({"units": "m"}, '"units"'),
                 ({"head": {"file": "../x.ply"}}, "head.file"), ({"strand_count": -1}, "strand_count")]
        for change, words in cases:
            doc = dict(self.doc, **change)
            self.write(doc)
            with self.assertRaises(HairFileError, msg=words) as e:
                sidecar.read_sidecar(self.hair)
            self.assertIn("h.hair.json", str(e.exception))
            self.assertIn(words, str(e.exception))

    def test_bad_head_ply_is_refused(self):
        ply = os.path.join(self.dir.name, "h.head.ply")
        write_ply(ply, extra=b"xx")
        with self.assertRaisesRegex(HairFileError, "bytes follow it"):
            sidecar.read_head_ply(ply)
        write_ply(ply, faces=[[0, 1, 9]])
        with self.assertRaisesRegex(HairFileError, "existing vertices"):
            sidecar.read_head_ply(ply)
        write_ply(ply, header_props=["float x", "float y", "float z"])
        with self.assertRaisesRegex(HairFileError, "not the head Coif writes"):
            sidecar.read_head_ply(ply)
        with self.assertRaisesRegex(HairFileError, "cannot open"):
            sidecar.read_head_ply(ply + ".missing")


def make_glb(path, counts, pairs=None, extras=None, magic=b"glTF"):
    """A glTF laid out as Coif writes it: LINES of (p, p+1) pairs strand after strand, POSITION and
    _WIDTH in metres, extras.coif."""
    P = int(sum(counts))
    pos = (np.arange(3 * P, dtype="<f4") * 0.001).reshape(P, 3)
    width = np.full(P, 0.0001, "<f4")
    if pairs is None:
        pairs, at = [], 0
        for n in counts:
            pairs += [(p, p + 1) for p in range(at, at + n - 1)]
            at += n
    idx = np.array(pairs, "<u4").ravel()
    blobs = [pos.tobytes(), width.tobytes(), idx.tobytes()]
    views, at = [], 0
    for b in blobs:
        views.append({"buffer": 0, "byteOffset": at, "byteLength": len(b)})
        at += len(b)
    doc = {"asset": {"version": "2.0"}, "buffers": [{"byteLength": at}], "bufferViews": views,
           "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": P},
                         {"bufferView": 1, "componentType": 5126, "type": "SCALAR", "count": P},
                         {"bufferView": 2, "componentType": 5125, "type": "SCALAR", "count": len(idx)}],
           "meshes": [{"name": "hair", "extras": {"coif": extras or {"strand_count": len(counts),
                                                                     "point_count": P}},
                       "primitives": [{"mode": 1, "indices": 2,
                                       "attributes": {"POSITION": 0, "_WIDTH": 1}}]}]}
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    binary = b"".join(blobs)
    out = magic + struct.pack("<II", 2, 12 + 8 + len(js) + 8 + len(binary))
    out += struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(binary), 0x004E4942) + binary
    with open(path, "wb") as f:
        f.write(out)
    return pos


class Gltf(unittest.TestCase):
    def test_strands_are_rebuilt_from_the_line_pairs(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "h.glb")
            pos = make_glb(path, [3, 5, 2])
            hair, head = gltf_file.read_gltf(path)
            self.assertEqual(hair.offsets.tolist(), [0, 3, 8, 10])
            np.testing.assert_allclose(hair.positions, pos * 100, rtol=1e-6)  # metres -> cm
            np.testing.assert_allclose(hair.radius, 0.005, rtol=1e-5)         # diameter m -> radius cm
            self.assertIsNone(head)

    def test_other_layouts_are_refused_by_name(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "h.glb")
            cases = [({"magic": b"PK\x03\x04"}, 'does not start with "glTF"'),
                     ({"pairs": [(0, 2), (2, 3)]}, "(p, p+1)"),
                     ({"extras": {"strand_count": 7}}, "extras.coif says 7 strands")]
            for kw, words in cases:
                make_glb(path, [2, 2], **kw)
                with self.assertRaises(HairFileError, msg=words) as e:
                    gltf_file.read_gltf(path)
                self.assertIn("h.glb", str(e.exception))
                self.assertIn(words, str(e.exception))
            make_glb(path, [2, 2])
            with open(path, "rb") as f:
                data = f.read()
            with open(path, "wb") as f:
                f.write(data[:-9])
            with self.assertRaisesRegex(HairFileError, "truncated|complete"):
                gltf_file.read_gltf(path)


class BuildProgress(unittest.TestCase):
    def test_stage_lines_become_a_fraction(self):
        script = ("import sys\n"
                  "for s in ['head','imaging','sketch','surfaces','volume','field','growth']:\n"
                  "    print('coif: %s done in 0.01 s' % s, file=sys.stderr, flush=True)\n"
                  "print('coif: error: hair.coif: styling[0].tool: unknown', file=sys.stderr)\n"
                  "sys.exit(1)\n")
        p = coif_build.BuildProcess([sys.executable, "-c", script])
        seen = []
        rc = p.wait(lambda f, s: seen.append((f, s)))
        self.assertEqual(rc, 1)
        self.assertEqual(p.stage, "growth")
        self.assertAlmostEqual(p.fraction, 7 / 9)
        fractions = [f for f, _ in seen]
        self.assertEqual(fractions, sorted(fractions))
        self.assertIn("styling[0].tool", p.error_message())
        self.assertIn("exit status 1", p.error_message())

    def test_binary_lookup_says_where_to_set_it(self):
        with self.assertRaisesRegex(coif_build.BuildError, "Preferences"):
            coif_build.find_coif("/no/such/coif")
        with self.assertRaisesRegex(coif_build.BuildError, "not in PATH"):
            coif_build.find_coif("coif-surely-not-installed")
        self.assertEqual(coif_build.find_coif(sys.executable), os.path.abspath(sys.executable))
        self.assertTrue(coif_build.default_output("/a/b/long.coif").endswith("/a/b/long.blender.hair"))


if __name__ == "__main__":
    unittest.main()
