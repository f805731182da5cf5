// NodeArena's blocks, and the few it keeps for the next program.
//
// Freed to malloc at the end of every compile, the blocks came back as
// fresh pages on the next: glibc returns the top of its heap to the system
// once more than 128 KiB of it is free, and on the virtual machines we
// measured each page then costs microseconds to fault in again, more than
// the compile spends on the nodes in it. A thread keeps up to kKeptBytes of
// blocks for its next program instead (the AST of a program of some 50,000
// lines); a host that compiles again and again (hot reload) faults none of
// them in twice.
#include "syntax/node_arena.h"

namespace cgvk {

namespace {

constexpr size_t kKeptBytes = 32u << 20;

struct KeptBlocks {
  std::vector<std::unique_ptr<std::byte[]>> blocks;
};

KeptBlocks& kept() {
  thread_local KeptBlocks k;
  return k;
}

}  // namespace

void* NodeArena::grow(size_t size) {
  if (size > kBlock) {
    large_.push_back(std::make_unique_for_overwrite<std::byte[]>(size));
    return large_.back().get();
  }
  std::vector<std::unique_ptr<std::byte[]>>& spare = kept().blocks;
  if (!spare.empty()) {
    blocks_.push_back(std::move(spare.back()));
    spare.pop_back();
  } else {
    blocks_.push_back(std::make_unique_for_overwrite<std::byte[]>(kBlock));
  }
  next_ = blocks_.back().get() + size;
  end_ = blocks_.back().get() + kBlock;
  CGVK_NODE_UNPOISON(blocks_.back().get(), size);
  return blocks_.back().get();
}

NodeArena::~NodeArena() {
  std::vector<std::unique_ptr<std::byte[]>>& spare = kept().blocks;
  for (auto& b : blocks_) {
    CGVK_NODE_UNPOISON(b.get(), kBlock);  // poisoned again as it is given out
    if (spare.size() * kBlock < kKeptBytes) {
      CGVK_NODE_POISON(b.get(), kBlock);
      spare.push_back(std::move(b));
    }
  }
}

}  // namespace cgvk
