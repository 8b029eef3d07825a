#pragma once
// Readers that take a path (photos, fields, meshes: OpenImageIO and OpenMesh open files by name)
// are fuzzed through one scratch file per harness process, rewritten for every input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace coif::fuzz {

/// Writes `data` to <a private temporary folder>/in<extension> and returns that path.
inline std::string write_scratch(const std::uint8_t* data, std::size_t size,
                                 std::string_view extension) {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/coif-fuzz-XXXXXX";
    const char* made = ::mkdtemp(tmpl);
    if (!made) __builtin_trap();
    return std::string(made);
  }();
  std::string path = dir + "/in" + std::string(extension);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace coif::fuzz
