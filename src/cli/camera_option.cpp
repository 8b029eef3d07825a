#include "camera_option.h"

#include <cctype>
#include <sstream>
#include <vector>

namespace coif::cli {
namespace {

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

Error camera_syntax(const std::string& text, const std::string& why) {
  return bad_input("--camera \"" + text + "\": " + why +
                   "; expected a preset (front, back, left, right, three-quarter) or "
                   "\"eye X Y Z, target X Y Z, fov DEGREES\" (or \"ortho HALF_HEIGHT\" instead of fov) in cm");
}

}  // namespace

Result<render::Camera> parse_camera_option(const std::string& text, const glm::vec3& lo,
                                           const glm::vec3& hi, float aspect) {
  if (text.find_first_of(",0123456789") == std::string::npos) {
    auto preset = render::parse_view_preset(trim(text));
    if (!preset) return camera_syntax(text, preset.error().message);
    return render::frame_bounds(*preset, lo, hi, aspect);
  }
  render::Camera camera;
  bool has_eye = false, has_target = false;
  std::stringstream parts(text);
  for (std::string part; std::getline(parts, part, ',');) {
    std::istringstream in(trim(part));
    std::string key;
    in >> key;
    if (key == "eye" || key == "target") {
      glm::vec3 v;
      if (!(in >> v.x >> v.y >> v.z)) return camera_syntax(text, key + " needs three numbers");
      (key == "eye" ? camera.eye : camera.target) = v;
      (key == "eye" ? has_eye : has_target) = true;
    } else if (key == "fov") {
      if (!(in >> camera.fov_y_degrees)) return camera_syntax(text, "fov needs a number");
    } else if (key == "ortho") {
      camera.projection = render::Projection::Orthographic;
      if (!(in >> camera.ortho_half_height))
        return camera_syntax(text, "ortho needs the half-height of the image in cm");
    } else {
      return camera_syntax(text, "unknown part '" + key + "'");
    }
    std::string rest;
    if (in >> rest) return camera_syntax(text, "unexpected '" + rest + "' after " + key);
  }
  if (!has_eye || !has_target) return camera_syntax(text, "both eye and target are needed");
  if (Status ok = render::validate(camera); !ok) return camera_syntax(text, ok.error().message);
  return camera;
}

}  // namespace coif::cli
