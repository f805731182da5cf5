// cgvk-run's rendering path: a job drawn to a PNG, then the PNG's pixels
// checked against the geometry by hand (as in render_test.cpp).
#include "render_fixture.h"

namespace cgvk::test {
namespace {

// cgvk-run drawing flat.cg's flatV and the fragment program `fragmentEntry`, then `rest`.
std::string drawFlat(const std::string& fragmentEntry, const std::string& rest) {
  return binPath("cgvk-run") + " " + programPath("flat.cg") + " -entry flatV --fragment " + programPath("flat.cg") +
         " -fentry " + fragmentEntry + " " + rest;
}

int runCgvkRun(const std::string& fragmentEntry, const std::string& job, const std::string& png,
               const std::string& size) {
  return runCommand(drawFlat(fragmentEntry, "--job " + programPath(job) + " --png " + png + " --size " + size +
                                                " --validation > /dev/null"));
}

TEST(CgvkRunRender, IndexedUpperHalfWithClearColour) {
  TempDir dir("cgvk-run-render");
  std::string png = dir.path("upper.png");
  ASSERT_EQ(runCgvkRun("flatF", "upper_half.job.json", png, "8x6"), 0);
  Image img = Image::load(png);
  ASSERT_EQ(img.width(), 8u);
  ASSERT_EQ(img.height(), 6u);
  // Rows 0..2 have centres at clip y > 0 (5/6, 1/2, 1/6): the red quad.
  for (uint32_t y = 0; y < 6; ++y)
    EXPECT_EQ(img.pixel8(5, y), (y < 3 ? std::array<uint8_t, 4>{255, 0, 0, 255} : std::array<uint8_t, 4>{0, 0, 255, 255}))
        << y;
}

TEST(CgvkRunRender, TextureFromPngFileUGrowsRight) {
  TempDir dir("cgvk-run-render");
  std::string png = dir.path("tex.png");
  ASSERT_EQ(runCgvkRun("texturedF", "textured.job.json", png, "4x2"), 0);
  Image img = Image::load(png);
  EXPECT_EQ(img.pixel8(0, 1), (std::array<uint8_t, 4>{255, 0, 0, 255}));
  EXPECT_EQ(img.pixel8(1, 1), (std::array<uint8_t, 4>{0, 255, 0, 255}));
  EXPECT_EQ(img.pixel8(2, 0), (std::array<uint8_t, 4>{0, 0, 255, 255}));
  EXPECT_EQ(img.pixel8(3, 0), (std::array<uint8_t, 4>{255, 255, 255, 255}));
}

TEST(CgvkRunRender, BadPrimitiveIsAJobError) {
  TempDir dir("cgvk-run-render");
  std::string job = dir.write("bad_primitive.json", "{\"primitive\": \"quads\", \"inputs\": {}}");
  EXPECT_EQ(runCommand(drawFlat("flatF", "--job " + job + " --png " + dir.path("x.png") + " 2> /dev/null")), 2);
}

}  // namespace
}  // namespace cgvk::test
