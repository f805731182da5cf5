// The skinning sample headless. Picture 0 is the bind pose: every bone
// matrix is the identity, so the tube stands straight at x in -0.35..0.35,
// which at depth 7 with a 45-degree view is clip x within +-0.35 * 2.414 / 7
// = +-0.121, pixels 28..35 of 64; its front (normal (0, 0, 1), light along
// +z) is Kd * (0.2 + 1) = (0.6, 0.84, 0.36). Picture 1 bends 0.3 rad per
// joint: the tip is at x = -(sin 0.3 + sin 0.6 + sin 0.9 + sin 1.2) = -2.575,
// clip x = -0.888, pixel 3 or 4, far left of the bind pose.
#include <filesystem>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using SkinningSample = SampleTest;

TEST_F(SkinningSample, BindPoseIsStraightAndTheBendMovesTheTipLeft) {
  ASSERT_EQ(runSample("cgvk_skinning", "--size 64 --frames 4 --validation"), 0);
  Image strip = Image::load(out + "/strip.png");
  ASSERT_EQ(strip.width(), 256u);
  auto lit = [&](uint32_t x, uint32_t y) { return strip.pixel8(x, y)[1] > 60; };  // background green is 13
  uint32_t minX0 = 64, maxX0 = 0, minX1 = 64;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 64; ++x) {
      if (lit(x, y)) minX0 = std::min(minX0, x), maxX0 = std::max(maxX0, x);
      if (lit(64 + x, y)) minX1 = std::min(minX1, x);
    }
  EXPECT_GE(minX0, 27u);
  EXPECT_LE(maxX0, 36u);
  EXPECT_LE(minX1, 6u);
  auto c = strip.pixel(32, 32);
  EXPECT_NEAR(c[0], 0.60, 0.02);
  EXPECT_NEAR(c[1], 0.84, 0.02);
  EXPECT_NEAR(c[2], 0.36, 0.02);
}

}  // namespace
}  // namespace cgvk::test
