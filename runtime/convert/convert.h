// Converting libretro Cg presets (.cgp) and shaders (.cg) into the formats
// today's hosts load: libretro's slang presets (.slangp + .slang, RetroArch's
// Vulkan, glcore, D3D and Metal drivers and librashader) and RetroArch's
// GLSL presets (.glslp + .glsl, its GL driver). docs/libretro-convert.md
// describes the output; cgvk-convert is the tool over it.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgvk::convert {

enum class Format : uint8_t { Slang, Glsl };

struct Options {
  Format format = Format::Slang;
  // A preset: the folder that gets NAME.slangp (NAME.glslp) and the folder
  // NAME/ with the passes' files. A shader: the file written.
  std::string output;
  // Copy lookup textures into NAME/ instead of naming them by relative path.
  bool copyTextures = false;
};

// A construct the host's format cannot hold, reported as
// `file : error: pass N: message` by the tool.
class ConvertError : public std::runtime_error {
 public:
  explicit ConvertError(const std::string& message) : std::runtime_error(message) {}
};

struct Summary {
  std::vector<std::string> passes;    // a line per pass: "pass 0: crt-geom.cg -> crt-geom/crt-geom.slang (...)"
  std::vector<std::string> warnings;  // uniforms folded to constants, ...
  std::string preset;                 // the preset (or shader) file written
};

// Converts a preset: reads it and its passes (cgvk::preset::PresetError for a
// bad key or a missing file, cgvk::CompileError for a pass that does not
// compile, ConvertError for what the format cannot hold) and writes the files.
Summary convertPreset(const std::string& cgp, const Options& options);

// Converts one .cg file with main_vertex and main_fragment as a one-pass preset's pass.
Summary convertShader(const std::string& cg, const Options& options);

}  // namespace cgvk::convert
