#include "preset.h"

#include "text.h"

#include <cctype>
#include <map>
#include <set>

namespace slang_check {
namespace {

struct Entry {
  std::string value;
  unsigned line = 0;
};

// The preset's keys as RetroArch's config reader (libretro-common
// file/config_file.c) sees them: a key is the run of printable characters at
// the line's start, then '=' after optional spaces, then a "quoted" value or
// a run of printable characters; '#' starts a comment outside quotes, and a
// line that starts with '#' is a comment or a directive. The first
// occurrence of a key wins.
class Config {
public:
  bool load(const std::filesystem::path& path, Issues& issues, std::string& unsupported) {
    std::optional<std::string> text = readFile(path);
    if (!text) return false;
    std::vector<std::string> lines = splitLines(*text);
    for (size_t n = 0; n < lines.size(); ++n) parseLine(lines[n], unsigned(n + 1), issues, unsupported);
    return true;
  }

  const Entry* find(const std::string& key) {
    auto it = entries_.find(key);
    if (it == entries_.end()) return nullptr;
    used_.insert(key);
    return &it->second;
  }

  const std::map<std::string, Entry>& entries() const { return entries_; }

private:
  void parseLine(std::string line, unsigned number, Issues& issues, std::string& unsupported) {
    if (!line.empty() && line[0] == '#') {
      std::string_view directive(line);
      directive.remove_prefix(1);
      if (startsWith(directive, "reference ") || startsWith(directive, "include "))
        unsupported = "line " + std::to_string(number) + ": " + std::string(trim(line)) +
                      ": presets that reference or include other files are not checked";
      return;
    }
    size_t hash = line.find('#');
    if (hash != std::string::npos) {
      size_t open = line.find('"');
      size_t close = open == std::string::npos ? open : line.find('"', open + 1);
      bool insideLiteral = open != std::string::npos && open < hash && close != std::string::npos && close > hash;
      if (!insideLiteral) line.erase(hash);
    }
    size_t i = 0;
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i == line.size()) return;
    size_t keyStart = i;
    while (i < line.size() && std::isgraph(static_cast<unsigned char>(line[i]))) ++i;
    std::string key = line.substr(keyStart, i - keyStart);
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i == line.size() || line[i] != '=') {
      std::string at = "line " + std::to_string(number) + ": " + quoteText(trim(line));
      size_t eq = key.find('=');
      if (eq != std::string::npos && isIdentifier(key.substr(0, eq)))
        issues.error("preset-syntax", at + " is not read by RetroArch: it reads the key up to the first space, so "
                                           "'key=value' needs a space before '='");
      else
        issues.warning("preset-syntax-ignored", at + " is not 'key = value'; RetroArch ignores the line");
      return;
    }
    ++i;
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::string value;
    if (i < line.size() && line[i] == '"') {
      size_t close = line.find('"', i + 1);
      value = line.substr(i + 1, close == std::string::npos ? std::string::npos : close - i - 1);
    } else {
      size_t start = i;
      while (i < line.size() && std::isgraph(static_cast<unsigned char>(line[i]))) ++i;
      value = line.substr(start, i - start);
    }
    if (entries_.count(key)) {
      issues.warning("preset-duplicate-key", "line " + std::to_string(number) + ": '" + key +
                                                 "' is set again; RetroArch keeps the first value (line " +
                                                 std::to_string(entries_[key].line) + ")");
      return;
    }
    entries_[key] = {value, number};
  }

  std::map<std::string, Entry> entries_;
  std::set<std::string> used_;
};

std::string where(const std::string& key, const Entry& e) {
  return "line " + std::to_string(e.line) + ": " + key + " = " + quoteText(e.value);
}

// config_get_bool: exactly "1", "0", "true" or "false".
void checkBool(Config& config, const std::string& key, Issues& issues, bool* out = nullptr) {
  const Entry* e = config.find(key);
  if (!e) return;
  if (e->value == "true" || e->value == "1") {
    if (out) *out = true;
  } else if (e->value == "false" || e->value == "0") {
    if (out) *out = false;
  } else {
    issues.error("preset-value", where(key, *e) + ": not a boolean (true, false, 1 or 0); RetroArch ignores it");
  }
}

void checkWrapMode(Config& config, const std::string& key, Issues& issues) {
  static const std::set<std::string> modes = {"clamp_to_border", "clamp_to_edge", "repeat", "mirrored_repeat"};
  const Entry* e = config.find(key);
  if (e && !modes.count(e->value))
    issues.error("preset-value", where(key, *e) +
                                     ": not a wrap mode (clamp_to_border, clamp_to_edge, repeat, mirrored_repeat); "
                                     "RetroArch falls back to clamp_to_border");
}

std::filesystem::path resolve(const std::filesystem::path& preset, const std::string& value) {
  std::filesystem::path p(value);
  if (p.is_absolute()) return p.lexically_normal();
  return (preset.parent_path() / p).lexically_normal();
}

bool fileExists(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec);
}

// video_shader_parse_pass: scale_type (or _x/_y) source|viewport|absolute,
// then scale (or scale_x/_y): an integer for absolute, a float otherwise.
void checkScale(Config& config, unsigned i, Issues& issues) {
  std::string n = std::to_string(i);
  std::string types[2];
  bool anyType = false;
  for (const char* key : {"scale_type", "scale_type_x", "scale_type_y"}) {
    const Entry* e = config.find(key + n);
    if (!e) continue;
    anyType = true;
    if (e->value != "source" && e->value != "viewport" && e->value != "absolute") {
      issues.error("preset-value", where(key + n, *e) +
                                       ": not a scale type (source, viewport, absolute); RetroArch rejects the preset");
      continue;
    }
    std::string k = key;
    if (k == "scale_type") types[0] = types[1] = e->value;
    else if (k == "scale_type_x" && types[0].empty()) types[0] = e->value;
    else if (k == "scale_type_y" && types[1].empty()) types[1] = e->value;
  }
  for (int axis = 0; axis < 2; ++axis) {
    std::string own = std::string(axis == 0 ? "scale_x" : "scale_y") + n;
    for (const std::string& key : {"scale" + n, own}) {
      const Entry* e = config.find(key);
      if (!e) continue;
      if (!anyType) {
        issues.warning("preset-scale-ignored", where(key, *e) + ": has no effect without scale_type" + n +
                                                   " (or scale_type_x" + n + "/scale_type_y" + n + ")");
        break;
      }
      if (types[axis] == "absolute") {
        // RetroArch reads it with strtol, so "640.0" is 640.
        std::optional<double> v = parseNumber(e->value);
        if (!v || *v < 1)
          issues.error("preset-value", where(key, *e) + ": an absolute scale must be a positive number of pixels");
        else if (*v != double(long(*v)))
          issues.warning("preset-scale-fraction", where(key, *e) + ": RetroArch reads an absolute scale as an integer (" +
                                                      std::to_string(long(*v)) + ")");
      } else {
        std::optional<double> v = parseNumber(e->value);
        if (!v || !(*v > 0))
          issues.error("preset-value", where(key, *e) + ": a " + (types[axis].empty() ? "source" : types[axis]) +
                                           " scale must be a positive number");
      }
      break;  // scaleN wins over scale_xN/scale_yN, as in RetroArch
    }
  }
}

void readPass(Config& config, Preset& preset, unsigned i, Issues& issues) {
  PresetPass pass;
  pass.index = i;
  std::string n = std::to_string(i);
  const Entry* shader = config.find("shader" + n);
  if (!shader) {
    pass.problem = "the preset has no shader" + n + " key";
  } else if (shader->value.empty()) {
    pass.problem = where("shader" + n, *shader) + ": empty path";
  } else {
    pass.shaderValue = shader->value;
    pass.shader = resolve(preset.path, shader->value);
    pass.shaderFound = fileExists(pass.shader);
    if (!pass.shaderFound)
      pass.problem = where("shader" + n, *shader) + ": no such file " + pass.shader.string();
    else if (pass.shader.extension() != ".slang")
      issues.error("preset-shader-type", where("shader" + n, *shader) +
                                             ": a .slangp preset's passes must be .slang files");
  }
  checkBool(config, "filter_linear" + n, issues);
  checkWrapMode(config, "wrap_mode" + n, issues);
  checkBool(config, "float_framebuffer" + n, issues, &pass.floatFramebuffer);
  checkBool(config, "srgb_framebuffer" + n, issues, &pass.srgbFramebuffer);
  checkBool(config, "mipmap_input" + n, issues);
  if (const Entry* e = config.find("frame_count_mod" + n)) {
    std::optional<long> v = parseInteger(e->value);
    if (!v || *v < 0)
      issues.error("preset-value", where("frame_count_mod" + n, *e) + ": not a non-negative integer");
  }
  if (const Entry* e = config.find("alias" + n)) {
    pass.alias = e->value;  // empty: no alias, as in RetroArch
    if (!e->value.empty() && !isIdentifier(e->value))
      issues.error("preset-value", where("alias" + n, *e) +
                                       ": an alias must be an identifier, since shaders name it as a sampler");
  }
  checkScale(config, i, issues);
  preset.passes.push_back(std::move(pass));
}

std::vector<std::string> splitList(const std::string& value) {
  std::vector<std::string> items;
  size_t start = 0;
  while (start <= value.size()) {
    size_t end = value.find(';', start);
    if (end == std::string::npos) end = value.size();
    if (end > start) items.push_back(value.substr(start, end - start));  // strtok skips empty items
    start = end + 1;
  }
  return items;
}

void readTextures(Config& config, Preset& preset, Issues& issues) {
  const Entry* list = config.find("textures");
  if (!list) return;
  std::set<std::string> seen;
  for (const std::string& id : splitList(list->value)) {
    if (preset.textures.size() == kMaxTextures) {
      issues.error("preset-limit", "textures: more than " + std::to_string(kMaxTextures) +
                                       " lookup textures; RetroArch reads only the first " +
                                       std::to_string(kMaxTextures));
      break;
    }
    if (!isIdentifier(id))
      issues.error("preset-value", "textures: " + quoteText(id) + " is not an identifier, so no sampler can name it");
    if (!seen.insert(id).second) issues.error("preset-value", "textures: " + quoteText(id) + " is listed twice");
    PresetTexture texture;
    texture.id = id;
    const Entry* path = config.find(id);
    if (!path) {
      issues.error("preset-missing-key", "texture '" + id + "' has no path key '" + id + "'");
    } else {
      texture.path = resolve(preset.path, path->value);
      texture.found = fileExists(texture.path);
      if (!texture.found)
        issues.error("preset-missing-file", where(id, *path) + ": no such file " + texture.path.string());
    }
    checkBool(config, id + "_linear", issues);
    checkWrapMode(config, id + "_wrap_mode", issues);
    checkBool(config, id + "_mipmap", issues);
    preset.textures.push_back(std::move(texture));
  }
}

void readParameters(Config& config, Preset& preset, Issues& issues) {
  const Entry* list = config.find("parameters");
  if (!list) return;
  for (const std::string& id : splitList(list->value)) {
    PresetParameterValue p;
    p.id = id;
    const Entry* e = config.find(id);
    if (!e) {
      issues.warning("preset-parameter-value", "parameters: '" + id + "' has no value key '" + id + "'");
    } else {
      p.line = e->line;
      p.value = parseNumber(e->value);
      if (!p.value) issues.error("preset-value", where(id, *e) + ": a parameter's value must be a number");
    }
    preset.parameters.push_back(std::move(p));
  }
}

}  // namespace

PresetRead readPreset(const std::filesystem::path& path) {
  PresetRead result;
  result.preset.path = path;
  Config config;
  std::string unsupported;
  if (!config.load(path, result.issues, unsupported)) {
    result.status = ReadStatus::Unreadable;
    result.why = "cannot read " + path.string();
    return result;
  }
  if (!unsupported.empty()) {
    result.status = ReadStatus::Unsupported;
    result.why = unsupported;
    return result;
  }
  Issues& issues = result.issues;
  const Entry* shaders = config.find("shaders");
  if (!shaders) {
    issues.error("preset-missing-key", "no 'shaders' key: RetroArch needs the number of passes");
    return result;
  }
  std::optional<long> count = parseInteger(shaders->value);
  if (!count || *count < 1) {
    issues.error("preset-value", where("shaders", *shaders) + ": the number of passes must be an integer >= 1");
    return result;
  }
  if (*count > long(kMaxPasses)) {
    issues.error("preset-limit", where("shaders", *shaders) + ": RetroArch supports at most " +
                                     std::to_string(kMaxPasses) + " passes");
    count = kMaxPasses;
  }
  for (unsigned i = 0; i < unsigned(*count); ++i) readPass(config, result.preset, i, issues);
  readTextures(config, result.preset, issues);
  readParameters(config, result.preset, issues);

  // Pass keys beyond the last pass are left over from an edit.
  for (const auto& [key, entry] : config.entries()) {
    size_t digits = key.find_last_not_of("0123456789");
    if (digits == std::string::npos || digits + 1 == key.size()) continue;
    std::string stem = key.substr(0, digits + 1);
    static const std::set<std::string> passKeys = {
        "shader", "filter_linear", "wrap_mode", "float_framebuffer", "srgb_framebuffer", "mipmap_input",
        "alias", "frame_count_mod", "scale_type", "scale_type_x", "scale_type_y", "scale", "scale_x", "scale_y"};
    if (!passKeys.count(stem) || key.size() - digits > 6) continue;
    unsigned long index = std::stoul(key.substr(digits + 1));
    if (index >= unsigned(*count))
      issues.warning("preset-unused-key", "line " + std::to_string(entry.line) + ": '" + key +
                                              "' is for pass " + std::to_string(index) + ", but the preset has " +
                                              std::to_string(*count) + " pass(es)");
  }
  return result;
}

}  // namespace slang_check
