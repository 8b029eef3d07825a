// libFuzzer harness: glTF / GLB bytes through the hardened reader. The reader takes a path (it
// resolves external buffers beside the file), so each input is written to one scratch file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "coif/growth/strands.h"
#include "coif/io/gltf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // GLB or JSON by the first bytes, as a downloaded file would be named.
  const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
  static const std::string dir = [] {
    char tmpl[] = "/tmp/coif-fuzz-gltf-XXXXXX";
    return std::string(::mkdtemp(tmpl));
  }();
  const std::string path = dir + (glb ? "/in.glb" : "/in.gltf");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  auto strands = coif::io::read_gltf(path);
  if (strands && !coif::validate(*strands, "fuzz.gltf")) __builtin_trap();
  return 0;
}
