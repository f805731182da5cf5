// Passes on Vulkan: cgSetPassState / cgResetPassState, cgVKDrawPass with
// the pass's render state (blending, culling, colour mask, state given by
// effect parameters), cgVKSetAutoClear and cgVKClear, cgValidateTechnique
// refusing state Vulkan cannot express, and the misuses through cgGetError.
// Pixels are worked out by hand from OpenGL's equations (OpenGL 4.6,
// 17.3.6 blending, 14.6.1 culling) and the colours below.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

constexpr const char* kEffect = R"(
float4 colorA = {0.2, 0.4, 0.6, 1.0};
float4 colorB = {1.0, 0.0, 0.0, 0.25};
bool blendOn = true;
void vmain(float4 p : POSITION, out float4 pos : POSITION) { pos = p; }
float4 fmain(uniform float4 c) : COLOR { return c; }

technique Blend {
  pass opaque {
    VertexProgram = compile vp40 vmain();
    FragmentProgram = compile fp40 fmain(colorA);
  }
  pass over {
    VertexProgram = compile vp40 vmain();
    FragmentProgram = compile fp40 fmain(colorB);
    BlendEnable = blendOn;
    BlendFunc = int2(SrcAlpha, OneMinusSrcAlpha);
  }
}
technique Cull {
  pass p {
    VertexProgram = compile vp40 vmain();
    FragmentProgram = compile fp40 fmain(colorA);
    CullFaceEnable = true;
    CullFace = Back;
    ColorMask = bool4(true, false, true, true);
  }
}
technique Fixed {
  pass lit {
    VertexProgram = compile vp40 vmain();
    FragmentProgram = compile fp40 fmain(colorA);
    LightingEnable = false;
    FogEnable = true;
    AlphaTestEnable = true;
  }
}
technique NoFragment {
  pass p { VertexProgram = compile vp40 vmain(); }
}

)";

// Samplers of their own effect: every program of an effect reflects each of
// its sampler globals, and a draw needs a texture on each (both are set).
constexpr const char* kSamplerEffect = R"(
sampler2D clampedV = sampler_state { MinFilter = Nearest; AddressU = Repeat; AddressV = ClampToEdge; };
sampler2D nearMag = sampler_state { MinFilter = Linear; MagFilter = Nearest; WrapS = ClampToEdge; WrapT = ClampToEdge; };
void tv(float4 p : POSITION, float2 uv : TEXCOORD0, out float4 pos : POSITION, out float2 ouv : TEXCOORD0) {
  pos = p;
  ouv = uv;
}
float4 tf(float2 uv : TEXCOORD0, uniform sampler2D s) : COLOR { return tex2D(s, uv); }
technique ClampedV {
  pass p { VertexProgram = compile vp40 tv(); FragmentProgram = compile fp40 tf(clampedV); }
}
technique NearMag {
  pass p { VertexProgram = compile vp40 tv(); FragmentProgram = compile fp40 tf(nearMag); }
}

)";

using Rgba = std::array<float, 4>;
constexpr Rgba kA{0.2f, 0.4f, 0.6f, 1.0f}, kB{1.0f, 0.0f, 0.0f, 0.25f};

std::vector<float> rect(float x0, float x1) {
  return {x0, -1, 0, 1, x1, -1, 0, 1, x1, 1, 0, 1, x0, -1, 0, 1, x1, 1, 0, 1, x0, 1, 0, 1};
}
// Counter-clockwise as OpenGL sees it (y up), and its mirror.
const std::vector<float> kCcw = {-1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};
const std::vector<float> kCw = {-1, -1, 0, 1, -1, 1, 0, 1, 1, -1, 0, 1};

class CgPassTest : public CgTest {
 protected:
  void SetUp() override {
    CgTest::SetUp();
    effect = cgCreateEffect(ctx, kEffect, nullptr);
    ASSERT_TRUE(effect) << cgGetLastListing(ctx);
    cgVKSetFramebufferSize(ctx, 4, 2);
    cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  }
  CGpass pass(const char* technique, const char* name) {
    return cgGetNamedPass(cgGetNamedTechnique(effect, technique), name);
  }
  // Binds `positions` on the pass's vertex program, sets the pass, draws, resets.
  void drawPass(CGpass p, const std::vector<float>& positions) {
    cgVKSetParameterPointer(cgGetNamedParameter(cgGetPassProgram(p, CG_VERTEX_DOMAIN), "p"), 4, 0, positions.data());
    cgSetPassState(p);
    cgVKDrawPass(p, int(positions.size() / 4), CG_TRIANGLE);
    cgResetPassState(p);
  }
  Rgba pixel(int x, int y) {
    std::vector<float> all(4 * 2 * 4);
    cgVKReadPixels(ctx, all.data());
    const size_t at = size_t(y * 4 + x) * 4;
    return {all[at], all[at + 1], all[at + 2], all[at + 3]};
  }
  void expectPixel(int x, int y, Rgba want) {
    const Rgba got = pixel(x, y);
    for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1e-6) << "(" << x << ", " << y << ")." << i;
  }
  CGeffect effect = nullptr;
};

TEST_F(CgPassTest, TwoPassesBlendInOnePicture) {
  cgVKSetAutoClear(ctx, CG_FALSE);
  EXPECT_FALSE(cgVKGetAutoClear(ctx));
  cgVKClear(ctx);
  drawPass(pass("Blend", "opaque"), rect(-1, 1));
  drawPass(pass("Blend", "over"), rect(-1, 0));
  EXPECT_NO_CG_ERROR();
  const float s = kB[3], d = 1 - kB[3];
  expectPixel(0, 0, {kB[0] * s + kA[0] * d, kB[1] * s + kA[1] * d, kB[2] * s + kA[2] * d, kB[3] * s + kA[3] * d});
  expectPixel(3, 1, kA);

  // BlendEnable follows its effect parameter, read when the pass is set.
  cgSetParameter1i(cgGetNamedEffectParameter(effect, "blendOn"), 0);
  drawPass(pass("Blend", "over"), rect(-1, 0));
  expectPixel(0, 0, kB);
  EXPECT_NO_CG_ERROR();

  // cgVKClear starts again from the clear colour.
  cgVKSetClearColor(ctx, 0, 0, 1, 1);
  cgVKClear(ctx);
  expectPixel(2, 0, {0, 0, 1, 1});
  cgSetParameter1i(cgGetNamedEffectParameter(effect, "blendOn"), 1);
  drawPass(pass("Blend", "over"), rect(-1, 0));
  expectPixel(0, 0, {s, 0, d, s * s + d});
  expectPixel(3, 0, {0, 0, 1, 1});
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgPassTest, AutoClearClearsEachDraw) {
  EXPECT_TRUE(cgVKGetAutoClear(ctx));
  drawPass(pass("Blend", "opaque"), rect(-1, 1));
  drawPass(pass("Blend", "over"), rect(-1, 0));
  // The second draw started from the clear colour (0, 0, 0, 0): B * B.a.
  expectPixel(0, 0, {kB[0] * kB[3], 0, 0, kB[3] * kB[3]});
  expectPixel(3, 0, {0, 0, 0, 0});
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgPassTest, CullFaceBackAndColourMask) {
  cgVKSetClearColor(ctx, 0.5f, 0.5f, 0.5f, 0.5f);
  drawPass(pass("Cull", "p"), kCcw);
  expectPixel(0, 1, {kA[0], 0.5f, kA[2], kA[3]});  // green masked off
  drawPass(pass("Cull", "p"), kCw);
  expectPixel(0, 1, {0.5f, 0.5f, 0.5f, 0.5f});  // a back face: culled
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgPassTest, FixedFunctionStateFailsValidation) {
  CGtechnique fixed = cgGetNamedTechnique(effect, "Fixed");
  EXPECT_FALSE(cgValidateTechnique(fixed));
  EXPECT_FALSE(cgIsTechniqueValidated(fixed));
  const std::string listing = cgGetLastListing(ctx);
  EXPECT_NE(listing.find("FogEnable: fixed-function fog"), std::string::npos) << listing;
  EXPECT_NE(listing.find("AlphaTestEnable: alpha test"), std::string::npos) << listing;
  EXPECT_EQ(listing.find("LightingEnable"), std::string::npos) << listing;  // false is OpenGL's own
  cgSetPassState(pass("Fixed", "lit"));
  EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_ERROR);
  cgResetPassState(pass("Fixed", "lit"));
  EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_ERROR);
  EXPECT_TRUE(cgValidateTechnique(cgGetNamedTechnique(effect, "Blend"))) << cgGetLastListing(ctx);
}

TEST_F(CgPassTest, Misuse) {
  CGpass opaque = pass("Blend", "opaque");
  cgSetPassState(nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  cgResetPassState(nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  cgVKDrawPass(nullptr, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  cgVKDrawPassIndexed(nullptr, 3, nullptr, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);

  // Drawing a pass that is not current, before cgSetPassState and after cgResetPassState.
  const std::vector<float> quad = rect(-1, 1);
  cgVKSetParameterPointer(cgGetNamedParameter(cgGetPassProgram(opaque, CG_VERTEX_DOMAIN), "p"), 4, 0, quad.data());
  cgVKDrawPass(opaque, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgSetPassState(opaque);
  EXPECT_NO_CG_ERROR();
  cgVKDrawPass(pass("Blend", "over"), 6, CG_TRIANGLE);  // another pass is current
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKDrawPass(opaque, 0, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgVKDrawPass(opaque, 6, CG_PATCH);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgVKDrawPassIndexed(opaque, 6, nullptr, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  const unsigned int indices[] = {0, 1, 2, 3, 4, 5};
  cgVKDrawPassIndexed(opaque, 6, indices, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  expectPixel(1, 1, kA);
  cgResetPassState(opaque);
  cgVKDrawPass(opaque, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgResetPassState(opaque);  // not current: nothing to do
  EXPECT_NO_CG_ERROR();

  // A pass without a fragment program.
  CGpass lone = pass("NoFragment", "p");
  cgSetPassState(lone);
  EXPECT_NO_CG_ERROR();
  cgVKDrawPass(lone, 3, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);

  cgVKClear(nullptr);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  cgVKSetAutoClear(nullptr, CG_FALSE);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);

  // A stale pass: its effect destroyed while it was current.
  cgSetPassState(opaque);
  cgDestroyEffect(effect);
  cgVKDrawPass(opaque, 6, CG_TRIANGLE);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  cgSetPassState(opaque);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  cgResetPassState(opaque);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
}

// Sampler states per axis and per filter. ClampedV: a 2x2 texture (red,
// green over blue, white) over the 4x2 picture with u 0..2 (repeat) and v
// -2..2 from the top: pixel centres read u 0.25, 0.75, 1.25, 1.75 (columns
// 0, 1, 0, 1) and v -1, 1, which AddressV = ClampToEdge clamps to rows 0
// and 1 (Repeat would read row 0 twice). NearMag: a 2x1 texture (red, blue)
// magnified over the picture, u 0..1: centres 0.125 .. 0.875, MagFilter =
// Nearest reads red, red, blue, blue (MinFilter's Linear would mix them).
TEST_F(CgPassTest, SamplerStatesPerAxisAndFilter) {
  effect = cgCreateEffect(ctx, kSamplerEffect, nullptr);
  ASSERT_TRUE(effect) << cgGetLastListing(ctx);
  const std::vector<float> quad = rect(-1, 1);
  const std::vector<float> square = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1}, pair = {1, 0, 0, 1, 0, 0, 1, 1};
  cgVKSetTextureParameter(cgGetNamedEffectParameter(effect, "clampedV"), 2, 2, square.data());
  cgVKSetTextureParameter(cgGetNamedEffectParameter(effect, "nearMag"), 2, 1, pair.data());
  auto draw = [&](const char* technique, const std::vector<float>& uv) {
    CGpass p = pass(technique, "p");
    CGprogram v = cgGetPassProgram(p, CG_VERTEX_DOMAIN);
    cgVKSetParameterPointer(cgGetNamedParameter(v, "p"), 4, 0, quad.data());
    cgVKSetParameterPointer(cgGetNamedParameter(v, "uv"), 2, 0, uv.data());
    cgSetPassState(p);
    cgVKDrawPass(p, 6, CG_TRIANGLE);
    cgResetPassState(p);
    EXPECT_NO_CG_ERROR();
  };
  const Rgba red{1, 0, 0, 1}, green{0, 1, 0, 1}, blue{0, 0, 1, 1}, white{1, 1, 1, 1};
  // rect's corners: (-1,-1), (1,-1), (1,1), (-1,-1), (1,1), (-1,1); y = -1 is the bottom row.
  draw("ClampedV", {0, 2, 2, 2, 2, -2, 0, 2, 2, -2, 0, -2});
  for (int x = 0; x < 4; ++x) {
    expectPixel(x, 0, x % 2 ? green : red);
    expectPixel(x, 1, x % 2 ? white : blue);
  }
  draw("NearMag", {0, 1, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0});
  for (int x = 0; x < 4; ++x) expectPixel(x, 1, x < 2 ? red : blue);
}

// Every technique of every Toolkit effect either validates or says why not
// in the listing: the states Vulkan lacks, or the program that does not
// compile. Skipped without the corpus.
TEST(CgPassToolkit, EveryTechniqueValidatesOrSaysWhy) {
  const char* root = std::getenv("CGVK_TOOLKIT_EXAMPLES");
  const std::filesystem::path examples(root ? root : "/work/corpora/toolkit/examples");
  if (!std::filesystem::exists(examples)) GTEST_SKIP() << "the Cg Toolkit examples are not present";
  int techniques = 0, valid = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(examples)) {
    if (entry.path().extension() != ".cgfx") continue;
    CGcontext ctx = cgCreateContext();
    const std::string include = "-I" + entry.path().parent_path().string();
    const char* args[] = {include.c_str(), nullptr};
    CGeffect e = cgCreateEffectFromFile(ctx, entry.path().c_str(), args);
    ASSERT_TRUE(e) << entry.path() << "\n" << cgGetLastListing(ctx);
    for (CGtechnique t = cgGetFirstTechnique(e); t; t = cgGetNextTechnique(t), ++techniques) {
      if (cgValidateTechnique(t)) {
        ++valid;
        continue;
      }
      const char* listing = cgGetLastListing(ctx);
      EXPECT_TRUE(listing && *listing) << entry.path() << " technique " << cgGetTechniqueName(t);
      const std::string first = listing ? std::string(listing).substr(0, std::string(listing).find('\n')) : "";
      std::printf("%s %s: %s\n", entry.path().lexically_relative(examples).c_str(), cgGetTechniqueName(t),
                  first.c_str());
    }
    cgDestroyContext(ctx);
    cgGetError();
  }
  std::printf("%d of %d Toolkit techniques validate\n", valid, techniques);
  EXPECT_GT(techniques, 0);
}

TEST(CgPassContext, ClearNeedsAFramebuffer) {
  CGcontext c = cgCreateContext();
  cgVKClear(c);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgDestroyContext(c);
}

}  // namespace
