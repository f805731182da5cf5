// The PNG comparer: its statistics on pictures with known differences
// (worked out by hand below), the PNG reading it relies on, and the
// cgvk-png-compare command line with its exit statuses.
#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <string>

#include "png_diff.h"
#include "png_rgb.h"
#include "test_support.h"

namespace cgvk::retroarch {
namespace {

using test::runProgram;
using test::ScratchDir;

void setPixel(RgbImage& image, unsigned x, unsigned y, uint8_t r, uint8_t g, uint8_t b) {
  uint8_t* p = image.pixel(x, y);
  p[0] = r;
  p[1] = g;
  p[2] = b;
}

std::string write(const ScratchDir& dir, const std::string& name, const RgbImage& image) {
  std::string path = dir.path(name), error;
  EXPECT_TRUE(writePng(path, image, error)) << error;
  return path;
}

// Writes `pixels` (`channels` bytes each) in the simplified API's `format`.
void writeRaw(const std::string& path, unsigned width, unsigned height, uint32_t format, const void* pixels) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = width;
  png.height = height;
  png.format = format;
  ASSERT_TRUE(png_image_write_to_file(&png, path.c_str(), 0, pixels, 0, nullptr)) << png.message;
}

TEST(PngDiff, IdenticalPicturesHaveNoDifference) {
  RgbImage a = solidImage(10, 10, 100, 150, 200);
  DiffStats stats = comparePictures(a, a, 8);
  EXPECT_EQ(stats.maxDifference, 0u);
  EXPECT_EQ(stats.meanDifference, 0.0);
  EXPECT_EQ(stats.pixelsOver, 0u);
  EXPECT_EQ(stats.pixels, 100u);
}

TEST(PngDiff, OnePixelOffByTenInATenByTen) {
  RgbImage a = solidImage(10, 10, 100, 100, 100);
  RgbImage b = a;
  setPixel(b, 3, 4, 110, 100, 100);
  DiffStats stats = comparePictures(a, b, 8);
  EXPECT_EQ(stats.maxDifference, 10u);
  EXPECT_DOUBLE_EQ(stats.meanDifference, 10.0 / 300.0);  // 10 over 100 pixels x 3 channels
  EXPECT_EQ(stats.pixelsOver, 1u);
  EXPECT_DOUBLE_EQ(stats.fractionOver(), 0.01);
  // The same pixel is within a tolerance of 10.
  EXPECT_EQ(comparePictures(a, b, 10).pixelsOver, 0u);
}

TEST(PngDiff, EachPixelCountsItsLargestChannelOnce) {
  RgbImage a = solidImage(4, 5, 50, 50, 50);
  RgbImage b = a;
  setPixel(b, 0, 0, 70, 45, 50);  // off by 20, 5, 0: over 8
  setPixel(b, 2, 3, 50, 50, 41);  // off by 9 in blue: over 8
  setPixel(b, 1, 1, 58, 42, 58);  // off by 8 in each: not over 8
  DiffStats stats = comparePictures(a, b, 8);
  EXPECT_EQ(stats.maxDifference, 20u);
  EXPECT_DOUBLE_EQ(stats.meanDifference, (25.0 + 9.0 + 24.0) / 60.0);
  EXPECT_EQ(stats.pixelsOver, 2u);
  EXPECT_EQ(stats.pixels, 20u);
  EXPECT_DOUBLE_EQ(stats.fractionOver(), 0.1);
  EXPECT_EQ(comparePictures(a, b, 7).pixelsOver, 3u);
  EXPECT_EQ(comparePictures(a, b, 20).pixelsOver, 0u);
}

TEST(PngDiff, DifferencePictureMarksPixelsOverTheTolerance) {
  RgbImage a = solidImage(3, 2, 30, 60, 90);
  RgbImage b = a;
  setPixel(b, 2, 1, 0, 60, 90);
  RgbImage diff = differencePicture(a, b, 8);
  ASSERT_EQ(diff.width, 3u);
  ASSERT_EQ(diff.height, 2u);
  const uint8_t* marked = diff.pixel(2, 1);
  EXPECT_EQ(marked[0], 255);
  EXPECT_EQ(marked[1], 0);
  EXPECT_EQ(marked[2], 0);
  const uint8_t* other = diff.pixel(0, 0);  // (30 + 60 + 90) / 12
  EXPECT_EQ(other[0], 15);
  EXPECT_EQ(other[1], 15);
  EXPECT_EQ(other[2], 15);
}

TEST(PngRgb, WritesAndReadsBack) {
  ScratchDir dir;
  ASSERT_TRUE(dir.ok());
  RgbImage a = solidImage(5, 3, 0, 0, 0);
  for (unsigned y = 0; y < 3; ++y)
    for (unsigned x = 0; x < 5; ++x) setPixel(a, x, y, uint8_t(x * 50), uint8_t(y * 100), uint8_t(x + y));
  RgbImage b;
  std::string error;
  ASSERT_TRUE(readPng(write(dir, "a.png", a), b, error)) << error;
  EXPECT_EQ(b.width, 5u);
  EXPECT_EQ(b.height, 3u);
  EXPECT_EQ(b.rgb, a.rgb);
}

TEST(PngRgb, AlphaIsDroppedNotComposited) {
  ScratchDir dir;
  ASSERT_TRUE(dir.ok());
  const uint8_t rgba[] = {10, 20, 30, 0, 200, 100, 50, 128};
  writeRaw(dir.path("alpha.png"), 2, 1, PNG_FORMAT_RGBA, rgba);
  RgbImage image;
  std::string error;
  ASSERT_TRUE(readPng(dir.path("alpha.png"), image, error)) << error;
  ASSERT_EQ(image.rgb.size(), 6u);
  EXPECT_EQ(image.rgb, (std::vector<uint8_t>{10, 20, 30, 200, 100, 50}));
}

TEST(PngRgb, GreyBecomesRgb) {
  ScratchDir dir;
  ASSERT_TRUE(dir.ok());
  const uint8_t grey[] = {77, 0, 255};
  writeRaw(dir.path("grey.png"), 3, 1, PNG_FORMAT_GRAY, grey);
  RgbImage image;
  std::string error;
  ASSERT_TRUE(readPng(dir.path("grey.png"), image, error)) << error;
  EXPECT_EQ(image.rgb, (std::vector<uint8_t>{77, 77, 77, 0, 0, 0, 255, 255, 255}));
}

TEST(PngRgb, ReportsWhatItCannotRead) {
  ScratchDir dir;
  ASSERT_TRUE(dir.ok());
  RgbImage image;
  std::string error;
  EXPECT_FALSE(readPng(dir.path("missing.png"), image, error));
  EXPECT_FALSE(error.empty());
}

// The command line.
class PngCompareTool : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir.ok());
    a = write(dir, "a.png", solidImage(10, 10, 100, 100, 100));
    RgbImage off = solidImage(10, 10, 100, 100, 100);
    setPixel(off, 3, 4, 110, 100, 100);
    b = write(dir, "b.png", off);
  }
  test::ProgramRun compare(const std::string& arguments) {
    return runProgram(std::string(CGVK_PNG_COMPARE) + " " + arguments);
  }

  ScratchDir dir;
  std::string a, b;
};

TEST_F(PngCompareTool, SamePicture) {
  auto run = compare(a + " " + a);
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.output, "sizes 10x10 10x10, max 0, mean 0.0000, 0.0000% over 8 (0 of 100 pixels): match\n");
}

TEST_F(PngCompareTool, OnePixelInAHundredIsWithinTheDefaultFraction) {
  auto run = compare(a + " " + b);
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.output, "sizes 10x10 10x10, max 10, mean 0.0333, 1.0000% over 8 (1 of 100 pixels): match\n");
}

TEST_F(PngCompareTool, MaxFractionAndTolerance) {
  auto strict = compare(a + " " + b + " --max-fraction 0.005");
  EXPECT_EQ(strict.status, 1);
  EXPECT_EQ(strict.output, "sizes 10x10 10x10, max 10, mean 0.0333, 1.0000% over 8 (1 of 100 pixels): differs\n");
  auto none = compare(a + " " + b + " --max-fraction=0 --tolerance 10");
  EXPECT_EQ(none.status, 0);
  EXPECT_EQ(none.output, "sizes 10x10 10x10, max 10, mean 0.0333, 0.0000% over 10 (0 of 100 pixels): match\n");
  auto tight = compare("--tolerance 9 --max-fraction 0 " + a + " " + b);
  EXPECT_EQ(tight.status, 1);
}

TEST_F(PngCompareTool, SizesDiffer) {
  std::string wide = write(dir, "wide.png", solidImage(12, 10, 100, 100, 100));
  auto run = compare(a + " " + wide);
  EXPECT_EQ(run.status, 1);
  EXPECT_EQ(run.output, "sizes 10x10 12x10: sizes differ\n");
}

TEST_F(PngCompareTool, WritesTheDifferencePicture) {
  auto run = compare(a + " " + b + " --diff " + dir.path("diff.png"));
  EXPECT_EQ(run.status, 0);
  RgbImage diff;
  std::string error;
  ASSERT_TRUE(readPng(dir.path("diff.png"), diff, error)) << error;
  ASSERT_EQ(diff.width, 10u);
  EXPECT_EQ(diff.pixel(3, 4)[0], 255);
  EXPECT_EQ(diff.pixel(3, 4)[1], 0);
  EXPECT_EQ(diff.pixel(0, 0)[0], 25);  // (100 + 100 + 100) / 12
}

TEST_F(PngCompareTool, BadUsageAndUnreadableFiles) {
  std::string text = dir.path("text.png");
  ASSERT_EQ(runProgram("echo not a picture > " + text).status, 0);
  EXPECT_EQ(compare(a).status, 2);
  EXPECT_EQ(compare(a + " " + b + " " + a).status, 2);
  EXPECT_EQ(compare(a + " " + dir.path("missing.png")).status, 2);
  EXPECT_EQ(compare(text + " " + a).status, 2);
  EXPECT_EQ(compare(a + " " + b + " --tolerance 300").status, 2);
  EXPECT_EQ(compare(a + " " + b + " --tolerance x").status, 2);
  EXPECT_EQ(compare(a + " " + b + " --max-fraction 2").status, 2);
  EXPECT_EQ(compare(a + " " + b + " --tolerance").status, 2);
  EXPECT_EQ(compare(a + " " + b + " --frobnicate 1").status, 2);
  auto run = compare(a + " " + dir.path("missing.png"));
  EXPECT_NE(run.output.find("missing.png"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace cgvk::retroarch
