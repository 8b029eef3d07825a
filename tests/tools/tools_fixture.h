#pragma once
// A small document for the tool tests: a front and a left view whose 400 x 400 photos are
// aligned so that, with kView2D in a 400 x 400 viewport, screen pixels equal photo pixels
// (u = 0.1 x - 20, v = 25 - 0.1 y; screen = 200 + 10 u, 200 - 10 (v - 5)).
#include <gtest/gtest.h>

#include <vector>

#include "coif/project/commands.h"
#include "coif/project/document.h"
#include "coif/tools/input.h"
#include "coif/tools/view2d.h"

namespace coif::tools::test {

inline const glm::dvec2 kViewport{400.0, 400.0};
inline const View2D kView2D{{0.0, 5.0}, 10.0};

inline project::Alignment unit_alignment() {
  project::Alignment a;
  a.scale = 0.1;
  a.rotation = 0.0;
  a.translation = {-20.0, 25.0};
  return a;
}

inline project::Document two_view_document() {
  project::Document d;
  project::View front;
  front.photo = "front.png";
  front.side = project::ViewSide::Front;
  front.alignment = unit_alignment();
  project::View left = front;
  left.photo = "left.png";
  left.side = project::ViewSide::Left;
  d.views = {front, left};
  return d;
}

/// Applies every command in order, failing the test on the first error.
inline void apply_all(project::Document& d, const std::vector<project::Command>& cs) {
  for (const project::Command& c : cs) {
    const Status s = project::apply_command(d, c);
    ASSERT_TRUE(s) << s.error().message;
  }
}

/// Photo points equal up to rounding (screen <-> photo goes through the alignment).
inline void expect_points(const std::vector<glm::dvec2>& got,
                          const std::vector<glm::dvec2>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, want[i].x, 1e-9) << "point " << i;
    EXPECT_NEAR(got[i].y, want[i].y, 1e-9) << "point " << i;
  }
}

}  // namespace coif::tools::test
