// cgvk-run's command line: usage errors exit 2 with the usage text, a
// compile error exits 1 with cgc-style diagnostics. (Runs through real
// programs live in tests/e2e.)
#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::testing;

const std::string kRun = std::string(CGVK_BIN_DIR) + "/cgvk-run";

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
  std::string dir = tempDir();
  ASSERT_FALSE(dir.empty());
  writeFile(dir + "/bad.cg", "void main(float4 p : POSITION, out float4 o : POSITION) { o = p +; }\n");
  writeFile(dir + "/job.json", R"({"inputs": {"POSITION": [[0, 0, 0, 1]]}})");
  std::string out;
  EXPECT_EQ(runCommand(kRun + " " + dir + "/bad.cg --job " + dir + "/job.json", &out), 1);
  EXPECT_NE(out.find("bad.cg"), std::string::npos) << out;
  EXPECT_NE(out.find(": error C"), std::string::npos) << out;  // cgc's "FILE(LINE) : error CNNNN: message"
  runCommand("rm -rf " + dir);
}

}  // namespace
}  // namespace cgvk
