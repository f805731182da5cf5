// The CgFX effect API: effects read from text and from a file, their
// techniques and passes, validation compiling the passes' programs, the
// programs drawn through cgVKDrawPrograms, and every call's misuse. The
// expected names, counts and pixels are worked out by hand from the effect
// text below; one Toolkit effect is read from the corpus where it is present.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

// Two techniques of two and one passes that compile, one whose program does
// not compile, and a pass with no programs.
constexpr const char* kEffect = R"(
float scale = 0.5;
float4 tint : DIFFUSE <string UIName = "Tint";> = {1, 0.5, 0.25, 1};

void vmain(float4 p : POSITION, out float4 pos : POSITION, uniform float s) { pos = float4(p.xy * s, 0, 1); }
float4 fmain(uniform float4 c) : COLOR { return c; }
float4 fbad() : COLOR { return undefinedThing; }

technique Main <string Script = "Pass=p0;";> {
  pass p0 <int order = 1;> {
    VertexProgram = compile vp40 vmain(2.0);
    FragmentProgram = compile fp40 fmain(float4(0.25, 0.5, 1, 1));
    DepthTestEnable = true;
  }
  pass p1 {
    FragmentProgram = compile arbfp1 fmain(tint);
  }
}
technique Broken {
  pass only { FragmentProgram = compile fp40 fbad(); }
}
technique Empty {
  pass nothing { DepthTestEnable = false; }
}
)";

class CgEffectTest : public CgTest {
 protected:
  CGeffect effect(const char* text = kEffect) {
    CGeffect e = cgCreateEffect(ctx, text, nullptr);
    if (!e) ADD_FAILURE() << cgGetLastErrorString(nullptr) << "\n" << (cgGetLastListing(ctx) ? cgGetLastListing(ctx) : "");
    return e;
  }
};

std::string toolkitExample(const char* path) {
  const char* root = std::getenv("CGVK_TOOLKIT_EXAMPLES");
  std::filesystem::path p = std::filesystem::path(root ? root : "/work/corpora/toolkit/examples") / path;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

}  // namespace

TEST_F(CgEffectTest, TechniquesAndPassesAreWalkedInOrderAndFoundByName) {
  CGeffect e = effect();
  ASSERT_TRUE(e);
  EXPECT_NO_CG_ERROR();
  EXPECT_TRUE(cgIsEffect(e));
  EXPECT_EQ(cgGetEffectContext(e), ctx);
  EXPECT_EQ(cgGetFirstEffect(ctx), e);
  EXPECT_EQ(cgGetNextEffect(e), nullptr);

  std::vector<std::string> names;
  for (CGtechnique t = cgGetFirstTechnique(e); t; t = cgGetNextTechnique(t)) {
    EXPECT_TRUE(cgIsTechnique(t));
    EXPECT_EQ(cgGetTechniqueEffect(t), e);
    names.push_back(cgGetTechniqueName(t));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"Main", "Broken", "Empty"}));

  CGtechnique main = cgGetNamedTechnique(e, "Main");
  ASSERT_TRUE(main);
  EXPECT_STREQ(cgGetTechniqueName(main), "Main");
  EXPECT_EQ(cgGetNamedTechnique(e, "main"), nullptr);  // names are case-sensitive
  EXPECT_EQ(cgGetNamedTechnique(e, "Missing"), nullptr);
  EXPECT_NO_CG_ERROR();

  CGpass p0 = cgGetFirstPass(main);
  ASSERT_TRUE(p0);
  EXPECT_TRUE(cgIsPass(p0));
  EXPECT_STREQ(cgGetPassName(p0), "p0");
  EXPECT_EQ(cgGetPassTechnique(p0), main);
  CGpass p1 = cgGetNextPass(p0);
  ASSERT_TRUE(p1);
  EXPECT_STREQ(cgGetPassName(p1), "p1");
  EXPECT_EQ(cgGetNextPass(p1), nullptr);
  EXPECT_EQ(cgGetNamedPass(main, "p1"), p1);
  EXPECT_EQ(cgGetNamedPass(main, "p2"), nullptr);
  EXPECT_NO_CG_ERROR();

  // Handles of one kind are not another's.
  EXPECT_FALSE(cgIsPass(reinterpret_cast<CGpass>(main)));
  EXPECT_FALSE(cgIsTechnique(reinterpret_cast<CGtechnique>(p0)));
  EXPECT_FALSE(cgIsEffect(reinterpret_cast<CGeffect>(ctx)));
}

TEST_F(CgEffectTest, ValidationCompilesEveryProgramOfTheTechnique) {
  CGeffect e = effect();
  ASSERT_TRUE(e);
  CGtechnique main = cgGetNamedTechnique(e, "Main"), broken = cgGetNamedTechnique(e, "Broken"),
              empty = cgGetNamedTechnique(e, "Empty");
  EXPECT_FALSE(cgIsTechniqueValidated(main));
  EXPECT_TRUE(cgValidateTechnique(main));
  EXPECT_NO_CG_ERROR();
  EXPECT_TRUE(cgIsTechniqueValidated(main));

  // fbad's undefined name is found when its program compiles.
  EXPECT_FALSE(cgValidateTechnique(broken));
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  EXPECT_FALSE(cgIsTechniqueValidated(broken));
  ASSERT_TRUE(cgGetLastListing(ctx));
  EXPECT_NE(std::string(cgGetLastListing(ctx)).find("undefinedThing"), std::string::npos) << cgGetLastListing(ctx);
  CGprogram bad = cgGetPassProgram(cgGetFirstPass(broken), CG_FRAGMENT_DOMAIN);
  ASSERT_TRUE(bad);  // kept, uncompiled
  EXPECT_FALSE(cgIsProgramCompiled(bad));

  // A technique without programs has nothing to fail.
  EXPECT_TRUE(cgValidateTechnique(empty));
  EXPECT_TRUE(cgIsTechniqueValidated(empty));
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgEffectTest, PassProgramsAreProgramsOfTheirDomain) {
  CGeffect e = effect();
  ASSERT_TRUE(e);
  CGtechnique main = cgGetFirstTechnique(e);
  CGpass p0 = cgGetFirstPass(main), p1 = cgGetNextPass(p0);
  CGprogram v = cgGetPassProgram(p0, CG_VERTEX_DOMAIN), f = cgGetPassProgram(p0, CG_FRAGMENT_DOMAIN);
  ASSERT_TRUE(v && f);
  EXPECT_NO_CG_ERROR();
  EXPECT_TRUE(cgIsProgram(v));
  EXPECT_TRUE(cgIsProgramCompiled(v));
  EXPECT_EQ(cgGetProgramProfile(v), CG_PROFILE_SPIRVV);  // vp40 compiles for Vulkan as spirvv
  EXPECT_EQ(cgGetProgramProfile(f), CG_PROFILE_SPIRVF);
  EXPECT_EQ(cgGetProgramDomain(v), CG_VERTEX_DOMAIN);
  EXPECT_EQ(cgGetProgramDomain(f), CG_FRAGMENT_DOMAIN);
  EXPECT_EQ(cgGetProgramContext(v), ctx);
  EXPECT_EQ(cgGetPassProgram(p0, CG_VERTEX_DOMAIN), v);  // made once
  EXPECT_EQ(cgGetPassProgram(p0, CG_GEOMETRY_DOMAIN), nullptr);
  EXPECT_EQ(cgGetPassProgram(p1, CG_VERTEX_DOMAIN), nullptr);
  EXPECT_NE(cgGetPassProgram(p1, CG_FRAGMENT_DOMAIN), nullptr);
  EXPECT_NO_CG_ERROR();
  // The compile arguments are bound: vmain's `s` and fmain's `c` are no
  // parameters of the programs; the varying input remains.
  EXPECT_EQ(cgGetNamedParameter(v, "s"), nullptr);
  EXPECT_EQ(cgGetNamedParameter(f, "c"), nullptr);
  EXPECT_NE(cgGetNamedParameter(v, "p"), nullptr);
  EXPECT_NO_CG_ERROR();

  cgGetPassProgram(p0, CG_TESSELLATION_CONTROL_DOMAIN);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  cgGetPassProgram(p0, static_cast<CGdomain>(77));
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);

  // The effect owns its programs.
  cgDestroyProgram(v);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_TRUE(cgIsProgram(v));
  cgDestroyEffect(e);
  EXPECT_NO_CG_ERROR();
  EXPECT_FALSE(cgIsProgram(v));
  EXPECT_FALSE(cgIsProgram(f));
  EXPECT_FALSE(cgIsPass(p0));
  EXPECT_FALSE(cgIsTechnique(main));
  EXPECT_FALSE(cgIsEffect(e));
  EXPECT_EQ(cgGetFirstEffect(ctx), nullptr);
}

TEST_F(CgEffectTest, PassProgramsDrawWithTheirBoundArguments) {
  CGeffect e = effect();
  ASSERT_TRUE(e);
  CGpass p0 = cgGetFirstPass(cgGetFirstTechnique(e));
  CGprogram v = cgGetPassProgram(p0, CG_VERTEX_DOMAIN), f = cgGetPassProgram(p0, CG_FRAGMENT_DOMAIN);
  ASSERT_TRUE(v && f);
  // A quad over [-0.25, 0.25]^2, scaled by the bound 2.0 to [-0.5, 0.5]^2:
  // of a 4x4 framebuffer's pixel centres (-0.75, -0.25, 0.25, 0.75) it
  // covers pixels 1 and 2 of each row and column, in the bound colour.
  const float quad[] = {-0.25f, -0.25f, 0, 1, 0.25f, -0.25f, 0, 1, 0.25f, 0.25f, 0, 1,
                        -0.25f, -0.25f, 0, 1, 0.25f, 0.25f,  0, 1, -0.25f, 0.25f, 0, 1};
  cgVKSetParameterPointer(named(v, "p"), 4, 0, quad);
  cgVKSetFramebufferSize(ctx, 4, 4);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKDrawPrograms(v, f, 6, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  std::vector<float> got(4 * 4 * 4, -1.0f);
  cgVKReadPixels(ctx, got.data());
  const float colour[4] = {0.25f, 0.5f, 1, 1};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      bool inside = x >= 1 && x <= 2 && y >= 1 && y <= 2;
      for (int c = 0; c < 4; ++c)
        EXPECT_FLOAT_EQ(got[(y * 4 + x) * 4 + c], inside ? colour[c] : 0.0f) << x << "," << y << " channel " << c;
    }
}

TEST_F(CgEffectTest, AnEffectThatDoesNotReadReportsInTheListing) {
  EXPECT_EQ(cgCreateEffect(ctx, "technique T { pass { DepthTestEnable = ; } }", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  ASSERT_TRUE(cgGetLastListing(ctx));
  EXPECT_NE(std::string(cgGetLastListing(ctx)), "");
  EXPECT_EQ(cgGetFirstEffect(ctx), nullptr);

  // cgc's -D reaches the effect's preprocessing.
  const char* text = "#ifdef TWO\ntechnique A { pass {} }\n#endif\ntechnique B { pass {} }\n";
  const char* args[] = {"-DTWO", nullptr};
  CGeffect one = effect(text);
  CGeffect two = cgCreateEffect(ctx, text, args);
  ASSERT_TRUE(one && two);
  EXPECT_STREQ(cgGetTechniqueName(cgGetFirstTechnique(one)), "B");
  EXPECT_STREQ(cgGetTechniqueName(cgGetFirstTechnique(two)), "A");
  EXPECT_EQ(cgGetFirstEffect(ctx), one);
  EXPECT_EQ(cgGetNextEffect(one), two);
  const char* bad[] = {"-nosuchoption", nullptr};
  EXPECT_EQ(cgCreateEffect(ctx, text, bad), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);

  EXPECT_EQ(cgCreateEffectFromFile(ctx, "/nonexistent/effect.cgfx", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_FILE_READ_ERROR);
  EXPECT_EQ(cgCreateEffect(ctx, nullptr, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgCreateEffectFromFile(ctx, nullptr, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}

TEST_F(CgEffectTest, MisuseRecordsTheHandlesError) {
  CGeffect e = effect();
  ASSERT_TRUE(e);
  CGtechnique t = cgGetFirstTechnique(e);
  CGpass p = cgGetFirstPass(t);
  EXPECT_EQ(cgGetNamedTechnique(e, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetNamedPass(t, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgDestroyEffect(e);

  // Every handle of the destroyed effect, then NULL.
  for (int round = 0; round < 2; ++round) {
    CGeffect de = round ? nullptr : e;
    CGtechnique dt = round ? nullptr : t;
    CGpass dp = round ? nullptr : p;
    EXPECT_EQ(cgCreateEffect(nullptr, kEffect, nullptr), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
    EXPECT_EQ(cgCreateEffectFromFile(nullptr, "x.cgfx", nullptr), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
    EXPECT_EQ(cgGetFirstEffect(nullptr), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);

    cgDestroyEffect(de);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_EQ(cgGetEffectContext(de), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_EQ(cgGetNextEffect(de), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_EQ(cgGetFirstTechnique(de), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_EQ(cgGetNamedTechnique(de, "Main"), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_FALSE(cgIsEffect(de));
    EXPECT_NO_CG_ERROR();

    EXPECT_EQ(cgGetNextTechnique(dt), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_EQ(cgGetTechniqueName(dt), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_FALSE(cgValidateTechnique(dt));
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_FALSE(cgIsTechniqueValidated(dt));
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_EQ(cgGetTechniqueEffect(dt), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_EQ(cgGetFirstPass(dt), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_EQ(cgGetNamedPass(dt, "p0"), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
    EXPECT_FALSE(cgIsTechnique(dt));
    EXPECT_NO_CG_ERROR();

    EXPECT_EQ(cgGetNextPass(dp), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
    EXPECT_EQ(cgGetPassName(dp), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
    EXPECT_EQ(cgGetPassTechnique(dp), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
    EXPECT_EQ(cgGetPassProgram(dp, CG_VERTEX_DOMAIN), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
    EXPECT_FALSE(cgIsPass(dp));
    EXPECT_NO_CG_ERROR();
  }
}

TEST_F(CgEffectTest, DestroyingTheContextDestroysItsEffects) {
  CGeffect e = effect();
  ASSERT_TRUE(e);
  CGprogram v = cgGetPassProgram(cgGetFirstPass(cgGetFirstTechnique(e)), CG_VERTEX_DOMAIN);
  ASSERT_TRUE(v);
  cgDestroyContext(ctx);
  EXPECT_NO_CG_ERROR();
  EXPECT_FALSE(cgIsEffect(e));
  EXPECT_FALSE(cgIsProgram(v));
}

namespace {

// Parameters of every kind the effect API offers, and some it does not
// (string, texture, static); two passes of programs that read the same
// parameters, and a textured pass.
constexpr const char* kShared = R"(
float4x4 mvp : WorldViewProjection;
float scale <string UIName = "Scale";> = 2.0;
float4 tint : DIFFUSE = {0.25, 0.5, 1, 1};
int3 counts = {1, 2, 3};
bool flag = true;
float weights[3] = {0.5, 0.25, 0.125};
string label = "unused";
texture decalTexture;
sampler2D decal = sampler_state { MinFilter = Linear; };
static float hidden = 3;

void vmain(float4 p : POSITION, out float4 pos : POSITION) { pos = float4(p.xy * scale, 0, 1); }
float4 fmain() : COLOR { return tint; }
float4 fhalf() : COLOR { return tint * 0.5; }
float4 ftex() : COLOR { return tex2D(decal, float2(0.5, 0.5)); }

technique Two {
  pass a { VertexProgram = compile vp40 vmain(); FragmentProgram = compile fp40 fmain(); }
  pass b { VertexProgram = compile vp40 vmain(); FragmentProgram = compile fp40 fhalf(); }
}
technique Textured {
  pass { VertexProgram = compile vp40 vmain(); FragmentProgram = compile fp40 ftex(); }
}
)";

// A quad over [-0.25, 0.25]^2 as two triangles.
const float kSmallQuad[] = {-0.25f, -0.25f, 0, 1, 0.25f, -0.25f, 0, 1, 0.25f, 0.25f, 0, 1,
                            -0.25f, -0.25f, 0, 1, 0.25f, 0.25f,  0, 1, -0.25f, 0.25f, 0, 1};

std::vector<float> value(CGparameter q, int n) {
  std::vector<float> v(size_t(n), -1.0f);
  EXPECT_EQ(cgGetParameterValuefr(q, n, v.data()), n);
  return v;
}

}  // namespace

TEST_F(CgEffectTest, EffectParametersAreTheUniformGlobalsWithTheirDefaults) {
  CGeffect e = effect(kShared);
  ASSERT_TRUE(e);
  std::vector<std::string> names;
  for (CGparameter q = cgGetFirstEffectParameter(e); q; q = cgGetNextParameter(q)) names.push_back(cgGetParameterName(q));
  EXPECT_EQ(names, (std::vector<std::string>{"mvp", "scale", "tint", "counts", "flag", "weights", "decal"}));
  EXPECT_NO_CG_ERROR();

  CGparameter mvp = cgGetNamedEffectParameter(e, "mvp"), scale = cgGetNamedEffectParameter(e, "scale"),
              tint = cgGetNamedEffectParameter(e, "tint"), counts = cgGetNamedEffectParameter(e, "counts"),
              flag = cgGetNamedEffectParameter(e, "flag"), weights = cgGetNamedEffectParameter(e, "weights"),
              decal = cgGetNamedEffectParameter(e, "decal");
  ASSERT_TRUE(mvp && scale && tint && counts && flag && weights && decal);
  EXPECT_EQ(cgGetParameterType(mvp), CG_FLOAT4x4);
  EXPECT_EQ(cgGetParameterType(scale), CG_FLOAT);
  EXPECT_EQ(cgGetParameterType(tint), CG_FLOAT4);
  EXPECT_EQ(cgGetParameterType(counts), CG_INT3);
  EXPECT_EQ(cgGetParameterType(flag), CG_BOOL);
  EXPECT_EQ(cgGetParameterType(weights), CG_ARRAY);
  EXPECT_EQ(cgGetArraySize(weights, 0), 3);
  EXPECT_EQ(cgGetParameterType(decal), CG_SAMPLER2D);
  EXPECT_EQ(cgGetParameterClass(mvp), CG_PARAMETERCLASS_MATRIX);
  EXPECT_EQ(cgGetParameterVariability(scale), CG_UNIFORM);
  EXPECT_EQ(cgGetParameterProgram(scale), nullptr);
  EXPECT_EQ(cgGetParameterEffect(scale), e);
  EXPECT_EQ(cgGetParameterContext(scale), ctx);
  EXPECT_NO_CG_ERROR();

  // Semantics as written, found without case.
  EXPECT_STREQ(cgGetParameterSemantic(tint), "DIFFUSE");
  EXPECT_STREQ(cgGetParameterSemantic(scale), "");
  EXPECT_EQ(cgGetEffectParameterBySemantic(e, "WORLDVIEWPROJECTION"), mvp);
  EXPECT_EQ(cgGetEffectParameterBySemantic(e, "diffuse"), tint);
  EXPECT_EQ(cgGetEffectParameterBySemantic(e, "POSITION"), nullptr);
  EXPECT_EQ(cgGetEffectParameterBySemantic(e, ""), nullptr);
  EXPECT_EQ(cgGetNamedEffectParameter(e, "label"), nullptr);   // a string
  EXPECT_EQ(cgGetNamedEffectParameter(e, "hidden"), nullptr);  // static
  EXPECT_EQ(cgGetNamedEffectParameter(e, "nothing"), nullptr);
  EXPECT_NO_CG_ERROR();

  // The defaults, as values and as defaults.
  EXPECT_EQ(value(scale, 1), (std::vector<float>{2.0f}));
  EXPECT_EQ(value(tint, 4), (std::vector<float>{0.25f, 0.5f, 1, 1}));
  EXPECT_EQ(value(weights, 3), (std::vector<float>{0.5f, 0.25f, 0.125f}));
  int ints[3] = {};
  EXPECT_EQ(cgGetParameterValueir(counts, 3, ints), 3);
  EXPECT_EQ(std::vector<int>(ints, ints + 3), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(cgGetParameterValueir(flag, 1, ints), 1);
  EXPECT_EQ(ints[0], 1);
  float d[4] = {};
  EXPECT_EQ(cgGetParameterDefaultValuefr(tint, 4, d), 4);
  EXPECT_EQ(std::vector<float>(d, d + 4), (std::vector<float>{0.25f, 0.5f, 1, 1}));
  cgSetParameter1f(scale, 3.0f);
  EXPECT_EQ(value(scale, 1), (std::vector<float>{3.0f}));
  EXPECT_NO_CG_ERROR();

  cgGetNamedEffectParameter(e, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgGetEffectParameterBySemantic(e, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgDestroyEffect(e);
  EXPECT_FALSE(cgIsParameter(scale));
  EXPECT_EQ(cgGetParameterName(scale), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  for (CGeffect bad : {e, static_cast<CGeffect>(nullptr)}) {
    EXPECT_EQ(cgGetFirstEffectParameter(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_EQ(cgGetNamedEffectParameter(bad, "scale"), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
    EXPECT_EQ(cgGetEffectParameterBySemantic(bad, "DIFFUSE"), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
  }
  EXPECT_EQ(cgGetParameterEffect(nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
}

TEST_F(CgEffectTest, AnEffectParameterSetOnceReachesEveryPassProgram) {
  CGeffect e = effect(kShared);
  ASSERT_TRUE(e);
  CGparameter tint = cgGetNamedEffectParameter(e, "tint"), scale = cgGetNamedEffectParameter(e, "scale");
  cgSetParameter4f(tint, 1, 0, 0.5f, 1);  // before the programs are made
  CGtechnique two = cgGetNamedTechnique(e, "Two");
  ASSERT_TRUE(cgValidateTechnique(two)) << cgGetLastListing(ctx);
  CGpass a = cgGetNamedPass(two, "a"), b = cgGetNamedPass(two, "b");
  CGprogram fa = cgGetPassProgram(a, CG_FRAGMENT_DOMAIN), fb = cgGetPassProgram(b, CG_FRAGMENT_DOMAIN);
  CGprogram va = cgGetPassProgram(a, CG_VERTEX_DOMAIN), vb = cgGetPassProgram(b, CG_VERTEX_DOMAIN);
  ASSERT_TRUE(fa && fb && va && vb);
  EXPECT_NE(va, vb);  // two compile statements, two programs
  EXPECT_EQ(value(named(fa, "tint"), 4), (std::vector<float>{1, 0, 0.5f, 1}));
  EXPECT_EQ(value(named(fb, "tint"), 4), (std::vector<float>{1, 0, 0.5f, 1}));

  // Set again once they exist: both see it. A program's own value stays its own.
  cgSetParameter4f(tint, 0.5f, 1, 0, 1);
  cgSetParameter1f(scale, 4.0f);  // the quad grows over the whole framebuffer
  EXPECT_EQ(value(named(fa, "tint"), 4), (std::vector<float>{0.5f, 1, 0, 1}));
  EXPECT_EQ(value(named(vb, "scale"), 1), (std::vector<float>{4.0f}));
  cgSetParameter4f(named(fa, "tint"), 0, 0, 1, 1);
  EXPECT_EQ(value(tint, 4), (std::vector<float>{0.5f, 1, 0, 1}));
  EXPECT_EQ(value(named(fb, "tint"), 4), (std::vector<float>{0.5f, 1, 0, 1}));
  EXPECT_NO_CG_ERROR();

  // Pass b drawn: fhalf's tint * 0.5 over every pixel, scale 4 reaching its
  // vertex program. Each program declares the effect's globals, decal among
  // them, and a draw needs a texture on every sampler its programs declare.
  const unsigned char texel[4] = {0, 0, 0, 0};
  cgVKSetTextureParameterub(cgGetNamedEffectParameter(e, "decal"), 1, 1, texel);
  cgVKSetParameterPointer(named(vb, "p"), 4, 0, kSmallQuad);
  cgVKSetFramebufferSize(ctx, 4, 4);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  cgVKDrawPrograms(vb, fb, 6, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  std::vector<float> got(64, -1.0f);
  cgVKReadPixels(ctx, got.data());
  const float half[4] = {0.25f, 0.5f, 0, 0.5f};
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(got[size_t(i) * 4 + c], half[c]) << "pixel " << i << " channel " << c;
}

TEST_F(CgEffectTest, ATextureOnAnEffectSamplerReachesThePassProgram) {
  CGeffect e = effect(kShared);
  ASSERT_TRUE(e);
  CGpass pass = cgGetFirstPass(cgGetNamedTechnique(e, "Textured"));
  CGprogram v = cgGetPassProgram(pass, CG_VERTEX_DOMAIN);
  const unsigned char texel[4] = {51, 102, 204, 255};
  cgVKSetTextureParameterub(cgGetNamedEffectParameter(e, "decal"), 1, 1, texel);
  CGprogram f = cgGetPassProgram(pass, CG_FRAGMENT_DOMAIN);  // made after the texture was given
  ASSERT_TRUE(v && f);
  cgVKSetParameterPointer(named(v, "p"), 4, 0, kSmallQuad);
  cgVKSetFramebufferSize(ctx, 4, 4);
  cgVKDrawPrograms(v, f, 6, CG_TRIANGLE);
  EXPECT_NO_CG_ERROR();
  unsigned char got[64] = {};
  cgVKReadPixelsub(ctx, got);
  // scale's default 2 puts the quad over pixels 1 and 2 of each row and column.
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      bool inside = x >= 1 && x <= 2 && y >= 1 && y <= 2;
      for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(got[(y * 4 + x) * 4 + c], inside ? texel[c] : 0, 1) << x << "," << y << " channel " << c;
    }
}

namespace {

constexpr const char* kAnnotated = R"(
float4 tint <
  string UIName = "Tint";
  float UIMin = 0;
  float3 range = float3(0, 0.5, 1);
  int steps = 4;
  bool visible = true;
  int2 grid = int2(3, -2);
> = {1, 1, 1, 1};
float plain = 1;
float4 fmain() : COLOR { return tint * plain; }
technique T <string Script = "Technique=T;"; int version = 2;> {
  pass P <float weight = 0.75; bool enabled = false;> { FragmentProgram = compile fp40 fmain(); }
  pass Q { }
}
)";

template <typename T>
std::vector<T> annotationValues(const T* (*get)(CGannotation, int*), CGannotation a) {
  int n = -1;
  const T* v = get(a, &n);
  return v ? std::vector<T>(v, v + n) : std::vector<T>{};
}

}  // namespace

TEST_F(CgEffectTest, AnnotationsOfParametersTechniquesAndPasses) {
  CGeffect e = effect(kAnnotated);
  ASSERT_TRUE(e);
  CGparameter tint = cgGetNamedEffectParameter(e, "tint");
  ASSERT_TRUE(tint);
  std::vector<std::string> names;
  for (CGannotation a = cgGetFirstParameterAnnotation(tint); a; a = cgGetNextAnnotation(a)) {
    EXPECT_TRUE(cgIsAnnotation(a));
    names.push_back(cgGetAnnotationName(a));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"UIName", "UIMin", "range", "steps", "visible", "grid"}));
  EXPECT_NO_CG_ERROR();

  CGannotation uiName = cgGetNamedParameterAnnotation(tint, "UIName"),
               uiMin = cgGetNamedParameterAnnotation(tint, "UIMin"),
               range = cgGetNamedParameterAnnotation(tint, "range"),
               steps = cgGetNamedParameterAnnotation(tint, "steps"),
               visible = cgGetNamedParameterAnnotation(tint, "visible"),
               grid = cgGetNamedParameterAnnotation(tint, "grid");
  ASSERT_TRUE(uiName && uiMin && range && steps && visible && grid);
  EXPECT_EQ(cgGetAnnotationType(uiName), CG_STRING);
  EXPECT_EQ(cgGetAnnotationType(uiMin), CG_FLOAT);
  EXPECT_EQ(cgGetAnnotationType(range), CG_FLOAT3);
  EXPECT_EQ(cgGetAnnotationType(steps), CG_INT);
  EXPECT_EQ(cgGetAnnotationType(visible), CG_BOOL);
  EXPECT_EQ(cgGetAnnotationType(grid), CG_INT2);
  EXPECT_STREQ(cgGetStringAnnotationValue(uiName), "Tint");
  EXPECT_EQ(annotationValues(cgGetFloatAnnotationValues, uiMin), (std::vector<float>{0.0f}));  // a float, written 0
  EXPECT_EQ(annotationValues(cgGetFloatAnnotationValues, range), (std::vector<float>{0, 0.5f, 1}));
  EXPECT_EQ(annotationValues(cgGetIntAnnotationValues, steps), (std::vector<int>{4}));
  EXPECT_EQ(annotationValues(cgGetBoolAnnotationValues, visible), (std::vector<CGbool>{CG_TRUE}));
  EXPECT_EQ(annotationValues(cgGetIntAnnotationValues, grid), (std::vector<int>{3, -2}));
  EXPECT_NO_CG_ERROR();

  // Another type's getter has nothing.
  int n = -1;
  EXPECT_EQ(cgGetIntAnnotationValues(range, &n), nullptr);
  EXPECT_EQ(n, 0);
  EXPECT_EQ(cgGetFloatAnnotationValues(steps, &n), nullptr);
  EXPECT_EQ(cgGetBoolAnnotationValues(uiName, &n), nullptr);
  EXPECT_EQ(cgGetStringAnnotationValue(uiMin), nullptr);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgGetFloatAnnotationValues(range, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetNamedParameterAnnotation(tint, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetNamedParameterAnnotation(tint, "uiname"), nullptr);  // names keep their case
  EXPECT_EQ(cgGetFirstParameterAnnotation(cgGetNamedEffectParameter(e, "plain")), nullptr);
  EXPECT_NO_CG_ERROR();

  CGtechnique t = cgGetFirstTechnique(e);
  CGannotation script = cgGetFirstTechniqueAnnotation(t);
  ASSERT_TRUE(script);
  EXPECT_STREQ(cgGetAnnotationName(script), "Script");
  EXPECT_STREQ(cgGetStringAnnotationValue(script), "Technique=T;");
  CGannotation version = cgGetNextAnnotation(script);
  EXPECT_EQ(version, cgGetNamedTechniqueAnnotation(t, "version"));
  EXPECT_EQ(annotationValues(cgGetIntAnnotationValues, version), (std::vector<int>{2}));
  EXPECT_EQ(cgGetNextAnnotation(version), nullptr);
  EXPECT_EQ(cgGetNamedTechniqueAnnotation(t, "weight"), nullptr);  // a pass's, not the technique's

  CGpass p = cgGetNamedPass(t, "P"), q = cgGetNamedPass(t, "Q");
  CGannotation weight = cgGetFirstPassAnnotation(p);
  ASSERT_TRUE(weight);
  EXPECT_EQ(annotationValues(cgGetFloatAnnotationValues, weight), (std::vector<float>{0.75f}));
  EXPECT_EQ(annotationValues(cgGetBoolAnnotationValues, cgGetNamedPassAnnotation(p, "enabled")),
            (std::vector<CGbool>{CG_FALSE}));
  EXPECT_EQ(cgGetFirstPassAnnotation(q), nullptr);
  EXPECT_EQ(cgGetNamedPassAnnotation(q, "weight"), nullptr);
  EXPECT_EQ(cgGetFirstEffectAnnotation(e), nullptr);
  EXPECT_EQ(cgGetNamedEffectAnnotation(e, "Script"), nullptr);
  EXPECT_NO_CG_ERROR();

  // A program's parameter has none, even one of the effect's names.
  CGprogram f = cgGetPassProgram(p, CG_FRAGMENT_DOMAIN);
  ASSERT_TRUE(f);
  EXPECT_EQ(cgGetFirstParameterAnnotation(named(f, "tint")), nullptr);
  EXPECT_NO_CG_ERROR();

  cgDestroyEffect(e);
  for (CGannotation bad : {uiName, static_cast<CGannotation>(nullptr)}) {
    EXPECT_FALSE(cgIsAnnotation(bad));
    EXPECT_NO_CG_ERROR();
    EXPECT_EQ(cgGetNextAnnotation(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
    EXPECT_EQ(cgGetAnnotationName(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
    EXPECT_EQ(cgGetAnnotationType(bad), CG_UNKNOWN_TYPE);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
    EXPECT_EQ(cgGetStringAnnotationValue(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
    EXPECT_EQ(cgGetFloatAnnotationValues(bad, &n), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
    EXPECT_EQ(cgGetIntAnnotationValues(bad, &n), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
    EXPECT_EQ(cgGetBoolAnnotationValues(bad, &n), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_ANNOTATION_HANDLE_ERROR);
  }
  EXPECT_EQ(cgGetFirstParameterAnnotation(tint), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetNamedParameterAnnotation(tint, "UIName"), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetFirstTechniqueAnnotation(t), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
  EXPECT_EQ(cgGetNamedTechniqueAnnotation(t, "Script"), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_TECHNIQUE_HANDLE_ERROR);
  EXPECT_EQ(cgGetFirstPassAnnotation(p), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  EXPECT_EQ(cgGetNamedPassAnnotation(p, "weight"), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  EXPECT_EQ(cgGetFirstEffectAnnotation(e), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
  EXPECT_EQ(cgGetNamedEffectAnnotation(e, "x"), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_EFFECT_HANDLE_ERROR);
}

namespace {

// Pass states of each kind, written with literals, enumerants, an index and
// effect parameters; a sampler with its sampler_state.
constexpr const char* kStates = R"(
bool blendOn = true;
float4 blendColour = {0.5, 0.25, 0, 1};
texture decalTexture;
sampler2D decal = sampler_state {
  Texture = <decalTexture>;
  MinFilter = Nearest;
  magFilter = Nearest;
  WrapS = ClampToEdge;
};
void vmain(float4 p : POSITION, out float4 pos : POSITION, out float2 uv : TEXCOORD0) { pos = p; uv = p.xy * 0.5 + 0.5; }
float4 fmain(float2 uv : TEXCOORD0) : COLOR { return tex2D(decal, uv); }
technique T {
  pass P {
    VertexProgram = compile vp40 vmain();
    FragmentProgram = compile fp40 fmain();
    DepthTestEnable = true;
    DepthFunc = LEqual;
    BlendEnable = blendOn;
    BlendFunc = int2(SrcAlpha, OneMinusSrcAlpha);
    BlendColor = blendColour * 2;
    LightPosition[1] = float4(1, 2, 3, 0);
    PointSize = 2.5;
  }
  pass Empty { GeometryProgram = NULL; }
}
)";

}  // namespace

TEST_F(CgEffectTest, StateAssignmentsGiveTheirStatesAndValues) {
  CGeffect e = effect(kStates);
  ASSERT_TRUE(e);
  CGpass p = cgGetFirstPass(cgGetFirstTechnique(e));
  std::vector<std::string> names;
  for (CGstateassignment sa = cgGetFirstStateAssignment(p); sa; sa = cgGetNextStateAssignment(sa)) {
    EXPECT_TRUE(cgIsStateAssignment(sa));
    EXPECT_EQ(cgGetStateAssignmentPass(sa), p);
    names.push_back(cgGetStateName(cgGetStateAssignmentState(sa)));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"VertexProgram", "FragmentProgram", "DepthTestEnable", "DepthFunc",
                                             "BlendEnable", "BlendFunc", "BlendColor", "LightPosition", "PointSize"}));
  EXPECT_NO_CG_ERROR();

  auto sa = [&](const char* name) {
    CGstateassignment a = cgGetNamedStateAssignment(p, name);
    if (!a) ADD_FAILURE() << "no state " << name;
    return a;
  };
  auto floats = [](CGstateassignment a) {
    int n = -1;
    const float* v = cgGetFloatStateAssignmentValues(a, &n);
    return v ? std::vector<float>(v, v + n) : std::vector<float>{};
  };
  auto ints = [](CGstateassignment a) {
    int n = -1;
    const int* v = cgGetIntStateAssignmentValues(a, &n);
    return v ? std::vector<int>(v, v + n) : std::vector<int>{};
  };
  auto bools = [](CGstateassignment a) {
    int n = -1;
    const CGbool* v = cgGetBoolStateAssignmentValues(a, &n);
    return v ? std::vector<CGbool>(v, v + n) : std::vector<CGbool>{};
  };
  // OpenGL's numbers: GL_LEQUAL 0x0203, GL_SRC_ALPHA 0x0302, GL_ONE_MINUS_SRC_ALPHA 0x0303.
  EXPECT_EQ(ints(sa("DepthFunc")), (std::vector<int>{0x0203}));
  EXPECT_EQ(ints(sa("blendfunc")), (std::vector<int>{0x0302, 0x0303}));  // names without case
  EXPECT_EQ(bools(sa("DepthTestEnable")), (std::vector<CGbool>{CG_TRUE}));
  EXPECT_EQ(bools(sa("BlendEnable")), (std::vector<CGbool>{CG_TRUE}));
  EXPECT_EQ(floats(sa("BlendColor")), (std::vector<float>{1, 0.5f, 0, 2}));
  EXPECT_EQ(floats(sa("LightPosition")), (std::vector<float>{1, 2, 3, 0}));
  EXPECT_EQ(cgGetStateAssignmentIndex(sa("LightPosition")), 1);
  EXPECT_EQ(cgGetStateAssignmentIndex(sa("PointSize")), 0);
  EXPECT_EQ(floats(sa("PointSize")), (std::vector<float>{2.5f}));
  EXPECT_EQ(cgGetNamedStateAssignment(p, "CullFace"), nullptr);
  EXPECT_NO_CG_ERROR();

  // The states' types, from the state table; one state per name in the context.
  EXPECT_EQ(cgGetStateType(cgGetStateAssignmentState(sa("DepthFunc"))), CG_INT);
  EXPECT_EQ(cgGetStateType(cgGetStateAssignmentState(sa("BlendFunc"))), CG_INT2);
  EXPECT_EQ(cgGetStateType(cgGetStateAssignmentState(sa("BlendEnable"))), CG_BOOL);
  EXPECT_EQ(cgGetStateType(cgGetStateAssignmentState(sa("BlendColor"))), CG_FLOAT4);
  EXPECT_EQ(cgGetStateType(cgGetStateAssignmentState(sa("VertexProgram"))), CG_PROGRAM_TYPE);
  CGstate depthFunc = cgGetStateAssignmentState(sa("DepthFunc"));
  EXPECT_TRUE(cgIsState(depthFunc));
  EXPECT_EQ(cgGetStateContext(depthFunc), ctx);
  CGeffect again = effect(kStates);
  EXPECT_EQ(cgGetStateAssignmentState(cgGetNamedStateAssignment(cgGetFirstPass(cgGetFirstTechnique(again)), "DepthFunc")),
            depthFunc);
  EXPECT_NO_CG_ERROR();

  // A state written with a parameter follows it.
  cgSetParameter1i(cgGetNamedEffectParameter(e, "blendOn"), 0);
  EXPECT_EQ(bools(sa("BlendEnable")), (std::vector<CGbool>{CG_FALSE}));
  cgSetParameter4f(cgGetNamedEffectParameter(e, "blendColour"), 0.25f, 0, 1, 0.5f);
  EXPECT_EQ(floats(sa("BlendColor")), (std::vector<float>{0.5f, 0, 2, 1}));
  EXPECT_NO_CG_ERROR();

  // Program states give the pass's programs.
  EXPECT_EQ(cgGetProgramStateAssignmentValue(sa("VertexProgram")), cgGetPassProgram(p, CG_VERTEX_DOMAIN));
  EXPECT_EQ(cgGetProgramStateAssignmentValue(sa("FragmentProgram")), cgGetPassProgram(p, CG_FRAGMENT_DOMAIN));
  EXPECT_NE(cgGetProgramStateAssignmentValue(sa("VertexProgram")), nullptr);
  CGstateassignment none = cgGetFirstStateAssignment(cgGetNextPass(p));
  ASSERT_TRUE(none);
  EXPECT_EQ(cgGetProgramStateAssignmentValue(none), nullptr);  // `GeometryProgram = NULL;`
  EXPECT_NO_CG_ERROR();

  // Another type's getter.
  int n = -1;
  EXPECT_EQ(cgGetFloatStateAssignmentValues(sa("DepthFunc"), &n), nullptr);
  EXPECT_EQ(n, 0);
  EXPECT_CG_ERROR(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR);
  EXPECT_EQ(cgGetBoolStateAssignmentValues(sa("BlendColor"), &n), nullptr);
  EXPECT_CG_ERROR(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR);
  EXPECT_EQ(cgGetStringStateAssignmentValue(sa("BlendColor")), nullptr);
  EXPECT_CG_ERROR(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR);
  EXPECT_EQ(cgGetProgramStateAssignmentValue(sa("DepthFunc")), nullptr);
  EXPECT_CG_ERROR(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR);
  EXPECT_EQ(cgGetIntStateAssignmentValues(sa("DepthFunc"), nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetNamedStateAssignment(p, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetSamplerStateAssignmentState(sa("DepthFunc")), nullptr);  // a pass's, not a sampler's
  EXPECT_EQ(cgGetSamplerStateAssignmentParameter(sa("DepthFunc")), nullptr);
  EXPECT_NO_CG_ERROR();

  CGstateassignment stale = sa("DepthFunc");
  cgDestroyEffect(e);
  for (CGstateassignment bad : {stale, static_cast<CGstateassignment>(nullptr)}) {
    EXPECT_FALSE(cgIsStateAssignment(bad));
    EXPECT_EQ(cgGetNextStateAssignment(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR);
    EXPECT_EQ(cgGetStateAssignmentState(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR);
    EXPECT_EQ(cgGetStateAssignmentPass(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR);
    EXPECT_EQ(cgGetStateAssignmentIndex(bad), 0);
    EXPECT_CG_ERROR(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR);
    EXPECT_EQ(cgGetIntStateAssignmentValues(bad, &n), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR);
    EXPECT_EQ(cgGetProgramStateAssignmentValue(bad), nullptr);
    EXPECT_CG_ERROR(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR);
  }
  EXPECT_EQ(cgGetFirstStateAssignment(p), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PASS_HANDLE_ERROR);
  EXPECT_TRUE(cgIsState(depthFunc));  // the context's, used by the other effect
  EXPECT_EQ(cgGetStateName(nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_STATE_HANDLE_ERROR);
  EXPECT_EQ(cgGetStateType(nullptr), CG_UNKNOWN_TYPE);
  EXPECT_CG_ERROR(CG_INVALID_STATE_HANDLE_ERROR);
  cgDestroyContext(ctx);
  EXPECT_FALSE(cgIsState(depthFunc));
}

TEST_F(CgEffectTest, SamplerStatesAreReadAndSetOnTheSampler) {
  CGeffect e = effect(kStates);
  ASSERT_TRUE(e);
  CGparameter decal = cgGetNamedEffectParameter(e, "decal");
  ASSERT_TRUE(decal);
  std::vector<std::string> names;
  for (CGstateassignment sa = cgGetFirstSamplerStateAssignment(decal); sa; sa = cgGetNextStateAssignment(sa)) {
    EXPECT_EQ(cgGetSamplerStateAssignmentParameter(sa), decal);
    EXPECT_EQ(cgGetStateAssignmentPass(sa), nullptr);
    EXPECT_EQ(cgGetStateAssignmentState(sa), nullptr);  // a sampler's: cgGetSamplerStateAssignmentState
    names.push_back(cgGetStateName(cgGetSamplerStateAssignmentState(sa)));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"Texture", "MinFilter", "MagFilter", "WrapS"}));
  CGstateassignment min = cgGetNamedSamplerStateAssignment(decal, "minfilter");
  ASSERT_TRUE(min);
  int n = -1;
  const int* v = cgGetIntStateAssignmentValues(min, &n);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(v[0], 0x2600);  // GL_NEAREST
  v = cgGetIntStateAssignmentValues(cgGetNamedSamplerStateAssignment(decal, "WrapS"), &n);
  ASSERT_EQ(n, 1);
  EXPECT_EQ(v[0], 0x812F);  // GL_CLAMP_TO_EDGE
  CGstateassignment texture = cgGetNamedSamplerStateAssignment(decal, "Texture");
  EXPECT_EQ(cgGetStateType(cgGetSamplerStateAssignmentState(texture)), CG_TEXTURE);
  EXPECT_EQ(cgGetTextureStateAssignmentValue(texture), nullptr);  // texture globals are no parameters
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgGetNamedSamplerStateAssignment(decal, "MipFilter"), nullptr);
  EXPECT_EQ(cgGetFirstSamplerStateAssignment(cgGetNamedEffectParameter(e, "blendOn")), nullptr);
  EXPECT_NO_CG_ERROR();

  // A 2x1 texture drawn over a 4x1 framebuffer: pixel centres at u = 1/8,
  // 3/8, 5/8, 7/8. Linear filtering (the default) blends the texels at the
  // pixels; the sampler's Nearest, once set, shows each texel whole.
  CGpass p = cgGetFirstPass(cgGetFirstTechnique(e));
  CGprogram vp = cgGetPassProgram(p, CG_VERTEX_DOMAIN), fp = cgGetPassProgram(p, CG_FRAGMENT_DOMAIN);
  ASSERT_TRUE(vp && fp);
  const float quad[] = {-1, -1, 0, 1, 1, -1, 0, 1, 1, 1, 0, 1, -1, -1, 0, 1, 1, 1, 0, 1, -1, 1, 0, 1};
  cgVKSetParameterPointer(named(vp, "p"), 4, 0, quad);
  const float texels[8] = {0, 0, 0, 1, 1, 1, 1, 1};
  cgVKSetTextureParameter(decal, 2, 1, texels);
  cgVKSetFramebufferSize(ctx, 4, 1);
  cgVKSetFramebufferFormat(ctx, CG_VK_RGBA32F);
  auto reds = [&] {
    cgVKDrawPrograms(vp, fp, 6, CG_TRIANGLE);
    std::vector<float> got(16, -1.0f);
    cgVKReadPixels(ctx, got.data());
    return std::vector<float>{got[0], got[4], got[8], got[12]};
  };
  // Repeating (the default), u = 1/8 is a quarter of the way from texel
  // 0's centre (1/4) back to texel 1's (-1/4): 0.25; u = 3/8 a quarter of the
  // way on to texel 1's (3/4): 0.25; and the other half alike, 0.75.
  std::vector<float> linear = reds();
  EXPECT_NO_CG_ERROR();
  const float expectLinear[4] = {0.25f, 0.25f, 0.75f, 0.75f};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(linear[size_t(i)], expectLinear[i], 1e-2) << "pixel " << i;
  cgSetSamplerState(decal);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(reds(), (std::vector<float>{0, 0, 1, 1}));
  EXPECT_NO_CG_ERROR();

  cgSetSamplerState(cgGetNamedEffectParameter(e, "blendOn"));
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_TYPE_ERROR);
  cgSetSamplerState(nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetFirstSamplerStateAssignment(nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetNamedSamplerStateAssignment(decal, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}

// The Cg Tutorial's bump-mapping effect from the Toolkit: five techniques of
// one pass each, for five generations of NVIDIA's profiles; every one
// compiles for Vulkan, as the profiles map onto cgvk's.
TEST_F(CgEffectTest, ToolkitBumpDemoValidatesEveryTechnique) {
  std::string file = toolkitExample("OpenGL/advanced/cgfx_bumpdemo/bumpdemo.cgfx");
  if (file.empty()) GTEST_SKIP() << "the Cg Toolkit examples are not present";
  CGeffect e = cgCreateEffectFromFile(ctx, file.c_str(), nullptr);
  ASSERT_TRUE(e) << cgGetLastListing(ctx);
  std::vector<std::string> names;
  for (CGtechnique t = cgGetFirstTechnique(e); t; t = cgGetNextTechnique(t)) {
    names.push_back(cgGetTechniqueName(t));
    EXPECT_TRUE(cgValidateTechnique(t)) << names.back() << "\n" << cgGetLastListing(ctx);
    CGpass pass = cgGetFirstPass(t);
    ASSERT_TRUE(pass);
    EXPECT_STREQ(cgGetPassName(pass), "");  // the passes have no names
    EXPECT_EQ(cgGetNextPass(pass), nullptr);
    EXPECT_TRUE(cgGetPassProgram(pass, CG_VERTEX_DOMAIN));
    EXPECT_TRUE(cgGetPassProgram(pass, CG_FRAGMENT_DOMAIN));
  }
  EXPECT_EQ(names, (std::vector<std::string>{"bumpdemo_glsl", "bumpdemo_nv40", "bumpdemo_nv30", "bumpdemo_arb",
                                             "bumpdemo_nv20"}));
  EXPECT_NO_CG_ERROR();

  // Its parameters, with the semantic, defaults and annotations it writes.
  EXPECT_EQ(cgGetEffectParameterBySemantic(e, "MODELVIEWPROJECTION"), cgGetNamedEffectParameter(e, "ModelViewProj"));
  CGparameter ambient = cgGetNamedEffectParameter(e, "Ambient"), diffuse = cgGetNamedEffectParameter(e, "DiffuseMaterial");
  ASSERT_TRUE(ambient && diffuse);
  EXPECT_EQ(value(ambient, 1), (std::vector<float>{0.3f}));
  EXPECT_EQ(value(diffuse, 3), (std::vector<float>{0.9f, 0.6f, 0.3f}));
  EXPECT_STREQ(cgGetStringAnnotationValue(cgGetNamedParameterAnnotation(ambient, "type")), "ambient");
  EXPECT_EQ(annotationValues(cgGetFloatAnnotationValues, cgGetNamedParameterAnnotation(ambient, "maxValue")),
            (std::vector<float>{1.0f}));
  EXPECT_EQ(annotationValues(cgGetFloatAnnotationValues, cgGetNamedParameterAnnotation(diffuse, "maxValue")),
            (std::vector<float>{1, 1, 1}));
  EXPECT_EQ(cgGetParameterType(cgGetNamedEffectParameter(e, "normalizeCube")), CG_SAMPLERCUBE);
  EXPECT_NO_CG_ERROR();
}
