// Image writing failures name the real cause (not the "Success" of a later cleanup) and leave
// nothing behind.
#include "lancer/core/error.h"
#include "lancer/io/image_writer.h"
#include "support/test_scenes.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace lancer {
namespace {

TEST(ImageWriter, AFailedRenameReportsItsOwnError) {
  const std::string dir = test::temp_dir("writer");
  // the target is a folder with a file in it: the rename into place fails
  std::filesystem::create_directories(dir + "/target.exr");
  test::write_file(dir + "/target.exr/keep", "x");
  Image img;
  img.width = img.height = 2;
  img.channels = {"R", "G", "B"};
  img.pixels.assign(12, 0.5f);
  try {
    write_image(dir + "/target.exr", img, {}, 0.0f);
    FAIL() << "writing over a folder succeeded";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot move the image into place"), std::string::npos) << m;
    EXPECT_EQ(m.find("Success"), std::string::npos) << m;
  }
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "target.exr") << "left behind: " << e.path();
}

TEST(ImageWriter, OutputChecksNameFoldersAndMissingFolders) {
  const std::string dir = test::temp_dir("writer-check");
  EXPECT_THROW(check_output_path(dir), UsageError);
  EXPECT_THROW(check_output_path(dir + "/no/such/x.exr"), UsageError);
  EXPECT_THROW(check_output_path(dir + "/x.unknown"), UsageError);
  EXPECT_NO_THROW(check_output_path(dir + "/x.exr"));
}

}  // namespace
}  // namespace lancer
