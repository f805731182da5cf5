// libFuzzer target: cgvk-run's job reader (runtime/job/job.h) on raw bytes,
// checked against the reflection of the seed programs. A job it cannot run
// must end in JobError with a message; any other exception, a crash or a
// hang is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cgvk/compiler.h"
#include "job/job.h"
#include "support/files.h"

namespace {

// The programs whose interfaces jobs are checked against: structs, matrices
// and vectors of several widths (C6E4v), plain vectors (C6E3v).
std::vector<cgvk::Reflection> reflections;

void addProgram(const char* file, const char* entry) {
  cgvk::CompileOptions o;
  o.entry = entry;
  o.optimizationLevel = 0;
  cgvk::CompileResult r = cgvk::compileFile(cgvk::test::sourcePath(file), o);
  if (!r.ok()) {
    std::fprintf(stderr, "fuzz_job: %s does not compile:\n%s", file,
                 cgvk::renderDiagnostics(r.diagnostics, cgvk::DiagnosticFormat::Cgc).c_str());
    std::abort();
  }
  reflections.push_back(std::move(r.reflection));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  addProgram("samples/keyframe/C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame");
  addProgram("samples/keyframe/C6E3v_keyFrame.cg", "C6E3v_keyFrame");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const cgvk::Reflection& reflection : reflections) {
    try {
      cgvk::run::Job job = cgvk::run::parseJob(text, reflection);
      // What parseJob accepts, applyJob takes as it is: every input given,
      // all with one vertex count.
      for (const cgvk::run::InputValue& in : job.inputs) {
        size_t values = in.integers ? in.ints.size() : in.floats.size();
        if (in.varying >= reflection.inputs.size() || values != size_t{job.vertexCount} * in.components) {
          std::fprintf(stderr, "fuzz_job: input '%s' holds %zu values for %u vertices of %u components\n",
                       in.key.c_str(), values, job.vertexCount, in.components);
          std::abort();
        }
      }
    } catch (const cgvk::run::JobError& e) {
      if (!*e.what()) {
        std::fprintf(stderr, "fuzz_job: JobError without a message\n");
        std::abort();
      }
    }
  }
  return 0;
}
