#pragma once
// Binding a ParamDesc to a struct member: bind<&S::a, &A::b>() makes the get/set pair of
// param_schema.h for the member s.a.b. Templates; include only in the files that declare tables
// (src/project/param_schema.cpp, src/styling/tool_schema.cpp), not in headers.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "coif/project/param_schema.h"

namespace coif::project::binding {

template <class M>
ParamValue to_param(const M& m) {
  if constexpr (std::is_same_v<M, bool>) return m;
  else if constexpr (std::is_enum_v<M>) return static_cast<double>(static_cast<int>(m));
  else if constexpr (std::is_arithmetic_v<M>) return static_cast<double>(m);
  else if constexpr (std::is_same_v<M, std::string>) return m;
  else if constexpr (std::is_same_v<M, std::vector<double>>) return m;
  else {
    std::vector<double> v(M::length());
    for (int i = 0; i < M::length(); ++i) v[i] = m[i];
    return v;
  }
}

/// The inverse of to_param; the value was checked against the description first, so a wrong
/// alternative only leaves the member as it was.
template <class M>
void from_param(const ParamValue& v, M& m) {
  if constexpr (std::is_same_v<M, bool>) {
    if (const bool* b = std::get_if<bool>(&v)) m = *b;
  } else if constexpr (std::is_enum_v<M> || std::is_arithmetic_v<M>) {
    if (const double* d = std::get_if<double>(&v)) {
      if constexpr (std::is_floating_point_v<M>) m = *d;
      else m = static_cast<M>(static_cast<long long>(*d));
    }
  } else if constexpr (std::is_same_v<M, std::string>) {
    if (const auto* s = std::get_if<std::string>(&v)) m = *s;
  } else if constexpr (std::is_same_v<M, std::vector<double>>) {
    if (const auto* a = std::get_if<std::vector<double>>(&v)) m = *a;
  } else {
    if (const auto* a = std::get_if<std::vector<double>>(&v))
      for (int i = 0; i < M::length() && i < static_cast<int>(a->size()); ++i) m[i] = (*a)[i];
  }
}

template <class T, auto... Ms>
struct Member {
  static ParamValue get(const void* o) {
    return to_param((*static_cast<const T*>(o) .* ... .* Ms));
  }
  static void set(void* o, const ParamValue& v) { from_param(v, (*static_cast<T*>(o) .* ... .* Ms)); }
};

template <class P>
struct ClassOf;
template <class C, class M>
struct ClassOf<M C::*> {
  using type = C;
};

/// Fills d.get / d.set for the member chain Ms (outermost first) and returns d.
template <auto M0, auto... Ms>
ParamDesc bind(ParamDesc d) {
  using T = typename ClassOf<decltype(M0)>::type;
  d.get = &Member<T, M0, Ms...>::get;
  d.set = &Member<T, M0, Ms...>::set;
  return d;
}

}  // namespace coif::project::binding
