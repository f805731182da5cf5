// Batch execution: a vertex program's compute form (VertexOutputMode::Compute)
// run as a compute pipeline, and the Auto program that picks compute or
// graphics per run. Both implement cgvk::VertexProgram.
//
// Each varying input is its own uniform texel buffer and each output its own
// storage buffer (set 0, binding Varying::computeBinding,
// Varying::computeStride bytes a vertex; a 3-vector input 16 where the
// device cannot read R32G32B32 texels; an input read as 4-word texels of
// its packed words, Varying::computeTexelWords, and every buffer, hold the
// count rounded up to whole invocations), the uniform block sits at set 0
// binding 0, and a push constant holds the vertex count. Inputs are texels
// because drivers fetch those with vector gathers, where a storage-buffer
// read may loop over the lanes (lavapipe: 1.6x faster for C6E3v's inputs).
// Buffers are host-visible and, where the device has such memory,
// device-local too (on the H100: its whole heap), so inputs are written once
// where the shader reads them and outputs stay where it wrote them; the
// first output() after a run copies an output into host-cached memory
// where the host would otherwise read it uncached (vk::HostView).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>

#include "cgvk/runtime.h"

namespace cgvk::vk {
class VulkanDevice;
}

namespace cgvk::program {

// A program from a module compiled with VertexOutputMode::Compute. Throws
// cgvk::Error when the module is not one or the device cannot run it.
std::shared_ptr<VertexProgram> makeComputeProgram(std::shared_ptr<vk::VulkanDevice> device, CompileResult module);

// The options a vertex program's compute form compiles with on `device`:
// the caller's, in VertexOutputMode::Compute, with the device's batch shape
// where the caller left CompileOptions::computeVertices at 0: on a CPU
// device four vertices an invocation, stored as 64-bit words where
// cpuWideStores says so; on a GPU one vertex an invocation. Where the
// caller left CompileOptions::computeLocalSize at 0, a CPU device's
// workgroups have cpuLocalSize invocations, a GPU's 64.
CompileOptions computeOptions(const CompileOptions& options, const std::shared_ptr<vk::VulkanDevice>& device);

// A CPU device's workgroup: 256 invocations, at most the device's limits.
uint32_t cpuLocalSize(const vk::VulkanDevice& device);

// Whether a CPU device's compute forms store 64-bit words: never without
// shaderInt64; CGVK_COMPUTE_STORE_BITS=32 or 64 where set; with
// CGVK_COMPUTE_STORE_BITS=probe whichever width ran a probe faster on the
// device, measured at its first compute program and kept; else 64 bits
// except on Intel processors (program/store_width.cpp).
bool cpuWideStores(const std::shared_ptr<vk::VulkanDevice>& device);

// RunMode::Auto: `graphics` for runs under `threshold` vertices, `compute`
// from there on. Uniforms and inputs go to both.
std::shared_ptr<VertexProgram> makeAutoProgram(std::shared_ptr<VertexProgram> graphics,
                                               std::shared_ptr<VertexProgram> compute, uint32_t threshold);

// The format of `components` (1 to 4) 32-bit words of `kind` as stored
// (ScalarKind::Float, Int or UInt): a vertex attribute's, and the compute
// form's texels. Uniform texel buffers of 1, 2 and 4 words are mandatory in
// Vulkan 1.0; of 3, optional (a 3-vector takes 4 words where the device
// lacks them).
VkFormat wordFormat(ScalarKind kind, uint32_t components);

// The Vulkan device behind a cgvk::Device; a clear Error for null or foreign ones.
std::shared_ptr<vk::VulkanDevice> vulkanDevice(const std::shared_ptr<Device>& device);
// Throws the compile's diagnostics as a CompileError.
[[noreturn]] void throwCompileError(CompileResult& result);

}  // namespace cgvk::program
