#include "coif/head/mesh_io.h"

#include "coif/core/atomic_write.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <fmt/format.h>
#include <unistd.h>

#include "coif/head/mesh_check.h"

namespace coif::head {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// OpenMesh reports through its own global streams (omerr, omlog) straight to stderr; while a
// file is read or written they go to a string instead, so problems reach the user in one
// message. The streams are process-wide, hence the lock.
// OpenMesh's multiplex_streambuf::disconnect() forgets a target without deleting it (16 bytes
// lost per connect/disconnect pair; LeakSanitizer found it fuzzing read_mesh), so omerr is
// rewired once per process: std::cerr off, one stream of ours on, and that stream's buffer is
// pointed at this read's text or back at stderr.
class CaptureOpenMeshMessages {
 public:
  CaptureOpenMeshMessages() : lock_(mutex()) {
    sink().rdbuf(text_.rdbuf());
    log_enabled_ = omlog().is_enabled();
    omlog().disable();  // "[OBJWriter] : write file" and the like
  }
  ~CaptureOpenMeshMessages() {
    omerr().flush();
    sink().rdbuf(std::cerr.rdbuf());
    if (log_enabled_) omlog().enable();
  }
  std::string errors() {
    omerr().flush();
    std::string s = text_.str();
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    return s;
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  // Called with the lock held. Never destroyed: omerr() keeps a reference to it until exit.
  static std::ostream& sink() {
    static std::ostream* s = [] {
      auto* out = new std::ostream(std::cerr.rdbuf());
      omerr().disconnect(std::cerr);
      omerr().connect(*out);
      return out;
    }();
    return *s;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream text_;
  bool log_enabled_ = false;
};

// OpenMesh's OBJ reader silently drops a vertex line it cannot parse ("v nan 0 0"), which shifts
// every later index; so the vertex lines are checked here first, naming the line.
Status check_obj_vertices(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (line.size() < 2 || line[0] != 'v' || (line[1] != ' ' && line[1] != '\t')) continue;
    const char* s = line.c_str() + 2;
    for (int k = 0; k < 3; ++k) {
      char* end = nullptr;
      const double x = std::strtod(s, &end);
      if (end == s || !std::isfinite(x)) {
        return bad_input(fmt::format(
            "{}: line {}: the vertex '{}' has {} coordinates; fix or delete it in the modelling "
            "program and export again",
            path.string(), number, line, end == s ? "missing or unreadable" : "NaN or infinite"));
      }
      s = end;
    }
  }
  return {};
}

}  // namespace

bool is_supported_mesh_extension(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".off" || ext == ".stl";
}

// OpenMesh's PLY reader trusts the header: a count larger than the file reserves that memory
// (std::bad_alloc on 10^11 vertices, found by the bad-input corpus), and a "property" line
// before any "element" line writes through an empty list (a segfault, found by fuzz_head). So
// the header is checked first: "ply", a format line, then only comment, obj_info, element and
// property lines (each property after an element) up to end_header, every line with exactly the
// words the format defines (OpenMesh looped forever, printing, on "format ascii element vertex
// 1": found by fuzz_head); every element count within what the file can hold (each vertex or
// face takes at least 2 bytes, ASCII or binary).
namespace {
bool is_ply_type(const std::string& t) {
  static const char* const kTypes[] = {"char",  "uchar",  "short", "ushort",  "int",
                                       "uint",  "float",  "double", "int8",   "uint8",
                                       "int16", "uint16", "int32", "uint32", "float32",
                                       "float64"};
  for (const char* k : kTypes)
    if (t == k) return true;
  return false;
}

Status check_ply_header(const std::filesystem::path& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  int n = 0;
  bool format = false, element = false;
  auto bad = [&](std::string_view what) -> Status {
    return bad_input(fmt::format("{}: line {} of the PLY header: {}; the file is damaged or not "
                                 "a PLY file, export it again",
                                 path.string(), n, what));
  };
  while (n < 10000 && std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream in_line(line);
    std::vector<std::string> words;
    for (std::string w; in_line >> w;) words.push_back(w);
    const std::string keyword = words.empty() ? std::string() : words[0];
    if (n == 1) {
      if (keyword != "ply") return bad("the first line must be \"ply\"");
      continue;
    }
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (!format) return bad("end_header before the format line");
      if (words.size() != 1) return bad("end_header must stand alone on its line");
      return {};
    }
    if (keyword == "format") {
      const std::string encoding = words.size() > 1 ? words[1] : "";
      if (encoding != "ascii" && encoding != "binary_little_endian" &&
          encoding != "binary_big_endian")
        return bad("the format must be ascii, binary_little_endian or binary_big_endian");
      if (words.size() != 3 || words[2] != "1.0")
        return bad("the format line must read \"format " + encoding + " 1.0\"");
      format = true;
      continue;
    }
    if (!format) return bad("expected the format line (\"format ascii 1.0\") after \"ply\"");
    if (keyword == "element") {
      std::size_t used = 0;
      double count = -1;
      if (words.size() == 3) {
        try {
          count = std::stod(words[2], &used);
        } catch (const std::exception&) {
          used = 0;
        }
      }
      if (words.size() != 3 || used != words[2].size())
        return bad("an element line is \"element NAME COUNT\"");
      const std::string& name = words[1];
      if (count < 0 || count * 2 > static_cast<double>(size))
        return bad_input(fmt::format("{}: the PLY header declares {:.0f} {} elements, more than "
                                     "a file of {} bytes can hold: the file is truncated or "
                                     "damaged, export it again",
                                     path.string(), count, name, size));
      element = true;
      continue;
    }
    if (keyword == "property") {
      if (!element) return bad("a property before any element line");
      const bool scalar = words.size() == 3 && is_ply_type(words[1]);
      const bool list = words.size() == 5 && words[1] == "list" && is_ply_type(words[2]) &&
                        is_ply_type(words[3]);
      if (!scalar && !list)
        return bad("a property line is \"property TYPE NAME\" or \"property list TYPE TYPE NAME\"");
      continue;
    }
    return bad(fmt::format("unknown keyword \"{}\"", keyword.substr(0, 40)));
  }
  return bad("no end_header line");
}
}  // namespace

// OpenMesh's OFF reader reserves the vertex and face counts of the header as read, and reads a
// header without numbers ("OFF v 8") as an uninitialised count: 11 GB reserved for a 10-byte
// file (found by fuzz_head). The counts after the keyword (comments skipped) must be numbers
// within what the file can hold. Binary OFF ("OFF BINARY") is left to OpenMesh's own checks.
namespace {
Status check_off_counts(const std::filesystem::path& path, std::uintmax_t size) {
  std::ifstream in(path, std::ios::binary);
  std::string keyword;
  if (!(in >> keyword) || !keyword.ends_with("OFF"))
    return bad_input(fmt::format("{}: an OFF file starts with \"OFF\"; the file is damaged or "
                                 "not an OFF mesh, export it again",
                                 path.string()));
  double counts[3] = {0, 0, 0};
  for (double& c : counts) {
    std::string word;
    // A comment runs to the end of its line.
    while (in >> word && word[0] == '#') std::getline(in, word);
    if (word == "BINARY") return {};
    std::size_t used = 0;
    try {
      c = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (word.empty() || used != word.size() || !(c >= 0))
      return bad_input(fmt::format("{}: the OFF header must give the vertex, face and edge counts "
                                   "as numbers after \"{}\" (found \"{}\"); the file is damaged, "
                                   "export it again",
                                   path.string(), keyword, word.substr(0, 40)));
  }
  for (int i = 0; i < 2; ++i)
    if (counts[i] * 2 > static_cast<double>(size))
      return bad_input(fmt::format("{}: the OFF header declares {:.0f} {}, more than a file of {} "
                                   "bytes can hold: the file is truncated or damaged, export it "
                                   "again",
                                   path.string(), counts[i], i == 0 ? "vertices" : "faces", size));
  return {};
}
}  // namespace

Result<MeshFile> read_mesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    return not_found(fmt::format("{}: the mesh file does not exist; check the path", name));
  if (!is_supported_mesh_extension(path))
    return bad_input(fmt::format("{}: unsupported mesh format '{}'; export the head as OBJ, PLY, "
                                 "OFF or STL",
                                 name, path.extension().string()));
  if (std::filesystem::is_directory(path, ec))
    return bad_input(fmt::format("{}: is a folder, not a mesh file", name));
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return io_error(fmt::format("{}: cannot read the file ({})", name, ec.message()));
  if (size == 0)
    return bad_input(fmt::format("{}: the file is empty; export the mesh again", name));

  if (lower_extension(path) == ".obj") COIF_TRY(check_obj_vertices(path));
  if (lower_extension(path) == ".ply") COIF_TRY(check_ply_header(path, size));
  if (lower_extension(path) == ".off") COIF_TRY(check_off_counts(path, size));

  MeshFile out;
  TriMesh& mesh = out.mesh;
  // Face status lets OpenMesh's importer mark the faces it had to detach at complex edges.
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  mesh.request_vertex_texcoords2D();
  mesh.request_halfedge_texcoords2D();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexTexCoord | OpenMesh::IO::Options::FaceTexCoord;
  std::string messages;
  bool ok = false;
  {
    CaptureOpenMeshMessages capture;
    // OpenMesh's readers reserve what a header declares and may throw (std::bad_alloc on a
    // PLY header declaring 10^11 vertices, found by the bad-input corpus): bad input, not a crash.
    try {
      ok = OpenMesh::IO::read_mesh(mesh, name, options);
    } catch (const std::exception& e) {
      return bad_input(fmt::format("{}: the file could not be read as a mesh ({}: its header "
                                   "declares more than it holds?); check that it is a valid {} "
                                   "file (export it again)",
                                   name, e.what(), lower_extension(path).substr(1)));
    }
    messages = capture.errors();
  }
  if (!ok)
    return bad_input(fmt::format("{}: the file could not be read as a mesh{}; check that it is a "
                                 "valid {} file (export it again)",
                                 name, messages.empty() ? "" : " (" + messages + ")",
                                 lower_extension(path).substr(1)));

  const MeshCheck check = check_mesh(mesh);
  const std::string problems = describe_problems(check);
  if (!problems.empty()) return bad_input(fmt::format("{}: {}", name, problems));

  // STL has no texture coordinates by definition, but OpenMesh's STL reader leaves the requested
  // texcoord flags set, which would pass zeros off as uv.
  const bool has_uv_format = lower_extension(path) != ".stl";
  const bool face_uv = has_uv_format && options.face_has_texcoord();
  const bool vertex_uv = has_uv_format && options.vertex_has_texcoord();
  if (face_uv || vertex_uv) {
    out.corner_uv.reserve(mesh.n_faces());
    for (auto f : mesh.faces()) {
      std::array<glm::dvec2, 3> uv{};
      int k = 0;
      for (auto h : mesh.fh_range(f)) {
        const auto t = face_uv ? mesh.texcoord2D(h) : mesh.texcoord2D(mesh.to_vertex_handle(h));
        if (k < 3) uv[static_cast<std::size_t>(k)] = {t[0], t[1]};
        ++k;
      }
      out.corner_uv.push_back(uv);
    }
  }
  mesh.release_vertex_texcoords2D();
  mesh.release_halfedge_texcoords2D();
  mesh.update_normals();
  return out;
}

Status write_mesh(const TriMesh& mesh, const std::filesystem::path& path) {
  const std::string name = path.string();
  if (!is_supported_mesh_extension(path))
    return bad_input(fmt::format("{}: unsupported mesh format '{}'; use .obj, .ply, .off or .stl",
                                 name, path.extension().string()));
  OpenMesh::IO::Options options = OpenMesh::IO::Options::Default;
  if (lower_extension(path) != ".stl" && mesh.has_vertex_normals()) options += OpenMesh::IO::Options::VertexNormal;
  // The temporary file keeps the extension: OpenMesh picks the writer by it.
  return write_file_atomically(path, [&](const std::filesystem::path& temp) -> Status {
    bool ok = false;
    std::string messages;
    {
      CaptureOpenMeshMessages capture;
      ok = OpenMesh::IO::write_mesh(mesh, temp.string(), options, 10);
      messages = capture.errors();
    }
    if (ok) return {};
    return io_error(fmt::format("{}: could not write the mesh{}; check that the folder is writable "
                                "and the disk is not full",
                                name, messages.empty() ? "" : " (" + messages + ")"));
  });
}

}  // namespace coif::head
