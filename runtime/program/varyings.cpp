// Varying lookup; see varyings.h.
#include "program/varyings.h"

#include "cgvk/runtime.h"
#include "cgvk/semantics.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace cgvk::program {

std::vector<size_t> findVaryings(const std::vector<Varying>& list, std::string_view key) {
  std::vector<size_t> found;
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name == key) found.push_back(i);
  if (!found.empty()) return found;
  std::string wanted = canonicalSemantic(key);
  for (size_t i = 0; i < list.size(); ++i)
    if (!list[i].semantic.empty() && canonicalSemantic(list[i].semantic) == wanted) found.push_back(i);
  return found;
}

std::string describeVarying(const Varying& v) {
  std::string out = v.name + " (";
  if (!v.semantic.empty()) out += v.semantic + ", ";
  return out + typeName(v.type) + ")";
}

std::string describeVaryings(const std::vector<Varying>& list) {
  if (list.empty()) return "none";
  std::string out;
  for (size_t i = 0; i < list.size(); ++i) {
    if (i) out += ", ";
    out += list[i].name;
    if (!list[i].semantic.empty()) out += " (" + list[i].semantic + ")";
  }
  return out;
}

InputBinding checkInputBinding(const std::vector<Varying>& inputs, std::string_view key, size_t count,
                               uint32_t components) {
  InputBinding b;
  b.found = findVaryings(inputs, key);
  if (b.found.empty())
    throw Error("unknown varying input '" + std::string(key) + "'; the inputs are " + describeVaryings(inputs));
  const Varying& v = inputs[b.found[0]];
  b.what = "varying input " + describeVarying(v);
  if (components == 0 || components > v.type.components())
    throw Error(b.what + " takes 1 to " + std::to_string(v.type.components()) + " components per vertex, got " +
                std::to_string(components));
  if (count % components != 0)
    throw Error(b.what + ": " + std::to_string(count) + " values are not a whole number of vertices of " +
                std::to_string(components) + " components");
  b.vertices = count / components;
  if (b.vertices > std::numeric_limits<uint32_t>::max() / 16) throw Error(b.what + ": too many vertices");
  return b;
}

uint32_t inputWord(double value, ScalarKind kind, bool fromFloats, const std::string& what, size_t vertex,
                   const ValueType& type) {
  uint32_t bits = 0;
  if (kind == ScalarKind::Float) {
    const float f = static_cast<float>(value);
    std::memcpy(&bits, &f, 4);
    return bits;
  }
  const bool isUInt = kind == ScalarKind::UInt;
  const double lo = isUInt ? 0.0 : -2147483648.0, hi = isUInt ? 4294967295.0 : 2147483647.0;
  if (fromFloats && (value != std::floor(value) || !(value >= lo && value <= hi)))
    throw Error(what + ": value " + std::to_string(value) + " of vertex " + std::to_string(vertex) +
                " is not a whole number in range for " + typeName(type));
  if (value < lo) throw Error(what + ": value " + std::to_string(value) + " is negative");
  if (value > hi) throw Error(what + ": value " + std::to_string(value) + " is out of its range");
  return isUInt ? static_cast<uint32_t>(value) : static_cast<uint32_t>(static_cast<int32_t>(value));
}

namespace {

template <uint32_t N>
void gatherFixed(std::byte* dst, size_t dstStride, const std::byte* src, size_t srcStride, size_t vertices) {
  for (size_t v = 0; v < vertices; ++v) std::memcpy(dst + v * dstStride, src + v * srcStride, N * 4);
}

}  // namespace

void gatherWords(void* dst, size_t dstStride, const std::byte* src, size_t srcStride, size_t vertices,
                 uint32_t words) {
  auto* out = static_cast<std::byte*>(dst);
  if (dstStride == srcStride && dstStride == size_t(words) * 4) {  // the same packed layout: one copy
    std::memcpy(out, src, vertices * dstStride);
    return;
  }
  switch (words) {  // copies of a size known here: no call a vertex
    case 1: return gatherFixed<1>(out, dstStride, src, srcStride, vertices);
    case 2: return gatherFixed<2>(out, dstStride, src, srcStride, vertices);
    case 3: return gatherFixed<3>(out, dstStride, src, srcStride, vertices);
    case 4: return gatherFixed<4>(out, dstStride, src, srcStride, vertices);
    default:
      for (size_t v = 0; v < vertices; ++v) std::memcpy(out + v * dstStride, src + v * srcStride, size_t(words) * 4);
  }
}

void deliverOutput(float* dst, size_t dstStride, const std::byte* src, size_t srcStride, size_t vertices,
                   uint32_t floats, const Varying& out) {
  const uint32_t components = out.type.components();
  const ScalarKind kind = out.type.scalar;
  if (floats < 1 || floats > components)
    throw Error("output " + describeVarying(out) + " has " + std::to_string(components) + " components a vertex; " +
                std::to_string(floats) + " cannot be read");
  if (dstStride == 0) dstStride = size_t(floats) * 4;
  if (dstStride < size_t(floats) * 4)
    throw Error("stride " + std::to_string(dstStride) + " is less than " + std::to_string(floats) + " floats");
  if (vertices == 0) return;
  if (!dst) throw Error("no memory to write output " + describeVarying(out) + " to: the pointer is null");
  gatherWords(dst, dstStride, src, srcStride, vertices, floats);
  if (!isIntegerKind(kind)) return;
  auto* base = reinterpret_cast<std::byte*>(dst);
  for (size_t v = 0; v < vertices; ++v)
    for (uint32_t k = 0; k < floats; ++k) {
      std::byte* at = base + v * dstStride + k * 4;
      uint32_t bits;
      std::memcpy(&bits, at, 4);
      const float f = kind == ScalarKind::UInt ? static_cast<float>(bits) : static_cast<float>(static_cast<int32_t>(bits));
      std::memcpy(at, &f, 4);
    }
}

}  // namespace cgvk::program
