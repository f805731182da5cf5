// RenderTarget over Vulkan: a colour image that is drawn into and sampled.
// Between submissions it is always in SHADER_READ_ONLY_OPTIMAL, so any
// program may sample it and a draw knows the layout it starts from.
#pragma once

#include <memory>

#include "cgvk/render.h"
#include "render/gpu_image.h"
#include "render/render_api.h"

namespace cgvk::render {

class VulkanRenderTarget final : public RenderTarget {
 public:
  VulkanRenderTarget(std::shared_ptr<vk::VulkanDevice> device, uint32_t width, uint32_t height, ColorFormat format,
                     bool mipmaps);

  uint32_t width() const override { return image_.width(); }
  uint32_t height() const override { return image_.height(); }
  ColorFormat format() const override { return format_; }
  bool mipmapped() const override { return image_.levels() > 1; }
  Image read() const override;

  const GpuImage& image() const { return image_; }
  vk::VulkanDevice& device() const { return *device_; }
  // Fills the first level with `image` (the levels below regenerated).
  void upload(const Image& image) const;
  // Around a draw: the first level from sampled to attachment (its texels
  // kept where `keep`), and back to sampled with the other levels
  // regenerated.
  void beginDraw(VkCommandBuffer cmd, bool keep = false) const;
  void endDraw(VkCommandBuffer cmd) const;
  // The depth/stencil image of the draws on this target
  // (kDepthStencilFormat), made at the first draw that asks, cleared to
  // depth 1 and stencil 0, and left in DEPTH_STENCIL_ATTACHMENT_OPTIMAL
  // between draws.
  const GpuImage& depthStencil() const;

 private:
  std::shared_ptr<vk::VulkanDevice> device_;
  RenderApi api_;
  ColorFormat format_;
  GpuImage image_;
  mutable GpuImage depth_;
};

}  // namespace cgvk::render
