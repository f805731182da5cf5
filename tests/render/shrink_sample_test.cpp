// The shrink sample headless (samples/shrink), 4 pictures at 64x64 with
// shrink factors 1, 0.55, 0.1 and 0.55. Worked out by hand: the unit
// sphere 4.2 away, seen with a 40-degree field of view, has a silhouette of
// clip radius tan(asin(1 / 4.2)) / tan(20 deg) = 0.6732, 21.5 pixels: a
// disc of 1458 pixels, of which the 12 x 16 mesh's polygon covers a little
// less (a 16-gon inscribed in the circle holds 97.5% of it). Shrunk by s,
// each triangle keeps s^2 of its area: at 0.1, 1%, with back faces seen
// through the gaps at most 2% of the disc. Every lit pixel is Kd (0.3, 0.6,
// 0.95) times 0.2 + 0.8 max(N.L, 0), so its channels keep Kd's ratios.
#include <cmath>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using ShrinkSample = SampleTest;

TEST_F(ShrinkSample, TrianglesShrinkAsTheHostWorksOut) {
  ASSERT_EQ(runSample("cgvk_shrink", "--size 64 --frames 4 --validation"), 0);
  Image strip = Image::load(out + "/strip.png");
  ASSERT_EQ(strip.width(), 256u);
  const std::array<uint8_t, 4> background{13, 13, 20, 255};  // (0.05, 0.05, 0.08)
  uint32_t lit[4] = {0, 0, 0, 0};
  uint32_t brightest = 0;
  for (uint32_t f = 0; f < 4; ++f)
    for (uint32_t y = 0; y < 64; ++y)
      for (uint32_t x = 0; x < 64; ++x) {
        const std::array<uint8_t, 4> p = strip.pixel8(f * 64 + x, y);
        if (p == background) continue;
        ++lit[f];
        // Kd times k, k in 0.2 .. 1, rounded to 8 bits.
        const double k = p[1] / (0.6 * 255);
        ASSERT_GE(k, 0.2 - 0.01) << "frame " << f << ", pixel " << x << "," << y;
        ASSERT_LE(k, 1.0 + 0.01) << "frame " << f << ", pixel " << x << "," << y;
        ASSERT_NEAR(p[0], 0.3 * 255 * k, 1.5) << "frame " << f << ", pixel " << x << "," << y;
        ASSERT_NEAR(p[2], 0.95 * 255 * k, 1.5) << "frame " << f << ", pixel " << x << "," << y;
        ASSERT_EQ(p[3], 255);
        const double dx = x + 0.5 - 32, dy = y + 0.5 - 32;
        ASSERT_LE(std::sqrt(dx * dx + dy * dy), 21.54 + 0.75) << "outside the silhouette: frame " << f;
        brightest = std::max<uint32_t>(brightest, p[1]);
      }
  EXPECT_GT(lit[0], 1330u);
  EXPECT_LT(lit[0], 1460u);
  EXPECT_LT(lit[2], 60u);
  EXPECT_GT(lit[2], 0u);
  EXPECT_LT(lit[1], lit[0]);
  EXPECT_GT(lit[1], lit[2]);
  // Some face near the light's direction (0.4, 0.6, 1) faces it within a few
  // degrees: k above 0.97.
  EXPECT_GT(brightest, uint32_t(0.6 * 255 * 0.97));
  EXPECT_EQ(strip.pixel8(0, 0), background);
}

}  // namespace
}  // namespace cgvk::test
