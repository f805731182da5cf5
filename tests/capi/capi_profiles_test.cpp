// Every profile cgc accepts through the Cg API: NVIDIA's enumerant values
// for NVIDIA's names (from the Cg Toolkit 3.1 headers' CGprofile), each
// profile's domain, and CG_COMPILED_PROGRAM in the profile's language, the
// GLSL checked by glslang. NVIDIA's OpenGL assembly profiles compile as the
// GLSL profile of their stage.
#include <string>

#include "capi/capi_support.h"
#include "support/process.h"

using namespace cgvk::test;

namespace {

struct NvidiaValue {
  const char* name;
  int value;
  CGdomain domain;
};
// The Cg Toolkit 3.1's linux/include/Cg/cg.h, CGprofile.
constexpr NvidiaValue kNvidia[] = {
    {"vp20", 6146, CG_VERTEX_DOMAIN},    {"fp20", 6147, CG_FRAGMENT_DOMAIN},  {"vp30", 6148, CG_VERTEX_DOMAIN},
    {"fp30", 6149, CG_FRAGMENT_DOMAIN},  {"arbvp1", 6150, CG_VERTEX_DOMAIN},  {"fp40", 6151, CG_FRAGMENT_DOMAIN},
    {"arbfp1", 7000, CG_FRAGMENT_DOMAIN}, {"vp40", 7001, CG_VERTEX_DOMAIN},   {"glslv", 7007, CG_VERTEX_DOMAIN},
    {"glslf", 7008, CG_FRAGMENT_DOMAIN}, {"glslg", 7016, CG_GEOMETRY_DOMAIN}, {"gp4fp", 7010, CG_FRAGMENT_DOMAIN},
    {"gp4vp", 7011, CG_VERTEX_DOMAIN},   {"gp4gp", 7012, CG_GEOMETRY_DOMAIN}, {"gp5fp", 7017, CG_FRAGMENT_DOMAIN},
    {"gp5vp", 7018, CG_VERTEX_DOMAIN},   {"gp5gp", 7019, CG_GEOMETRY_DOMAIN}, {"gp5tcp", 7020, CG_TESSELLATION_CONTROL_DOMAIN},
    {"gp5tep", 7021, CG_TESSELLATION_EVALUATION_DOMAIN}, {"hlslv", 6158, CG_VERTEX_DOMAIN},
    {"hlslf", 6166, CG_FRAGMENT_DOMAIN},
};

CGprogram seedAs(CGcontext ctx, const char* file, const char* entry, const char* profile) {
  return cgCreateProgramFromFile(ctx, CG_SOURCE, seedPath(file).c_str(), cgGetProfile(profile), entry, nullptr);
}

}  // namespace

TEST_F(CgTest, NvidiasProfileNamesHaveNvidiasValues) {
  for (const NvidiaValue& v : kNvidia) {
    SCOPED_TRACE(v.name);
    EXPECT_EQ(int(cgGetProfile(v.name)), v.value);
    EXPECT_TRUE(cgIsProfileSupported(CGprofile(v.value)));
    EXPECT_EQ(cgGetProfileDomain(CGprofile(v.value)), v.domain);
  }
  // gp4's old names share its values; the string is the new name.
  EXPECT_EQ(cgGetProfile("gpu_fp"), CG_PROFILE_GP4FP);
  EXPECT_STREQ(cgGetProfileString(CGprofile(7010)), "gp4fp");
  EXPECT_STREQ(cgGetProfileString(CGprofile(6150)), "arbvp1");
  // Direct3D's assembly profiles are not cgvk's.
  EXPECT_EQ(cgGetProfile("vs_3_0"), CG_PROFILE_UNKNOWN);
  EXPECT_EQ(cgGetProfile("ps_2_0"), CG_PROFILE_UNKNOWN);
  for (const char* own : {"glsltc", "glslte", "mslv", "mslf"}) {
    SCOPED_TRACE(own);
    EXPECT_NE(cgGetProfile(own), CG_PROFILE_UNKNOWN);
    EXPECT_STREQ(cgGetProfileString(cgGetProfile(own)), own);
  }
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgTest, GlslProfilesGiveGlslThatGlslangAccepts) {
  struct Case {
    const char* profile;
    const char* file;
    const char* entry;
    const char* stage;
  };
  for (const Case& c : {Case{"glslv", "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "vert"},
                        Case{"arbvp1", "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "vert"},
                        Case{"vp40", "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "vert"},
                        Case{"gp4vp", "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "vert"},
                        Case{"glslf", "textured.cg", "texturedLit", "frag"},
                        Case{"arbfp1", "textured.cg", "texturedLit", "frag"},
                        Case{"fp40", "textured.cg", "texturedLit", "frag"}}) {
    SCOPED_TRACE(c.profile);
    CGprogram p = seedAs(ctx, c.file, c.entry, c.profile);
    ASSERT_TRUE(p) << cgGetLastListing(ctx);
    EXPECT_STREQ(cgGetProgramString(p, CG_PROGRAM_PROFILE), c.profile);
    EXPECT_EQ(cgGetProgramProfile(p), cgGetProfile(c.profile));
    const std::string text = cgGetProgramString(p, CG_COMPILED_PROGRAM);
    EXPECT_EQ(text.rfind("#version ", 0), 0u) << text;
    EXPECT_NE(text.find("void main()"), std::string::npos) << text;
    EXPECT_EQ(text.find("OpEntryPoint"), std::string::npos);
    // The listing header as cgc writes it, in GLSL's comments.
    EXPECT_NE(text.find("//var "), std::string::npos) << text;
    std::string log;
    EXPECT_FALSE(glslang(text, c.stage, std::string("-G --aml --amb -S ") + c.stage, &log).empty()) << log << text;
    // The parameters are the program's, whatever the profile.
    EXPECT_TRUE(cgGetFirstParameter(p, CG_PROGRAM));
  }
  CGprogram v = seedAs(ctx, "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "glslv");
  ASSERT_TRUE(v);
  EXPECT_EQ(cgGetParameterType(cgGetNamedParameter(v, "modelViewProj")), CG_FLOAT4x4);
  EXPECT_EQ(cgGetParameterType(cgGetNamedParameter(v, "light.lightColor")), CG_FLOAT4);
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgTest, GeometryGlslProfiles) {
  constexpr const char* kGeometry = R"(
TRIANGLE void main(AttribArray<float4> position : POSITION) {
  for (int i = 0; i < 3; ++i) emitVertex(position[i] : POSITION);
}
)";
  for (const char* profile : {"glslg", "gp4gp"}) {
    SCOPED_TRACE(profile);
    CGprogram g = cgCreateProgram(ctx, CG_SOURCE, kGeometry, cgGetProfile(profile), "main", nullptr);
    ASSERT_TRUE(g) << cgGetLastListing(ctx);
    EXPECT_EQ(cgGetProgramDomain(g), CG_GEOMETRY_DOMAIN);
    const std::string text = cgGetProgramString(g, CG_COMPILED_PROGRAM);
    EXPECT_NE(text.find("layout(triangles) in;"), std::string::npos) << text;
    std::string log;
    EXPECT_FALSE(glslang(text, "geom", "-G --aml --amb -S geom", &log).empty()) << log << text;
  }
}

TEST_F(CgTest, HlslAndMslProfilesGiveTheirLanguages) {
  CGprogram hv = seedAs(ctx, "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "hlslv");
  CGprogram hf = seedAs(ctx, "textured.cg", "texturedLit", "hlslf");
  CGprogram mv = seedAs(ctx, "C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame", "mslv");
  CGprogram mf = seedAs(ctx, "textured.cg", "texturedLit", "mslf");
  ASSERT_TRUE(hv && hf && mv && mf) << cgGetLastListing(ctx);
  const std::string hlslV = cgGetProgramString(hv, CG_COMPILED_PROGRAM);
  // HLSL keeps the entry's name and Cg's semantics.
  EXPECT_NE(hlslV.find("C6E4v_litKeyFrame("), std::string::npos) << hlslV;
  EXPECT_NE(hlslV.find(": TEXCOORD1"), std::string::npos) << hlslV;
  std::string log;
  EXPECT_FALSE(glslang(hlslV, "hlsl", "-V -D -e C6E4v_litKeyFrame -S vert", &log).empty()) << log << hlslV;
  const std::string hlslF = cgGetProgramString(hf, CG_COMPILED_PROGRAM);
  EXPECT_FALSE(glslang(hlslF, "hlsl", "-V -D -e texturedLit -S frag", &log).empty()) << log << hlslF;
  for (CGprogram m : {mv, mf}) {
    const std::string msl = cgGetProgramString(m, CG_COMPILED_PROGRAM);
    EXPECT_NE(msl.find("#include <metal_stdlib>"), std::string::npos) << msl;
    EXPECT_NE(msl.find(cgGetProgramString(m, CG_PROGRAM_ENTRY) + std::string("(")), std::string::npos) << msl;
  }
  // A profile's language lacks a stage: cgc's reason.
  EXPECT_EQ(cgGetProfile("hlslg"), CG_PROFILE_UNKNOWN);
  EXPECT_NO_CG_ERROR();
}
