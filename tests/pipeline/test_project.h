#pragma once
// A small project for pipeline tests: the canonical head, one front view with a synthetic
// striped photo and two snapping strokes, the long_straight template, 2 cm cells, 1500 strands.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "coif/imaging/image.h"
#include "coif/project/document.h"

namespace coif::test {

/// A fresh folder under the temp directory, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() /
             ("coif_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

inline project::Document small_project(const std::filesystem::path& dir) {
  imaging::Image photo = imaging::make_image(64, 64, 1);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) photo.at(x, y) = 0.5f + 0.5f * float(std::sin(0.9 * x + 0.2 * y));
  EXPECT_TRUE(imaging::write_image(photo, dir / "front.png"));

  project::Document doc;
  doc.name = "pipeline test";
  doc.base_dir = dir;
  project::View view;
  view.photo = "front.png";
  view.side = project::ViewSide::Front;
  view.alignment.scale = 0.5;                 // 64 px = 32 cm
  view.alignment.translation = {-16.0, 16.0};  // pixel (32, 0) -> head-view (0, 16)
  project::Stroke a, b;
  a.points = {{30.0, 6.0}, {24.0, 16.0}, {20.0, 30.0}, {19.0, 44.0}};
  b.points = {{34.0, 6.0}, {40.0, 16.0}, {44.0, 30.0}, {45.0, 44.0}};
  view.strokes = {a, b};
  doc.views.push_back(view);
  project::Template t;
  t.name = "long_straight";
  doc.templates.push_back(t);
  doc.volume.cell_size = 2.0;
  doc.volume.bounds.margin = 3.0;
  doc.parameters.growth.strand_count = 1500;
  doc.parameters.growth.points_per_strand = 12;
  doc.parameters.growth.length = 20.0;
  doc.parameters.field.tolerance = 1e-5;
  doc.seeds.project = 42;
  return doc;
}

}  // namespace coif::test
