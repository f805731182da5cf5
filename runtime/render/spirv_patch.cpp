// SPIR-V rewrites; see spirv_patch.h. Opcodes and enumerants from the
// SPIR-V 1.0 specification, section 3.
#include "render/spirv_patch.h"

#include <bit>
#include <map>

#include "cgvk/runtime.h"

namespace cgvk::render {
namespace {

enum : uint32_t {
  kOpTypeFloat = 22,
  kOpTypePointer = 32,
  kOpConstant = 43,
  kOpVariable = 59,
  kOpStore = 62,
  kOpAccessChain = 65,
  kOpInBoundsAccessChain = 66,
  kOpDecorate = 71,
  kOpMemberDecorate = 72,
  kOpCompositeExtract = 81,
  kOpCompositeInsert = 82,
  kOpFAdd = 129,
  kOpFMul = 133,
  kOpCopyMemory = 63,
  kDecorationBuiltIn = 11,
  kDecorationDescriptorSet = 34,
  kBuiltInPosition = 0,
  kHeaderWords = 5,
};

uint32_t word0(uint32_t op, uint32_t count) { return (count << 16) | op; }

// Calls visit(offset, opcode, wordCount) for each instruction.
template <typename Visit>
void forEach(const std::vector<uint32_t>& w, Visit visit) {
  if (w.size() < kHeaderWords || w[0] != 0x07230203u) throw Error("internal error: not a SPIR-V module");
  for (size_t i = kHeaderWords; i < w.size();) {
    uint32_t count = w[i] >> 16;
    if (count == 0 || i + count > w.size()) throw Error("internal error: malformed SPIR-V module");
    visit(i, w[i] & 0xffffu, count);
    i += count;
  }
}

}  // namespace

std::vector<uint32_t> remapClipDepth(const std::vector<uint32_t>& w) {
  uint32_t position = 0, floatType = 0;
  std::map<uint32_t, uint32_t> pointee;  // pointer type -> pointee type
  std::map<uint32_t, uint32_t> varType;  // variable -> pointer type
  forEach(w, [&](size_t i, uint32_t op, uint32_t n) {
    if (op == kOpDecorate && n >= 4 && w[i + 2] == kDecorationBuiltIn && w[i + 3] == kBuiltInPosition)
      position = w[i + 1];
    if (op == kOpMemberDecorate && n >= 5 && w[i + 3] == kDecorationBuiltIn && w[i + 4] == kBuiltInPosition)
      throw Error("internal error: the vertex module writes Position through a block; the OpenGL depth "
                  "convention needs a plain Position variable (use ClipConvention::Vulkan)");
    if (op == kOpTypeFloat && n == 3 && w[i + 2] == 32) floatType = w[i + 1];
    if (op == kOpTypePointer && n == 4) pointee[w[i + 1]] = w[i + 3];
    if (op == kOpVariable && n >= 4) varType[w[i + 2]] = w[i + 1];
  });
  if (!position) return w;  // nothing reaches the rasterizer's depth; nothing to do
  if (!floatType || !varType.count(position))
    throw Error("internal error: the Position built-in is not a float4 variable");
  const uint32_t vec4 = pointee[varType[position]];

  uint32_t bound = w[3];
  const uint32_t half = bound++;
  std::vector<uint32_t> out(w.begin(), w.begin() + kHeaderWords);
  forEach(w, [&](size_t i, uint32_t op, uint32_t n) {
    if ((op == kOpAccessChain || op == kOpInBoundsAccessChain) && w[i + 3] == position)
      throw Error("internal error: the vertex module writes Position by component; the OpenGL depth "
                  "convention needs whole stores (use ClipConvention::Vulkan)");
    if (op == kOpCopyMemory && w[i + 1] == position)
      throw Error("internal error: the vertex module copies into Position; use ClipConvention::Vulkan");
    if (op == kOpStore && w[i + 1] == position) {
      const uint32_t value = w[i + 2];
      const uint32_t z = bound++, ww = bound++, sum = bound++, scaled = bound++, fixed = bound++;
      out.insert(out.end(), {word0(kOpCompositeExtract, 5), floatType, z, value, 2});
      out.insert(out.end(), {word0(kOpCompositeExtract, 5), floatType, ww, value, 3});
      out.insert(out.end(), {word0(kOpFAdd, 5), floatType, sum, z, ww});
      out.insert(out.end(), {word0(kOpFMul, 5), floatType, scaled, sum, half});
      out.insert(out.end(), {word0(kOpCompositeInsert, 6), vec4, fixed, scaled, value, 2});
      out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(i), w.begin() + static_cast<std::ptrdiff_t>(i + n));
      out[out.size() - n + 2] = fixed;
      return;
    }
    out.insert(out.end(), w.begin() + static_cast<std::ptrdiff_t>(i), w.begin() + static_cast<std::ptrdiff_t>(i + n));
    // The constant 0.5 goes right after its type, inside the types section.
    if (op == kOpTypeFloat && w[i + 1] == floatType)
      out.insert(out.end(), {word0(kOpConstant, 4), floatType, half, std::bit_cast<uint32_t>(0.5f)});
  });
  out[3] = bound;
  return out;
}

std::vector<uint32_t> moveDescriptorSet(const std::vector<uint32_t>& words, uint32_t from, uint32_t to) {
  std::vector<uint32_t> out = words;
  forEach(words, [&](size_t i, uint32_t op, uint32_t n) {
    if (op == kOpDecorate && n == 4 && words[i + 2] == kDecorationDescriptorSet && words[i + 3] == from)
      out[i + 3] = to;
  });
  return out;
}

}  // namespace cgvk::render

namespace cgvk::render {

std::string entryPointName(const std::vector<uint32_t>& words) {
  constexpr uint32_t kOpEntryPoint = 15;
  std::string name;
  forEach(words, [&](size_t i, uint32_t op, uint32_t n) {
    if (op != kOpEntryPoint || !name.empty() || n < 4) return;
    // A literal string: UTF-8 bytes, little-endian within each word, NUL-terminated.
    for (size_t k = i + 3; k < i + n; ++k) {
      for (int b = 0; b < 4; ++b) {
        char c = static_cast<char>((words[k] >> (8 * b)) & 0xffu);
        if (c == '\0') return;
        name += c;
      }
    }
  });
  if (name.empty()) throw Error("internal error: the module has no entry point");
  return name;
}

}  // namespace cgvk::render

namespace cgvk::render {

std::vector<uint32_t> privatizeOutputs(const std::vector<uint32_t>& w, const std::set<uint32_t>& consumed) {
  constexpr uint32_t kOpEntryPoint = 15, kDecorationLocation = 30, kDecorationComponent = 31;
  constexpr uint32_t kStorageOutput = 3, kStoragePrivate = 6;
  std::map<uint32_t, uint32_t> location;  // id -> Location
  std::map<uint32_t, uint32_t> outputVar;  // Output variable -> its pointer type
  std::map<uint32_t, uint32_t> pointee;
  std::set<uint32_t> chained;
  forEach(w, [&](size_t i, uint32_t op, uint32_t n) {
    if (op == kOpDecorate && n == 4 && w[i + 2] == kDecorationLocation) location[w[i + 1]] = w[i + 3];
    if (op == kOpVariable && n >= 4 && w[i + 3] == kStorageOutput) outputVar[w[i + 2]] = w[i + 1];
    if (op == kOpTypePointer && n == 4) pointee[w[i + 1]] = w[i + 3];
    if ((op == kOpAccessChain || op == kOpInBoundsAccessChain) && n >= 4) chained.insert(w[i + 3]);
  });
  std::set<uint32_t> demote;
  for (auto [var, type] : outputVar)
    if (location.count(var) && !consumed.count(location[var]) && !chained.count(var)) demote.insert(var);
  if (demote.empty()) return w;

  uint32_t bound = w[3];
  std::map<uint32_t, uint32_t> privatePointer;  // Output pointer type -> new Private pointer type
  for (uint32_t var : demote) privatePointer.emplace(outputVar[var], 0);
  for (auto& [type, fresh] : privatePointer) fresh = bound++;

  std::vector<uint32_t> out(w.begin(), w.begin() + kHeaderWords);
  forEach(w, [&](size_t i, uint32_t op, uint32_t n) {
    auto begin = w.begin() + static_cast<std::ptrdiff_t>(i);
    if (op == kOpEntryPoint) {
      // Operands: model, id, name (NUL-padded words), then the interface ids.
      size_t k = i + 3;
      while (k < i + n && (w[k] >> 24) != 0) ++k;
      ++k;  // the word holding the terminating NUL
      std::vector<uint32_t> inst(begin, w.begin() + static_cast<std::ptrdiff_t>(k));
      for (; k < i + n; ++k)
        if (!demote.count(w[k])) inst.push_back(w[k]);
      inst[0] = word0(kOpEntryPoint, uint32_t(inst.size()));
      out.insert(out.end(), inst.begin(), inst.end());
      return;
    }
    if (op == kOpDecorate && demote.count(w[i + 1]) &&
        (w[i + 2] == kDecorationLocation || w[i + 2] == kDecorationComponent))
      return;
    out.insert(out.end(), begin, begin + n);
    if (op == kOpTypePointer && privatePointer.count(w[i + 1]))
      out.insert(out.end(), {word0(kOpTypePointer, 4), privatePointer[w[i + 1]], kStoragePrivate, w[i + 3]});
    if (op == kOpVariable && demote.count(w[i + 2])) {
      size_t at = out.size() - n;
      out[at + 1] = privatePointer[w[i + 1]];
      out[at + 3] = kStoragePrivate;
    }
  });
  out[3] = bound;
  return out;
}

}  // namespace cgvk::render
