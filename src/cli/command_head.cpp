// `coif head --out head.obj [--scalp scalp.obj] [--hairline hairline.obj] [--uv-image uv.png]`:
// writes the canonical head, neck and shoulders, and optionally what an artist needs to paint
// the growth stage's length and density maps (growth/scalar_map.h):
//   --scalp     the scalp faces alone as OBJ with the scalp uv (head/scalp_uv.h) as `vt` per
//               corner; a triangle across the seam at the back gets u + 1 on its low corners,
//               so a texture set to repeat shows no seam (a painter imports it to paint on 3D);
//   --hairline  the scalp's boundary loop (v = 1) as an OBJ polyline (`l`), closed;
//   --uv-image  the uv square as the maps are read (column x <-> u = (x + 0.5) / width, row y
//               <-> v = (y + 0.5) / height, crown at the top, hairline at the bottom) with the
//               scalp's triangles, a grid every 1/8, the front / left / right / back lines and,
//               shaded, the area each texel covers (darker = more cm^2 per texel, where a
//               painted detail is stretched most).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "coif/core/atomic_write.h"
#include "coif/head/head_model.h"
#include "coif/head/mesh_io.h"
#include "coif/head/scalp_uv.h"
#include "coif/imaging/image.h"
#include "command.h"

namespace coif::cli {
namespace {

struct HeadArgs {
  std::string out, scalp, hairline, uv_image;
  int uv_size = 1024;
};

Status need_extension(const std::string& path, const char* option, std::initializer_list<const char*> exts,
                      const char* fix) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* e : exts)
    if (ext == e) return {};
  return bad_input(fmt::format("{}: {} writes {}; found the extension '{}'", path, option, fix, ext));
}

Status write_text(const std::filesystem::path& path, const std::string& text) {
  return write_file_atomically(path, [&](const std::filesystem::path& tmp) -> Status {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return io_error(fmt::format("{}: cannot open for writing", path.string()));
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !ok) return io_error(fmt::format("{}: write failed (disk full?)", path.string()));
    return {};
  });
}

// Per scalp triangle: its three vertex indices and corner uvs, seam-unwrapped.
struct ScalpTriangle {
  int v[3];
  glm::dvec2 uv[3];
};

std::vector<ScalpTriangle> scalp_triangles(const head::HeadModel& model) {
  const auto& mesh = model.mesh();
  std::vector<ScalpTriangle> out;
  for (auto f : mesh.faces()) {
    if (!model.is_scalp_face(f.idx())) continue;
    ScalpTriangle t{};
    int k = 0;
    for (auto v : f.vertices()) {
      const auto& p = mesh.point(v);
      t.v[k] = v.idx();
      t.uv[k] = head::direction_uv(model.scalp(), glm::dvec3(p[0], p[1], p[2]));
      ++k;
    }
    // The seam: corners near u = 0 and u = 1 in one triangle belong together past u = 1.
    const double hi = std::max({t.uv[0].x, t.uv[1].x, t.uv[2].x});
    for (auto& uv : t.uv)
      if (hi - uv.x > 0.5) uv.x += 1.0;
    out.push_back(t);
  }
  return out;
}

Status write_scalp_obj(const head::HeadModel& model, const std::filesystem::path& path) {
  const auto& mesh = model.mesh();
  const auto tris = scalp_triangles(model);
  // Only the scalp's vertices, renumbered.
  std::vector<int> index(mesh.n_vertices(), -1);
  std::string text = "# Coif scalp: cm, +y up, +z out of the face; vt = scalp uv (u 0.5 front, seam at the back,\n"
                     "# v 0 crown, 1 hairline); maps are painted with the crown at the top of the image\n";
  int next = 0;
  std::string verts, normals;
  for (const auto& t : tris)
    for (int v : t.v)
      if (index[std::size_t(v)] < 0) {
        index[std::size_t(v)] = ++next;
        const auto& p = mesh.point(OpenMesh::VertexHandle(v));
        const auto& n = mesh.normal(OpenMesh::VertexHandle(v));
        verts += fmt::format("v {:.6f} {:.6f} {:.6f}\n", p[0], p[1], p[2]);
        normals += fmt::format("vn {:.6f} {:.6f} {:.6f}\n", n[0], n[1], n[2]);
      }
  text += verts + normals;
  // OBJ's vt has v up; ours runs from the crown down, as in the maps, so t = 1 - v.
  for (const auto& t : tris)
    for (const auto& uv : t.uv) text += fmt::format("vt {:.6f} {:.6f}\n", uv.x, 1.0 - uv.y);
  int corner = 0;
  for (const auto& t : tris) {
    text += "f";
    for (int k = 0; k < 3; ++k) {
      const int vi = index[std::size_t(t.v[k])];
      text += fmt::format(" {}/{}/{}", vi, ++corner, vi);
    }
    text += "\n";
  }
  return write_text(path, text);
}

Status write_hairline_obj(const head::HeadModel& model, const std::filesystem::path& path) {
  const auto& b = model.scalp().boundary;
  std::string text = "# Coif hairline: the scalp's boundary loop (scalp uv v = 1), cm, +y up, closed\n";
  for (const auto& p : b) text += fmt::format("v {:.6f} {:.6f} {:.6f}\n", p.x, p.y, p.z);
  text += "l";
  for (std::size_t i = 0; i <= b.size(); ++i) text += fmt::format(" {}", i % b.size() + 1);
  text += "\n";
  return write_text(path, text);
}

Status write_uv_image(const head::HeadModel& model, const std::filesystem::path& path, int size) {
  const int W = size, H = size;
  // Area per texel, shaded relative to the largest.
  std::vector<double> density(std::size_t(W) * H);
  double max_density = 0.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double d = model.scalp_area_density({(x + 0.5) / W, (y + 0.5) / H});
      density[std::size_t(y) * W + x] = d;
      max_density = std::max(max_density, d);
    }
  cv::Mat img(H, W, CV_8UC3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double rel = max_density > 0.0 ? density[std::size_t(y) * W + x] / max_density : 0.0;
      const int g = int(std::lround(255.0 * (1.0 - 0.45 * rel)));
      img.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(g), uchar(g), uchar(std::min(255, g + 10)));
    }
  auto px = [&](glm::dvec2 uv) { return cv::Point2d(uv.x * W - 0.5, uv.y * H - 0.5); };
  const int shift = 4;  // sub-pixel line ends
  auto fixed = [&](cv::Point2d p) { return cv::Point(int(std::lround(p.x * 16)), int(std::lround(p.y * 16))); };
  for (int k = 1; k < 8; ++k) {
    cv::line(img, fixed(px({k / 8.0, 0.0})), fixed(px({k / 8.0, 1.0})), cv::Scalar(215, 215, 215), 1, cv::LINE_AA, shift);
    cv::line(img, fixed(px({0.0, k / 8.0})), fixed(px({1.0, k / 8.0})), cv::Scalar(215, 215, 215), 1, cv::LINE_AA, shift);
  }
  for (const auto& t : scalp_triangles(model))
    for (double wrap : {0.0, -1.0})  // a seam triangle drawn at both edges
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = t.uv[k] + glm::dvec2(wrap, 0.0), b = t.uv[(k + 1) % 3] + glm::dvec2(wrap, 0.0);
        cv::line(img, fixed(px(a)), fixed(px(b)), cv::Scalar(150, 150, 150), 1, cv::LINE_AA, shift);
      }
  struct Mark {
    double u;
    const char* label;
    cv::Scalar colour;  // BGR
  };
  const Mark marks[] = {{0.5, "front (u 0.5)", {40, 40, 200}},
                        {0.75, "subject's left +x (u 0.75)", {40, 150, 40}},
                        {0.25, "subject's right -x (u 0.25)", {180, 90, 30}},
                        {0.0, "back seam (u 0)", {120, 40, 120}},
                        {1.0, "", {120, 40, 120}}};
  const double font = std::max(0.35, W / 2400.0);
  for (const Mark& m : marks) {
    cv::line(img, fixed(px({m.u, 0.0})), fixed(px({m.u, 1.0})), m.colour, 2, cv::LINE_AA, shift);
    if (*m.label)
      cv::putText(img, m.label, cv::Point(int(m.u * W) + 4, int(0.5 * H)), cv::FONT_HERSHEY_SIMPLEX, font, m.colour, 1,
                  cv::LINE_AA);
  }
  cv::putText(img, "crown (v 0)", cv::Point(W / 2 + 4, int(14 + 20 * font)), cv::FONT_HERSHEY_SIMPLEX, font,
              cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  cv::putText(img, "hairline (v 1)", cv::Point(W / 2 + 4, H - 8), cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(30, 30, 30),
              1, cv::LINE_AA);
  imaging::Image out = imaging::make_image(W, H, 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = img.at<cv::Vec3b>(y, x)[2 - c] / 255.0f;
  return imaging::write_image(out, path);
}

int run_head(const HeadArgs& args) {
  const std::filesystem::path out = args.out;
  // Refuse a bad path before spending time on the mesh.
  if (!head::is_supported_mesh_extension(out))
    return report(bad_input(out.string() + ": unsupported mesh format '" +
                            out.extension().string() + "': use .obj, .ply, .off or .stl"));
  if (!args.scalp.empty())
    if (Status s = need_extension(args.scalp, "--scalp", {".obj"}, "an OBJ with the scalp uv (use NAME.obj)"); !s)
      return report(s.error());
  if (!args.hairline.empty())
    if (Status s = need_extension(args.hairline, "--hairline", {".obj"}, "an OBJ polyline (use NAME.obj)"); !s)
      return report(s.error());
  if (!args.uv_image.empty())
    if (Status s = need_extension(args.uv_image, "--uv-image", {".png", ".tif", ".tiff", ".exr", ".jpg"},
                                  "an image (use NAME.png)");
        !s)
      return report(s.error());
  auto model = head::HeadModel::canonical();
  if (!model) return report(model.error());
  if (Status written = head::write_mesh(model->mesh(), out); !written)
    return report(written.error());
  const auto& mesh = model->mesh();
  fmt::print("coif: wrote the canonical head to {} ({} vertices, {} triangles, scalp {:.0f} cm^2)\n",
             std::filesystem::absolute(out).string(), mesh.n_vertices(), mesh.n_faces(),
             model->scalp_area());
  if (!args.scalp.empty()) {
    if (Status s = write_scalp_obj(*model, args.scalp); !s) return report(s.error());
    fmt::print("coif: wrote the scalp with its uv to {}\n", std::filesystem::absolute(args.scalp).string());
  }
  if (!args.hairline.empty()) {
    if (Status s = write_hairline_obj(*model, args.hairline); !s) return report(s.error());
    fmt::print("coif: wrote the hairline ({} points) to {}\n", model->scalp().boundary.size(),
               std::filesystem::absolute(args.hairline).string());
  }
  if (!args.uv_image.empty()) {
    if (Status s = write_uv_image(*model, args.uv_image, args.uv_size); !s) return report(s.error());
    fmt::print("coif: wrote the scalp's uv layout ({} x {} px, crown at the top) to {}\n", args.uv_size,
               args.uv_size, std::filesystem::absolute(args.uv_image).string());
  }
  return kExitOk;
}

}  // namespace

void add_head_command(CLI::App& app, Action& r_action) {
  CLI::App* cmd = app.add_subcommand(
      "head", "Write the canonical head, neck and shoulders (cm, +y up, +z out of the face), and "
              "optionally its scalp, hairline and scalp uv layout for painting length and density maps");
  auto args = std::make_shared<HeadArgs>();
  cmd->add_option("--out", args->out, "Output mesh: .obj, .ply, .off or .stl")->required();
  cmd->add_option("--scalp", args->scalp, "Also write the scalp faces with their uv (.obj)");
  cmd->add_option("--hairline", args->hairline, "Also write the hairline loop as a polyline (.obj)");
  cmd->add_option("--uv-image", args->uv_image,
                  "Also write the scalp's uv layout as an image to paint maps on (.png)");
  cmd->add_option("--uv-size", args->uv_size, "Size of the uv layout image, px")
      ->check(CLI::Range(64, 8192));
  cmd->callback([&r_action, args] { r_action = [args] { return run_head(*args); }; });
}

}  // namespace coif::cli
