// A preset's passes as sources and programs; see passes.h.
#include "preset/passes.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cgvk/runtime.h"

namespace cgvk::preset {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

CompileOptions passOptions(const std::string& path, Stage stage) {
  CompileOptions o;
  o.entry = stage == Stage::Vertex ? "main_vertex" : "main_fragment";
  o.stage = stage;
  o.vertexMode = VertexOutputMode::Graphics;
  o.defines.push_back({"PARAMETER_UNIFORM", "1"});
  o.includeDirs.push_back(std::filesystem::path(path).parent_path().string());
  o.noWarnings = true;  // the collection's warnings are not the user's to fix
  return o;
}

}  // namespace

std::vector<PassSource> readPassSources(const Preset& preset, std::vector<Parameter>& parameters,
                                        std::vector<std::string>& warnings) {
  std::vector<PassSource> sources;
  for (size_t i = 0; i < preset.passes.size(); ++i) {
    const Pass& p = preset.passes[i];
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p.shaderPath, ec))
      throw PresetError(preset.file, p.shaderLine, "shader" + std::to_string(i) + ": cannot open '" + p.shaderPath + "'");
    PassSource s{readText(p.shaderPath), p.shaderPath};
    mergeParameters(parameters, scanParameters(s.text, s.path));
    sources.push_back(std::move(s));
  }
  for (std::string& w : applyPresetValues(parameters, preset)) warnings.push_back(std::move(w));
  return sources;
}

CompileResult compilePass(const PassSource& source, Stage stage, uint32_t index,
                          const std::vector<std::string>& aliases) {
  CompileOptions o = passOptions(source.path, stage);
  for (const std::string& a : aliases)
    if (!a.empty()) o.defines.push_back({a + "_ALIAS", "1"});
  CompileResult r = compile(source.text, source.path, o);
  if (!r.ok())
    throw CompileError("pass " + std::to_string(index) + ": cannot compile " +
                           (stage == Stage::Vertex ? "main_vertex" : "main_fragment") + " of '" + source.path + "'",
                       std::move(r.diagnostics));
  return r;
}

std::vector<std::string> passAliases(const Preset& preset) {
  std::vector<std::string> out;
  for (const Pass& p : preset.passes) out.push_back(p.alias);
  return out;
}

std::vector<std::string> lookupNames(const Preset& preset) {
  std::vector<std::string> out;
  for (const LookupTexture& t : preset.textures) out.push_back(t.name);
  return out;
}

}  // namespace cgvk::preset
