// Points drawn at the size the vertex program writes to PSIZE, and the
// particle sample headless.
#include <filesystem>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

// A point at clip (0.125, -0.125) of an 8x8 image sits at framebuffer
// (4.5, 4.5), the centre of pixel (4, 4) (clip y = -0.125 is below the
// middle, so row 4 in the OpenGL convention); size 3 covers 3.0..6.0 each
// way, which holds the centres 3.5, 4.5, 5.5: exactly pixels 3..5 x 3..5
// (Vulkan 1.3, 28.1 "Basic Point Rasterization").
TEST(RenderPoints, PsizeGivesTheSquare) {
  auto p = RenderProgram::fromFiles(renderDevice(), programPath("flat.cg"), "pointV", programPath("flat.cg"), "flatF");
  p->setInput("POSITION", std::vector<float>{0.125f, -0.125f, 0, 1}, 4);
  p->setInput("COLOR0", std::vector<float>{1, 0.6f, 0.2f, 1}, 4);
  p->setUniform("pointSize", {3.0f});
  p->setUniform("tint", {1, 1, 1, 1});
  Image img = p->draw(Primitive::Points, 1, 8, 8);
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      bool inside = x >= 3 && x <= 5 && y >= 3 && y <= 5;
      EXPECT_EQ(img.pixel8(x, y), inside ? (std::array<uint8_t, 4>{255, 153, 51, 255}) : (std::array<uint8_t, 4>{0, 0, 0, 0}))
          << x << "," << y;
    }
}

using ParticlesSample = SampleTest;

TEST_F(ParticlesSample, FountainRisesAboveTheNozzle) {
  ASSERT_EQ(runSample("cgvk_particles", "--size 32 --frames 4 --particles 300 --validation"), 0);
  Image strip = Image::load(out + "/strip.png");
  ASSERT_EQ(strip.width(), 128u);
  ASSERT_EQ(strip.height(), 32u);
  // The background is (0.02, 0.02, 0.05) -> (5, 5, 13); particles add light
  // in the upper half of the first picture (the arc peaks above centre).
  int bright = 0;
  for (uint32_t y = 0; y < 16; ++y)
    for (uint32_t x = 0; x < 32; ++x) bright += strip.pixel8(x, y)[2] > 40;
  EXPECT_GT(bright, 5);
  EXPECT_EQ(strip.pixel8(0, 0), (std::array<uint8_t, 4>{5, 5, 13, 255}));
}

}  // namespace
}  // namespace cgvk::test
