// Converting presets and shaders; see convert.h.
//
//   preset --readPreset--> passes --compilePass--> SPIR-V + reflection (each stage)
//          --bindPass--> libretro's names --convertPass--> GLSL under the host's names
//          --passFileText / presetText--> files
#include "convert/convert.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "convert/formats.h"
#include "convert/pass.h"
#include "preset/bindings.h"
#include "preset/passes.h"

namespace cgvk::convert {
namespace {

namespace fs = std::filesystem;

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw ConvertError("cannot write '" + path.string() + "'");
}

const char* extension(Format f, bool presetFile) {
  if (f == Format::Slang) return presetFile ? ".slangp" : ".slang";
  return presetFile ? ".glslp" : ".glsl";
}

// The parameters a pass's file declares, and any other it reads (declared
// by another pass's file: slang wants each declared where it is read).
// RetroArch's GLSL driver lists a parameter once for each pass file that
// declares it, gives the preset's value to the first entry only and sets
// every entry by name in every pass, the last one winning: there each is
// declared once, by the first pass that has it (`declared` holds those).
std::vector<preset::Parameter> passParameters(const preset::PassSource& source,
                                              const std::vector<preset::Parameter>& all, const PassText& text,
                                              std::vector<std::string>* declared) {
  std::vector<preset::Parameter> out;
  for (const preset::Parameter& p : preset::scanParameters(source.text, source.path)) {
    bool dup = false;
    for (const preset::Parameter& q : out) dup = dup || q.name == p.name;
    if (!dup) out.push_back(p);
  }
  for (const HostValue& v : text.values)
    for (const preset::Parameter& p : all) {
      if (p.name != v.name) continue;
      bool have = false;
      for (const preset::Parameter& q : out) have = have || q.name == p.name;
      if (!have) out.push_back(p);
    }
  if (declared) {
    std::erase_if(out, [&](const preset::Parameter& p) {
      return std::find(declared->begin(), declared->end(), p.name) != declared->end();
    });
    for (const preset::Parameter& p : out) declared->push_back(p.name);
  }
  return out;
}

struct Converted {
  std::string text;
  std::string summary;
  std::vector<std::string> warnings;
};

Converted convertOne(Format format, const preset::Preset& p, const std::vector<preset::PassSource>& sources,
                     const std::vector<preset::Parameter>& parameters, uint32_t i,
                     std::vector<std::string>* declared) {
  const std::string where = "pass " + std::to_string(i) + " (" + sources[i].path + ")";
  CompileResult v = preset::compilePass(sources[i], Stage::Vertex, i, preset::passAliases(p));
  CompileResult f = preset::compilePass(sources[i], Stage::Fragment, i, preset::passAliases(p));
  preset::PassBindings b = preset::bindPass(v.reflection, f.reflection, i, preset::passAliases(p),
                                            preset::lookupNames(p), parameters);
  PassText text;
  try {
    text = convertPass(format, v, f, b, format == Format::Slang ? &slangDeclarations : &glslDeclarations);
  } catch (const ConvertError& e) {
    throw ConvertError(where + ": " + e.what());
  }
  PassFile file;
  file.source = fs::path(sources[i].path).filename().string();
  if (i < p.passes.size()) {
    file.alias = p.passes[i].alias;
    file.floatFramebuffer = p.passes[i].floatFramebuffer;
    file.srgbFramebuffer = p.passes[i].srgbFramebuffer;
  }
  file.parameters = passParameters(sources[i], parameters, text, format == Format::Glsl ? declared : nullptr);
  Converted out;
  out.text = passFileText(format, file, text);
  out.summary = std::to_string(text.values.size()) + " host values, " + std::to_string(text.samplers.size()) + " samplers";
  for (const std::string& w : text.warnings) out.warnings.push_back(where + ": " + w);
  return out;
}

std::string stem(const std::string& path) { return fs::path(path).stem().string(); }

}  // namespace

Summary convertPreset(const std::string& cgp, const Options& options) {
  preset::Preset p = preset::loadPreset(cgp);
  Summary summary;
  std::vector<preset::Parameter> parameters;
  std::vector<preset::PassSource> sources = preset::readPassSources(p, parameters, summary.warnings);

  const fs::path dir(options.output);
  const std::string name = stem(cgp);
  const fs::path passDir = dir / name;
  std::error_code ec;
  fs::create_directories(passDir, ec);
  if (ec) throw ConvertError("cannot create '" + passDir.string() + "': " + ec.message());

  std::vector<std::string> shaders, textures, declared;
  for (uint32_t i = 0; i < sources.size(); ++i) {
    Converted c = convertOne(options.format, p, sources, parameters, i, &declared);
    // Each pass its own file: one shader used by two passes binds different names in each.
    std::string file = stem(sources[i].path);
    for (const std::string& s : shaders)
      if (s == name + "/" + file + extension(options.format, false)) file += "-pass" + std::to_string(i);
    file += extension(options.format, false);
    writeFile(passDir / file, c.text);
    shaders.push_back(name + "/" + file);
    summary.passes.push_back("pass " + std::to_string(i) + ": " + p.passes[i].shader + " -> " + shaders.back() + " (" +
                             c.summary + ")");
    for (std::string& w : c.warnings) summary.warnings.push_back(std::move(w));
  }
  for (const preset::LookupTexture& t : p.textures) {
    if (options.copyTextures) {
      const fs::path to = passDir / fs::path(t.path).filename();
      fs::copy_file(t.path, to, fs::copy_options::overwrite_existing, ec);
      if (ec) throw ConvertError("lookup texture '" + t.name + "': cannot copy '" + t.path + "': " + ec.message());
      textures.push_back(name + "/" + to.filename().string());
    } else {
      textures.push_back(fs::relative(fs::absolute(t.path), fs::absolute(dir)).generic_string());
    }
  }
  // Values of parameters no pass declares stay behind (the runner warned of them).
  std::erase_if(p.parameters, [&](const preset::ParameterValue& v) {
    return std::none_of(parameters.begin(), parameters.end(), [&](const preset::Parameter& q) { return q.name == v.name; });
  });
  summary.preset = (dir / (name + extension(options.format, true))).string();
  writeFile(summary.preset, presetText(p, shaders, textures));
  return summary;
}

Summary convertShader(const std::string& cg, const Options& options) {
  std::error_code ec;
  if (!fs::is_regular_file(cg, ec)) throw ConvertError("cannot open '" + cg + "'");
  preset::Preset p;
  p.file = cg;
  preset::Pass pass;
  pass.shader = fs::path(cg).filename().string();
  pass.shaderPath = cg;
  p.passes.push_back(pass);
  Summary summary;
  std::vector<preset::Parameter> parameters;
  std::vector<preset::PassSource> sources = preset::readPassSources(p, parameters, summary.warnings);
  Converted c = convertOne(options.format, p, sources, parameters, 0, nullptr);
  writeFile(options.output, c.text);
  summary.passes.push_back("pass 0: " + pass.shader + " -> " + options.output + " (" + c.summary + ")");
  for (std::string& w : c.warnings) summary.warnings.push_back(std::move(w));
  summary.preset = options.output;
  return summary;
}

}  // namespace cgvk::convert
