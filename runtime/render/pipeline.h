// The graphics pipelines of a render pair (one per primitive topology and
// render state, made when first drawn), their layout and descriptor sets,
// and the commands of one draw into offscreen targets.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cgvk/render.h"
#include "render/gpu_image.h"
#include "render/render_api.h"

namespace cgvk::render {

struct SetDesc {
  VkShaderStageFlags stage = 0;
  int32_t uniformBinding = -1;  // -1: no uniform block
  std::vector<uint32_t> samplerBindings;
  std::vector<uint32_t> bufferBindings;  // Cg buffers: uniform blocks of their own
};

struct AttributeDesc {
  uint32_t location = 0;
  uint32_t components = 0;  // 32-bit components per vertex, tightly packed
  ScalarKind scalar = ScalarKind::Float;  // Float, Int or UInt: the attribute's format
};

struct PipelineDesc {
  const std::vector<uint32_t>* vertexSpirv = nullptr;
  const std::vector<uint32_t>* fragmentSpirv = nullptr;
  const std::vector<uint32_t>* geometrySpirv = nullptr;  // null: no geometry stage
  // Null: no tessellation stages; both or neither.
  const std::vector<uint32_t>* tessControlSpirv = nullptr;
  const std::vector<uint32_t>* tessEvalSpirv = nullptr;
  std::string vertexEntry, fragmentEntry, geometryEntry, tessControlEntry, tessEvalEntry;
  uint32_t patchControlPoints = 0;  // Primitive::Patches: the control points of each patch
  // Tessellation coordinates with OpenGL's origin (lower left), so that
  // ORDER_CW and ORDER_CCW wind as they do there.
  bool lowerLeftDomain = true;
  // Set 0: vertex, set 1: fragment, then geometry, tessellation control and
  // evaluation, those present, in that order.
  std::vector<SetDesc> sets;
  // Attribute i reads vertex buffer binding i; one at a location the vertex
  // module does not declare (the optimizer removed it) is left out.
  std::vector<AttributeDesc> attributes;
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  bool depthTest = true;  // a depth/stencil attachment (kDepthStencilFormat)
  bool flipY = true;  // negative-height viewport: clip y = +1 at the top row
  // The fragment module reads the target's height from a 4-byte push
  // constant (openGLWindowY): the layout has the range, each draw pushes it.
  bool fragmentPushesHeight = false;
};

// The depth/stencil attachment's format: 32-bit float depth as before
// stencil came, and 8 stencil bits.
constexpr VkFormat kDepthStencilFormat = VK_FORMAT_D32_SFLOAT_S8_UINT;

struct DrawTargets {
  const GpuImage* color = nullptr;
  const GpuImage* depth = nullptr;  // null without a depth test; kDepthStencilFormat
  VkBuffer readback = VK_NULL_HANDLE;
  std::array<float, 4> clear{};
  // Keep what the targets hold (colour in COLOR_ATTACHMENT_OPTIMAL, depth in
  // DEPTH_STENCIL_ATTACHMENT_OPTIMAL from an earlier draw) instead of
  // clearing them to `clear`, depth 1 and stencil 0.
  bool load = false;
};

// The state as drawn: `state` with RenderOptions::blend's preset over its
// blending where that is not None.
RenderState drawnState(const RenderState& state, Blend blend);

class RenderPipelines {
 public:
  RenderPipelines(vk::VulkanDevice& device, const RenderApi& api, PipelineDesc desc);
  ~RenderPipelines() { destroy(); }
  RenderPipelines(const RenderPipelines&) = delete;
  RenderPipelines& operator=(const RenderPipelines&) = delete;

  void bindUniformBuffer(uint32_t set, uint32_t binding, VkBuffer buffer, VkDeviceSize size);
  void bindTexture(uint32_t set, uint32_t binding, VkImageView view, VkSampler sampler);

  // Records: targets to attachment layouts, clear, draw (indexed when
  // `indices` is set), colour to the readback buffer, visible to the host.
  void record(VkCommandBuffer cmd, Primitive primitive, const RenderState& state, const DrawTargets& targets,
              const std::vector<VkBuffer>& vertexBuffers, VkBuffer indices, uint32_t count);
  // Records only the rendering: the colour target's first level must be in
  // COLOR_ATTACHMENT_OPTIMAL and stays there; `targets.readback` is unused.
  void recordRendering(VkCommandBuffer cmd, Primitive primitive, const RenderState& state, const DrawTargets& targets,
                       const std::vector<VkBuffer>& vertexBuffers, VkBuffer indices, uint32_t count);

 private:
  VkPipeline pipeline(Primitive primitive, const RenderState& state);
  void destroy() noexcept;

  vk::VulkanDevice& device_;
  const RenderApi& api_;
  PipelineDesc desc_;
  std::vector<VkDescriptorSetLayout> setLayouts_;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
  VkShaderModule vertexModule_ = VK_NULL_HANDLE, fragmentModule_ = VK_NULL_HANDLE, geometryModule_ = VK_NULL_HANDLE;
  VkShaderModule tessControlModule_ = VK_NULL_HANDLE, tessEvalModule_ = VK_NULL_HANDLE;
  std::map<std::pair<Primitive, RenderState>, VkPipeline> pipelines_;
  std::set<uint32_t> vertexInputs_;  // locations the vertex module declares as inputs
};

}  // namespace cgvk::render
