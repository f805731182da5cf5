// cgvk-run's command line: usage errors exit 2 with the usage text, a
// compile error exits 1 with cgc-style diagnostics, -D/-U/-I reach the
// compiler, device failures exit 3. (The seed programs live in tests/e2e.)
#include <nlohmann/json.hpp>

#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

const std::string kRun = binPath("cgvk-run");

TEST(CgvkRun, CommandLineErrorsExitTwoWithUsage) {
  std::string out;
  EXPECT_EQ(runCommand(kRun, &out), 2);
  EXPECT_NE(out.find("cgvk-run: no source file given"), std::string::npos) << out;
  EXPECT_NE(out.find("usage: cgvk-run FILE.cg"), std::string::npos) << out;
  EXPECT_EQ(runCommand(kRun + " a.cg", &out), 2);
  EXPECT_NE(out.find("no job given (--job JOB.json)"), std::string::npos) << out;
  EXPECT_EQ(runCommand(kRun + " a.cg --job j.json --bogus", &out), 2);
  EXPECT_NE(out.find("unknown option '--bogus'"), std::string::npos) << out;
  EXPECT_EQ(runCommand(kRun + " a.cg --job", &out), 2);
  EXPECT_NE(out.find("--job needs a value"), std::string::npos) << out;
  EXPECT_EQ(runCommand(kRun + " a.cg b.cg --job j.json", &out), 2);
  EXPECT_NE(out.find("more than one source file"), std::string::npos) << out;
  EXPECT_EQ(runCommand(kRun + " --help", &out), 0);
  EXPECT_NE(out.find("usage: cgvk-run"), std::string::npos) << out;
}

TEST(CgvkRun, CompileErrorExitsOneWithDiagnostics) {
  TempDir dir("cgvk-run");
  std::string bad = dir.write("bad.cg", "void main(float4 p : POSITION, out float4 o : POSITION) { o = p +; }\n");
  std::string job = dir.write("job.json", R"({"inputs": {"POSITION": [[0, 0, 0, 1]]}})");
  std::string out;
  EXPECT_EQ(runCommand(kRun + " " + bad + " --job " + job, &out), 1);
  EXPECT_NE(out.find("bad.cg(1) : error C0000: "), std::string::npos) << out;  // cgc's "FILE(LINE) : error CNNNN: message"
}

// A scratch directory with a program, an include and a job.
class CgvkRunFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch.write("include/factor.h", "#ifndef FACTOR\n#define FACTOR 1\n#endif\n");
    scratch.write("scale.cg", R"(#include "factor.h"
void main(float2 p : POSITION, out float4 o : POSITION, uniform float4 bias) {
#ifdef NEGATE
  o = -float4(p * FACTOR, 0, 1) + bias;
#else
  o = float4(p * FACTOR, 0, 1) + bias;
#endif
}
)");
    scratch.write("job.json", R"({"uniforms": {"bias": [0, 0, 0.5, 0]}, "inputs": {"POSITION": [[1, 2], [3, 4]]}})");
    scratch.write("constant.cg", "void main(out float4 o : POSITION, uniform float4 v) { o = v; }\n");
    scratch.write("constant.json", R"({"uniforms": {"v": [1, 2, 3, 4]}, "vertexCount": 3})");
  }

  // Runs cgvk-run with `args`; returns the exit status, stdout in `out`
  // and stderr in `err`.
  int run(const std::string& args, std::string* out, std::string* err) {
    ToolRun r = runTool(kRun + " " + args);
    *out = r.out;
    *err = r.err;
    return r.status;
  }
  // The first output's values.
  static nlohmann::json values(const std::string& out) {
    nlohmann::json doc = nlohmann::json::parse(out, nullptr, false);
    if (!doc.is_object()) return "not JSON: " + out;
    return doc["outputs"][0]["values"];
  }

  TempDir scratch{"cgvk-run"};
  const std::string dir = scratch.root();
};

TEST_F(CgvkRunFiles, DefinesAndIncludesReachTheCompiler) {
  std::string out, err;
  const std::string common = dir + "/scale.cg -I" + dir + "/include --validation --job " + dir + "/job.json";
  ASSERT_EQ(run(common, &out, &err), 0) << err;
  EXPECT_EQ(values(out), nlohmann::json::parse("[[1, 2, 0.5, 1], [3, 4, 0.5, 1]]"));
  ASSERT_EQ(run(common + " -DFACTOR=3 -DNEGATE", &out, &err), 0) << err;
  EXPECT_EQ(values(out), nlohmann::json::parse("[[-3, -6, 0.5, -1], [-9, -12, 0.5, -1]]"));
  ASSERT_EQ(run(common + " -DNEGATE -UNEGATE", &out, &err), 0) << err;
  EXPECT_EQ(values(out), nlohmann::json::parse("[[1, 2, 0.5, 1], [3, 4, 0.5, 1]]"));
  EXPECT_EQ(run(dir + "/scale.cg --job " + dir + "/job.json", &out, &err), 1) << "the include is not found without -I";
  EXPECT_NE(err.find("scale.cg(1) : error"), std::string::npos) << err;
}

// -O0 .. -O3 set cgc's optimization levels: the program runs to the same
// values at each. Other levels, and -O with --spirv (a module runs as it
// is), are usage errors.
TEST_F(CgvkRunFiles, OptimizationLevelsRunTheSameProgram) {
  std::string out, err;
  const std::string common = dir + "/scale.cg -I" + dir + "/include -DFACTOR=3 -DNEGATE --job " + dir + "/job.json";
  for (const char* level : {"-O0", "-O1", "-O2", "-O3"}) {
    SCOPED_TRACE(level);
    ASSERT_EQ(run(common + " " + level, &out, &err), 0) << err;
    EXPECT_EQ(values(out), nlohmann::json::parse("[[-3, -6, 0.5, -1], [-9, -12, 0.5, -1]]"));
  }
  EXPECT_EQ(run(common + " -O4", &out, &err), 2);
  EXPECT_NE(err.find("unknown option '-O4'"), std::string::npos) << err;
  EXPECT_EQ(run("--spirv " + dir + "/none.spv -O0 --job " + dir + "/job.json", &out, &err), 2);
  EXPECT_NE(err.find("-I and -O compile a source file"), std::string::npos) << err;
}

TEST_F(CgvkRunFiles, ProgramsWithoutInputsTakeVertexCount) {
  std::string out, err;
  ASSERT_EQ(run(dir + "/constant.cg --validation --job " + dir + "/constant.json", &out, &err), 0) << err;
  EXPECT_EQ(values(out), nlohmann::json::parse("[[1, 2, 3, 4], [1, 2, 3, 4], [1, 2, 3, 4]]"));
}

TEST_F(CgvkRunFiles, DeviceAndJobFileFailuresAreNamed) {
  std::string out, err;
  const std::string program = dir + "/constant.cg --job " + dir + "/constant.json";
  EXPECT_EQ(run(program + " --device NoSuchGpu", &out, &err), 3);
  // Every device present is listed; the tests' own is among them.
  const DeviceInfo& here = testDeviceInfo();
  EXPECT_NE(err.find("cgvk-run: no Vulkan device matches 'NoSuchGpu'; devices present: "), std::string::npos) << err;
  EXPECT_NE(err.find(std::to_string(here.index) + ": " + here.name), std::string::npos) << err;
  EXPECT_TRUE(out.empty()) << out;
  EXPECT_EQ(runCommand("CGVK_DEVICE=9 " + kRun + " " + program, &out), 3);
  EXPECT_NE(out.find("no Vulkan device with index 9"), std::string::npos) << out;
  EXPECT_EQ(runCommand("CGVK_VULKAN_LOADER=/nonexistent/libvulkan.so.1 " + kRun + " " + program, &out), 3);
  EXPECT_NE(out.find("cgvk-run: no Vulkan loader: cannot open /nonexistent/libvulkan.so.1 ("), std::string::npos) << out;
  EXPECT_EQ(run(dir + "/constant.cg --job " + dir + "/missing.json", &out, &err), 2);
  EXPECT_EQ(err, "cgvk-run: " + dir + "/missing.json: cannot read the file: No such file or directory\n");
}

}  // namespace
}  // namespace cgvk
