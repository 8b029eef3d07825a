#include "coif/session/export.h"

#include <gtest/gtest.h>

#include "coif/io/strands_io.h"
#include "session/session_test_util.h"

namespace coif::session {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

Strands two_strands() {
  Strands s;
  const glm::vec3 a[] = {{0, 0, 0}, {0, -1, 0}, {0, -2, 0.5f}};
  const glm::vec3 b[] = {{1, 0, 0}, {1, -1.5f, 0}};
  const float ra[] = {0.01f, 0.008f, 0.006f};
  const float rb[] = {0.01f, 0.005f};
  s.add_strand(a, ra);
  s.add_strand(b, rb);
  return s;
}

DrawMesh triangle() {
  DrawMesh m;
  m.name = "head";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  m.indices = {0, 1, 2};
  return m;
}

TEST(Export, EveryExtensionWritesAFileThatReadsBack) {
  TempDir dir("export_all");
  const Strands s = two_strands();
  const DrawMesh head = triangle();
  for (auto ext : export_extensions()) {
    const fs::path p = dir.path / ("hair" + std::string(ext));
    ASSERT_TRUE(export_hair(s, p, &head)) << ext;
    ASSERT_TRUE(fs::exists(p)) << ext;
    EXPECT_GT(fs::file_size(p), 0u);
    const auto readable = io::readable_strand_extensions();
    if (std::find(readable.begin(), readable.end(), ext) == readable.end()) continue;
    auto back = io::read_strands(p);
    ASSERT_TRUE(back) << ext << ": " << back.error().message;
    EXPECT_EQ(back->strand_count(), 2u) << ext;
    EXPECT_EQ(back->point_count(), 5u) << ext;
  }
  EXPECT_TRUE(is_export_extension("X.GLB"));
}

TEST(Export, UnknownOrMissingExtensionListsTheFormats) {
  TempDir dir("export_unknown");
  for (const char* name : {"hair.obj", "hair"}) {
    const Status st = export_hair(two_strands(), dir.path / name);
    ASSERT_FALSE(st) << name;
    EXPECT_EQ(st.error().kind, ErrorKind::BadInput);
    EXPECT_NE(st.error().message.find(name), std::string::npos) << st.error().message;
    EXPECT_NE(st.error().message.find(".glb"), std::string::npos) << st.error().message;
    EXPECT_NE(st.error().message.find(".usda"), std::string::npos) << st.error().message;
    EXPECT_FALSE(fs::exists(dir.path / name));
  }
  EXPECT_FALSE(export_hair(Strands{}, dir.path / "empty.glb"));
}

TEST(Export, SnapshotWithoutCurrentStrandsIsRefused) {
  TempDir dir("export_snapshot");
  PipelineSnapshot snap;
  const Status none = export_snapshot(snap, dir.path / "a.glb");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("not been built"), std::string::npos);

  snap.strands = std::make_shared<const Strands>(two_strands());
  snap.outcome = UpdateOutcome::Failed;
  snap.status = bad_input("growth: the scalp is empty");
  const Status stale = export_snapshot(snap, dir.path / "a.glb");
  ASSERT_FALSE(stale);
  EXPECT_NE(stale.error().message.find("the scalp is empty"), std::string::npos);
  ExportRequest anyway;
  anyway.require_current = false;
  EXPECT_TRUE(export_snapshot(snap, dir.path / "a.glb", anyway));

  snap.current[int(pipeline::PipelineStage::Styling)] = true;
  snap.head = std::make_shared<const DrawMesh>(triangle());
  EXPECT_TRUE(export_snapshot(snap, dir.path / "b.gltf"));
  EXPECT_TRUE(fs::exists(dir.path / "b.gltf"));
}

}  // namespace
}  // namespace coif::session
