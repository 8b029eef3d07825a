#include "coif/pipeline/build_command.h"

#include <algorithm>
#include <cctype>
#include <chrono>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "coif/core/parallel.h"
#include "coif/io/atomic_file.h"
#include "coif/io/hair_sidecar.h"
#include "coif/io/strands_io.h"
#include "coif/project/project_io.h"

namespace coif::pipeline {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

Status check_folder(const std::filesystem::path& file, std::string_view option) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    return not_found(fmt::format("{} {}: the folder {} does not exist; create it first", option,
                                 file.string(), dir.string()));
  return {};
}

Status check_args(const BuildArgs& a) {
  const auto exts = io::writable_strand_extensions();
  const std::string ext = lower(a.out.extension().string());
  if (std::find(exts.begin(), exts.end(), ext) == exts.end()) {
    std::string list;
    for (auto e : exts) list += (list.empty() ? "" : ", ") + std::string(e);
    return bad_input(fmt::format("--out {}: Coif writes hair as {}; pick one of these extensions",
                                 a.out.string(), list));
  }
  COIF_TRY(check_folder(a.out, "--out"));
  if (a.report) COIF_TRY(check_folder(*a.report, "--report"));
  if (a.strands && (*a.strands < 1 || *a.strands > project::kMaxStrandCount))
    return bad_input(fmt::format("--strands {}: the strand count must be 1..{}", *a.strands,
                                 project::kMaxStrandCount));
  return {};
}

nlohmann::json stage_json(const StageReport& r) {
  nlohmann::json sizes = nlohmann::json::object();
  for (const auto& [k, v] : r.sizes) sizes[k] = v;
  return {{"stage", std::string(to_string(r.stage))},
          {"available", r.available},
          {"seconds", r.seconds},
          {"sizes", sizes}};
}

}  // namespace

Result<BuildSummary> run_build(const BuildArgs& args, Progress& progress) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  COIF_TRY(check_args(args));
  auto doc = project::load_project(args.project);
  if (!doc) return doc.error();

  PipelineOptions options;
  options.strand_count = args.strands;
  Pipeline pipeline(std::move(*doc), options);
  if (auto s = pipeline.update(progress); !s) {
    // A problem with the project's content (a step, a photo) names the project file too.
    Error e = s.error();
    const std::string file = args.project.string();
    if ((e.kind == ErrorKind::BadInput || e.kind == ErrorKind::NotFound) &&
        e.message.rfind(file, 0) != 0)
      e.prepend(file);
    return e;
  }

  const auto t_export = clock::now();
  const Strands& strands = pipeline.strands();
  io::ExportOptions eo;
  // glTF files carry the head too, so a viewer shows the hair on it.
  const std::string ext = lower(args.out.extension().string());
  std::vector<glm::vec3> head_points, head_normals;
  std::vector<std::uint32_t> head_triangles;
  // .hair carries only strands: its sidecar (coif/io/hair_sidecar.h) adds the head with the
  // scalp uv and the hair colour, for the Blender add-on.
  const bool sidecar = ext == ".hair";
  std::vector<glm::vec2> head_uv;
  std::vector<std::uint8_t> scalp_face;
  if (ext == ".glb" || ext == ".gltf" || sidecar) {
    const head::TriMesh& mesh = pipeline.head().mesh();
    head_points.reserve(mesh.n_vertices());
    head_normals.reserve(mesh.n_vertices());
    for (auto v : mesh.vertices()) {
      const auto& p = mesh.point(v);
      const auto& n = mesh.normal(v);
      head_points.emplace_back(float(p[0]), float(p[1]), float(p[2]));
      head_normals.emplace_back(float(n[0]), float(n[1]), float(n[2]));
    }
    for (auto f : mesh.faces())
      for (auto v : f.vertices()) head_triangles.push_back(std::uint32_t(v.idx()));
    if (sidecar) {
      head_uv.reserve(head_points.size());
      for (const glm::vec3& p : head_points)
        head_uv.emplace_back(head::direction_uv(pipeline.head().scalp(), glm::dvec3(p)));
      scalp_face.reserve(mesh.n_faces());
      for (auto f : mesh.faces()) scalp_face.push_back(pipeline.head().is_scalp_face(f.idx()) ? 1 : 0);
    } else {
      eo.head = io::MeshView{head_points, head_triangles, head_normals};
    }
  }
  {
    ProgressStage stage(progress, "export");
    COIF_TRY(io::write_strands(strands, args.out, eo));
    if (sidecar) {
      io::HairSidecar side;
      side.hair = args.out;
      side.strand_count = strands.strand_count();
      side.point_count = strands.point_count();
      side.hair_color = pipeline.document().parameters.render.hair_color;
      side.project = args.project;
      side.head = io::SidecarHead{io::MeshView{head_points, head_triangles, head_normals}, head_uv,
                                  scalp_face};
      COIF_TRY(io::write_hair_sidecar(side));
    }
  }
  BuildSummary summary;
  summary.stages = pipeline.reports();
  summary.export_seconds = std::chrono::duration<double>(clock::now() - t_export).count();
  summary.strands = strands.strand_count();
  summary.asked = args.strands ? *args.strands : pipeline.document().parameters.growth.strand_count;
  summary.points = strands.point_count();
  summary.total_seconds = std::chrono::duration<double>(clock::now() - t0).count();

  if (args.report) {
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& r : summary.stages) stages.push_back(stage_json(r));
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(args.out, ec);
    stages.push_back({{"stage", "export"},
                      {"available", true},
                      {"seconds", summary.export_seconds},
                      {"sizes",
                       {{"strands", double(summary.strands)},
                        {"points", double(summary.points)},
                        {"bytes", ec ? 0.0 : double(bytes)}}}});
    const nlohmann::json report = {{"project", args.project.string()},
                                   {"out", args.out.string()},
                                   {"total_seconds", summary.total_seconds},
                                   {"threads", thread_count()},
                                   {"stages", stages}};
    const std::string text = report.dump(2) + "\n";
    COIF_TRY(io::write_file_atomic(
        *args.report, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}));
  }
  return summary;
}

}  // namespace coif::pipeline
