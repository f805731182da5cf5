// The capture pipeline: a vertex-only graphics pipeline whose outputs go to
// a transform feedback buffer, with rasterization discarded. This is how the
// runtime reads back exactly what a vertex program computed per vertex.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vulkan/device.h"

namespace cgvk::vk {

// One vertex input: its own binding (tightly packed, per vertex).
struct VertexAttribute {
  uint32_t location = 0;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t stride = 0;  // bytes per vertex
  bool consumed = true;  // the shader declares the location (an optimizer may have removed it)
};

struct CapturePipelineDesc {
  const std::vector<uint32_t>* spirv = nullptr;
  std::string entry;  // the module's vertex entry point
  std::vector<VertexAttribute> attributes;
  bool hasUniforms = false;
  uint32_t uniformSet = 0;
  uint32_t uniformBinding = 0;
};

// Vertices a run of `vertexCount` draws: transform feedback keeps only
// whole primitives, so an odd count gets one extra vertex whose record is
// ignored. Vertex and capture buffers are sized for this count.
inline uint32_t captureVertexCount(uint32_t vertexCount) { return vertexCount + (vertexCount & 1u); }

// The rasterization state of a pipeline that only captures: discarded, so
// that viewport, multisample, depth and blend state may be left out (Vulkan
// 1.3, 10.2).
VkPipelineRasterizationStateCreateInfo discardedRasterization();

class CapturePipeline {
 public:
  CapturePipeline(VulkanDevice& device, const CapturePipelineDesc& desc);
  ~CapturePipeline() { destroy(); }
  CapturePipeline(const CapturePipeline&) = delete;
  CapturePipeline& operator=(const CapturePipeline&) = delete;

  // Points the uniform descriptor at `buffer`; done once, since the buffer
  // keeps its identity and only its contents change between runs.
  void bindUniformBuffer(VkBuffer buffer, VkDeviceSize size);

  // Records one run: `vertexBuffers[i]` feeds attribute i; outputs of
  // `vertexCount` vertices (a captureVertexCount) land in `capture` and are
  // visible to the host once the commands complete.
  void record(VkCommandBuffer cmd, const std::vector<VkBuffer>& vertexBuffers, VkBuffer capture,
              VkDeviceSize captureSize, uint32_t vertexCount) const;

 private:
  void destroy() noexcept;

  VulkanDevice& device_;
  CapturePipelineDesc desc_;
  std::vector<VkDescriptorSetLayout> setLayouts_;  // sets 0..uniformSet; lower ones empty
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace cgvk::vk
