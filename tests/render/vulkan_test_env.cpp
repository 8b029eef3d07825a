#include "vulkan_test_env.h"

#include <filesystem>
#include <unistd.h>

namespace coif::render::testing {
namespace {

// Mesa's implicit device-select layer and the loader's WSI code complain on stderr when
// XDG_RUNTIME_DIR is unset or invalid; give the test process a private, mode-0700 one.
struct PrivateRuntimeDir {
  PrivateRuntimeDir() {
    const char* current = std::getenv("XDG_RUNTIME_DIR");
    if (current && std::filesystem::is_directory(current)) return;
    std::string tmpl = (std::filesystem::temp_directory_path() / "coif-render-test-XXXXXX").string();
    if (mkdtemp(tmpl.data())) {
      path = tmpl;
      setenv("XDG_RUNTIME_DIR", path.c_str(), 1);
    }
  }
  ~PrivateRuntimeDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
  std::string path;
};
const PrivateRuntimeDir g_runtime_dir;

}  // namespace

ContextOptions validated_lavapipe_options(std::shared_ptr<ValidationLog> log) {
  ContextOptions options;
  options.validation = true;
  options.synchronization_validation = true;
  options.device_name = "llvmpipe";
  options.validation_log = std::move(log);
  return options;
}

std::string describe(const ValidationLog& log) {
  std::string out;
  for (const auto& m : log.counted_messages()) out += m + "\n";
  return out;
}

}  // namespace coif::render::testing
