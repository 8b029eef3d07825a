#include "coif/fidelity/suite.h"
#include "coif/fidelity/artist_touches.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <regex>

#include <fmt/format.h>
#include <OpenImageIO/imageio.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coif/core/atomic_write.h"
#include "coif/core/log.h"
#include "coif/io/cy_hair.h"
#include "coif/pipeline/pipeline.h"
#include "coif/project/project_io.h"
#include "coif/sketch/sketch.h"

namespace coif::fidelity {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Photos above, rebuilt hair below, each view reduced to `thumb` px (area averaging).
Status write_side_by_side(const std::array<render::Image, 3>& photos,
                          const std::array<render::Image, 3>& rebuilt, int thumb,
                          const fs::path& path) {
  const int cols = static_cast<int>(photos.size());
  cv::Mat sheet(2 * thumb, cols * thumb, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int row = 0; row < 2; ++row)
    for (int c = 0; c < cols; ++c) {
      const render::Image& img = row == 0 ? photos[c] : rebuilt[c];
      cv::Mat rgba(static_cast<int>(img.height), static_cast<int>(img.width), CV_8UC4,
                   const_cast<std::uint8_t*>(img.rgba.data()));
      cv::Mat rgb, small;
      cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
      cv::resize(rgb, small, cv::Size(thumb, thumb), 0, 0, cv::INTER_AREA);
      small.copyTo(sheet(cv::Rect(c * thumb, row * thumb, thumb, thumb)));
    }
  OIIO::ImageSpec spec(sheet.cols, sheet.rows, 3, OIIO::TypeDesc::UINT8);
  auto out = OIIO::ImageOutput::create(path.string());
  if (!out) return io_error(fmt::format("{}: cannot write a PNG here", path.string()));
  return write_file_atomically(path, [&](const fs::path& tmp) -> Status {
    if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, sheet.data) ||
        !out->close())
      return io_error(fmt::format("{}: writing failed: {}", path.string(), out->geterror()));
    return {};
  });
}

struct Truth {
  Strands strands;
  std::array<render::Image, 3> photos;
};

// Everything for one groom; an error here is the groom's, not the run's.
Status run_groom(const GroomInfo& groom, const head::HeadModel& head, SuiteRenderer& renderer,
                 const SuiteOptions& o, StrokeMode mode, GroomResult& r) {
  // Each mode in its own folder and picture: the traced one keeps the groom's own name.
  const std::string stem = mode == StrokeMode::Traced
                               ? std::string(groom.name)
                               : fmt::format("{}_{}", groom.name, to_string(mode));
  const fs::path dir = o.out_dir / stem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return io_error(fmt::format("{}: cannot create the folder: {}", dir.string(), ec.message()));

  auto t0 = std::chrono::steady_clock::now();
  auto strands = generate_groom(groom, head, GroomOptions{o.strands, o.seed});
  if (!strands) return strands.error();
  r.truth_strands = static_cast<int>(strands->strand_count());
  r.truth_length_cm = median_strand_length(*strands);
  COIF_TRY(io::write_cy_hair(*strands, dir / "truth.hair"));
  log::info("fidelity: {}: {} truth strands, median length {:.1f} cm ({:.1f} s)", groom.name,
            r.truth_strands, r.truth_length_cm, seconds_since(t0));

  std::array<render::Image, 3> photos;
  std::vector<std::string> names;
  for (std::size_t v = 0; v < kSuiteSides.size(); ++v) {
    auto image = renderer.render(*strands, kSuiteSides[v], groom.look, o.framing);
    if (!image) return image.error();
    const std::string name = std::string(project::to_string(kSuiteSides[v])) + ".png";
    COIF_TRY(write_photo(*image, dir / name));
    names.push_back(name);
    photos[v] = std::move(*image);
  }

  ProjectSetup setup;
  setup.name = std::string(groom.name);
  setup.photos = names;
  setup.look = groom.look;
  setup.strand_count = o.strands;
  setup.strand_length = r.truth_length_cm;
  setup.seed = o.seed;
  const fs::path project_path = dir / (std::string(groom.name) + ".coif");
  // An artist whose two strokes cannot be woven into a surface (the surfaces stage refuses a
  // surface that folds over itself once the strokes are lifted into 3D) redraws them: the
  // strands of a refused surface are left out and the project traced again, up to ten times
  // (the next strand picked in the same place may fold too).
  std::optional<pipeline::Pipeline> pipe;
  // Other modes start from the traced project (its views, alignments and parameters) once; a
  // suggestion the surfaces stage refuses is deleted, as an artist would.
  std::optional<project::Document> mode_doc;
  for (int attempt = 0;; ++attempt) {
    std::vector<std::size_t> traced_strands;
    auto doc = mode_doc ? Result<project::Document>(*mode_doc)
                        : trace_project(*strands, head, o.framing, setup, o.trace, &traced_strands);
    if (!doc) return doc.error();
    if (!mode_doc) add_artist_touches(*doc, groom.name);
    if (mode != StrokeMode::Traced && !mode_doc) {
      doc->base_dir = dir;
      COIF_TRY(apply_stroke_mode(*doc, mode, head, o.suggested_strokes));
      mode_doc = *doc;
      traced_strands.clear();
    }
    COIF_TRY(project::save_project(*doc, project_path));
    fs::remove(fs::path(project_path.string() + ".bak"), ec);
    r.surfaces = static_cast<int>(doc->surfaces.size());
    r.strokes = 0;
    for (const auto& view : doc->views) r.strokes += static_cast<int>(view.strokes.size());

    // The project as a user would have it: loaded from the file, built by the pipeline.
    auto loaded = project::load_project(project_path);
    if (!loaded) return loaded.error();
    t0 = std::chrono::steady_clock::now();
    pipe.emplace(std::move(*loaded));
    Status ok = pipe->update();
    if (attempt == 0 && pipe->sketch() != nullptr && mode == StrokeMode::Traced) {
      auto lift = measure_lift_error(*strands, *pipe->sketch(), traced_strands);
      if (!lift) return lift.error();
      r.lift = *lift;
      log::info("fidelity: {}: {} of {} control points ({:.1f}%) lifted more than 1.5 cm from "
                "the truth's depth (mean {:.2f} cm)", groom.name, r.lift.far, r.lift.points,
                100.0 * r.lift.share_far(), r.lift.mean_cm);
      log::info("fidelity: {}: lifted by override {}/{} far, head {}/{}, hull {}/{}, strokes "
                "{}/{}, interpolated {}/{}, plane {}/{}", groom.name, r.lift.far_by_source[0],
                r.lift.by_source[0], r.lift.far_by_source[1], r.lift.by_source[1],
                r.lift.far_by_source[2], r.lift.by_source[2], r.lift.far_by_source[3],
                r.lift.by_source[3], r.lift.far_by_source[4], r.lift.by_source[4],
                r.lift.far_by_source[5], r.lift.by_source[5]);
      log::info("fidelity: {}: bias (lifted - truth, cm) head {:.2f}, hull {:.2f}, strokes {:.2f}, "
                "interpolated {:.2f}, plane {:.2f}", groom.name, r.lift.bias_by_source[1],
                r.lift.bias_by_source[2], r.lift.bias_by_source[3], r.lift.bias_by_source[4],
                r.lift.bias_by_source[5]);
      for (std::size_t v = 0; v < r.lift.view_points.size(); ++v)
        log::info("fidelity: {}: view {}: {} of {} far", groom.name, v, r.lift.view_far[v],
                  r.lift.view_points[v]);
    }
    if (ok) break;
    r.redraws = attempt + 1;
    std::smatch m;
    const std::string message = ok.error().message;
    const bool surface_error = std::regex_search(message, m, std::regex(R"(surfaces\[(\d+)\])"));
    const std::size_t k = surface_error ? std::stoul(m[1].str()) : 0;
    if (mode_doc && surface_error && attempt < 20) {
      log::info("fidelity: {}: deleting suggested surface {} ({})", r.name, k, message);
      COIF_TRY(remove_surface_and_strokes(*mode_doc, int(k)));
      continue;
    }
    if (!surface_error || attempt >= 10 || 2 * k + 1 >= traced_strands.size()) return ok.error();
    log::info("fidelity: {}: redrawing surface {} ({})", groom.name, k, message);
    setup.excluded.push_back(traced_strands[2 * k]);
    setup.excluded.push_back(traced_strands[2 * k + 1]);
  }
  r.build_seconds = seconds_since(t0);
  const Strands& rebuilt = pipe->strands();
  r.rebuilt_strands = static_cast<int>(rebuilt.strand_count());
  log::info("fidelity: {}: {} strokes, {} surfaces; built {} strands in {:.1f} s", groom.name,
            r.strokes, r.surfaces, r.rebuilt_strands, r.build_seconds);
  if (rebuilt.strand_count() == 0) return bad_input(project_path.string() + ": the build grew no hair");

  std::array<render::Image, 3> rebuilt_images;
  for (std::size_t v = 0; v < kSuiteSides.size(); ++v) {
    auto image = renderer.render(rebuilt, kSuiteSides[v], groom.look, o.framing);
    if (!image) return image.error();
    auto m = compare_views(photos[v].orientation, image->orientation, o.framing.size,
                           o.framing.size, o.view_compare);
    if (!m) return m.error();
    r.views[v] = *m;
    rebuilt_images[v] = std::move(*image);
  }
  auto volume = compare_strands(*strands, rebuilt, o.volume_compare);
  if (!volume) return volume.error();
  r.volume = *volume;
  if (o.diagnose) {
    auto d = diagnose(*strands, rebuilt, *pipe, photos, o.framing, o.view_compare);
    if (!d) return d.error();
    r.diagnosis = *d;
  }

  if (!o.images_dir.empty()) {
    fs::create_directories(o.images_dir, ec);
    r.picture = o.images_dir / (stem + ".png");
    COIF_TRY(write_side_by_side(photos, rebuilt_images, o.thumb, r.picture));
  }
  return {};
}

}  // namespace

Result<SuiteRun> run_suite(const SuiteOptions& o, Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<const GroomInfo*> chosen;
  if (o.grooms.empty()) {
    for (const GroomInfo& g : grooms()) chosen.push_back(&g);
  } else {
    for (const std::string& name : o.grooms) {
      auto g = find_groom(name);
      if (!g) return g.error();
      chosen.push_back(*g);
    }
  }
  if (o.framing.size < 16 || o.framing.size > 4096)
    return bad_input(fmt::format("fidelity: photo size {} px is outside 16..4096", o.framing.size));
  if (o.thumb < 8 || o.thumb > 2048)
    return bad_input(fmt::format("fidelity: picture size {} px is outside 8..2048", o.thumb));
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (ec || !fs::is_directory(o.out_dir))
    return io_error(fmt::format("{}: cannot create the output folder{}", o.out_dir.string(),
                                ec ? ": " + ec.message() : std::string()));

  auto head = head::HeadModel::canonical();
  if (!head) return head.error();
  auto renderer = SuiteRenderer::create(*head, o.render_context);
  if (!renderer) return renderer.error();

  SuiteRun run;
  run.device = std::string(renderer->context().device_name());
  ProgressStage stage(progress, "fidelity");
  if (o.modes.empty()) return bad_input("fidelity: no stroke mode to run");
  if (o.suggested_strokes < 1 || o.suggested_strokes > 1000)
    return bad_input(fmt::format("fidelity: {} suggested strokes per view is outside 1..1000",
                                 o.suggested_strokes));
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    for (StrokeMode mode : o.modes) {
      if (stage.cancelled()) return cancelled();
      GroomResult r;
      r.mode = mode;
      r.name = std::string(chosen[i]->name);
      if (mode != StrokeMode::Traced) r.name += fmt::format(", {}", describe(mode));
      r.description = std::string(chosen[i]->description);
      if (Status ok = run_groom(*chosen[i], *head, *renderer, o, mode, r); !ok) {
        r.error = ok.error().message;
        log::warning("fidelity: {}: {}", r.name, r.error);
        if (ok.error().kind == ErrorKind::Internal && r.truth_strands == 0) return ok.error();
      }
      run.grooms.push_back(std::move(r));
    }
    stage.update(double(i + 1) / double(chosen.size()));
  }
  run.seconds = seconds_since(start);
  return run;
}

}  // namespace coif::fidelity
