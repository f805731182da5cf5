// cgvk-run --effect: draws the passes of a CgFX technique, in order, into one
// picture, through the effect API (runtime/include/Cg/cg.h) and cgVK
// (runtime/include/Cg/cgVK.h).
//
//   cgvk-run --effect FX.cgfx --technique T [--pass P] --job JOB.json --png OUT.png [--size WxH]
//            [--depth-test] (passes start with the depth test on: cgVKSetPassDepthTest)
//
// The job is a rendering job (docs/jobs.md): "uniforms" set effect
// parameters by name, "inputs" bind each pass's vertex program's varyings
// by semantic or name, "textures" give effect samplers their pictures, and
// "primitive", "indices", "vertexCount" and "clear" are as for --fragment.
#pragma once

#include <string_view>
#include <vector>

namespace cgvk::run {

// Whether the command line names --effect.
bool wantsEffect(const std::vector<std::string_view>& args);

// Runs it; returns cgvk-run's exit status (0, 1 a technique that does not
// validate, 2 a bad command line or job, 3 a device or draw failure).
int effectMain(const std::vector<std::string_view>& args);

}  // namespace cgvk::run
