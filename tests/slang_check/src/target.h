// Which RetroArch the checker holds files to. Debian 12 ships RetroArch
// 1.14.0, whose slang_reflection.cpp knows five built-in uniforms; later
// RetroArch (and librashader) know more, and read #pragma include_optional.
#pragma once

namespace slang_check {

enum class Target {
  RetroArch1_14,  // the default: what Debian 12's RetroArch accepts
  Latest,         // adds Rotation, FrameTimeDelta, OriginalFPS, OriginalAspect[Rotated],
                  // TotalSubFrames, CurrentSubFrame, #pragma include_optional and the _HAS_* defines
};

}  // namespace slang_check
