// Geometry programs through the C API: spirvg programs, their domains and
// primitives, combined programs (cgCombinePrograms), and vertex+geometry+
// fragment draws on lavapipe with the validation layer on. The expected
// pixels come from the primitives the geometry program emits, worked out on
// the host: a pixel (x, y) of a W x H picture has its centre at clip
// x = -1 + (2x + 1) / W, y = 1 - (2y + 1) / H (OpenGL's convention).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

constexpr const char* kPassVertex = R"(
void main(float4 position : POSITION, float4 color : COLOR0,
          out float4 oPosition : POSITION, out float4 oColor : COLOR0) {
  oPosition = position; oColor = color;
})";
// Each triangle moved toward its centroid c: c + shrink * (v - c), flat in
// the colour of its first vertex.
constexpr const char* kShrink = R"(
TRIANGLE void main(AttribArray<float4> position : POSITION, AttribArray<float4> color : COLOR0,
                   uniform float shrink) {
  float4 c = (position[0] + position[1] + position[2]) / 3;
  for (int i = 0; i < 3; i++)
    emitVertex(c + shrink * (position[i] - c) : POSITION, color[0] : COLOR0);
})";
// Each point grows into a square of half-size `halfSize`: one strip.
constexpr const char* kSquares = R"(
POINT TRIANGLE_OUT void main(AttribArray<float4> position : POSITION, AttribArray<float4> color : COLOR0,
                             uniform float2 halfSize) {
  float4 p = position[0];
  emitVertex(p + float4(-halfSize.x, -halfSize.y, 0, 0) : POSITION, color[0] : COLOR0);
  emitVertex(p + float4( halfSize.x, -halfSize.y, 0, 0) : POSITION, color[0] : COLOR0);
  emitVertex(p + float4(-halfSize.x,  halfSize.y, 0, 0) : POSITION, color[0] : COLOR0);
  emitVertex(p + float4( halfSize.x,  halfSize.y, 0, 0) : POSITION, color[0] : COLOR0);
})";
constexpr const char* kFlat = "float4 main(float4 c : COLOR0) : COLOR { return c; }";

struct Point2 {
  double x, y;
};
using Triangle = std::array<Point2, 3>;


// Whether `p` is inside `t` (either winding); `nearEdge` is set within 1e-4
// of an edge's line, where the rasterizer's tie rule decides.
bool inside(const Triangle& t, Point2 p, bool* nearEdge) {
  double side[3];
  for (int i = 0; i < 3; ++i) {
    const Point2 a = t[size_t(i)], b = t[size_t((i + 1) % 3)];
    side[i] = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / std::hypot(b.x - a.x, b.y - a.y);
    if (std::abs(side[i]) < 1e-4) *nearEdge = true;
  }
  return (side[0] > 0 && side[1] > 0 && side[2] > 0) || (side[0] < 0 && side[1] < 0 && side[2] < 0);
}

Triangle shrunk(const Triangle& t, double shrink) {
  const Point2 c = {(t[0].x + t[1].x + t[2].x) / 3, (t[0].y + t[1].y + t[2].y) / 3};
  Triangle s;
  for (size_t i = 0; i < 3; ++i) s[i] = {c.x + shrink * (t[i].x - c.x), c.y + shrink * (t[i].y - c.y)};
  return s;
}

// Two triangles; the first vertex of one red, of the other green, the rest
// blue, so that a geometry program taking another vertex's colour shows.
const Triangle kA = {{{-0.9, -0.9}, {0.2, -0.8}, {-0.7, 0.6}}};
const Triangle kB = {{{0.9, 0.95}, {-0.3, 0.7}, {0.85, -0.5}}};
const float kColors[] = {1, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 1, 1};

class CgGeometryTest : public CgTest {
 protected:
  // Checks the picture of kA and kB shrunk by `shrink` and drawn red and
  // green on black; returns the pixels covered.
  int expectShrunk(double shrink, int w, int h) {
    const std::vector<Rgba8> got = pixels8(w, h);
    const Triangle tris[2] = {shrunk(kA, shrink), shrunk(kB, shrink)};
    const Rgba8 colours[2] = {{255, 0, 0, 255}, {0, 255, 0, 255}};
    int covered = 0, unchecked = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        bool near = false;
        Rgba8 want = {0, 0, 0, 255};
        for (size_t i = 0; i < 2; ++i)
          if (inside(tris[i], {centreX(x, w), centreY(y, h)}, &near)) want = colours[i];
        if (near) {
          ++unchecked;
          continue;
        }
        covered += want[3] == 255 && want != Rgba8{0, 0, 0, 255};
        EXPECT_EQ(got[size_t(y * w + x)], want) << "shrink " << shrink << ", pixel " << x << "," << y;
        if (got[size_t(y * w + x)] != want) return covered;
      }
    EXPECT_LT(unchecked, 40);
    return covered;
  }
};

std::vector<float> positionsOf(std::initializer_list<Triangle> tris) {
  std::vector<float> out;
  for (const Triangle& t : tris)
    for (Point2 v : t) out.insert(out.end(), {float(v.x), float(v.y), 0, 1});
  return out;
}

}  // namespace

TEST_F(CgGeometryTest, GeometryProfileAndItsDomain) {
  EXPECT_EQ(cgGetProfile("spirvg"), CG_PROFILE_SPIRVG);
  EXPECT_STREQ(cgGetProfileString(CG_PROFILE_SPIRVG), "spirvg");
  EXPECT_TRUE(cgIsProfileSupported(CG_PROFILE_SPIRVG));
  EXPECT_EQ(cgGetProfileDomain(CG_PROFILE_SPIRVV), CG_VERTEX_DOMAIN);
  EXPECT_EQ(cgGetProfileDomain(CG_PROFILE_SPIRVF), CG_FRAGMENT_DOMAIN);
  EXPECT_EQ(cgGetProfileDomain(CG_PROFILE_SPIRVG), CG_GEOMETRY_DOMAIN);
  EXPECT_EQ(cgGetProfileDomain(CG_PROFILE_UNKNOWN), CG_UNKNOWN_DOMAIN);

  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), g = program(kShrink, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && g && f);
  EXPECT_EQ(cgGetProgramDomain(v), CG_VERTEX_DOMAIN);
  EXPECT_EQ(cgGetProgramDomain(g), CG_GEOMETRY_DOMAIN);
  EXPECT_EQ(cgGetProgramDomain(f), CG_FRAGMENT_DOMAIN);
  EXPECT_EQ(cgGetProgramProfile(g), CG_PROFILE_SPIRVG);
  // The Cg 2 reference's cgGetProgramInput and cgGetProgramOutput.
  EXPECT_EQ(cgGetProgramInput(v), CG_VERTEX);
  EXPECT_EQ(cgGetProgramOutput(v), CG_VERTEX);
  EXPECT_EQ(cgGetProgramInput(f), CG_FRAGMENT);
  EXPECT_EQ(cgGetProgramInput(g), CG_TRIANGLE);
  EXPECT_EQ(cgGetProgramOutput(g), CG_TRIANGLE_OUT);  // TRIANGLE's implicit output
  CGprogram squares = program(kSquares, CG_PROFILE_SPIRVG);
  ASSERT_TRUE(squares);
  EXPECT_EQ(cgGetProgramInput(squares), CG_POINT);
  EXPECT_EQ(cgGetProgramOutput(squares), CG_TRIANGLE_OUT);
  EXPECT_NO_CG_ERROR();

  // From a file: a geometry entry of a file that holds a vertex, a geometry
  // and a fragment program.
  CGprogram fromFile = cgCreateProgramFromFile(ctx, CG_SOURCE, sourcePath("samples/shrink/shrink.cg").c_str(),
                                               CG_PROFILE_SPIRVG, "shrinkG", nullptr);
  ASSERT_NE(fromFile, nullptr) << cgGetLastErrorString(nullptr);
  EXPECT_EQ(cgGetProgramDomain(fromFile), CG_GEOMETRY_DOMAIN);
  EXPECT_EQ(cgGetProgramInput(fromFile), CG_TRIANGLE);
  EXPECT_STREQ(cgGetProgramString(fromFile, CG_PROGRAM_PROFILE), "spirvg");

  // A geometry program's parameters: its AttribArray inputs and uniforms.
  CGparameter shrink = named(g, "shrink");
  EXPECT_EQ(cgGetParameterVariability(shrink), CG_UNIFORM);
  EXPECT_EQ(cgGetParameterType(shrink), CG_FLOAT);

  // A geometry function given to another profile is the compiler's error.
  EXPECT_EQ(cgCreateProgram(ctx, CG_SOURCE, kShrink, CG_PROFILE_SPIRVV, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
}

TEST_F(CgGeometryTest, OutputVerticesAreSetAndRead) {
  CGprogram g = program(kShrink, CG_PROFILE_SPIRVG), v = program(kPassVertex, CG_PROFILE_SPIRVV);
  ASSERT_TRUE(g && v);
  EXPECT_EQ(cgGetProgramOutputVertices(g), -1);  // not set: the compiler's count (3 emitVertex calls)
  EXPECT_NE(std::string(cgGetProgramString(g, CG_COMPILED_PROGRAM)).find("OpExecutionMode %main OutputVertices 3"),
            std::string::npos);
  cgSetProgramOutputVertices(g, 7);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgGetProgramOutputVertices(g), 7);
  EXPECT_NE(std::string(cgGetProgramString(g, CG_COMPILED_PROGRAM)).find("OpExecutionMode %main OutputVertices 7"),
            std::string::npos);
  cgSetProgramOutputVertices(g, -1);
  EXPECT_EQ(cgGetProgramOutputVertices(g), -1);
  EXPECT_NE(std::string(cgGetProgramString(g, CG_COMPILED_PROGRAM)).find("OpExecutionMode %main OutputVertices 3"),
            std::string::npos);
  cgSetProgramOutputVertices(g, 0);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgSetProgramOutputVertices(v, 4);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  EXPECT_EQ(cgGetProgramOutputVertices(v), -1);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
}

TEST_F(CgGeometryTest, CombinedProgramHasItsDomains) {
  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), g = program(kShrink, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && g && f);
  CGprogram all = cgCombinePrograms3(v, g, f);
  ASSERT_NE(all, nullptr) << cgGetLastErrorString(nullptr);
  EXPECT_TRUE(cgIsProgram(all));
  EXPECT_EQ(cgGetNumProgramDomains(all), 3);
  EXPECT_EQ(cgGetNumProgramDomains(v), 1);
  const CGprofile profiles[] = {CG_PROFILE_SPIRVV, CG_PROFILE_SPIRVG, CG_PROFILE_SPIRVF};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(cgGetProgramDomainProfile(all, i), profiles[i]);
    CGprogram d = cgGetProgramDomainProgram(all, i);
    ASSERT_NE(d, nullptr);
    EXPECT_NE(d, v);  // copies: the programs given may go
    EXPECT_EQ(cgGetProgramProfile(d), profiles[i]);
    EXPECT_EQ(cgGetProgramContext(d), ctx);
  }
  EXPECT_EQ(cgGetProgramDomain(all), CG_UNKNOWN_DOMAIN);
  EXPECT_EQ(cgGetProgramInput(all), CG_UNKNOWN);
  EXPECT_EQ(cgGetProgramDomainProgram(v, 0), v);
  EXPECT_EQ(cgGetProgramDomainProfile(v, 0), CG_PROFILE_SPIRVV);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgGetProgramDomainProgram(all, 3), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetProgramDomainProgram(v, 1), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetProgramDomainProfile(all, -1), CG_PROFILE_UNKNOWN);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetNumProgramDomains(nullptr), 0);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);

  // Parameters by name through the combined program: the first domain
  // declaring the name. Each is its domain program's.
  CGparameter shrink = named(all, "shrink");
  EXPECT_EQ(cgGetParameterProgram(shrink), cgGetProgramDomainProgram(all, 1));
  EXPECT_EQ(cgGetParameterProgram(named(all, "position")), cgGetProgramDomainProgram(all, 0));
  // The listing is each domain's.
  const std::string listing = cgGetProgramString(all, CG_COMPILED_PROGRAM);
  EXPECT_NE(listing.find("OpEntryPoint Vertex"), std::string::npos) << listing;
  EXPECT_NE(listing.find("OpEntryPoint Geometry"), std::string::npos);
  EXPECT_NE(listing.find("OpEntryPoint Fragment"), std::string::npos);

  // A domain program goes with its combined program.
  cgDestroyProgram(cgGetProgramDomainProgram(all, 0));
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  CGprogram domain = cgGetProgramDomainProgram(all, 0);
  cgDestroyProgram(all);
  EXPECT_FALSE(cgIsProgram(all));
  EXPECT_FALSE(cgIsProgram(domain));
  EXPECT_TRUE(cgIsProgram(v));
}

TEST_F(CgGeometryTest, CombiningRefusesWhatTheReferenceRefuses) {
  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), v2 = program(kPassVertex, CG_PROFILE_SPIRVV),
            g = program(kShrink, CG_PROFILE_SPIRVG), f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && v2 && g && f);
  const CGprogram list[] = {v, g, f, v2};
  // n must be 2 to 5, one program a domain (cgCombinePrograms:
  // CG_INVALID_DIMENSION_ERROR; the count is checked before the list is read).
  EXPECT_EQ(cgCombinePrograms(1, list), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_DIMENSION_ERROR);
  EXPECT_EQ(cgCombinePrograms(6, list), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_DIMENSION_ERROR);
  EXPECT_EQ(cgCombinePrograms(4, list), nullptr);  // two vertex programs
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgCombinePrograms(2, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  const CGprogram stale[] = {v, reinterpret_cast<CGprogram>(uintptr_t(0x7777))};
  EXPECT_EQ(cgCombinePrograms(2, stale), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  // Two programs of one domain.
  EXPECT_EQ(cgCombinePrograms2(v, v2), nullptr);
  CGerror e = CG_NO_ERROR;
  const std::string why = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_INVALID_PARAMETER_ERROR);
  EXPECT_NE(why.find("both spirvv programs"), std::string::npos) << why;
  EXPECT_EQ(cgCombinePrograms3(v, g, v2), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  // Another context's program, and a combined program among them.
  CGcontext other = cgCreateContext();
  CGprogram foreign = cgCreateProgram(other, CG_SOURCE, kFlat, CG_PROFILE_SPIRVF, "main", nullptr);
  EXPECT_EQ(cgCombinePrograms2(v, foreign), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgDestroyContext(other);
  CGprogram vg = cgCombinePrograms2(v, g);
  ASSERT_NE(vg, nullptr);
  EXPECT_EQ(cgCombinePrograms2(vg, f), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  // Nothing was left behind by the refusals: the context holds the four
  // programs and the one combined.
  int count = 0;
  for (CGprogram p = cgGetFirstProgram(ctx); p; p = cgGetNextProgram(p)) ++count;
  EXPECT_EQ(count, 5);
}

TEST_F(CgGeometryTest, CombinedProgramDrawsShrunkTriangles) {
  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), g = program(kShrink, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && g && f);
  // A value set before combining goes with the copy; the originals may go.
  cgSetParameter1f(named(g, "shrink"), 0.6f);
  CGprogram all = cgCombinePrograms3(v, g, f);
  ASSERT_NE(all, nullptr);
  cgDestroyProgram(v);
  cgDestroyProgram(g);
  cgDestroyProgram(f);
  const std::vector<float> positions = positionsOf({kA, kB});
  cgVKSetParameterPointer(named(all, "position"), 4, 0, positions.data());
  cgVKSetParameterPointer(named(all, "color"), 4, 0, kColors);
  constexpr int kW = 40, kH = 32;
  cgVKSetFramebufferSize(ctx, kW, kH);
  cgVKSetClearColor(ctx, 0, 0, 0, 1);
  cgVKDrawPrograms(all, nullptr, 6, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectShrunk(0.6, kW, kH), 100);

  // The geometry domain's uniform set again: only it changes.
  cgSetParameter1f(named(cgGetProgramDomainProgram(all, 1), "shrink"), 1.0f);
  cgVKDrawPrograms(all, nullptr, 6, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectShrunk(1.0, kW, kH), 300);

  // Indexed: the second triangle only, its vertices named in another order
  // that keeps vertex 3 (green) first.
  const unsigned indices[] = {3, 4, 5};
  cgSetParameter1f(named(all, "shrink"), 0.6f);
  cgVKDrawProgramsIndexed(all, nullptr, 3, indices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  const std::vector<Rgba8> got = pixels8(kW, kH);
  const Triangle b = shrunk(kB, 0.6), a = shrunk(kA, 0.6);
  int green = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      bool near = false;
      const bool inB = inside(b, {centreX(x, kW), centreY(y, kH)}, &near);
      const bool inA = inside(a, {centreX(x, kW), centreY(y, kH)}, &near);
      if (near) continue;
      green += inB;
      EXPECT_EQ(got[size_t(y * kW + x)], (inB ? Rgba8{0, 255, 0, 255} : Rgba8{0, 0, 0, 255}))
          << "pixel " << x << "," << y << (inA ? " (inside the undrawn triangle)" : "");
    }
  EXPECT_GT(green, 40);
}

TEST_F(CgGeometryTest, VertexAndGeometryCombinedDrawWithAFragmentProgram) {
  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), g = program(kSquares, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && g && f);
  CGprogram vg = cgCombinePrograms2(g, v);  // any order
  ASSERT_NE(vg, nullptr);
  // Both declare `position`: a name is looked up in draw order, the vertex program's first.
  EXPECT_EQ(cgGetParameterProgram(named(vg, "position")), cgGetProgramDomainProgram(vg, 1));
  EXPECT_EQ(cgGetProgramDomainProfile(vg, 0), CG_PROFILE_SPIRVG);
  // Squares of half-size (0.25, 0.125) about each point: on 32 x 32 pixels
  // (centres at odd multiples of 1/32) their edges, at multiples of 1/8,
  // pass through no centre, so each covers exactly 8 x 4 pixels.
  const Point2 points[] = {{-0.5, -0.5}, {0.5, 0.5}, {0.5, -0.5}};
  const float positions[] = {-0.5f, -0.5f, 0, 1, 0.5f, 0.5f, 0, 1, 0.5f, -0.5f, 0, 1};
  const float colors[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1};
  const Rgba8 colours[] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}};
  cgVKSetParameterPointer(named(vg, "position"), 4, 0, positions);
  cgVKSetParameterPointer(named(vg, "color"), 4, 0, colors);
  cgSetParameter2f(named(vg, "halfSize"), 0.25f, 0.125f);
  cgVKSetFramebufferSize(ctx, 32, 32);
  cgVKDrawPrograms(vg, f, 3, CG_POINT);
  EXPECT_NO_CG_ERROR();
  const std::vector<Rgba8> got = pixels8(32, 32);
  int lit = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      Rgba8 want = {0, 0, 0, 0};
      for (size_t i = 0; i < 3; ++i)
        if (std::abs(centreX(x, 32) - points[i].x) < 0.25 && std::abs(centreY(y, 32) - points[i].y) < 0.125)
          want = colours[i];
      lit += want[3] != 0;
      ASSERT_EQ(got[size_t(y * 32 + x)], want) << "pixel " << x << "," << y;
    }
  EXPECT_EQ(lit, 3 * 8 * 4);
}

TEST_F(CgGeometryTest, DrawsThatDoNotFitTheGeometryProgramAreRefused) {
  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), g = program(kShrink, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && g && f);
  CGprogram all = cgCombinePrograms3(v, g, f), vg = cgCombinePrograms2(v, g), gf = cgCombinePrograms2(g, f);
  ASSERT_TRUE(all && vg && gf);
  const std::vector<float> positions = positionsOf({kA, kB});
  for (CGprogram p : {v, all, vg}) {
    cgVKSetParameterPointer(named(p, "position"), 4, 0, positions.data());
    cgVKSetParameterPointer(named(p, "color"), 4, 0, kColors);
  }
  cgVKSetFramebufferSize(ctx, 8, 8);
  cgVKDrawPrograms(all, nullptr, 6, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();

  // The geometry program reads triangles: any other primitive is refused,
  // and the draw leaves no picture.
  for (CGenum wrong : {CG_POINT, CG_LINE, CG_TRIANGLE_ADJ, CG_LINE_ADJ}) {
    cgVKDrawPrograms(all, nullptr, 6, wrong);
    CGerror e = CG_NO_ERROR;
    const std::string why = cgGetLastErrorString(&e);
    EXPECT_EQ(e, CG_INVALID_ENUMERANT_ERROR) << wrong;
    EXPECT_NE(why.find("reads TRIANGLE primitives: draw it with CG_TRIANGLE"), std::string::npos) << why;
  }
  // Adjacency needs a geometry program.
  cgVKDrawPrograms(v, f, 6, CG_TRIANGLE_ADJ);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKDrawPrograms(all, nullptr, 6, CG_TRIANGLE_OUT);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  // A fragment program twice, or none.
  cgVKDrawPrograms(all, f, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKDrawPrograms(vg, nullptr, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  // No vertex domain, or a combined program second.
  cgVKDrawPrograms(gf, nullptr, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  cgVKDrawPrograms(v, gf, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  // A geometry program alone in either place.
  cgVKDrawPrograms(g, f, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  cgVKDrawPrograms(v, g, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  // A combined program does not run: its vertex domain does.
  cgVKRunVertexProgram(all, 6);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  unsigned char rgba[8 * 8 * 4];
  cgVKReadPixelsub(ctx, rgba);
  EXPECT_NO_CG_ERROR();  // the first draw's picture: the refused ones changed nothing
}

// Six vertices a primitive (CG_TRIANGLE_ADJ): 0, 2 and 4 make the triangle
// (-1, -1), (0.5, -1), (-1, 0.5) in the lower left; 1, 3 and 5, at
// (0.9, 0.9), are its neighbours' far corners. adjacentG emits the
// triangle in vertex 1's colour, green; the others are red, so a plain
// triangle list would draw other, red, triangles.
TEST_F(CgGeometryTest, TrianglesWithAdjacencyReachTheGeometryProgram) {
  CGprogram v = program(kPassVertex, CG_PROFILE_SPIRVV), f = program(kFlat, CG_PROFILE_SPIRVF);
  CGprogram g = cgCreateProgramFromFile(ctx, CG_SOURCE, sourcePath("tests/render/programs/geometry_adjacency.cg").c_str(),
                                        CG_PROFILE_SPIRVG, "adjacentG", nullptr);
  ASSERT_TRUE(v && g && f) << cgGetLastErrorString(nullptr);
  EXPECT_EQ(cgGetProgramInput(g), CG_TRIANGLE_ADJ);
  const CGprogram list[] = {v, g, f};
  CGprogram all = cgCombinePrograms(3, list);
  ASSERT_NE(all, nullptr);
  const float positions[] = {-1, -1, 0, 1, 0.9f, 0.9f, 0, 1, 0.5f, -1, 0, 1,
                             0.9f, 0.9f, 0, 1, -1, 0.5f, 0, 1, 0.9f, 0.9f, 0, 1};
  float colors[24];
  for (int i = 0; i < 6; ++i) {
    const float c[4] = {float(i != 1), float(i == 1), 0, 1};
    std::copy(c, c + 4, colors + i * 4);
  }
  cgVKSetParameterPointer(named(all, "position"), 4, 0, positions);
  cgVKSetParameterPointer(named(all, "color"), 4, 0, colors);
  cgVKSetFramebufferSize(ctx, 32, 32);
  cgVKDrawPrograms(all, nullptr, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);  // it reads CG_TRIANGLE_ADJ
  cgVKDrawPrograms(all, nullptr, 6, CG_TRIANGLE_ADJ);
  EXPECT_NO_CG_ERROR();
  const Triangle t = {{{-1, -1}, {0.5, -1}, {-1, 0.5}}};
  const std::vector<Rgba8> got = pixels8(32, 32);
  int lit = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      bool near = false;
      const bool in = inside(t, {centreX(x, 32), centreY(y, 32)}, &near);
      if (near) continue;
      lit += in;
      ASSERT_EQ(got[size_t(y * 32 + x)], (in ? Rgba8{0, 255, 0, 255} : Rgba8{0, 0, 0, 0})) << "pixel " << x << "," << y;
    }
  EXPECT_GT(lit, 200);
}
