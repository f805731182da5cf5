// cgc's allocator for C++ objects (operator new and delete). A compile makes
// and frees hundreds of thousands of small objects (spirv-opt's instructions,
// operands and the maps of its analyses), and glibc's malloc took a fifth of
// a libretro program's whole compile on them (docs/performance.md, "The
// process"). Blocks up to 512 bytes come from 32 classes of 16 bytes, and up
// to 1 MiB from 11 classes of powers of two (vectors that grow: tokens,
// words), each a free list; larger ones come from malloc. A 16-byte header
// before each block names its class (0 for malloc's), so that an unsized
// delete finds it, and keeps the 16-byte alignment malloc gives. A block
// freed on another thread joins that thread's list.
//
// The blocks are carved from one region reserved at the first allocation
// and marked for transparent huge pages (madvise): a first touch of a 4 KiB
// page costs 10 to 13 us where the kernel maps pages one by one (the
// paravirtualized machines here), which made page faults a third of a
// small compile; a 2 MiB page is one fault of about 0.15 ms. A libretro
// program's compile touched some 120 pages of heap, the smallest compile 20,
// so the region serves from the first block (docs/performance.md); without huge pages, or
// past the region, the behaviour is malloc's. Only cgc has it, and not in sanitized
// builds, whose allocators check every block.
#if CGVK_CGC_ALLOCATOR
#include <sys/mman.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr size_t kHeader = 16;
constexpr size_t kGranule = 16;
constexpr size_t kSmall = 32;                    // classes 1..32: 16 to 512 bytes
constexpr size_t kMedium = 11;                   // classes 33..43: 1 KiB to 1 MiB
constexpr size_t kClasses = kSmall + kMedium;
constexpr size_t kChunk = size_t(256) << 10;     // small blocks are carved from chunks of this
constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kRegion = size_t(1) << 30;      // reserved, not committed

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

// The region: [next, end) is what is left; end is null until it is
// reserved, and (char*)1 where reserving failed.
std::atomic<char*> regionNext{nullptr};
std::atomic<char*> regionEnd{nullptr};
std::atomic_flag regionClaimed = ATOMIC_FLAG_INIT;

void reserveRegion() {
  if (regionClaimed.test_and_set()) {
    while (!regionEnd.load(std::memory_order_acquire)) {
    }
    return;
  }
  void* raw = mmap(nullptr, kRegion + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE,
                   -1, 0);
  if (raw == MAP_FAILED) {
    regionEnd.store(reinterpret_cast<char*>(1), std::memory_order_release);
    return;
  }
  auto base = (reinterpret_cast<uintptr_t>(raw) + kHugePage - 1) & ~uintptr_t(kHugePage - 1);
  char* p = reinterpret_cast<char*>(base);
  madvise(p, kRegion, MADV_HUGEPAGE);  // a hint: without it, 4 KiB pages
  regionNext.store(p, std::memory_order_relaxed);
  regionEnd.store(p + kRegion, std::memory_order_release);
}

// n bytes (a multiple of 16) from the region, or from malloc past it.
char* carve(size_t n) {
  char* end = regionEnd.load(std::memory_order_acquire);
  if (!end) {
    reserveRegion();
    end = regionEnd.load(std::memory_order_acquire);
  }
  if (end != reinterpret_cast<char*>(1)) {
    char* at = regionNext.fetch_add(static_cast<ptrdiff_t>(n), std::memory_order_relaxed);
    if (at + n <= end) return at;
  }
  return static_cast<char*>(std::malloc(n));
}

size_t classOf(size_t n) {
  if (n <= kSmall * kGranule) return n == 0 ? 1 : (n + kGranule - 1) / kGranule;
  size_t c = kSmall + 1, size = 1024;
  while (size < n && c <= kClasses) {
    size <<= 1;
    ++c;
  }
  return c <= kClasses ? c : 0;
}

size_t sizeOf(size_t c) { return c <= kSmall ? c * kGranule : size_t(1024) << (c - kSmall - 1); }

void* allocate(size_t n) noexcept {
  const size_t c = classOf(n);
  if (c == 0) {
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
  const size_t need = kHeader + sizeOf(c);
  char* h;
  if (c > kSmall) {
    h = carve(need);
  } else {
    if (size_t(a.end - a.bump) < need) {
      char* chunk = carve(kChunk);
      if (!chunk) return nullptr;
      a.bump = chunk;
      a.end = chunk + kChunk;
    }
    h = a.bump;
    a.bump += need;
  }
  if (!h) return nullptr;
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
