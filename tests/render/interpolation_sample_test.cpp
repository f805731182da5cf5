// The interpolation sample, headless at a small size, with pixel checks on
// its plot worked out from plot.cg's mapping: a point (f, w) lands at clip
// (1.7 f - 0.85, 1.7 w - 0.85), i.e. pixel x = (1.7 f + 0.15) / 2 * N from
// the left and y = (0.85 - 1.7 w + 1) / 2 * N from the top.
#include <filesystem>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using InterpolationSample = FaerieSampleTest;

TEST_F(InterpolationSample, PlotsTheThreeCurvesAndRendersPoses) {
  ASSERT_EQ(runSample("cgvk_interpolation", "--size 50 --validation"), 0);
  Image curves = Image::load(out + "/curves.png");
  ASSERT_EQ(curves.width(), 100u);
  // The step's top run (w = 1, f in 0.5..1) is row (0.85 - 1.7 + 1) / 2 * 100 = 7.5, so row 7 or 8
  // at f = 0.75 (x = 71.25): blue (0.2, 0.4, 1.0).
  auto blue = [&](uint32_t x, uint32_t y) { return curves.pixel8(x, y) == std::array<uint8_t, 4>{51, 102, 255, 255}; };
  EXPECT_TRUE(blue(71, 7) || blue(71, 8));
  // Nothing blue at f = 0.75 on the lower half: the step has left w = 0.
  for (uint32_t y = 50; y < 100; ++y) EXPECT_FALSE(blue(71, y)) << y;
  Image poses = Image::load(out + "/poses.png");
  EXPECT_EQ(poses.width(), 250u);
  EXPECT_EQ(poses.height(), 150u);
}

}  // namespace
}  // namespace cgvk::test
