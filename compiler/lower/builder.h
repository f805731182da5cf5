// A SPIR-V module builder: the sections of the logical layout (SPIR-V 1.6
// specification, 2.4), deduplicated types and constants, and functions
// whose local variables are gathered at the top of their first block.
#pragma once

#include <spirv/unified1/spirv.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace cgvk {

// An instruction's operands as the caller has them, a braced list or a
// vector, seen without a copy. Only a parameter: it must not outlive the call.
class Operands {
 public:
  Operands() = default;
  // The list's array lives to the end of the call's full expression, which
  // is as long as an Operands parameter is used; GCC warns of the pattern.
#if defined(__GNUC__) && !defined(__clang__)  // clang has no such warning, and warns of the unknown name
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winit-list-lifetime"
#endif
  Operands(std::initializer_list<uint32_t> list) : data_(list.begin()), size_(list.size()) {}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  Operands(const std::vector<uint32_t>& words) : data_(words.data()), size_(words.size()) {}
  Operands(const uint32_t* begin, const uint32_t* end) : data_(begin), size_(static_cast<size_t>(end - begin)) {}
  const uint32_t* begin() const { return data_; }
  const uint32_t* end() const { return data_ + size_; }
  size_t size() const { return size_; }

 private:
  const uint32_t* data_ = nullptr;
  size_t size_ = 0;
};

class ModuleBuilder {
 public:
  explicit ModuleBuilder(uint32_t version = 0x00010000);

  uint32_t id() { return next_++; }

  void capability(spv::Capability c);
  uint32_t glslExt();
  void entryPoint(spv::ExecutionModel model, uint32_t fn, std::string_view name, Operands iface);
  void executionMode(uint32_t fn, spv::ExecutionMode mode, Operands operands = {});
  void name(uint32_t target, std::string_view n);
  void memberName(uint32_t type, uint32_t member, std::string_view n);
  void decorate(uint32_t target, spv::Decoration d, Operands operands = {});
  void memberDecorate(uint32_t type, uint32_t member, spv::Decoration d, Operands operands = {});

  // Types: deduplicated, except structs and arrays (which may carry layout decorations).
  uint32_t typeVoid();
  uint32_t typeBool();
  uint32_t typeInt(bool isSigned);
  uint32_t typeUint64();  // needs OpCapability Int64
  uint32_t typeFloat();
  uint32_t typeVector(uint32_t component, uint32_t n);
  uint32_t typeMatrix(uint32_t column, uint32_t n);
  uint32_t typeArray(uint32_t element, uint32_t length, bool unique = false);
  uint32_t typeRuntimeArray(uint32_t element);
  uint32_t typeStruct(Operands members);
  uint32_t typePointer(spv::StorageClass sc, uint32_t type);
  uint32_t typeFunction(uint32_t ret, Operands params);
  // A sampled image of `sampledType` (default float); DimBuffer is a uniform texel buffer.
  uint32_t typeImage(spv::Dim dim, bool depth, bool arrayed, uint32_t sampledType = 0);
  uint32_t typeSampledImage(uint32_t image);

  // Constants: deduplicated.
  uint32_t constInt(int32_t v);
  uint32_t constUint(uint32_t v);
  uint32_t constFloat(float v);
  uint32_t constBool(bool v);
  uint32_t constComposite(uint32_t type, Operands parts);
  uint32_t constNull(uint32_t type);

  // A module-scope variable.
  uint32_t globalVariable(uint32_t pointerType, spv::StorageClass sc, uint32_t init = 0);

  // Functions and their code.
  void beginFunction(uint32_t fn, uint32_t returnType, uint32_t fnType);
  uint32_t functionParameter(uint32_t type);
  uint32_t localVariable(uint32_t pointerType, uint32_t init = 0);  // hoisted to the first block
  void label(uint32_t id);
  bool blockOpen() const { return blockOpen_; }
  void endFunction();
  // An instruction without a result; a terminator closes the block.
  void op(spv::Op o, Operands operands = {});
  // An instruction with a result type and id; returns the id.
  uint32_t value(spv::Op o, uint32_t type, Operands operands);
  uint32_t ext(uint32_t type, uint32_t instruction, Operands operands);

  std::vector<uint32_t> finish();

 private:
  using Words = std::vector<uint32_t>;
  // Appends an instruction: its opcode word, then `lead` (result type, id, ...),
  // then `operands`.
  static void emit(Words& w, spv::Op o, std::initializer_list<uint32_t> lead, Operands operands = {});
  static void emitWithString(Words& w, spv::Op o, std::initializer_list<uint32_t> lead, std::string_view s,
                             Operands operands = {});
  // The type or constant `o` whose operands after the result id are `head`
  // then `tail`, made on first use. `hasType`: an OpConstant*, whose result
  // type (head's first word) comes before the id.
  uint32_t cached(spv::Op o, bool hasType, Operands head, Operands tail = {});
  // The cache: open addressing over keys laid end to end in cacheKeys_
  // (a table of a few hundred slots, no allocation per entry).
  struct Slot {
    uint32_t offset = 0;  // of the key in cacheKeys_
    uint32_t length = 0;
    uint32_t id = 0;      // 0: empty
  };
  static size_t hashWords(const uint32_t* w, size_t n);
  Slot& slotFor(const uint32_t* key, size_t n);
  void growCache();

  uint32_t version_;
  uint32_t next_ = 1;
  uint32_t glsl_ = 0;
  std::vector<spv::Capability> caps_;
  Words extImports_, entryPoints_, execModes_, debug_, annotations_, globals_;
  Words functions_, fnHeader_, fnLocals_, fnBody_;
  bool inFunction_ = false;
  bool firstBlock_ = false;
  bool blockOpen_ = false;
  std::vector<Slot> slots_;  // a power of two, at most half full
  size_t cached_ = 0;
  Words cacheKeys_;  // each key: the opcode, then the operands after the id

  // Forwarding within a block: a load of a Function variable whose value the
  // block stored or loaded before is that value, with no OpLoad. Stores stay
  // (spirv-opt's dead-code pass drops those nothing reads, and a temporary
  // nothing else touched goes below), so each load forwarded is one
  // spirv-opt's load-store pass would have had to remove.
  // A store through an access chain into the variable, or any other use of
  // the variable or a chain into it (a call, Modf's pointer), forgets it.
  // Each id's entry in roots_ is the variable it is or points into (0 for
  // none); a variable's own entry also carries kTouched once the variable is
  // used otherwise than by a whole store.
  static constexpr uint32_t kTouched = 0x80000000u;
  uint32_t rootOf(uint32_t id) const { return id < roots_.size() ? roots_[id] & ~kTouched : 0; }
  void setRoot(uint32_t id, uint32_t variable);
  void forget(uint32_t variable);
  void forgetUsed(Operands operands);  // forgets the variable under each operand
  std::vector<uint32_t> roots_;  // by id
  std::vector<std::pair<uint32_t, uint32_t>> known_;  // variable -> its value, in the open block
  uint32_t knownValue(uint32_t variable) const;
  // Private variables are roots too (forwarded within a block, forgotten at
  // a call, which may write them), always touched: another function may
  // read them, so only spirv-opt or spirv_tools/straight_line.cpp drops them.
  std::vector<uint32_t> privates_;

  // Members: a chain into a variable with constant indices is recorded
  // (chains_); while the block knows the variable's value, a store through
  // it stores the whole value with the member replaced, and a load takes
  // the member from the value, so a struct or vector local (Cg's `OUT.color
  // = ...; return OUT;`) needs no load, no chain and no variable after all.
  // A chain used any other way touches the variable; one nothing used goes
  // at endFunction. shapes_ holds each composite type's member types.
  struct Chain {
    uint32_t variable = 0;
    uint32_t base = 0;  // the recorded chain this one continues, if any
    std::vector<uint32_t> indices;
  };
  std::unordered_map<uint32_t, Chain> chains_;
  std::vector<uint8_t> chainUsed_;  // by id
  std::unordered_map<uint32_t, std::vector<uint32_t>> shapes_;  // composite type -> member types
  std::unordered_map<uint32_t, uint32_t> pointee_;  // pointer type, and root variable -> the type pointed to
  std::unordered_map<uint32_t, uint32_t> intConstants_;  // OpConstant of a 32-bit integer -> its value
  std::unordered_map<uint32_t, std::vector<uint32_t>> constructs_;  // OpCompositeConstruct -> its operands
  std::unordered_map<uint32_t, uint32_t> nulls_;  // OpConstantNull -> its type
  // A constructor of every member of one value in order is that value
  // (`float2(v.x, v.y)`): value() returns it. Each value's type, and each
  // single extract's composite and index, tell it.
  std::unordered_map<uint32_t, uint32_t> typeOf_;
  std::unordered_map<uint32_t, std::pair<uint32_t, uint32_t>> extracts_;
  uint32_t rebuilt(uint32_t type, Operands operands) const;
  std::vector<uint8_t> named_;  // by id: the first name given stays the only one
  static constexpr size_t kMaxForwardedMembers = 16;
  bool forwardable(uint32_t type, const std::vector<uint32_t>& indices) const;
  uint32_t memberOf(uint32_t whole, uint32_t type, uint32_t k);
  uint32_t memberAt(uint32_t whole, uint32_t type, const std::vector<uint32_t>& indices);
  uint32_t withMember(uint32_t whole, uint32_t type, const std::vector<uint32_t>& indices, size_t at, uint32_t part);
  void dropUnusedChains();
  // (vector type, scalar, splat of it) made in the open block: a scalar widened
  // twice, as lerp's weight is in each of two lerps, is constructed once.
  std::vector<std::array<uint32_t, 3>> splats_;

  // Dead temporaries: a Function variable that nothing names and nothing
  // but whole stores touched (every load of it was forwarded) goes at
  // endFunction with its stores, as the entry's out parameters do once its
  // body is lowered into the wrapper; the pointer types and constants only
  // they used go at finish.
  void markUsed(Operands operands);
  bool dead(uint32_t variable) const { return !(roots_[variable] & kTouched); }
  void dropDeadLocals();
  void dropUnusedGlobals();
  Words maybeUnused_;  // types and constants that dropped instructions used
};

}  // namespace cgvk
