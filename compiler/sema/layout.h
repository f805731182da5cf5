// std140 layout (Vulkan spec 15.6.4 "Offset and Stride Assignment") of Cg
// types in the uniform block. Cg matrices are row-major: each row is laid
// out as a vector, rows matrixStride apart.
//
// Cg's buffers (`BUFFER[n]`, named uniform blocks) have the layout of
// NV_parameter_buffer_object that the Cg runtime and NVIDIA's examples
// upload: every scalar, vector and matrix row takes a 16-byte register of its
// own (a `bool` and a `float3` before a `float` are three registers). It is
// std140 with every scalar and vector aligned and sized to 16 bytes, which
// Vulkan's uniform layout allows as explicit offsets.
#pragma once

#include <cstdint>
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

enum class BlockLayout : uint8_t { Std140, Registers };

Std140 std140Layout(const Type* t, BlockLayout layout = BlockLayout::Std140);

}  // namespace cgvk
