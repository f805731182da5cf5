// Pass planning; see plan.h.
#include "preset/plan.h"

#include <algorithm>
#include <cmath>

namespace cgvk::preset {
namespace {

bool needsViewport(const Preset& preset) {
  for (const Pass& p : preset.passes)
    if (p.x.type == ScaleType::Viewport || p.y.type == ScaleType::Viewport) return true;
  return !preset.passes.back().scaled;  // it draws into the viewport itself
}

uint32_t axisSize(const AxisScale& a, uint32_t source, uint32_t viewport) {
  switch (a.type) {
    case ScaleType::Absolute: return a.size;
    case ScaleType::Viewport: return uint32_t(std::max(1.0, std::round(double(viewport) * a.scale)));
    default: return uint32_t(std::max(1.0, std::round(double(source) * a.scale)));
  }
}

Sampling samplingOf(const Pass& reader) {
  Sampling s;
  s.filter = reader.filterLinear.value_or(true) ? Filter::Linear : Filter::Nearest;
  s.wrap = reader.wrap;
  s.mipmaps = reader.mipmapInput;
  return s;
}

// Sizes with the viewport at `viewport` (0x0 while it is being found).
std::vector<Size> sizes(const Preset& preset, Size input, Size viewport) {
  std::vector<Size> out;
  Size source = input;
  for (const Pass& p : preset.passes) {
    // Unscaled, a pass is its input's size (RetroArch's GL driver gives it
    // source scale 1.0); the last one draws into the viewport itself.
    const bool last = &p == &preset.passes.back();
    Size s = p.scaled ? Size{axisSize(p.x, source.width, viewport.width), axisSize(p.y, source.height, viewport.height)}
             : last   ? viewport
                      : source;
    out.push_back(s);
    source = s;
  }
  return out;
}

uint32_t nextPowerOfTwo(uint32_t v) {
  uint32_t p = 1;
  while (p < v) p <<= 1;
  return p;
}

// RetroArch's GL textures: the frame's (a square of 256 times the power of
// two that holds the picture's larger side) and each pass's, a power of two
// per axis over the largest picture the pass could draw (its scale applied
// to the largest its input could be, from the frame texture on).
std::vector<Size> glTextureSizes(const Preset& preset, Size input, Size viewport, Size* frame) {
  const uint32_t side = std::max(256u, nextPowerOfTwo(std::max(input.width, input.height)));
  *frame = {side, side};
  auto axisMax = [](const AxisScale& a, uint32_t lastMax, uint32_t view) {
    switch (a.type) {
      case ScaleType::Source: return uint32_t(std::max(1.0, std::round(double(lastMax) * a.scale)));
      case ScaleType::Viewport: return uint32_t(std::max(1.0, std::round(double(view) * a.scale)));
      case ScaleType::Absolute: return a.size;
    }
    return lastMax;
  };
  std::vector<Size> out;
  Size lastMax = *frame;
  for (const Pass& p : preset.passes) {
    const bool last = &p == &preset.passes.back();
    if (last && !p.scaled) {
      out.push_back(viewport);  // the screen itself
      break;
    }
    AxisScale x = p.x, y = p.y;
    if (!p.scaled) x = y = AxisScale{};  // source 1.0
    lastMax = {axisMax(x, lastMax.width, viewport.width), axisMax(y, lastMax.height, viewport.height)};
    out.push_back({nextPowerOfTwo(lastMax.width), nextPowerOfTwo(lastMax.height)});
  }
  return out;
}

}  // namespace

ColorFormat outputFormat(const Preset& preset, size_t pass) {
  const Pass& p = preset.passes[pass];
  // The viewport itself is the screen: 8-bit, whatever the last pass asks.
  if (pass + 1 == preset.passes.size() && !p.scaled) return ColorFormat::RGBA8;
  if (p.floatFramebuffer) return ColorFormat::RGBA32F;  // RetroArch checks it first
  return p.srgbFramebuffer ? ColorFormat::SRGBA8 : ColorFormat::RGBA8;
}

Plan planPasses(const Preset& preset, Size input, std::optional<Size> viewport, bool glTextures) {
  Plan plan;
  plan.input = plan.inputTexture = input;
  if (viewport) {
    plan.viewport = *viewport;
  } else if (needsViewport(preset)) {
    plan.viewport = {input.width * kDefaultViewportScale, input.height * kDefaultViewportScale};
  } else {
    plan.viewport = sizes(preset, input, {}).back();
  }
  std::vector<Size> sized = sizes(preset, input, plan.viewport);
  std::vector<Size> textures = glTextures ? glTextureSizes(preset, input, plan.viewport, &plan.inputTexture) : sized;
  const size_t n = preset.passes.size();
  plan.originalSampling = samplingOf(preset.passes[0]);
  plan.originalMipmaps = preset.passes[0].mipmapInput;
  for (size_t i = 0; i < n; ++i) {
    const Pass& p = preset.passes[i];
    PassPlan pp;
    pp.size = sized[i];
    pp.texture = textures[i];
    if (pp.texture.width > kMaxPassSide || pp.texture.height > kMaxPassSide)
      throw PresetError(preset.file, p.shaderLine,
                        "pass " + std::to_string(i) + " would be " + std::to_string(pp.texture.width) + "x" +
                            std::to_string(pp.texture.height) + " pixels; at most " + std::to_string(kMaxPassSide) +
                            " are supported on a side");
    const bool last = i + 1 == n;
    pp.format = outputFormat(preset, i);
    if (!last) {
      pp.sampling = samplingOf(preset.passes[i + 1]);
      pp.mipmaps = preset.passes[i + 1].mipmapInput;
    } else {
      pp.sampling = {Filter::Linear, Wrap::ClampToBorder, false};  // by the final blit
    }
    plan.passes.push_back(pp);
  }
  plan.finalBlit = preset.passes.back().scaled && (glTextures || !(plan.passes.back().size == plan.viewport));
  return plan;
}

}  // namespace cgvk::preset
