// What cross.cpp and host_glsl.cpp share: the naming of inter-stage varyings
// for OpenGL, which links them by name.
#pragma once

#include <spirv_cross/spirv_cross.hpp>

#include <cstdint>
#include <vector>

#include "cgvk/reflection.h"

namespace cgvk::spirv_tools {

// Names each varying between the stages cg_<SEMANTIC> (cg_TEXCOORD0).
void nameVaryingsBySemantic(spirv_cross::Compiler& c, const Reflection& r);

// Renames every name of the module `spirv` (the words `c` was made from)
// that is one of GLSL's reserved words (glsl_reserved.def), and every
// member so named.
void avoidReservedWords(spirv_cross::Compiler& c, const std::vector<uint32_t>& spirv);

}  // namespace cgvk::spirv_tools
