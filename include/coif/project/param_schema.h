#pragma once
// One description per parameter (STYLE.md 14, Blender's node declarations): every parameter a
// stage or a styling tool takes is declared once, as a ParamDesc (JSON name, type, default,
// range, unit, one-line help, and the struct member it binds to), and the project reader, the
// writer, validate (`coif check`), the styling stage's step checks, `coif params` and the app's
// panel all walk these tables instead of knowing each field themselves.
//
// Values travel as ParamValue (document.h): Float and Int as double, Bool as bool, String and
// Path as std::string, Enum as the value's name (std::string), Vec2 / Vec3 / Color / FloatList as
// std::vector<double>. The binding (get / set) converts to and from the struct's own member type;
// enums are bound by the index of their name in `options`.
//
// The document's own groups (parameters.growth, volume.hull, ...) are listed here; the styling
// tools' tables live with the tools (styling/tool_schema.h) and use the same ParamDesc.
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "coif/core/result.h"
#include "coif/project/dirty.h"
#include "coif/project/document.h"

namespace coif::project {

enum class ParamType {
  Bool,
  Int,        ///< whole number within [min, max]
  Float,      ///< finite number within [min, max]
  Enum,       ///< one of `options`
  String,     ///< free text
  Path,       ///< a file path, relative to the project file ("" = none)
  Vec2,       ///< [x, y], every element within [min, max]
  Vec3,       ///< [x, y, z], every element within [min, max]
  Color,      ///< [r, g, b] linear, every element within [min, max]
  FloatList,  ///< min_count..max_count numbers, each within [min, max]
};
std::string_view to_string(ParamType t);

/// How range messages are worded: the document's ("expected a length greater than 0 and at most
/// 500 cm, found -35") or the styling steps' ("expected a number > 0, found -35"). Two wordings
/// because existing messages (and the tests that pin them) differ; the numbers come from one place.
enum class MessageStyle { Document, Tool };

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct ParamDesc {
  std::string_view name;                ///< JSON key
  ParamType type = ParamType::Float;
  ParamValue default_value;             ///< the bound struct's default, as a ParamValue
  double min = -kUnbounded;             ///< Int, Float and every element of the vector types
  double max = kUnbounded;
  bool min_open = false;                ///< min excluded
  bool max_open = false;                ///< max excluded
  std::string_view unit;                ///< "cm", "px", "degrees", ... or "" (a ratio, a count)
  std::string_view help;                ///< one line: what it does, for tooltips and the guide
  std::string_view what;                ///< noun phrase for document messages: "a length"
  std::vector<std::string_view> options;  ///< Enum: the names, in the enum's order
  int min_count = 0, max_count = 0;     ///< FloatList: element count
  std::string_view items;               ///< FloatList: plural noun for count messages: "scales"
  /// Non-empty: 0 is accepted too, outside the range, and means this ("the median of the
  /// region's strands").
  std::string_view zero_means;
  bool required = false;                ///< the key must be present (when relevant)
  /// Omitted when writing while equal to the default (keys added after files were saved).
  bool omit_default = false;
  /// Relevant only while the sibling parameter `when_key` has one of `when_values` (cut's
  /// plane_point only in mode "plane"); irrelevant keys are not read, written or shown.
  std::string_view when_key;
  std::vector<std::string_view> when_values;

  /// Binding to the member of the group's struct (the object pointer is that struct), raw:
  /// an Enum travels as its index (a double) here; use get_bound / set_bound.
  ParamValue (*get)(const void* object) = nullptr;
  void (*set)(void* object, const ParamValue& value) = nullptr;
};

/// The bound member's value as the description's type (an Enum by name).
ParamValue get_bound(const ParamDesc& d, const void* object);
/// Sets the bound member from a value that passed check_value (an Enum by name).
void set_bound(const ParamDesc& d, void* object, const ParamValue& value);

/// "greater than 0 and at most 500 cm" (Document) / "> 0 and <= 500" (Tool); "" when unbounded.
std::string range_text(const ParamDesc& d, MessageStyle style);
/// How a value looks in messages and the guide: 25, true, "gravity", [0, 1, 0].
std::string format_value(const ParamValue& v);
/// The value's problem against the description (type, finiteness, range, option, count) as
/// "expected ..., found ...", or "" when it fits. No path: callers prefix it.
std::string check_value(const ParamDesc& d, const ParamValue& v, MessageStyle style);
/// Whether a number lies within [min, max] (open ends excluded; never for NaN or infinity).
bool in_range(const ParamDesc& d, double v);

/// Whether `d` applies given its siblings' values (see when_key); `value_of` looks one up.
template <class F>
bool relevant(const ParamDesc& d, F&& value_of) {
  if (d.when_key.empty()) return true;
  const std::optional<ParamValue> v = value_of(d.when_key);
  if (!v) return false;
  const std::string* s = std::get_if<std::string>(&*v);
  for (std::string_view w : d.when_values)
    if (s && *s == w) return true;
  return false;
}
/// relevant() over a bound struct.
bool relevant_in(const ParamDesc& d, std::span<const ParamDesc> group, const void* object);
const ParamDesc* find_param(std::span<const ParamDesc> group, std::string_view name);

/// A JSON object of the document holding parameters, e.g. "parameters.growth".
struct ParamGroup {
  std::string_view path;   ///< JSON path of the object in a project
  std::string_view title;  ///< "Growth"
  std::string_view help;
  Stage stage;             ///< the first stage a change dirties
  std::vector<ParamDesc> params;
  void* (*locate)(Document& doc) = nullptr;  ///< the bound struct inside a document
  const void* (*clocate)(const Document& doc) = nullptr;
};

/// Every parameter group of the document, in file order.
std::span<const ParamGroup> document_groups();
const ParamGroup* find_group(std::string_view path);

/// "parameters.growth.length" -> its group and description (nullptr when unknown).
struct ParamRef {
  const ParamGroup* group = nullptr;
  const ParamDesc* desc = nullptr;
};
ParamRef find_document_param(std::string_view path);

/// The value at a parameter's path ("parameters.growth.length").
Result<ParamValue> get_param(const Document& doc, std::string_view path);
/// Sets a parameter: the value must have the parameter's type and range (the message names the
/// path, the range and the fix); the rest of the document is not checked here.
Status set_param(Document& doc, std::string_view path, const ParamValue& value);

/// The parameter reference in Markdown (one table per group and per styling tool's table
/// passed in), for `coif params --markdown` and the user guide.
struct ParamTable {
  std::string title;
  std::string path;
  std::string help;
  std::span<const ParamDesc> params;
};
std::string markdown_reference(std::span<const ParamTable> tables);

}  // namespace coif::project
