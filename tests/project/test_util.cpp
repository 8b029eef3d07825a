#include "test_util.h"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "coif/project/project_io.h"

namespace coif::project::test {

Document sample_document() {
  Document d;
  d.name = "sample \"quoted\" name";
  d.extras["top_level_future"] = R"({"nested":[1,2,{"deep":true}]})";

  View front;
  front.photo = "front.png";
  front.side = ViewSide::Front;
  front.alignment = {0.03125, 1.5, {-16.0, 16.25}, {}, {}};
  front.alignment.landmarks = {{{100.0, 200.0}, {-12.875, 9.75}, {}},
                               {{900.0, 850.5}, {12.125, -10.5}, {{"label", R"("chin")"}}}};
  front.extras["view_note"] = R"("drawn by hand")";
  Stroke s0;
  s0.points = {{500.0, 150.0}, {380.5, 190.25}, {300.0, 330.0}, {270.0, 1.0 / 3.0}};
  s0.kind = SplineKind::Hermite;
  s0.depths = {{1, 1, 2.5, {}}, {3, 1, -0.1, {}}};
  s0.extras["pressure"] = "[0.1,0.5,0.9,0.4]";
  Stroke s1;
  s1.points = {{600.0, 150.0}, {700.0, 400.0}};
  s1.kind = SplineKind::CatmullRom;
  s1.snap = false;
  front.strokes = {s0, s1};
  front.mask.source = MaskSource::Segment;
  front.mask.edits = {{MaskEditMode::Add, 12.5, {{100.0, 120.0}, {140.0, 180.5}}, {}},
                      {MaskEditMode::Remove, 4.0, {{300.0, 310.0}}, {}}};

  View other;
  other.photo = "photos/left.png";
  other.side = ViewSide::Other;
  other.yaw = 75.0;
  other.alignment = {0.05, -3.0, {-20.0, 20.0}, {}, {}};
  Stroke s2;
  s2.points = {{10.0, 20.0}, {30.0, 40.0}, {50.0, 60.0}};
  s2.depths = {{0, 0, 1.0, {{"why", R"("ear")"}}}};
  other.strokes = {s2};
  other.mask.source = MaskSource::None;
  d.views = {front, other};

  Surface surf;
  surf.strokes = {{0, 0, {}}, {0, 1, {}}, {1, 0, {{"weight", "0.5"}}}};
  surf.samples = 24;
  d.surfaces = {surf};

  Template t;
  t.name = "bun";
  t.transform = {{0.0, 12.0, -6.0}, {10.0, 0.0, 5.0}, {1.0, 0.8, 1.2}, {}};
  t.params = {{"radius", 4.5}, {"turns", 3.0}, {"flip", true}, {"style", std::string("tight")},
              {"profile", std::vector<double>{0.0, 0.5, 1.0}}};
  d.templates = {t};

  d.head.kind = HeadKind::Mesh;
  d.head.mesh = "meshes/head.obj";
  d.head.scalp.uv_range = glm::dvec4{0.1, 0.2, 0.9, 0.8};

  d.volume.cell_size = 0.75;
  d.volume.bounds.mode = BoundsMode::Explicit;
  d.volume.bounds.min = {-15.0, -30.0, -15.0};
  d.volume.bounds.max = {15.0, 15.0, 15.0};
  d.volume.hull.enabled = false;
  d.volume.hull.margin = 2.5;
  VolumeEdit box{VolumeOp::SelectBox, SelectMode::Add, RegionShape::Box, {-1, -2, -3}, {1, 2, 3},
                 {}, 0.0, {}};
  VolumeEdit sphere{VolumeOp::SelectSphere, SelectMode::Remove, RegionShape::Sphere, {}, {},
                    {0, 5, 0}, 2.5, {}};
  VolumeEdit unselect_box{VolumeOp::Unselect, SelectMode::Add, RegionShape::Box, {0, 0, 0},
                          {1, 1, 1}, {}, 0.0, {}};
  d.volume.edits = {box, sphere, unselect_box};
  for (VolumeOp op : {VolumeOp::Unselect, VolumeOp::Hide, VolumeOp::UnhideAll,
                      VolumeOp::DeleteSelected, VolumeOp::DeleteUnselected, VolumeOp::Undo,
                      VolumeOp::Reset}) {
    VolumeEdit e;
    e.op = op;
    d.volume.edits.push_back(e);
  }

  d.parameters.imaging.window = 6.5;
  d.parameters.imaging.scales = {0.5, 1.5};
  d.parameters.field = {SolverKind::Jacobi, 1e-5, 2500, {}};
  GrowthParams& g = d.parameters.growth;
  g.strand_count = 12345;
  g.sampling = Sampling::Random;
  g.length = 31.5;
  g.length_map = "maps/length.png";
  g.density_map = "maps/density.png";
  g.points_per_strand = 40;
  g.root_radius = 0.007;
  g.tip_radius = 0.001;
  g.extras["experimental_clumping"] = "0.25";
  d.parameters.render.key_light = {{1, 2, 3}, {0.9, 0.8, 0.7}, 2.0, {}};
  d.parameters.render.hair_color = {0.1, 0.05, 0.02};

  d.seeds.project = 18446744073709551615ull;
  d.seeds.growth = 42;

  StylingStep cut;
  cut.tool = "cut";
  cut.params = {{"length", 20.0}};
  cut.seed = 7;
  cut.selection.kind = SelectionKind::Box;
  cut.selection.min = {-5, -40, -5};
  cut.selection.max = {5, 0, 5};
  StylingStep curl;
  curl.tool = "curl";
  curl.params = {{"radius", 1.25}, {"stiffness", 0.5}};
  curl.selection.kind = SelectionKind::Sphere;
  curl.selection.center = {0, -10, 0};
  curl.selection.radius = 6.0;
  curl.selection.invert = true;
  curl.extras["ui_collapsed"] = "true";
  StylingStep wisps;
  wisps.tool = "wisps";
  wisps.selection.kind = SelectionKind::Strands;
  wisps.selection.strands = {0, 5, 9};
  d.styling = {cut, curl, wisps};
  return d;
}

Json sample_json() { return Json::parse(to_json(sample_document())); }

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("coif-project-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> list_dir(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace coif::project::test
