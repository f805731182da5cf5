// libFuzzer target: the whole compile. The entry point is always `main`
// (the seed corpus renames each program's entry with `#define NAME main`).
//
// The oracle: no crash, hang or leak; no internal compiler error (compile()
// reports invalid SPIR-V from lowering as one); and every module compile()
// returns, optimized or not, passes spirv-val.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <spirv-tools/libspirv.hpp>

#include "cgvk/compiler.h"
#include "fuzz_support.h"

namespace {

spv_target_env targetEnv(const std::string& name) {
  if (name == "vulkan1.1") return SPV_ENV_VULKAN_1_1;
  if (name == "vulkan1.2") return SPV_ENV_VULKAN_1_2;
  if (name == "vulkan1.3") return SPV_ENV_VULKAN_1_3;
  return SPV_ENV_VULKAN_1_0;
}

// Compiles once; returns whether a module came out (and was checked).
bool compileAndCheck(std::string_view source, const cgvk::CompileOptions& options, const char* what) {
  cgvk::CompileResult r = cgvk::compile(source, "/nonexistent/fuzz.cg", options);
  cgvk::test::abortOnInternalError(r.diagnostics, what);
  cgvk::test::abortOnEmptyDiagnostic(r.diagnostics, what);
  (void)cgvk::renderDiagnostics(r.diagnostics, cgvk::DiagnosticFormat::Cgc);
  if (!r.ok()) {
    if (!r.spirv.empty()) {
      std::fprintf(stderr, "%s: a module came back with errors\n", what);
      std::abort();
    }
    return false;
  }
  spvtools::SpirvTools tools(targetEnv(options.targetEnv));
  std::string messages;
  tools.SetMessageConsumer([&](spv_message_level_t, const char*, const spv_position_t& at, const char* m) {
    messages += "word " + std::to_string(at.index) + ": " + m + "\n";
  });
  if (!tools.Validate(r.spirv)) {
    std::fprintf(stderr, "%s: compile() returned a module that fails spirv-val:\n%s", what, messages.c_str());
    std::abort();
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view source(reinterpret_cast<const char*>(data), size);
  cgvk::CompileOptions o;
  o.entry = "main";
  o.optimizationLevel = 1;
  if (compileAndCheck(source, o, "vertex -O1")) {
    // -O1 validates only the optimized module: the front end's own is
    // checked at -O0, where it is the result.
    o.optimizationLevel = 0;
    compileAndCheck(source, o, "vertex -O0");
    // A program that compiles as a vertex program goes through the other two
    // wrappers as well: each lowers the interface in its own way.
    o.vertexMode = cgvk::VertexOutputMode::TransformFeedback;
    compileAndCheck(source, o, "vertex transform feedback -O0");
    o.vertexMode = cgvk::VertexOutputMode::Compute;
    compileAndCheck(source, o, "vertex compute -O0");
    o.computeVertices = 4;  // the shape the runtime takes on CPU devices
    o.computeWideStores = true;
    o.computeLocalSize = 256;
    compileAndCheck(source, o, "vertex compute, 4 vertices with 64-bit stores, workgroups of 256, -O0");
  } else {
    o.stage = cgvk::Stage::Fragment;
    if (compileAndCheck(source, o, "fragment -O1")) {
      o.optimizationLevel = 0;
      compileAndCheck(source, o, "fragment -O0");
    }
  }
  return 0;
}
