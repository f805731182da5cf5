// The few facts the runtime reads from a SPIR-V module itself rather than
// from reflection: the vertex entry point's name and its execution modes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgvk::program {

struct ModuleFacts {
  std::string vertexEntry;  // name of the (first) Vertex entry point
  bool transformFeedback = false;  // ExecutionMode Xfb on that entry point
};

// Throws cgvk::Error when `words` is not a SPIR-V module or has no vertex
// entry point.
ModuleFacts scanModule(const std::vector<uint32_t>& words);

}  // namespace cgvk::program
