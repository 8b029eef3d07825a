#include "coif/render/hair_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "coif/core/log.h"
#include "coif/core/parallel.h"
#include "coif/render/vulkan_buffer.h"
#include "coif/render/vulkan_commands.h"
#include "coif/render/vulkan_compute.h"
#include "coif/render/vulkan_image.h"
#include "coif/render/vulkan_timestamps.h"
#include "hair_renderer_impl.h"

namespace coif::render {
namespace {

struct HeadVertex {
  glm::vec3 position;
  glm::vec3 normal;
};

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()};
  glm::vec3 hi{-std::numeric_limits<float>::max()};
  void add(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  bool empty() const { return lo.x > hi.x; }
};

bool finite3(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

float srgb_encode(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

// ACES filmic tone curve, Narkowicz's fit (2015): maps [0, inf) to [0, 1).
float aces(float x) {
  x = std::max(x, 0.0f);
  return std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}

std::uint8_t to_u8(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// 8-bit sRGB of a linear value in [0, 1] without a pow per channel: the linear values where
// to_u8(srgb_encode(v)) steps from k-1 to k, searched (a full frame has millions of channels).
struct SrgbEncoder {
  float step[256];  // step[k]: smallest linear value encoded as k (step[0] = -inf)
  SrgbEncoder() {
    step[0] = -std::numeric_limits<float>::infinity();
    for (int k = 1; k < 256; ++k) {
      // Bisection on the encoder itself, so the table agrees with it wherever it is monotone.
      float lo = 0.0f, hi = 1.0f;
      for (int i = 0; i < 40; ++i) {
        const float mid = 0.5f * (lo + hi);
        (to_u8(srgb_encode(mid)) >= k ? hi : lo) = mid;
      }
      step[k] = hi;
    }
  }
  std::uint8_t operator()(float v) const {
    int k = 0;
    for (int half = 128; half > 0; half >>= 1)
      if (v >= step[k + half]) k += half;
    return static_cast<std::uint8_t>(k);
  }
};
const SrgbEncoder& srgb_encoder() {
  static const SrgbEncoder e;
  return e;
}

}  // namespace

const char* to_string(RasterMode mode) {
  return mode == RasterMode::LinkedList ? "ppll" : "compute";
}

Result<RasterMode> parse_raster_mode(std::string_view text) {
  if (text == "compute") return RasterMode::Compute;
  if (text == "ppll") return RasterMode::LinkedList;
  return bad_input(fmt::format(
      "raster mode '{}' is unknown: use 'compute' (tiles in compute passes, the default) or 'ppll' "
      "(the per-pixel linked list, the reference)",
      text));
}

Status validate(const RenderSettings& s) {
  if (s.width == 0 || s.height == 0)
    return bad_input(fmt::format("render settings: width x height = {} x {}: both must be at least 1",
                                 s.width, s.height));
  if (s.k_nearest < 1 || s.k_nearest > kMaxK)
    return bad_input(fmt::format("render settings: k_nearest = {} must be in 1..{}", s.k_nearest, kMaxK));
  if (!(s.hair.opacity > 0.0f && s.hair.opacity <= 1.0f))
    return bad_input(fmt::format("render settings: hair.opacity = {} must be in (0, 1]", s.hair.opacity));
  if (!(s.hair.color_variation >= 0.0f && s.hair.color_variation < 1.0f))
    return bad_input(fmt::format("render settings: hair.color_variation = {} must be in [0, 1)",
                                 s.hair.color_variation));
  if (!(s.hair.primary_exponent > 0.0f) || !(s.hair.secondary_exponent > 0.0f))
    return bad_input("render settings: hair.primary_exponent and hair.secondary_exponent must be > 0");
  if (!(s.min_ribbon_width_px >= 0.5f && s.min_ribbon_width_px <= 16.0f))
    return bad_input(fmt::format("render settings: min_ribbon_width_px = {} must be in [0.5, 16]",
                                 s.min_ribbon_width_px));
  if (s.shadow.enabled) {
    if (s.shadow.map_size < 16 || s.shadow.map_size > 8192)
      return bad_input(fmt::format("render settings: shadow.map_size = {} must be in 16..8192",
                                   s.shadow.map_size));
    if (s.shadow.opacity_map_size < 16 || s.shadow.opacity_map_size > 4096)
      return bad_input(fmt::format("render settings: shadow.opacity_map_size = {} must be in 16..4096",
                                   s.shadow.opacity_map_size));
    if (!(s.shadow.self_bias_cm >= 0.0f) || !(s.shadow.absorption >= 0.0f) ||
        !std::isfinite(s.shadow.self_bias_cm) || !std::isfinite(s.shadow.absorption))
      return bad_input(fmt::format(
          "render settings: shadow.self_bias_cm = {} and shadow.absorption = {} must be numbers >= 0",
          s.shadow.self_bias_cm, s.shadow.absorption));
    if (s.shadow.pcf_radius > 4)
      return bad_input(fmt::format("render settings: shadow.pcf_radius = {} must be in 0..4",
                                   s.shadow.pcf_radius));
  }
  if (s.point_stride < 1 || s.point_stride > 64)
    return bad_input(fmt::format("render settings: point_stride = {} must be in 1..64", s.point_stride));
  if (!(s.strand_density >= 1.0f) || !std::isfinite(s.strand_density))
    return bad_input(fmt::format(
        "render settings: strand_density = {} must be a number >= 1 (fibres per drawn strand)",
        s.strand_density));
  if (s.shading_model != ShadingModel::KajiyaKay && s.shading_model != ShadingModel::Marschner)
    return bad_input(fmt::format("render settings: shading_model = {} is neither KajiyaKay (0) nor Marschner (1)",
                                 static_cast<std::uint32_t>(s.shading_model)));
  if (!(s.hair.marschner_roughness > 0.0f && s.hair.marschner_roughness <= 1.0f) ||
      !std::isfinite(s.hair.marschner_shift) || std::abs(s.hair.marschner_shift) > 0.5f)
    return bad_input(fmt::format(
        "render settings: hair.marschner_roughness = {} must be in (0, 1] and hair.marschner_shift "
        "= {} in [-0.5, 0.5] radians",
        s.hair.marschner_roughness, s.hair.marschner_shift));
  if (s.raster != RasterMode::Compute && s.raster != RasterMode::LinkedList)
    return bad_input(fmt::format("render settings: raster = {} is neither Compute (0) nor LinkedList (1)",
                                 static_cast<std::uint32_t>(s.raster)));
  if (!(s.exposure > 0.0f) || !std::isfinite(s.exposure))
    return bad_input(fmt::format("render settings: exposure = {} must be a positive number", s.exposure));
  if (!finite3(s.key.position) || !finite3(s.fill.position))
    return bad_input("render settings: light positions must be finite");
  return {};
}

Result<UniqueRenderPass> HairRenderer::Impl::make_render_pass(bool color,
                                                              VkImageLayout depth_initial,
                                                              VkImageLayout depth_subpass,
                                                              VkImageLayout depth_final,
                                                              bool load_depth) {
  std::vector<VkAttachmentDescription> atts;
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  if (color) {
    VkAttachmentDescription a{};
    a.format = kHeadColorFormat;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    a.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    atts.push_back(a);
  }
  VkAttachmentDescription d{};
  d.format = kDepthFormat;
  d.samples = VK_SAMPLE_COUNT_1_BIT;
  d.loadOp = load_depth ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  d.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  d.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  d.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  d.initialLayout = depth_initial;
  d.finalLayout = depth_final;
  atts.push_back(d);
  VkAttachmentReference depth_ref{static_cast<std::uint32_t>(atts.size() - 1), depth_subpass};

  VkSubpassDescription sub{};
  sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  sub.colorAttachmentCount = color ? 1 : 0;
  sub.pColorAttachments = color ? &color_ref : nullptr;
  sub.pDepthStencilAttachment = &depth_ref;

  // Full dependencies on both sides: every pass of a frame reads what the one before wrote
  // (shadow maps, head depth, list heads), and the next frame overwrites what this one read.
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT;
  deps[0].srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  deps[0].dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_ALL_GRAPHICS_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  deps[1].srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  deps[1].dstAccessMask = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;

  VkRenderPassCreateInfo rci{};
  rci.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  rci.attachmentCount = static_cast<std::uint32_t>(atts.size());
  rci.pAttachments = atts.data();
  rci.subpassCount = 1;
  rci.pSubpasses = &sub;
  rci.dependencyCount = 2;
  rci.pDependencies = deps;
  VkRenderPass rp = VK_NULL_HANDLE;
  VkResult r = vkCreateRenderPass(ctx.device, &rci, nullptr, &rp);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateRenderPass", r);
  return UniqueRenderPass(ctx.device, rp);
}

Result<UniquePipeline> HairRenderer::Impl::make_graphics_pipeline(const char* vert,
                                                                  const char* frag,
                                                                  bool vertex_input,
                                                                  bool depth_write,
                                                                  bool depth_bias,
                                                                  VkRenderPass rp) {
  auto vs = create_shader_module(ctx, vert);
  if (!vs) return vs.error();
  Result<UniqueShaderModule> fs = UniqueShaderModule();
  if (frag) {
    fs = create_shader_module(ctx, frag);
    if (!fs) return fs.error();
  }
  VkPipelineShaderStageCreateInfo stages[2]{};
  stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = *vs;
  stages[0].pName = "main";
  stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag ? fs->get() : VK_NULL_HANDLE;
  stages[1].pName = "main";

  VkVertexInputBindingDescription vb{0, sizeof(HeadVertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription va[2] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(HeadVertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(HeadVertex, normal)}};
  VkPipelineVertexInputStateCreateInfo vi{};
  vi.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  if (vertex_input) {
    vi.vertexBindingDescriptionCount = 1;
    vi.pVertexBindingDescriptions = &vb;
    vi.vertexAttributeDescriptionCount = 2;
    vi.pVertexAttributeDescriptions = va;
  }
  VkPipelineInputAssemblyStateCreateInfo ia{};
  ia.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{};
  vp.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{};
  rs.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;  // ribbons and heads of either winding
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  rs.depthBiasEnable = depth_bias ? VK_TRUE : VK_FALSE;
  rs.depthBiasSlopeFactor = depth_bias ? 1.5f : 0.0f;
  VkPipelineMultisampleStateCreateInfo ms{};
  ms.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{};
  ds.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  ds.depthTestEnable = VK_TRUE;
  ds.depthWriteEnable = depth_write ? VK_TRUE : VK_FALSE;
  ds.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState cba{};
  cba.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                       VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo cb{};
  cb.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  const bool has_color = rp == rp_head.get();
  cb.attachmentCount = has_color ? 1 : 0;
  cb.pAttachments = has_color ? &cba : nullptr;
  VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dy{};
  dy.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dy.dynamicStateCount = 2;
  dy.pDynamicStates = dyn;

  VkGraphicsPipelineCreateInfo gci{};
  gci.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  gci.stageCount = frag ? 2 : 1;
  gci.pStages = stages;
  gci.pVertexInputState = &vi;
  gci.pInputAssemblyState = &ia;
  gci.pViewportState = &vp;
  gci.pRasterizationState = &rs;
  gci.pMultisampleState = &ms;
  gci.pDepthStencilState = &ds;
  gci.pColorBlendState = &cb;
  gci.pDynamicState = &dy;
  gci.layout = layout;
  gci.renderPass = rp;
  VkPipeline p = VK_NULL_HANDLE;
  VkResult r = vkCreateGraphicsPipelines(ctx.device, VK_NULL_HANDLE, 1, &gci, nullptr, &p);
  if (r != VK_SUCCESS)
    return vulkan_error(fmt::format("vkCreateGraphicsPipelines for shaders/{}", vert), r);
  return UniquePipeline(ctx.device, p);
}

Status HairRenderer::Impl::init() {
  if (!ctx.queue_has_graphics)
    return internal_error(fmt::format(
        "the Vulkan device {} has no graphics queue: the hair renderer needs graphics and compute",
        ctx.device_name()));
  VkResult r;
  // Every binding visible to every stage: the same set serves the graphics passes and the
  // compute passes of both paths.
  constexpr VkDescriptorType kUbo = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  constexpr VkDescriptorType kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  constexpr VkDescriptorType kStorageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  VkDescriptorSetLayoutBinding bindings[COIF_BINDING_COUNT];
  auto bind = [&](std::uint32_t b, VkDescriptorType type) {
    bindings[b] = {b, type, 1, kAllStages, nullptr};
  };
  bind(COIF_BINDING_FRAME, kUbo);
  bind(COIF_BINDING_POINTS, kSsbo);
  bind(COIF_BINDING_POINT_INFO, kSsbo);
  bind(COIF_BINDING_POINT_COLOR, kSsbo);
  bind(COIF_BINDING_NODES, kSsbo);
  bind(COIF_BINDING_COUNTER, kSsbo);
  bind(COIF_BINDING_HEADS, kStorageImage);
  bind(COIF_BINDING_SHADOW_HEAD, kTex);
  bind(COIF_BINDING_OPACITY, kSsbo);
  bind(COIF_BINDING_HEAD_COLOR, kTex);
  bind(COIF_BINDING_OUT_COLOR, kSsbo);
  bind(COIF_BINDING_OUT_AOV, kSsbo);
  bind(COIF_BINDING_PROJECTED, kSsbo);
  bind(COIF_BINDING_POINT_SHADE, kSsbo);
  bind(COIF_BINDING_TILE_COUNT, kSsbo);
  bind(COIF_BINDING_TILE_OFFSET, kSsbo);
  bind(COIF_BINDING_TILE_LIST, kSsbo);
  bind(COIF_BINDING_HEAD_DEPTH, kTex);
  VkDescriptorSetLayoutCreateInfo lci{};
  lci.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
  lci.bindingCount = COIF_BINDING_COUNT;
  lci.pBindings = bindings;
  VkDescriptorSetLayout sl = VK_NULL_HANDLE;
  r = vkCreateDescriptorSetLayout(ctx.device, &lci, nullptr, &sl);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateDescriptorSetLayout", r);
  set_layout = UniqueDescriptorSetLayout(ctx.device, sl);

  // Two sets: the view's and the key light's (see set_light).
  std::uint32_t counts[4] = {};
  for (const auto& b : bindings)
    ++counts[b.descriptorType == kUbo ? 0 : b.descriptorType == kSsbo ? 1 : b.descriptorType == kTex ? 2 : 3];
  const VkDescriptorPoolSize sizes[] = {{kUbo, 2 * counts[0]},
                                        {kSsbo, 2 * counts[1]},
                                        {kTex, 2 * counts[2]},
                                        {kStorageImage, 2 * counts[3]}};
  VkDescriptorPoolCreateInfo pci{};
  pci.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
  pci.maxSets = 2;
  pci.poolSizeCount = 4;
  pci.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  r = vkCreateDescriptorPool(ctx.device, &pci, nullptr, &pool);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateDescriptorPool", r);
  descriptor_pool = UniqueDescriptorPool(ctx.device, pool);
  VkDescriptorSetAllocateInfo ai{};
  ai.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
  ai.descriptorPool = pool;
  const VkDescriptorSetLayout two[2] = {sl, sl};
  ai.descriptorSetCount = 2;
  ai.pSetLayouts = two;
  VkDescriptorSet sets[2] = {};
  r = vkAllocateDescriptorSets(ctx.device, &ai, sets);
  if (r != VK_SUCCESS) return vulkan_error("vkAllocateDescriptorSets", r);
  set = sets[0];
  set_light = sets[1];

  VkPushConstantRange range{kAllStages, 0, 16};
  VkPipelineLayoutCreateInfo plci{};
  plci.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  plci.setLayoutCount = 1;
  plci.pSetLayouts = &sl;
  plci.pushConstantRangeCount = 1;
  plci.pPushConstantRanges = &range;
  VkPipelineLayout pl = VK_NULL_HANDLE;
  r = vkCreatePipelineLayout(ctx.device, &plci, nullptr, &pl);
  if (r != VK_SUCCESS) return vulkan_error("vkCreatePipelineLayout", r);
  layout = UniquePipelineLayout(ctx.device, pl);

  auto depth_rp = make_render_pass(false, VK_IMAGE_LAYOUT_UNDEFINED,
                                   VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                   VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false);
  if (!depth_rp) return depth_rp.error();
  rp_depth = std::move(*depth_rp);
  auto head_rp = make_render_pass(true, VK_IMAGE_LAYOUT_UNDEFINED,
                                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, false);
  if (!head_rp) return head_rp.error();
  rp_head = std::move(*head_rp);
  auto hair_rp = make_render_pass(false, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL,
                                  VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, true);
  if (!hair_rp) return hair_rp.error();
  rp_hair = std::move(*hair_rp);

  auto p0 = make_graphics_pipeline("head.vert", nullptr, true, true, true, rp_depth);
  if (!p0) return p0.error();
  pipe_shadow_head = std::move(*p0);
  auto p2 = make_graphics_pipeline("head.vert", "head.frag", true, true, false, rp_head);
  if (!p2) return p2.error();
  pipe_head = std::move(*p2);
  auto p3 = make_graphics_pipeline("hair.vert", "hair_fill.frag", false, false, false, rp_hair);
  if (!p3) return p3.error();
  pipe_hair = std::move(*p3);

  VkSamplerCreateInfo sci{};
  sci.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  sci.magFilter = VK_FILTER_NEAREST;
  sci.minFilter = VK_FILTER_NEAREST;
  sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  sci.addressModeU = sci.addressModeV = sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  sci.maxLod = 0.0f;
  VkSampler smp = VK_NULL_HANDLE;
  r = vkCreateSampler(ctx.device, &sci, nullptr, &smp);
  if (r != VK_SUCCESS) return vulkan_error("vkCreateSampler", r);
  sampler = UniqueSampler(ctx.device, smp);

  if (ctx.timestamp_valid_bits > 0) {
    auto ts = create_timestamp_queries(ctx, kTimestampCount);
    if (ts) {
      timestamps = std::move(*ts);
      has_timestamps = true;
    }
  }
  COIF_TRY(init_compute());
  return ensure_buffer(ubo, sizeof(FrameConstants), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                       MemoryUse::Upload);
}

Status HairRenderer::Impl::ensure_resolve(std::uint32_t k) {
  if (pipe_resolve && resolve_k == k) return {};
  pipe_resolve.reset();
  auto made = make_compute_pipeline("hair_resolve.comp", &k);
  if (!made) return made.error();
  pipe_resolve = std::move(*made);
  resolve_k = k;
  return {};
}

Status HairRenderer::Impl::ensure_buffer(Buffer& b, VkDeviceSize bytes, VkBufferUsageFlags usage,
                                         MemoryUse use) {
  bytes = std::max<VkDeviceSize>(bytes, 256);
  if (b.buffer && b.size >= bytes) return {};
  b = Buffer{};  // the device is idle between frames
  auto nb = create_buffer(ctx, bytes, usage, use);
  if (!nb) return nb.error();
  b = std::move(*nb);
  return {};
}

Status HairRenderer::Impl::ensure_targets(std::uint32_t w, std::uint32_t h, std::uint32_t s) {
  // The resolve writes the whole image to one storage buffer of float RGBA: say so before any
  // allocation fails with a buffer-level message (about 8.4 million pixels on lavapipe: 3840 x
  // 2160 fits, 4096 x 2160 does not).
  const VkDeviceSize range = ctx.properties.limits.maxStorageBufferRange;
  if (VkDeviceSize(w) * h * kOutColorBytes > range) {
    const auto most = static_cast<std::uint64_t>(range / kOutColorBytes);
    const auto side = static_cast<std::uint64_t>(std::sqrt(double(most)));
    return bad_input(fmt::format(
        "render: a {} x {} image needs {:.0f} MiB for its colour buffer, more than {} allows in "
        "one buffer ({:.0f} MiB): at most {} pixels here (e.g. {} x {}); lower the width and height",
        w, h, double(VkDeviceSize(w) * h * kOutColorBytes) / (1 << 20), ctx.device_name(),
        double(range) / (1 << 20), most, side, side));
  }
  auto framebuffer = [&](VkRenderPass rp, std::initializer_list<VkImageView> views,
                         std::uint32_t fw, std::uint32_t fh) -> Result<UniqueFramebuffer> {
    std::vector<VkImageView> v(views);
    VkFramebufferCreateInfo fci{};
    fci.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    fci.renderPass = rp;
    fci.attachmentCount = static_cast<std::uint32_t>(v.size());
    fci.pAttachments = v.data();
    fci.width = fw;
    fci.height = fh;
    fci.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    VkResult r = vkCreateFramebuffer(ctx.device, &fci, nullptr, &fb);
    if (r != VK_SUCCESS) return vulkan_error("vkCreateFramebuffer", r);
    return UniqueFramebuffer(ctx.device, fb);
  };
  if (s != shadow_size) {
    fb_shadow_head.reset();
    const VkImageUsageFlags u =
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    auto a = create_image_2d(ctx, s, s, kDepthFormat, u);
    if (!a) return a.error();
    shadow_head = std::move(*a);
    auto fa = framebuffer(rp_depth, {shadow_head.view.get()}, s, s);
    if (!fa) return fa.error();
    fb_shadow_head = std::move(*fa);
    shadow_size = s;
  }
  if (w != width || h != height) {
    fb_head.reset();
    fb_hair.reset();
    auto c = create_image_2d(ctx, w, h, kHeadColorFormat,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    if (!c) return c.error();
    // Sampled by the compute rasteriser, which tests the hair against the head itself.
    auto d = create_image_2d(ctx, w, h, kDepthFormat,
                             VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    if (!d) return d.error();
    auto hp = create_image_2d(ctx, w, h, VK_FORMAT_R32_UINT,
                              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    if (!hp) return hp.error();
    head_color = std::move(*c);
    head_depth = std::move(*d);
    heads = std::move(*hp);
    auto fh = framebuffer(rp_head, {head_color.view.get(), head_depth.view.get()}, w, h);
    if (!fh) return fh.error();
    auto fr = framebuffer(rp_hair, {head_depth.view.get()}, w, h);
    if (!fr) return fr.error();
    fb_head = std::move(*fh);
    fb_hair = std::move(*fr);
    width = w;
    height = h;
  }
  const VkDeviceSize pixels = VkDeviceSize(w) * h;
  const VkBufferUsageFlags out_usage =
      VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  COIF_TRY(ensure_buffer(out_color, pixels * kOutColorBytes, out_usage, MemoryUse::DeviceLocal));
  COIF_TRY(ensure_buffer(out_aov, pixels * 8, out_usage, MemoryUse::DeviceLocal));
  return ensure_buffer(counter, 16,
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                       MemoryUse::DeviceLocal);
}

void HairRenderer::Impl::write_descriptors() {
  for (const VkDescriptorSet target : {set, set_light}) {
    const TileBins& bins = target == set ? view_bins : light_bins;
    VkDescriptorBufferInfo buffers[COIF_BINDING_COUNT]{};
    VkDescriptorImageInfo images[COIF_BINDING_COUNT]{};
    VkWriteDescriptorSet writes[COIF_BINDING_COUNT]{};
    auto buf = [&](std::uint32_t b, const Buffer& buffer, VkDescriptorType type) {
      buffers[b] = {buffer.buffer, 0, VK_WHOLE_SIZE};
      writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, target, b, 0, 1, type, nullptr,
                   &buffers[b], nullptr};
    };
    auto img = [&](std::uint32_t b, const Image2D& image, VkImageLayout il, VkDescriptorType type) {
      images[b] = {type == VK_DESCRIPTOR_TYPE_STORAGE_IMAGE ? VK_NULL_HANDLE : sampler.get(),
                   image.view, il};
      writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, target, b, 0, 1, type, &images[b],
                   nullptr, nullptr};
    };
    constexpr VkDescriptorType kSsbo = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    constexpr VkDescriptorType kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    buf(COIF_BINDING_FRAME, ubo, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
    buf(COIF_BINDING_POINTS, points, kSsbo);
    buf(COIF_BINDING_POINT_INFO, point_info, kSsbo);
    buf(COIF_BINDING_POINT_COLOR, point_color, kSsbo);
    buf(COIF_BINDING_NODES, nodes, kSsbo);
    buf(COIF_BINDING_COUNTER, counter, kSsbo);
    img(COIF_BINDING_HEADS, heads, VK_IMAGE_LAYOUT_GENERAL, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
    img(COIF_BINDING_SHADOW_HEAD, shadow_head, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kTex);
    buf(COIF_BINDING_OPACITY, opacity, kSsbo);
    img(COIF_BINDING_HEAD_COLOR, head_color, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kTex);
    buf(COIF_BINDING_OUT_COLOR, out_color, kSsbo);
    buf(COIF_BINDING_OUT_AOV, out_aov, kSsbo);
    buf(COIF_BINDING_PROJECTED, bins.projected, kSsbo);
    buf(COIF_BINDING_POINT_SHADE, point_shade, kSsbo);
    buf(COIF_BINDING_TILE_COUNT, bins.tile_count, kSsbo);
    buf(COIF_BINDING_TILE_OFFSET, bins.tile_offset, kSsbo);
    buf(COIF_BINDING_TILE_LIST, bins.tile_list, kSsbo);
    img(COIF_BINDING_HEAD_DEPTH, head_depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL, kTex);
    vkUpdateDescriptorSets(ctx.device, COIF_BINDING_COUNT, writes, 0, nullptr);
  }
}

namespace {

CameraGPU camera_constants(const Camera& cam, float aspect, float near_cm, float far_cm,
                           std::uint32_t w, std::uint32_t h, float min_width_px) {
  const glm::mat4 proj = projection_matrix(cam, aspect, near_cm, far_cm);
  CameraGPU g;
  g.view_proj = proj * view_matrix(cam);
  g.eye = glm::vec4(cam.eye, cam.projection == Projection::Orthographic ? 1.0f : 0.0f);
  g.forward = glm::vec4(forward(cam), 0.0f);
  g.viewport = {float(w), float(h), 1.0f / float(w), 1.0f / float(h)};
  g.lens = {near_cm, far_cm, std::abs(proj[1][1]), min_width_px};
  return g;
}

// Rows [y0, y1) of the w x h target (y1 == 0: all rows): the render area and the scissor, the
// viewport always the whole target so a band rasterises exactly the pixels the whole would.
void begin_pass(VkCommandBuffer cmd, VkRenderPass rp, VkFramebuffer fb, std::uint32_t w,
                std::uint32_t h, std::span<const VkClearValue> clears, std::uint32_t y0 = 0,
                std::uint32_t y1 = 0) {
  if (y1 == 0) y1 = h;
  VkRenderPassBeginInfo bi{};
  bi.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  bi.renderPass = rp;
  bi.framebuffer = fb;
  bi.renderArea = {{0, static_cast<std::int32_t>(y0)}, {w, y1 - y0}};
  bi.clearValueCount = static_cast<std::uint32_t>(clears.size());
  bi.pClearValues = clears.data();
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  VkViewport vp{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
  VkRect2D sc{{0, static_cast<std::int32_t>(y0)}, {w, y1 - y0}};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &sc);
}

}  // namespace

Result<Image> HairRenderer::Impl::render(const Scene& scene, const Camera& camera,
                                         const RenderSettings& settings) {
  COIF_TRY(validate(settings));
  COIF_TRY(validate(camera));

  // ---- Scene arrays for the GPU ----
  Bounds bounds;
  std::vector<glm::vec4> pts;
  std::vector<std::uint32_t> info;
  std::vector<glm::vec4> cols;
  std::vector<std::uint32_t> hair_idx;
  if (scene.strands) {
    const Strands& s = *scene.strands;
    COIF_TRY(validate(s, "scene strands"));
    if (s.point_count() >= (1ull << 31) || s.strand_count() >= (1ull << 30))
      return bad_input(fmt::format(
          "scene strands: {} strands with {} points exceed the renderer's limits (2^30 strands, "
          "2^31 points): render fewer strands",
          s.strand_count(), s.point_count()));
    // The strands drawn, in order; a subset is packed densely (point q below), while the
    // strand index in point_info stays the original one.
    const bool all = scene.strand_subset.empty();
    const std::size_t drawn = all ? s.strand_count() : scene.strand_subset.size();
    const std::uint32_t stride = settings.point_stride;
    // Points of strand i drawn with the stride: 0, stride, 2 stride, ... and the tip.
    auto kept_points = [&](std::size_t i) -> std::size_t {
      const std::size_t n = s.points_in(i);
      return (n - 2) / stride + 2;
    };
    std::size_t drawn_points = all && stride == 1 ? s.point_count() : 0;
    if (all && stride > 1)
      for (std::size_t i = 0; i < drawn; ++i) drawn_points += kept_points(i);
    if (!all) {
      std::vector<bool> seen(s.strand_count(), false);
      for (std::size_t k = 0; k < drawn; ++k) {
        const std::uint32_t i = scene.strand_subset[k];
        if (i >= s.strand_count())
          return bad_input(fmt::format(
              "scene strand_subset: entry {} is strand {} but there are {} strands: pass indices "
              "from lod_subset() of these strands",
              k, i, s.strand_count()));
        if (seen[i])
          return bad_input(fmt::format("scene strand_subset: strand {} appears twice (entry {})", i, k));
        seen[i] = true;
        drawn_points += kept_points(i);
      }
    }
    pts.resize(drawn_points);
    info.resize(drawn_points);
    if (!s.color.empty()) cols.resize(drawn_points);
    hair_idx.reserve((drawn_points - drawn) * 6);
    std::uint32_t q = 0;
    for (std::size_t k = 0; k < drawn; ++k) {
      const std::size_t i = all ? k : scene.strand_subset[k];
      const std::uint32_t b = s.offsets[i], e = s.offsets[i + 1];
      for (std::uint32_t p = b; p < e; ++q) {
        pts[q] = glm::vec4(s.positions[p], s.radius[p]);
        info[q] = static_cast<std::uint32_t>(i) << 2 | (p == b ? 1u : 0u) | (p + 1 == e ? 2u : 0u);
        if (!cols.empty()) cols[q] = glm::vec4(s.color[p], 1.0f);
        const std::uint32_t next = p + 1 == e ? e : std::min(p + stride, e - 1);
        if (p + 1 < e) {
          // Provoking (first) vertex of both triangles is a vertex of point q, so the flat
          // segment id is q.
          const std::uint32_t v = 2 * q;
          hair_idx.insert(hair_idx.end(), {v, v + 1, v + 2, v + 1, v + 3, v + 2});
        }
        p = next;
      }
    }
    // Bounds (and so the light's frustum and the depth range) from all strands, so a subset
    // is framed and shadowed exactly as the whole groom.
    for (const glm::vec3& p : s.positions) bounds.add(p);
  }
  const std::size_t nv = scene.head_positions.size();
  if (scene.head_indices.size() % 3 != 0)
    return bad_input(fmt::format("scene head: {} indices is not a multiple of 3 (one triple per triangle)",
                                 scene.head_indices.size()));
  if (!scene.head_normals.empty() && scene.head_normals.size() != nv)
    return bad_input(fmt::format("scene head: {} normals for {} positions: give one per vertex or none",
                                 scene.head_normals.size(), nv));
  for (std::size_t i = 0; i < scene.head_indices.size(); ++i)
    if (scene.head_indices[i] >= nv)
      return bad_input(fmt::format("scene head: index {} (entry {}) is out of range for {} vertices",
                                   scene.head_indices[i], i, nv));
  std::vector<HeadVertex> head_verts(nv);
  for (std::size_t i = 0; i < nv; ++i) {
    if (!finite3(scene.head_positions[i]))
      return bad_input(fmt::format("scene head: vertex {} is not a finite number", i));
    head_verts[i].position = scene.head_positions[i];
    head_verts[i].normal = scene.head_normals.empty() ? glm::vec3(0.0f) : scene.head_normals[i];
  }
  if (scene.head_normals.empty()) {
    // Area-weighted vertex normals (the cross product's length is twice the area).
    for (std::size_t t = 0; t + 2 < scene.head_indices.size(); t += 3) {
      const std::uint32_t a = scene.head_indices[t], b = scene.head_indices[t + 1],
                          c = scene.head_indices[t + 2];
      const glm::vec3 n = glm::cross(head_verts[b].position - head_verts[a].position,
                                     head_verts[c].position - head_verts[a].position);
      head_verts[a].normal += n;
      head_verts[b].normal += n;
      head_verts[c].normal += n;
    }
    for (auto& v : head_verts) {
      const float l = glm::length(v.normal);
      v.normal = l > 0.0f ? v.normal / l : glm::vec3(0.0f, 1.0f, 0.0f);
    }
  }
  if (!scene.head_indices.empty())
    for (const std::uint32_t i : scene.head_indices) bounds.add(head_verts[i].position);
  const bool has_hair = !hair_idx.empty();
  const bool has_head = !scene.head_indices.empty();

  const glm::vec3 centre = bounds.empty() ? glm::vec3(0.0f) : 0.5f * (bounds.lo + bounds.hi);
  const float radius =
      bounds.empty() ? 1.0f : std::max(0.5f * glm::length(bounds.hi - bounds.lo), 1e-2f) * 1.02f;

  // ---- Cameras ----
  const std::uint32_t W = settings.width, H = settings.height;
  const float aspect = float(W) / float(H);
  float near_cm, far_cm;
  {
    const float along = glm::dot(centre - camera.eye, forward(camera));
    if (camera.near_cm) {
      near_cm = *camera.near_cm;
      far_cm = *camera.far_cm;
    } else if (camera.projection == Projection::Perspective) {
      far_cm = std::max(along + radius, radius * 1e-2f);
      near_cm = std::max(along - radius, far_cm * 1e-4f);
    } else {
      near_cm = along - radius;
      far_cm = along + radius;
    }
  }
  glm::vec3 light_dir = settings.key.position - centre;
  light_dir = glm::length(light_dir) > 1e-6f ? glm::normalize(light_dir) : glm::vec3(0, 1, 0);
  Camera light;
  light.projection = Projection::Orthographic;
  light.target = centre;
  light.eye = centre + light_dir * (2.0f * radius);
  light.up = std::abs(light_dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  light.ortho_half_height = radius;
  const std::uint32_t S = settings.shadow.enabled ? settings.shadow.map_size : 16;
  const std::uint32_t O = settings.shadow.enabled ? settings.shadow.opacity_map_size : 16;

  FrameConstants fc{};
  // The light camera's viewport is the opacity map (the head's depth map only uses its matrix).
  // A thinned groom (strand_density > 1) counts each fibre that many times there, and is drawn
  // that much wider (up to 8 texels, less coverage each) so it covers about the same texels.
  fc.cam[0] = camera_constants(light, 1.0f, radius, 3.0f * radius, O, O,
                               std::clamp(settings.strand_density, 1.0f, 8.0f));
  fc.cam[1] = camera_constants(camera, aspect, near_cm, far_cm, W, H, settings.min_ribbon_width_px);
  fc.key_pos = glm::vec4(settings.key.position, 1.0f);
  fc.key_color = glm::vec4(settings.key.color * settings.key.intensity, 0.0f);
  fc.fill_pos = glm::vec4(settings.fill.position, 1.0f);
  fc.fill_color = glm::vec4(settings.fill.color * settings.fill.intensity, 0.0f);
  fc.ambient = glm::vec4(settings.ambient, 0.0f);
  const HairShading& hs = settings.hair;
  fc.hair_color = glm::vec4(hs.base_color, hs.opacity);
  fc.spec1 = glm::vec4(hs.primary_specular, hs.primary_exponent);
  fc.spec2 = glm::vec4(hs.secondary_specular, hs.secondary_exponent);
  fc.hair_params = {hs.primary_shift, hs.secondary_shift, hs.diffuse, hs.color_variation};
  fc.skin = glm::vec4(settings.skin_color, settings.head_holdout ? 1.0f : 0.0f);
  fc.shadow = {settings.shadow.self_bias_cm, settings.shadow.absorption, 2.0f * radius,
               settings.shadow.enabled ? 1.0f : 0.0f};
  fc.shadow_params = {settings.shadow.head_bias_cm, float(S), float(settings.shadow.pcf_radius), float(O)};
  fc.model = {settings.strand_density, static_cast<float>(static_cast<std::uint32_t>(settings.shading_model)),
              hs.marschner_roughness, hs.marschner_shift};

  // ---- Resources ----
  const bool compute = settings.raster == RasterMode::Compute;
  COIF_TRY(compute ? ensure_raster(settings.k_nearest) : ensure_resolve(settings.k_nearest));
  COIF_TRY(ensure_targets(W, H, S));
  // The bins' lists start from the last frame's need (or about 3 tiles a segment) and grow when
  // a frame needs more; the view's are only used by the compute path.
  const std::uint32_t max_pairs = static_cast<std::uint32_t>(
      std::min<VkDeviceSize>(ctx.properties.limits.maxStorageBufferRange / 4, 0xfffffff0u));
  const std::uint32_t segments = static_cast<std::uint32_t>(hair_idx.size() / 6);
  auto first_pairs = [&](const TileBins& b) {
    return std::min(std::max(b.list_capacity, segments * 3 + 1024), max_pairs);
  };
  COIF_TRY(ensure_compute_buffers(pts.size(), O));
  COIF_TRY(ensure_bins(light_bins, O, O, pts.size(), first_pairs(light_bins)));
  COIF_TRY(ensure_bins(view_bins, W, H, pts.size(), compute ? first_pairs(view_bins) : 64));
  const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  auto upload_vector = [&](Buffer& b, const auto& v, VkBufferUsageFlags usage) -> Status {
    const VkDeviceSize bytes = v.size() * sizeof(v[0]);
    COIF_TRY(ensure_buffer(b, bytes, usage, MemoryUse::DeviceLocal));
    return upload(ctx, b, std::as_bytes(std::span(v)));
  };
  COIF_TRY(upload_vector(points, pts, storage));
  COIF_TRY(upload_vector(point_info, info, storage));
  COIF_TRY(upload_vector(point_color, cols, storage));
  COIF_TRY(upload_vector(hair_indices, hair_idx,
                         VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT));
  COIF_TRY(upload_vector(head_vertices, head_verts,
                         VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT));
  COIF_TRY(upload_vector(head_indices, std::vector<std::uint32_t>(scene.head_indices.begin(),
                                                                  scene.head_indices.end()),
                         VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT));

  const VkDeviceSize max_bytes =
      std::min<VkDeviceSize>(settings.max_node_bytes ? settings.max_node_bytes
                                                     : ctx.properties.limits.maxStorageBufferRange,
                             ctx.properties.limits.maxStorageBufferRange);
  const std::uint32_t max_nodes =
      static_cast<std::uint32_t>(std::min<VkDeviceSize>(max_bytes / kNodeBytes, 0xfffffff0u));
  if (max_nodes == 0)
    return bad_input(fmt::format("render settings: max_node_bytes = {} holds no {}-byte node",
                                 settings.max_node_bytes, kNodeBytes));
  std::uint32_t capacity = settings.initial_node_capacity
                               ? settings.initial_node_capacity
                               : static_cast<std::uint32_t>(std::min<VkDeviceSize>(VkDeviceSize(W) * H * 4, max_nodes));
  capacity = std::min(std::max(capacity, node_capacity), max_nodes);

  Image out;
  out.width = W;
  out.height = H;
  const std::uint32_t head_index_count = static_cast<std::uint32_t>(scene.head_indices.size());
  const std::uint32_t hair_index_count = static_cast<std::uint32_t>(hair_idx.size());
  const std::uint32_t point_count = static_cast<std::uint32_t>(pts.size());
  auto push = [&](VkCommandBuffer cmd, std::uint32_t which, std::uint32_t y0 = 0,
                  std::uint32_t y1 = 0) {
    const std::uint32_t pc[4] = {which, y0, y1, 0};
    vkCmdPushConstants(cmd, layout, kAllStages, 0, sizeof pc, pc);
  };
  auto draw_head = [&](VkCommandBuffer cmd) {
    const VkDeviceSize zero = 0;
    const VkBuffer vb = head_vertices.buffer;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
    vkCmdBindIndexBuffer(cmd, head_indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, head_index_count, 1, 0, 0, 0);
  };
  auto draw_hair = [&](VkCommandBuffer cmd) {
    vkCmdBindIndexBuffer(cmd, hair_indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, hair_index_count, 1, 0, 0, 0);
  };
  // In bands, the fill pass draws only the segments whose ribbons reach the band (else every
  // band would pay for every segment's vertices and triangle setup, most of lavapipe's cost).
  std::uint32_t band_index_count = 0;
  bool use_band_indices = false;
  auto draw_hair_fill = [&](VkCommandBuffer cmd) {
    if (!use_band_indices) return draw_hair(cmd);
    if (band_index_count == 0) return;
    vkCmdBindIndexBuffer(cmd, band_indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, band_index_count, 1, 0, 0, 0);
  };
  auto stamp = [&](VkCommandBuffer cmd, std::uint32_t i,
                   VkPipelineStageFlagBits stage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT) {
    if (has_timestamps) record_timestamp(cmd, timestamps, i, stage);
  };
  auto begin_frame = [&](VkCommandBuffer cmd) {
    // Everything the previous submission (or an upload) wrote or read is done before this one.
    record_barrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_ACCESS_MEMORY_WRITE_BIT,
                   VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                   VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT);
    if (has_timestamps) record_reset(cmd, timestamps);
    stamp(cmd, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
  };
  // Passes 1 and 2: the shadow maps and the opaque head; their images stay valid for every band.
  auto record_shadow_and_head = [&](VkCommandBuffer cmd) {
    VkClearValue depth_clear{};
    depth_clear.depthStencil = {1.0f, 0};
    // Shadow maps from the key light (cleared to "nothing" when shadows are off).
    begin_pass(cmd, rp_depth, fb_shadow_head, S, S, {&depth_clear, 1});
    if (settings.shadow.enabled && has_head) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipe_shadow_head);
      push(cmd, 0);
      draw_head(cmd);
    }
    vkCmdEndRenderPass(cmd);
    if (settings.shadow.enabled && has_hair) {
      record_bins(cmd, 0, point_count);
      record_opacity_map(cmd);
      record_bin_totals(cmd, true, false);
    } else {
      // No fibre on any light ray (the first depth NaN: nothing in front of anything).
      vkCmdFillBuffer(cmd, opacity.buffer, 0, VK_WHOLE_SIZE, 0xffffffffu);
      record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_ACCESS_SHADER_READ_BIT);
    }
    stamp(cmd, 1);
    VkClearValue head_clears[2]{};
    head_clears[0].color = {{settings.background.r, settings.background.g, settings.background.b,
                             settings.background.a}};
    head_clears[1].depthStencil = {1.0f, 0};
    begin_pass(cmd, rp_head, fb_head, W, H, head_clears);
    if (has_head) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipe_head);
      push(cmd, 1);
      draw_head(cmd);
    }
    vkCmdEndRenderPass(cmd);
    stamp(cmd, 2);
  };
  // Passes 3 and 4 for the rows [y0, y1): empty lists, the hair fragments (scissored to the
  // band), and the resolve of the band's rows.
  auto record_band = [&](VkCommandBuffer cmd, std::uint32_t y0, std::uint32_t y1) {
    record_image_barrier(cmd, heads, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
                         VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_ACCESS_MEMORY_WRITE_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkClearColorValue empty{};
    empty.uint32[0] = 0xffffffffu;
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, heads.image, VK_IMAGE_LAYOUT_GENERAL, &empty, 1, &range);
    vkCmdFillBuffer(cmd, counter.buffer, 0, 4, 0);  // [1], [2]: the bins' totals
    record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                   VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    begin_pass(cmd, rp_hair, fb_hair, W, H, {}, y0, y1);
    if (has_hair) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipe_hair);
      push(cmd, 1);
      draw_hair_fill(cmd);
    }
    vkCmdEndRenderPass(cmd);
    stamp(cmd, 3);
    record_barrier(cmd, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                   VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipe_resolve);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
    push(cmd, 1, y0, y1);
    vkCmdDispatch(cmd, group_count(W, 8), group_count(y1 - y0, 8), 1);
    stamp(cmd, 4);
    record_barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                   VK_ACCESS_SHADER_WRITE_BIT,
                   VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_HOST_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT);
  };
  auto use_pool = [&](std::uint32_t nodes_wanted) -> Status {
    COIF_TRY(ensure_buffer(nodes, VkDeviceSize(nodes_wanted) * kNodeBytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::DeviceLocal));
    node_capacity = nodes_wanted;
    fc.counts = {nodes_wanted, cols.empty() ? 0u : 1u, point_count,
                 settings.per_point_shading ? 1u : 0u};
    // The previous submission has finished (every submit waits), so the host may write.
    std::memcpy(ubo.mapped, &fc, sizeof fc);
    write_descriptors();
    return {};
  };
  // counter[0]: the linked list's nodes; [1], [2]: the light's and the view's (tile, segment)
  // pairs.
  std::array<std::uint32_t, 4> counts{};
  auto read_count = [&]() -> Result<std::uint32_t> {
    COIF_TRY(download(ctx, counter, std::as_writable_bytes(std::span(counts))));
    out.stats.light_pairs = counts[1];
    out.stats.view_pairs = counts[2];
    return counts[0];
  };
  // Grows a camera's bins when the frame needed more pairs than its list holds; true when the
  // frame must be rendered again.
  auto grow_bins = [&](TileBins& bins, std::uint32_t needed, std::uint32_t w,
                       std::uint32_t h) -> Result<bool> {
    if (needed <= bins.list_capacity || bins.list_capacity >= max_pairs) return false;
    const std::uint64_t grown = std::min<std::uint64_t>(std::uint64_t(needed) + needed / 4 + 1024, max_pairs);
    log::debug("hair renderer: {} tile pairs overflowed a list of {}; growing to {}", needed,
               bins.list_capacity, grown);
    COIF_TRY(ensure_bins(bins, w, h, pts.size(), static_cast<std::uint32_t>(grown)));
    return true;
  };
  auto pass_times = [&]() -> std::vector<double> {
    if (!has_timestamps) return {};
    auto t = read_timestamps_ns(ctx, timestamps);
    return t && t->size() == kTimestampCount ? *t : std::vector<double>{};
  };

  std::uint32_t needed = 0;
  std::uint32_t attempts = 0;
  std::vector<double> t;
  if (compute) {
    // The whole frame in one submission, again with longer lists while a list overflowed.
    for (;;) {
      COIF_TRY(use_pool(1));
      COIF_TRY(submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
        begin_frame(cmd);
        record_shadow_and_head(cmd);
        if (has_hair) {
          record_bins(cmd, 1, point_count);
        } else {  // every tile empty
          vkCmdFillBuffer(cmd, view_bins.tile_offset.buffer, 0, VK_WHOLE_SIZE, 0);
          record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
        }
        stamp(cmd, 3);
        record_raster(cmd);
        stamp(cmd, 4);
        if (has_hair) record_bin_totals(cmd, false, true);
      }));
      ++attempts;
      COIF_TRY(read_count());
      t = pass_times();
      auto light_grew = grow_bins(light_bins, counts[1], O, O);
      if (!light_grew) return light_grew.error();
      auto view_grew = grow_bins(view_bins, counts[2], W, H);
      if (!view_grew) return view_grew.error();
      if (!*light_grew && !*view_grew) break;
    }
    const std::uint64_t lost = std::uint64_t(counts[1] > light_bins.list_capacity ? counts[1] - light_bins.list_capacity : 0) +
                               (counts[2] > view_bins.list_capacity ? counts[2] - view_bins.list_capacity : 0);
    if (lost > 0) {
      out.stats.dropped_fragments = static_cast<std::uint32_t>(std::min<std::uint64_t>(lost, 0xffffffffu));
      log::warning(
          "hair renderer: the frame needs {} (tile, segment) pairs for the view and {} for the key "
          "light, more than one buffer of {} holds ({} entries); {} segments were left out of "
          "tiles: render fewer strands or a smaller image",
          counts[2], counts[1], ctx.device_name(), max_pairs, lost);
    }
  }
  // Whole frame in one submission, growing the pool (and rendering again) while it can.
  const bool start_banded = !compute && last_fragments > max_nodes && last_width == W && last_height == H;
  if (start_banded) needed = last_fragments;
  for (; !start_banded && !compute;) {
    COIF_TRY(use_pool(capacity));
    COIF_TRY(submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
      begin_frame(cmd);
      record_shadow_and_head(cmd);
      record_band(cmd, 0, H);
    }));
    ++attempts;
    auto count = read_count();
    if (!count) return count.error();
    needed = *count;
    t = pass_times();
    auto light_grew = grow_bins(light_bins, counts[1], O, O);
    if (!light_grew) return light_grew.error();
    if (*light_grew) continue;
    if (needed <= capacity || capacity >= max_nodes) break;
    if (needed > max_nodes) break;  // no pool holds it: bands below
    // Grow with a quarter of headroom so a slightly busier next frame fits too.
    const std::uint64_t grown = std::uint64_t(needed) + needed / 4 + 1024;
    log::debug("hair renderer: {} fragments overflowed a pool of {} nodes; growing to {}", needed,
               capacity, std::min<std::uint64_t>(grown, max_nodes));
    capacity = static_cast<std::uint32_t>(std::min<std::uint64_t>(grown, max_nodes));
  }
  out.stats.fragments = needed;
  if (t.size() == kTimestampCount) {
    out.stats.shadow_ms = (t[1] - t[0]) * 1e-6;
    out.stats.head_ms = (t[2] - t[1]) * 1e-6;
    out.stats.hair_fill_ms = (t[3] - t[2]) * 1e-6;
    out.stats.resolve_ms = (t[4] - t[3]) * 1e-6;
  }

  if (!compute && (needed > capacity || start_banded)) {
    // Even the largest pool cannot hold the frame: draw and resolve it in horizontal bands,
    // each with the whole pool. The head and shadow images of the first submission stay. Bands
    // start even in height, sized from the whole frame's count with headroom for the uneven
    // spread of hair over the rows; a band that still overflows is halved and drawn again.
    const std::uint64_t band_count = std::min<std::uint64_t>(
        H, (std::uint64_t(needed) * 3 / 2 + max_nodes - 1) / max_nodes);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> todo;  // [y0, y1), drawn from the back
    for (std::uint64_t b = band_count; b-- > 0;)
      todo.emplace_back(static_cast<std::uint32_t>(H * b / band_count),
                        static_cast<std::uint32_t>(H * (b + 1) / band_count));
    capacity = max_nodes;
    COIF_TRY(use_pool(capacity));
    // Rows each segment's ribbon can touch, from its end points in the view camera: the
    // ribbon is at most half its drawn width plus the edge margin either side of the centre
    // line (and a pixel of slack for rounding). A segment with an end behind the eye plane
    // reaches every row.
    std::vector<float> seg_lo(segments), seg_hi(segments);
    {
      const glm::mat4& vp = fc.cam[1].view_proj;
      const float p11 = fc.cam[1].lens.z, min_px = fc.cam[1].lens.w;
      auto rows = [&](std::uint32_t q, float& lo, float& hi) {
        const glm::vec4 c = vp * glm::vec4(glm::vec3(pts[q]), 1.0f);
        if (!(c.w > 1e-6f)) {
          lo = -std::numeric_limits<float>::infinity();
          hi = std::numeric_limits<float>::infinity();
          return;
        }
        const float y = (c.y / c.w * 0.5f + 0.5f) * float(H);
        const float half = 0.5f * std::max(2.0f * pts[q].w * 0.5f * float(H) * p11 / c.w, min_px) + 1.5f;
        lo = y - half;
        hi = y + half;
      };
      parallel_for(0, static_cast<std::int64_t>(segments), [&](std::int64_t k) {
        const std::uint32_t q = hair_idx[std::size_t(k) * 6] / 2;  // first point of the segment
        float lo0, hi0, lo1, hi1;
        rows(q, lo0, hi0);
        rows(q + 1, lo1, hi1);
        seg_lo[k] = std::min(lo0, lo1);
        seg_hi[k] = std::max(hi0, hi1);
      });
    }
    std::vector<std::uint32_t> band_idx;
    auto bin_band = [&](std::uint32_t y0, std::uint32_t y1) -> Status {
      band_idx.clear();
      for (std::size_t k = 0; k < segments; ++k)
        if (seg_hi[k] >= float(y0) && seg_lo[k] <= float(y1))
          band_idx.insert(band_idx.end(), hair_idx.begin() + k * 6, hair_idx.begin() + k * 6 + 6);
      band_index_count = static_cast<std::uint32_t>(band_idx.size());
      use_band_indices = true;
      if (band_idx.empty()) return {};
      COIF_TRY(ensure_buffer(band_indices, band_idx.size() * sizeof(std::uint32_t),
                             VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                             MemoryUse::DeviceLocal));
      return upload(ctx, band_indices, std::as_bytes(std::span(band_idx)));
    };
    out.stats.hair_fill_ms = out.stats.resolve_ms = 0.0;
    out.stats.bands = 0;
    out.stats.fragments = 0;
    std::uint32_t dropped = 0;
    bool scene_passes_done = !start_banded;
    while (!todo.empty()) {
      const auto [y0, y1] = todo.back();
      todo.pop_back();
      const bool with_scene_passes = !scene_passes_done;
      COIF_TRY(bin_band(y0, y1));
      COIF_TRY(submit_one_shot(ctx, [&](VkCommandBuffer cmd) {
        begin_frame(cmd);
        if (with_scene_passes) {
          record_shadow_and_head(cmd);
        } else {
          stamp(cmd, 1, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
          stamp(cmd, 2, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        }
        record_band(cmd, y0, y1);
      }));
      scene_passes_done = true;
      ++attempts;
      auto count = read_count();
      if (!count) return count.error();
      const std::vector<double> bt = pass_times();
      if (bt.size() == kTimestampCount) {
        if (with_scene_passes) {
          out.stats.shadow_ms = (bt[1] - bt[0]) * 1e-6;
          out.stats.head_ms = (bt[2] - bt[1]) * 1e-6;
        }
        out.stats.hair_fill_ms += (bt[3] - bt[2]) * 1e-6;
        out.stats.resolve_ms += (bt[4] - bt[3]) * 1e-6;
      }
      if (*count > capacity && y1 - y0 > 1) {
        const std::uint32_t mid = y0 + (y1 - y0) / 2;
        todo.emplace_back(mid, y1);
        todo.emplace_back(y0, mid);
        continue;
      }
      if (*count > capacity) dropped += *count - capacity;  // one row alone overflows
      out.stats.fragments += *count;
      ++out.stats.bands;
    }
    log::debug("hair renderer: {} fragments drawn in {} bands of at most {} nodes", out.stats.fragments,
               out.stats.bands, capacity);
    out.stats.dropped_fragments = dropped;
    if (dropped > 0)
      log::warning(
          "hair renderer: one image row has more hair fragments than the node pool holds ({} "
          "nodes, {} bytes, RenderSettings::max_node_bytes / maxStorageBufferRange of {}); {} "
          "fragments were left out: render fewer strands or raise max_node_bytes",
          capacity, VkDeviceSize(capacity) * kNodeBytes, ctx.device_name(), dropped);
  }
  out.stats.node_capacity = capacity;
  out.stats.attempts = attempts;
  last_fragments = out.stats.fragments;
  last_width = W;
  last_height = H;
  out.stats.total_ms = out.stats.shadow_ms + out.stats.head_ms + out.stats.hair_fill_ms +
                       out.stats.resolve_ms;
  const std::size_t pixels = std::size_t(W) * H;
  out.linear.resize(pixels * 4);
  COIF_TRY(download(ctx, out_color, std::as_writable_bytes(std::span(out.linear))));
  out.rgba.resize(pixels * 4);
  const SrgbEncoder& encode = srgb_encoder();
  parallel_for(0, static_cast<std::int64_t>(H), [&](std::int64_t y) {
    for (std::size_t i = std::size_t(y) * W; i < std::size_t(y + 1) * W; ++i) {
      for (int c = 0; c < 3; ++c) {
        const float v = out.linear[i * 4 + c] * settings.exposure;
        out.rgba[i * 4 + c] = encode(settings.tonemap ? aces(v) : std::clamp(v, 0.0f, 1.0f));
      }
      out.rgba[i * 4 + 3] = to_u8(out.linear[i * 4 + 3]);
    }
  });
  if (settings.orientation_aov) {
    out.orientation.resize(pixels * 2);
    COIF_TRY(download(ctx, out_aov, std::as_writable_bytes(std::span(out.orientation))));
  }
  return out;
}

HairRenderer::HairRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HairRenderer::HairRenderer(HairRenderer&&) noexcept = default;
HairRenderer& HairRenderer::operator=(HairRenderer&&) noexcept = default;
HairRenderer::~HairRenderer() = default;

Result<HairRenderer> HairRenderer::create(ContextOptions options) {
  options.required_features.fragmentStoresAndAtomics = VK_TRUE;
  auto ctx = create_vulkan_context(options);
  if (!ctx) return ctx.error();
  auto impl = std::make_unique<Impl>();
  impl->ctx = std::move(*ctx);
  COIF_TRY(impl->init());
  return HairRenderer(std::move(impl));
}

Result<Image> HairRenderer::render(const Scene& scene, const Camera& camera,
                                   const RenderSettings& settings) {
  return impl_->render(scene, camera, settings);
}

const VulkanContext& HairRenderer::context() const { return impl_->ctx; }

}  // namespace coif::render
