// Cg's built-in type names, from grammar/types.def: what a name such as
// "half3", "float4x4" or "samplerCUBE" denotes. Cg predefines these names
// (they are not keywords), so the parser, sema and the runtime all ask here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "cgvk/reflection.h"

namespace cgvk {

struct BuiltinTypeName {
  enum class Kind : uint8_t { Scalar, Vector, Matrix, Sampler, Void, String };
  Kind kind = Kind::Scalar;
  ScalarKind scalar = ScalarKind::Float;  // Scalar, Vector, Matrix
  uint32_t rows = 1;                      // Matrix
  uint32_t cols = 1;                      // Vector size, Matrix columns
  SamplerDim dim = SamplerDim::Dim2D;     // Sampler
};

// What `name` denotes, or nullopt when it is no built-in type name.
std::optional<BuiltinTypeName> builtinTypeName(std::string_view name);

// The base of `kind`'s vectors and matrices: "float" (float3), "uint" (uint2).
std::string_view scalarBaseName(ScalarKind kind);

// How Cg spells a sampler of `dim`: "sampler2D", "samplerCUBE".
std::string_view samplerTypeName(SamplerDim dim);

// The Cg spelling of a GLSL type name (vec3 -> float3, mat3 -> float3x3),
// accepted with warning CV100; empty for any other name.
std::string glslTypeName(std::string_view name);

}  // namespace cgvk
