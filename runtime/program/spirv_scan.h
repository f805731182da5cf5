// What the runtime reads from a SPIR-V module itself rather than from the
// compiler's reflection: the vertex entry point's name and its execution
// modes, and, for a module another compiler made (cgvk-run --spirv), its
// whole interface from its decorations, plus the rewrite that lets
// transform feedback capture its outputs.
#pragma once

#include <set>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cgvk/reflection.h"

namespace cgvk::program {

struct ModuleFacts {
  std::string vertexEntry;  // name of the (first) Vertex entry point
  bool transformFeedback = false;  // ExecutionMode Xfb on that entry point
  // Locations of the module's Input variables: an input the reflection
  // lists but an optimizer removed gets no vertex attribute.
  std::set<int32_t> inputLocations;
};

// Throws cgvk::Error when `words` is not a SPIR-V module or has no vertex
// entry point.
ModuleFacts scanModule(const std::vector<uint32_t>& words);

// The interface of a module's first vertex, fragment or geometry entry
// point, read from its names and decorations (SPIR-V 1.6, 2.16 and 3.20);
// a geometry entry's Input arrays are its AttribArray inputs (the element
// type, `vertices` the array's length), and its execution modes give the
// primitives, maxVertices and invocations:
// - varyings: Location or BuiltIn, the variable's OpName as name, and as
//   semantic the HLSL semantic string (SPV_GOOGLE_hlsl_functionality1's
//   UserSemantic, canonically spelled) if present, else the one the
//   semantic table gives a built-in (builtinSemantic: Position is POSITION,
//   PointSize PSIZE, FragCoord WPOS, FrontFacing FACE, FragDepth DEPTH) or,
//   for fragment outputs, the location (semanticAtLocation: COLOR0-3);
//   built-ins of a gl_PerVertex block count, other built-in inputs
//   (VertexIndex) are left out;
// - the uniform block (at most one): its members' leaves by name path
//   ("light.position", "lights[1].color"), Offset, ArrayStride,
//   MatrixStride and RowMajor/ColMajor. A SPIR-V matrix of R columns of
//   C-vectors is a Cg floatRxC (each SPIR-V column one Cg row, as glslang
//   represents HLSL and cgvk represents Cg), so ColMajor means rowMajor;
// - samplers: UniformConstant sampled images with their set and binding.
// Throws cgvk::Error naming what it cannot describe (an input matrix, a
// second uniform block, a push constant block).
Reflection reflectModule(const std::vector<uint32_t>& words);

// The module (a vertex or geometry one) with every output in `reflection`
// captured by transform feedback into buffer 0, packed in reflection order (4 bytes a component):
// it gains the TransformFeedback capability, ExecutionMode Xfb, and
// XfbBuffer, XfbStride and Offset decorations; `reflection` gains the
// captureOffset of each output and the captureStride. UserSemantic
// decorations are dropped (withoutUserSemantics). Outputs are matched to
// variables by location or built-in.
std::vector<uint32_t> addCapture(const std::vector<uint32_t>& words, Reflection& reflection);

// The module without UserSemantic decorations, and without their extensions
// when nothing else needs them: a Vulkan device need not accept them.
std::vector<uint32_t> withoutUserSemantics(const std::vector<uint32_t>& words);

// The module with each entry-point input (output) at a location that
// `inputs` (`outputs`) names moved to the location it maps to: a fragment
// module another compiler made, its inputs moved to its vertex partner's
// outputs of the same semantics and COLORn to render target n.
std::vector<uint32_t> relocateVaryings(const std::vector<uint32_t>& words, const std::map<int32_t, int32_t>& inputs,
                                       const std::map<int32_t, int32_t>& outputs);

}  // namespace cgvk::program
