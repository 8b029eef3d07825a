#pragma once
// Test values for parameter descriptions (project/param_schema.h): a value of each parameter
// inside its range and different from its default, for round-trip and binding tests.
#include <cmath>

#include <gtest/gtest.h>

#include "coif/project/param_schema.h"

namespace coif::test {

/// A number inside d's range (or 0 where 0 has a meaning of its own) other than `x`.
inline double other_number(const project::ParamDesc& d, double x) {
  const double mid = std::isfinite(d.min) && std::isfinite(d.max) ? 0.5 * (d.min + d.max) : x;
  for (double c : {x + 1.0, x - 1.0, x + 0.25, x - 0.25, x * 0.5, x * 1.5, mid})
    if (c != x && project::in_range(d, c) &&
        (d.type != project::ParamType::Int || std::floor(c) == c))
      return c;
  ADD_FAILURE() << d.name << ": no value in range other than " << x;
  return x;
}

/// A value of d's type inside its range and different from its default.
inline project::ParamValue other_value(const project::ParamDesc& d) {
  using project::ParamType;
  const project::ParamValue& v = d.default_value;
  switch (d.type) {
    case ParamType::Bool: return !std::get<bool>(v);
    case ParamType::Int:
    case ParamType::Float: return other_number(d, std::get<double>(v));
    case ParamType::Enum:
      return std::string(std::get<std::string>(v) == d.options.back() ? d.options.front()
                                                                      : d.options.back());
    case ParamType::String: return std::string("other text");
    case ParamType::Path: return std::string("maps/other.png");
    default: {
      std::vector<double> a = std::get<std::vector<double>>(v);
      for (double& x : a) x = other_number(d, x);
      return a;
    }
  }
}

}  // namespace coif::test
