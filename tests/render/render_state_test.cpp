// Render state (RenderState, cgvk/render.h) on the pipeline: blending
// factors and equations, depth compare and write, culling by winding,
// colour masks, stencil, each drawn onto a float target so the expected
// values are the equations of OpenGL 4.6 (17.3.6 blending, 17.3.5 stencil,
// 14.6.1 culling) worked by hand from the colours drawn.
#include <array>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using Rgba = std::array<float, 4>;

// A program that draws flat colour: the colour is the tint uniform.
std::shared_ptr<RenderProgram> flat() {
  RenderOptions o;
  o.color = ColorFormat::RGBA32F;
  return flatPair("flatF", o);
}

// Draws `positions` (vec4 each) in colour `c` with `state` onto the target.
void drawOnto(RenderProgram& p, RenderTarget& t, const std::vector<float>& positions, Rgba c,
              const RenderState& state) {
  const size_t n = positions.size() / 4;
  p.setInput("POSITION", positions, 4);
  p.setInput("COLOR0", repeat({1, 1, 1, 1}, n), 4);
  p.setInput("TEXCOORD0", repeat({0, 0}, n), 2);
  p.setUniform("tint", {c[0], c[1], c[2], c[3]});
  p.setRenderState(state);
  p.drawOnto(t, Primitive::Triangles, uint32_t(n));
}

void expectPixel(const Image& img, uint32_t x, uint32_t y, Rgba want) {
  const Rgba got = img.pixel(x, y);
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1e-6) << "pixel (" << x << ", " << y << ") channel " << i;
}

// A 4x2 float target cleared to `clear` (drawInto with nothing drawn
// would need a draw; the first draw here is a full quad instead).
std::shared_ptr<RenderTarget> target(Rgba clear, RenderProgram& p) {
  auto t = RenderTarget::create(renderDevice(), 4, 2, ColorFormat::RGBA32F);
  p.setInput("POSITION", rect(-1, -1, 1, 1, 0.9f), 4);
  p.setInput("COLOR0", repeat({1, 1, 1, 1}, 6), 4);
  p.setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  p.setUniform("tint", {clear[0], clear[1], clear[2], clear[3]});
  RenderState s;
  s.depthTest = false;  // leaves depth at 1
  p.setRenderState(s);
  p.drawInto(*t, Primitive::Triangles, 6);
  return t;
}

RenderState blendState(BlendFactor src, BlendFactor dst, BlendOp op = BlendOp::Add) {
  RenderState s;
  s.depthTest = false;
  s.blend = true;
  s.srcColor = s.srcAlpha = src;
  s.dstColor = s.dstAlpha = dst;
  s.colorOp = s.alphaOp = op;
  return s;
}

TEST(RenderState, SourceAlphaOverOpaque) {
  auto p = flat();
  const Rgba a{0.2f, 0.4f, 0.6f, 1.0f}, b{1.0f, 0.0f, 0.0f, 0.25f};
  auto t = target(a, *p);
  drawOnto(*p, *t, rect(-1, -1, 0, 1), b, blendState(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha));
  const Image img = t->read();
  // result = B * B.a + A * (1 - B.a), every channel alpha included.
  const float s = b[3], d = 1 - b[3];
  expectPixel(img, 0, 0, {b[0] * s + a[0] * d, b[1] * s + a[1] * d, b[2] * s + a[2] * d, b[3] * s + a[3] * d});
  expectPixel(img, 3, 1, a);  // the right half was not drawn over
}

TEST(RenderState, EquationsAndConstantColour) {
  auto p = flat();
  const Rgba a{0.5f, 0.5f, 0.5f, 0.5f}, b{0.25f, 0.75f, 0.125f, 1.0f};
  struct Case {
    RenderState state;
    Rgba want;
  };
  RenderState constant = blendState(BlendFactor::ConstantColor, BlendFactor::One);
  constant.blendConstant = {0.5f, 0.25f, 1.0f, 0.0f};
  RenderState separate = blendState(BlendFactor::One, BlendFactor::One);
  separate.srcAlpha = BlendFactor::Zero;  // alpha keeps the destination's
  const Case cases[] = {
      {blendState(BlendFactor::One, BlendFactor::One), {0.75f, 1.25f, 0.625f, 1.5f}},
      {blendState(BlendFactor::One, BlendFactor::One, BlendOp::Subtract), {-0.25f, 0.25f, -0.375f, 0.5f}},
      {blendState(BlendFactor::One, BlendFactor::One, BlendOp::ReverseSubtract), {0.25f, -0.25f, 0.375f, -0.5f}},
      {blendState(BlendFactor::One, BlendFactor::One, BlendOp::Min), {0.25f, 0.5f, 0.125f, 0.5f}},
      {blendState(BlendFactor::One, BlendFactor::One, BlendOp::Max), {0.5f, 0.75f, 0.5f, 1.0f}},
      {blendState(BlendFactor::DstColor, BlendFactor::Zero), {0.125f, 0.375f, 0.0625f, 0.5f}},
      // src * constant + dst: (0.25*0.5, 0.75*0.25, 0.125*1, 1*0) + 0.5
      {constant, {0.625f, 0.6875f, 0.625f, 0.5f}},
      {separate, {0.75f, 1.25f, 0.625f, 0.5f}},
  };
  for (const Case& c : cases) {
    auto t = target(a, *p);
    drawOnto(*p, *t, rect(-1, -1, 1, 1), b, c.state);
    expectPixel(t->read(), 1, 1, c.want);
  }
}

TEST(RenderState, DepthCompareAndWrite) {
  auto p = flat();
  const Rgba red{1, 0, 0, 1}, green{0, 1, 0, 1}, blue{0, 0, 1, 1};
  RenderState less;  // the default: test on, LESS, writes on
  // Clip z 0.5 is depth 0.75 (z from -w..w to 0..1); 0 is 0.5; 0.2 is 0.6.
  {
    auto t = target({0, 0, 0, 1}, *p);
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.5f), red, less);
    RenderState greater = less;
    greater.depthCompare = CompareOp::Greater;
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.0f), green, greater);  // 0.5 > 0.75 fails
    expectPixel(t->read(), 0, 0, red);
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.0f), green, less);  // 0.5 < 0.75 passes, writes 0.5
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.2f), blue, less);   // 0.6 < 0.5 fails
    expectPixel(t->read(), 0, 0, green);
    RenderState equal = less;
    equal.depthCompare = CompareOp::Equal;
    drawOnto(*p, *t, rect(-1, -1, 0, 1, 0.0f), blue, equal);  // the same depth again: passes
    expectPixel(t->read(), 0, 0, blue);
    expectPixel(t->read(), 3, 0, green);
  }
  {
    auto t = target({0, 0, 0, 1}, *p);
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.5f), red, less);
    RenderState noWrite = less;
    noWrite.depthWrite = false;
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.0f), green, noWrite);  // drawn, depth stays 0.75
    drawOnto(*p, *t, rect(-1, -1, 1, 1, 0.2f), blue, less);      // 0.6 < 0.75 passes
    expectPixel(t->read(), 0, 0, blue);
  }
}

// Counter-clockwise as OpenGL sees it (y up): (-1,-1), (1,-1), (-1,1).
const std::vector<float> kCounterClockwise = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};
const std::vector<float> kClockwise = {-1, -1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1};

TEST(RenderState, CullingByWinding) {
  auto p = flat();
  const Rgba black{0, 0, 0, 1}, white{1, 1, 1, 1};
  struct Case {
    CullMode cull;
    FrontFace front;
    bool ccwDrawn, cwDrawn;
  };
  const Case cases[] = {{CullMode::None, FrontFace::CounterClockwise, true, true},
                        {CullMode::Back, FrontFace::CounterClockwise, true, false},
                        {CullMode::Front, FrontFace::CounterClockwise, false, true},
                        {CullMode::Back, FrontFace::Clockwise, false, true},
                        {CullMode::FrontAndBack, FrontFace::CounterClockwise, false, false}};
  for (const Case& c : cases) {
    RenderState s;
    s.depthTest = false;
    s.cull = c.cull;
    s.frontFace = c.front;
    for (bool ccw : {true, false}) {
      auto t = target(black, *p);
      drawOnto(*p, *t, ccw ? kCounterClockwise : kClockwise, white, s);
      // Pixel (0, 1), the lower left, lies inside either triangle.
      expectPixel(t->read(), 0, 1, (ccw ? c.ccwDrawn : c.cwDrawn) ? white : black);
    }
  }
}

TEST(RenderState, ColourMask) {
  auto p = flat();
  auto t = target({0.1f, 0.2f, 0.3f, 0.4f}, *p);
  RenderState s;
  s.depthTest = false;
  s.colorWrite = {true, false, true, false};
  drawOnto(*p, *t, rect(-1, -1, 1, 1), {1, 1, 1, 1}, s);
  expectPixel(t->read(), 2, 1, {1.0f, 0.2f, 1.0f, 0.4f});
}

TEST(RenderState, StencilMarksThenMasks) {
  auto p = flat();
  auto t = target({0, 0, 0, 1}, *p);
  RenderState mark;
  mark.depthTest = false;
  mark.stencilTest = true;
  mark.front.compare = mark.back.compare = CompareOp::Always;
  mark.front.pass = mark.back.pass = StencilOp::Replace;
  mark.front.reference = mark.back.reference = 1;
  mark.colorWrite = {false, false, false, false};
  drawOnto(*p, *t, rect(-1, -1, 0, 1), {1, 1, 1, 1}, mark);  // stencil 1 on the left half, no colour
  expectPixel(t->read(), 0, 0, {0, 0, 0, 1});
  RenderState masked;
  masked.depthTest = false;
  masked.stencilTest = true;
  masked.front.compare = masked.back.compare = CompareOp::Equal;
  masked.front.reference = masked.back.reference = 1;
  drawOnto(*p, *t, rect(-1, -1, 1, 1), {0, 1, 0, 1}, masked);
  const Image img = t->read();
  expectPixel(img, 1, 0, {0, 1, 0, 1});
  expectPixel(img, 2, 0, {0, 0, 0, 1});
  RenderState notEqual = masked;
  notEqual.front.compare = notEqual.back.compare = CompareOp::NotEqual;
  drawOnto(*p, *t, rect(-1, -1, 1, 1), {0, 0, 1, 1}, notEqual);
  expectPixel(t->read(), 1, 0, {0, 1, 0, 1});
  expectPixel(t->read(), 2, 0, {0, 0, 1, 1});
}

TEST(RenderState, LinePolygonModeDrawsEdgesOnly) {
  auto p = flat();
  auto t = RenderTarget::create(renderDevice(), 8, 8, ColorFormat::RGBA32F);
  p->setInput("POSITION", rect(-1, -1, 1, 1, 0.9f), 4);
  p->setInput("COLOR0", repeat({1, 1, 1, 1}, 6), 4);
  p->setInput("TEXCOORD0", repeat({0, 0}, 6), 2);
  p->setUniform("tint", {0, 0, 0, 1});
  RenderState s;
  s.depthTest = false;
  p->setRenderState(s);
  p->drawInto(*t, Primitive::Triangles, 6);
  s.polygon = PolygonMode::Line;
  // A triangle well inside the picture: its interior stays black.
  drawOnto(*p, *t, {-0.75f, -0.75f, 0, 1, 0.75f, -0.75f, 0, 1, -0.75f, 0.75f, 0, 1}, {1, 1, 1, 1}, s);
  expectPixel(t->read(), 2, 5, {0, 0, 0, 1});
  int lit = 0;
  const Image img = t->read();
  for (uint32_t y = 0; y < 8; ++y)
    for (uint32_t x = 0; x < 8; ++x) lit += img.pixel(x, y)[0] == 1.0f;
  EXPECT_GT(lit, 4);
}

}  // namespace
}  // namespace cgvk::test
