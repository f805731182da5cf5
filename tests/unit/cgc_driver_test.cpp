// cgc run in process: exit statuses, where output goes, -E and -M, and the
// messages of bad command lines. Compiles of whole programs are tested by
// the lit tests in tests/cgc.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cgc_driver.h"
#include "support/files.h"

namespace cgvk::cgc {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string out, err;
};

Result cgc(std::vector<std::string> args, const std::string& stdinText = "") {
  std::istringstream in(stdinText);
  std::ostringstream out, err;
  int status = runCgc(args, in, out, err);
  return {status, out.str(), err.str()};
}

// A folder with a program and an include, removed at the end of the test.
class CgcDriver : public ::testing::Test {
 protected:
  void SetUp() override {
    write("inc/scale.cgh", "#define SCALE 2.0\n");
    write("main.cg", "#include \"scale.cgh\"\nfloat4 main(float4 p : POSITION) : POSITION { return p * SCALE * K; }\n");
  }
  void write(const std::string& name, const std::string& text) { scratch_.write(name, text); }
  std::string path(const std::string& name) const { return scratch_.path(name); }
  std::string read(const std::string& name) const { return scratch_.read(name); }
  test::TempDir scratch_{"cgc-driver"};
  const fs::path dir_ = scratch_.root();
};

TEST_F(CgcDriver, HelpAndVersionGoToStdout) {
  Result h = cgc({"-help"});
  EXPECT_EQ(h.status, kExitSuccess);
  EXPECT_EQ(h.out.rfind("usage: cgc", 0), 0u);
  EXPECT_EQ(h.err, "");
  Result v = cgc({"-v"});
  EXPECT_EQ(v.status, kExitSuccess);
  EXPECT_EQ(v.out.rfind("cgc version ", 0), 0u);
}

TEST_F(CgcDriver, MalformedCommandLinesExitTwo) {
  for (auto args : std::vector<std::vector<std::string>>{
           {"-bogus", path("main.cg")}, {path("main.cg"), "-o"}, {}, {path("main.cg"), path("main.cg")},
           {"-O5", path("main.cg")}, {"-profile", "glslv", "-po", "version=999", path("main.cg")},
           {"-po", "frobs=1", path("main.cg")}}) {
    Result r = cgc(args);
    EXPECT_EQ(r.status, kExitUsage) << r.err;
    EXPECT_EQ(r.err.rfind("cgc: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST_F(CgcDriver, UnreadableInputsExitTwo) {
  Result missing = cgc({path("nope.cg")});
  EXPECT_EQ(missing.status, kExitUsage);
  EXPECT_NE(missing.err.find("cannot read input file"), std::string::npos) << missing.err;
  Result folder = cgc({dir_.string()});
  EXPECT_EQ(folder.status, kExitUsage);
  EXPECT_NE(folder.err.find("it is a directory"), std::string::npos) << folder.err;
}

TEST_F(CgcDriver, EndlessInputsStopAtTheSizeLimit) {
  Result zero = cgc({"/dev/zero"});
  EXPECT_EQ(zero.status, kExitUsage);
  EXPECT_NE(zero.err.find("input '/dev/zero' is larger than the limit of 64 MiB"), std::string::npos) << zero.err;
  Result big = cgc({"-"}, std::string((size_t{64} << 20) + 1, ' '));
  EXPECT_EQ(big.status, kExitUsage);
  EXPECT_NE(big.err.find("input '-' is larger than the limit"), std::string::npos) << big.err;
}

TEST_F(CgcDriver, UnknownProfilesExitOneBeforeReadingTheFile) {
  Result r = cgc({"-profile", "arbvp1", path("nope.cg")});
  EXPECT_EQ(r.status, kExitProgramError);
  EXPECT_NE(r.err.find("'arbvp1' is one of NVIDIA's hardware profiles"), std::string::npos) << r.err;
}

TEST_F(CgcDriver, PreprocessOnly) {
  Result r = cgc({"-E", "-P", "-I", path("inc"), "-DK=3", path("main.cg")});
  EXPECT_EQ(r.status, kExitSuccess) << r.err;
  EXPECT_NE(r.out.find("return p * 2.0 * 3;"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("#line"), std::string::npos) << r.out;
  Result markers = cgc({"-E", "-I", path("inc"), path("main.cg")});
  EXPECT_EQ(markers.status, kExitSuccess) << markers.err;
  EXPECT_NE(markers.out.find("#line"), std::string::npos) << markers.out;
  Result toFile = cgc({"-E", "-I", path("inc"), "-o", path("out.i"), path("main.cg")});
  EXPECT_EQ(toFile.status, kExitSuccess) << toFile.err;
  EXPECT_EQ(toFile.out, "");
  EXPECT_EQ(read("out.i"), markers.out);
}

TEST_F(CgcDriver, PreprocessStdin) {
  Result r = cgc({"-E", "-P", "-DK=4", "-"}, "float k = K;\n");
  EXPECT_EQ(r.status, kExitSuccess) << r.err;
  EXPECT_NE(r.out.find("float k = 4;"), std::string::npos) << r.out;
}

TEST_F(CgcDriver, MissingIncludeIsAnErrorInTheProgram) {
  Result r = cgc({"-E", path("main.cg")});
  EXPECT_EQ(r.status, kExitProgramError);
  EXPECT_NE(r.err.find("main.cg(1) : error C0102"), std::string::npos) << r.err;
  Result json = cgc({"-E", "-fdiagnostics-format=json", path("main.cg")});
  EXPECT_EQ(json.status, kExitProgramError);
  EXPECT_EQ(json.err.rfind("[", 0), 0u) << json.err;
  EXPECT_NE(json.err.find("\"code\": \"C0102\""), std::string::npos) << json.err;
}

TEST_F(CgcDriver, DependencyRules) {
  Result r = cgc({"-M", "-MP", "-I", path("inc"), path("main.cg")});
  EXPECT_EQ(r.status, kExitSuccess) << r.err;
  std::string inc = path("inc/scale.cgh");
  EXPECT_EQ(r.out, "main.spv: \\\n " + path("main.cg") + " \\\n " + inc + "\n\n" + inc + ":\n");
  Result mf = cgc({"-M", "-MF", path("main.d"), "-MT", "t", "-I", path("inc"), path("main.cg")});
  EXPECT_EQ(mf.status, kExitSuccess) << mf.err;
  EXPECT_EQ(mf.out, "");
  EXPECT_EQ(read("main.d"), "t: \\\n " + path("main.cg") + " \\\n " + inc + "\n");
}

// "-" names standard output for -l, -reflect and -MF as it does for -o; the
// working directory gets no file called "-".
TEST_F(CgcDriver, DashIsStandardOutputForEveryFileOption) {
  fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  std::vector<std::string> common = {"-DK=1", "-I", path("inc"), "-o", path("main.spv")};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), common.begin(), common.end());
    more.push_back(path("main.cg"));
    return cgc(more);
  };
  Result l = with({"-l", "-"});
  Result j = with({"-reflect", "-"});
  Result d = cgc({"-M", "-MF", "-", "-MT", "t", "-I", path("inc"), path("main.cg")});
  Result bad = cgc({"-l", "-", "-DK=", path("main.cg")});  // a program error: the listing holds it
  bool dashFile = fs::exists(dir_ / "-");
  fs::current_path(cwd);
  EXPECT_FALSE(dashFile);
  EXPECT_EQ(l.status, kExitSuccess) << l.err;
  EXPECT_EQ(l.out.rfind("# cgc version ", 0), 0u) << l.out;
  EXPECT_EQ(j.status, kExitSuccess) << j.err;
  EXPECT_EQ(j.out.rfind("{", 0), 0u) << j.out;
  EXPECT_NE(j.out.find("\"entry\": \"main\""), std::string::npos) << j.out;
  EXPECT_EQ(d.status, kExitSuccess) << d.err;
  EXPECT_EQ(d.out, "t: \\\n " + path("main.cg") + " \\\n " + path("inc/scale.cgh") + "\n");
  EXPECT_EQ(bad.status, kExitProgramError);
  EXPECT_NE(bad.out.find("error"), std::string::npos) << bad.out;
  EXPECT_NE(bad.err.find("error"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace cgvk::cgc
