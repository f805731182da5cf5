// std140 layout (Vulkan spec 15.6.4 "Offset and Stride Assignment") of Cg
// types in the uniform block. Cg matrices are row-major: each row is laid
// out as a vector, rows matrixStride apart.
#pragma once

#include <vector>

#include "sema/types.h"

namespace cgvk {

struct Std140 {
  uint32_t align = 4;
  uint32_t size = 4;
  uint32_t arrayStride = 0;   // arrays
  uint32_t matrixStride = 0;  // matrices and arrays of matrices
  std::vector<uint32_t> fieldOffsets;  // structs
};

Std140 std140Layout(const Type* t);

}  // namespace cgvk
