// cgc's allocator for C++ objects (operator new and delete). A compile makes
// and frees hundreds of thousands of small objects (spirv-opt's instructions,
// operands and the maps of its analyses), and glibc's malloc took a fifth of
// a libretro program's whole compile on them (docs/performance.md, "The
// process"). Blocks up to 512 bytes come from 32 classes of 16 bytes, each a
// free list carved from 256 KiB chunks that live until the process ends;
// larger ones come from malloc. A 16-byte header before each block names its
// class (0 for malloc's), so that an unsized delete finds it, and keeps the
// 16-byte alignment malloc gives. A block freed on another thread joins that
// thread's list. Only cgc has it, and not in sanitized builds, whose
// allocators check every block.
#if CGVK_CGC_ALLOCATOR
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

constexpr size_t kHeader = 16;
constexpr size_t kGranule = 16;
constexpr size_t kClasses = 32;  // blocks of 16 to 512 bytes
constexpr size_t kChunk = size_t(256) << 10;

struct FreeBlock {
  FreeBlock* next;
};

struct Arena {
  FreeBlock* free[kClasses + 1];
  char* bump;
  char* end;
};

// Zero-initialised: no constructor to run, so new works from the first
// static initializer on.
thread_local Arena arena;

void* allocate(size_t n) noexcept {
  size_t c = n == 0 ? 1 : (n + kGranule - 1) / kGranule;
  if (c > kClasses) {
    auto* h = static_cast<char*>(std::malloc(n + kHeader));
    if (!h) return nullptr;
    *reinterpret_cast<size_t*>(h) = 0;
    return h + kHeader;
  }
  Arena& a = arena;
  if (FreeBlock* b = a.free[c]) {
    a.free[c] = b->next;
    return b;  // its header still names class c
  }
  const size_t need = kHeader + c * kGranule;
  if (size_t(a.end - a.bump) < need) {
    auto* chunk = static_cast<char*>(std::malloc(kChunk));
    if (!chunk) return nullptr;
    a.bump = chunk;
    a.end = chunk + kChunk;
  }
  char* h = a.bump;
  a.bump += need;
  *reinterpret_cast<size_t*>(h) = c;
  return h + kHeader;
}

void release(void* p) noexcept {
  if (!p) return;
  char* h = static_cast<char*>(p) - kHeader;
  const size_t c = *reinterpret_cast<size_t*>(h);
  if (c == 0) {
    std::free(h);
    return;
  }
  auto* b = static_cast<FreeBlock*>(p);
  b->next = arena.free[c];
  arena.free[c] = b;
}

void* allocateOrThrow(size_t n) {
  for (;;) {
    if (void* p = allocate(n)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(size_t n) { return allocateOrThrow(n); }
void* operator new[](size_t n) { return allocateOrThrow(n); }
void* operator new(size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, size_t) noexcept { release(p); }
void operator delete[](void* p, size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
#endif  // CGVK_CGC_ALLOCATOR
