// What cross.cpp and host_glsl.cpp share: the naming of inter-stage varyings
// for OpenGL, which links them by name.
#pragma once

#include <spirv_cross/spirv_cross.hpp>

#include "cgvk/reflection.h"

namespace cgvk::spirv_tools {

// Names each varying between the stages cg_<SEMANTIC> (cg_TEXCOORD0).
void nameVaryingsBySemantic(spirv_cross::Compiler& c, const Reflection& r);

}  // namespace cgvk::spirv_tools
