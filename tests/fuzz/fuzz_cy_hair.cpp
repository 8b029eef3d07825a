// libFuzzer harness: Cem Yuksel .hair bytes through the decoder `coif` and the app import with.
#include <cstddef>
#include <cstdint>
#include <span>

#include "coif/growth/strands.h"
#include "coif/io/cy_hair.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto strands = coif::io::decode_cy_hair(std::span(data, size), "fuzz.hair");
  // Whatever decodes must satisfy the strand invariants every later stage relies on.
  if (strands && !coif::validate(*strands, "fuzz.hair")) __builtin_trap();
  return 0;
}
