// Render state onto the pipeline; see render_state.h. The public enums
// follow Vulkan's orders, so most fields convert by value.
#include "render/render_state.h"

#include <string>

namespace cgvk::render {
namespace {

VkStencilOpState stencilFace(const StencilFace& f) {
  VkStencilOpState s{};
  s.failOp = VkStencilOp(f.fail);
  s.passOp = VkStencilOp(f.pass);
  s.depthFailOp = VkStencilOp(f.depthFail);
  s.compareOp = VkCompareOp(f.compare);
  s.compareMask = f.compareMask & 0xFF;
  s.writeMask = f.writeMask & 0xFF;
  s.reference = f.reference & 0xFF;
  return s;
}

constexpr VkCullModeFlags kCull[] = {VK_CULL_MODE_NONE, VK_CULL_MODE_FRONT_BIT, VK_CULL_MODE_BACK_BIT,
                                     VK_CULL_MODE_FRONT_AND_BACK};
constexpr VkPolygonMode kPolygon[] = {VK_POLYGON_MODE_FILL, VK_POLYGON_MODE_LINE, VK_POLYGON_MODE_POINT};
constexpr VkColorComponentFlagBits kChannels[] = {VK_COLOR_COMPONENT_R_BIT, VK_COLOR_COMPONENT_G_BIT,
                                                  VK_COLOR_COMPONENT_B_BIT, VK_COLOR_COMPONENT_A_BIT};

}  // namespace

void pipelineState(const RenderState& state, bool depthTarget, const vk::VulkanDevice& device, PipelineState* out) {
  if (state.polygon != PolygonMode::Fill && !device.fillModeNonSolid())
    throw Error("the device lacks the fillModeNonSolid feature, which line and point polygon modes need");
  if (state.lineWidth != 1.0f && !device.wideLines())
    throw Error("the device lacks the wideLines feature, which a line width of " + std::to_string(state.lineWidth) +
                " needs");

  VkPipelineDepthStencilStateCreateInfo& d = out->depth;
  d = {};
  d.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
  d.depthTestEnable = depthTarget && state.depthTest;
  // OpenGL writes depth only where the depth test is enabled.
  d.depthWriteEnable = depthTarget && state.depthTest && state.depthWrite;
  d.depthCompareOp = VkCompareOp(state.depthCompare);
  d.stencilTestEnable = depthTarget && state.stencilTest;
  d.front = stencilFace(state.front);
  d.back = stencilFace(state.back);
  d.maxDepthBounds = 1.0f;

  VkPipelineRasterizationStateCreateInfo& r = out->raster;
  r = {};
  r.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  r.polygonMode = kPolygon[size_t(state.polygon)];
  r.cullMode = kCull[size_t(state.cull)];
  // With the y flip of ClipConvention::OpenGL the winding seen on screen is
  // OpenGL's, so its counter-clockwise front faces are Vulkan's too (and
  // FACE has OpenGL's sign).
  r.frontFace = state.frontFace == FrontFace::Clockwise ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
  r.lineWidth = state.lineWidth;
  r.depthBiasEnable = state.depthBias;
  r.depthBiasConstantFactor = state.depthBiasConstant;
  r.depthBiasSlopeFactor = state.depthBiasSlope;

  VkPipelineColorBlendAttachmentState& a = out->attachment;
  a = {};
  for (size_t i = 0; i < 4; ++i)
    if (state.colorWrite[i]) a.colorWriteMask |= kChannels[i];
  a.blendEnable = state.blend;
  a.srcColorBlendFactor = VkBlendFactor(state.srcColor);
  a.dstColorBlendFactor = VkBlendFactor(state.dstColor);
  a.srcAlphaBlendFactor = VkBlendFactor(state.srcAlpha);
  a.dstAlphaBlendFactor = VkBlendFactor(state.dstAlpha);
  a.colorBlendOp = VkBlendOp(state.colorOp);
  a.alphaBlendOp = VkBlendOp(state.alphaOp);

  VkPipelineColorBlendStateCreateInfo& b = out->blend;
  b = {};
  b.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
  b.attachmentCount = 1;
  b.pAttachments = &out->attachment;
  for (size_t i = 0; i < 4; ++i) b.blendConstants[i] = state.blendConstant[i];
}

}  // namespace cgvk::render
