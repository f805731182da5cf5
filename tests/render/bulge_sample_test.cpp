// The bulge sample headless, with the lit colour at the sphere's front
// worked out by hand for time 0 (bulge.cg): there y = 0, so the
// displacement is 0.2 sin(0) + 1 = 1 and the point is P = (0, 0, 1) with
// N = (0, 0, 1). L = normalize((3, 4, 5) - P) = (3, 4, 4) / sqrt(41), so
// diffuse = 4 / sqrt(41) = 0.6247; V = (0, 0, 1), H = normalize(L + V) has
// z = 1.6247 / 1.8026 = 0.9013, specular = 0.9013^32 = 0.0360. Colour =
// Kd (0.15 + diffuse) + specular = (0.7332, 0.3846, 0.1909). The centre
// pixel of a 64x64 picture looks 1/64 off the axis, which moves these by
// less than 0.01; the tolerance is 0.02.
#include <filesystem>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using BulgeSample = SampleTest;

TEST_F(BulgeSample, FrontOfTheSphereHasTheHandComputedLitColour) {
  ASSERT_EQ(runSample("cgvk_bulge", "--size 64 --frames 4 --validation"), 0);
  Image strip = Image::load(out + "/strip.png");
  ASSERT_EQ(strip.width(), 256u);
  auto c = strip.pixel(32, 32);
  EXPECT_NEAR(c[0], 0.7332, 0.02);
  EXPECT_NEAR(c[1], 0.3846, 0.02);
  EXPECT_NEAR(c[2], 0.1909, 0.02);
  EXPECT_EQ(strip.pixel8(0, 0), (std::array<uint8_t, 4>{13, 13, 20, 255}));  // background (0.05, 0.05, 0.08)
}

}  // namespace
}  // namespace cgvk::test
