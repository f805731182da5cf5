// Running a preset on an image: every pass compiled once, then per frame
// each pass drawn as a full-screen quad into its own render target with
// libretro's uniforms, textures and vertex inputs (bindings.h), the last
// into the viewport.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cgvk/render.h"
#include "preset/bindings.h"
#include "preset/parameters.h"
#include "preset/plan.h"
#include "preset/preset.h"

namespace cgvk::preset {

struct RunOptions {
  std::optional<Size> viewport;  // --size; unset: plan.h's default
  uint32_t frames = 1;           // frames drawn; PREV.. hold the earlier ones
  uint32_t firstFrame = 0;       // IN.frame_count of the first frame
  // RetroArch's GL textures (plan.h, planPasses): power-of-two textures,
  // pictures in their top-left corners, as its GL and Cg drivers drew them.
  bool glTextures = false;
};

class PresetRunner {
 public:
  // Compiles every pass (main_vertex and main_fragment, the shader's folder
  // on the include path, PARAMETER_UNIFORM defined), reads the parameters
  // and loads the lookup textures. Throws PresetError for a missing file,
  // CompileError with the compiler's messages, cgvk::Error otherwise.
  PresetRunner(std::shared_ptr<Device> device, Preset preset);
  ~PresetRunner();
  PresetRunner(const PresetRunner&) = delete;
  PresetRunner& operator=(const PresetRunner&) = delete;

  std::vector<Parameter>& parameters() { return parameters_; }
  // Warnings found while loading (unused parameters, unbound uniforms).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // Draws `options.frames` frames of `input` and returns the last one's
  // output, opaque (a screen shows no alpha).
  Image run(const Image& input, const RunOptions& options);

 private:
  struct CompiledPass;
  struct Frame;
  void drawPass(const CompiledPass& pass, uint32_t index, const Frame& frame);

  std::shared_ptr<Device> device_;
  Preset preset_;
  std::vector<Parameter> parameters_;
  std::vector<std::string> warnings_;
  std::vector<std::unique_ptr<CompiledPass>> passes_;  // the preset's, then the stock pass for the final blit
  std::vector<std::shared_ptr<RenderTarget>> lookups_;
  std::vector<Sampling> lookupSampling_;
};

}  // namespace cgvk::preset
