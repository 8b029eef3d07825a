// libFuzzer harness: template JSON (assets/templates, a project's templates/ folder, files traded
// between artists) through parse_template, then the generator it names with its params.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "coif/surfaces/templates.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coif::surfaces;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto def = parse_template(text, "fuzz.json");
  if (!def) return 0;
  const auto surface = generate_template(*def, {}, "fuzz.json");
  // What generates must pass the check every placed surface passes.
  if (surface && !check_surface(*surface)) __builtin_trap();
  return 0;
}
