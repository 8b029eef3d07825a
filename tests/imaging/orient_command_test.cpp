#include "coif/imaging/orient_command.h"

#include <gtest/gtest.h>

#include "coif/imaging/orientation_field_io.h"
#include "coif/imaging/synthetic_hair.h"
#include "temp_dir.h"

namespace coif::imaging {
namespace {

using test::TempDir;

TEST(OrientCommandTest, WritesFieldAndPreviewOfAPhoto) {
  TempDir dir;
  SyntheticHairParams sp;
  sp.width = 80;
  sp.height = 60;
  sp.flow = HairFlow::Wavy;
  auto hair = generate_synthetic_hair(sp);
  ASSERT_TRUE(hair);
  WriteImageOptions jpeg;
  jpeg.jpeg_quality = 90;
  ASSERT_TRUE(write_image(hair->image, dir / "photo.jpg", jpeg));

  OrientCommandArgs args;
  args.photo = dir / "photo.jpg";
  args.out = dir / "field.exr";
  args.preview = dir / "preview.png";
  args.params.window_x = 9;
  args.params.window_y = 5;
  auto summary = run_orient(args);
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ(summary->width, 80);
  EXPECT_GT(summary->mean_confidence, 0.3);

  auto field = read_orientation_field(args.out);
  ASSERT_TRUE(field) << field.error().message;
  auto photo = load_image(args.photo);
  ASSERT_TRUE(photo);
  auto direct = compute_orientation_field(*photo, args.params);
  ASSERT_TRUE(direct);
  EXPECT_EQ(field->angle, direct->angle);  // the file holds exactly the computed field
  auto preview = load_image(*args.preview);
  ASSERT_TRUE(preview);
  EXPECT_EQ(preview->width, 80);
  EXPECT_EQ(preview->height, 60);
}

TEST(OrientCommandTest, ChecksArgumentsBeforeReadingThePhoto) {
  TempDir dir;
  OrientCommandArgs args;
  args.photo = dir / "missing.jpg";
  args.out = dir / "field.png";
  auto bad_out = run_orient(args);
  ASSERT_FALSE(bad_out);
  EXPECT_NE(bad_out.error().message.find("--out"), std::string::npos) << bad_out.error().message;

  args.out = dir / "field.exr";
  args.params.window_x = 4;
  auto bad_window = run_orient(args);
  ASSERT_FALSE(bad_window);
  EXPECT_NE(bad_window.error().message.find("window"), std::string::npos);

  args.params = {};
  args.preview = dir / "no-such-folder" / "preview.png";
  auto bad_folder = run_orient(args);
  ASSERT_FALSE(bad_folder);
  EXPECT_NE(bad_folder.error().message.find("no-such-folder"), std::string::npos);

  args.preview.reset();
  auto missing = run_orient(args);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().kind, ErrorKind::NotFound);
  EXPECT_FALSE(std::filesystem::exists(args.out));
}

}  // namespace
}  // namespace coif::imaging
