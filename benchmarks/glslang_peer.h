// glslang's library as the peer compiler: HLSL source to SPIR-V in process
// (TShader parse + GlslangToSpv), as glslangValidator -D -V does.
#pragma once

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgvk::bench {

struct GlslangProcess {
  GlslangProcess() { glslang::InitializeProcess(); }
  ~GlslangProcess() { glslang::FinalizeProcess(); }
};

// Compiles `source` (HLSL) for `stage` with entry `entry`; `optimize` runs
// glslang's spirv-opt pipeline (glslangValidator without -Od), `validate`
// its spirv-val run (glslangValidator --spirv-val, SpvOptions::validate).
// `entry` names the module's entry point, `sourceEntry` the HLSL function.
inline std::vector<uint32_t> glslangCompileEntry(const std::string& source, const std::string& entry,
                                                 const std::string& sourceEntry, bool optimize,
                                                 EShLanguage stage = EShLangCompute, bool validate = false) {
  glslang::TShader shader(stage);
  const char* text = source.c_str();
  shader.setStrings(&text, 1);
  shader.setEntryPoint(entry.c_str());
  shader.setSourceEntryPoint(sourceEntry.c_str());
  shader.setEnvInput(glslang::EShSourceHlsl, stage, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  const auto messages = static_cast<EShMessages>(EShMsgReadHlsl | EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 100, false, messages))
    throw std::runtime_error(std::string("glslang: ") + shader.getInfoLog());
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) throw std::runtime_error(std::string("glslang link: ") + program.getInfoLog());
  std::vector<uint32_t> spirv;
  glslang::SpvOptions options;
  options.disableOptimizer = !optimize;
  options.optimizeSize = false;
  options.validate = validate;
  glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &options);
  return spirv;
}

inline std::vector<uint32_t> glslangCompile(const std::string& source, const std::string& entry, bool optimize,
                                            bool validate = false) {
  return glslangCompileEntry(source, entry, entry, optimize, EShLangVertex, validate);
}

}  // namespace cgvk::bench
