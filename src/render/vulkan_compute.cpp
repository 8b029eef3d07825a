#include "coif/render/vulkan_compute.h"

#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "coif/render/shaders.h"

namespace coif::render {

Result<UniqueShaderModule> create_shader_module(const VulkanContext& ctx,
                                                std::span<const std::uint32_t> spirv) {
  constexpr std::uint32_t kSpirvMagic = 0x07230203;
  if (spirv.size() < 5 || spirv[0] != kSpirvMagic)
    return bad_input("create_shader_module: the words are not SPIR-V (empty or wrong magic number)");
  VkShaderModuleCreateInfo ci{};
  ci.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  ci.codeSize = spirv.size_bytes();
  ci.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VkResult r = vkCreateShaderModule(ctx.device, &ci, nullptr, &module);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateShaderModule", r);
  return UniqueShaderModule(ctx.device, module);
}

Result<UniqueShaderModule> create_shader_module(const VulkanContext& ctx, std::string_view name) {
  auto words = shader_spirv(name);
  if (words.empty())
    return not_found(fmt::format(
        "no embedded shader \"{}\" (built: {}): add its source under shaders/ and list it in "
        "shaders/CMakeLists.txt",
        name, fmt::join(shader_names(), ", ")));
  auto module = create_shader_module(ctx, words);
  if (!module) module.error().prepend(fmt::format("shaders/{}", name));
  return module;
}

Result<ComputePipeline> create_compute_pipeline(const VulkanContext& ctx,
                                                const ComputePipelineDesc& desc) {
  const VkPhysicalDeviceLimits& limits = ctx.properties.limits;
  if (desc.push_constant_bytes % 4 != 0 || desc.push_constant_bytes > limits.maxPushConstantsSize)
    return bad_input(fmt::format(
        "compute pipeline {}: push_constant_bytes = {} must be a multiple of 4 and at most {} "
        "(maxPushConstantsSize of {})",
        desc.shader, desc.push_constant_bytes, limits.maxPushConstantsSize, ctx.device_name()));
  if (desc.storage_buffers > limits.maxPerStageDescriptorStorageBuffers)
    return bad_input(fmt::format(
        "compute pipeline {}: storage_buffers = {} exceeds maxPerStageDescriptorStorageBuffers "
        "({}) of {}",
        desc.shader, desc.storage_buffers, limits.maxPerStageDescriptorStorageBuffers,
        ctx.device_name()));
  auto module = create_shader_module(ctx, desc.shader);
  if (!module) return module.error();

  ComputePipeline p;
  p.storage_buffers = desc.storage_buffers;
  p.push_constant_bytes = desc.push_constant_bytes;
  VkResult r;

  if (desc.storage_buffers > 0) {
    std::vector<VkDescriptorSetLayoutBinding> bindings(desc.storage_buffers);
    for (std::uint32_t i = 0; i < desc.storage_buffers; ++i)
      bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo lci{};
    lci.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    lci.bindingCount = desc.storage_buffers;
    lci.pBindings = bindings.data();
    VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
    r = vkCreateDescriptorSetLayout(ctx.device, &lci, nullptr, &set_layout);
    if (r != VK_SUCCESS) return vulkan_error("vkCreateDescriptorSetLayout", r);
    p.set_layout = UniqueDescriptorSetLayout(ctx.device, set_layout);

    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, desc.storage_buffers};
    VkDescriptorPoolCreateInfo pci{};
    pci.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    pci.maxSets = 1;
    pci.poolSizeCount = 1;
    pci.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    r = vkCreateDescriptorPool(ctx.device, &pci, nullptr, &pool);
    if (r != VK_SUCCESS) return vulkan_error("vkCreateDescriptorPool", r);
    p.descriptor_pool = UniqueDescriptorPool(ctx.device, pool);

    VkDescriptorSetAllocateInfo ai{};
    ai.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    ai.descriptorPool = pool;
    ai.descriptorSetCount = 1;
    ai.pSetLayouts = &set_layout;
    r = vkAllocateDescriptorSets(ctx.device, &ai, &p.descriptor_set);
    if (r != VK_SUCCESS) return vulkan_error("vkAllocateDescriptorSets", r);
  }

  VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, desc.push_constant_bytes};
  const VkDescriptorSetLayout set_layout = p.set_layout.get();
  VkPipelineLayoutCreateInfo plci{};
  plci.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  plci.setLayoutCount = p.set_layout ? 1 : 0;
  plci.pSetLayouts = &set_layout;
  plci.pushConstantRangeCount = desc.push_constant_bytes > 0 ? 1 : 0;
  plci.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  r = vkCreatePipelineLayout(ctx.device, &plci, nullptr, &layout);
  if (r != VK_SUCCESS) return vulkan_error("vkCreatePipelineLayout", r);
  p.layout = UniquePipelineLayout(ctx.device, layout);

  VkComputePipelineCreateInfo cci{};
  cci.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
  cci.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  cci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  cci.stage.module = *module;
  cci.stage.pName = desc.entry_point.c_str();
  cci.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  r = vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &cci, nullptr, &pipeline);
  if (r != VK_SUCCESS)
    return vulkan_error(fmt::format("vkCreateComputePipelines for shaders/{}", desc.shader), r);
  p.pipeline = UniquePipeline(ctx.device, pipeline);
  // The module is needed only while the pipeline is created; it is destroyed on return.
  return p;
}

Status bind_storage_buffers(const VulkanContext& ctx, const ComputePipeline& pipeline,
                            std::span<const VkBuffer> buffers) {
  if (buffers.size() != pipeline.storage_buffers)
    return bad_input(fmt::format("bind_storage_buffers: {} buffers given, the pipeline has {} bindings",
                                 buffers.size(), pipeline.storage_buffers));
  std::vector<VkDescriptorBufferInfo> infos(buffers.size());
  std::vector<VkWriteDescriptorSet> writes(buffers.size());
  for (std::size_t i = 0; i < buffers.size(); ++i) {
    infos[i] = {buffers[i], 0, VK_WHOLE_SIZE};
    writes[i] = {};
    writes[i].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[i].dstSet = pipeline.descriptor_set;
    writes[i].dstBinding = static_cast<std::uint32_t>(i);
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(ctx.device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0,
                         nullptr);
  return {};
}

void record_dispatch(VkCommandBuffer cmd, const ComputePipeline& pipeline,
                     std::span<const std::byte> push_constants, std::uint32_t groups_x,
                     std::uint32_t groups_y, std::uint32_t groups_z) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.pipeline);
  if (pipeline.descriptor_set != VK_NULL_HANDLE)
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout, 0, 1,
                            &pipeline.descriptor_set, 0, nullptr);
  if (!push_constants.empty())
    vkCmdPushConstants(cmd, pipeline.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                       static_cast<std::uint32_t>(push_constants.size()), push_constants.data());
  vkCmdDispatch(cmd, groups_x, groups_y, groups_z);
}

}  // namespace coif::render
