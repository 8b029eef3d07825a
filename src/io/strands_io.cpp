#include "coif/io/strands_io.h"

#include <algorithm>
#include <array>
#include <string>

#include "coif/io/cy_hair.h"
#include "coif/io/gltf.h"
#include "coif/io/usc_data.h"
#include "coif/io/usd_curves.h"

namespace coif::io {

namespace {

constexpr std::array<std::string_view, 5> kWritable{".gltf", ".glb", ".hair", ".data", ".usda"};
constexpr std::array<std::string_view, 4> kReadable{".gltf", ".glb", ".hair", ".data"};

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string joined(std::span<const std::string_view> list) {
  std::string s;
  for (std::size_t i = 0; i < list.size(); ++i) s += (i ? ", " : "") + std::string(list[i]);
  return s;
}

std::string unsupported(const std::filesystem::path& path, const std::string& ext, const char* verb,
                        std::span<const std::string_view> list) {
  return path.string() + ": cannot " + verb + " hair as " +
         (ext.empty() ? std::string("a file without an extension") : "\"" + ext + "\"") +
         "; the supported formats are " + joined(list) + " (choose one by the file name's extension)";
}

}  // namespace

std::span<const std::string_view> writable_strand_extensions() { return kWritable; }
std::span<const std::string_view> readable_strand_extensions() { return kReadable; }

Status write_strands(const Strands& strands, const std::filesystem::path& path,
                     const ExportOptions& options) {
  const std::string ext = lower_extension(path);
  if (std::find(kWritable.begin(), kWritable.end(), ext) == kWritable.end())
    return bad_input(unsupported(path, ext, "write", kWritable));
  if (strands.strand_count() == 0)
    return bad_input(path.string() + ": there are no strands to export; grow or load hair first");
  COIF_TRY(validate(strands, path.string()));
  if (ext == ".gltf" || ext == ".glb") return write_gltf(strands, path, options);
  if (ext == ".hair") return write_cy_hair(strands, path, options);
  if (ext == ".data") return write_usc_data(strands, path, options);
  return write_usda_curves(strands, path, options);
}

Result<Strands> read_strands(const std::filesystem::path& path, const ImportOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".gltf" || ext == ".glb") return read_gltf(path, options);
  if (ext == ".hair") return read_cy_hair(path, options);
  if (ext == ".data") return read_usc_data(path, options);
  if (ext == ".usda")
    return bad_input(path.string() + ": Coif writes .usda but does not read it; the readable formats are " +
                     joined(kReadable));
  return bad_input(unsupported(path, ext, "read", kReadable));
}

}  // namespace coif::io
