// Uniform packing; see uniform_block.h.
#include "program/uniform_block.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "cgvk/runtime.h"
#include "program/varyings.h"

namespace cgvk::program {
namespace {

// How many names an "unknown uniform" message lists before it cuts off.
constexpr size_t kMaxListedNames = 12;

size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

uint32_t elements(const UniformMember& m) { return m.arraySize ? m.arraySize : 1; }

}  // namespace

std::string nearbyUniformNames(const std::vector<UniformMember>& members, std::string_view path) {
  if (members.empty()) return "the program has no uniforms";
  std::vector<std::pair<size_t, std::string_view>> close;
  size_t limit = std::max<size_t>(2, path.size() / 3);
  for (const UniformMember& m : members) {
    size_t d = editDistance(path, m.path);
    // A path that is a prefix of leaves ("light" for "light.eyePosition")
    // is close too: the caller probably meant one of its members.
    bool prefix = m.path.size() > path.size() && m.path.compare(0, path.size(), path) == 0 &&
                  (m.path[path.size()] == '.' || m.path[path.size()] == '[');
    if (d <= limit || prefix) close.emplace_back(prefix ? 0 : d, m.path);
  }
  std::stable_sort(close.begin(), close.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string out;
  if (!close.empty()) {
    out = "did you mean ";
    for (size_t i = 0; i < close.size() && i < 3; ++i) out += (i ? ", '" : "'") + std::string(close[i].second) + "'";
    return out + "?";
  }
  out = "the uniforms are ";
  for (size_t i = 0; i < members.size() && i < kMaxListedNames; ++i) out += (i ? ", " : "") + members[i].path;
  if (members.size() > kMaxListedNames) out += ", ...";
  return out;
}

UniformTarget locateUniform(const std::vector<UniformMember>& members, std::string_view path) {
  for (const UniformMember& m : members)
    if (m.answersTo(path)) return {&m, 0, elements(m)};
  // "name[i]": one element of an array leaf.
  if (!path.empty() && path.back() == ']') {
    size_t open = path.rfind('[');
    std::string_view base = path.substr(0, open == std::string_view::npos ? 0 : open);
    std::string_view digits = open == std::string_view::npos ? "" : path.substr(open + 1, path.size() - open - 2);
    bool numeric = !digits.empty() && digits.size() <= 9 &&
                   std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    for (const UniformMember& m : members) {
      if (m.path != base || !numeric) continue;
      uint32_t index = static_cast<uint32_t>(std::stoul(std::string(digits)));
      if (m.arraySize == 0) throw Error("uniform '" + m.path + "' is not an array; '" + std::string(path) + "' names nothing");
      if (index >= m.arraySize)
        throw Error("uniform '" + m.path + "' has " + std::to_string(m.arraySize) + " elements; index " +
                    std::to_string(index) + " is out of range");
      return {&m, index, 1};
    }
  }
  throw Error("unknown uniform '" + std::string(path) + "'; " + nearbyUniformNames(members, path));
}

std::string describeValueCount(const UniformTarget& t) {
  const ValueType& type = t.member->type;
  std::string out = std::to_string(t.valueCount()) + (t.valueCount() == 1 ? " value" : " values");
  if (type.matrix && t.elementCount == 1)
    out += " (" + std::to_string(type.rows) + " rows of " + std::to_string(type.columns) + ")";
  else if (t.elementCount > 1 && type.components() > 1)
    out += " (" + std::to_string(t.elementCount) + " elements of " + std::to_string(type.components()) + ")";
  return out;
}

size_t UniformBlock::bufferSlot(int64_t index) const {
  size_t i = 0;
  while (i < bufferInfo_.size() && int64_t(bufferInfo_[i].index) != index) ++i;
  return i;
}

std::vector<std::byte>& UniformBlock::storage(const UniformMember& m) {
  if (m.buffer < 0) return bytes_;
  if (size_t i = bufferSlot(m.buffer); i < buffers_.size()) return buffers_[i];
  throw Error("reflection of uniform '" + m.path + "' names buffer " + std::to_string(m.buffer) +
              ", which the reflection does not list");
}

UniformBlock::UniformBlock(const Reflection& reflection)
    : members_(reflection.uniforms), bytes_(reflection.uniformBlockSize), bufferInfo_(reflection.buffers) {
  for (const UniformBuffer& b : bufferInfo_) buffers_.emplace_back(b.size);
  for (const UniformMember& m : members_) {
    const ValueType& t = m.type;
    std::string where = "reflection of uniform '" + m.path + "'";
    const std::vector<std::byte>& bytes = storage(m);
    if (t.components() == 0 || t.rows > 4 || t.columns > 4) throw Error(where + " has an invalid type");
    if (m.arraySize && m.arrayStride == 0) throw Error(where + " is an array with stride 0");
    if (t.matrix && m.matrixStride == 0) throw Error(where + " is a matrix with stride 0");
    // The highest byte any component of any element touches.
    uint64_t last = 0;
    for (uint32_t k = 0; k < t.components(); ++k)
      last = std::max<uint64_t>(last, byteOffset(m, elements(m) - 1, k) + 4ull);
    if (last > bytes.size())
      throw Error(where + " reaches byte " + std::to_string(last) + " of a " + std::to_string(bytes.size()) +
                  (m.buffer < 0 ? "-byte uniform block" : "-byte buffer " + std::to_string(m.buffer)));
    if (m.defaultValue.empty()) continue;
    size_t want = size_t(t.components()) * elements(m);
    if (m.defaultValue.size() != want)
      throw Error(where + " has a default of " + std::to_string(m.defaultValue.size()) + " values; its type needs " +
                  std::to_string(want));
    UniformTarget all{&m, 0, elements(m)};
    if (isIntegerKind(t.scalar)) {
      std::vector<int32_t> v;
      for (double d : m.defaultValue)
        v.push_back(std::isnan(d) ? 0 : static_cast<int32_t>(std::clamp(d, -2147483648.0, 2147483647.0)));
      write(all, v.size(), m.path, [&](size_t i) { return v[i]; });
    } else {
      std::vector<float> v(m.defaultValue.begin(), m.defaultValue.end());
      write(all, v.size(), m.path, [&](size_t i) { return v[i]; });
    }
  }
}

uint32_t UniformBlock::byteOffset(const UniformMember& m, uint32_t element, uint32_t k) {
  uint32_t base = m.offset + element * m.arrayStride;
  if (!m.type.matrix) return base + k * 4;
  uint32_t r = k / m.type.columns, c = k % m.type.columns;
  // Row-major: each row is contiguous; column-major: each column is.
  return m.rowMajor ? base + r * m.matrixStride + c * 4 : base + c * m.matrixStride + r * 4;
}

template <typename Put>
void UniformBlock::write(const UniformTarget& target, size_t count, std::string_view path, Put put) {
  const UniformMember& m = *target.member;
  if (count != target.valueCount())
    throw Error("uniform '" + std::string(path) + "' (" + typeName(m.type) +
                (m.arraySize && target.elementCount > 1 ? "[" + std::to_string(m.arraySize) + "]" : "") + ") expects " +
                describeValueCount(target) + ", got " + std::to_string(count));
  uint32_t comps = m.type.components();
  std::vector<std::byte>& bytes = storage(m);
  for (uint32_t e = 0; e < target.elementCount; ++e) {
    for (uint32_t k = 0; k < comps; ++k) {
      auto value = put(size_t(e) * comps + k);
      uint32_t bits;
      // std140 holds float/half/fixed as 32-bit floats, int as int32 and
      // bool as a 32-bit 0 or 1 (SPIR-V has no bool in memory).
      if (m.type.scalar == ScalarKind::Bool) bits = value != 0 ? 1u : 0u;
      else if (isIntegerKind(m.type.scalar)) bits = static_cast<uint32_t>(static_cast<int32_t>(value));
      else {
        float f = static_cast<float>(value);
        std::memcpy(&bits, &f, 4);
      }
      std::memcpy(bytes.data() + byteOffset(m, target.firstElement + e, k), &bits, 4);
    }
  }
  dirty_ = true;
}

void UniformBlock::setBuffer(std::string_view stage, uint32_t index, std::span<const std::byte> bytes) {
  if (size_t i = bufferSlot(index); i < buffers_.size()) {
    std::vector<std::byte>& to = buffers_[i];
    if (bytes.size() < to.size())
      throw Error("buffer " + std::to_string(index) + " ('" + bufferInfo_[i].name + "') of the " + std::string(stage) +
                  " program reads " + std::to_string(to.size()) + " bytes; " + std::to_string(bytes.size()) +
                  " given");
    std::copy(bytes.begin(), bytes.begin() + std::ptrdiff_t(to.size()), to.begin());
    dirty_ = true;
    return;
  }
  std::string have;
  for (const UniformBuffer& b : bufferInfo_) have += (have.empty() ? "" : ", ") + std::to_string(b.index);
  throw Error("the " + std::string(stage) + " program has no buffer " + std::to_string(index) +
              (have.empty() ? std::string("; it reads none") : "; its buffers: " + have));
}

void UniformBlock::set(std::string_view path, std::span<const float> values) {
  UniformTarget target = locateUniform(members_, path);
  if (isIntegerKind(target.member->type.scalar))
    throw Error("uniform '" + std::string(path) + "' is " + typeName(target.member->type) +
                ": set it with integers, not floats");
  write(target, values.size(), path, [&](size_t i) { return values[i]; });
}

void UniformBlock::set(std::string_view path, std::span<const int32_t> values) {
  UniformTarget target = locateUniform(members_, path);
  if (target.member->type.scalar == ScalarKind::UInt)
    for (int32_t v : values)
      if (v < 0) throw Error("uniform '" + std::string(path) + "' is unsigned: " + std::to_string(v) + " is negative");
  if (isIntegerKind(target.member->type.scalar))
    write(target, values.size(), path, [&](size_t i) { return values[i]; });
  else
    write(target, values.size(), path, [&](size_t i) { return static_cast<float>(values[i]); });
}

void UniformBlock::set(std::string_view path, std::span<const uint32_t> values) {
  UniformTarget target = locateUniform(members_, path);
  if (target.member->type.scalar == ScalarKind::Int)
    for (uint32_t v : values)
      if (v > uint32_t(std::numeric_limits<int32_t>::max()))
        throw Error("uniform '" + std::string(path) + "' is " + typeName(target.member->type) + ": " +
                    std::to_string(v) + " is out of its range");
  if (isIntegerKind(target.member->type.scalar))
    write(target, values.size(), path, [&](size_t i) { return static_cast<int32_t>(values[i]); });
  else
    write(target, values.size(), path, [&](size_t i) { return static_cast<float>(values[i]); });
}

}  // namespace cgvk::program
