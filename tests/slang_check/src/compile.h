// Compiling one stage with glslang as RetroArch's glslang.cpp does: GLSL with
// default version 100 and no profile (the #version line decides), Vulkan and
// SPIR-V rules, no includer, one shader linked alone, then GlslangToSpv with
// its default options (no optimizer).
#pragma once

#include "slang_source.h"

#include <cstdint>
#include <string>
#include <vector>

namespace slang_check {

struct CompileResult {
  bool ok = false;
  std::string log;  // glslang's info logs, verbatim
  std::vector<uint32_t> spirv;
};

// glslang's process-wide state, for the checker's lifetime.
class GlslangProcess {
public:
  GlslangProcess();
  ~GlslangProcess();
  GlslangProcess(const GlslangProcess&) = delete;
  GlslangProcess& operator=(const GlslangProcess&) = delete;
};

CompileResult compileStage(const std::string& source, Stage stage);

}  // namespace slang_check
