// Making module-scope variables private (spirv_tools.h, makePrivate): a
// host that declares a program's interface itself (libretro's slang and
// GLSL formats) gives the program its uniforms and some vertex inputs
// through variables of its own, and the program's variables become Private
// ones that a prologue fills. The module's code is unchanged: the variable
// and every pointer derived from it (access chains) take Private pointer
// types, the decorations that tie it to an interface (Location, Binding,
// DescriptorSet, Component, the block's Block) go, and the entry point's
// interface no longer lists it.
#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "spirv_tools/spirv_tools.h"

namespace cgvk::spirv_tools {

namespace {

constexpr uint32_t kHeaderWords = 5;

struct Walk {
  const std::vector<uint32_t>& w;
  template <typename F>
  bool each(F f) const {
    for (size_t at = kHeaderWords; at < w.size();) {
      const uint32_t count = w[at] >> 16;
      if (count == 0 || at + count > w.size()) return false;
      f(at, static_cast<spv::Op>(w[at] & 0xffff), count);
      at += count;
    }
    return true;
  }
};

bool isAccessChain(spv::Op op) {
  return op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain || op == spv::OpPtrAccessChain ||
         op == spv::OpInBoundsPtrAccessChain;
}

bool isInterfaceDecoration(uint32_t d) {
  return d == spv::DecorationLocation || d == spv::DecorationBinding || d == spv::DecorationDescriptorSet ||
         d == spv::DecorationComponent;
}

// Appends OpEntryPoint `i` (`count` words: model, id, the name's nul-padded
// words, then the interface) to `out` without the interface ids `drop` names.
template <typename Drop>
void appendEntryPointWithout(const uint32_t* i, uint32_t count, Drop drop, std::vector<uint32_t>& out) {
  const size_t first = out.size();
  size_t k = 3;
  while (k < count && (i[k] >> 24) != 0) ++k;
  ++k;
  out.insert(out.end(), i, i + std::min<size_t>(k, count));
  for (; k < count; ++k)
    if (!drop(i[k])) out.push_back(i[k]);
  out[first] = uint32_t(out.size() - first) << 16 | spv::OpEntryPoint;
}

}  // namespace

bool makePrivate(std::vector<uint32_t>& spirv, const std::vector<uint32_t>& variables, std::string* message) {
  auto fail = [message](const std::string& why) {
    if (message) *message = why;
    return false;
  };
  if (spirv.size() < kHeaderWords || spirv[0] != spv::MagicNumber) return fail("not a SPIR-V module");
  const std::set<uint32_t> vars(variables.begin(), variables.end());
  uint32_t bound = spirv[3];

  // Pointer types: id -> pointee, and the Private pointer to each pointee.
  std::map<uint32_t, uint32_t> pointee;
  std::map<uint32_t, uint32_t> privatePointer;
  std::set<uint32_t> derived(vars), blockTypes;
  std::map<uint32_t, uint32_t> newType;  // an access chain's result -> its Private pointer type
  std::vector<uint32_t> added;           // the new OpTypePointer instructions
  auto privatePtr = [&](uint32_t t) {
    auto it = privatePointer.find(t);
    if (it != privatePointer.end()) return it->second;
    const uint32_t id = bound++;
    added.insert(added.end(), {(4u << 16) | spv::OpTypePointer, id, uint32_t(spv::StorageClassPrivate), t});
    privatePointer.emplace(t, id);
    return id;
  };
  std::map<uint32_t, uint32_t> varType;  // each variable -> its new pointer type
  std::string problem;
  bool ok = Walk{spirv}.each([&](size_t at, spv::Op op, uint32_t count) {
    const uint32_t* i = &spirv[at];
    if (op == spv::OpTypePointer && count == 4) {
      pointee[i[1]] = i[3];
      if (i[2] == spv::StorageClassPrivate) privatePointer.emplace(i[3], i[1]);
    } else if (op == spv::OpVariable && vars.count(i[2])) {
      if (!pointee.count(i[1])) problem = "variable %" + std::to_string(i[2]) + " has no pointer type";
      else {
        if (i[3] == spv::StorageClassUniform) blockTypes.insert(pointee[i[1]]);
        varType[i[2]] = privatePtr(pointee[i[1]]);
      }
    } else if (isAccessChain(op) && count >= 4 && derived.count(i[3])) {
      derived.insert(i[2]);
      if (!pointee.count(i[1])) problem = "access chain %" + std::to_string(i[2]) + " has no pointer type";
      else newType[i[2]] = privatePtr(pointee[i[1]]);
    } else if (op == spv::OpFunctionCall) {
      for (uint32_t k = 4; k < count; ++k)
        if (derived.count(i[k])) problem = "a pointer into a variable made private is passed to a function";
    }
  });
  if (!ok) return fail("the module's instructions do not parse");
  if (!problem.empty()) return fail(problem);
  if (varType.size() != vars.size()) return fail("a variable to make private is not in the module");

  std::vector<uint32_t> out(spirv.begin(), spirv.begin() + kHeaderWords);
  bool placed = false;
  Walk{spirv}.each([&](size_t at, spv::Op op, uint32_t count) {
    const uint32_t* i = &spirv[at];
    if (op == spv::OpFunction && !placed) {  // the new types and the variables go before the first function
      out.insert(out.end(), added.begin(), added.end());
      for (const auto& [var, type] : varType)
        out.insert(out.end(), {(4u << 16) | spv::OpVariable, type, var, uint32_t(spv::StorageClassPrivate)});
      placed = true;
    }
    if (op == spv::OpVariable && vars.count(i[2])) return;
    if (op == spv::OpDecorate && count >= 3) {
      if (vars.count(i[1]) && isInterfaceDecoration(i[2])) return;
      if (blockTypes.count(i[1]) && i[2] == spv::DecorationBlock) return;
    }
    if (op == spv::OpEntryPoint) return appendEntryPointWithout(i, count, [&](uint32_t id) { return vars.count(id) > 0; }, out);
    const size_t first = out.size();
    out.insert(out.end(), i, i + count);
    if (isAccessChain(op) && newType.count(i[2])) out[first + 1] = newType[i[2]];
  });
  if (!placed) return fail("the module has no function");
  out[3] = bound;
  spirv = std::move(out);
  return true;
}

bool mergeVariable(std::vector<uint32_t>& spirv, uint32_t from, uint32_t into, std::string* message) {
  if (spirv.size() < kHeaderWords || spirv[0] != spv::MagicNumber) {
    if (message) *message = "not a SPIR-V module";
    return false;
  }
  std::vector<uint32_t> out(spirv.begin(), spirv.begin() + kHeaderWords);
  Walk{spirv}.each([&](size_t at, spv::Op op, uint32_t count) {
    const uint32_t* i = &spirv[at];
    if ((op == spv::OpVariable && count >= 4 && i[2] == from) ||
        ((op == spv::OpName || op == spv::OpDecorate || op == spv::OpMemberName) && count >= 2 && i[1] == from))
      return;
    if (op == spv::OpEntryPoint) return appendEntryPointWithout(i, count, [&](uint32_t id) { return id == from; }, out);
    const size_t first = out.size();
    out.insert(out.end(), i, i + count);
    uint32_t* o = &out[first];
    // The operands that can be a pointer to a variable.
    if ((op == spv::OpLoad || isAccessChain(op) || op == spv::OpCopyObject) && count >= 4 && o[3] == from) o[3] = into;
    if (op == spv::OpStore && o[1] == from) o[1] = into;
    if (op == spv::OpFunctionCall)
      for (uint32_t k = 4; k < count; ++k)
        if (o[k] == from) o[k] = into;
  });
  spirv = std::move(out);
  return true;
}

}  // namespace cgvk::spirv_tools
