// The checker's parts on their own: texture names and their indices, the
// built-in uniform tables, #pragma reading, the stage split and the
// preset's config syntax.
#include "pragmas.h"
#include "preset.h"
#include "semantics.h"
#include "slang_source.h"

#include <gtest/gtest.h>

#include <fstream>
#include <unistd.h>

namespace slang_check {
namespace {

// A file in a fresh folder under the system's temporary folder.
class TempFile {
public:
  TempFile(const std::string& name, const std::string& text) {
    dir_ = std::filesystem::temp_directory_path() / ("slang_check_" + std::to_string(getpid()) + "_" + name);
    std::filesystem::create_directories(dir_);
    path_ = dir_ / name;
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path dir() const { return dir_; }

private:
  std::filesystem::path dir_, path_;
};

const Issue* find(const Issues& issues, const std::string& rule) {
  for (const Issue& i : issues.all())
    if (i.rule == rule) return &i;
  return nullptr;
}

TEST(Semantics, TextureNames) {
  NameMatch source = matchTextureName("Source");
  ASSERT_TRUE(source.ref);
  EXPECT_EQ(source.ref->semantic, TextureSemantic::Source);
  EXPECT_TRUE(source.problem.empty());

  NameMatch pass = matchTextureName("PassOutput3");
  ASSERT_TRUE(pass.ref);
  EXPECT_EQ(pass.ref->semantic, TextureSemantic::PassOutput);
  EXPECT_EQ(pass.ref->index, 3u);
  EXPECT_TRUE(pass.problem.empty());

  // RetroArch's strtoul(..., 0): a leading 0 is octal, letters read as 0.
  NameMatch octal = matchTextureName("PassOutput010");
  ASSERT_TRUE(octal.ref);
  EXPECT_EQ(octal.ref->index, 8u);
  EXPECT_NE(octal.problem.find("RetroArch reads it as PassOutput8"), std::string::npos) << octal.problem;
  NameMatch user = matchTextureName("UserLUT");
  ASSERT_TRUE(user.ref);
  EXPECT_EQ(user.ref->semantic, TextureSemantic::User);
  EXPECT_EQ(user.ref->index, 0u);
  EXPECT_FALSE(user.problem.empty());

  EXPECT_FALSE(matchTextureName("Sources").ref);
  EXPECT_FALSE(matchTextureName("OriginalSize").ref);  // a size uniform, not a sampler
}

TEST(Semantics, SizeNames) {
  NameMatch history = matchTextureSizeName("OriginalHistorySize2");
  ASSERT_TRUE(history.ref);
  EXPECT_EQ(history.ref->semantic, TextureSemantic::OriginalHistory);
  EXPECT_EQ(history.ref->index, 2u);
  NameMatch original = matchTextureSizeName("OriginalSize");
  ASSERT_TRUE(original.ref);
  EXPECT_EQ(original.ref->semantic, TextureSemantic::Original);
  // The index follows "Size": PassOutput1Size is no size name.
  EXPECT_FALSE(matchTextureSizeName("PassOutput1Size").ref);
}

TEST(Semantics, BuiltinUniformsOf114AndLater) {
  std::vector<BuiltinUniform> old = builtinUniforms(Target::RetroArch1_14);
  ASSERT_EQ(old.size(), 5u);
  EXPECT_EQ(old[0].name, "MVP");
  EXPECT_EQ(glslTypeName(old[0].type), "mat4");
  EXPECT_EQ(glslTypeName(findBuiltinUniform("FrameCount", Target::RetroArch1_14)->type), "uint");
  EXPECT_EQ(glslTypeName(findBuiltinUniform("FrameDirection", Target::RetroArch1_14)->type), "int");
  EXPECT_FALSE(findBuiltinUniform("Rotation", Target::RetroArch1_14));
  EXPECT_EQ(builtinUniforms(Target::Latest).size(), 12u);
  EXPECT_EQ(glslTypeName(findBuiltinUniform("OriginalAspect", Target::Latest)->type), "float");
}

TEST(Semantics, PresetNamesClash) {
  PresetNames names;
  std::string clash;
  EXPECT_TRUE(names.addAlias("Blur", 0, clash));
  EXPECT_EQ(describe(names.textures.at("BlurFeedback")), "PassFeedback0");
  EXPECT_EQ(describe(names.sizes.at("BlurSize")), "PassOutput0");
  EXPECT_FALSE(names.addLut("BlurFeedback", 0, clash));
  EXPECT_EQ(clash, "'BlurFeedback' is already PassFeedback0's name");
}

SlangMeta metaOf(const std::string& text, Issues& issues, Target target = Target::RetroArch1_14) {
  TempFile file("meta.slang", text);
  SlangText slang;
  EXPECT_TRUE(readSlangText(file.path(), target, slang, issues));
  return parsePragmas(slang, target, issues);
}

TEST(Pragmas, ParameterForms) {
  Issues issues;
  SlangMeta meta = metaOf("#version 450\n"
                          "#pragma parameter A \"Alpha\" 1.0 0.0 2.0\n"
                          "#pragma parameter B \"Beta value\" 0.5 0.0 1.0 0.25\n"
                          "#pragma stage vertex\n#pragma stage fragment\n",
                          issues);
  EXPECT_FALSE(issues.hasErrors());
  ASSERT_EQ(meta.parameters.size(), 2u);
  EXPECT_EQ(meta.parameters[0].id, "A");
  EXPECT_FLOAT_EQ(meta.parameters[0].step, 0.2f);  // a tenth of the range
  EXPECT_EQ(meta.parameters[1].description, "Beta value");
  EXPECT_FLOAT_EQ(meta.parameters[1].step, 0.25f);
  EXPECT_EQ(meta.parameters[1].origin.line, 3u);
}

TEST(Pragmas, ParameterLimitsOfRetroArchsScanf) {
  Issues issues;
  std::string longDescription(64, 'd');
  metaOf("#version 450\n#pragma parameter A \"" + longDescription + "\" 1.0 0.0 2.0\n"
         "#pragma stage vertex\n#pragma stage fragment\n",
         issues);
  const Issue* syntax = find(issues, "pragma-parameter-syntax");
  ASSERT_TRUE(syntax);
  EXPECT_NE(syntax->message.find("64 characters long"), std::string::npos) << syntax->message;

  Issues suffix;
  metaOf("#version 450\n#pragma parameter A \"Alpha\" 0.5f 0.0 1.0\n#pragma stage vertex\n#pragma stage fragment\n",
         suffix);
  ASSERT_TRUE(find(suffix, "pragma-parameter-syntax"));  // %f stops at the 'f'; the minimum is then missing
}

TEST(Pragmas, NameFormatAndStage) {
  Issues issues;
  SlangMeta meta = metaOf("#version 450\r\n#pragma name crt-blur\r\n#pragma format R16G16B16A16_SFLOAT\r\n"
                          "#pragma stage vertex\r\n#pragma stage geometry\n#pragma stage fragment\r\n"
                          "  #pragma parameter X \"X\" 0 0 1\n",
                          issues);
  // A name that is no identifier is legal but useless: a warning.
  const Issue* name = find(issues, "pragma-name-syntax");
  ASSERT_TRUE(name);
  EXPECT_EQ(name->severity, Severity::Warning);
  EXPECT_NE(name->message.find("'crt-blur'"), std::string::npos) << name->message;
  EXPECT_EQ(*meta.name, "crt-blur");
  // Carriage returns are dropped, as RetroArch's reader drops them.
  EXPECT_EQ(*meta.format, "R16G16B16A16_SFLOAT");
  EXPECT_TRUE(meta.vertexStage);
  EXPECT_TRUE(meta.fragmentStage);
  EXPECT_TRUE(find(issues, "pragma-stage-unknown"));
  EXPECT_TRUE(find(issues, "pragma-indented"));
  EXPECT_TRUE(meta.parameters.empty());
}

TEST(Pragmas, IncludeOptionalDependsOnTarget) {
  const std::string text = "#version 450\n#pragma include_optional \"absent.inc\"\n"
                           "#pragma stage vertex\n#pragma stage fragment\n";
  Issues old;
  metaOf(text, old, Target::RetroArch1_14);
  EXPECT_TRUE(find(old, "pragma-include-optional"));
  Issues latest;
  metaOf(text, latest, Target::Latest);
  EXPECT_FALSE(latest.hasErrors());
}

TEST(SlangSource, StagesKeepLineNumbers) {
  TempFile file("split.slang", "#version 450\n"
                               "float common_line;\n"
                               "#pragma name Pass\n"
                               "#pragma stage vertex\n"
                               "float vertex_line;\n"
                               "#pragma stage fragment\n"
                               "float fragment_line;\n");
  SlangText text;
  Issues issues;
  ASSERT_TRUE(readSlangText(file.path(), Target::RetroArch1_14, text, issues));
  std::string vertex = stageSource(text, Stage::Vertex);
  std::string fragment = stageSource(text, Stage::Fragment);
  EXPECT_EQ(vertex.rfind("#version 450\n#extension GL_GOOGLE_cpp_style_line_directive : require\n", 0), 0u);
  EXPECT_NE(vertex.find("common_line"), std::string::npos);
  EXPECT_NE(vertex.find("vertex_line"), std::string::npos);
  EXPECT_EQ(vertex.find("fragment_line"), std::string::npos);
  EXPECT_NE(fragment.find("common_line"), std::string::npos);
  EXPECT_EQ(fragment.find("vertex_line"), std::string::npos);
  EXPECT_NE(fragment.find("fragment_line"), std::string::npos);
  EXPECT_EQ(vertex.find("#pragma name"), std::string::npos);  // dropped before compiling
  EXPECT_EQ(std::count(vertex.begin(), vertex.end(), '\n'), std::count(fragment.begin(), fragment.end(), '\n'));
  ASSERT_EQ(text.lines.size(), text.origins.size());
  auto it = std::find(text.lines.begin(), text.lines.end(), "float vertex_line;");
  ASSERT_NE(it, text.lines.end());
  EXPECT_EQ(text.origins[size_t(it - text.lines.begin())].line, 5u);
}

TEST(SlangSource, IncludeCycle) {
  TempFile a("a.slang", "#version 450\n#include \"b.inc\"\n");
  std::ofstream(a.dir() / "b.inc") << "#include \"b.inc\"\n";
  SlangText text;
  Issues issues;
  EXPECT_FALSE(readSlangText(a.path(), Target::RetroArch1_14, text, issues));
  EXPECT_TRUE(find(issues, "include-cycle"));
}

TEST(Preset, FirstKeyWinsAndValuesAreChecked) {
  TempFile preset("p.slangp", "shaders = 1\nshaders = 3\nshader0 = p.slang\n"
                              "scale_type0 = absolute\nscale0 = 2.5\nalias0 = \"Blur\" # a comment\n"
                              "srgb_framebuffer0 = true\nshader4 = x.slang\nframe_count_mod0 = -1\n");
  std::ofstream(preset.dir() / "p.slang") << "#version 450\n";
  PresetRead read = readPreset(preset.path());
  ASSERT_EQ(read.status, ReadStatus::Ok);
  ASSERT_EQ(read.preset.passes.size(), 1u);  // the first 'shaders' wins
  const PresetPass& pass = read.preset.passes[0];
  EXPECT_TRUE(pass.shaderFound);
  EXPECT_EQ(pass.alias, "Blur");
  EXPECT_TRUE(pass.srgbFramebuffer);
  EXPECT_TRUE(find(read.issues, "preset-duplicate-key"));
  // RetroArch reads an absolute scale with strtol: 2.5 is 2.
  const Issue* scale = find(read.issues, "preset-scale-fraction");
  ASSERT_TRUE(scale);
  EXPECT_EQ(scale->severity, Severity::Warning);
  EXPECT_NE(scale->message.find("scale0 = '2.5': RetroArch reads an absolute scale as an integer (2)"),
            std::string::npos)
      << scale->message;
  const Issue* mod = find(read.issues, "preset-value");
  ASSERT_TRUE(mod);
  EXPECT_NE(mod->message.find("frame_count_mod0 = '-1': not a non-negative integer"), std::string::npos)
      << mod->message;
  EXPECT_TRUE(find(read.issues, "preset-unused-key"));  // shader4 with one pass
}

TEST(Preset, TexturesAndParameters) {
  TempFile preset("t.slangp", "shaders = 1\nshader0 = missing.slang\ntextures = \"A;B\"\nA = a.png\n"
                              "A_wrap_mode = repeat\nB_linear = maybe\nparameters = \"P;Q\"\nP = 0.5\nQ = half\n");
  std::ofstream(preset.dir() / "a.png") << "png";
  PresetRead read = readPreset(preset.path());
  ASSERT_EQ(read.preset.textures.size(), 2u);
  EXPECT_TRUE(read.preset.textures[0].found);
  EXPECT_FALSE(read.preset.textures[1].found);
  EXPECT_FALSE(read.preset.passes[0].shaderFound);
  EXPECT_NE(read.preset.passes[0].problem.find("no such file"), std::string::npos);
  EXPECT_TRUE(find(read.issues, "preset-missing-key"));  // B has no path
  ASSERT_EQ(read.preset.parameters.size(), 2u);
  EXPECT_DOUBLE_EQ(*read.preset.parameters[0].value, 0.5);
  EXPECT_FALSE(read.preset.parameters[1].value);
  size_t values = 0;
  for (const Issue& i : read.issues.all()) values += i.rule == "preset-value";
  EXPECT_EQ(values, 2u);  // B_linear = maybe, Q = half
}

}  // namespace
}  // namespace slang_check
