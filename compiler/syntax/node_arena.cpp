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

#include "lex/thread_kept.h"

namespace cgvk {

namespace {

constexpr size_t kKeptBytes = 32u << 20;

using KeptBlocks = ThreadKept<std::vector<std::unique_ptr<std::byte[]>>>;

}  // namespace

void* NodeArena::grow(size_t size) {
  if (size > kBlock) return takeLarge(size);
  std::byte* block = takeBlock();
  next_ = block + size;
  end_ = block + kBlock;
  CGVK_NODE_UNPOISON(block, size);
  return block;
}

void NodeArena::growText(size_t size) {
  const bool large = size > kBlock;
  textNext_ = reinterpret_cast<char*>(large ? takeLarge(size) : takeBlock());
  textEnd_ = textNext_ + (large ? size : kBlock);
}

std::byte* NodeArena::takeLarge(size_t size) {
  large_.push_back(std::make_unique_for_overwrite<std::byte[]>(size));
  return large_.back().get();
}

std::byte* NodeArena::takeBlock() {
  auto* spare = KeptBlocks::get();
  if (spare && !spare->empty()) {
    blocks_.push_back(std::move(spare->back()));
    spare->pop_back();
  } else {
    blocks_.push_back(std::make_unique_for_overwrite<std::byte[]>(kBlock));
  }
  return blocks_.back().get();
}

NodeArena::~NodeArena() {
  auto* spare = KeptBlocks::get();
  for (auto& b : blocks_) {
    CGVK_NODE_UNPOISON(b.get(), kBlock);  // for malloc, if it is freed
    if (spare && spare->size() * kBlock < kKeptBytes) {
      CGVK_NODE_POISON(b.get(), kBlock);  // until it is given out again
      spare->push_back(std::move(b));
    }
  }
}

}  // namespace cgvk
