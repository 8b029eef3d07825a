// Reading project files: JSON syntax, version and migration, then the structure (types, required
// keys, enum names) into the plain structs; value ranges are validate.cpp's job.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "coif/core/json_depth.h"
#include "coif/core/log.h"
#include "coif/project/param_schema.h"
#include "coif/project/project_io.h"
#include "json_util.h"
#include "limits.h"

namespace coif::project {

using detail::index_path;
using detail::Json;
using detail::key_path;

std::string detail::describe_json(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::string: {
      std::string s = j.dump();
      if (s.size() > 42) s = s.substr(0, 38) + "...\"";
      return "the string " + s;
    }
    case Json::value_t::array:
      if (j.empty()) return "an empty array";
      return fmt::format("an array of {} element{}", j.size(), j.size() == 1 ? "" : "s");
    case Json::value_t::object: return "an object";
    case Json::value_t::number_float: return fmt::format("{}", j.get<double>());
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned: return j.dump();
    default: return "an unreadable value";
  }
}

namespace {

using detail::describe_json;

// ---------------------------------------------------------------------------------------------
// Problem collection. In first-error mode the first problem unwinds the whole read (an internal
// exception, caught in read_text); in collect mode reading goes on with the field's default.

struct Stop {
  Problem problem;
};

enum Req { Optional, Required };

class Reader {
 public:
  explicit Reader(bool collect) : collect_(collect) {}

  void fail(const std::string& path, std::string message, ErrorKind kind = ErrorKind::BadInput) {
    Problem p{Severity::Error, kind, path, std::move(message)};
    if (!collect_) throw Stop{std::move(p)};
    problems.push_back(std::move(p));
  }
  void warn(const std::string& path, std::string message) {
    warnings.push_back({Severity::Warning, ErrorKind::BadInput, path, std::move(message)});
  }
  bool collect() const { return collect_; }

  std::vector<Problem> problems;
  std::vector<Problem> warnings;
  /// Maps a 1.0 JSON path back to the file's own names (migrated 0.9 files); identity if null.
  std::string (*path_in_file)(const std::string&) = nullptr;

 private:
  bool collect_;
};

std::string found(const Json& j) { return ", found " + describe_json(j); }

// Levenshtein distance, for "did you mean" on unknown keys and enum names.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closest_of(std::string_view word, const std::vector<std::string_view>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) { best_d = d; best = std::string(c); }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
// Scalar readers: check one JSON value's type and convert it. Return false after reporting.

bool read_number(Reader& r, const Json& j, const std::string& path, double& out) {
  if (!j.is_number()) {
    r.fail(path, "expected a number" + found(j));
    return false;
  }
  const double v = j.get<double>();
  if (!std::isfinite(v)) {
    r.fail(path, "expected a finite number" + found(j));
    return false;
  }
  out = v;
  return true;
}

bool read_int(Reader& r, const Json& j, const std::string& path, int& out,
              const limits::IntRange& range) {
  const std::string expected = fmt::format("expected {}, a whole number from {} to {}",
                                           range.what, range.lo, range.hi);
  if (!j.is_number()) {
    r.fail(path, expected + found(j));
    return false;
  }
  long double v = 0;
  if (j.is_number_unsigned()) v = static_cast<long double>(j.get<std::uint64_t>());
  else if (j.is_number_integer()) v = static_cast<long double>(j.get<std::int64_t>());
  else v = j.get<double>();
  if (std::floor(v) != v || v < range.lo || v > range.hi) {
    r.fail(path, expected + found(j));
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool read_uint64(Reader& r, const Json& j, const std::string& path, std::uint64_t& out) {
  if (j.is_number_unsigned()) {
    out = j.get<std::uint64_t>();
    return true;
  }
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0) {
    out = static_cast<std::uint64_t>(j.get<std::int64_t>());
    return true;
  }
  r.fail(path, "expected a seed, a whole number from 0 to 18446744073709551615" + found(j));
  return false;
}

bool read_bool(Reader& r, const Json& j, const std::string& path, bool& out) {
  if (!j.is_boolean()) {
    r.fail(path, "expected true or false" + found(j));
    return false;
  }
  out = j.get<bool>();
  return true;
}

bool read_string(Reader& r, const Json& j, const std::string& path, std::string& out) {
  if (!j.is_string()) {
    r.fail(path, "expected a string" + found(j));
    return false;
  }
  out = j.get<std::string>();
  return true;
}

/// A fixed-size array of numbers, e.g. [x, y]; `shape` is how the message spells it.
template <int N>
bool read_numbers(Reader& r, const Json& j, const std::string& path, double* out,
                  std::string_view shape) {
  bool ok = j.is_array() && j.size() == N &&
            std::all_of(j.begin(), j.end(), [](const Json& e) { return e.is_number(); });
  if (!ok) {
    std::string what = describe_json(j);
    if (j.is_array() && j.size() == N) {
      // Point at the odd element: "[x, y], found an array whose element 1 is "a"".
      for (std::size_t i = 0; i < j.size(); ++i)
        if (!j[i].is_number()) {
          what = fmt::format("an array whose element {} is {}", i, describe_json(j[i]));
          break;
        }
    }
    r.fail(path, fmt::format("expected {} (numbers), found {}", shape, what));
    return false;
  }
  for (int i = 0; i < N; ++i) {
    const double v = j[i].get<double>();
    if (!std::isfinite(v)) {
      r.fail(path, fmt::format("expected {} with finite numbers, found {}", shape, j.dump()));
      return false;
    }
    out[i] = v;
  }
  return true;
}

bool read_vec2(Reader& r, const Json& j, const std::string& path, glm::dvec2& out) {
  double v[2];
  if (!read_numbers<2>(r, j, path, v, "[x, y]")) return false;
  out = {v[0], v[1]};
  return true;
}
bool read_vec3(Reader& r, const Json& j, const std::string& path, glm::dvec3& out) {
  double v[3];
  if (!read_numbers<3>(r, j, path, v, "[x, y, z]")) return false;
  out = {v[0], v[1], v[2]};
  return true;
}
bool read_vec4(Reader& r, const Json& j, const std::string& path, glm::dvec4& out) {
  double v[4];
  if (!read_numbers<4>(r, j, path, v, "[u0, v0, u1, v1]")) return false;
  out = {v[0], v[1], v[2], v[3]};
  return true;
}

template <class E>
bool read_enum(Reader& r, const Json& j, const std::string& path, E& out, int count) {
  std::vector<std::string_view> names;
  for (int i = 0; i < count; ++i) names.push_back(to_string(static_cast<E>(i)));
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i ? (i + 1 == names.size() ? " or \"" : ", \"") : "\"") + std::string(names[i]) + "\"";
  if (!j.is_string()) {
    r.fail(path, "expected " + list + found(j));
    return false;
  }
  const std::string text = j.get<std::string>();
  if (!parse_enum(text, out)) {
    std::string msg = "expected " + list + found(j);
    const std::string near = closest_of(text, names);
    if (!near.empty()) msg += "; did you mean \"" + near + "\"?";
    r.fail(path, msg);
    return false;
  }
  return true;
}

bool read_param(Reader& r, const Json& j, const std::string& path, ParamValue& out) {
  if (j.is_boolean()) { out = j.get<bool>(); return true; }
  if (j.is_string()) { out = j.get<std::string>(); return true; }
  if (j.is_number()) {
    double v = 0;
    if (!read_number(r, j, path, v)) return false;
    out = v;
    return true;
  }
  if (j.is_array()) {
    std::vector<double> values;
    for (std::size_t i = 0; i < j.size(); ++i) {
      double v = 0;
      if (!j[i].is_number()) {
        r.fail(index_path(path, i), "expected a number (a parameter array holds numbers only)" +
                                        found(j[i]));
        return false;
      }
      if (!read_number(r, j[i], index_path(path, i), v)) return false;
      values.push_back(v);
    }
    out = std::move(values);
    return true;
  }
  r.fail(path, "expected a number, true/false, a string or an array of numbers" + found(j));
  return false;
}

// ---------------------------------------------------------------------------------------------
// Objects: every key read is marked; the rest become Extras at finish().

class Obj {
 public:
  Obj(Reader& r, const Json& j, std::string path) : r_(r), j_(j), path_(std::move(path)) {
    ok_ = j.is_object();
    if (!ok_) r_.fail(path_.empty() ? std::string() : path_, "expected an object" + found(j));
  }
  explicit operator bool() const { return ok_; }
  std::string at(std::string_view key) const { return key_path(path_, key); }
  const std::string& path() const { return path_; }
  Reader& reader() { return r_; }

  /// The value of `key` (marked as known), or nullptr; a missing required key is reported with
  /// what it should hold.
  const Json* take(std::string_view key, Req req = Optional, std::string_view expected = {}) {
    known_.emplace_back(key);
    auto it = j_.find(std::string(key));
    if (it == j_.end()) {
      if (req == Required)
        r_.fail(at(key), "required key missing: expected " + std::string(expected));
      return nullptr;
    }
    return &*it;
  }
  /// Marks a key as known without reading it (keys handled elsewhere).
  void known(std::string_view key) { known_.emplace_back(key); }

  bool number(std::string_view key, double& out, Req req = Optional) {
    const Json* v = take(key, req, "a number");
    return v && read_number(r_, *v, at(key), out);
  }
  bool integer(std::string_view key, int& out, const limits::IntRange& range,
               Req req = Optional) {
    const Json* v = take(key, req, range.what);
    return v && read_int(r_, *v, at(key), out, range);
  }
  bool boolean(std::string_view key, bool& out) {
    const Json* v = take(key);
    return v && read_bool(r_, *v, at(key), out);
  }
  bool string(std::string_view key, std::string& out, Req req = Optional,
              std::string_view expected = "a string") {
    const Json* v = take(key, req, expected);
    return v && read_string(r_, *v, at(key), out);
  }
  bool vec2(std::string_view key, glm::dvec2& out) {
    const Json* v = take(key);
    return v && read_vec2(r_, *v, at(key), out);
  }
  bool vec3(std::string_view key, glm::dvec3& out, Req req = Optional) {
    const Json* v = take(key, req, "[x, y, z]");
    return v && read_vec3(r_, *v, at(key), out);
  }
  bool uint64(std::string_view key, std::uint64_t& out) {
    const Json* v = take(key);
    return v && read_uint64(r_, *v, at(key), out);
  }
  bool optional_uint64(std::string_view key, std::optional<std::uint64_t>& out) {
    const Json* v = take(key);
    if (!v || v->is_null()) return false;  // null = not set, as the writer never writes it
    std::uint64_t s = 0;
    if (!read_uint64(r_, *v, at(key), s)) return false;
    out = s;
    return true;
  }
  template <class E>
  bool enumeration(std::string_view key, E& out, int count, Req req = Optional) {
    std::string list;
    for (int i = 0; i < count; ++i)
      list += (i ? ", \"" : "\"") + std::string(to_string(static_cast<E>(i))) + "\"";
    const Json* v = take(key, req, "one of " + list);
    return v && read_enum(r_, *v, at(key), out, count);
  }
  /// An array whose elements are read by `read(reader, json, path, T&)`.
  template <class T, class F>
  bool array(std::string_view key, std::vector<T>& out, F&& read, Req req = Optional,
             std::string_view expected = "an array") {
    const Json* v = take(key, req, expected);
    if (!v) return false;
    if (!v->is_array()) {
      r_.fail(at(key), "expected " + std::string(expected) + found(*v));
      return false;
    }
    out.clear();
    out.resize(v->size());
    for (std::size_t i = 0; i < v->size(); ++i) read(r_, (*v)[i], index_path(at(key), i), out[i]);
    return true;
  }
  bool indices(std::string_view key, std::vector<int>& out, Req req = Optional) {
    return array(key, out, [](Reader& r, const Json& j, const std::string& p, int& d) {
      read_int(r, j, p, d, limits::kIndex);
    }, req, "an array of indices");
  }
  template <class T, class F>
  bool object(std::string_view key, T& out, F&& read) {
    const Json* v = take(key);
    if (!v) return false;
    read(r_, *v, at(key), out);
    return true;
  }
  bool params(std::string_view key, Params& out) {
    const Json* v = take(key);
    if (!v) return false;
    if (!v->is_object()) {
      r_.fail(at(key), "expected an object of parameters" + found(*v));
      return false;
    }
    out.clear();
    for (auto it = v->begin(); it != v->end(); ++it) {
      ParamValue p;
      if (read_param(r_, it.value(), at(key) + "." + it.key(), p)) out[it.key()] = std::move(p);
    }
    return true;
  }

  /// Unknown keys as raw JSON text (and, when collecting, a warning each).
  Extras finish() {
    Extras extras;
    if (!ok_) return extras;
    std::vector<std::string_view> known(known_.begin(), known_.end());
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
      extras[it.key()] = it.value().dump();
      if (r_.collect()) {
        std::string msg = "unknown key, kept as it is but not used by this build";
        const std::string near = closest_of(it.key(), known);
        if (!near.empty()) msg += "; did you mean \"" + near + "\"?";
        r_.warn(at(it.key()), msg);
      }
    }
    return extras;
  }

 private:
  Reader& r_;
  const Json& j_;
  std::string path_;
  std::vector<std::string> known_;
  bool ok_ = false;
};

// ---------------------------------------------------------------------------------------------
// Described parameters (param_schema.h): one reader for every field of every stage's table.

/// What a missing required key should hold, for "required key missing: expected ...".
std::string expected_text(const ParamDesc& d) {
  switch (d.type) {
    case ParamType::Enum: {
      std::string list;
      for (std::size_t i = 0; i < d.options.size(); ++i)
        list += (i ? ", \"" : "\"") + std::string(d.options[i]) + "\"";
      return "one of " + list;
    }
    case ParamType::Vec2: return "[x, y]";
    case ParamType::Vec3: return "[x, y, z]";
    case ParamType::Color: return "[r, g, b]";
    case ParamType::Int: return std::string(d.what);
    case ParamType::Bool: return "true or false";
    case ParamType::FloatList: return "an array of numbers";
    case ParamType::String:
    case ParamType::Path: return "a string";
    default: return "a number";
  }
}

/// One JSON value as the description's type (no range check but for integers, which must fit
/// before they are narrowed; validate.cpp checks the rest).
bool read_described(Reader& r, const Json& j, const std::string& path, const ParamDesc& d,
                    ParamValue& out) {
  switch (d.type) {
    case ParamType::Bool: {
      bool b = false;
      if (!read_bool(r, j, path, b)) return false;
      out = b;
      return true;
    }
    case ParamType::Int: {
      int i = 0;
      const limits::IntRange range{static_cast<long long>(d.min), static_cast<long long>(d.max),
                                   d.what.data()};
      if (!read_int(r, j, path, i, range)) return false;
      out = static_cast<double>(i);
      return true;
    }
    case ParamType::Float: {
      double x = 0;
      if (!read_number(r, j, path, x)) return false;
      out = x;
      return true;
    }
    case ParamType::Enum: {
      std::string list;
      for (std::size_t i = 0; i < d.options.size(); ++i)
        list += (i ? (i + 1 == d.options.size() ? " or \"" : ", \"") : "\"") +
                std::string(d.options[i]) + "\"";
      const std::string text = j.is_string() ? j.get<std::string>() : std::string();
      for (std::string_view o : d.options)
        if (j.is_string() && text == o) {
          out = text;
          return true;
        }
      std::string msg = "expected " + list + found(j);
      if (j.is_string()) {
        const std::string near = closest_of(text, d.options);
        if (!near.empty()) msg += "; did you mean \"" + near + "\"?";
      }
      r.fail(path, msg);
      return false;
    }
    case ParamType::String:
    case ParamType::Path: {
      std::string s;
      if (!read_string(r, j, path, s)) return false;
      out = std::move(s);
      return true;
    }
    case ParamType::Vec2:
    case ParamType::Vec3:
    case ParamType::Color: {
      double v[3] = {0, 0, 0};
      const bool ok = d.type == ParamType::Vec2
                          ? read_numbers<2>(r, j, path, v, "[x, y]")
                          : read_numbers<3>(r, j, path, v, d.type == ParamType::Color ? "[r, g, b]"
                                                                                      : "[x, y, z]");
      if (!ok) return false;
      out = std::vector<double>(v, v + (d.type == ParamType::Vec2 ? 2 : 3));
      return true;
    }
    case ParamType::FloatList: {
      if (!j.is_array()) {
        r.fail(path, "expected an array of numbers" + found(j));
        return false;
      }
      std::vector<double> values(j.size(), 0.0);
      for (std::size_t i = 0; i < j.size(); ++i) read_number(r, j[i], index_path(path, i), values[i]);
      out = std::move(values);
      return true;
    }
  }
  return false;
}

/// Reads every relevant described key of `o` into the bound struct `object`. Keys are read in
/// table order, so a when_key (bounds' "mode") is read before the keys that depend on it; an
/// irrelevant key is left unread and kept as an unknown key, as the hand-written readers did.
void read_fields(Obj& o, std::span<const ParamDesc> descs, void* object) {
  for (const ParamDesc& d : descs) {
    if (!relevant_in(d, descs, object)) continue;
    const Json* v = o.take(d.name, d.required ? Required : Optional, expected_text(d));
    ParamValue value;
    if (v && read_described(o.reader(), *v, o.at(d.name), d, value)) set_bound(d, object, value);
  }
}

/// A whole object that holds only the described keys of group `group` (and unknown ones).
template <class T>
void read_group(Reader& r, const Json& j, const std::string& path, std::string_view group,
                T& out) {
  Obj o(r, j, path);
  if (!o) return;
  read_fields(o, find_group(group)->params, &out);
  out.extras = o.finish();
}

// ---------------------------------------------------------------------------------------------
// One function per struct of document.h.

void read_landmark(Reader& r, const Json& j, const std::string& path, Landmark& out) {
  Obj o(r, j, path);
  if (!o) return;
  if (const Json* v = o.take("photo", Required, "[x, y] in photo pixels"))
    read_vec2(r, *v, o.at("photo"), out.photo);
  if (const Json* v = o.take("head", Required, "[u, v] in head-view cm"))
    read_vec2(r, *v, o.at("head"), out.head);
  out.extras = o.finish();
}

void read_alignment(Reader& r, const Json& j, const std::string& path, Alignment& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.number("scale", out.scale);
  o.number("rotation", out.rotation);
  o.vec2("translation", out.translation);
  o.array("landmarks", out.landmarks, read_landmark, Optional,
          "an array of {\"photo\": [x, y], \"head\": [u, v]} pairs");
  out.extras = o.finish();
}

void read_depth(Reader& r, const Json& j, const std::string& path, DepthOverride& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.integer("point", out.point, limits::kIndex, Required);
  o.integer("view", out.view, limits::kIndex);  // optional: a record, see DepthOverride
  o.number("depth", out.depth, Required);
  out.extras = o.finish();
}

void read_point(Reader& r, const Json& j, const std::string& path, glm::dvec2& out) {
  read_vec2(r, j, path, out);
}

void read_stroke(Reader& r, const Json& j, const std::string& path, Stroke& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.array("points", out.points, read_point, Required,
          "an array of [x, y] control points in photo pixels");
  o.enumeration("kind", out.kind, 2);
  o.enumeration("role", out.role, 2);
  o.boolean("snap", out.snap);
  o.array("depths", out.depths, read_depth, Optional,
          "an array of {\"point\", \"view\", \"depth\"} overrides");
  out.extras = o.finish();
}

void read_mask_edit(Reader& r, const Json& j, const std::string& path, MaskEdit& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.enumeration("mode", out.mode, 2);
  o.number("radius", out.radius);
  o.array("points", out.points, read_point, Required,
          "an array of [x, y] brush positions in photo pixels");
  out.extras = o.finish();
}

void read_mask(Reader& r, const Json& j, const std::string& path, HairMask& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.enumeration("source", out.source, 4);
  o.array("edits", out.edits, read_mask_edit, Optional,
          "an array of {\"mode\", \"radius\", \"points\"} brush strokes");
  out.extras = o.finish();
}

void read_view(Reader& r, const Json& j, const std::string& path, View& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.string("photo", out.photo, Required, "the photo's path, relative to the project file");
  o.enumeration("side", out.side, 5, Required);
  // yaw only means something for side "other"; elsewhere it is left as an unknown key.
  if (out.side == ViewSide::Other) o.number("yaw", out.yaw);
  o.object("alignment", out.alignment, read_alignment);
  o.array("strokes", out.strokes, read_stroke);
  o.object("mask", out.mask, read_mask);
  o.number("photo_weight", out.photo_weight);
  out.extras = o.finish();
}

void read_stroke_ref(Reader& r, const Json& j, const std::string& path, StrokeRef& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.integer("view", out.view, limits::kIndex, Required);
  o.integer("stroke", out.stroke, limits::kIndex, Required);
  out.extras = o.finish();
}

void read_surface(Reader& r, const Json& j, const std::string& path, Surface& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.array("strokes", out.strokes, read_stroke_ref, Required,
          "an array of {\"view\": i, \"stroke\": j} references");
  o.integer("samples", out.samples, limits::kSurfaceSamples);
  out.extras = o.finish();
}

void read_transform(Reader& r, const Json& j, const std::string& path, TemplateTransform& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.vec3("translate", out.translate);
  o.vec3("rotate", out.rotate);
  o.vec3("scale", out.scale);
  out.extras = o.finish();
}

void read_template(Reader& r, const Json& j, const std::string& path, Template& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.string("name", out.name, Required, "the template's name, e.g. \"bun\"");
  o.object("transform", out.transform, read_transform);
  o.params("params", out.params);
  out.extras = o.finish();
}

void read_scalp(Reader& r, const Json& j, const std::string& path, Scalp& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.indices("vertices", out.vertices);
  if (const Json* v = o.take("uv_range")) {
    glm::dvec4 uv;
    if (read_vec4(r, *v, o.at("uv_range"), uv)) out.uv_range = uv;
  }
  out.extras = o.finish();
}

void read_head(Reader& r, const Json& j, const std::string& path, Head& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.enumeration("kind", out.kind, 2, Required);
  if (out.kind == HeadKind::Mesh) {
    o.string("mesh", out.mesh, Required, "the mesh file's path, relative to the project file");
    if (!o.object("scalp", out.scalp, read_scalp))
      r.fail(o.at("scalp"), "required key missing for a head of kind \"mesh\": expected "
                            "{\"vertices\": [...]} or {\"uv_range\": [u0, v0, u1, v1]}");
  }
  out.extras = o.finish();
}

void read_bounds(Reader& r, const Json& j, const std::string& path, Bounds& out) {
  read_group(r, j, path, "volume.bounds", out);
}

void read_volume_edit(Reader& r, const Json& j, const std::string& path, VolumeEdit& out) {
  Obj o(r, j, path);
  if (!o) return;
  if (!o.enumeration("op", out.op, 9, Required)) {
    out.extras = o.finish();
    return;
  }
  if (out.op == VolumeOp::SelectBox) out.shape = RegionShape::Box;
  if (out.op == VolumeOp::SelectSphere) out.shape = RegionShape::Sphere;
  if (out.op == VolumeOp::Unselect) o.enumeration("shape", out.shape, 3);
  if (out.op == VolumeOp::SelectBox || out.op == VolumeOp::SelectSphere)
    o.enumeration("mode", out.mode, 2);
  if (out.shape == RegionShape::Box) {
    o.vec3("min", out.min, Required);
    o.vec3("max", out.max, Required);
  } else if (out.shape == RegionShape::Sphere) {
    o.vec3("center", out.center, Required);
    o.number("radius", out.radius, Required);
  }
  out.extras = o.finish();
}

void read_hull(Reader& r, const Json& j, const std::string& path, Hull& out) {
  read_group(r, j, path, "volume.hull", out);
}

void read_volume(Reader& r, const Json& j, const std::string& path, Volume& out) {
  Obj o(r, j, path);
  if (!o) return;
  read_fields(o, find_group("volume")->params, &out);
  o.object("bounds", out.bounds, read_bounds);
  o.object("hull", out.hull, read_hull);
  o.array("edits", out.edits, read_volume_edit, Optional, "an array of volume edits");
  out.extras = o.finish();
}

void read_imaging(Reader& r, const Json& j, const std::string& path, ImagingParams& out) {
  read_group(r, j, path, "parameters.imaging", out);
}

void read_field(Reader& r, const Json& j, const std::string& path, FieldParams& out) {
  read_group(r, j, path, "parameters.field", out);
}

void read_sketch(Reader& r, const Json& j, const std::string& path, SketchParams& out) {
  read_group(r, j, path, "parameters.sketch", out);
}

void read_growth(Reader& r, const Json& j, const std::string& path, GrowthParams& out) {
  read_group(r, j, path, "parameters.growth", out);
}

// Both lights share one table (their defaults differ, their keys and ranges do not).
void read_light(Reader& r, const Json& j, const std::string& path, Light& out) {
  read_group(r, j, path, "parameters.render.key_light", out);
}

void read_render(Reader& r, const Json& j, const std::string& path, RenderParams& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.object("key_light", out.key_light, read_light);
  o.object("fill_light", out.fill_light, read_light);
  read_fields(o, find_group("parameters.render")->params, &out);
  out.extras = o.finish();
}

void read_parameters(Reader& r, const Json& j, const std::string& path, Parameters& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.object("imaging", out.imaging, read_imaging);
  o.object("sketch", out.sketch, read_sketch);
  o.object("field", out.field, read_field);
  o.object("growth", out.growth, read_growth);
  o.object("render", out.render, read_render);
  out.extras = o.finish();
}

void read_seeds(Reader& r, const Json& j, const std::string& path, Seeds& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.uint64("project", out.project);
  o.optional_uint64("growth", out.growth);
  out.extras = o.finish();
}

void read_selection(Reader& r, const Json& j, const std::string& path, Selection& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.enumeration("kind", out.kind, kSelectionKindCount, Required);
  const bool screen = out.kind == SelectionKind::ScreenRect ||
                      out.kind == SelectionKind::ScreenLasso ||
                      out.kind == SelectionKind::ScreenCircle;
  if (out.kind == SelectionKind::Box) {
    o.vec3("min", out.min, Required);
    o.vec3("max", out.max, Required);
  } else if (out.kind == SelectionKind::Sphere) {
    o.vec3("center", out.center, Required);
    o.number("radius", out.radius, Required);
  } else if (out.kind == SelectionKind::Strands) {
    o.indices("strands", out.strands, Required);
  }
  if (screen) {
    if (const Json* v = o.take("view_projection", Required,
                               "the view's world-to-clip matrix, 16 numbers column-major"))
      read_numbers<16>(r, *v, o.at("view_projection"), out.view_projection.data(),
                       "16 numbers (a 4x4 matrix, column-major)");
    if (const Json* v = o.take("viewport", Required, "[w, h] in pixels"))
      read_vec2(r, *v, o.at("viewport"), out.viewport);
  }
  if (out.kind == SelectionKind::ScreenRect) {
    if (const Json* v = o.take("rect", Required, "[x0, y0, x1, y1] in pixels")) {
      double q[4];
      if (read_numbers<4>(r, *v, o.at("rect"), q, "[x0, y0, x1, y1]"))
        out.rect = {q[0], q[1], q[2], q[3]};
    }
  } else if (out.kind == SelectionKind::ScreenLasso) {
    o.array("polygon", out.polygon,
            [](Reader& rr, const Json& e, const std::string& p, glm::dvec2& v) {
              read_vec2(rr, e, p, v);
            },
            Required, "an array of [x, y] points in pixels");
  } else if (out.kind == SelectionKind::ScreenCircle) {
    if (const Json* v = o.take("center", Required, "[x, y] in pixels"))
      read_vec2(r, *v, o.at("center"), out.pixel_center);
    o.number("radius", out.radius, Required);
  } else if (out.kind == SelectionKind::UvRect) {
    if (const Json* v = o.take("uv_min", Required, "[u, v] in [0, 1]"))
      read_vec2(r, *v, o.at("uv_min"), out.uv_min);
    if (const Json* v = o.take("uv_max", Required, "[u, v] in [0, 1]"))
      read_vec2(r, *v, o.at("uv_max"), out.uv_max);
  } else if (out.kind == SelectionKind::UvCircle) {
    if (const Json* v = o.take("uv_center", Required, "[u, v] in [0, 1]"))
      read_vec2(r, *v, o.at("uv_center"), out.uv_center);
    o.number("uv_radius", out.uv_radius, Required);
  }
  SelectionTest test = SelectionTest::Root;
  if (o.enumeration("test", test, 2)) out.test = test;
  o.boolean("invert", out.invert);
  out.extras = o.finish();
}

void read_step(Reader& r, const Json& j, const std::string& path, StylingStep& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.string("tool", out.tool, Required, "the styling tool's name, e.g. \"cut\"");
  o.params("params", out.params);
  o.optional_uint64("seed", out.seed);
  o.object("selection", out.selection, read_selection);
  o.string("name", out.name);
  o.boolean("enabled", out.enabled);
  out.extras = o.finish();
}

void read_tie(Reader& r, const Json& j, const std::string& path, Tie& out) {
  Obj o(r, j, path);
  if (!o) return;
  o.vec3("center", out.center, Required);
  o.vec3("normal", out.normal);
  o.number("radius", out.radius);
  o.object("region", out.region, read_selection);
  out.extras = o.finish();
}

void read_document(Reader& r, const Json& j, Document& out) {
  Obj o(r, j, "");
  if (!o) return;
  o.known("format");   // checked by read_text
  o.known("version");
  o.string("name", out.name);
  o.object("head", out.head, read_head);
  o.array("views", out.views, read_view, Optional, "an array of views");
  o.array("surfaces", out.surfaces, read_surface, Optional, "an array of guide surfaces");
  o.array("templates", out.templates, read_template, Optional, "an array of templates");
  o.object("volume", out.volume, read_volume);
  o.object("parameters", out.parameters, read_parameters);
  o.object("seeds", out.seeds, read_seeds);
  o.array("styling", out.styling, read_step, Optional, "an array of styling steps");
  o.array("ties", out.ties, read_tie, Optional,
          "an array of ties {\"center\", \"normal\", \"radius\", \"region\"}");
  out.extras = o.finish();
}

// ---------------------------------------------------------------------------------------------
// Versions and migration.

struct Version {
  int major = 0, minor = 0;
};

bool parse_version(const std::string& s, Version& v) {
  const auto dot = s.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) return false;
  auto digits = [](std::string_view t) {
    return t.size() <= 6 && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string_view a(s.data(), dot), b(s.data() + dot + 1, s.size() - dot - 1);
  if (!digits(a) || !digits(b)) return false;
  v.major = std::stoi(std::string(a));
  v.minor = std::stoi(std::string(b));
  return true;
}

void rename_key(Json& obj, const char* from, const char* to) {
  if (!obj.is_object() || !obj.contains(from) || obj.contains(to)) return;
  obj[to] = std::move(obj[from]);
  obj.erase(from);
}

/// Rewrites a 0.x file (the 0.9 layout, document.h) into the 1.0 layout, in place.
void migrate_from_0_9(Json& root) {
  rename_key(root, "photos", "views");
  if (root.contains("views") && root["views"].is_array()) {
    for (Json& view : root["views"]) {
      rename_key(view, "file", "photo");
      rename_key(view, "align", "alignment");
      if (view.is_object() && view.contains("alignment")) {
        Json& a = view["alignment"];
        if (a.is_object() && a.contains("rotation") && a["rotation"].is_number())
          a["rotation"] = a["rotation"].get<double>() * 180.0 / 3.14159265358979323846;
      }
      if (view.is_object() && view.contains("strokes") && view["strokes"].is_array())
        for (Json& stroke : view["strokes"]) rename_key(stroke, "ctrl", "points");
    }
  }
  if (root.contains("seed") && !root.contains("seeds")) {
    root["seeds"] = Json::object({{"project", root["seed"]}});
    root.erase("seed");
  }
  if (root.contains("cell_size")) {
    if (!root.contains("volume")) root["volume"] = Json::object();
    if (root["volume"].is_object() && !root["volume"].contains("cell_size")) {
      root["volume"]["cell_size"] = root["cell_size"];
      root.erase("cell_size");
    }
  }
}

/// A 1.0 path in the names of the 0.9 file it was migrated from.
std::string path_in_0_9(const std::string& path) {
  // Split into segments "views[0]", "alignment", ...; rename by position.
  std::vector<std::string> seg;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    seg.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  auto base = [](const std::string& s) { return s.substr(0, s.find('[')); };
  auto rest = [](const std::string& s) {
    const auto b = s.find('[');
    return b == std::string::npos ? std::string() : s.substr(b);
  };
  if (!seg.empty() && base(seg[0]) == "views") {
    seg[0] = "photos" + rest(seg[0]);
    if (seg.size() > 1 && seg[1] == "photo") seg[1] = "file";
    if (seg.size() > 1 && seg[1] == "alignment") seg[1] = "align";
    if (seg.size() > 2 && base(seg[1]) == "strokes" && base(seg[2]) == "points")
      seg[2] = "ctrl" + rest(seg[2]);
  } else if (seg.size() == 2 && seg[0] == "seeds" && seg[1] == "project") {
    seg = {"seed"};
  } else if (seg.size() == 2 && seg[0] == "volume" && seg[1] == "cell_size") {
    seg = {"cell_size"};
  }
  std::string out;
  for (std::size_t i = 0; i < seg.size(); ++i) out += (i ? "." : "") + seg[i];
  return out;
}

std::pair<int, int> line_column(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  int line = 1, col = 1;
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') { ++line; col = 1; }
    else ++col;
  }
  return {line, col};
}

/// Parses JSON and reads the document into `doc`; problems go to `r` (throws Stop in
/// first-error mode). Returns false when nothing more can be checked (syntax, format, version).
bool read_text(Reader& r, std::string_view text, Document& doc) {
  // Before parsing: deeper nesting would overflow the stack in the tree's recursive walks.
  if (const JsonDepth d = scan_json_depth(text); d.too_deep()) {
    r.fail("", json_depth_message(d, "a Coif project", 6,
                                  "the file is corrupt or not a Coif project; open a saved copy "
                                  "(NAME.coif.bak) instead"));
    return false;
  }
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    // nlohmann's byte is the 1-based offset of the last character read.
    const auto [line, col] = line_column(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    const auto colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    std::string msg = fmt::format("line {}, column {}: invalid JSON: {}", line, col, what);
    const auto u8 = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
      msg += " (the file is empty)";
    else if (text.size() >= 2 && ((u8(0) == 0xFF && u8(1) == 0xFE) || (u8(0) == 0xFE && u8(1) == 0xFF)))
      msg += " (the file is UTF-16 text: save it as UTF-8)";
    else if (text.find('\0') != std::string_view::npos)
      msg += " (the file holds binary data, not JSON text: is it a Coif project?)";
    else if (e.byte >= text.size())
      msg += " (the file ends too early: is it truncated?)";
    r.fail("", msg);
    return false;
  } catch (const Json::exception& e) {
    // Number overflow (1e400) and the like: no position from nlohmann, so name the token.
    std::string what = e.what();
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    r.fail("", "invalid JSON: " + what + " (numbers must be finite doubles)");
    return false;
  }
  if (!root.is_object()) {
    r.fail("", "expected a JSON object {...} at the top level of a Coif project" + found(root));
    return false;
  }
  const auto fmt_it = root.find("format");
  if (fmt_it == root.end()) {
    r.fail("format", fmt::format("required key missing: expected \"{}\" (is this a Coif project "
                                 "file?)", kFormatName));
    return false;
  }
  if (!fmt_it->is_string() || fmt_it->get<std::string>() != kFormatName) {
    r.fail("format", fmt::format("expected \"{}\"{} (is this a Coif project file?)", kFormatName,
                                 found(*fmt_it)));
    return false;
  }
  const auto ver_it = root.find("version");
  Version v;
  if (ver_it == root.end()) {
    r.fail("version", fmt::format("required key missing: expected a \"MAJOR.MINOR\" string such "
                                  "as \"{}.{}\"", kFormatMajor, kFormatMinor));
    return false;
  }
  if (!ver_it->is_string() || !parse_version(ver_it->get<std::string>(), v)) {
    r.fail("version", fmt::format("expected a \"MAJOR.MINOR\" string such as \"{}.{}\"{}",
                                  kFormatMajor, kFormatMinor, found(*ver_it)));
    return false;
  }
  if (v.major > kFormatMajor) {
    r.fail("version", fmt::format("written by a newer Coif (format {}.x); this build reads {}.x: "
                                  "update Coif", v.major, kFormatMajor));
    return false;
  }
  if (v.major == 0) {
    migrate_from_0_9(root);
    r.path_in_file = &path_in_0_9;
    r.warn("version", fmt::format("format {}.{} migrated to {}.{}; saving writes format {}.{}",
                                  v.major, v.minor, kFormatMajor, kFormatMinor, kFormatMajor,
                                  kFormatMinor));
  } else if (v.minor > kFormatMinor) {
    r.warn("version", fmt::format("written by a newer Coif (format {}.{}); this build reads "
                                  "{}.{}: keys it does not know are kept but not used",
                                  v.major, v.minor, kFormatMajor, kFormatMinor));
  }
  read_document(r, root, doc);
  return true;
}

Result<std::string> read_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status))
    return not_found("project file not found (check the path: " + fs::absolute(path).string() +
                     ")");
  if (fs::is_directory(status))
    return bad_input("is a folder, not a project file: name the .coif file inside it");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > (std::uintmax_t{256} << 20))
    return bad_input(fmt::format("{} bytes is too large for a project file (photos and meshes "
                                 "are referenced by path, not embedded)", size));
  std::ifstream in(path, std::ios::binary);
  if (!in) return io_error("cannot open the file for reading (check its permissions)");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) return io_error("reading failed");
  return s.str();
}

/// Maps problem paths back to the file's own names and drops value problems on fields that
/// already had a structural problem (their values are defaults, not the user's).
void finish_paths(const Reader& r, std::vector<Problem>& problems) {
  if (!r.path_in_file) return;
  for (Problem& p : problems)
    if (!p.path.empty()) p.path = r.path_in_file(p.path);
}

bool under(const std::string& path, const std::string& prefix) {
  if (prefix.empty()) return true;
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  return path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

Error problem_error(const Problem& p, std::string_view source_name) {
  Error e{p.kind, p.text()};
  if (!source_name.empty()) e.prepend(source_name);
  return e;
}

void report_warnings(const std::vector<Problem>& warnings, std::string_view source_name,
                     std::vector<Problem>* r_warnings) {
  for (const Problem& w : warnings) {
    log::warning("{}{}{}", source_name, source_name.empty() ? "" : ": ", w.text());
    if (r_warnings) r_warnings->push_back(w);
  }
}

}  // namespace

Result<Document> parse_project(std::string_view json, std::string_view source_name,
                               const std::filesystem::path& base_dir,
                               std::vector<Problem>* r_warnings) {
  Reader r(false);
  Document doc;
  try {
    read_text(r, json, doc);
  } catch (Stop& stop) {
    std::vector<Problem> one{std::move(stop.problem)};
    finish_paths(r, one);
    return problem_error(one.front(), source_name);
  }
  std::vector<Problem> problems = validate_all(doc);
  if (!problems.empty()) {
    finish_paths(r, problems);
    return problem_error(problems.front(), source_name);
  }
  finish_paths(r, r.warnings);
  report_warnings(r.warnings, source_name, r_warnings);
  doc.base_dir = base_dir;
  return doc;
}

Result<Document> load_project(const std::filesystem::path& path, const LoadOptions& options) {
  auto text = read_file(path);
  if (!text) return std::move(text.error().prepend(path.string()));
  auto doc = parse_project(*text, path.string(), path.parent_path(), options.r_warnings);
  if (!doc) return doc;
  if (options.check_files) {
    const std::vector<Problem> missing = check_files(*doc);
    if (!missing.empty()) return problem_error(missing.front(), path.string());
  }
  return doc;
}

std::vector<Problem> check_project_text(std::string_view json,
                                        const std::filesystem::path& base_dir) {
  Reader r(true);
  Document doc;
  if (!read_text(r, json, doc)) {
    std::vector<Problem> out = r.problems;
    out.insert(out.end(), r.warnings.begin(), r.warnings.end());
    return out;
  }
  doc.base_dir = base_dir;
  std::vector<Problem> out = r.problems;
  for (Problem& p : validate_all(doc)) {
    const bool shadowed = std::any_of(r.problems.begin(), r.problems.end(),
                                      [&](const Problem& s) { return under(p.path, s.path); });
    if (!shadowed) out.push_back(std::move(p));
  }
  for (Problem& p : check_files(doc)) out.push_back(std::move(p));
  out.insert(out.end(), r.warnings.begin(), r.warnings.end());
  finish_paths(r, out);
  return out;
}

std::vector<Problem> check_project(const std::filesystem::path& path) {
  auto text = read_file(path);
  if (!text) return {Problem{Severity::Error, text.error().kind, "", text.error().message}};
  return check_project_text(*text, path.parent_path());
}

}  // namespace coif::project
