// Device images; see gpu_image.h.
#include "render/gpu_image.h"

#include <cmath>
#include <utility>

namespace cgvk::render {

GpuImage::GpuImage(vk::VulkanDevice& device, const RenderApi& api, VkFormat format, uint32_t width, uint32_t height,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect)
    : device_(&device), api_(&api), format_(format), aspect_(aspect), width_(width), height_(height) {
  const VkPhysicalDeviceLimits& limits = device.limits();
  if (width == 0 || height == 0 || width > limits.maxImageDimension2D || height > limits.maxImageDimension2D)
    throw Error("an image of " + std::to_string(width) + "x" + std::to_string(height) +
                " pixels is outside the device's 1.." + std::to_string(limits.maxImageDimension2D));
  try {
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    vk::check(api.vkCreateImage(device.handle(), &info, nullptr, &image_), "vkCreateImage");
    VkMemoryRequirements req;
    api.vkGetImageMemoryRequirements(device.handle(), image_, &req);
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = device.memoryType(req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    vk::check(device.api().vkAllocateMemory(device.handle(), &alloc, nullptr, &memory_), "vkAllocateMemory");
    vk::check(api.vkBindImageMemory(device.handle(), image_, memory_, 0), "vkBindImageMemory");
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = image_;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    vk::check(api.vkCreateImageView(device.handle(), &view, nullptr, &view_), "vkCreateImageView");
  } catch (...) {
    release();
    throw;
  }
}

GpuImage& GpuImage::operator=(GpuImage&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, nullptr);
    api_ = std::exchange(other.api_, nullptr);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    format_ = other.format_;
    aspect_ = other.aspect_;
    width_ = other.width_;
    height_ = other.height_;
  }
  return *this;
}

void GpuImage::release() noexcept {
  if (!device_) return;
  VkDevice dev = device_->handle();
  if (view_) api_->vkDestroyImageView(dev, view_, nullptr);
  if (image_) api_->vkDestroyImage(dev, image_, nullptr);
  if (memory_) device_->api().vkFreeMemory(dev, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

void GpuImage::transition(const vk::Api& vk, VkCommandBuffer cmd, VkImageLayout from, VkImageLayout to,
                          VkPipelineStageFlags srcStage, VkAccessFlags srcAccess, VkPipelineStageFlags dstStage,
                          VkAccessFlags dstAccess) const {
  VkImageMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  barrier.srcAccessMask = srcAccess;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image_;
  barrier.subresourceRange = {aspect_, 0, 1, 0, 1};
  vk.vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

Texture::Texture(vk::VulkanDevice& device, const RenderApi& api, const Image& source) : device_(device) {
  image_ = GpuImage(device, api, VK_FORMAT_R8G8B8A8_UNORM, source.width(), source.height(),
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
  VkDeviceSize bytes = VkDeviceSize(source.width()) * source.height() * 4;
  vk::Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::Buffer::Access::Upload);
  auto* out = reinterpret_cast<uint8_t*>(staging.data());
  // Rows in file order: texture coordinate v = 0 is the file's top row, as
  // when a Cg/OpenGL program uploads an image without flipping it.
  for (uint32_t y = 0; y < source.height(); ++y)
    for (uint32_t x = 0; x < source.width(); ++x) {
      auto p = source.pixel8(x, y);
      for (int c = 0; c < 4; ++c) *out++ = p[c];
    }
  const vk::Api& vk = device.api();
  device.submitAndWait([&](VkCommandBuffer cmd) {
    image_.transition(vk, cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {source.width(), source.height(), 1};
    api.vkCmdCopyBufferToImage(cmd, staging.handle(), image_.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                               &region);
    image_.transition(vk, cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_SHADER_READ_BIT);
  });
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.maxLod = 0.0f;
  vk::check(api.vkCreateSampler(device.handle(), &info, nullptr, &sampler_), "vkCreateSampler");
  // The sampler is destroyed through the same table in ~Texture.
  destroySampler_ = api.vkDestroySampler;
}

Texture::~Texture() {
  if (sampler_) destroySampler_(device_.handle(), sampler_, nullptr);
}

}  // namespace cgvk::render
