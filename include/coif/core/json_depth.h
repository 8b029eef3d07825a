#pragma once
// The nesting depth of JSON text, measured before any parser sees it. nlohmann::json parses
// iteratively, but copying, dumping and destroying a tree, tinygltf's conversion of "extras"
// and every reader's walk recurse once per level: 200,000 nested arrays overflowed the stack
// (SIGSEGV in `coif check` and `coif build` on a project file, and in the glTF reader). Every
// reader of untrusted JSON (projects, templates, glTF) refuses text nested deeper than
// kMaxJsonDepth first, in one linear pass with no recursion.
#include <cstddef>
#include <string>
#include <string_view>

namespace coif {

/// Coif's documents nest about 6 levels; glTF about 5 plus its extras; room for newer keys.
inline constexpr int kMaxJsonDepth = 128;

struct JsonDepth {
  int max_depth = 0;                                  ///< deepest nesting of [ and {
  std::size_t first_over = std::string_view::npos;    ///< byte of the bracket passing the limit
  int line = 0, column = 0;                           ///< of first_over, 1-based (0: none)
  bool too_deep() const { return first_over != std::string_view::npos; }
};

/// Counts [ and { outside strings (escapes honoured); syntax errors are the parser's to report.
inline JsonDepth scan_json_depth(std::string_view text, int limit = kMaxJsonDepth) {
  JsonDepth out;
  int depth = 0, line = 1, column = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') { ++line; column = 0; }
    if (in_string) {
      if (c == '\\') { ++i; ++column; }  // the escaped character, a quote included
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > out.max_depth) out.max_depth = depth;
      if (depth > limit && !out.too_deep()) {
        out.first_over = i;
        out.line = line;
        out.column = column;
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return out;
}

/// "line L, column C: JSON nested N levels deep, deeper than the limit of 128 (<what> nests
/// about <typical>): <fix>" for a scan that is too_deep().
inline std::string json_depth_message(const JsonDepth& d, std::string_view what, int typical,
                                      std::string_view fix) {
  return "line " + std::to_string(d.line) + ", column " + std::to_string(d.column) +
         ": JSON nested " + std::to_string(d.max_depth) + " levels deep, deeper than the limit of " +
         std::to_string(kMaxJsonDepth) + " (" + std::string(what) + " nests about " +
         std::to_string(typical) + "): " + std::string(fix);
}

}  // namespace coif
