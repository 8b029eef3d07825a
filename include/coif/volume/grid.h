#pragma once
// The voxel grid's geometry: an axis-aligned box (cm) cut into cubic cells. Cells are stored
// x-fastest: index = i + nx * (j + ny * k). Cell (i, j, k) spans
// [origin + (i, j, k) * cell, origin + (i + 1, j + 1, k + 1) * cell).
#include <cmath>
#include <cstdint>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace coif::volume {

struct Grid {
  glm::dvec3 origin{0.0};   ///< minimum corner of the box, cm
  double cell = 1.0;        ///< edge length of one cubic cell, cm
  glm::ivec3 dims{0};       ///< number of cells along x, y, z

  std::int64_t count() const {
    return std::int64_t(dims.x) * std::int64_t(dims.y) * std::int64_t(dims.z);
  }
  std::int64_t index(int i, int j, int k) const {
    return i + std::int64_t(dims.x) * (j + std::int64_t(dims.y) * k);
  }
  std::int64_t index(const glm::ivec3& c) const { return index(c.x, c.y, c.z); }
  glm::ivec3 coords(std::int64_t index) const {
    const std::int64_t plane = std::int64_t(dims.x) * dims.y;
    return {int(index % dims.x), int((index % plane) / dims.x), int(index / plane)};
  }
  bool contains(const glm::ivec3& c) const {
    return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < dims.x && c.y < dims.y && c.z < dims.z;
  }
  /// Centre of cell c, cm.
  glm::dvec3 center(const glm::ivec3& c) const {
    return origin + (glm::dvec3(c) + 0.5) * cell;
  }
  /// The cell containing p (may lie outside the grid; check with contains()).
  glm::ivec3 cell_of(const glm::dvec3& p) const {
    const glm::dvec3 t = (p - origin) / cell;
    return {int(std::floor(t.x)), int(std::floor(t.y)), int(std::floor(t.z))};
  }
  glm::dvec3 box_min() const { return origin; }
  glm::dvec3 box_max() const { return origin + glm::dvec3(dims) * cell; }
};

}  // namespace coif::volume
