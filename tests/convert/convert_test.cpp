// The converter (runtime/convert/, cgvk-convert) and the interface rewrite
// under it (spirv_tools::makePrivate, crossCompileForHost): the program's
// uniforms and unfed inputs made private and set in main's prologue, the
// host's names and locations, the preset's keys, and a clear error for
// what a host cannot hold. The expected text is libretro's slang
// specification and RetroArch's GLSL driver's names, written out by hand;
// every GLSL written here also goes through glslangValidator.
#include <gtest/gtest.h>
#include <spirv/unified1/spirv.hpp>

#include <filesystem>
#include <regex>

#include "cgvk/compiler.h"
#include "convert/convert.h"
#include "spirv_tools/spirv_tools.h"
#include "support/files.h"
#include "support/process.h"

namespace cgvk {
namespace {

using test::TempDir;

CompileResult compileCase(const std::string& file, Stage stage) {
  CompileOptions o;
  o.entry = stage == Stage::Vertex ? "main_vertex" : "main_fragment";
  o.stage = stage;
  o.defines.push_back({"PARAMETER_UNIFORM", "1"});
  CompileResult r = compileFile(test::sourcePath("tests/convert/cases/" + file), o);
  EXPECT_TRUE(r.ok()) << renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
  return r;
}

// The module-scope variables of a storage class.
std::vector<uint32_t> variablesOf(const std::vector<uint32_t>& w, spv::StorageClass sc) {
  std::vector<uint32_t> out;
  for (size_t at = 5; at < w.size(); at += w[at] >> 16)
    if ((w[at] & 0xffff) == spv::OpVariable && w[at + 3] == uint32_t(sc)) out.push_back(w[at + 2]);
  return out;
}

const Varying& inputOf(const Reflection& r, const std::string& semantic) {
  for (const Varying& v : r.inputs)
    if (v.semantic == semantic) return v;
  ADD_FAILURE() << "no input " << semantic;
  return r.inputs.front();
}

TEST(MakePrivate, UniformBlockAndAnInputBecomePrivateAndTheModuleStaysValid) {
  CompileResult r = compileCase("interface.cg", Stage::Vertex);
  std::vector<uint32_t> w = r.spirv;
  std::vector<uint32_t> uniforms = variablesOf(w, spv::StorageClassUniform);
  std::vector<uint32_t> inputs = variablesOf(w, spv::StorageClassInput);
  ASSERT_EQ(uniforms.size(), 1u);
  ASSERT_GE(inputs.size(), 2u);
  std::string why;
  ASSERT_TRUE(spirv_tools::makePrivate(w, {uniforms[0], inputs[0]}, &why)) << why;
  EXPECT_TRUE(spirv_tools::validate(w, spirv_tools::TargetEnv::Vulkan1_0, &why)) << why;
  EXPECT_TRUE(variablesOf(w, spv::StorageClassUniform).empty());
  EXPECT_EQ(variablesOf(w, spv::StorageClassInput).size(), inputs.size() - 1);
  std::vector<uint32_t> priv = variablesOf(w, spv::StorageClassPrivate);
  EXPECT_NE(std::find(priv.begin(), priv.end(), uniforms[0]), priv.end());
  EXPECT_NE(std::find(priv.begin(), priv.end(), inputs[0]), priv.end());
  // The entry point no longer lists the input.
  std::string dis = spirv_tools::disassemble(w);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dis, m, std::regex("OpEntryPoint Vertex [^\n]*")));
  EXPECT_EQ(m.str().find("%" + std::to_string(inputs[0]) + " "), std::string::npos) << m.str();
  // Not a variable of the module: refused, the words as they were.
  std::vector<uint32_t> before = w;
  EXPECT_FALSE(spirv_tools::makePrivate(w, {w[3] + 7}, &why));
  EXPECT_EQ(w, before);
}

TEST(HostInterface, SlangVertexStageTakesTheHostsNamesAndFillsTheUniformsFirst) {
  CompileResult r = compileCase("interface.cg", Stage::Vertex);
  spirv_tools::HostInterface h;
  h.inputs.push_back({uint32_t(inputOf(r.reflection, "POSITION").location), "Position", 0});
  h.inputs.push_back({uint32_t(inputOf(r.reflection, "TEXCOORD0").location), "TexCoord", 1});
  h.declarations = "layout(std140, set = 0, binding = 0) uniform UBO { mat4 MVP; vec4 SourceSize; } global;\n";
  h.prologue = "@modelViewProj@ = transpose(global.MVP);\n@IN.video_size@ = global.SourceSize.xy;\n@in:" +
               std::to_string(inputOf(r.reflection, "COLOR0").location) + "@ = vec4(1.0);\n";
  std::string glsl, why;
  ASSERT_TRUE(spirv_tools::crossCompileForHost(r.spirv, r.reflection, h, &glsl, &why)) << why;
  EXPECT_NE(glsl.find("layout(location = 0) in vec4 Position;"), std::string::npos) << glsl;
  EXPECT_NE(glsl.find("layout(location = 1) in vec2 TexCoord;"), std::string::npos) << glsl;
  EXPECT_EQ(glsl.find("in vec4 in_color"), std::string::npos) << glsl;  // private now
  EXPECT_EQ(glsl.find("uniform Uniforms"), std::string::npos) << glsl;
  // The declarations follow the #version line, the prologue opens main.
  EXPECT_EQ(glsl.find("#version 450\n") , 0u);
  EXPECT_LT(glsl.find("uniform UBO"), glsl.find("void main()"));
  const std::string main = glsl.substr(glsl.find("void main()\n{\n") + 14);
  EXPECT_EQ(main.find("    uniforms.modelViewProj = transpose(global.MVP);\n"
                      "    uniforms.IN.video_size = global.SourceSize.xy;\n"
                      "    in_color = vec4(1.0);\n"),
            0u)
      << main;
  std::string log;
  EXPECT_FALSE(test::glslang(glsl, "vert", "-V -S vert", &log).empty()) << log << glsl;
}

TEST(HostInterface, PlaceholdersThatNameNothingAreErrors) {
  CompileResult r = compileCase("interface.cg", Stage::Vertex);
  spirv_tools::HostInterface h;
  h.prologue = "@IN.no_such_member@ = vec2(0.0);\n";
  std::string glsl, why;
  EXPECT_FALSE(spirv_tools::crossCompileForHost(r.spirv, r.reflection, h, &glsl, &why));
  EXPECT_NE(why.find("no 'IN.no_such_member'"), std::string::npos) << why;
}

// The lines of a file, for exact comparison.
std::string linesOf(const std::string& text, const std::string& startingWith) {
  std::string out;
  size_t at = 0;
  while (at < text.size()) {
    size_t nl = text.find('\n', at);
    std::string line = text.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
    if (line.rfind(startingWith, 0) == 0) out += line + "\n";
    at = nl == std::string::npos ? text.size() : nl + 1;
  }
  return out;
}

TEST(Convert, SlangPresetCarriesEveryKeyAndWritesTheSpecsInterface) {
  TempDir dir("convert");
  convert::Options o;
  o.format = convert::Format::Slang;
  o.output = dir.root();
  convert::Summary s = convert::convertPreset(test::sourcePath("tests/convert/cases/interface.cgp"), o);
  ASSERT_EQ(s.passes.size(), 2u);
  EXPECT_EQ(s.preset, dir.path("interface.slangp"));
  // The preset: every key of interface.cgp, the shaders renamed, the value
  // of a parameter no pass declares left out.
  EXPECT_EQ(dir.read("interface.slangp"),
            "shaders = 2\n\n"
            "shader0 = \"interface/interface.slang\"\nfilter_linear0 = false\nwrap_mode0 = repeat\n"
            "float_framebuffer0 = true\nframe_count_mod0 = 100\nalias0 = \"FIRST\"\nscale_type0 = source\nscale0 = 2\n\n"
            "shader1 = \"interface/copy.slang\"\nfilter_linear1 = true\nwrap_mode1 = clamp_to_border\n\n"
            "parameters = \"GAIN\"\nGAIN = 2.5\n");
  const std::string pass0 = dir.read("interface/interface.slang");
  EXPECT_EQ(pass0.find("#version 450\n"), 0u);
  EXPECT_EQ(linesOf(pass0, "#pragma"),
            "#pragma name FIRST\n"
            "#pragma parameter GAIN \"Gain\" 1.5 0 4 0.5\n"
            "#pragma format R32G32B32A32_SFLOAT\n"
            "#pragma stage vertex\n"
            "#pragma stage fragment\n");
  // The vertex inputs are exactly Position and TexCoord; one colour out.
  const std::string vertex = pass0.substr(0, pass0.find("#pragma stage fragment"));
  EXPECT_EQ(linesOf(vertex, "layout(location = 0) in "), "layout(location = 0) in vec4 Position;\n");
  EXPECT_EQ(linesOf(vertex, "layout(location = 1) in "), "layout(location = 1) in vec2 TexCoord;\n");
  const std::string located = linesOf(vertex, "layout(location = ");
  size_t inputs = 0;
  for (size_t at = located.find(") in "); at != std::string::npos; at = located.find(") in ", at + 1)) ++inputs;
  EXPECT_EQ(inputs, 2u) << located;
  EXPECT_EQ(linesOf(pass0, "layout(location = 0) out vec4 FragColor"), "layout(location = 0) out vec4 FragColor;\n");
  // Samplers by their semantics, with bindings after the UBO's.
  EXPECT_EQ(linesOf(pass0, "layout(set = 0, binding = 1) uniform sampler2D"),
            "layout(set = 0, binding = 1) uniform sampler2D Source;\n");
  EXPECT_EQ(linesOf(pass0, "layout(set = 0, binding = 2) uniform sampler2D"),
            "layout(set = 0, binding = 2) uniform sampler2D Original;\n");
  // libretro's Cg names as the spec's semantics; STRAY folded to its initializer.
  for (const char* line : {"uniforms.modelViewProj = transpose(global.MVP);", "uniforms.IN.video_size = global.SourceSize.xy;",
                           "uniforms.IN.texture_size = global.SourceSize.xy;", "uniforms.IN.output_size = global.OutputSize.xy;",
                           "uniforms.IN.frame_count = float(global.FrameCount);", "in_ORIG_video_size = global.OriginalSize.xy;",
                           "in_ORIG_tex_coord = TexCoord;", "in_lut = TexCoord;", "in_color = vec4(1.0);",
                           "uniforms.GAIN = global.GAIN;", "uniforms.STRAY = 0.25;"})
    EXPECT_NE(pass0.find(std::string("    ") + line + "\n"), std::string::npos) << line << "\n" << pass0;
  bool stray = false;
  for (const std::string& w : s.warnings) stray = stray || w.find("'STRAY'") != std::string::npos;
  EXPECT_TRUE(stray);
}

TEST(Convert, TheHostsTexCoordFeedsWhicheverInputTheProgramStillReads) {
  TempDir dir("convert");
  convert::Options o;
  o.output = dir.path("unused.slang");
  convert::convertShader(test::sourcePath("tests/convert/cases/unused-texcoord.cg"), o);
  const std::string text = dir.read("unused.slang");
  const std::string vertex = text.substr(0, text.find("#pragma stage fragment"));
  EXPECT_NE(vertex.find("layout(location = 1) in vec2 TexCoord;\n"), std::string::npos) << vertex;
  EXPECT_NE(vertex.find("    out_oTex = TexCoord;\n"), std::string::npos) << vertex;
}

TEST(Convert, AConnectorsUniformMembersInTheFragmentProgramAreFilled) {
  TempDir dir("convert");
  convert::Options o;
  o.output = dir.path("connector.slang");
  convert::convertShader(test::sourcePath("tests/convert/cases/fragment-connector.cg"), o);
  const std::string text = dir.read("connector.slang");
  const std::string fragment = text.substr(text.find("#pragma stage fragment"));
  EXPECT_NE(fragment.find("    uniforms.ORIG_video_size = global.OriginalSize.xy;\n"), std::string::npos) << fragment;
  EXPECT_NE(fragment.find("    uniforms.ORIG_texture_size = global.OriginalSize.xy;\n"), std::string::npos) << fragment;
}

TEST(Convert, GlslPresetUsesTheGlDriversNames) {
  TempDir dir("convert");
  convert::Options o;
  o.format = convert::Format::Glsl;
  o.output = dir.root();
  convert::convertPreset(test::sourcePath("tests/convert/cases/interface.cgp"), o);
  const std::string pass0 = dir.read("interface/interface.glsl");
  EXPECT_EQ(pass0.find("#version 330\n"), 0u);
  EXPECT_NE(pass0.find("\n#if defined(VERTEX)\n"), std::string::npos);
  EXPECT_NE(pass0.find("\n#elif defined(FRAGMENT)\n"), std::string::npos);
  for (const char* decl : {"in vec4 VertexCoord;", "in vec2 TexCoord;", "in vec2 LUTTexCoord;", "in vec2 OrigTexCoord;",
                           "uniform mat4 MVPMatrix;", "uniform vec2 InputSize;", "uniform vec2 TextureSize;",
                           "uniform vec2 OutputSize;", "uniform int FrameCount;", "uniform vec2 OrigInputSize;",
                           "uniform float GAIN;", "uniform sampler2D Texture;", "uniform sampler2D OrigTexture;",
                           "out vec4 FragColor;"})
    EXPECT_NE(pass0.find(std::string(decl) + "\n"), std::string::npos) << decl << "\n" << pass0;
  for (const char* line : {"uniforms.IN.video_size = InputSize;", "uniforms.IN.texture_size = TextureSize;",
                           "uniforms.modelViewProj = transpose(MVPMatrix);"})
    EXPECT_NE(pass0.find(std::string("    ") + line + "\n"), std::string::npos) << line << "\n" << pass0;
  EXPECT_NE(dir.read("interface.glslp").find("shader0 = \"interface/interface.glsl\"\n"), std::string::npos);
}

// RetroArch's GLSL driver lists a parameter once for each pass file that
// declares it and gives the preset's value to the first entry only, then
// sets every entry in every pass by name, so a second declaration puts the
// default back: each is declared once in the GLSL preset. Slang declares it
// in each pass that reads it (its resolver keeps the first of equal ones).
TEST(Convert, EachParameterIsDeclaredOnceInAGlslPresetAndWhereReadInSlang) {
  const std::string pragma = "#pragma parameter DIM \"Dim\" 1 0 1 0.05\n";
  for (convert::Format format : {convert::Format::Glsl, convert::Format::Slang}) {
    TempDir dir("convert");
    convert::Options o;
    o.format = format;
    o.output = dir.root();
    convert::convertPreset(test::sourcePath("tests/convert/cases/shared-parameter.cgp"), o);
    const bool glsl = format == convert::Format::Glsl;
    const std::string ext = glsl ? ".glsl" : ".slang";
    EXPECT_EQ(linesOf(dir.read("shared-parameter/dim" + ext), "#pragma parameter"), pragma);
    EXPECT_EQ(linesOf(dir.read("shared-parameter/dim-pass1" + ext), "#pragma parameter"), glsl ? "" : pragma);
    EXPECT_EQ(linesOf(dir.read("shared-parameter/dim-reader" + ext), "#pragma parameter"), glsl ? "" : pragma);
    const std::string preset = dir.read(std::string("shared-parameter") + (glsl ? ".glslp" : ".slangp"));
    EXPECT_NE(preset.find("parameters = \"DIM\"\nDIM = 0.5\n"), std::string::npos) << preset;
  }
}

TEST(Convert, WhatTheHostCannotHoldIsAnErrorNamingThePassAndTheConstruct) {
  TempDir dir("convert");
  convert::Options o;
  o.output = dir.path("out.slang");
  auto errorOf = [&](const std::string& file) -> std::string {
    try {
      convert::convertShader(test::sourcePath("tests/convert/cases/" + file), o);
    } catch (const convert::ConvertError& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(errorOf("volume.cg").find("pass 0 ("), std::string::npos);
  EXPECT_NE(errorOf("volume.cg").find("sampler 'volume' is not a sampler2D"), std::string::npos) << errorOf("volume.cg");
  EXPECT_NE(errorOf("two-colours.cg").find("(COLOR1): the host reads one colour, COLOR0"), std::string::npos)
      << errorOf("two-colours.cg");
  EXPECT_FALSE(std::filesystem::exists(o.output));
}

TEST(Convert, LookupTexturesByRelativePathOrCopied) {
  TempDir dir("convert");
  convert::Options o;
  o.output = dir.path("out");
  const std::string cgp = test::sourcePath("tests/preset/presets/lookup.cgp");
  convert::convertPreset(cgp, o);
  const std::string relative =
      std::filesystem::relative(test::sourcePath("tests/preset/presets/lut.png"), dir.path("out")).generic_string();
  EXPECT_NE(dir.read("out/lookup.slangp").find("LUT = \"" + relative + "\"\nLUT_linear = false\nLUT_wrap_mode = clamp_to_edge\n"),
            std::string::npos)
      << dir.read("out/lookup.slangp");
  o.copyTextures = true;
  o.output = dir.path("copied");
  convert::convertPreset(cgp, o);
  EXPECT_NE(dir.read("copied/lookup.slangp").find("LUT = \"lookup/lut.png\"\n"), std::string::npos);
  EXPECT_EQ(dir.read("copied/lookup/lut.png"), test::readFile(test::sourcePath("tests/preset/presets/lut.png")));
}

TEST(ConvertTool, ExitStatusesAreCgcs) {
  TempDir dir("convert");
  const std::string tool = test::binPath("cgvk-convert");
  const std::string cases = test::sourcePath("tests/convert/cases/");
  EXPECT_EQ(test::runTool(tool + " " + cases + "interface.cgp --slang -o " + dir.root()).status, 0);
  EXPECT_EQ(test::runTool(tool + " " + cases + "interface.cg --glsl -o " + dir.path("one.glsl")).status, 0);
  test::ToolRun bad = test::runTool(tool + " " + cases + "volume.cg --slang -o " + dir.path("v.slang"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("volume.cg : error: pass 0"), std::string::npos) << bad.err;
  EXPECT_EQ(test::runTool(tool + " " + cases + "interface.cgp -o " + dir.root()).status, 2);  // no format
  EXPECT_EQ(test::runTool(tool + " " + cases + "interface.cgp --slang").status, 2);          // no -o
  EXPECT_EQ(test::runTool(tool + " " + cases + "missing.cgp --slang -o " + dir.root()).status, 2);
  test::ToolRun one = test::runTool(tool + " " + cases + "interface.cgp --slang -o " + dir.root());
  EXPECT_NE(one.out.find("pass 0: interface.cg -> interface/interface.slang"), std::string::npos) << one.out;
}

}  // namespace
}  // namespace cgvk
