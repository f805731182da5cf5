// The memory of a program's expression and statement nodes.
//
// A program makes one node per expression, a million for 100,000 lines.
// Taken one by one from malloc they lay wherever its free lists put them,
// so every walk of the tree (check, lower, destroy) missed the caches
// once a program outgrew them, and malloc's own bookkeeping was a fifth of
// a large compile. The translation unit's arena gives them out in blocks,
// in the order they are made, with their operand lists (a memory resource
// for std::pmr containers): the nodes of one function lie together.
// Spellings (names, semantics) are copied into it too, packed without
// alignment. Expressions, types as written, statements and variable
// declarations own nothing outside the arena (`kFreedWithArena`, or
// trivially destructible), so NodeDelete does not destroy them one by one:
// walking a large tree only to free it cost a fifth of a 10,000-line
// compile. The arena frees the memory, after the translation unit's
// declarations are gone, and keeps some of its blocks for the thread's
// next program (node_arena.cpp).
#pragma once

#include <cstddef>
#include <cstring>
#include <memory>
#include <memory_resource>
#include <new>
#include <string_view>
#include <utility>
#include <vector>

// Under AddressSanitizer a destroyed node is poisoned until its memory is
// given out again, so that a use after free is still caught.
#if defined(__SANITIZE_ADDRESS__)
#define CGVK_NODE_ARENA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CGVK_NODE_ARENA_ASAN 1
#endif
#endif
#ifdef CGVK_NODE_ARENA_ASAN
#include <sanitizer/asan_interface.h>
#define CGVK_NODE_POISON(p, n) ASAN_POISON_MEMORY_REGION(p, n)
#define CGVK_NODE_UNPOISON(p, n) ASAN_UNPOISON_MEMORY_REGION(p, n)
#else
#define CGVK_NODE_POISON(p, n) ((void)(p), (void)(n))
#define CGVK_NODE_UNPOISON(p, n) ((void)(p), (void)(n))
#endif

namespace cgvk {

class NodeArena final : public std::pmr::memory_resource {
 public:
  NodeArena() = default;
  NodeArena(const NodeArena&) = delete;
  NodeArena& operator=(const NodeArena&) = delete;
  ~NodeArena() override;

  template <class T, class... Args>
  T* make(Args&&... args) {
    static_assert(alignof(T) <= kAlign);
    return new (allocate(sizeof(T))) T(std::forward<Args>(args)...);
  }

  // A copy of `s` that lives as long as the arena.
  std::string_view text(std::string_view s) {
    if (s.empty()) return {};
    if (static_cast<size_t>(textEnd_ - textNext_) < s.size()) growText(s.size());
    char* p = textNext_;
    textNext_ += s.size();
    CGVK_NODE_UNPOISON(p, s.size());
    std::memcpy(p, s.data(), s.size());
    return {p, s.size()};
  }

 private:
  void* do_allocate(size_t bytes, size_t align) override {
    return align <= kAlign ? allocate(bytes) : ::operator new(bytes, std::align_val_t(align));
  }
  // Memory given back (a list that grew) stays in the arena until its end.
  void do_deallocate(void* p, size_t bytes, size_t align) override {
    if (align > kAlign) ::operator delete(p, std::align_val_t(align));
    else CGVK_NODE_POISON(p, bytes);
  }
  bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override { return this == &other; }

  static constexpr size_t kAlign = alignof(std::max_align_t);
  // Blocks of 64 KiB, below malloc's mmap threshold (128 KiB): larger ones
  // would be mapped, and their pages faulted in, on every compile.
  static constexpr size_t kBlock = 64 << 10;

  void* allocate(size_t size) {
    size = (size + kAlign - 1) & ~(kAlign - 1);
    if (static_cast<size_t>(end_ - next_) < size) return grow(size);
    void* p = next_;
    next_ += size;
    CGVK_NODE_UNPOISON(p, size);
    return p;
  }
  // A new block (one kept from an earlier program where there is one) and
  // `size` bytes of it; more than a block (a list of thousands of
  // operands) gets a block of its own.
  void* grow(size_t size);
  // A block for text (its own for more than a block's worth).
  void growText(size_t size);
  std::byte* takeBlock();
  std::byte* takeLarge(size_t size);  // not kept

  std::vector<std::unique_ptr<std::byte[]>> blocks_;  // each kBlock bytes
  std::vector<std::unique_ptr<std::byte[]>> large_;   // larger, not kept
  std::byte* next_ = nullptr;
  std::byte* end_ = nullptr;
  char* textNext_ = nullptr;
  char* textEnd_ = nullptr;
};

// Destroys a node made in a NodeArena, leaving its memory to the arena;
// one whose type says `kFreedWithArena` owns nothing the arena does not
// and is left as it is.
struct NodeDelete {
  template <class T>
  void operator()(T* node) const noexcept {
    if constexpr (!requires { T::kFreedWithArena; }) node->~T();
    CGVK_NODE_POISON(node, sizeof(T));
  }
};

}  // namespace cgvk
