// The bytes of a program's std140 uniform block, written leaf by leaf from
// the compiler's reflection (offsets, strides, row-major matrices).
//
// Pure CPU code: the device only ever sees bytes(), so packing is testable
// without Vulkan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/reflection.h"

namespace cgvk::program {

// What a uniform path names: a whole leaf, or one element of an array leaf.
struct UniformTarget {
  const UniformMember* member = nullptr;
  uint32_t firstElement = 0;
  uint32_t elementCount = 1;  // array elements covered (1 for a non-array leaf)

  // Numbers a setter must supply: components per element times elements.
  uint32_t valueCount() const { return member->type.components() * elementCount; }
};

// Finds the leaf `path` names ("light.eyePosition", "weights", "weights[2]").
// Throws cgvk::Error for an unknown path (naming close matches) or an index
// out of range.
UniformTarget locateUniform(const std::vector<UniformMember>& members, std::string_view path);

// "did you mean 'light.eyePosition'?" or the list of uniforms, for messages
// about a path that names nothing.
std::string nearbyUniformNames(const std::vector<UniformMember>& members, std::string_view path);

// "3 values", "16 values (4 rows of 4)", "6 values (2 elements of 3)".
std::string describeValueCount(const UniformTarget& target);

class UniformBlock {
 public:
  UniformBlock() = default;
  // Checks that every leaf lies inside the block and writes the defaults
  // the reflection carries; every other byte starts as 0.
  explicit UniformBlock(const Reflection& reflection);

  // Sets a leaf or an element from row-major values. Float values are not
  // accepted for int/bool leaves (Cg's cgSetParameter*i is the way there);
  // integer values convert for float leaves.
  void set(std::string_view path, std::span<const float> values);
  void set(std::string_view path, std::span<const int32_t> values);
  void set(std::string_view path, std::span<const uint32_t> values);
  // Sets the bytes of Cg buffer `index` whole from the first of `bytes`
  // (at least the buffer's size); `stage` names the program in messages.
  void setBuffer(std::string_view stage, uint32_t index, std::span<const std::byte> bytes);

  // The uniform block's bytes; a Cg buffer's (Reflection::buffers, in its
  // order) by bufferBytes.
  const std::vector<std::byte>& bytes() const { return bytes_; }
  const std::vector<std::byte>& bufferBytes(size_t i) const { return buffers_[i]; }
  const std::vector<UniformBuffer>& buffers() const { return bufferInfo_; }
  const std::vector<UniformMember>& members() const { return members_; }

  // Whether bytes() changed since the last clearDirty(): the runtime uploads
  // only then.
  bool dirty() const { return dirty_; }
  void clearDirty() { dirty_ = false; }

 private:
  // Byte offset of component `k` (row-major index) of element `element`.
  static uint32_t byteOffset(const UniformMember& m, uint32_t element, uint32_t k);
  template <typename Put>
  void write(const UniformTarget& target, size_t count, std::string_view path, Put put);

  // Where a member's bytes are: the uniform block's, or its buffer's.
  std::vector<std::byte>& storage(const UniformMember& m);
  // The position of Cg buffer `index` in bufferInfo_; its size if none.
  size_t bufferSlot(int64_t index) const;

  std::vector<UniformMember> members_;
  std::vector<std::byte> bytes_;
  std::vector<UniformBuffer> bufferInfo_;
  std::vector<std::vector<std::byte>> buffers_;
  bool dirty_ = true;
};

}  // namespace cgvk::program
