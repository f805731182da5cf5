// Drawing with tessellation control and evaluation programs between
// flat.cg's flatV and flatF (programs/tessellation.cg). Expected pixels are
// worked out on the host from the tessellator's grid: with SPACE_EQUAL and
// every level L, a quad patch becomes the (L+1) x (L+1) grid u = i/L,
// v = j/L (Vulkan 1.3, 22.9, "Quad Tessellation"); a colour that is a
// function of u alone (or v alone) is linear across each cell whichever way
// the cell is split into triangles, so a pixel's colour is that function
// interpolated linearly between the grid lines around it. A pixel (x, y)
// of a W x H image has its centre at clip x = -1 + (2x + 1) / W,
// y = 1 - (2y + 1) / H (OpenGL convention). Values are compared within
// kTolerance of 8-bit steps; pixels within kEdge of a patch's border (in
// clip units) are left out, where the rasterizer's tie rule decides.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using Rgba8 = std::array<uint8_t, 4>;
constexpr int kTolerance = 2;
constexpr double kEdge = 0.02;

double centreX(uint32_t x, uint32_t w) { return -1.0 + (2.0 * x + 1.0) / w; }
double centreY(uint32_t y, uint32_t h) { return 1.0 - (2.0 * y + 1.0) / h; }

double wave(double t) { return 0.5 + 0.5 * std::cos(4 * M_PI * t); }

// `f` sampled at the grid lines i/L and interpolated linearly between them.
double onGrid(double (*f)(double), double t, int level) {
  const double s = t * level;
  const int i = std::min(int(std::floor(s)), level - 1);
  const double a = f(double(i) / level), b = f(double(i + 1) / level);
  return a + (b - a) * (s - i);
}

std::shared_ptr<RenderProgram> tessellated(const char* control, const char* evaluation) {
  RenderFiles files;
  files.vertex = {programPath("flat.cg"), "flatV"};
  files.tessControl = {programPath("tessellation.cg"), control};
  files.tessEval = {programPath("tessellation.cg"), evaluation};
  files.fragment = {programPath("flat.cg"), "flatF"};
  return RenderProgram::fromFiles(renderDevice(), files);
}

struct Rect {
  double x0, y0, x1, y1;
};

// A patch's 4 control points for quadTC: (x0, y0) at uv (0, 0), (x1, y0),
// (x1, y1), (x0, y1).
void addPatch(std::vector<float>& positions, Rect r) {
  for (auto [x, y] : {std::pair{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}})
    positions.insert(positions.end(), {float(x), float(y), 0, 1});
}

void setVertices(RenderProgram& p, const std::vector<float>& positions) {
  const size_t n = positions.size() / 4;
  p.setInput("POSITION", positions, 4);
  p.setInput("COLOR0", repeat({0, 0, 0, 1}, n), 4);
  p.setInput("TEXCOORD0", repeat({0, 0}, n), 2);
}

int channel(double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

TEST(RenderTessellation, QuadPatchesColourTheirGridAsTheHostComputes) {
  auto p = tessellated("quadTC", "quadTE");
  ASSERT_NE(p->tessControlReflection(), nullptr);
  ASSERT_NE(p->tessEvalReflection(), nullptr);
  EXPECT_EQ(p->tessControlReflection()->patchVertices, 4u);
  EXPECT_EQ(p->tessEvalReflection()->domain, TessDomain::Quads);
  EXPECT_EQ(p->geometryReflection(), nullptr);
  // Two patches: left (blue 0.25 from its PATCH0 value) and right (0.75).
  const Rect left{-0.9, -0.8, -0.1, 0.7}, right{0.1, -0.6, 0.85, 0.9};
  std::vector<float> positions;
  addPatch(positions, left);
  addPatch(positions, right);
  setVertices(*p, positions);
  p->setUniform("tint", {1, 1, 1, 1});
  const uint32_t w = 48, h = 40;
  // Level 4 samples the wave at 0, 1/4, ... (1, 0, 1, 0, 1: a zigzag);
  // level 2 at 0, 1/2, 1 (all 1: flat).
  for (int level : {4, 2}) {
    p->setUniform("level", {float(level)});
    Image img = p->draw(Primitive::Patches, 8, w, h, {0, 0, 0, 1});
    uint32_t checked = 0, background = 0;
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        const double cx = centreX(x, w), cy = centreY(y, h);
        const Rgba8 got = img.pixel8(x, y);
        bool near = false, in = false;
        Rgba8 want{0, 0, 0, 255};
        for (const Rect* r : {&left, &right}) {
          const bool inside = cx > r->x0 && cx < r->x1 && cy > r->y0 && cy < r->y1;
          near = near || (cx > r->x0 - kEdge && cx < r->x1 + kEdge && cy > r->y0 - kEdge && cy < r->y1 + kEdge &&
                          !(cx > r->x0 + kEdge && cx < r->x1 - kEdge && cy > r->y0 + kEdge && cy < r->y1 - kEdge));
          if (!inside) continue;
          in = true;
          const double u = (cx - r->x0) / (r->x1 - r->x0), v = (cy - r->y0) / (r->y1 - r->y0);
          want = {uint8_t(channel(onGrid(wave, u, level))), uint8_t(channel(onGrid(wave, v, level))),
                  uint8_t(channel(r == &left ? 0.25 : 0.75)), 255};
        }
        if (near) continue;
        for (size_t c = 0; c < 4; ++c)
          ASSERT_NEAR(int(got[c]), int(want[c]), kTolerance)
              << "level " << level << ", pixel " << x << "," << y << " channel " << c;
        (in ? checked : background) += 1;
      }
    EXPECT_GT(checked, 600u) << level;
    EXPECT_GT(background, 300u) << level;
  }
}

// A triangle patch at any level colours each point by its barycentric
// coordinates (linear, so the tessellation leaves it exact): TessCoord
// (1, 0, 0) is control point 0.
TEST(RenderTessellation, TrianglePatchIsColouredByItsBarycentricCoordinates) {
  auto p = tessellated("triTC", "triTE");
  EXPECT_EQ(p->tessEvalReflection()->domain, TessDomain::Triangles);
  const std::array<std::array<double, 2>, 3> t = {{{-0.8, -0.7}, {0.9, -0.5}, {-0.1, 0.85}}};
  std::vector<float> positions;
  for (auto [x, y] : t) positions.insert(positions.end(), {float(x), float(y), 0, 1});
  setVertices(*p, positions);
  p->setUniform("tint", {1, 1, 1, 1});
  p->setUniform("level", {3.0f});
  const uint32_t w = 40, h = 40;
  Image img = p->draw(Primitive::Patches, 3, w, h, {0, 0, 0, 1});
  uint32_t checked = 0;
  const double area = (t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1]);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const double px = centreX(x, w), py = centreY(y, h);
      std::array<double, 3> b;
      for (int i = 0; i < 3; ++i) {
        const auto& q = t[size_t((i + 1) % 3)];
        const auto& r = t[size_t((i + 2) % 3)];
        b[size_t(i)] = ((q[0] - px) * (r[1] - py) - (r[0] - px) * (q[1] - py)) / area;
      }
      const double least = std::min({b[0], b[1], b[2]});
      if (std::abs(least) < 0.03) continue;  // by an edge
      const Rgba8 got = img.pixel8(x, y);
      const Rgba8 want = least < 0 ? Rgba8{0, 0, 0, 255}
                                   : Rgba8{uint8_t(channel(b[0])), uint8_t(channel(b[1])), uint8_t(channel(b[2])), 255};
      for (size_t c = 0; c < 4; ++c)
        ASSERT_NEAR(int(got[c]), int(want[c]), kTolerance) << "pixel " << x << "," << y << " channel " << c;
      checked += least > 0;
    }
  EXPECT_GT(checked, 300u);
}

// With geometry.cg's passG after the evaluation program (the five stages),
// each tessellated triangle goes through unchanged: the same picture.
TEST(RenderTessellation, AGeometryProgramAfterTheEvaluationProgramSeesItsTriangles) {
  RenderFiles files;
  files.vertex = {programPath("flat.cg"), "flatV"};
  files.tessControl = {programPath("tessellation.cg"), "quadTC"};
  files.tessEval = {programPath("tessellation.cg"), "quadTE"};
  files.fragment = {programPath("flat.cg"), "flatF"};
  auto without = RenderProgram::fromFiles(renderDevice(), files);
  files.geometry = {programPath("geometry.cg"), "passG"};
  auto with = RenderProgram::fromFiles(renderDevice(), files);
  ASSERT_NE(with->geometryReflection(), nullptr);
  std::vector<float> positions;
  addPatch(positions, {-0.8, -0.9, 0.7, 0.6});
  Image want, got;
  for (auto* p : {without.get(), with.get()}) {
    setVertices(*p, positions);
    p->setUniform("tint", {1, 1, 1, 1});
    p->setUniform("level", {4.0f});
    (p == without.get() ? want : got) = p->draw(Primitive::Patches, 4, 32, 32, {0, 0, 0, 1});
  }
  uint32_t drawn = 0;
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 32; ++x) {
      ASSERT_EQ(got.pixel8(x, y), want.pixel8(x, y)) << "pixel " << x << "," << y;
      drawn += want.pixel8(x, y) != Rgba8{0, 0, 0, 255};
    }
  EXPECT_GT(drawn, 400u);
}

TEST(RenderTessellation, DrawsTakePatchesOfTheControlPointCount) {
  auto p = tessellated("quadTC", "quadTE");
  std::vector<float> positions;
  addPatch(positions, {-1, -1, 1, 1});
  setVertices(*p, positions);
  p->setUniform("tint", {1, 1, 1, 1});
  p->setUniform("level", {1.0f});
  std::string m = errorOf([&] { p->draw(Primitive::Triangles, 3, 8, 8); });
  EXPECT_NE(m.find("drawn with Primitive::Patches (of the control program's 4 control points)"), std::string::npos) << m;
  m = errorOf([&] { p->draw(Primitive::Patches, 3, 8, 8); });
  EXPECT_NE(m.find("patches of 4 control points take a multiple of 4"), std::string::npos) << m;
  auto pair = flatPair("flatF");
  setVertices(*pair, positions);
  pair->setUniform("tint", {1, 1, 1, 1});
  m = errorOf([&] { pair->draw(Primitive::Patches, 4, 8, 8); });
  EXPECT_NE(m.find("Primitive::Patches feeds tessellation programs"), std::string::npos) << m;
}

TEST(RenderTessellation, LinkErrorsNameTheStages) {
  std::string m = errorOf([&] { tessellated("quadTC", "unlinkedTE"); });
  EXPECT_NE(m.find("tessellation evaluation input"), std::string::npos) << m;
  EXPECT_NE(m.find("has no tessellation control output with semantic TEXCOORD5"), std::string::npos) << m;
  m = errorOf([&] { tessellated("triTC", "quadTE"); });
  EXPECT_NE(m.find("reads patches of 4 control points (PATCH_4); the control program writes 3"), std::string::npos)
      << m;
  RenderFiles files;
  files.vertex = {programPath("flat.cg"), "flatV"};
  files.tessControl = {programPath("tessellation.cg"), "quadTC"};
  files.fragment = {programPath("flat.cg"), "flatF"};
  m = errorOf([&] { RenderProgram::fromFiles(renderDevice(), files); });
  EXPECT_NE(m.find("tessellation takes both"), std::string::npos) << m;
}

}  // namespace
}  // namespace cgvk::test
