// Device images for rendering: sampled textures and the offscreen colour
// and depth targets, with the layout transitions each use needs.
#pragma once

#include <cstdint>

#include "cgvk/render.h"
#include "render/render_api.h"
#include "vulkan/buffer.h"

namespace cgvk::render {

// A 2D image in device memory with one view.
class GpuImage {
 public:
  GpuImage() = default;
  GpuImage(vk::VulkanDevice& device, const RenderApi& api, VkFormat format, uint32_t width, uint32_t height,
           VkImageUsageFlags usage, VkImageAspectFlags aspect);
  ~GpuImage() { release(); }
  GpuImage(GpuImage&& other) noexcept { *this = std::move(other); }
  GpuImage& operator=(GpuImage&& other) noexcept;
  GpuImage(const GpuImage&) = delete;
  GpuImage& operator=(const GpuImage&) = delete;

  VkImage image() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

  // Records a layout change; `src`/`dst` are the stages and accesses
  // that must finish before it and wait for it.
  void transition(const vk::Api& vk, VkCommandBuffer cmd, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags srcStage, VkAccessFlags srcAccess, VkPipelineStageFlags dstStage,
                  VkAccessFlags dstAccess) const;

 private:
  void release() noexcept;

  vk::VulkanDevice* device_ = nullptr;
  const RenderApi* api_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkImageAspectFlags aspect_ = 0;
  uint32_t width_ = 0, height_ = 0;
};

// A texture: an RGBA8 image filled from an Image, and its sampler (linear
// filtering, repeat wrapping, no mipmaps).
class Texture {
 public:
  Texture(vk::VulkanDevice& device, const RenderApi& api, const Image& source);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  VkImageView view() const { return image_.view(); }
  VkSampler sampler() const { return sampler_; }

 private:
  vk::VulkanDevice& device_;
  GpuImage image_;
  VkSampler sampler_ = VK_NULL_HANDLE;
  PFN_vkDestroySampler destroySampler_ = nullptr;
};

}  // namespace cgvk::render
