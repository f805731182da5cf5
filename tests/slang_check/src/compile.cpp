#include "compile.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

namespace slang_check {

GlslangProcess::GlslangProcess() { glslang::InitializeProcess(); }
GlslangProcess::~GlslangProcess() { glslang::FinalizeProcess(); }

CompileResult compileStage(const std::string& source, Stage stage) {
  CompileResult result;
  EShLanguage language = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(language);
  const char* text = source.c_str();
  shader.setStrings(&text, 1);
  auto messages = static_cast<EShMessages>(EShMsgDefault | EShMsgVulkanRules | EShMsgSpvRules);
  // glslang's default limits are the table RetroArch passes (its DefaultConfig).
  const TBuiltInResource* resources = GetDefaultResources();
  glslang::TShader::ForbidIncluder noIncludes;
  if (!shader.parse(resources, 100, ENoProfile, false, false, messages, noIncludes)) {
    result.log = std::string(shader.getInfoLog()) + shader.getInfoDebugLog();
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.log = std::string(program.getInfoLog()) + program.getInfoDebugLog();
    return result;
  }
  result.log = shader.getInfoLog();  // warnings, if any
  glslang::GlslangToSpv(*program.getIntermediate(language), result.spirv);
  result.ok = !result.spirv.empty();
  return result;
}

}  // namespace slang_check
