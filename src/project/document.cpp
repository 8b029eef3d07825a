#include "coif/project/document.h"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

namespace coif::project {

namespace {

// One table per enum: the file's spelling of every value, in declaration order.
template <class E, std::size_t N>
struct EnumNames {
  std::array<std::pair<E, std::string_view>, N> names;
  std::string_view get(E v) const {
    for (const auto& [e, n] : names)
      if (e == v) return n;
    return "?";
  }
  bool parse(std::string_view text, E& r) const {
    for (const auto& [e, n] : names)
      if (n == text) { r = e; return true; }
    return false;
  }
};

constexpr EnumNames<ViewSide, 5> kViewSide{{{{ViewSide::Front, "front"}, {ViewSide::Back, "back"},
    {ViewSide::Left, "left"}, {ViewSide::Right, "right"}, {ViewSide::Other, "other"}}}};
constexpr EnumNames<SplineKind, 2> kSplineKind{
    {{{SplineKind::Hermite, "hermite"}, {SplineKind::CatmullRom, "catmull-rom"}}}};
constexpr EnumNames<StrokeRole, 2> kStrokeRole{
    {{{StrokeRole::Guide, "guide"}, {StrokeRole::Part, "part"}}}};
constexpr EnumNames<HeadKind, 2> kHeadKind{
    {{{HeadKind::Canonical, "canonical"}, {HeadKind::Mesh, "mesh"}}}};
constexpr EnumNames<BoundsMode, 2> kBoundsMode{
    {{{BoundsMode::Auto, "auto"}, {BoundsMode::Explicit, "explicit"}}}};
constexpr EnumNames<VolumeOp, 9> kVolumeOp{{{{VolumeOp::SelectBox, "select_box"},
    {VolumeOp::SelectSphere, "select_sphere"}, {VolumeOp::Unselect, "unselect"},
    {VolumeOp::Hide, "hide"}, {VolumeOp::UnhideAll, "unhide_all"},
    {VolumeOp::DeleteSelected, "delete_selected"},
    {VolumeOp::DeleteUnselected, "delete_unselected"}, {VolumeOp::Undo, "undo"},
    {VolumeOp::Reset, "reset"}}}};
constexpr EnumNames<SelectMode, 2> kSelectMode{
    {{{SelectMode::Add, "add"}, {SelectMode::Remove, "remove"}}}};
constexpr EnumNames<RegionShape, 3> kRegionShape{{{{RegionShape::None, "none"},
    {RegionShape::Box, "box"}, {RegionShape::Sphere, "sphere"}}}};
constexpr EnumNames<SolverKind, 2> kSolverKind{
    {{{SolverKind::Multigrid, "multigrid"}, {SolverKind::Jacobi, "jacobi"}}}};
constexpr EnumNames<Sampling, 3> kSampling{{{{Sampling::Uniform, "uniform"},
    {Sampling::Random, "random"}, {Sampling::Jittered, "jittered"}}}};
constexpr EnumNames<SelectionKind, kSelectionKindCount> kSelectionKind{{{
    {SelectionKind::All, "all"}, {SelectionKind::Box, "box"}, {SelectionKind::Sphere, "sphere"},
    {SelectionKind::Strands, "strands"}, {SelectionKind::None, "none"},
    {SelectionKind::ScreenRect, "screen_rect"}, {SelectionKind::ScreenLasso, "screen_lasso"},
    {SelectionKind::ScreenCircle, "screen_circle"}, {SelectionKind::UvRect, "uv_rect"},
    {SelectionKind::UvCircle, "uv_circle"}}}};
constexpr EnumNames<SelectionTest, 2> kSelectionTest{
    {{{SelectionTest::Root, "root"}, {SelectionTest::Any, "any"}}}};
constexpr EnumNames<MaskSource, 4> kMaskSource{
    {{{MaskSource::Auto, "auto"}, {MaskSource::Alpha, "alpha"}, {MaskSource::Segment, "segment"},
      {MaskSource::None, "none"}}}};
constexpr EnumNames<MaskEditMode, 2> kMaskEditMode{
    {{{MaskEditMode::Add, "add"}, {MaskEditMode::Remove, "remove"}}}};

glm::dvec2 rotate(glm::dvec2 p, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y, s * p.x + c * p.y};
}

}  // namespace

std::string_view to_string(ViewSide v) { return kViewSide.get(v); }
std::string_view to_string(SplineKind v) { return kSplineKind.get(v); }
std::string_view to_string(StrokeRole v) { return kStrokeRole.get(v); }
std::string_view to_string(HeadKind v) { return kHeadKind.get(v); }
std::string_view to_string(BoundsMode v) { return kBoundsMode.get(v); }
std::string_view to_string(VolumeOp v) { return kVolumeOp.get(v); }
std::string_view to_string(SelectMode v) { return kSelectMode.get(v); }
std::string_view to_string(RegionShape v) { return kRegionShape.get(v); }
std::string_view to_string(SolverKind v) { return kSolverKind.get(v); }
std::string_view to_string(Sampling v) { return kSampling.get(v); }
std::string_view to_string(SelectionKind v) { return kSelectionKind.get(v); }
std::string_view to_string(SelectionTest v) { return kSelectionTest.get(v); }
std::string_view to_string(MaskSource v) { return kMaskSource.get(v); }
std::string_view to_string(MaskEditMode v) { return kMaskEditMode.get(v); }
bool parse_enum(std::string_view t, ViewSide& r) { return kViewSide.parse(t, r); }
bool parse_enum(std::string_view t, SplineKind& r) { return kSplineKind.parse(t, r); }
bool parse_enum(std::string_view t, StrokeRole& r) { return kStrokeRole.parse(t, r); }
bool parse_enum(std::string_view t, HeadKind& r) { return kHeadKind.parse(t, r); }
bool parse_enum(std::string_view t, BoundsMode& r) { return kBoundsMode.parse(t, r); }
bool parse_enum(std::string_view t, VolumeOp& r) { return kVolumeOp.parse(t, r); }
bool parse_enum(std::string_view t, SelectMode& r) { return kSelectMode.parse(t, r); }
bool parse_enum(std::string_view t, RegionShape& r) { return kRegionShape.parse(t, r); }
bool parse_enum(std::string_view t, SolverKind& r) { return kSolverKind.parse(t, r); }
bool parse_enum(std::string_view t, Sampling& r) { return kSampling.parse(t, r); }
bool parse_enum(std::string_view t, SelectionKind& r) { return kSelectionKind.parse(t, r); }
bool parse_enum(std::string_view t, SelectionTest& r) { return kSelectionTest.parse(t, r); }
bool parse_enum(std::string_view t, MaskSource& r) { return kMaskSource.parse(t, r); }
bool parse_enum(std::string_view t, MaskEditMode& r) { return kMaskEditMode.parse(t, r); }

SelectionTest effective_test(const Selection& sel) {
  if (sel.kind == SelectionKind::UvRect || sel.kind == SelectionKind::UvCircle)
    return SelectionTest::Root;  // uv kinds test the root's scalp uv, whatever "test" says
  if (sel.test) return *sel.test;
  // Box and sphere selected strands with any point inside before "test" existed; keep that.
  return sel.kind == SelectionKind::Box || sel.kind == SelectionKind::Sphere ? SelectionTest::Any
                                                                             : SelectionTest::Root;
}

glm::dvec2 photo_to_head(const Alignment& a, glm::dvec2 photo_px) {
  return a.scale * rotate({photo_px.x, -photo_px.y}, a.rotation) + a.translation;
}

glm::dvec2 head_to_photo(const Alignment& a, glm::dvec2 head_cm) {
  const glm::dvec2 p = rotate((head_cm - a.translation) / a.scale, -a.rotation);
  return {p.x, -p.y};
}

bool Document::operator==(const Document& o) const {
  return name == o.name && head == o.head && views == o.views && surfaces == o.surfaces &&
         templates == o.templates && volume == o.volume && parameters == o.parameters &&
         seeds == o.seeds && styling == o.styling && ties == o.ties && extras == o.extras;
}

std::filesystem::path resolve_path(const Document& doc, std::string_view relative) {
  const std::filesystem::path p{std::string(relative)};
  if (p.is_absolute() || doc.base_dir.empty()) return p.lexically_normal();
  return (doc.base_dir / p).lexically_normal();
}

void rebase_paths(Document& doc, const std::filesystem::path& new_base_dir) {
  namespace fs = std::filesystem;
  const fs::path from = fs::absolute(doc.base_dir.empty() ? fs::current_path() : doc.base_dir);
  const fs::path to = fs::absolute(new_base_dir.empty() ? fs::current_path() : new_base_dir);
  auto rebase = [&](std::string& s) {
    if (s.empty() || fs::path(s).is_absolute()) return;
    const fs::path rel = (from / s).lexically_normal().lexically_relative(to.lexically_normal());
    // generic_string: project files use '/' on every platform.
    if (!rel.empty()) s = rel.generic_string();
  };
  for (View& v : doc.views) rebase(v.photo);
  if (doc.head.kind == HeadKind::Mesh) rebase(doc.head.mesh);
  rebase(doc.parameters.growth.length_map);
  rebase(doc.parameters.growth.density_map);
  doc.base_dir = new_base_dir;
}

std::uint64_t derive_seed(std::uint64_t seed, std::string_view stream, std::uint64_t index) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : stream) h = (h ^ c) * 1099511628211ull;
  std::uint64_t z = seed ^ h ^ (index * 0x9E3779B97F4A7C15ull);
  // splitmix64 finaliser: decorrelates nearby seeds and indices.
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint64_t growth_seed(const Document& doc) {
  return doc.seeds.growth ? *doc.seeds.growth : derive_seed(doc.seeds.project, "growth");
}

std::uint64_t styling_seed(const Document& doc, std::size_t step) {
  if (step < doc.styling.size() && doc.styling[step].seed) return *doc.styling[step].seed;
  return derive_seed(doc.seeds.project, "styling", step);
}

}  // namespace coif::project
