// Device images for rendering: sampled textures and the offscreen colour
// and depth targets, with the layout transitions each use needs.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "cgvk/render.h"
#include "render/render_api.h"
#include "vulkan/buffer.h"

namespace cgvk::render {

// An image's dimension beyond a plain 2D one: 1D and 3D images, cube
// faces and array layers (samplerShape gives a sampler's).
struct ImageShape {
  VkImageType type = VK_IMAGE_TYPE_2D;
  VkImageViewType view = VK_IMAGE_VIEW_TYPE_2D;
  uint32_t depth = 1;   // 3D: slices
  uint32_t layers = 1;  // cube faces, array layers
  VkImageCreateFlags flags = 0;
};

// The image a sampler of `dim` samples, made of `images` pictures of one
// size (width x height): one for 1D (one row), 2D and RECT; the slices of a
// 3D texture, nearest (r = 0) first; a cube's six faces in OpenGL's order
// (+X, -X, +Y, -Y, +Z, -Z), square; an array's layers. Throws Error for a
// count or size that does not fit.
ImageShape samplerShape(SamplerDim dim, size_t images, uint32_t width, uint32_t height);

// An image in device memory with one view.
class GpuImage {
 public:
  GpuImage() = default;
  GpuImage(vk::VulkanDevice& device, const RenderApi& api, VkFormat format, uint32_t width, uint32_t height,
           VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t mipLevels = 1,
           const ImageShape& shape = {});
  ~GpuImage() { release(); }
  GpuImage(GpuImage&& other) noexcept { *this = std::move(other); }
  GpuImage& operator=(GpuImage&& other) noexcept;
  GpuImage(const GpuImage&) = delete;
  GpuImage& operator=(const GpuImage&) = delete;

  VkImage image() const { return image_; }
  VkImageView view() const { return view_; }  // every level
  VkImageView attachmentView() const { return levelView_ ? levelView_ : view_; }  // the first level
  uint32_t levels() const { return levels_; }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  const ImageShape& shape() const { return shape_; }
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

  // Records a layout change; `src`/`dst` are the stages and accesses
  // that must finish before it and wait for it.
  void transition(const vk::Api& vk, VkCommandBuffer cmd, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags srcStage, VkAccessFlags srcAccess, VkPipelineStageFlags dstStage,
                  VkAccessFlags dstAccess) const {
    transitionLevels(vk, cmd, 0, levels_, from, to, srcStage, srcAccess, dstStage, dstAccess);
  }
  // The same for `count` levels from `first`.
  void transitionLevels(const vk::Api& vk, VkCommandBuffer cmd, uint32_t first, uint32_t count, VkImageLayout from,
                        VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                        VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) const;

 private:
  void release() noexcept;

  vk::VulkanDevice* device_ = nullptr;
  const RenderApi* api_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkImageView levelView_ = VK_NULL_HANDLE;  // only with more than one level
  uint32_t levels_ = 1;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkImageAspectFlags aspect_ = 0;
  uint32_t width_ = 0, height_ = 0;
  ImageShape shape_;
};

VkFormat vulkanFormat(ColorFormat format);
// How many levels a full mipmap chain of a width x height image has.
uint32_t mipLevelsFor(uint32_t width, uint32_t height);

// Copies `source` into every texel of `image`'s first level (rows in file
// order: texture coordinate v = 0 is the file's top row, as when a Cg/OpenGL
// program uploads an image without flipping it), fills the other levels
// (generateMipmaps) and leaves the image in SHADER_READ_ONLY_OPTIMAL.
void uploadImage(vk::VulkanDevice& device, const RenderApi& api, const GpuImage& image, const Image& source);
// The same for every layer or slice of an image of one level, each from its
// picture (samplerShape's order).
void uploadLayers(vk::VulkanDevice& device, const RenderApi& api, const GpuImage& image,
                  const std::vector<Image>& sources);

// Records the levels below the first as successive linear halvings of it
// (vkCmdBlitImage). Expects every level in `from`; leaves them all in
// SHADER_READ_ONLY_OPTIMAL.
void generateMipmaps(const vk::Api& vk, const RenderApi& api, VkCommandBuffer cmd, const GpuImage& image,
                     VkImageLayout from, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess);

// Samplers by Sampling, made when first asked for and destroyed with the cache.
class SamplerCache {
 public:
  SamplerCache(vk::VulkanDevice& device, const RenderApi& api) : device_(device), api_(api) {}
  ~SamplerCache();
  SamplerCache(const SamplerCache&) = delete;
  SamplerCache& operator=(const SamplerCache&) = delete;
  // With `compare`, a depth-compare sampler: a lookup gives 1 where its
  // reference is at most the texel's depth (OpenGL's GL_LEQUAL), else 0.
  VkSampler get(const Sampling& sampling, bool compare = false);

 private:
  vk::VulkanDevice& device_;
  const RenderApi& api_;
  std::vector<std::pair<uint32_t, VkSampler>> samplers_;  // by packed Sampling
};

// A texture: an RGBA8 image filled from an Image, and its sampler (linear
// filtering and repeat wrapping unless `sampling` says otherwise; with
// Sampling::mipmaps its levels are generated from the picture).
// With a dimension: the image a sampler of it samples, from its pictures
// (samplerShape).
class Texture {
 public:
  Texture(vk::VulkanDevice& device, const RenderApi& api, const Image& source, Sampling sampling = {});
  Texture(vk::VulkanDevice& device, const RenderApi& api, SamplerDim dim, const std::vector<Image>& sources,
          Sampling sampling = {});
  // A sampler2D whose mipmap levels are given, level 0 first, each half the
  // one before (rounded down, at least 1): sampled with mipmaps whatever
  // `sampling` says.
  static std::shared_ptr<Texture> withLevels(vk::VulkanDevice& device, const RenderApi& api,
                                             const std::vector<Image>& levels, Sampling sampling = {});
  // A shadow map for a depth-compare sampler: a 32-bit depth image holding
  // each pixel's red value, sampled with comparison (SamplerCache::get).
  static std::shared_ptr<Texture> shadowMap(vk::VulkanDevice& device, const RenderApi& api, const Image& depths,
                                            Sampling sampling = {});
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  VkImageView view() const { return image_.view(); }
  VkSampler sampler() const { return sampler_; }

 private:
  Texture(vk::VulkanDevice& device, const RenderApi& api) : samplers_(device, api) {}  // the factories fill it
  GpuImage image_;
  SamplerCache samplers_;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

}  // namespace cgvk::render
