#pragma once
// Shader modules from the embedded SPIR-V (shaders/, see coif/render/shaders.h) and compute
// pipelines whose inputs are storage buffers plus one push-constant block.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "coif/core/result.h"
#include "coif/render/vulkan_context.h"
#include "coif/render/vulkan_handle.h"

namespace coif::render {

/// Creates a shader module from `spirv` (words). Bad input when empty or not SPIR-V (magic).
Result<UniqueShaderModule> create_shader_module(const VulkanContext& ctx,
                                                std::span<const std::uint32_t> spirv);

/// Creates a shader module from the embedded shader shaders/<name> (e.g. "saxpy.comp"). Not found
/// with the list of embedded shaders when the name is unknown (add it to shaders/CMakeLists.txt).
Result<UniqueShaderModule> create_shader_module(const VulkanContext& ctx, std::string_view name);

struct ComputePipelineDesc {
  std::string shader;                      ///< embedded shader name, e.g. "saxpy.comp"
  std::uint32_t storage_buffers = 0;       ///< set 0, bindings 0..storage_buffers-1, all storage buffers
  std::uint32_t push_constant_bytes = 0;   ///< one block at offset 0; multiple of 4, <= the device limit
  std::string entry_point = "main";
};

/// A compute pipeline with its layouts and one descriptor set (set 0) from its own pool.
/// Members are destroyed in reverse order: pipeline, layout, pool (frees the set), set layout.
struct ComputePipeline {
  UniqueDescriptorSetLayout set_layout;
  UniqueDescriptorPool descriptor_pool;
  UniquePipelineLayout layout;
  UniquePipeline pipeline;
  VkDescriptorSet descriptor_set = VK_NULL_HANDLE;  ///< owned by descriptor_pool
  std::uint32_t storage_buffers = 0;
  std::uint32_t push_constant_bytes = 0;
};

/// Builds the pipeline. Bad input for an unknown shader, a push-constant size that is not a
/// multiple of 4 or exceeds maxPushConstantsSize, or more buffers than
/// maxPerStageDescriptorStorageBuffers.
Result<ComputePipeline> create_compute_pipeline(const VulkanContext& ctx,
                                                const ComputePipelineDesc& desc);

/// Points binding i of the pipeline's set at the whole of buffers[i]. Needs exactly
/// pipeline.storage_buffers buffers. Must not be called while a submitted dispatch uses the set.
Status bind_storage_buffers(const VulkanContext& ctx, const ComputePipeline& pipeline,
                            std::span<const VkBuffer> buffers);

/// Records bind pipeline + set, the push constants (exactly push_constant_bytes bytes, or empty
/// when the pipeline has none) and vkCmdDispatch(groups_x, groups_y, groups_z).
void record_dispatch(VkCommandBuffer cmd, const ComputePipeline& pipeline,
                     std::span<const std::byte> push_constants, std::uint32_t groups_x,
                     std::uint32_t groups_y = 1, std::uint32_t groups_z = 1);

/// Number of workgroups of `group_size` invocations that cover `count` items (ceil division).
constexpr std::uint32_t group_count(std::uint32_t count, std::uint32_t group_size) {
  return (count + group_size - 1) / group_size;
}

}  // namespace coif::render
