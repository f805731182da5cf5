// cgvk-slang-check run on the hand-written cases in cases/: the valid
// presets pass with the interface they declare, and each failing case
// fails with exit status 1 and the rule it breaks, naming the member,
// sampler, key or line. Every run is from the cases folder, so the paths in
// the output are the cases' own relative paths.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ToolRun {
  int status = -1;
  std::string out;  // stdout and stderr together
};

ToolRun run(const std::string& args) {
  std::string command = std::string("cd '") + SLANG_CHECK_CASES + "' && '" + SLANG_CHECK_TOOL + "' " + args + " 2>&1";
  ToolRun r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

size_t errorLines(const std::string& text) {
  size_t n = 0;
  for (const std::string& line : lines(text))
    if (line.find(": error: ") != std::string::npos) ++n;
  return n;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SlangCheckValid, SinglePassFile) {
  ToolRun r = run("single.slang");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out,
            "single.slang: ok (vertex: 2 inputs, 2 outputs; fragment: 2 inputs, 1 output; ubo 80 bytes at binding 0, "
            "push 24 bytes; samplers Source@2; format R8G8B8A8_UNORM; alias Tint)\n");
}

TEST(SlangCheckValid, SinglePassPreset) {
  ToolRun r = run("single.slangp");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "single.slang: ok (vertex: 2 inputs")) << r.out;
  EXPECT_TRUE(contains(r.out, "single.slangp: 1 pass, all ok\n")) << r.out;
  EXPECT_EQ(errorLines(r.out), 0u) << r.out;
}

TEST(SlangCheckValid, TwoPassPresetWithLutAliasParametersAndPush) {
  ToolRun r = run("two_pass.slangp");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "two_pass_0.slang: ok (vertex: 2 inputs, 1 output; fragment: 1 input, 1 output; "
                              "ubo 84 bytes at binding 0, push 20 bytes; samplers Source@1; "
                              "format R16G16B16A16_SFLOAT; alias Horizontal)\n"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "two_pass_1.slang: ok (vertex: 2 inputs, 2 outputs; fragment: 2 inputs, 1 output; "
                              "ubo 84 bytes at binding 0, push 52 bytes; samplers Horizontal@1 (PassOutput0), "
                              "Original@2, Palette@3 (User0), HorizontalFeedback@4 (PassFeedback0); "
                              "format R8G8B8A8_UNORM)\n"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "two_pass.slangp: 2 passes, all ok\n")) << r.out;
}

TEST(SlangCheckValid, JsonReport) {
  ToolRun r = run("--json two_pass.slangp");
  ASSERT_EQ(r.status, 0) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "preset");
  EXPECT_EQ(j["ok"], true);
  ASSERT_EQ(j["passes"].size(), 2u);
  const auto& p0 = j["passes"][0];
  EXPECT_EQ(p0["alias"], "Horizontal");
  EXPECT_EQ(p0["ubo"]["size"], 84);
  EXPECT_EQ(p0["push"]["size"], 20);
  // BlurWidth has no step: RetroArch takes a tenth of (maximum - minimum).
  bool sawBlur = false;
  for (const auto& q : p0["parameters"])
    if (q["id"] == "BlurWidth") {
      sawBlur = true;
      EXPECT_FLOAT_EQ(q["step"].get<float>(), 0.4f);
    }
  EXPECT_TRUE(sawBlur);
  const auto& p1 = j["passes"][1];
  bool sawSize = false;
  for (const auto& u : p1["uniforms"])
    if (u["name"] == "HorizontalSize") {
      sawSize = true;
      EXPECT_EQ(u["block"], "push");
      EXPECT_EQ(u["offset"], 0);
      EXPECT_EQ(u["semantic"], "PassOutput0 size");
    }
  EXPECT_TRUE(sawSize);
  ASSERT_EQ(p1["samplers"].size(), 4u);
  EXPECT_EQ(p1["samplers"][3]["name"], "HorizontalFeedback");
  EXPECT_EQ(p1["samplers"][3]["binding"], 4);
  EXPECT_EQ(p1["samplers"][3]["semantic"], "PassFeedback0");
}

TEST(SlangCheckValid, QuietPrintsNothingWhenAllIsWell) {
  ToolRun r = run("--quiet two_pass.slangp single.slang");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
}

TEST(SlangCheckValid, NewerUniformPassesForLatestRetroArch) {
  ToolRun r = run("--retroarch=latest fail/rotation.slang");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "fail/rotation.slang: ok (")) << r.out;
}

TEST(SlangCheckValid, LaterPassFeedbackByAliasIsAWarning) {
  ToolRun r = run("feedback_later.slangp");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "feedback_later_0.slang: warning: sampler 'FinalFeedback' reads PassFeedback1 through "
                              "the alias of pass 1"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "samplers Source@0, FinalFeedback@1 (PassFeedback1)")) << r.out;
  EXPECT_TRUE(contains(r.out, "single.slang: ok (")) << r.out;
  EXPECT_TRUE(contains(r.out, "; alias Final)")) << r.out;  // the preset's alias1 beats #pragma name Tint
  EXPECT_EQ(run("--quiet feedback_later.slangp").out, "");
}

struct FailCase {
  const char* args;
  const char* rule;    // shows as "[rule]"
  const char* needle;  // the member, sampler, key or line the message names
  size_t errors;       // error lines in the output, all told
};

void PrintTo(const FailCase& c, std::ostream* os) { *os << c.args; }

class SlangCheckFails : public testing::TestWithParam<FailCase> {};

TEST_P(SlangCheckFails, ExitsOneNamingTheRule) {
  const FailCase& c = GetParam();
  ToolRun r = run(std::string("--quiet ") + c.args);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_TRUE(contains(r.out, std::string("[") + c.rule + "]")) << r.out;
  EXPECT_TRUE(contains(r.out, c.needle)) << r.out;
  EXPECT_EQ(errorLines(r.out), c.errors) << r.out;
  EXPECT_FALSE(contains(r.out, ": ok (")) << r.out;
}

const FailCase kFailCases[] = {
    {"fail/version_not_first.slang", "version-first-line", "version_not_first.slang:1: the first line must be", 1},
    {"fail/version_120.slang", "version-unsupported", "require version 140 or higher", 2},
    {"fail/vertex_input_location2.slang", "vertex-input-location", "vertex input 'Color' is at location 2", 1},
    {"fail/two_fragment_outputs.slang", "fragment-output-count", "2 output(s) (FragColor@0, Glow@1)", 1},
    {"fail/ubo_unknown_member.slang", "uniform-unknown", "ubo member 'Gamma' (fragment stage)", 1},
    {"fail/ubo_member_wrong_type.slang", "uniform-type", "'FrameCount' (fragment stage) is float; RetroArch requires uint",
     1},
    {"fail/push_too_big.slang", "push-size", "'params' is 144 bytes", 1},
    {"fail/sampler_unknown_name.slang", "sampler-unknown", "sampler 'Noise' has no meaning", 1},
    {"fail/causality.slangp", "pass-causality", "sampler 'PassOutput1' reads PassOutput1, but this is pass 1", 1},
    {"fail/sampler_no_binding.slang", "binding-missing", "sampler_no_binding.slang:24: 'binding' : sampler/texture/image "
                                                         "requires layout(binding=X)", 1},
    {"fail/ubo_set1.slang", "descriptor-set", "uniform block 'UBO' (vertex stage) is in set 1", 2},
    {"fail/ubo_offset_mismatch.slang", "semantic-offset-mismatch",
     "'SourceSize' (fragment stage) is at offset 0, but 'SourceSize' (vertex stage)", 1},
    {"fail/parameter_malformed.slang", "pragma-parameter-syntax", "parameter_malformed.slang:11: invalid #pragma parameter",
     2},  // and, the parameter missing, its member is unknown
    {"fail/parameter_default_outside.slang", "parameter-default-range", "the initial value 3 is outside [0, 2]", 1},
    {"fail/missing_shader.slangp", "preset-missing-file", "shader1 = 'no_such_pass.slang': no such file", 1},
    {"fail/format_unknown.slang", "pragma-format-unknown", "format_unknown.slang:9: #pragma format 'R8G8B8_UNORM'", 1},
    {"fail/parameter_mismatch.slangp", "parameter-mismatch", "#pragma parameter Brightness \"Brightness\" 1 0 2 0.05", 1},
    {"fail/varying_type.slang", "varying-type", "fragment input 'vTexCoord' (vec4 at location 0)", 1},
    {"fail/varying_missing.slang", "varying-missing", "fragment input 'vShade' at location 1", 1},
    {"fail/binding_duplicate.slang", "binding-duplicate", "sampler 'Source' uses binding 0", 1},
    {"fail/vertex_sampler.slang", "vertex-sampler", "sampler 'Source' is in the vertex stage", 1},
    {"fail/format_uint_output.slang", "fragment-output-type", "the format R8G8B8A8_UINT needs a uint output", 1},
    {"fail/rotation.slang", "uniform-unknown", "'Rotation' is a built-in uniform of RetroArch newer than 1.14", 1},
    {"fail/include_missing.slang", "include-missing", "include_missing.slang:3: #include names", 1},
    {"fail/semantic_index.slang", "semantic-index", "RetroArch reads it as OriginalHistory1", 1},
    {"fail/user_range.slang", "user-range", "sampler 'User0' reads User0, but the preset has 0 lookup texture(s)", 1},
    {"fail/bad_values.slangp", "preset-value", "wrap_mode0 = 'wrap'", 3},
    {"fail/no_spaces.slangp", "preset-syntax", "'shaders=1' is not read by RetroArch", 2},
    {"fail/name_clash.slangp", "name-clash", "pass 0's alias 'Palette': 'Palette' is already User0's name", 1},
};

INSTANTIATE_TEST_SUITE_P(Cases, SlangCheckFails, testing::ValuesIn(kFailCases),
                         [](const testing::TestParamInfo<FailCase>& info) {
                           std::string name = info.param.args;
                           name = name.substr(name.find('/') + 1);
                           for (char& ch : name)
                             if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(SlangCheckFails, BadValuesNameEachKey) {
  ToolRun r = run("--quiet fail/bad_values.slangp");
  EXPECT_TRUE(contains(r.out, "line 5: filter_linear0 = 'yes': not a boolean")) << r.out;
  EXPECT_TRUE(contains(r.out, "line 6: scale_type0 = 'screen': not a scale type")) << r.out;
}

TEST(SlangCheckFails, CompileErrorsAreGlslangsOwnWords) {
  ToolRun r = run("--quiet fail/version_120.slang");
  EXPECT_TRUE(contains(r.out, "fail/version_120.slang: error: the vertex stage does not compile; glslang says: "
                              "[version-unsupported]\nERROR: #version: Desktop shaders for Vulkan SPIR-V require "
                              "version 140 or higher\n"))
      << r.out;
}

TEST(SlangCheckFails, JsonReportCarriesTheRule) {
  ToolRun r = run("--json fail/push_too_big.slang");
  ASSERT_EQ(r.status, 1) << r.out;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["exit"], 1);
  ASSERT_EQ(j["passes"].size(), 1u);
  EXPECT_EQ(j["passes"][0]["push"]["size"], 144);
  ASSERT_EQ(j["passes"][0]["issues"].size(), 1u);
  EXPECT_EQ(j["passes"][0]["issues"][0]["rule"], "push-size");
}

TEST(SlangCheckUsage, NoArgumentsIsBadUsage) {
  ToolRun r = run("");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.out, "usage: cgvk-slang-check")) << r.out;
}

TEST(SlangCheckUsage, UnknownOptionIsBadUsage) {
  ToolRun r = run("--strict single.slang");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(contains(r.out, "unknown option '--strict'")) << r.out;
}

TEST(SlangCheckUsage, UnreadableInputIsStatusTwo) {
  ToolRun r = run("no_such.slangp single.slang");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "no_such.slangp: error: cannot read no_such.slangp [input]")) << r.out;
  EXPECT_TRUE(contains(r.out, "single.slang: ok (")) << r.out;  // the other input is still checked
}

TEST(SlangCheckUsage, ReferencingPresetIsNotChecked) {
  ToolRun r = run("fail/reference.slangp");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "presets that reference or include other files are not checked")) << r.out;
}

}  // namespace
