// libFuzzer harness: USC-HairSalon .data bytes through the decoder.
#include <cstddef>
#include <cstdint>
#include <span>

#include "coif/growth/strands.h"
#include "coif/io/usc_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto strands = coif::io::decode_usc_data(std::span(data, size), "fuzz.data");
  if (strands && !coif::validate(*strands, "fuzz.data")) __builtin_trap();
  return 0;
}
