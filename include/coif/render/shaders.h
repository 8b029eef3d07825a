#pragma once
// SPIR-V of the shaders under shaders/, compiled by glslc at build time and embedded in the binary.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace coif::render {

/// SPIR-V words of the shader whose source file is shaders/<name> (for example "saxpy.comp");
/// empty when no such shader was built.
std::span<const std::uint32_t> shader_spirv(std::string_view name);

/// File names of every embedded shader, in build order.
std::vector<std::string_view> shader_names();

}  // namespace coif::render
