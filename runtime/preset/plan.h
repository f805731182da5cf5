// Pass planning: the size, format and sampling of every pass's output,
// worked out before any device work (pure CPU code, tested on its own).
//
// Sampling follows RetroArch's GL driver, where filter, wrap mode and
// mipmaps belong to a texture, not to its reader: the original image (and
// its history) is sampled as pass 0 says (filter_linear0, wrap_mode0,
// mipmap_input0), pass N's output as pass N+1 says, by every pass that reads it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "cgvk/render.h"
#include "preset/preset.h"

namespace cgvk::preset {

struct Size {
  uint32_t width = 0, height = 0;
  bool operator==(const Size&) const = default;
};

// The largest side of a pass's output; a larger one is a preset error.
constexpr uint32_t kMaxPassSide = 8192;
// Without --size a chain that needs a viewport gets the input times this,
// RetroArch's default window scale.
constexpr uint32_t kDefaultViewportScale = 3;

struct PassPlan {
  Size size;
  // The texture that holds the output: `size` itself, or with RetroArch's
  // GL textures (planPasses' glTextures) a power of two on each side that
  // holds the largest output the chain could make, the picture in its
  // top-left corner (texture coordinates from 0 to size / texture).
  Size texture;
  ColorFormat format = ColorFormat::RGBA8;
  bool mipmaps = false;  // the next pass asks for mipmap_input
  Sampling sampling;     // how every later pass samples this output
};

struct Plan {
  Size input, viewport;
  Size inputTexture;  // `input`, or RetroArch's GL frame texture: a power of two of at least 256 on a side
  Sampling originalSampling;  // ORIG, PREV..PREV6 and pass 0's input
  bool originalMipmaps = false;
  std::vector<PassPlan> passes;
  // The last pass has a scale of its own and a size other than the
  // viewport's: a stock pass draws its output into the viewport, sampled
  // linearly (RetroArch's default smooth filter).
  bool finalBlit = false;
};

// The format of pass `pass`'s output: float_framebuffer, else
// srgb_framebuffer, else 8-bit; the last pass without a scale draws into
// the 8-bit viewport.
ColorFormat outputFormat(const Preset& preset, size_t pass);

// `viewport`: the final output size; unset, the chain's own size when no
// pass depends on the viewport, else kDefaultViewportScale times the input.
// Throws PresetError (at the pass's shader line) for a size over kMaxPassSide.
//
// `glTextures`: the textures RetroArch's GL driver (and its Cg driver)
// made: the frame in a square power-of-two texture of at least 256 a side,
// each pass's output in a power-of-two texture as large as the chain's
// largest (gl2_renderchain's max_img sizes), so that IN.texture_size is not
// IN.video_size and texture coordinates end short of 1, as Cg presets saw
// them there. A last pass with a scale of its own then always goes through
// the final blit.
Plan planPasses(const Preset& preset, Size input, std::optional<Size> viewport, bool glTextures = false);

}  // namespace cgvk::preset
