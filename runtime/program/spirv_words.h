// The one walk over a SPIR-V module's words that the runtime's readers
// (spirv_scan) and rewrites (render/spirv_patch) share: the header, then
// instruction after instruction, each its word count and opcode in its
// first word and its operands after (SPIR-V 1.6, 2.3 "Physical Layout of a
// SPIR-V Module and Instruction"; literal strings, 2.2.1). Opcodes and
// enumerants are SPIRV-Headers' (spv::Op...).
#pragma once

#include <spirv/unified1/spirv.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cgvk/runtime.h"

namespace cgvk::program {

// Magic number, version, generator, bound, schema (2.3, table 1).
constexpr size_t kSpirvHeaderWords = 5;

// The messages a walk throws as cgvk::Error: `notModule` for words without
// the header, `malformed` for an instruction of no words, one past the
// module's end, or a word or literal string read past its instruction's end.
struct SpirvErrors {
  const char* notModule;
  const char* malformed;
};

// The first word of an instruction of `count` words.
constexpr uint32_t instructionWord(spv::Op op, uint32_t count) { return (count << spv::WordCountShift) | uint32_t(op); }

// One instruction of a module, as the walk hands it out.
class Instruction {
 public:
  Instruction(const std::vector<uint32_t>& module, size_t at, const SpirvErrors& errors)
      : module_(&module), at_(at), errors_(&errors) {}

  spv::Op op() const { return spv::Op((*module_)[at_] & spv::OpCodeMask); }
  uint32_t count() const { return (*module_)[at_] >> spv::WordCountShift; }  // its words, the first one included
  size_t offset() const { return at_; }  // of its first word in the module
  std::span<const uint32_t> words() const { return {module_->data() + at_, count()}; }

  // Word k (0 is the count and opcode, 1 the first operand).
  uint32_t word(uint32_t k) const {
    if (k >= count()) throw Error(errors_->malformed);
    return (*module_)[at_ + k];
  }

  // The literal string from word k on: UTF-8 bytes, the first in a word's
  // low byte, ending with a NUL that the instruction must hold. `*next`,
  // where given, gets the word after the string's last.
  std::string string(uint32_t k, uint32_t* next = nullptr) const {
    std::string out;
    for (; k < count(); ++k) {
      for (int b = 0; b < 4; ++b) {
        const char c = static_cast<char>(((*module_)[at_ + k] >> (8 * b)) & 0xffu);
        if (c == '\0') {
          if (next) *next = k + 1;
          return out;
        }
        out.push_back(c);
      }
    }
    throw Error(errors_->malformed);
  }

 private:
  const std::vector<uint32_t>* module_;
  size_t at_;
  const SpirvErrors* errors_;
};

// Appends the instruction, as it is, to `out`.
inline void appendInstruction(std::vector<uint32_t>& out, const Instruction& in) {
  const std::span<const uint32_t> words = in.words();
  out.insert(out.end(), words.begin(), words.end());
}

// Throws errors.notModule unless `words` starts with a SPIR-V header.
inline void checkSpirvHeader(const std::vector<uint32_t>& words, const SpirvErrors& errors) {
  if (words.size() < kSpirvHeaderWords || words[0] != spv::MagicNumber) throw Error(errors.notModule);
}

// Calls visit(instruction) for each instruction after the header, in order;
// throws as SpirvErrors says before visiting one that does not fit.
template <typename Visit>
void forEachInstruction(const std::vector<uint32_t>& words, const SpirvErrors& errors, Visit visit) {
  checkSpirvHeader(words, errors);
  for (size_t at = kSpirvHeaderWords; at < words.size();) {
    const Instruction in(words, at, errors);
    if (in.count() == 0 || at + in.count() > words.size()) throw Error(errors.malformed);
    visit(in);
    at += in.count();
  }
}

}  // namespace cgvk::program
