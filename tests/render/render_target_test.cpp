// Render targets: drawn into, read back, sampled by another program with a
// chosen filter and wrap mode, and the misuses drawInto refuses. Expected
// pixels are worked out by hand as in render_test.cpp.
#include <array>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using Rgba8 = std::array<uint8_t, 4>;

std::shared_ptr<RenderProgram> flatRed(ColorFormat format) {
  RenderOptions o;
  o.color = format;
  o.depthTest = false;
  auto p = flatPair("flatF", o);
  p->setInput("POSITION", rect(-1, -1, 0, 1), 4);  // the left half
  p->setInput("COLOR0", repeat({1, 0, 0, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  return p;
}

TEST(RenderTarget, DrawIntoAndReadBack) {
  auto target = RenderTarget::create(renderDevice(), 4, 2);
  Image cleared = target->read();
  EXPECT_EQ(cleared.pixel8(3, 1), (Rgba8{0, 0, 0, 0}));
  auto p = flatRed(ColorFormat::RGBA8);
  p->setUniform("tint", {1, 1, 1, 1});
  p->drawInto(*target, Primitive::Triangles, 6, {0, 0, 1, 1});
  Image img = target->read();
  EXPECT_EQ(img.pixel8(0, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(img.pixel8(3, 1), (Rgba8{0, 0, 255, 255}));
}

TEST(RenderTarget, FloatTargetKeepsValuesOverOne) {
  auto target = RenderTarget::create(renderDevice(), 2, 1, ColorFormat::RGBA32F);
  auto p = flatRed(ColorFormat::RGBA32F);
  p->setUniform("tint", {3.5f, 1, 1, 1});
  p->drawInto(*target, Primitive::Triangles, 6);
  EXPECT_FLOAT_EQ(target->read().pixel(0, 0)[0], 3.5f);
}

// A second program samples the first one's target across a 4-pixel-wide
// picture: u = (x + 0.5) / 4 over a 2x1 target (red, blue).
TEST(RenderTarget, SampledWithFilterAndWrap) {
  auto target = RenderTarget::create(renderDevice(), 2, 1);
  auto red = flatRed(ColorFormat::RGBA8);
  red->setUniform("tint", {1, 1, 1, 1});
  red->drawInto(*target, Primitive::Triangles, 6, {0, 0, 1, 1});

  auto p = flatPair("texturedF");
  p->setInput("POSITION", rect(-1, -1, 1, 1), 4);
  p->setInput("COLOR0", repeat({1, 1, 1, 1}, 6), 4);
  p->setInput("TEXCOORD0", std::vector<float>{0, 0.5f, 1, 0.5f, 1, 0.5f, 0, 0.5f, 1, 0.5f, 0, 0.5f}, 2);
  p->setTexture("decal", target, {Filter::Nearest, Wrap::ClampToEdge, false});
  Image nearest = p->draw(Primitive::Triangles, 6, 4, 1);
  EXPECT_EQ(nearest.pixel8(1, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(nearest.pixel8(2, 0), (Rgba8{0, 0, 255, 255}));
  // Linear: texel coordinates 2u - 0.5 = -0.25, 0.25, 0.75, 1.25; with
  // clamp_to_edge pixel 1 is 3/4 red, 1/4 blue.
  p->setTexture("decal", target, {Filter::Linear, Wrap::ClampToEdge, false});
  Image linear = p->draw(Primitive::Triangles, 6, 4, 1);
  EXPECT_EQ(linear.pixel8(0, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_NEAR(linear.pixel8(1, 0)[0], 191, 1);
  EXPECT_NEAR(linear.pixel8(1, 0)[2], 64, 1);
  // Repeat: pixel 0 mixes in the last texel (blue) instead.
  p->setTexture("decal", target, {Filter::Linear, Wrap::Repeat, false});
  EXPECT_NEAR(p->draw(Primitive::Triangles, 6, 4, 1).pixel8(0, 0)[2], 64, 1);
}

TEST(RenderTarget, DrawIntoRefusesAWrongFormatOrASampledTarget) {
  RenderOptions noDepth;
  noDepth.depthTest = false;
  auto p = flatPair("texturedF", noDepth);
  p->setInput("POSITION", rect(-1, -1, 1, 1), 4);
  p->setInput("COLOR0", repeat({1, 1, 1, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  auto floats = RenderTarget::create(renderDevice(), 2, 2, ColorFormat::RGBA32F);
  auto target = RenderTarget::fromImage(renderDevice(), Image(2, 2, {0, 1, 0, 1}));
  EXPECT_EQ(target->read().pixel8(1, 1), (Rgba8{0, 255, 0, 255}));
  p->setTexture("decal", target);
  EXPECT_THROW(p->drawInto(*floats, Primitive::Triangles, 6), Error);
  EXPECT_THROW(p->drawInto(*target, Primitive::Triangles, 6), Error);
}

}  // namespace
}  // namespace cgvk::test
