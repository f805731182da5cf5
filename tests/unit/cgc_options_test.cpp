// cgc's command line: every option's spelling, the exit-status classes of
// bad command lines, profiles and -po.
#include <gtest/gtest.h>

#include "cgc_args/cgc_options.h"

namespace cgvk::cgc {
namespace {

Options parse(std::vector<std::string> args) {
  std::string error;
  auto o = parseCommandLine(args, &error);
  EXPECT_TRUE(o.has_value()) << error;
  return o.value_or(Options{});
}

std::string parseError(std::vector<std::string> args) {
  std::string error;
  auto o = parseCommandLine(args, &error);
  EXPECT_FALSE(o.has_value());
  return error;
}

TEST(CgcOptions, DefaultsFollowCgc) {
  Options o = parse({"a.cg"});
  EXPECT_EQ(o.input, "a.cg");
  EXPECT_EQ(o.entry, "main");
  EXPECT_EQ(o.profileName, "spirvv");
  EXPECT_EQ(o.optimizationLevel, 1);
  EXPECT_EQ(o.diagnosticFormat, DiagnosticFormat::Cgc);
  EXPECT_FALSE(o.preprocessOnly || o.quiet || o.noCode || o.noEntry || o.strict || o.noWarnings ||
               o.warningsAsErrors || o.fastMath || o.deps.any());
}

TEST(CgcOptions, SeparateArguments) {
  Options o = parse({"-profile", "glslf", "-entry", "C6E3v_keyFrame", "-o", "out.glsl", "-l", "list.txt", "-reflect",
                     "r.json", "in.cg"});
  EXPECT_EQ(o.profileName, "glslf");
  EXPECT_EQ(o.entry, "C6E3v_keyFrame");
  EXPECT_EQ(o.output, "out.glsl");
  EXPECT_EQ(o.listing, "list.txt");
  EXPECT_EQ(o.reflect, "r.json");
  EXPECT_EQ(o.input, "in.cg");
}

TEST(CgcOptions, DefinesJoinedAndSeparateInOrder) {
  Options o = parse({"-DA", "-D", "B=2", "-DC=", "-UA", "-U", "D", "-DE=x=y", "f.cg"});
  ASSERT_EQ(o.defines.size(), 6u);
  EXPECT_EQ(o.defines[0].name, "A");
  EXPECT_EQ(o.defines[0].value, "1");
  EXPECT_EQ(o.defines[1].name, "B");
  EXPECT_EQ(o.defines[1].value, "2");
  EXPECT_EQ(o.defines[2].name, "C");
  EXPECT_EQ(o.defines[2].value, "");
  EXPECT_TRUE(o.defines[3].undefine);
  EXPECT_EQ(o.defines[3].name, "A");
  EXPECT_TRUE(o.defines[4].undefine);
  EXPECT_EQ(o.defines[4].name, "D");
  EXPECT_EQ(o.defines[5].value, "x=y");
  EXPECT_NE(parseError({"-D1X", "f.cg"}).find("not a macro name"), std::string::npos);
  EXPECT_NE(parseError({"-D=3", "f.cg"}).find("not a macro name"), std::string::npos);
  EXPECT_NE(parseError({"-Ua-b", "f.cg"}).find("not a macro name"), std::string::npos);
}

TEST(CgcOptions, IncludeDirs) {
  Options o = parse({"-Iinc", "-I", "other dir", "f.cg"});
  EXPECT_EQ(o.includeDirs, (std::vector<std::string>{"inc", "other dir"}));
}

TEST(CgcOptions, OptimizationLevels) {
  for (int level = 0; level <= 3; ++level)
    EXPECT_EQ(parse({"-O" + std::to_string(level), "f.cg"}).optimizationLevel, level);
  EXPECT_NE(parseError({"-O4", "f.cg"}).find("-O0, -O1, -O2, -O3"), std::string::npos);
  EXPECT_NE(parseError({"-O12", "f.cg"}).find("-O0"), std::string::npos);
  EXPECT_NE(parseError({"-O", "f.cg"}).find("needs a value"), std::string::npos);
}

TEST(CgcOptions, Flags) {
  Options o = parse({"-quiet", "-nocode", "-noentry", "-strict", "-nowarn", "-Werror", "-fastmath", "f.cg"});
  EXPECT_TRUE(o.quiet && o.noCode && o.noEntry && o.strict && o.noWarnings && o.warningsAsErrors && o.fastMath);
  EXPECT_TRUE(parse({"-q", "f.cg"}).quiet);
  EXPECT_FALSE(parse({"-fastmath", "-nofastmath", "f.cg"}).fastMath);
  Options e = parse({"-E", "-P", "f.cg"});
  EXPECT_TRUE(e.preprocessOnly && e.noLineMarkers);
}

TEST(CgcOptions, NowarnListAcceptsBothSpellings) {
  Options o = parse({"-nowarn=7011,C7012,,c7013", "f.cg"});
  EXPECT_EQ(o.noWarnCodes, (std::vector<std::string>{"C7011", "C7012", "C7013"}));
  EXPECT_FALSE(o.noWarnings);
  EXPECT_NE(parseError({"-nowarn=abc", "f.cg"}).find("not a warning number"), std::string::npos);
  EXPECT_NE(parseError({"-nowarn=", "f.cg"}).find("needs a value"), std::string::npos);
}

TEST(CgcOptions, DiagnosticFormats) {
  EXPECT_EQ(parse({"-fdiagnostics-format=clang", "f.cg"}).diagnosticFormat, DiagnosticFormat::Clang);
  EXPECT_EQ(parse({"-fdiagnostics-format=json", "f.cg"}).diagnosticFormat, DiagnosticFormat::Json);
  EXPECT_EQ(parse({"-fdiagnostics-format=cgc", "f.cg"}).diagnosticFormat, DiagnosticFormat::Cgc);
  EXPECT_NE(parseError({"-fdiagnostics-format=xml", "f.cg"}).find("cgc, clang or json"), std::string::npos);
}

TEST(CgcOptions, ProfileOptionsAccumulate) {
  Options o = parse({"-po", "version=330", "-profileopts", "target-env=vulkan1.1,sm=50", "f.cg"});
  EXPECT_EQ(o.profileOptions, (std::vector<std::string>{"version=330", "target-env=vulkan1.1", "sm=50"}));
}

TEST(CgcOptions, DependencyFlagsFollowGcc) {
  Options m = parse({"-M", "f.cg"});
  EXPECT_TRUE(m.deps.only && !m.deps.skipSystem);
  Options mm = parse({"-MM", "f.cg"});
  EXPECT_TRUE(mm.deps.only && mm.deps.skipSystem);
  Options md = parse({"-MD", "-MP", "-MF", "f.d", "-MT", "a b", "-MQ", "c $d", "f.cg"});
  EXPECT_TRUE(md.deps.alongside && md.deps.phonyTargets && !md.deps.skipSystem);
  EXPECT_EQ(md.deps.file, "f.d");
  EXPECT_EQ(md.deps.targets, (std::vector<std::string>{"a b", "c\\ $$d"}));
  Options mmd = parse({"-MMD", "-MFx.d", "-MTt", "f.cg"});
  EXPECT_TRUE(mmd.deps.alongside && mmd.deps.skipSystem);
  EXPECT_EQ(mmd.deps.file, "x.d");
  EXPECT_EQ(mmd.deps.targets, (std::vector<std::string>{"t"}));
  EXPECT_NE(parseError({"-M", "-MD", "f.cg"}).find("pick one"), std::string::npos);
  EXPECT_NE(parseError({"-MF", "x.d", "f.cg"}).find("need -M"), std::string::npos);
}

TEST(CgcOptions, QuoteForMakeIsGccs) {
  EXPECT_EQ(quoteForMake("plain.spv"), "plain.spv");
  EXPECT_EQ(quoteForMake("a b"), "a\\ b");
  EXPECT_EQ(quoteForMake("$x#y"), "$$x\\#y");
  EXPECT_EQ(quoteForMake("dir\\ x"), "dir\\\\\\ x");  // backslash before a blank doubled, blank escaped
}

TEST(CgcOptions, StdinAndHelpNeedNoFile) {
  EXPECT_EQ(parse({"-"}).input, "-");
  EXPECT_TRUE(parse({"-h"}).help);
  EXPECT_TRUE(parse({"-help"}).help);
  EXPECT_TRUE(parse({"--help"}).help);
  EXPECT_TRUE(parse({"-v"}).version);
  EXPECT_TRUE(parse({"--version"}).version);
}

TEST(CgcOptions, MalformedCommandLines) {
  EXPECT_NE(parseError({}).find("no input file"), std::string::npos);
  EXPECT_NE(parseError({"a.cg", "b.cg"}).find("more than one input file"), std::string::npos);
  EXPECT_NE(parseError({"-frobnicate", "a.cg"}).find("unknown option '-frobnicate'"), std::string::npos);
  EXPECT_NE(parseError({"a.cg", "-entry"}).find("'-entry' needs an argument"), std::string::npos);
  EXPECT_NE(parseError({"a.cg", "-D"}).find("needs an argument"), std::string::npos);
  EXPECT_NE(parseError({"-P", "a.cg"}).find("only with -E"), std::string::npos);
  EXPECT_NE(parseError({"", "a.cg"}).find("empty argument"), std::string::npos);
  // An exact option is not read as a shorter one with a joined value.
  EXPECT_NE(parseError({"-MDX", "a.cg"}).find("unknown option"), std::string::npos);
}

TEST(CgcOptions, HelpListsEveryOptionAndProfile) {
  std::string help = helpText();
  for (const char* opt : {"-profile", "-entry", "-o ", "-l ", "-reflect", "-D", "-U", "-I", "-E ", "-P ", "-O",
                          "-po", "-profileopts", "-quiet", "-q ", "-nocode", "-noentry", "-strict", "-nowarn ",
                          "-nowarn=", "-Werror", "-fastmath", "-nofastmath", "-fdiagnostics-format=", "-M ", "-MM ",
                          "-MD ", "-MMD", "-MP", "-MF", "-MT", "-MQ", "-v ", "--version", "-h ", "-help"})
    EXPECT_NE(help.find(std::string("\n  ") + opt), std::string::npos) << opt;
  for (const char* p : {"spirvv", "spirvf", "spirvg", "spirvtc", "spirvte", "glslv", "glslf", "glslg", "glsltc",
                        "glslte", "hlslv", "hlslf", "mslv", "mslf"})
    EXPECT_NE(help.find(std::string("\n  ") + p + " "), std::string::npos) << p;
}

// ---- Profiles and -po.

Target resolve(std::vector<std::string> args, TargetError expect = TargetError::None, std::string* error = nullptr) {
  args.push_back("f.cg");
  Options o = parse(args);
  Target t;
  std::string e;
  EXPECT_EQ(resolveTarget(o, &t, &e), expect) << e;
  if (error) *error = e;
  return t;
}

TEST(CgcProfiles, EachProfileHasItsLanguageAndStage) {
  struct Case {
    const char* name;
    Language language;
    Stage stage;
  };
  for (Case c : {Case{"spirvv", Language::Spirv, Stage::Vertex}, {"spirvf", Language::Spirv, Stage::Fragment},
                 {"glslv", Language::Glsl, Stage::Vertex}, {"glslf", Language::Glsl, Stage::Fragment},
                 {"hlslv", Language::Hlsl, Stage::Vertex}, {"hlslf", Language::Hlsl, Stage::Fragment},
                 {"mslv", Language::Msl, Stage::Vertex}, {"mslf", Language::Msl, Stage::Fragment},
                 {"spirvg", Language::Spirv, Stage::Geometry}, {"glslg", Language::Glsl, Stage::Geometry},
                 {"spirvtc", Language::Spirv, Stage::TessControl}, {"spirvte", Language::Spirv, Stage::TessEval},
                 {"glsltc", Language::Glsl, Stage::TessControl}, {"glslte", Language::Glsl, Stage::TessEval}}) {
    Target t = resolve({"-profile", c.name});
    ASSERT_NE(t.profile, nullptr) << c.name;
    EXPECT_EQ(t.profile->language, c.language) << c.name;
    EXPECT_EQ(t.profile->stage, c.stage) << c.name;
  }
}

TEST(CgcProfiles, NvidiaProfilesAreRefusedWithTheList) {
  for (const char* name : {"arbvp1", "vp40", "fp40", "gp4vp", "vs_3_0", "ps_3_0", "gp4gp", "gp5gp", "gs_4_0", "gp5tcp"}) {
    std::string e;
    resolve({"-profile", name}, TargetError::UnknownProfile, &e);
    EXPECT_NE(e.find(std::string("'") + name + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("NVIDIA's hardware profiles"), std::string::npos) << e;
    EXPECT_NE(e.find("spirvv, spirvf, spirvg, spirvtc, spirvte, glslv, glslf, glslg, glsltc, glslte, hlslv, hlslf, "
                     "mslv, mslf"),
              std::string::npos)
        << e;
  }
  std::string e;
  resolve({"-profile", "vp40"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("for vertex programs use spirvv"), std::string::npos) << e;
  resolve({"-profile", "ps_3_0"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("for fragment programs use spirvf"), std::string::npos) << e;
  resolve({"-profile", "gp4gp"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("for geometry programs use spirvg or glslg"), std::string::npos) << e;
  resolve({"-profile", "gp5tcp"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("for tessellation control programs use spirvtc or glsltc"), std::string::npos) << e;
  resolve({"-profile", "gp5tep"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("for tessellation evaluation programs use spirvte or glslte"), std::string::npos) << e;
  resolve({"-profile", "SPIRVV"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("unknown profile 'SPIRVV'"), std::string::npos) << e;
}

// Geometry names SPIRV-Cross 2021.01 cannot write: said so, with the profiles that can.
TEST(CgcProfiles, UnavailableGeometryProfilesSayWhy) {
  std::string e;
  resolve({"-profile", "hlslg"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("writes no HLSL geometry shaders"), std::string::npos) << e;
  EXPECT_NE(e.find("use spirvg or glslg"), std::string::npos) << e;
  resolve({"-profile", "mslg"}, TargetError::UnknownProfile, &e);
  EXPECT_NE(e.find("Metal has no geometry stage"), std::string::npos) << e;
}

// gp4gp's and gp5gp's -po options: Vertices=N (1..1024), Invocations=N
// (1..32) and the primitive words, for geometry profiles only.
TEST(CgcProfiles, GeometryOptions) {
  Target t = resolve({"-profile", "spirvg", "-po", "Vertices=12,Invocations=4,LINE_ADJ,POINT_OUT"});
  EXPECT_EQ(t.geometryVertices, 12u);
  EXPECT_EQ(t.geometryInvocations, 4u);
  ASSERT_TRUE(t.geometryInput.has_value());
  EXPECT_EQ(*t.geometryInput, InputPrimitive::LineAdj);
  ASSERT_TRUE(t.geometryOutput.has_value());
  EXPECT_EQ(*t.geometryOutput, OutputPrimitive::Point);
  CompileOptions c = compileOptions(parse({"-profile", "spirvg", "-po", "Vertices=12", "x.cg"}),
                                    resolve({"-profile", "spirvg", "-po", "Vertices=12"}));
  EXPECT_EQ(c.stage, Stage::Geometry);
  EXPECT_EQ(c.geometryVertices, 12u);
  Target d = resolve({"-profile", "glslg"});
  EXPECT_EQ(d.geometryVertices, 0u);  // counted from the program
  EXPECT_EQ(d.geometryInvocations, 1u);
  EXPECT_FALSE(d.geometryInput.has_value());
  std::string e;
  for (const char* bad : {"Vertices=0", "Vertices=1025", "Vertices=x", "Invocations=0", "Invocations=33"}) {
    resolve({"-profile", "spirvg", "-po", bad}, TargetError::BadProfileOption, &e);
    EXPECT_FALSE(e.empty()) << bad;
  }
  resolve({"-profile", "spirvv", "-po", "Vertices=3"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("applies only to geometry and tessellation control profiles"), std::string::npos) << e;
  resolve({"-profile", "glslf", "-po", "TRIANGLE"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("applies only to geometry profiles"), std::string::npos) << e;
}

TEST(CgcProfiles, Defaults) {
  Target g = resolve({"-profile", "glslv"});
  EXPECT_EQ(g.cross.target, spirv_tools::CrossTarget::Glsl);
  EXPECT_EQ(g.cross.glslVersion, 450u);
  EXPECT_FALSE(g.cross.glslEs);
  EXPECT_EQ(g.env, spirv_tools::TargetEnv::Vulkan1_0);
  Target h = resolve({"-profile", "hlslf"});
  EXPECT_EQ(h.cross.target, spirv_tools::CrossTarget::Hlsl);
  EXPECT_EQ(h.cross.hlslShaderModel, 50u);
  Target m = resolve({"-profile", "mslv"});
  EXPECT_EQ(m.cross.target, spirv_tools::CrossTarget::Msl);
  EXPECT_EQ(m.cross.mslMajor, 2u);
  EXPECT_EQ(m.cross.mslMinor, 0u);
}

TEST(CgcProfiles, GlslVersions) {
  Target t = resolve({"-profile", "glslv", "-po", "version=330"});
  EXPECT_EQ(t.cross.glslVersion, 330u);
  EXPECT_FALSE(t.cross.glslEs);
  t = resolve({"-profile", "glslf", "-po", "version=300es"});
  EXPECT_EQ(t.cross.glslVersion, 300u);
  EXPECT_TRUE(t.cross.glslEs);
  t = resolve({"-profile", "glslf", "-po", "version=310es"});
  EXPECT_EQ(t.cross.glslVersion, 310u);
  t = resolve({"-profile", "glslv", "-po", "version=100"});
  EXPECT_TRUE(t.cross.glslEs);  // GLSL 1.00 exists only as ES
  std::string e;
  for (const char* bad : {"version=331", "version=300", "version=450es", "version=", "version=abc"}) {
    resolve({"-profile", "glslv", "-po", bad}, TargetError::BadProfileOption, &e);
    EXPECT_FALSE(e.empty()) << bad;
  }
}

TEST(CgcProfiles, HlslShaderModelsAndMetalVersions) {
  EXPECT_EQ(resolve({"-profile", "hlslv", "-po", "sm=40"}).cross.hlslShaderModel, 40u);
  EXPECT_EQ(resolve({"-profile", "hlslv", "-po", "version=5.1"}).cross.hlslShaderModel, 51u);
  EXPECT_EQ(resolve({"-profile", "hlslv", "-po", "shadermodel=6_0"}).cross.hlslShaderModel, 60u);
  std::string e;
  resolve({"-profile", "hlslv", "-po", "sm=45"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("shader models"), std::string::npos) << e;
  resolve({"-profile", "glslv", "-po", "sm=50"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("only to hlslv and hlslf"), std::string::npos) << e;
  Target m = resolve({"-profile", "mslf", "-po", "version=2.1"});
  EXPECT_EQ(m.cross.mslMajor, 2u);
  EXPECT_EQ(m.cross.mslMinor, 1u);
  resolve({"-profile", "mslf", "-po", "version=3.0"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("Metal versions"), std::string::npos) << e;
}

TEST(CgcProfiles, TargetEnvAndUnknownKeys) {
  EXPECT_EQ(resolve({"-po", "target-env=vulkan1.2"}).env, spirv_tools::TargetEnv::Vulkan1_2);
  EXPECT_EQ(resolve({"-profile", "glslv", "-po", "target-env=vulkan1.3,version=310es"}).env, spirv_tools::TargetEnv::Vulkan1_3);
  std::string e;
  resolve({"-po", "target-env=opengl"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("vulkan1.0"), std::string::npos) << e;
  resolve({"-po", "version=450"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("target-env"), std::string::npos) << e;
  resolve({"-po", "NumTemps=32"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("unknown profile option 'NumTemps=32'"), std::string::npos) << e;
  resolve({"-po", "target-env"}, TargetError::BadProfileOption, &e);
  EXPECT_NE(e.find("needs a value"), std::string::npos) << e;
}

TEST(CgcProfiles, CompileOptionsCarryTheCommandLine) {
  Options o = parse({"-profile", "glslf", "-entry", "frag", "-DX=2", "-Iinc", "-O3", "-nowarn", "-Werror", "f.cg"});
  Target t;
  std::string e;
  ASSERT_EQ(resolveTarget(o, &t, &e), TargetError::None);
  CompileOptions c = compileOptions(o, t);
  EXPECT_EQ(c.entry, "frag");
  EXPECT_EQ(c.stage, Stage::Fragment);
  ASSERT_EQ(c.defines.size(), 1u);
  EXPECT_EQ(c.defines[0].value, "2");
  EXPECT_EQ(c.includeDirs, (std::vector<std::string>{"inc"}));
  EXPECT_EQ(c.optimizationLevel, 3);
  EXPECT_TRUE(c.noWarnings);
  EXPECT_FALSE(c.warningsAsErrors);  // the driver applies -Werror after -nowarn=
  EXPECT_EQ(c.targetEnv, "vulkan1.0");
  EXPECT_FALSE(c.noEntry);
  Options env = parse({"-noentry", "-po", "target-env=vulkan1.2", "f.cg"});
  ASSERT_EQ(resolveTarget(env, &t, &e), TargetError::None);
  CompileOptions ce = compileOptions(env, t);
  EXPECT_EQ(ce.targetEnv, "vulkan1.2");
  EXPECT_TRUE(ce.noEntry);
}

}  // namespace
}  // namespace cgvk::cgc
