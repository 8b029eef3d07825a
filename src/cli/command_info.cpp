// `coif info`: versions of the libraries Coif was built with, and the Vulkan devices it finds.
#include <cstdio>
#include <memory>
#include <string>

#include <CGAL/version.h>
#include <GLFW/glfw3.h>
#include <OpenImageIO/oiioversion.h>
#include <OpenMesh/Core/System/config.h>
#include <fmt/core.h>
#include <glm/detail/setup.hpp>
#include <nlohmann/json.hpp>
#include <omp.h>
#include <opencv2/core/version.hpp>
#include <vulkan/vulkan_core.h>

#include "coif/core/parallel.h"
#include "coif/render/vulkan_info.h"
#include "coif/version.h"
#include "command.h"

namespace coif::cli {
namespace {

std::string vk_version(std::uint32_t v) {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v),
                     VK_API_VERSION_PATCH(v));
}

int run_info(bool require_vulkan) {
  int glfw_major = 0, glfw_minor = 0, glfw_rev = 0;
  glfwGetVersion(&glfw_major, &glfw_minor, &glfw_rev);
  fmt::print("coif {}\n", COIF_VERSION_STRING);
  fmt::print("libraries:\n");
  fmt::print("  CGAL          {}\n", CGAL_VERSION_STR);
  fmt::print("  OpenMesh      {}.{}\n", OM_GET_VER, OM_GET_MAJ);
  fmt::print("  OpenCV        {}\n", CV_VERSION);
  fmt::print("  OpenImageIO   {}\n", OIIO_VERSION_STRING);
  fmt::print("  nlohmann-json {}.{}.{}\n", NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
             NLOHMANN_JSON_VERSION_PATCH);
  fmt::print("  GLM           {}.{}.{}.{}\n", GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH,
             GLM_VERSION_REVISION);
  fmt::print("  GLFW          {}.{}.{}\n", glfw_major, glfw_minor, glfw_rev);
  fmt::print("  Vulkan headers {}\n", VK_HEADER_VERSION);
  fmt::print("  OpenMP        {} ({} threads)\n", _OPENMP, thread_count());

  auto devices = render::list_vulkan_devices();
  fmt::print("vulkan:\n");
  if (!devices) {
    fmt::print("  no usable Vulkan: {}\n", devices.error().message);
    // Reporting is the job of `coif info`; only a caller that needs Vulkan (a CI script before
    // rendering) asks for the environment failure to show in the exit status.
    if (require_vulkan) return report(internal_error(devices.error().message));
    return kExitOk;
  }
  fmt::print("  instance      {}\n", vk_version(devices->instance_version));
  for (const auto& d : devices->devices) {
    fmt::print("  device        {} ({}), Vulkan {}, driver {}\n", d.name, d.type,
               vk_version(d.api_version), d.driver);
  }
  if (devices->devices.empty()) {
    fmt::print("  no devices\n");
    if (require_vulkan)
      return report(internal_error("the Vulkan loader found no device: check VK_ICD_FILENAMES"));
  }
  return kExitOk;
}

}  // namespace

void add_info_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand("info", "Print library versions and the Vulkan devices found");
  auto require_vulkan = std::make_shared<bool>(false);
  cmd->add_flag("--require-vulkan", *require_vulkan,
                "Exit with status 2 when no Vulkan device can be used");
  cmd->callback([&r_action, require_vulkan] {
    r_action = [require_vulkan] { return run_info(*require_vulkan); };
  });
}

}  // namespace coif::cli
