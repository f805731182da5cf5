// What each uniform, sampler and vertex input of a pass is bound to, worked
// out once from the pass's reflection with libretro's names (names.h).
// Pure CPU code: the runner turns these into values every frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cgvk/reflection.h"
#include "preset/names.h"
#include "preset/parameters.h"

namespace cgvk::preset {

struct UniformBinding {
  enum class What : uint8_t {
    VideoSize, TextureSize, OutputSize,  // of `texture` (or of the pass's input and output, for IN)
    FrameCount, FrameDirection,          // IN.frame_count (after frame_count_mod), IN.frame_direction
    ModelViewProj,                       // modelViewProj or IN.mvp_matrix: the full-screen quad's projection
    Parameter,                           // parameters[index]
  } what = What::Parameter;
  bool ofPass = true;  // IN.*: sizes of this pass; otherwise of `texture`
  TextureRef texture;
  uint32_t index = 0;
  UniformMember member;  // path, type
};

struct SamplerBinding {
  enum class What : uint8_t { Source, Texture, Lookup } what = What::Source;
  TextureRef texture;  // Texture
  uint32_t lookup = 0;  // Lookup: index into Preset::textures
  std::string path;
};

struct InputBinding {
  enum class What : uint8_t {
    Position,     // POSITION or IN.vertex_coord: the quad's corners, (0,0)..(1,1)
    TexCoord,     // TEXCOORD0, IN.tex_coord and every X.tex_coord: where the corner is in the texture
    LutTexCoord,  // TEXCOORD1: 0..1 over the quad
    Color,        // COLOR0: opaque white
    Constant,     // a libretro value (IN.video_size, PASSPREV5.texture_size, ...) in every vertex: RetroArch set
                  // such varyings with cgGLSetParameter, which gives the attribute a constant value
    Unbound,      // anything else reads (0, 0, 0, 1), as an unset OpenGL attribute
  } what = What::Unbound;
  std::string name;  // the varying's parameter path
  uint32_t components = 4;
  UniformBinding value;  // Constant: what it holds; TexCoord: the texture (ofPass for the pass's input)
};

struct PassBindings {
  std::vector<UniformBinding> uniforms;
  std::vector<SamplerBinding> samplers;
  std::vector<InputBinding> inputs;
  std::vector<std::string> warnings;  // uniforms nothing sets, extra input samplers
};

// Binds the names of pass `pass` (from 0) of a preset with these `aliases`
// and lookup texture names. Samplers none of them names read the pass's
// input (`decal : TEXUNIT0`); beyond the first, with a warning.
PassBindings bindPass(const Reflection& vertex, const Reflection& fragment, uint32_t pass,
                      const std::vector<std::string>& aliases, const std::vector<std::string>& lookups,
                      const std::vector<Parameter>& parameters);

}  // namespace cgvk::preset
