// NodeArena's blocks, and the few it keeps for the next program.
//
// Freed to malloc at the end of every compile, the blocks came back as
// fresh pages on the next: glibc returns the top of its heap to the system
// once more than 128 KiB of it is free, and on the virtual machines we
// measured each page then costs microseconds to fault in again, more than
// the compile spends on the nodes in it. A thread keeps up to kKeptBytes of
// blocks for its next program instead (the AST of a program of some 30,000
// lines); a host that compiles again and again (hot reload) faults none of
// them in twice.
#include "syntax/node_arena.h"

namespace cgvk {

namespace {

constexpr size_t kKeptBytes = 32u << 20;

// Set when the thread's kept blocks are destroyed (at its exit): an arena
// destroyed after that, a static one say, frees its blocks instead.
thread_local bool keptGone = false;

struct KeptBlocks {
  std::vector<std::unique_ptr<std::byte[]>> blocks;
  ~KeptBlocks() { keptGone = true; }
};

KeptBlocks* kept() {
  if (keptGone) return nullptr;
  thread_local KeptBlocks k;
  return &k;
}

}  // namespace

void* NodeArena::grow(size_t size) {
  if (size > kBlock) {
    large_.push_back(std::make_unique_for_overwrite<std::byte[]>(size));
    return large_.back().get();
  }
  KeptBlocks* spare = kept();
  if (spare && !spare->blocks.empty()) {
    blocks_.push_back(std::move(spare->blocks.back()));
    spare->blocks.pop_back();
  } else {
    blocks_.push_back(std::make_unique_for_overwrite<std::byte[]>(kBlock));
  }
  next_ = blocks_.back().get() + size;
  end_ = blocks_.back().get() + kBlock;
  CGVK_NODE_UNPOISON(blocks_.back().get(), size);
  return blocks_.back().get();
}

NodeArena::~NodeArena() {
  KeptBlocks* spare = kept();
  for (auto& b : blocks_) {
    CGVK_NODE_UNPOISON(b.get(), kBlock);  // for malloc, if it is freed
    if (spare && spare->blocks.size() * kBlock < kKeptBytes) {
      CGVK_NODE_POISON(b.get(), kBlock);  // until it is given out again
      spare->blocks.push_back(std::move(b));
    }
  }
}

}  // namespace cgvk
