#pragma once
// The field benchmark's scene, also used by tests at low resolution: a 40 cm box around an
// analytic head (sphere, scalp cap), neck and shoulders, with three kinds of guide surface: an
// ellipsoidal shell over the top, sides and back of the head (flow down the meridians), a
// cylindrical curtain behind the head (flow straight down), and two side sheets.
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "coif/volume/constraints.h"
#include "coif/volume/voxelize.h"
#include "volume/analytic_body.h"

namespace coif::test {

struct Mesh {
  std::vector<glm::dvec3> vertices, flow;
  std::vector<glm::ivec3> triangles;
  volume::SurfaceView view() const { return {vertices, triangles, flow}; }
};

// A (rows x cols) vertex grid from f(u, v) -> (position, flow), u, v in [0, 1].
template <class F>
Mesh grid_mesh(int rows, int cols, F&& f, bool (*keep)(const glm::dvec3&) = nullptr) {
  Mesh m;
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= cols; ++c) {
      glm::dvec3 p, d;
      f(double(r) / rows, double(c) / cols, p, d);
      m.vertices.push_back(p);
      m.flow.push_back(d);
    }
  auto id = [&](int r, int c) { return r * (cols + 1) + c; };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const glm::dvec3 centre = 0.25 * (m.vertices[id(r, c)] + m.vertices[id(r + 1, c)] +
                                        m.vertices[id(r, c + 1)] + m.vertices[id(r + 1, c + 1)]);
      if (keep != nullptr && !keep(centre)) continue;
      m.triangles.push_back({id(r, c), id(r + 1, c), id(r + 1, c + 1)});
      m.triangles.push_back({id(r, c), id(r + 1, c + 1), id(r, c + 1)});
    }
  return m;
}

/// Edits of the scene for re-solve tests: the whole curtain shifted (cm, toward -z) and its flow
/// turned (degrees, about x); or one stroke of it moved: the curtain's middle column of vertices
/// (one spline of the web) pushed out by stroke_move cm and its flow turned sideways by
/// stroke_turn degrees, fading out over about two columns (1.7 cm) to either side.
struct SceneEdit {
  double curtain_shift = 0.0, curtain_turn = 0.0;
  double stroke_move = 0.0, stroke_turn = 0.0;
};

inline std::vector<Mesh> bench_surfaces(const SceneEdit& edit = {}) {
  std::vector<Mesh> out;
  // Shell over the head, open over the face.
  out.push_back(grid_mesh(30, 60, [](double u, double v, glm::dvec3& p, glm::dvec3& d) {
    const double th = (6.0 + 114.0 * u) * M_PI / 180.0, ph = 2 * M_PI * v;
    const glm::dvec3 axes(11.5, 12.0, 11.5);
    p = glm::dvec3(0, 0.5, 0) + axes * glm::dvec3(std::sin(th) * std::cos(ph), std::cos(th),
                                                  std::sin(th) * std::sin(ph));
    d = axes * glm::dvec3(std::cos(th) * std::cos(ph), -std::sin(th), std::cos(th) * std::sin(ph));
  }, [](const glm::dvec3& c) { return !(c.z > 2.0 && c.y < 6.0); }));
  // Curtain behind the head.
  const double turn = edit.curtain_turn * M_PI / 180.0;
  out.push_back(grid_mesh(26, 30, [&](double u, double v, glm::dvec3& p, glm::dvec3& d) {
    const double ph = (125.0 + 110.0 * v) * M_PI / 180.0;
    const double columns = (v - 0.5) * 30.0;
    const double w = std::exp(-0.5 * columns * columns / 4.0);
    const double radius = 13.0 + edit.stroke_move * w;
    p = glm::dvec3(radius * std::sin(ph), 1.0 - 24.0 * u,
                   radius * std::cos(ph) - edit.curtain_shift);
    d = glm::dvec3(0, -std::cos(turn), std::sin(turn));
    const double side = edit.stroke_turn * w * M_PI / 180.0;   // about the radial axis
    const glm::dvec3 tangent(std::cos(ph), 0, -std::sin(ph));
    d = std::cos(side) * d + std::sin(side) * glm::length(d) * tangent;
  }));
  // Side sheets.
  for (double side : {-1.0, 1.0})
    out.push_back(grid_mesh(16, 10, [&](double u, double v, glm::dvec3& p, glm::dvec3& d) {
      p = glm::dvec3(side * 13.5, -2.0 - 16.0 * u, -6.0 + 9.0 * v);
      d = glm::dvec3(0.1 * side, -1.0, 0.0);
    }));
  return out;
}

inline AnalyticBody bench_body() {
  AnalyticBody body;
  body.with_neck = true;
  body.with_torso = true;
  return body;
}

/// The scene at n^3 cells (cell = 40 cm / n), fully constrained and ready to solve.
inline volume::Volume bench_volume(int n, const SceneEdit& edit = {}) {
  const AnalyticBody body = bench_body();
  volume::VolumeSpec spec;
  spec.box_min = {-20, -28, -20};
  spec.box_max = {20, 12, 20};
  spec.cell_size = 40.0 / n;
  volume::Volume v = std::move(*volume::make_volume(spec, &body));
  const std::vector<Mesh> meshes = bench_surfaces(edit);
  std::vector<volume::SurfaceView> views;
  for (const Mesh& m : meshes) views.push_back(m.view());
  (void)volume::voxelize_surfaces(v, views);
  (void)volume::apply_body_constraints(v, body);
  return v;
}

}  // namespace coif::test
