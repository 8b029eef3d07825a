#include "oiio_write.h"

#include <string>

#include <fmt/format.h>

#include "coif/core/atomic_write.h"

namespace coif::imaging::detail {

Status write_atomically(const std::filesystem::path& path, const char* plugin,
                        const OIIO::ImageSpec& spec, const float* pixels) {
  const std::string name = path.string();
  auto out = OIIO::ImageOutput::create(plugin);
  if (!out) {
    return internal_error(fmt::format("{}: OpenImageIO has no {} writer: {}", name, plugin,
                                      OIIO::geterror()));
  }
  return write_file_atomically(path, [&](const std::filesystem::path& temp) -> Status {
    bool ok = out->open(temp.string(), spec) && out->write_image(OIIO::TypeDesc::FLOAT, pixels);
    std::string why = ok ? std::string() : out->geterror();
    ok = out->close() && ok;
    if (ok) return {};
    if (why.empty()) why = out->geterror();
    return io_error(fmt::format("{}: cannot write the image ({}); check the disk space and the "
                                "folder's permissions",
                                name, why));
  });
}

}  // namespace coif::imaging::detail
