#include "coif/render/preview_renderer.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "coif/render/vulkan_buffer.h"
#include "coif/render/vulkan_commands.h"
#include "coif/render/vulkan_compute.h"
#include "coif/render/vulkan_timestamps.h"

namespace coif::render {
namespace {

// std430 mirror of PreviewFrame in shaders/preview_common.glsl.
struct FrameLayout {
  glm::mat4 cam_vp;
  glm::vec4 cam_depth, cam_eye, cam_forward;
  glm::mat4 light_vp;
  glm::vec4 light_depth;
  glm::vec4 key_pos, key_color, fill_pos, fill_color, ambient;
  glm::vec4 hair_color, spec1, spec2, hair_params, skin;
  glm::vec4 shadow;
  std::array<std::uint32_t, 4> sizes, counts, extra;
};
static_assert(sizeof(FrameLayout) == 64 * 2 + 16 * 15 + 16 * 3);

constexpr std::uint32_t kFirst = 0x40000000u, kLast = 0x80000000u, kStrandMask = 0x3fffffffu;
constexpr std::uint32_t kBindings = 11;  // of every pipeline, in the order of Impl::bind() and preview_common.glsl

float aces(float x) {
  x = std::max(x, 0.0f);
  return std::clamp((x * (2.51f * x + 0.03f)) / (x * (2.43f * x + 0.59f) + 0.14f), 0.0f, 1.0f);
}
float srgb_encode(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}
std::uint32_t pack_unorm(float r, float g, float b, float a) {
  auto q = [](float v) { return std::uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return q(r) | q(g) << 8 | q(b) << 16 | q(a) << 24;
}

// Depth in [0, 1] from near to far along the camera's view direction, as a row vector.
glm::vec4 depth_row(const Camera& cam, float near_cm, float far_cm) {
  const glm::vec3 f = forward(cam);
  const float range = std::max(far_cm - near_cm, 1e-6f);
  // (dot(f, p - eye) - near) / range
  return glm::vec4(f / range, (-glm::dot(f, cam.eye) - near_cm) / range);
}

}  // namespace

struct PreviewRenderer::Impl {
  const VulkanContext* ctx = nullptr;
  ComputePipeline lines_light, lines_view, triangles_light, triangles_view, shadow_filter, visibility,
      shade, resolve;
  std::optional<TimestampQueries> timestamps;
  Buffer frame, points, point_colors, head_vertices, head_indices, shadow_keys, keys, screen, out,
      shadow_near, visible;
  bool bound = false;

  // The scene as uploaded.
  std::uint32_t n_points = 0, n_head_vertices = 0, n_triangles = 0;
  bool has_colors = false;
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
  PreviewStats stats;
  // The key light's visibility per point depends on the scene and the light, not the camera:
  // it is recomputed only when one of these changes.
  std::uint64_t scene_version = 0;
  struct ShadowInputs {
    std::uint64_t scene_version;
    glm::vec3 key;
    std::uint32_t map_size;
    float density, bias;
    bool enabled;
    bool operator==(const ShadowInputs&) const = default;
  };
  std::optional<ShadowInputs> shadow_inputs;

  Status ensure(Buffer& b, VkDeviceSize bytes, MemoryUse use) {
    bytes = std::max<VkDeviceSize>(bytes, 16);
    if (b.buffer && b.size >= bytes) return {};
    b = {};
    bound = false;
    auto made = create_buffer(*ctx, bytes,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                  VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                              use);
    if (!made) return made.error();
    b = std::move(*made);
    return {};
  }

  Status bind() {
    if (bound) return {};
    const std::array<VkBuffer, kBindings> all = {frame.buffer, points.buffer, point_colors.buffer,
                                                 head_vertices.buffer, head_indices.buffer,
                                                 shadow_keys.buffer, keys.buffer, screen.buffer,
                                                 out.buffer, shadow_near.buffer, visible.buffer};
    for (const ComputePipeline* p : {&lines_light, &lines_view, &triangles_light, &triangles_view,
                                     &shadow_filter, &visibility, &shade, &resolve})
      COIF_TRY(bind_storage_buffers(*ctx, *p, all));
    bound = true;
    return {};
  }

  Status set_scene(const Scene& scene, const PreviewSettings& preview);
  Result<Image> render(const Camera& camera, const RenderSettings& settings,
                       const PreviewSettings& preview);
};

Status PreviewRenderer::Impl::set_scene(const Scene& scene, const PreviewSettings& preview) {
  // ---- Check everything before anything is replaced.
  const Strands* strands = scene.strands;
  if (strands) COIF_TRY(validate(*strands, "preview: scene.strands"));
  const std::size_t strand_total = strands ? strands->strand_count() : 0;
  for (const std::uint32_t s : scene.strand_subset)
    if (s >= strand_total)
      return bad_input(fmt::format("preview: scene.strand_subset names strand {} of {}; "
                                   "pass indices below the strand count", s, strand_total));
  if (!scene.head_normals.empty() && scene.head_normals.size() != scene.head_positions.size())
    return bad_input(fmt::format("preview: scene.head_normals has {} entries for {} head "
                                 "positions; pass one per position or none", scene.head_normals.size(),
                                 scene.head_positions.size()));
  if (scene.head_indices.size() % 3 != 0)
    return bad_input(fmt::format("preview: scene.head_indices has {} entries, not a multiple of 3",
                                 scene.head_indices.size()));
  for (const std::uint32_t i : scene.head_indices)
    if (i >= scene.head_positions.size())
      return bad_input(fmt::format("preview: scene.head_indices refers to vertex {} of {}", i,
                                   scene.head_positions.size()));
  for (const glm::vec3& p : scene.head_positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return bad_input("preview: scene.head_positions holds a value that is not a finite number");
  if (preview.max_ids < 1024 || preview.max_ids > (1u << 24))
    return bad_input(fmt::format("preview settings: max_ids = {} must be in 1024..2^24 (at least "
                                 "8 bits of the pixel key stay depth)", preview.max_ids));

  // ---- Strands drawn and the stride that keeps points + triangles within the id budget.
  std::vector<std::uint32_t> drawn;
  if (strands) {
    if (scene.strand_subset.empty()) {
      drawn.resize(strand_total);
      for (std::size_t i = 0; i < strand_total; ++i) drawn[i] = std::uint32_t(i);
    } else {
      drawn.assign(scene.strand_subset.begin(), scene.strand_subset.end());
    }
  }
  const std::uint64_t n_tris = scene.head_indices.size() / 3;
  if (n_tris + 1 >= preview.max_ids)
    return bad_input(fmt::format("preview: the head has {} triangles, more than max_ids = {} allows",
                                 n_tris, preview.max_ids));
  std::uint64_t all_points = 0;
  for (const std::uint32_t s : drawn) all_points += strands->points_in(s);
  std::uint32_t stride = 1;
  auto points_at = [&](std::uint32_t k) {
    std::uint64_t n = 0;
    for (const std::uint32_t s : drawn) {
      const std::uint64_t m = strands->points_in(s);
      n += (m - 1 + k - 1) / k + 1;  // every k-th point, and the tip
    }
    return n;
  };
  std::uint64_t n = all_points;
  while (n + n_tris >= preview.max_ids && stride < 64) n = points_at(++stride);
  if (n + n_tris >= preview.max_ids)
    return bad_input(fmt::format("preview: {} strands are too many for max_ids = {}; pass a "
                                 "strand_subset", drawn.size(), preview.max_ids));

  // ---- Pack.
  std::vector<glm::vec4> pts;
  std::vector<std::uint32_t> cols;
  pts.reserve(n);
  const bool colored = strands && !strands->color.empty();
  if (colored) cols.reserve(n);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const std::uint32_t s : drawn) {
    const std::uint32_t first = strands->offsets[s], last = strands->offsets[s + 1] - 1;
    for (std::uint32_t p = first;; p = std::min(p + stride, last)) {
      std::uint32_t meta = s & kStrandMask;
      if (p == first) meta |= kFirst;
      if (p == last) meta |= kLast;
      const glm::vec3& x = strands->positions[p];
      pts.emplace_back(x, std::bit_cast<float>(meta));
      lo = glm::min(lo, x), hi = glm::max(hi, x);
      if (colored) {
        const glm::vec3& c = strands->color[p];
        cols.push_back(pack_unorm(srgb_encode(c.r), srgb_encode(c.g), srgb_encode(c.b), 1.0f));
      }
      if (p == last) break;
    }
  }
  std::vector<glm::vec4> head(scene.head_positions.size() * 2);
  std::vector<glm::vec3> normals(scene.head_positions.size(), glm::vec3(0.0f));
  if (!scene.head_normals.empty()) {
    std::copy(scene.head_normals.begin(), scene.head_normals.end(), normals.begin());
  } else {
    for (std::size_t t = 0; t + 2 < scene.head_indices.size(); t += 3) {
      const std::uint32_t a = scene.head_indices[t], b = scene.head_indices[t + 1],
                          c = scene.head_indices[t + 2];
      const glm::vec3 nrm = glm::cross(scene.head_positions[b] - scene.head_positions[a],
                                       scene.head_positions[c] - scene.head_positions[a]);
      normals[a] += nrm, normals[b] += nrm, normals[c] += nrm;
    }
  }
  for (std::size_t v = 0; v < scene.head_positions.size(); ++v) {
    const float l = glm::length(normals[v]);
    head[2 * v] = glm::vec4(scene.head_positions[v], 1.0f);
    head[2 * v + 1] = glm::vec4(l > 0.0f ? normals[v] / l : glm::vec3(0, 1, 0), 0.0f);
  }
  for (const std::uint32_t i : scene.head_indices)
    lo = glm::min(lo, scene.head_positions[i]), hi = glm::max(hi, scene.head_positions[i]);

  // ---- Upload.
  COIF_TRY(ensure(points, pts.size() * sizeof(glm::vec4), MemoryUse::DeviceLocal));
  COIF_TRY(ensure(point_colors, cols.size() * 4, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(head_vertices, head.size() * sizeof(glm::vec4), MemoryUse::DeviceLocal));
  COIF_TRY(ensure(head_indices, scene.head_indices.size() * 4, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(screen, (pts.size() + scene.head_positions.size()) * 16, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(visible, (pts.size() + scene.head_positions.size()) * 4, MemoryUse::DeviceLocal));
  if (!pts.empty()) COIF_TRY(upload(*ctx, points, std::as_bytes(std::span(pts))));
  if (!cols.empty()) COIF_TRY(upload(*ctx, point_colors, std::as_bytes(std::span(cols))));
  if (!head.empty()) COIF_TRY(upload(*ctx, head_vertices, std::as_bytes(std::span(head))));
  if (!scene.head_indices.empty())
    COIF_TRY(upload(*ctx, head_indices, std::as_bytes(scene.head_indices)));
  n_points = std::uint32_t(pts.size());
  n_head_vertices = std::uint32_t(scene.head_positions.size());
  n_triangles = std::uint32_t(n_tris);
  has_colors = colored;
  ++scene_version;
  const bool empty = lo.x > hi.x;
  centre = empty ? glm::vec3(0.0f) : 0.5f * (lo + hi);
  radius = empty ? 1.0f : std::max(0.5f * glm::length(hi - lo), 1e-2f) * 1.02f;
  stats = {};
  stats.strands = std::uint32_t(drawn.size());
  stats.points = n_points;
  stats.point_stride = stride;
  stats.triangles = n_triangles;
  return {};
}

Result<Image> PreviewRenderer::Impl::render(const Camera& camera, const RenderSettings& settings,
                                            const PreviewSettings& preview) {
  COIF_TRY(validate(camera));
  const std::uint32_t W = settings.width, H = settings.height;
  const std::uint64_t max_pixels = ctx->properties.limits.maxStorageBufferRange / 4;
  if (W == 0 || H == 0 || std::uint64_t(W) * H > max_pixels)
    return bad_input(fmt::format("preview: settings.width x settings.height = {} x {} must be "
                                 "non-zero and at most {} pixels on {}", W, H, max_pixels,
                                 ctx->device_name()));
  if (preview.shadow_map_size < 16 || preview.shadow_map_size > 8192)
    return bad_input(fmt::format("preview settings: shadow_map_size = {} must be in 16..8192",
                                 preview.shadow_map_size));
  if (!(preview.shadow_density >= 0.0f) || !(preview.shadow_bias_cm >= 0.0f))
    return bad_input("preview settings: shadow_density and shadow_bias_cm must be >= 0");
  const std::uint32_t S = preview.shadow_map_size;

  // ---- Cameras: the view's clip planes fitted to the scene's bounding sphere, as HairRenderer.
  const float aspect = float(W) / float(H);
  float near_cm, far_cm;
  const float along = glm::dot(centre - camera.eye, forward(camera));
  if (camera.near_cm && camera.far_cm) {
    near_cm = *camera.near_cm, far_cm = *camera.far_cm;
  } else if (camera.projection == Projection::Perspective) {
    far_cm = std::max(along + radius, radius * 1e-2f);
    near_cm = std::max(along - radius, far_cm * 1e-4f);
  } else {
    near_cm = along - radius, far_cm = along + radius;
  }
  glm::vec3 light_dir = settings.key.position - centre;
  light_dir = glm::length(light_dir) > 1e-6f ? glm::normalize(light_dir) : glm::vec3(0, 1, 0);
  Camera light;
  light.projection = Projection::Orthographic;
  light.target = centre;
  light.eye = centre + light_dir * (2.0f * radius);
  light.up = std::abs(light_dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  light.ortho_half_height = radius;

  const std::uint32_t ids = n_points + n_triangles + 1;
  const std::uint32_t id_bits = std::max<std::uint32_t>(1, std::bit_width(ids));
  FrameLayout f{};
  f.cam_vp = projection_matrix(camera, aspect, near_cm, far_cm) * view_matrix(camera);
  f.cam_depth = depth_row(camera, near_cm, far_cm);
  f.cam_eye = glm::vec4(camera.eye, camera.projection == Projection::Orthographic ? 1.0f : 0.0f);
  f.cam_forward = glm::vec4(forward(camera), 0.0f);
  f.light_vp = projection_matrix(light, 1.0f, radius, 3.0f * radius) * view_matrix(light);
  f.light_depth = depth_row(light, radius, 3.0f * radius);
  f.key_pos = glm::vec4(settings.key.position, 1.0f);
  f.key_color = glm::vec4(settings.key.color * settings.key.intensity, 0.0f);
  f.fill_pos = glm::vec4(settings.fill.position, 1.0f);
  f.fill_color = glm::vec4(settings.fill.color * settings.fill.intensity, 0.0f);
  f.ambient = glm::vec4(settings.ambient, 0.0f);
  const HairShading& hs = settings.hair;
  f.hair_color = glm::vec4(hs.base_color, hs.color_variation);
  f.spec1 = glm::vec4(hs.primary_specular, hs.primary_exponent);
  f.spec2 = glm::vec4(hs.secondary_specular, hs.secondary_exponent);
  f.hair_params = {hs.primary_shift, hs.secondary_shift, hs.diffuse, settings.exposure};
  f.skin = glm::vec4(settings.skin_color, settings.head_holdout ? 1.0f : 0.0f);
  const float light_range = 2.0f * radius;  // cm per unit of light depth
  f.shadow = {preview.shadow_density * light_range, preview.shadow_bias_cm / light_range,
              settings.shadow.enabled ? 1.0f : 0.0f, settings.tonemap ? 1.0f : 0.0f};
  f.sizes = {W, H, S, id_bits};
  f.counts = {n_points, n_head_vertices, n_triangles, has_colors ? 1u : 0u};
  const glm::vec4 bg = settings.background;
  auto tone = [&](float v) {
    v *= settings.exposure;
    return srgb_encode(settings.tonemap ? aces(v) : v);
  };
  // The background shows where nothing is: premultiplied like HairRenderer's transparent one.
  f.extra = {pack_unorm(tone(bg.r) * bg.a, tone(bg.g) * bg.a, tone(bg.b) * bg.a, bg.a),
             (1u << (32 - id_bits)) - 1u, 0u, 0u};

  // ---- Buffers for this size.
  const std::size_t pixels = std::size_t(W) * H;
  COIF_TRY(ensure(frame, sizeof(FrameLayout), MemoryUse::Upload));
  COIF_TRY(ensure(shadow_keys, std::size_t(S) * S * 4, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(shadow_near, std::size_t(S) * S * 4, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(keys, pixels * 4, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(out, pixels * 4, MemoryUse::Readback));
  COIF_TRY(ensure(points, 16, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(point_colors, 16, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(head_vertices, 16, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(head_indices, 16, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(screen, 16, MemoryUse::DeviceLocal));
  COIF_TRY(ensure(visible, 16, MemoryUse::DeviceLocal));
  COIF_TRY(bind());
  std::memcpy(frame.mapped, &f, sizeof f);

  const ShadowInputs shadow_now{scene_version, settings.key.position, S, preview.shadow_density,
                                preview.shadow_bias_cm, settings.shadow.enabled};
  const bool new_shadow = shadow_inputs != shadow_now;
  const std::uint32_t items = n_points + n_head_vertices;
  const VkPipelineStageFlags cs = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
  const VkAccessFlags rw = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  const bool timed = timestamps.has_value();
  auto stamp = [&](VkCommandBuffer cmd, std::uint32_t i) {
    if (timed) record_timestamp(cmd, *timestamps, i, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
  };
  // Dispatches that write one buffer (atomics included) are separated by barriers: for
  // synchronization validation, and for devices that overlap dispatches.
  auto dispatch = [&](VkCommandBuffer cmd, const ComputePipeline& p, std::uint32_t x, std::uint32_t y = 1) {
    if (x == 0 || y == 0) return;
    record_dispatch(cmd, p, {}, x, y);
    record_barrier(cmd, cs, rw, cs, rw);
  };
  const auto status = submit_one_shot(*ctx, [&](VkCommandBuffer cmd) {
    if (timed) record_reset(cmd, *timestamps);
    stamp(cmd, 0);
    if (new_shadow && settings.shadow.enabled) vkCmdFillBuffer(cmd, shadow_keys.buffer, 0, VK_WHOLE_SIZE, 0xffffffffu);
    vkCmdFillBuffer(cmd, keys.buffer, 0, VK_WHOLE_SIZE, 0xffffffffu);
    record_barrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, cs, rw);
    if (new_shadow) {
      if (settings.shadow.enabled) {
        dispatch(cmd, lines_light, group_count(n_points, 64));
        dispatch(cmd, triangles_light, group_count(n_triangles, 64));
        dispatch(cmd, shadow_filter, group_count(S, 8), group_count(S, 8));
      }
      dispatch(cmd, visibility, group_count(items, 64));
    }
    stamp(cmd, 1);
    dispatch(cmd, shade, group_count(items, 64));
    stamp(cmd, 2);
    dispatch(cmd, lines_view, group_count(n_points, 64));
    dispatch(cmd, triangles_view, group_count(n_triangles, 64));
    stamp(cmd, 3);
    record_dispatch(cmd, resolve, {}, group_count(W, 8), group_count(H, 8));
    record_barrier(cmd, cs, VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                   VK_ACCESS_HOST_READ_BIT);
    stamp(cmd, 4);
  });
  if (!status) {
    shadow_inputs.reset();
    return status.error();
  }
  shadow_inputs = shadow_now;
  stats.shadows_recomputed = new_shadow;
  if (timed) {
    auto ns = read_timestamps_ns(*ctx, *timestamps);
    if (ns) {
      const auto& t = *ns;
      stats.shadow_ms = t[1] * 1e-6;
      stats.shade_ms = (t[2] - t[1]) * 1e-6;
      stats.raster_ms = (t[3] - t[2]) * 1e-6;
      stats.resolve_ms = (t[4] - t[3]) * 1e-6;
      stats.total_ms = t[4] * 1e-6;
    }
  }
  stats.depth_bits = 32 - id_bits;

  Image img;
  img.width = W;
  img.height = H;
  img.rgba.resize(pixels * 4);
  std::memcpy(img.rgba.data(), out.mapped, pixels * 4);
  return img;
}

PreviewRenderer::PreviewRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PreviewRenderer::PreviewRenderer(PreviewRenderer&&) noexcept = default;
PreviewRenderer& PreviewRenderer::operator=(PreviewRenderer&&) noexcept = default;
PreviewRenderer::~PreviewRenderer() = default;

Result<PreviewRenderer> PreviewRenderer::create(const VulkanContext& ctx) {
  auto impl = std::make_unique<Impl>();
  impl->ctx = &ctx;
  struct Named {
    const char* shader;
    ComputePipeline* pipeline;
  };
  Impl& m = *impl;
  for (const Named& n : {Named{"preview_lines_light.comp", &m.lines_light},
                         Named{"preview_lines_view.comp", &m.lines_view},
                         Named{"preview_triangles_light.comp", &m.triangles_light},
                         Named{"preview_triangles_view.comp", &m.triangles_view},
                         Named{"preview_shadow_filter.comp", &m.shadow_filter},
                         Named{"preview_visibility.comp", &m.visibility},
                         Named{"preview_shade.comp", &m.shade},
                         Named{"preview_resolve.comp", &m.resolve}}) {
    auto p = create_compute_pipeline(ctx, {n.shader, kBindings, 0});
    if (!p) return p.error();
    *n.pipeline = std::move(*p);
  }
  if (ctx.timestamp_valid_bits > 0) {
    auto q = create_timestamp_queries(ctx, 5);
    if (q) impl->timestamps = std::move(*q);
  }
  return PreviewRenderer(std::move(impl));
}

Status PreviewRenderer::set_scene(const Scene& scene, const PreviewSettings& preview) {
  return impl_->set_scene(scene, preview);
}

Result<Image> PreviewRenderer::render(const Camera& camera, const RenderSettings& settings,
                                      const PreviewSettings& preview) {
  return impl_->render(camera, settings, preview);
}

const PreviewStats& PreviewRenderer::stats() const { return impl_->stats; }

}  // namespace coif::render
