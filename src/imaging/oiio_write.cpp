#include "oiio_write.h"

#include <atomic>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

namespace coif::imaging::detail {

Status write_atomically(const std::filesystem::path& path, const char* plugin,
                        const OIIO::ImageSpec& spec, const float* pixels) {
  namespace fs = std::filesystem;
  const std::string name = path.string();
  std::error_code ec;
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec)) {
    return not_found(fmt::format("{}: the folder {} does not exist; create it first", name,
                                 folder.string()));
  }
  // Same folder as the destination so the final rename stays on one file system (atomic).
  static std::atomic<unsigned> counter{0};
  const fs::path temp = folder / fmt::format(".{}.tmp-{}-{}", path.filename().string(),
                                             static_cast<long>(::getpid()), counter++);
  auto out = OIIO::ImageOutput::create(plugin);
  if (!out) {
    return internal_error(fmt::format("{}: OpenImageIO has no {} writer: {}", name, plugin,
                                      OIIO::geterror()));
  }
  bool ok = out->open(temp.string(), spec) &&
            out->write_image(OIIO::TypeDesc::FLOAT, pixels);
  std::string why = ok ? std::string() : out->geterror();
  ok = out->close() && ok;
  if (!ok) {
    if (why.empty()) why = out->geterror();
    fs::remove(temp, ec);
    return io_error(fmt::format("{}: cannot write the image ({}); check the disk space and the "
                                "folder's permissions",
                                name, why));
  }
  fs::rename(temp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temp, ec);
    return io_error(fmt::format("{}: cannot replace the file ({}); check the folder's permissions",
                                name, reason));
  }
  return {};
}

}  // namespace coif::imaging::detail
