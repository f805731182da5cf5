// Tessellation programs through the C API: spirvtc and spirvte programs,
// their domains and patches, combined programs of 4 and 5 domains
// (cgCombinePrograms4/5), and vertex+tessellation(+geometry)+fragment draws
// on lavapipe with the validation layer on, with every refusal.
//
// The expected pixels are worked out on the host from the tessellator's
// grid: with SPACE_EQUAL and every level L, a quad patch becomes the
// (L+1) x (L+1) grid u = i/L, v = j/L (Vulkan 1.3, "Quad Tessellation").
// The patches here are axis-aligned rectangles, so u and v are affine in
// the picture, and a colour that is a function of u alone (or v alone) is
// that function interpolated linearly between the grid lines around a
// pixel, whichever way each cell is split into triangles. A pixel (x, y) of
// a W x H picture has its centre at clip x = -1 + (2x + 1) / W,
// y = 1 - (2y + 1) / H (OpenGL's convention). Values are compared within
// kTolerance of 8-bit steps; pixels within kEdge of a patch's border (clip
// units) are left out, where the rasterizer's tie rule decides.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

constexpr const char* kPositionVertex = R"(
void main(float4 position : POSITION, out float4 oPosition : POSITION) { oPosition = position; })";
// A quad patch passed through, every level `level`; each patch's blue (one
// value a patch, PATCH0) is 0.25 for a patch left of x = 0, else 0.75.
constexpr const char* kQuadControl = R"(
PATCH_4
void main(in int id : CONTROLPOINT_ID, in AttribArray<float4> position : POSITION,
          out float4 oPosition : POSITION, out float oEdge[4] : EDGETESS, out float oInner[2] : INNERTESS,
          out float oBlue : PATCH0, uniform float level) {
  oPosition = position[id];
  for (int i = 0; i < 4; i++) oEdge[i] = level;
  oInner[0] = level;
  oInner[1] = level;
  oBlue = position[0].x < 0 ? 0.25 : 0.75;
})";
// The point at uv of the patch (corners 0, 1, 2, 3 at uv (0,0), (1,0),
// (1,1), (0,1)); red and green a wave of u and of v.
constexpr const char* kQuadEvaluation = R"(
float wave(float t) { return 0.5 + 0.5 * cos(4 * 3.14159265 * t); }
QUADS PATCH_4 SPACE_EQUAL ORDER_CCW
void main(in float2 uv : UV, in AttribArray<float4> position : POSITION, in float blue : PATCH0,
          out float4 oPosition : POSITION, out float4 oColor : COLOR0) {
  oPosition = lerp(lerp(position[0], position[1], uv.x), lerp(position[3], position[2], uv.x), uv.y);
  oColor = float4(wave(uv.x), wave(uv.y), blue, 1);
})";
// Triangles and isolines, for the domains and a patch size that does not link.
constexpr const char* kTriangleControl = R"(
PATCH_3
void main(in int id : CONTROLPOINT_ID, in AttribArray<float4> position : POSITION,
          out float4 oPosition : POSITION, out float oEdge[3] : EDGETESS, out float oInner[1] : INNERTESS) {
  oPosition = position[id];
  for (int i = 0; i < 3; i++) oEdge[i] = 2;
  oInner[0] = 2;
})";
constexpr const char* kIsolineEvaluation = R"(
ISOLINES PATCH_4
void main(in float2 uv : UV, in AttribArray<float4> position : POSITION, out float4 oPosition : POSITION) {
  oPosition = lerp(position[0], position[1], uv.x);
})";
// Each tessellated triangle as it came.
constexpr const char* kPassGeometry = R"(
TRIANGLE void main(AttribArray<float4> position : POSITION, AttribArray<float4> color : COLOR0) {
  for (int i = 0; i < 3; i++) emitVertex(position[i] : POSITION, color[i] : COLOR0);
})";
constexpr const char* kFlat = "float4 main(float4 c : COLOR0) : COLOR { return c; }";

constexpr int kTolerance = 2;
constexpr double kEdge = 0.02;

double wave(double t) { return 0.5 + 0.5 * std::cos(4 * M_PI * t); }
int channel(double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

// wave sampled at the grid lines i/L and interpolated linearly between them.
double waveOnGrid(double t, int level) {
  const double s = t * level;
  const int i = std::min(int(std::floor(s)), level - 1);
  const double a = wave(double(i) / level), b = wave(double(i + 1) / level);
  return a + (b - a) * (s - i);
}

struct Rect {
  double x0, y0, x1, y1;
};
// Two patches: left (blue 0.25) and right (0.75), control points in
// kQuadEvaluation's corner order.
const Rect kLeft{-0.9, -0.8, -0.1, 0.7}, kRight{0.1, -0.6, 0.85, 0.9};

std::vector<float> patchPositions() {
  std::vector<float> out;
  for (const Rect& r : {kLeft, kRight})
    for (auto [x, y] : {std::pair{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}})
      out.insert(out.end(), {float(x), float(y), 0, 1});
  return out;
}

class CgTessellationTest : public CgTest {
 protected:
  // The vertex program with the two patches' control points bound.
  CGprogram boundVertex() {
    CGprogram v = program(kPositionVertex, CG_PROFILE_SPIRVV);
    if (v) cgVKSetParameterPointer(named(v, "position"), 4, 0, positions.data());
    return v;
  }
  // Checks the picture of the two patches at `level` on black, as the host
  // computes it; returns the pixels checked inside a patch.
  int expectGrid(int level, int w, int h) {
    const std::vector<Rgba8> got = pixels8(w, h);
    int inside = 0, background = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const double cx = centreX(x, w), cy = centreY(y, h);
        bool near = false;
        Rgba8 want{0, 0, 0, 255};
        for (const Rect* r : {&kLeft, &kRight}) {
          near = near || (cx > r->x0 - kEdge && cx < r->x1 + kEdge && cy > r->y0 - kEdge && cy < r->y1 + kEdge &&
                          !(cx > r->x0 + kEdge && cx < r->x1 - kEdge && cy > r->y0 + kEdge && cy < r->y1 - kEdge));
          if (!(cx > r->x0 && cx < r->x1 && cy > r->y0 && cy < r->y1)) continue;
          const double u = (cx - r->x0) / (r->x1 - r->x0), v = (cy - r->y0) / (r->y1 - r->y0);
          want = {(unsigned char)channel(waveOnGrid(u, level)), (unsigned char)channel(waveOnGrid(v, level)),
                  (unsigned char)channel(r == &kLeft ? 0.25 : 0.75), 255};
        }
        if (near) continue;
        const Rgba8 have = got[size_t(y * w + x)];
        for (size_t c = 0; c < 4; ++c)
          if (std::abs(int(have[c]) - int(want[c])) > kTolerance) {
            ADD_FAILURE() << "level " << level << ", pixel " << x << "," << y << " channel " << c << ": "
                          << int(have[c]) << ", want " << int(want[c]);
            return inside;
          }
        (want == Rgba8{0, 0, 0, 255} ? background : inside) += 1;
      }
    EXPECT_GT(background, 300) << level;
    return inside;
  }
  std::vector<float> positions = patchPositions();
};

}  // namespace

TEST_F(CgTessellationTest, TessellationProfilesAndTheirDomains) {
  EXPECT_EQ(cgGetProfile("spirvtc"), CG_PROFILE_SPIRVTC);
  EXPECT_EQ(cgGetProfile("spirvte"), CG_PROFILE_SPIRVTE);
  EXPECT_STREQ(cgGetProfileString(CG_PROFILE_SPIRVTC), "spirvtc");
  EXPECT_STREQ(cgGetProfileString(CG_PROFILE_SPIRVTE), "spirvte");
  EXPECT_TRUE(cgIsProfileSupported(CG_PROFILE_SPIRVTC));
  EXPECT_TRUE(cgIsProfileSupported(CG_PROFILE_SPIRVTE));
  EXPECT_EQ(cgGetProfileDomain(CG_PROFILE_SPIRVTC), CG_TESSELLATION_CONTROL_DOMAIN);
  EXPECT_EQ(cgGetProfileDomain(CG_PROFILE_SPIRVTE), CG_TESSELLATION_EVALUATION_DOMAIN);

  CGprogram tc = program(kQuadControl, CG_PROFILE_SPIRVTC), te = program(kQuadEvaluation, CG_PROFILE_SPIRVTE),
            lines = program(kIsolineEvaluation, CG_PROFILE_SPIRVTE);
  ASSERT_TRUE(tc && te && lines);
  EXPECT_EQ(cgGetProgramDomain(tc), CG_TESSELLATION_CONTROL_DOMAIN);
  EXPECT_EQ(cgGetProgramDomain(te), CG_TESSELLATION_EVALUATION_DOMAIN);
  EXPECT_EQ(cgGetProgramProfile(tc), CG_PROFILE_SPIRVTC);
  EXPECT_STREQ(cgGetProgramString(te, CG_PROGRAM_PROFILE), "spirvte");
  // NVIDIA: both read CG_PATCH, the control program writes it.
  EXPECT_EQ(cgGetProgramInput(tc), CG_PATCH);
  EXPECT_EQ(cgGetProgramOutput(tc), CG_PATCH);
  EXPECT_EQ(cgGetProgramInput(te), CG_PATCH);
  // cgvk: an evaluation program's output is its tessellator's primitive.
  EXPECT_EQ(cgGetProgramOutput(te), CG_TRIANGLE_OUT);
  EXPECT_EQ(cgGetProgramOutput(lines), CG_LINE_OUT);
  EXPECT_NE(cgGetNamedParameter(tc, "level"), nullptr);
  EXPECT_NO_CG_ERROR();

  // From a file: the renderer's test programs, one entry a stage.
  const std::string file = sourcePath("tests/render/programs/tessellation.cg");
  CGprogram fromFile = cgCreateProgramFromFile(ctx, CG_SOURCE, file.c_str(), CG_PROFILE_SPIRVTE, "quadTE", nullptr);
  ASSERT_NE(fromFile, nullptr) << cgGetLastListing(ctx);
  EXPECT_EQ(cgGetProgramDomain(fromFile), CG_TESSELLATION_EVALUATION_DOMAIN);
  // A control program's words before an evaluation profile: no evaluation entry.
  EXPECT_EQ(cgCreateProgram(ctx, CG_SOURCE, kQuadControl, CG_PROFILE_SPIRVTE, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  // The output vertex count is a geometry program's.
  cgSetProgramOutputVertices(tc, 4);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
}

TEST_F(CgTessellationTest, CombinedProgramsOfFourAndFiveDomains) {
  CGprogram v = program(kPositionVertex, CG_PROFILE_SPIRVV), tc = program(kQuadControl, CG_PROFILE_SPIRVTC),
            te = program(kQuadEvaluation, CG_PROFILE_SPIRVTE), g = program(kPassGeometry, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && tc && te && g && f);
  CGprogram four = cgCombinePrograms4(v, f, tc, te);  // any order
  ASSERT_NE(four, nullptr) << cgGetLastErrorString(nullptr);
  EXPECT_EQ(cgGetNumProgramDomains(four), 4);
  const CGprofile fourProfiles[] = {CG_PROFILE_SPIRVV, CG_PROFILE_SPIRVF, CG_PROFILE_SPIRVTC, CG_PROFILE_SPIRVTE};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(cgGetProgramDomainProfile(four, i), fourProfiles[i]) << i;
  EXPECT_EQ(cgGetProgramDomain(cgGetProgramDomainProgram(four, 3)), CG_TESSELLATION_EVALUATION_DOMAIN);
  // cgGetNamedParameter on the combined program reaches the control domain's uniform.
  EXPECT_EQ(cgGetNamedParameter(four, "level"), cgGetNamedParameter(cgGetProgramDomainProgram(four, 2), "level"));
  EXPECT_NE(cgGetNamedParameter(four, "level"), nullptr);

  CGprogram five = cgCombinePrograms5(v, tc, te, g, f);
  ASSERT_NE(five, nullptr) << cgGetLastErrorString(nullptr);
  EXPECT_EQ(cgGetNumProgramDomains(five), 5);
  EXPECT_EQ(cgGetProgramDomainProfile(five, 3), CG_PROFILE_SPIRVG);
  const CGprogram list[] = {v, tc, te, g, f, v};
  CGprogram alsoFive = cgCombinePrograms(5, list);
  ASSERT_NE(alsoFive, nullptr);
  EXPECT_EQ(cgGetNumProgramDomains(alsoFive), 5);
  EXPECT_NO_CG_ERROR();

  // Six programs, or two of one domain, are refused.
  EXPECT_EQ(cgCombinePrograms(6, list), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_DIMENSION_ERROR);
  CGprogram tc2 = program(kTriangleControl, CG_PROFILE_SPIRVTC);
  EXPECT_EQ(cgCombinePrograms4(v, tc, tc2, f), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgCombinePrograms5(v, tc, te, four, f), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}

TEST_F(CgTessellationTest, QuadPatchesColourTheirGridAsTheHostComputes) {
  CGprogram v = boundVertex(), tc = program(kQuadControl, CG_PROFILE_SPIRVTC),
            te = program(kQuadEvaluation, CG_PROFILE_SPIRVTE), f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && tc && te && f);
  cgSetParameter1f(named(tc, "level"), 4);  // before combining: the copy keeps it
  CGprogram all = cgCombinePrograms4(v, tc, te, f);
  ASSERT_NE(all, nullptr) << cgGetLastErrorString(nullptr);
  cgDestroyProgram(tc);
  const int w = 48, h = 40;
  cgVKSetFramebufferSize(ctx, w, h);
  cgVKSetClearColor(ctx, 0, 0, 0, 1);
  // Level 4 samples the wave at 0, 1/4, ... (1, 0, 1, 0, 1: a zigzag).
  cgVKDrawPrograms(all, nullptr, 8, CG_PATCH);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectGrid(4, w, h), 600);
  // Level 2 samples it at 0, 1/2, 1 (all 1: flat), set on the combined program.
  cgSetParameter1f(named(all, "level"), 2);
  cgVKDrawPrograms(all, nullptr, 8, CG_PATCH);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectGrid(2, w, h), 600);
  // Indexed, the patches in the other order: the same picture.
  const unsigned int indices[] = {4, 5, 6, 7, 0, 1, 2, 3};
  cgSetParameter1f(named(all, "level"), 4);
  cgVKDrawProgramsIndexed(all, nullptr, 8, indices, CG_PATCH);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectGrid(4, w, h), 600);
}

TEST_F(CgTessellationTest, AGeometryProgramAfterTessellationAndASeparateFragmentProgram) {
  CGprogram v = boundVertex(), tc = program(kQuadControl, CG_PROFILE_SPIRVTC),
            te = program(kQuadEvaluation, CG_PROFILE_SPIRVTE), g = program(kPassGeometry, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(v && tc && te && g && f);
  const int w = 40, h = 32;
  cgVKSetFramebufferSize(ctx, w, h);
  cgVKSetClearColor(ctx, 0, 0, 0, 1);
  // The five stages: each tessellated triangle passes the geometry program unchanged.
  CGprogram five = cgCombinePrograms5(v, tc, te, g, f);
  ASSERT_NE(five, nullptr) << cgGetLastErrorString(nullptr);
  cgSetParameter1f(named(five, "level"), 4);
  cgVKDrawPrograms(five, nullptr, 8, CG_PATCH);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectGrid(4, w, h), 400);
  // A vertex+tessellation program drawn with a fragment program.
  CGprogram vt = cgCombinePrograms3(te, v, tc);
  ASSERT_NE(vt, nullptr) << cgGetLastErrorString(nullptr);
  cgSetParameter1f(named(vt, "level"), 2);
  cgVKDrawPrograms(vt, f, 8, CG_PATCH);
  EXPECT_NO_CG_ERROR();
  EXPECT_GT(expectGrid(2, w, h), 400);
}

TEST_F(CgTessellationTest, DrawsThatDoNotFitTheTessellationProgramsAreRefused) {
  CGprogram v = boundVertex(), tc = program(kQuadControl, CG_PROFILE_SPIRVTC),
            te = program(kQuadEvaluation, CG_PROFILE_SPIRVTE), g = program(kPassGeometry, CG_PROFILE_SPIRVG),
            f = program(kFlat, CG_PROFILE_SPIRVF), tri = program(kTriangleControl, CG_PROFILE_SPIRVTC);
  ASSERT_TRUE(v && tc && te && g && f && tri);
  cgVKSetFramebufferSize(ctx, 16, 16);
  CGprogram all = cgCombinePrograms4(v, tc, te, f);
  ASSERT_NE(all, nullptr);
  cgSetParameter1f(named(all, "level"), 1);
  cgVKDrawPrograms(all, nullptr, 8, CG_PATCH);
  EXPECT_NO_CG_ERROR();
  std::vector<Rgba8> before = pixels8(16, 16);

  // Tessellation programs take CG_PATCH only.
  for (CGenum wrong : {CG_TRIANGLE, CG_LINE, CG_POINT, CG_TRIANGLE_ADJ}) {
    cgVKDrawPrograms(all, nullptr, 8, wrong);
    EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR) << wrong;
  }
  // CG_PATCH needs tessellation programs: a pair, or a geometry set without them.
  cgVKDrawPrograms(v, f, 8, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  CGprogram vgf = cgCombinePrograms3(v, g, f);
  ASSERT_NE(vgf, nullptr);
  cgVKDrawPrograms(vgf, nullptr, 6, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  // A count that is not whole patches of 4.
  cgVKDrawPrograms(all, nullptr, 6, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  const unsigned int indices[] = {0, 1, 2, 3, 4};
  cgVKDrawProgramsIndexed(all, nullptr, 5, indices, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  // A control program without an evaluation program, and the other way round.
  CGprogram controlOnly = cgCombinePrograms3(v, tc, f), evalOnly = cgCombinePrograms3(v, te, f);
  ASSERT_TRUE(controlOnly && evalOnly);
  cgVKDrawPrograms(controlOnly, nullptr, 8, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  cgVKDrawPrograms(evalOnly, nullptr, 8, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  // A tessellation program named as a draw's vertex or fragment program.
  cgVKDrawPrograms(tc, f, 8, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  cgVKDrawPrograms(v, te, 8, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_PROFILE_ERROR);
  // None of those changed the picture.
  EXPECT_EQ(pixels8(16, 16), before);
  EXPECT_NO_CG_ERROR();

  // Patches of 3 control points read by a PATCH_4 evaluation program do not
  // link: the draw fails on the device and leaves no picture.
  CGprogram mismatched = cgCombinePrograms4(v, tri, te, f);
  ASSERT_NE(mismatched, nullptr);
  cgVKDrawPrograms(mismatched, nullptr, 6, CG_PATCH);
  CGerror error = CG_NO_ERROR;
  const std::string why = cgGetLastErrorString(&error);
  EXPECT_EQ(error, CG_PROGRAM_LOAD_ERROR);
  EXPECT_NE(why.find("PATCH_4"), std::string::npos) << why;
  cgGetError();
  std::vector<Rgba8> none(16 * 16);
  cgVKReadPixelsub(ctx, none[0].data());
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}
