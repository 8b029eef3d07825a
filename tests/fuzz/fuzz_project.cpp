// libFuzzer harness: project JSON through both readers (first-error load and the collecting
// check), the way `coif open` and `coif check` read a downloaded .coif file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "coif/project/project_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto doc = coif::project::parse_project(text, "fuzz.coif");
  // A document that reads must write and read back to the same document.
  if (doc) {
    auto again = coif::project::parse_project(coif::project::to_json(*doc), "fuzz.coif");
    if (!again || !(*again == *doc)) __builtin_trap();
  }
  (void)coif::project::check_project_text(text);
  return 0;
}
