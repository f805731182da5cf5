// Sending a program's state from the API to one device-side consumer (a
// VertexProgram form or a RenderProgram): only the uniforms and inputs whose
// stamps differ from what the consumer holds (see nextStamp in state.h).
#pragma once

#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

#include "capi/state.h"

namespace cgvk::capi {

// Sets uniform leaf `i` of `p` in `target`, ints as ints.
template <typename Target>
void sendUniform(const Program& p, size_t i, Target& target) {
  const UniformMember& m = p.reflection().uniforms[i];
  const std::vector<double>& v = p.values[i];
  if (m.type.scalar == ScalarKind::Int || m.type.scalar == ScalarKind::UInt || m.type.scalar == ScalarKind::Bool) {
    std::vector<int32_t> ints(v.size());
    for (size_t k = 0; k < v.size(); ++k)
      ints[k] = m.type.scalar == ScalarKind::UInt ? static_cast<int32_t>(static_cast<uint32_t>(v[k]))
                                                  : static_cast<int32_t>(v[k]);
    target.setUniform(m.path, std::span<const int32_t>(ints));
  } else {
    std::vector<float> floats(v.begin(), v.end());
    target.setUniform(m.path, std::span<const float>(floats));
  }
}

// Sends every uniform set since `held` was given it, except those for which
// `skip(i)` is true (a newer value of the same name in the other program of
// a pair).
template <typename Target, typename Skip>
void sendUniforms(const Program& p, Target& target, Uploaded& held, Skip skip) {
  held.uniforms.resize(p.valueStamps.size(), 0);
  for (size_t i = 0; i < p.valueStamps.size(); ++i) {
    if (p.valueStamps[i] == held.uniforms[i] || skip(i)) continue;
    sendUniform(p, i, target);
    held.uniforms[i] = p.valueStamps[i];
  }
}

// A binding's `count` vertices of T, gathered packed (its stride, 0: packed
// already), to `target`'s setInput of T.
template <typename T, typename Target>
void sendGathered(Target& target, const std::string& name, const InputBinding& b, uint32_t count) {
  const size_t packedStride = size_t(b.fsize) * sizeof(T), stride = b.stride ? size_t(b.stride) : packedStride;
  std::vector<T> packed(size_t(count) * size_t(b.fsize));
  const auto* bytes = static_cast<const unsigned char*>(b.data);
  for (size_t v = 0; v < count; ++v) std::memcpy(&packed[v * size_t(b.fsize)], bytes + v * stride, packedStride);
  target.setInput(name, std::span<const T>(packed), uint32_t(b.fsize));
}

// Sends each input bound since `held` read it, or that holds fewer than
// `count` vertices. A VertexProgram reads strided arrays in place
// (setInputStrided); a RenderProgram takes packed arrays only, so a strided
// one is gathered for it first.
template <typename Target>
void sendInputs(const Program& p, Target& target, Uploaded& held, uint32_t count) {
  for (const auto& entry : p.bindings) {
    const int index = entry.first;
    const InputBinding& b = entry.second;
    std::pair<uint64_t, uint32_t>& h = held.inputs[index];
    if (h.first == b.stamp && h.second >= count) continue;
    const std::string& name = p.reflection().inputs[size_t(index)].name;
    const auto fsize = uint32_t(b.fsize);
    const auto* floats = static_cast<const float*>(b.data);
    if (b.kind != ScalarKind::Float) {
      // Integer data goes to the integer overloads.
      if (b.kind == ScalarKind::Int) sendGathered<int32_t>(target, name, b, count);
      else sendGathered<uint32_t>(target, name, b, count);
    } else if constexpr (std::is_base_of_v<VertexProgram, Target>) {
      target.setInputStrided(name, floats, count, fsize, size_t(b.stride));
    } else if (b.stride == 0 || size_t(b.stride) == size_t(fsize) * sizeof(float)) {
      target.setInput(name, std::span<const float>(floats, size_t(count) * fsize), fsize);
    } else {
      sendGathered<float>(target, name, b, count);
    }
    h = {b.stamp, count};
  }
}

// Whether every varying input of `p` is bound; if not, records the error
// naming the first that is not.
inline bool inputsBound(const Program& p) {
  const Reflection& r = p.reflection();
  for (size_t i = 0; i < r.inputs.size(); ++i) {
    if (p.bindings.count(int(i)) || r.inputs[i].location < 0) continue;
    setError(CG_INVALID_PARAMETER_ERROR,
             "varying input " + r.inputs[i].name + " (" + r.inputs[i].semantic +
                 ") has no data: bind it with cgVKSetParameterPointer",
             p.context);
    return false;
  }
  return true;
}

}  // namespace cgvk::capi
