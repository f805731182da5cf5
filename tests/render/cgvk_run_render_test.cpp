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

// --effect: two_pass.cgfx's passes over the left half of a 4x2 picture,
// cleared to opaque black. Pass `opaque` gives A = (0.2, 0.4, 0.6, 1);
// pass `over` blends B = (1, 0, 0, 0.25) over it: B * 0.25 + A * 0.75 =
// (0.4, 0.3, 0.45, 0.8125), in bytes (102, 76.5, 114.75, 207.2). With
// --pass over alone it blends over black: (0.25, 0, 0, 0.0625 + 0.75).
std::string runEffect(const std::string& technique, const std::string& rest) {
  return binPath("cgvk-run") + " --effect " + programPath("two_pass.cgfx") + " --technique " + technique +
         " --job " + programPath("two_pass.job.json") + " --size 4x2 --validation " + rest;
}

void expectNear(const std::array<uint8_t, 4>& got, const std::array<float, 4>& want) {
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(float(got[i]), want[i] * 255.0f, 1.0f) << "channel " << i;
}

TEST(CgvkRunRender, EffectPassesBlendInOrder) {
  TempDir dir("cgvk-run-effect");
  const std::string png = dir.path("two.png");
  ASSERT_EQ(runCommand(runEffect("TwoPass", "--png " + png + " > /dev/null")), 0);
  Image img = Image::load(png);
  expectNear(img.pixel8(1, 0), {0.4f, 0.3f, 0.45f, 0.8125f});
  expectNear(img.pixel8(2, 1), {0, 0, 0, 1});
  ASSERT_EQ(runCommand(runEffect("TwoPass", "--pass over --png " + png + " > /dev/null")), 0);
  expectNear(Image::load(png).pixel8(0, 1), {0.25f, 0, 0, 0.8125f});
}

TEST(CgvkRunRender, EffectThatDoesNotValidateOrIsMisnamed) {
  TempDir dir("cgvk-run-effect");
  const std::string png = dir.path("x.png");
  EXPECT_EQ(runCommand(runEffect("Foggy", "--png " + png + " 2> /dev/null")), 1);
  EXPECT_EQ(runCommand(runEffect("Nothing", "--png " + png + " 2> /dev/null")), 2);
  EXPECT_EQ(runCommand(runEffect("TwoPass", "--pass none --png " + png + " 2> /dev/null")), 2);
  EXPECT_EQ(runCommand(runEffect("TwoPass", "2> /dev/null")), 2);  // no --png
}

TEST(CgvkRunRender, BadPrimitiveIsAJobError) {
  TempDir dir("cgvk-run-render");
  std::string job = dir.write("bad_primitive.json", "{\"primitive\": \"quads\", \"inputs\": {}}");
  EXPECT_EQ(runCommand(drawFlat("flatF", "--job " + job + " --png " + dir.path("x.png") + " 2> /dev/null")), 2);
}

// squares.job.json through geometry_points.cg's squareG: squares of
// half-size 0.25 about (-0.5, 0.5) (red) and (0.5, -0.5) (green). In 8x8
// pixels the centres are at clip +-1/8, 3/8, 5/8, 7/8, so the first covers
// columns 1..2 (x -0.625, -0.375) of rows 1..2 (y 0.625, 0.375), the second
// columns 5..6 of rows 5..6; the rest is the clear colour, blue.
void expectSquares(const Image& img) {
  ASSERT_EQ(img.width(), 8u);
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      std::array<uint8_t, 4> want{0, 0, 255, 255};
      if (x >= 1 && x <= 2 && y >= 1 && y <= 2) want = {255, 0, 0, 255};
      if (x >= 5 && x <= 6 && y >= 5 && y <= 6) want = {0, 255, 0, 255};
      EXPECT_EQ(img.pixel8(x, y), want) << "pixel " << x << "," << y;
    }
}

TEST(CgvkRunRender, GeometryProgramGrowsPointsIntoSquares) {
  TempDir dir("cgvk-run-render");
  std::string png = dir.path("squares.png");
  ASSERT_EQ(runCommand(drawFlat("flatF", "--geometry " + programPath("geometry_points.cg") + " -gentry squareG --job " +
                                             programPath("squares.job.json") + " --png " + png +
                                             " --size 8x8 --validation > /dev/null")),
            0);
  expectSquares(Image::load(png));
}

TEST(CgvkRunRender, GeometryModuleFromCgcDrawsTheSame) {
  TempDir dir("cgvk-run-render");
  std::string spv = dir.path("squares.spv"), png = dir.path("squares.png");
  ASSERT_EQ(runCommand(binPath("cgc") + " -profile spirvg -entry squareG -o " + spv + " " +
                       programPath("geometry_points.cg")),
            0);
  ASSERT_EQ(runCommand(drawFlat("flatF", "--geometry-spirv " + spv + " --job " + programPath("squares.job.json") +
                                             " --png " + png + " --size 8x8 --validation > /dev/null")),
            0);
  expectSquares(Image::load(png));
}

TEST(CgvkRunRender, GeometryPrimitiveMismatchIsARunError) {
  TempDir dir("cgvk-run-render");
  std::string job = dir.write("triangles.json",
                              "{\"primitive\": \"triangles\", \"uniforms\": {\"tint\": [1, 1, 1, 1]}, \"inputs\": "
                              "{\"POSITION\": [[0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1]], \"COLOR0\": [[1, 0, 0, 1], "
                              "[1, 0, 0, 1], [1, 0, 0, 1]], \"TEXCOORD0\": [[0, 0], [0, 0], [0, 0]]}}");
  std::string err = dir.path("err.txt");
  EXPECT_EQ(runCommand(drawFlat("flatF", "--geometry " + programPath("geometry_points.cg") + " -gentry squareG --job " +
                                             job + " --png " + dir.path("x.png") + " > /dev/null 2> " + err)),
            3);
  EXPECT_NE(readFile(err).find("reads POINT primitives, so it is drawn with Primitive::Points, not "
                               "Primitive::Triangles"),
            std::string::npos)
      << readFile(err);
}

TEST(CgvkRunRender, GeometryWithoutFragmentIsAUsageError) {
  EXPECT_EQ(runCommand(binPath("cgvk-run") + " " + programPath("flat.cg") + " -entry flatV --geometry " +
                       programPath("geometry_points.cg") + " -gentry squareG --job x.json --png x.png 2> /dev/null"),
            2);
  EXPECT_EQ(runCommand(drawFlat("flatF", "-gentry squareG --job x.json --png x.png 2> /dev/null")), 2);
}

// quad_patch.job.json through tessellation.cg's quadTC and quadTE at level 1:
// one patch, the square -0.5..0.5, whose grid is its 4 corners, where
// wave(0) = wave(1) = 1 (red and green) and whose PATCH0 blue is 0.25 (its
// corner 0 is left of x = 0): (255, 255, 64). In 8x8 pixels it covers the
// centres at +-1/8 and +-3/8, columns and rows 2..5; the rest is the clear
// colour, blue.
TEST(CgvkRunRender, TessellationProgramsDrawAPatch) {
  TempDir dir("cgvk-run-render");
  std::string png = dir.path("patch.png");
  const std::string tess = programPath("tessellation.cg");
  ASSERT_EQ(runCommand(drawFlat("flatF", "--tess-control " + tess + " -tcentry quadTC --tess-eval " + tess +
                                             " -teentry quadTE --job " + programPath("quad_patch.job.json") +
                                             " --png " + png + " --size 8x8 --validation > /dev/null")),
            0);
  Image img = Image::load(png);
  ASSERT_EQ(img.width(), 8u);
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) {
      std::array<uint8_t, 4> want{0, 0, 255, 255};
      if (x >= 2 && x <= 5 && y >= 2 && y <= 5) want = {255, 255, 64, 255};
      EXPECT_EQ(img.pixel8(x, y), want) << "pixel " << x << "," << y;
    }
}

TEST(CgvkRunRender, TessellationTakesBothPrograms) {
  const std::string tess = programPath("tessellation.cg");
  EXPECT_EQ(runCommand(drawFlat("flatF", "--tess-control " + tess + " -tcentry quadTC --job x.json --png x.png 2> /dev/null")),
            2);
  EXPECT_EQ(runCommand(drawFlat("flatF", "-tcentry quadTC --job x.json --png x.png 2> /dev/null")), 2);
  // Printing what a geometry program emits (no fragment program, no
  // picture) runs the vertex and geometry programs only: with tessellation
  // programs it is refused rather than run without them.
  TempDir dir("cgvk-run-render");
  std::string err = dir.path("err.txt");
  EXPECT_EQ(runCommand(binPath("cgvk-run") + " " + programPath("flat.cg") + " -entry flatV --geometry " +
                       programPath("geometry_points.cg") + " -gentry squareG --tess-control " + tess +
                       " -tcentry quadTC --tess-eval " + tess + " -teentry quadTE --job " +
                       programPath("quad_patch.job.json") + " 2> " + err),
            2);
  EXPECT_NE(readFile(err).find("no tessellation programs"), std::string::npos) << readFile(err);
}

}  // namespace
}  // namespace cgvk::test
