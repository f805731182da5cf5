// Reading a .slangp preset as RetroArch's config reader and
// video_shader_parse.c read it: the keys, each value's form, and the files
// the preset names (shaders and lookup textures, relative to the preset).
#pragma once

#include "issues.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace slang_check {

// RetroArch's limits (gfx/video_shader_parse.h: GFX_MAX_SHADERS, GFX_MAX_TEXTURES).
inline constexpr unsigned kMaxPasses = 64;
inline constexpr unsigned kMaxTextures = 64;

struct PresetPass {
  unsigned index = 0;
  std::string shaderValue;       // shaderN as written in the preset
  std::filesystem::path shader;  // resolved against the preset's folder
  bool shaderFound = false;      // the key is present and names an existing file
  std::string problem;           // why the pass's file is not checked (key missing, no such file)
  std::string alias;             // aliasN, empty when absent
  bool floatFramebuffer = false;
  bool srgbFramebuffer = false;
};

struct PresetTexture {
  std::string id;
  std::filesystem::path path;
  bool found = false;
};

struct PresetParameterValue {
  std::string id;
  std::optional<double> value;  // absent when the preset lists the id without a value
  unsigned line = 0;
};

struct Preset {
  std::filesystem::path path;
  std::vector<PresetPass> passes;
  std::vector<PresetTexture> textures;
  std::vector<PresetParameterValue> parameters;
};

enum class ReadStatus { Ok, Unreadable, Unsupported };

struct PresetRead {
  ReadStatus status = ReadStatus::Ok;
  std::string why;  // for Unreadable and Unsupported
  Preset preset;
  Issues issues;    // the preset's own errors and warnings
};

PresetRead readPreset(const std::filesystem::path& path);

}  // namespace slang_check
