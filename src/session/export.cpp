#include "coif/session/export.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "coif/io/strands_io.h"

namespace coif::session {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string extension_list() {
  std::string list;
  for (auto e : export_extensions()) list += (list.empty() ? "" : ", ") + std::string(e);
  return list;
}

}  // namespace

std::span<const std::string_view> export_extensions() { return io::writable_strand_extensions(); }

bool is_export_extension(const std::filesystem::path& path) {
  const std::string ext = lower(path.extension().string());
  const auto exts = export_extensions();
  return std::find(exts.begin(), exts.end(), ext) != exts.end();
}

Status export_hair(const Strands& strands, const std::filesystem::path& path,
                   const DrawMesh* head) {
  if (!is_export_extension(path)) {
    const std::string ext = path.extension().string();
    return bad_input(fmt::format(
        "{}: Coif cannot export hair as {}; name the file with one of the extensions {}",
        path.string(), ext.empty() ? std::string("a file without an extension") : "\"" + ext + "\"",
        extension_list()));
  }
  if (strands.strand_count() == 0)
    return bad_input(fmt::format("{}: there are no strands to export; grow the hair first "
                                 "(the growth settings give 0 strands?)",
                                 path.string()));
  io::ExportOptions options;
  const std::string ext = lower(path.extension().string());
  if (head && (ext == ".glb" || ext == ".gltf") && !head->positions.empty())
    options.head = io::MeshView{head->positions, head->indices, head->normals};
  return io::write_strands(strands, path, options);
}

Status export_snapshot(const PipelineSnapshot& snapshot, const std::filesystem::path& path,
                       const ExportRequest& request) {
  const int styling = int(pipeline::PipelineStage::Styling);
  if (!snapshot.strands)
    return bad_input(fmt::format("{}: the hair has not been built yet{}", path.string(),
                                 snapshot.status ? "; wait for the pipeline to finish"
                                                 : ": " + snapshot.status.error().message));
  if (request.require_current && !snapshot.current[styling])
    return bad_input(fmt::format(
        "{}: the hair shown is from an earlier version of the project ({}); fix the problem or "
        "wait for the update to finish, then export again",
        path.string(),
        snapshot.status ? std::string("the update has not finished")
                        : snapshot.status.error().message));
  return export_hair(*snapshot.strands, path, request.include_head ? snapshot.head.get() : nullptr);
}

}  // namespace coif::session
