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
}
