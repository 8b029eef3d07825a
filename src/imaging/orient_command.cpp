#include "coif/imaging/orient_command.h"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "coif/core/log.h"
#include "coif/imaging/image.h"
#include "coif/imaging/orientation_field_io.h"

namespace coif::imaging {
namespace {

std::string lower_ext(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

}  // namespace

Result<OrientSummary> run_orient(const OrientCommandArgs& args, Progress& progress) {
  // Check the cheap things first so a typo costs no decoding time.
  const std::string out_ext = lower_ext(args.out);
  if (args.out.empty() || (out_ext != ".exr" && out_ext != ".tif" && out_ext != ".tiff")) {
    return bad_input(fmt::format("--out {}: the orientation field is written as .exr or .tif",
                                 args.out.string()));
  }
  if (args.preview && lower_ext(*args.preview) != ".png") {
    return bad_input(fmt::format("--preview {}: the preview is a PNG; use the .png extension",
                                 args.preview->string()));
  }
  for (const auto* target : {&args.out, args.preview ? &*args.preview : nullptr}) {
    if (!target) continue;
    const std::filesystem::path folder = target->has_parent_path() ? target->parent_path() : ".";
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
      return not_found(fmt::format("{}: the folder {} does not exist; create it first",
                                   target->string(), folder.string()));
    }
  }
  if (Status valid = validate(args.params); !valid) {
    return valid.error().prepend("--window/--scales");
  }

  Result<Image> photo = [&] {
    ProgressStage stage(progress, "load photo");
    return load_image(args.photo);
  }();
  if (!photo) return photo.error();

  OrientSummary summary;
  summary.width = photo->width;
  summary.height = photo->height;
  Result<OrientationField> field = [&] {
    ProgressStage stage(progress, "orientation field");
    const auto start = std::chrono::steady_clock::now();
    auto f = compute_orientation_field(*photo, args.params);
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return f;
  }();
  if (!field) return field.error();
  if (progress.cancelled()) return cancelled();

  double sum = 0;
  for (float c : field->confidence) sum += c;
  summary.mean_confidence = field->confidence.empty() ? 0.0 : sum / field->confidence.size();

  {
    ProgressStage stage(progress, "write field");
    COIF_TRY(write_orientation_field(*field, args.out));
    if (args.preview) COIF_TRY(write_orientation_preview(*field, *args.preview));
  }
  log::info("{}: {} x {} orientation field (window {} x {}, {} scale(s)) in {:.0f} ms, mean "
            "confidence {:.2f} -> {}",
            args.photo.string(), summary.width, summary.height, args.params.window_x,
            args.params.window_y, args.params.scales.size(), summary.seconds * 1e3,
            summary.mean_confidence, args.out.string());
  return summary;
}

}  // namespace coif::imaging
