// Drawing with a geometry program between flat.cg's flatV and a fragment
// program (programs/geometry.cg, programs/geometry_points.cg). Expected
// pixels come from the primitives the geometry program emits, worked out
// on the host: a pixel (x, y) of a W x H image has its centre at clip
// x = -1 + (2x + 1) / W and y = 1 - (2y + 1) / H (OpenGL convention).
#include <array>
#include <cmath>

#include "render_fixture.h"

namespace cgvk::test {
namespace {

using Rgba8 = std::array<uint8_t, 4>;

struct Point2 {
  double x, y;
};
using Triangle = std::array<Point2, 3>;

double centreX(uint32_t x, uint32_t w) { return -1.0 + (2.0 * x + 1.0) / w; }
double centreY(uint32_t y, uint32_t h) { return 1.0 - (2.0 * y + 1.0) / h; }

// Whether `p` is inside `t` (either winding); `nearEdge` is set where it
// lies within 1e-4 of an edge's line, where the rasterizer's tie rule
// decides.
bool inside(const Triangle& t, Point2 p, bool* nearEdge) {
  double side[3];
  for (int i = 0; i < 3; ++i) {
    const Point2 a = t[size_t(i)], b = t[size_t((i + 1) % 3)];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    side[i] = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len;
    if (std::abs(side[i]) < 1e-4) *nearEdge = true;
  }
  return (side[0] > 0 && side[1] > 0 && side[2] > 0) || (side[0] < 0 && side[1] < 0 && side[2] < 0);
}

std::shared_ptr<RenderProgram> triple(const std::string& geometryFile, const char* geometryEntry,
                                      const char* fragmentEntry = "flatF") {
  return RenderProgram::fromFiles(renderDevice(), programPath("flat.cg"), "flatV", programPath(geometryFile),
                                  geometryEntry, programPath("flat.cg"), fragmentEntry);
}

// flatV's inputs for `positions` (x, y, z, w each), `colors` (RGBA each).
void setVertices(RenderProgram& p, const std::vector<float>& positions, const std::vector<float>& colors) {
  const size_t n = positions.size() / 4;
  p.setInput("POSITION", positions, 4);
  p.setInput("COLOR0", colors, 4);
  p.setInput("TEXCOORD0", repeat({0, 0}, n), 2);
}

// Two triangles of interpolated colours at varied depths, one overlapping
// the other.
const std::vector<float> kPositions = {-0.9f, -0.8f, 0.5f, 1, 0.7f, -0.6f, -0.25f, 1, -0.2f, 0.9f, 0.0f, 1,
                                       -0.6f, 0.1f, -0.5f, 1, 0.8f, 0.3f, 0.75f, 1, 0.1f, -0.95f, 0.2f, 1};
const std::vector<float> kColors = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 1, 0, 1, 1, 1, 1, 0, 1, 1};

TEST(RenderGeometry, PassThroughDrawsWhatTheVertexProgramAloneDraws) {
  for (const char* fragment : {"flatF", "depthF"}) {
    auto pair = flatPair(fragment);
    auto withGeometry = triple("geometry.cg", "passG", fragment);
    ASSERT_NE(withGeometry->geometryReflection(), nullptr);
    EXPECT_EQ(withGeometry->geometryReflection()->inputPrimitive, InputPrimitive::Triangle);
    EXPECT_EQ(pair->geometryReflection(), nullptr);
    Image want, got;
    for (auto* p : {pair.get(), withGeometry.get()}) {
      setVertices(*p, kPositions, kColors);
      if (std::string(fragment) == "flatF") p->setUniform("tint", {1, 1, 1, 1});
      (p == pair.get() ? want : got) = p->draw(Primitive::Triangles, 6, 32, 32, {0, 0, 0, 1});
    }
    uint32_t drawn = 0;
    for (uint32_t y = 0; y < 32; ++y)
      for (uint32_t x = 0; x < 32; ++x) {
        ASSERT_EQ(got.pixel8(x, y), want.pixel8(x, y)) << fragment << ", pixel " << x << "," << y;
        drawn += want.pixel8(x, y) != Rgba8{0, 0, 0, 255};
      }
    EXPECT_GT(drawn, 200u) << fragment;
  }
}

// The OpenGL depth mapping applies to what the geometry program emits:
// clip z 0.5 at w 1 is window depth (0.5 + 1) / 2 = 0.75, 191.25 -> 191.
TEST(RenderGeometry, EmittedDepthFollowsTheOpenGLConvention) {
  auto p = triple("geometry.cg", "passG", "depthF");
  setVertices(*p, rect(-1, -1, 1, 1, 0.5f), repeat({1, 1, 1, 1}, 6));
  Image img = p->draw(Primitive::Triangles, 6, 4, 4);
  EXPECT_EQ(img.pixel8(1, 2), (Rgba8{191, 0, 0, 255}));
}

TEST(RenderGeometry, ShrunkTrianglesCoverWhatTheHostComputes) {
  // Two triangles, flat red and flat green (shrinkG takes the first
  // vertex's colour; the others' differ so that a wrong pick shows).
  const Triangle a = {{{-0.9, -0.9}, {0.2, -0.8}, {-0.7, 0.6}}};
  const Triangle b = {{{0.9, 0.95}, {-0.3, 0.7}, {0.85, -0.5}}};
  const float shrink = 0.6f;
  std::vector<float> positions, colors;
  for (const Triangle& t : {a, b})
    for (Point2 v : t) positions.insert(positions.end(), {float(v.x), float(v.y), 0, 1});
  colors = {1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1};
  auto p = triple("geometry.cg", "shrinkG");
  setVertices(*p, positions, colors);
  p->setUniform("tint", {1, 1, 1, 1});
  p->setUniform("shrink", {shrink});
  const uint32_t w = 40, h = 32;
  Image img = p->draw(Primitive::Triangles, 6, w, h, {0, 0, 0, 1});

  // The emitted triangles, on the host: each vertex moved toward the
  // centroid, c + shrink * (v - c).
  std::vector<Triangle> shrunk;
  for (const Triangle& t : {a, b}) {
    const Point2 c = {(t[0].x + t[1].x + t[2].x) / 3, (t[0].y + t[1].y + t[2].y) / 3};
    Triangle s;
    for (size_t i = 0; i < 3; ++i) s[i] = {c.x + shrink * (t[i].x - c.x), c.y + shrink * (t[i].y - c.y)};
    shrunk.push_back(s);
  }
  const Rgba8 colours[2] = {{255, 0, 0, 255}, {0, 255, 0, 255}};
  uint32_t covered[2] = {0, 0}, uncoveredOfOriginal = 0, checked = 0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const Point2 centre = {centreX(x, w), centreY(y, h)};
      bool near = false, originalNear = false;
      Rgba8 want = {0, 0, 0, 255};
      for (size_t i = 0; i < 2; ++i) {
        if (inside(shrunk[i], centre, &near)) {
          want = colours[i];
          ++covered[i];
        } else if (inside(i ? b : a, centre, &originalNear)) {
          ++uncoveredOfOriginal;
        }
      }
      if (near) continue;
      ++checked;
      ASSERT_EQ(img.pixel8(x, y), want) << "pixel " << x << "," << y;
    }
  // The picture tells shrunk triangles from whole ones.
  EXPECT_GT(covered[0], 40u);
  EXPECT_GT(covered[1], 40u);
  EXPECT_GT(uncoveredOfOriginal, 100u);
  EXPECT_GT(checked, w * h - 40);
}

TEST(RenderGeometry, PointsGrowIntoSquares) {
  // Squares of half-size (0.25, 0.125) about each point: with 32 x 32
  // pixels (centres at odd multiples of 1/32) their edges, at multiples of
  // 1/8, pass through no centre, so coverage is exact: 8 x 4 pixels each.
  const std::vector<Point2> points = {{-0.5, -0.5}, {0.5, 0.5}, {0.5, -0.5}};
  const Rgba8 colours[3] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}};
  std::vector<float> positions;
  for (Point2 c : points) positions.insert(positions.end(), {float(c.x), float(c.y), 0, 1});
  auto p = triple("geometry_points.cg", "squareG");
  setVertices(*p, positions, {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1});
  p->setUniform("tint", {1, 1, 1, 1});
  p->setUniform("halfSize", {0.25f, 0.125f});
  Image img = p->draw(Primitive::Points, 3, 32, 32);
  uint32_t lit = 0;
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 32; ++x) {
      Rgba8 want = {0, 0, 0, 0};
      for (size_t i = 0; i < 3; ++i)
        if (std::abs(centreX(x, 32) - points[i].x) < 0.25 && std::abs(centreY(y, 32) - points[i].y) < 0.125)
          want = colours[i];
      lit += want[3] != 0;
      ASSERT_EQ(img.pixel8(x, y), want) << "pixel " << x << "," << y;
    }
  EXPECT_EQ(lit, 3u * 8 * 4);
}

// Six vertices a primitive: vertices 0, 2 and 4 make the triangle
// (-1, -1), (0.5, -1), (-1, 0.5) in the lower left; 1, 3 and 5 lie at
// (0.9, 0.9), outside it. Vertex 1 is green, the others red: a plain
// triangle list would draw other, red, triangles.
TEST(RenderGeometry, TrianglesWithAdjacencyReachTheProgramWhole) {
  const Triangle t = {{{-1, -1}, {0.5, -1}, {-1, 0.5}}};
  const std::vector<float> positions = {-1, -1, 0, 1, 0.9f, 0.9f, 0, 1, 0.5f, -1, 0, 1,
                                        0.9f, 0.9f, 0, 1, -1, 0.5f, 0, 1, 0.9f, 0.9f, 0, 1};
  std::vector<float> colors = repeat({1, 0, 0, 1}, 6);
  colors[4] = 0, colors[5] = 1;  // vertex 1: (0, 1, 0, 1)
  auto p = triple("geometry_adjacency.cg", "adjacentG");
  EXPECT_EQ(p->geometryReflection()->inputPrimitive, InputPrimitive::TriangleAdj);
  setVertices(*p, positions, colors);
  p->setUniform("tint", {1, 1, 1, 1});
  Image img = p->draw(Primitive::TrianglesAdjacency, 6, 32, 32);
  uint32_t lit = 0;
  for (uint32_t y = 0; y < 32; ++y)
    for (uint32_t x = 0; x < 32; ++x) {
      bool near = false;
      const bool in = inside(t, {centreX(x, 32), centreY(y, 32)}, &near);
      if (near) continue;
      lit += in;
      const Rgba8 want = in ? Rgba8{0, 255, 0, 255} : Rgba8{0, 0, 0, 0};
      ASSERT_EQ(img.pixel8(x, y), want) << "pixel " << x << "," << y;
    }
  EXPECT_GT(lit, 200u);
}

TEST(RenderGeometry, GeometryInputWithoutVertexOutputNamesTheSemantic) {
  const std::string m = errorOf([] { triple("geometry.cg", "unlinkedG"); });
  EXPECT_NE(m.find("geometry input t (TEXCOORD3"), std::string::npos) << m;
  EXPECT_NE(m.find("no vertex output with semantic TEXCOORD3"), std::string::npos) << m;
}

TEST(RenderGeometry, FragmentInputWithoutGeometryOutputNamesTheSemantic) {
  const std::string m = errorOf([] { triple("geometry.cg", "positionsG"); });
  EXPECT_NE(m.find("fragment input"), std::string::npos) << m;
  EXPECT_NE(m.find("no geometry output with semantic COLOR0"), std::string::npos) << m;
}

TEST(RenderGeometry, DrawOfAnotherPrimitiveThanTheProgramReadsIsAnError) {
  auto p = triple("geometry.cg", "passG");
  setVertices(*p, kPositions, kColors);
  p->setUniform("tint", {1, 1, 1, 1});
  for (Primitive wrong : {Primitive::Points, Primitive::Lines, Primitive::TrianglesAdjacency}) {
    const std::string m = errorOf([&] { p->draw(wrong, 6, 8, 8); });
    EXPECT_NE(m.find("reads TRIANGLE primitives, so it is drawn with Primitive::Triangles"), std::string::npos) << m;
  }
  auto points = triple("geometry_points.cg", "squareG");
  setVertices(*points, kPositions, kColors);
  const std::string m = errorOf([&] { points->draw(Primitive::Triangles, 6, 8, 8); });
  EXPECT_NE(m.find("reads POINT primitives, so it is drawn with Primitive::Points, not Primitive::Triangles"),
            std::string::npos)
      << m;
}

TEST(RenderGeometry, AdjacencyWithoutAGeometryProgramIsAnError) {
  auto p = flatPair("flatF");
  setVertices(*p, kPositions, kColors);
  const std::string m = errorOf([&] { p->draw(Primitive::TrianglesAdjacency, 6, 8, 8); });
  EXPECT_NE(m.find("feeds a geometry program"), std::string::npos) << m;
}

TEST(RenderGeometry, AGeometryProgramInTheFragmentPlaceIsAnError) {
  CompileOptions vo, go;
  vo.entry = "flatV";
  go.entry = "passG";
  go.stage = Stage::Geometry;
  CompileResult v = compileFile(programPath("flat.cg"), vo);
  CompileResult g = compileFile(programPath("geometry.cg"), go);
  ASSERT_TRUE(v.ok() && g.ok());
  const std::string m = errorOf([&] { RenderProgram::fromCompiled(renderDevice(), v, g); });
  EXPECT_NE(m.find("must be a fragment program"), std::string::npos) << m;
}

}  // namespace
}  // namespace cgvk::test
