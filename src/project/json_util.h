#pragma once
// Internal: the JSON type used by the project stage and a few helpers shared by the reader and
// the writer. Only src/project/*.cpp include this (nlohmann stays out of the public headers).
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace coif::project::detail {

// ordered_json keeps the key order of the file, so unknown keys (kept as raw text) and the
// written output keep a stable, readable order.
using Json = nlohmann::ordered_json;

/// "a.b" / "b" when the parent is the root.
inline std::string key_path(std::string_view parent, std::string_view key) {
  std::string p(parent);
  if (!p.empty()) p += '.';
  p += key;
  return p;
}
inline std::string index_path(std::string_view parent, std::size_t i) {
  return std::string(parent) + "[" + std::to_string(i) + "]";
}

/// How a value looks, for "found ..." in messages: `"abc"`, `12`, `an object`, `null`...
std::string describe_json(const Json& j);

}  // namespace coif::project::detail
