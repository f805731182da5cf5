// Shared set-up for rendering tests: one lavapipe device with validation on
// (any message fails the draw that caused it), the test programs, and the
// samples run headless.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cgvk/render.h"
#include "support/device.h"
#include "support/files.h"
#include "support/process.h"

namespace cgvk::test {

inline std::shared_ptr<Device> renderDevice() { return sharedDevice(); }

inline std::string programPath(const std::string& name) { return sourcePath("tests/render/programs/" + name); }

// A sample of samples/ run headless: skipped where the build has none
// (CGVK_BUILD_SAMPLES=OFF, which leaves out all of them, so one stands for
// all), its pictures written to `out`, a folder of the test's own.
class SampleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(binPath("cgvk_keyframe"))) GTEST_SKIP() << "the samples are not built (CGVK_BUILD_SAMPLES=OFF)";
  }
  // Runs the sample program `name` with `args`; its exit status.
  int runSample(const std::string& name, const std::string& args) const {
    return runCommand(binPath(name) + " --out " + out + " " + args + " > /dev/null");
  }
  TempDir folder{"sample"};
  const std::string out = folder.root();
};

// A sample that animates the MD2 model of Debian's assimp-testmodels: skipped without it too.
class FaerieSampleTest : public SampleTest {
 protected:
  void SetUp() override {
    SampleTest::SetUp();
    if (!IsSkipped() && !std::filesystem::exists(model)) GTEST_SKIP() << "assimp-testmodels is not installed";
  }
  const std::string model = "/usr/share/assimp/models/MD2/faerie.md2";
};

inline std::shared_ptr<RenderProgram> flatPair(const char* fragmentEntry, RenderOptions options = {}) {
  return RenderProgram::fromFiles(renderDevice(), programPath("flat.cg"), "flatV", programPath("flat.cg"),
                                  fragmentEntry, std::move(options));
}

// Two triangles covering the clip-space rectangle x0..x1, y0..y1 at depth z.
inline std::vector<float> rect(float x0, float y0, float x1, float y1, float z = 0.0f) {
  return {x0, y0, z, 1, x1, y0, z, 1, x1, y1, z, 1, x0, y0, z, 1, x1, y1, z, 1, x0, y1, z, 1};
}

// The message of the cgvk::Error `f` throws, or "(no error)".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

inline std::vector<float> repeat(std::vector<float> one, size_t times) {
  std::vector<float> out;
  for (size_t i = 0; i < times; ++i) out.insert(out.end(), one.begin(), one.end());
  return out;
}

}  // namespace cgvk::test
