// Pixel checks on rendered images. Expected values are worked out by hand
// from the geometry: a pixel (x, y) of a W x H image has its centre at
// clip x = -1 + (2x + 1) / W and, in the OpenGL convention, clip
// y = 1 - (2y + 1) / H.
#include <array>

#include "render_fixture.h"
#include "support/floats.h"

namespace cgvk::test {
namespace {

using Rgba8 = std::array<uint8_t, 4>;

TEST(Render, FlatRectangleIsExact) {
  auto p = flatPair("flatF");
  p->setInput("POSITION", rect(-1, -1, 0, 1), 4);  // the left half
  p->setInput("COLOR0", repeat({0, 1, 0, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  p->setUniform("tint", {1, 0.5f, 1, 1});
  Image img = p->draw(Primitive::Triangles, 6, 16, 16, {0, 0, 1, 1});
  for (uint32_t y = 0; y < 16; ++y) {
    for (uint32_t x = 0; x < 16; ++x) {
      // Green 1 * tint 0.5 stores as 0.5 * 255 = 127.5 rounded either way
      // (unorm8Of); everything else is exact.
      Rgba8 got = img.pixel8(x, y);
      if (x < 8) {
        ASSERT_TRUE(unorm8Of(0.5, got[1])) << "pixel " << x << "," << y << ": green " << int(got[1]);
        got[1] = 0;
      }
      Rgba8 want = x < 8 ? Rgba8{0, 0, 0, 255} : Rgba8{0, 0, 255, 255};
      ASSERT_EQ(got, want) << "pixel " << x << "," << y;
    }
  }
}

TEST(Render, UpperHalfOfClipSpaceIsTheUpperHalfOfTheImage) {
  auto p = flatPair("flatF");
  p->setInput("POSITION", rect(-1, 0, 1, 1), 4);
  p->setInput("COLOR0", repeat({1, 0, 0, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  p->setUniform("tint", {1, 1, 1, 1});
  Image img = p->draw(Primitive::Triangles, 6, 16, 16);
  // Row 7's centre is at clip y = 1/16 (inside), row 8's at -1/16 (outside).
  for (uint32_t x = 0; x < 16; ++x) {
    EXPECT_EQ(img.pixel8(x, 0), (Rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img.pixel8(x, 7), (Rgba8{255, 0, 0, 255}));
    EXPECT_EQ(img.pixel8(x, 8), (Rgba8{0, 0, 0, 0}));
    EXPECT_EQ(img.pixel8(x, 15), (Rgba8{0, 0, 0, 0}));
  }
}

TEST(Render, VulkanConventionPutsPositiveYAtTheBottom) {
  RenderOptions o;
  o.convention = ClipConvention::Vulkan;
  auto p = flatPair("flatF", o);
  p->setInput("POSITION", rect(-1, 0, 1, 1, 0.5f), 4);  // z = 0.5: inside Vulkan's 0..w
  p->setInput("COLOR0", repeat({1, 0, 0, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  p->setUniform("tint", {1, 1, 1, 1});
  Image img = p->draw(Primitive::Triangles, 6, 16, 16);
  EXPECT_EQ(img.pixel8(3, 0), (Rgba8{0, 0, 0, 0}));
  EXPECT_EQ(img.pixel8(3, 15), (Rgba8{255, 0, 0, 255}));
}

TEST(Render, TextureCoordinateUGrowsToTheRight) {
  auto p = flatPair("texturedF");
  p->setInput("POSITION", rect(-1, -1, 1, 1), 4);
  p->setInput("COLOR0", repeat({1, 1, 1, 1}, 6), 4);
  // u from 0 at the left edge to 1 at the right; v constant.
  p->setInput("TEXCOORD0", std::vector<float>{0, 0.5f, 1, 0.5f, 1, 0.5f, 0, 0.5f, 1, 0.5f, 0, 0.5f}, 2);
  Image tex(4, 1);
  tex.setPixel(0, 0, {1, 0, 0, 1});
  tex.setPixel(1, 0, {0, 1, 0, 1});
  tex.setPixel(2, 0, {0, 0, 1, 1});
  tex.setPixel(3, 0, {1, 1, 1, 1});
  p->setTexture("decal", tex);
  // 4 pixels across a 4-texel texture: each pixel centre u = (x + 0.5) / 4
  // is a texel centre, where linear filtering returns that texel.
  Image img = p->draw(Primitive::Triangles, 6, 4, 4);
  const Rgba8 want[4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  for (uint32_t y = 0; y < 4; ++y)
    for (uint32_t x = 0; x < 4; ++x)
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(img.pixel8(x, y)[c], want[x][c], 1) << x << "," << y;
}

// Depth through WPOS.z: clip z = -w..w maps to 0..1 in the OpenGL
// convention, so z/w = 0 gives 0.5 and -0.5 gives 0.25.
TEST(Render, OpenGlDepthRangeMapsMinusWToZero) {
  RenderOptions o;
  o.color = ColorFormat::RGBA32F;
  auto p = flatPair("depthF", o);
  std::vector<float> pos = rect(-1, -1, 0, 1, 0.0f);
  std::vector<float> right = rect(0, -1, 1, 1, -0.5f);
  pos.insert(pos.end(), right.begin(), right.end());
  p->setInput("POSITION", pos, 4);
  p->setInput("COLOR0", repeat({1, 1, 1, 1}, 12), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 12), 2);
  Image img = p->draw(Primitive::Triangles, 12, 8, 8);
  EXPECT_FLOAT_EQ(img.pixel(1, 3)[0], 0.5f);
  EXPECT_FLOAT_EQ(img.pixel(6, 3)[0], 0.25f);
}

// What a fragment program observes follows the convention too. On a full
// quad whose TEXCOORD0.y grows from 0 at the bottom edge to 1 at the top,
// an 8 x 4 target's row y (0 at the top of the image) has its centre at
// OpenGL's window y = 4 - y - 0.5, and v grows upwards: ddy(v) = +1/4 (the
// module as compiled would give y + 0.5 and -1/4 there). In the Vulkan
// convention the picture is upside down (clip y = +1 at the bottom row) and
// the module runs as compiled: the window y counts from the top, y + 0.5,
// and v grows downwards with it, so ddy(v) is +1/4 again.
TEST(Render, WindowPositionAndDdyFollowTheConvention) {
  for (ClipConvention c : {ClipConvention::OpenGL, ClipConvention::Vulkan}) {
    RenderOptions o;
    o.color = ColorFormat::RGBA32F;
    o.convention = c;
    auto p = flatPair("windowF", o);
    p->setInput("POSITION", rect(-1, -1, 1, 1, c == ClipConvention::Vulkan ? 0.5f : 0.0f), 4);
    p->setInput("COLOR0", repeat({1, 1, 1, 1}, 6), 4);
    // rect's corners, in its order: v = (y + 1) / 2 at each.
    std::vector<float> pos = rect(-1, -1, 1, 1);
    std::vector<float> uv;
    for (size_t i = 0; i < pos.size(); i += 4) uv.insert(uv.end(), {(pos[i] + 1) / 2, (pos[i + 1] + 1) / 2});
    p->setInput("TEXCOORD0", uv, 2);
    Image img = p->draw(Primitive::Triangles, 6, 8, 4);
    for (uint32_t y = 0; y < 4; ++y) {
      const float wantY = c == ClipConvention::OpenGL ? 4.0f - y - 0.5f : y + 0.5f;
      EXPECT_FLOAT_EQ(img.pixel(2, y)[0], 2.5f);
      EXPECT_FLOAT_EQ(img.pixel(2, y)[1], wantY) << "row " << y;
      EXPECT_NEAR(img.pixel(2, y)[2], 0.25f, 1e-5f) << "row " << y;
      EXPECT_NEAR(img.pixel(2, y)[3], 0.125f, 1e-5f);
    }
  }
}

TEST(Render, IndexedPointsNeedPsizeAndLinesDraw) {
  auto p = flatPair("flatF");
  p->setInput("POSITION", std::vector<float>{-1, 0, 0, 1, 1, 0, 0, 1}, 4);
  p->setInput("COLOR0", repeat({1, 1, 0, 1}, 2), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 2), 2);
  p->setUniform("tint", {1, 1, 1, 1});
  EXPECT_THROW(p->draw(Primitive::Points, 2, 8, 8), Error);
  p->setIndices(std::vector<uint32_t>{0, 1});
  // A horizontal line through clip y = 0 lights row 3 or 4 of 8 (the
  // diamond-exit rule picks one); every other row stays clear.
  Image img = p->draw(Primitive::Lines, 2, 8, 8);
  int lit = 0;
  for (uint32_t y = 0; y < 8; ++y) {
    bool on = img.pixel8(4, y) == Rgba8{255, 255, 0, 255};
    lit += on;
    if (on) {
      EXPECT_TRUE(y == 3 || y == 4) << y;
    }
  }
  EXPECT_EQ(lit, 1);
}

TEST(Render, PngRoundTrip) {
  Image img(3, 2, {0.2f, 0.4f, 0.6f, 1.0f});
  img.setPixel(2, 1, {1, 0, 0, 0.5f});
  TempDir dir("render");
  std::string path = dir.path("roundtrip.png");
  img.savePng(path);
  Image back = Image::load(path);
  ASSERT_EQ(back.width(), 3u);
  ASSERT_EQ(back.height(), 2u);
  EXPECT_EQ(back.pixel8(0, 0), (Rgba8{51, 102, 153, 255}));
  EXPECT_EQ(back.pixel8(2, 1), (Rgba8{255, 0, 0, 128}));
}

}  // namespace
}  // namespace cgvk::test
