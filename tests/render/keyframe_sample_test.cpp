// The key-frame sample, headless at a small size: it must run with the
// validation layer on, write its pictures, and draw a lit, textured model
// in the middle of the picture over the background colour.
#include <filesystem>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using KeyframeSample = FaerieSampleTest;

TEST_F(KeyframeSample, RunsFaerieHeadless) {
  ASSERT_EQ(runSample("cgvk_keyframe", "--model " + model + " --size 48 --steps 2 --validation"), 0);
  Image grid = Image::load(out + "/frames.png");
  // run1..run6, 2 steps each: a 2 x 6 grid of 48-pixel pictures.
  ASSERT_EQ(grid.width(), 96u);
  ASSERT_EQ(grid.height(), 288u);
  // The corner is background (0.1, 0.12, 0.16 -> 26, 31, 41); somewhere in
  // the middle column of the first picture the model covers it.
  EXPECT_EQ(grid.pixel8(0, 0), (std::array<uint8_t, 4>{26, 31, 41, 255}));
  int covered = 0;
  for (uint32_t y = 0; y < 48; ++y) covered += grid.pixel8(24, y) != grid.pixel8(0, 0);
  EXPECT_GT(covered, 10);
  EXPECT_TRUE(std::filesystem::file_size(out + "/animation.png") > 0);
}

}  // namespace
}  // namespace cgvk::test
