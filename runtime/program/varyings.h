// Looking up varying inputs and outputs by semantic or parameter name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/reflection.h"

namespace cgvk::program {

// Indices into `list` of the varyings `key` names: those whose parameter
// path equals `key` if any, else those whose semantic `key` spells
// (canonicalSemantic: any case and alias; inputs may share a semantic, hence
// several). Empty when nothing matches.
std::vector<size_t> findVaryings(const std::vector<Varying>& list, std::string_view key);

// "positionA (POSITION), texCoord (TEXCOORD0)" for error messages.
std::string describeVaryings(const std::vector<Varying>& list);

// "positionA (POSITION, float3)".
std::string describeVarying(const Varying& v);

// Int, UInt and Bool values travel as 32-bit integers; the rest as floats.
inline bool isIntegerKind(ScalarKind kind) {
  return kind == ScalarKind::Int || kind == ScalarKind::UInt || kind == ScalarKind::Bool;
}

// What VertexProgram::setInput binds: the inputs `key` names (several where
// semantics alias), the varying described for messages, and the vertices
// `count` values of `components` each make. Throws cgvk::Error for an
// unknown name, a width the input cannot take or a partial vertex.
struct InputBinding {
  std::vector<size_t> found;
  std::string what;  // "varying input positionA (POSITION, float3)"
  size_t vertices = 0;
};
InputBinding checkInputBinding(const std::vector<Varying>& inputs, std::string_view key, size_t count,
                               uint32_t components);

// One component of an input as the 32-bit word its attribute holds: a float
// for a Float `kind`, else the uint or int value. Values from float data
// (`fromFloats`) must be whole; every value must fit the kind. Throws
// cgvk::Error naming `what`, the vertex and the input's type otherwise.
uint32_t inputWord(double value, ScalarKind kind, bool fromFloats, const std::string& what, size_t vertex,
                   const ValueType& type);

// Copies `words` 32-bit words a vertex for `vertices` vertices, from
// `src` (one vertex's first word `srcStride` bytes after the last's) to
// `dst` (`dstStride` bytes apart).
void gatherWords(void* dst, size_t dstStride, const std::byte* src, size_t srcStride, size_t vertices,
                 uint32_t words);

// What output() and outputStrided() deliver of output `out`: the first
// `floats` words of each vertex gathered as above, as floats (the words of
// an int, uint or bool output converted). Throws cgvk::Error for a width of
// 0 or more than the output has, a stride shorter than `floats` floats or a
// null `dst` with vertices to write.
void deliverOutput(float* dst, size_t dstStride, const std::byte* src, size_t srcStride, size_t vertices,
                   uint32_t floats, const Varying& out);

}  // namespace cgvk::program
