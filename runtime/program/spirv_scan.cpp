// A minimal walk over SPIR-V instructions (SPIR-V 1.6 spec, section 2.3,
// "Physical Layout of a SPIR-V Module and Instruction").
#include "program/spirv_scan.h"

#include "cgvk/runtime.h"

namespace cgvk::program {
namespace {

constexpr uint32_t kMagic = 0x07230203;
constexpr uint32_t kHeaderWords = 5;
constexpr uint32_t kOpEntryPoint = 15;
constexpr uint32_t kOpExecutionMode = 16;
constexpr uint32_t kExecutionModelVertex = 0;
constexpr uint32_t kExecutionModeXfb = 11;

// A literal string: UTF-8 bytes, NUL-terminated, packed little-endian into
// words from `first` up to `end`.
std::string literalString(const std::vector<uint32_t>& words, size_t first, size_t end) {
  std::string out;
  for (size_t i = first; i < end; ++i) {
    for (int b = 0; b < 4; ++b) {
      char c = static_cast<char>((words[i] >> (8 * b)) & 0xff);
      if (c == '\0') return out;
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace

ModuleFacts scanModule(const std::vector<uint32_t>& words) {
  if (words.size() < kHeaderWords || words[0] != kMagic) throw Error("the program's code is not a SPIR-V module");
  ModuleFacts facts;
  uint32_t entryId = 0;
  bool haveEntry = false;
  std::vector<uint32_t> xfbIds;
  for (size_t at = kHeaderWords; at < words.size();) {
    uint32_t count = words[at] >> 16, opcode = words[at] & 0xffff;
    if (count == 0 || at + count > words.size()) throw Error("the program's SPIR-V module is truncated or malformed");
    if (opcode == kOpEntryPoint && count >= 4 && !haveEntry && words[at + 1] == kExecutionModelVertex) {
      entryId = words[at + 2];
      facts.vertexEntry = literalString(words, at + 3, at + count);
      haveEntry = true;
    } else if (opcode == kOpExecutionMode && count >= 3 && words[at + 2] == kExecutionModeXfb) {
      xfbIds.push_back(words[at + 1]);
    }
    at += count;
  }
  if (!haveEntry) throw Error("the program's SPIR-V module has no vertex entry point");
  for (uint32_t id : xfbIds) facts.transformFeedback = facts.transformFeedback || id == entryId;
  return facts;
}

}  // namespace cgvk::program
