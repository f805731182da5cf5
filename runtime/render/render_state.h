// RenderState (cgvk/render.h) as the Vulkan pipeline's fixed-function
// state: depth/stencil, rasterization and colour blending.
#pragma once

#include "cgvk/render.h"
#include "render/render_api.h"

namespace cgvk::render {

struct PipelineState {
  VkPipelineDepthStencilStateCreateInfo depth{};
  VkPipelineRasterizationStateCreateInfo raster{};
  VkPipelineColorBlendAttachmentState attachment{};
  VkPipelineColorBlendStateCreateInfo blend{};  // points at `attachment`: do not copy
};

// Fills `out` from `state`; `depthTarget` false leaves depth and stencil off.
// Throws Error for a polygon mode or line width the device lacks the
// feature for.
void pipelineState(const RenderState& state, bool depthTarget, const vk::VulkanDevice& device, PipelineState* out);

}  // namespace cgvk::render
