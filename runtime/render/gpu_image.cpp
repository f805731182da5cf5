// Device images; see gpu_image.h.
#include "render/gpu_image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace cgvk::render {

ImageShape samplerShape(SamplerDim dim, size_t images, uint32_t width, uint32_t height) {
  ImageShape s;
  auto count = [&](const char* what) {
    return std::string(what) + " takes " + (dim == SamplerDim::Cube ? "six pictures" : "one picture") + "; " +
           std::to_string(images) + " given";
  };
  switch (dim) {
    case SamplerDim::Dim1D:
    case SamplerDim::Array1D:
      if (height != 1)
        throw Error(std::string(dim == SamplerDim::Dim1D ? "a sampler1D" : "a sampler1DARRAY layer") +
                    " texture is one row; the picture has " + std::to_string(height));
      s.type = VK_IMAGE_TYPE_1D;
      s.view = dim == SamplerDim::Dim1D ? VK_IMAGE_VIEW_TYPE_1D : VK_IMAGE_VIEW_TYPE_1D_ARRAY;
      if (dim == SamplerDim::Dim1D && images != 1) throw Error(count("a sampler1D"));
      s.layers = uint32_t(images);
      break;
    case SamplerDim::Dim2D:
    case SamplerDim::Rect:
      if (images != 1) throw Error(count(dim == SamplerDim::Rect ? "a samplerRECT" : "a sampler2D"));
      break;
    case SamplerDim::Dim3D:
      s.type = VK_IMAGE_TYPE_3D;
      s.view = VK_IMAGE_VIEW_TYPE_3D;
      s.depth = uint32_t(images);
      break;
    case SamplerDim::Cube:
      if (images != 6) throw Error(count("a samplerCUBE"));
      if (width != height)
        throw Error("a samplerCUBE's faces are square; they are " + std::to_string(width) + "x" + std::to_string(height));
      s.view = VK_IMAGE_VIEW_TYPE_CUBE;
      s.layers = 6;
      s.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
      break;
    case SamplerDim::Array2D:
      s.view = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
      s.layers = uint32_t(images);
      break;
  }
  if (images == 0) throw Error("a texture needs at least one picture");
  return s;
}

GpuImage::GpuImage(vk::VulkanDevice& device, const RenderApi& api, VkFormat format, uint32_t width, uint32_t height,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect, uint32_t mipLevels, const ImageShape& shape)
    : device_(&device), api_(&api), levels_(mipLevels), format_(format), aspect_(aspect), width_(width),
      height_(height), shape_(shape) {
  const VkPhysicalDeviceLimits& limits = device.limits();
  const uint32_t most = shape.type == VK_IMAGE_TYPE_1D   ? limits.maxImageDimension1D
                        : shape.type == VK_IMAGE_TYPE_3D ? limits.maxImageDimension3D
                        : shape.flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT ? limits.maxImageDimensionCube
                                                                            : limits.maxImageDimension2D;
  if (width == 0 || height == 0 || width > most || height > most || shape.depth > most)
    throw Error("an image of " + std::to_string(width) + "x" + std::to_string(height) +
                (shape.depth > 1 ? "x" + std::to_string(shape.depth) : std::string()) +
                " pixels is outside the device's 1.." + std::to_string(most));
  if (shape.layers > limits.maxImageArrayLayers)
    throw Error("an image of " + std::to_string(shape.layers) + " layers is more than the device's " +
                std::to_string(limits.maxImageArrayLayers));
  try {
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.flags = shape.flags;
    info.imageType = shape.type;
    info.format = format;
    info.extent = {width, height, shape.depth};
    info.mipLevels = levels_;
    info.arrayLayers = shape.layers;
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
    view.viewType = shape.view;
    view.format = format;
    view.subresourceRange = {aspect, 0, levels_, 0, shape.layers};
    vk::check(api.vkCreateImageView(device.handle(), &view, nullptr, &view_), "vkCreateImageView");
    if (levels_ > 1) {  // an attachment view has one level (Vulkan 1.3, 8.1 VUID-VkFramebufferCreateInfo)
      view.subresourceRange.levelCount = 1;
      vk::check(api.vkCreateImageView(device.handle(), &view, nullptr, &levelView_), "vkCreateImageView");
    }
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
    levelView_ = std::exchange(other.levelView_, VK_NULL_HANDLE);
    levels_ = other.levels_;
    format_ = other.format_;
    aspect_ = other.aspect_;
    width_ = other.width_;
    height_ = other.height_;
    shape_ = other.shape_;
  }
  return *this;
}

void GpuImage::release() noexcept {
  if (!device_) return;
  VkDevice dev = device_->handle();
  if (levelView_) api_->vkDestroyImageView(dev, levelView_, nullptr);
  if (view_) api_->vkDestroyImageView(dev, view_, nullptr);
  if (image_) api_->vkDestroyImage(dev, image_, nullptr);
  if (memory_) device_->api().vkFreeMemory(dev, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  levelView_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

void GpuImage::transitionLevels(const vk::Api& vk, VkCommandBuffer cmd, uint32_t first, uint32_t count,
                                VkImageLayout from, VkImageLayout to, VkPipelineStageFlags srcStage,
                                VkAccessFlags srcAccess, VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) const {
  VkImageMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
  barrier.srcAccessMask = srcAccess;
  barrier.dstAccessMask = dstAccess;
  barrier.oldLayout = from;
  barrier.newLayout = to;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image_;
  barrier.subresourceRange = {aspect_, first, count, 0, shape_.layers};
  vk.vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}

VkFormat vulkanFormat(ColorFormat format) {
  switch (format) {
    case ColorFormat::RGBA32F: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case ColorFormat::SRGBA8: return VK_FORMAT_R8G8B8A8_SRGB;
    default: return VK_FORMAT_R8G8B8A8_UNORM;
  }
}

uint32_t mipLevelsFor(uint32_t width, uint32_t height) {
  uint32_t levels = 1;
  for (uint32_t side = std::max(width, height); side > 1; side /= 2) ++levels;
  return levels;
}

namespace {

// `source`'s texels as RGBA8 bytes at `out`, rows in file order; the end.
uint8_t* packRgba8(const Image& source, uint8_t* out) {
  for (uint32_t y = 0; y < source.height(); ++y)
    for (uint32_t x = 0; x < source.width(); ++x) {
      auto p = source.pixel8(x, y);
      for (int c = 0; c < 4; ++c) *out++ = p[c];
    }
  return out;
}

// A copy of a width x height x depth block of `aspect` into level 0 of
// array layer `layer`, from `offset` bytes into the staging buffer.
VkBufferImageCopy levelZero(VkImageAspectFlags aspect, uint32_t width, uint32_t height, uint32_t depth,
                            uint32_t layer = 0, VkDeviceSize offset = 0) {
  VkBufferImageCopy region{};
  region.bufferOffset = offset;
  region.imageSubresource = {aspect, 0, layer, 1};
  region.imageExtent = {width, height, depth};
  return region;
}

// Copies `staging` into `image` by `regions`, fills the levels below the
// first (generateMipmaps) unless the regions gave them, and waits: the image
// ends in SHADER_READ_ONLY_OPTIMAL.
void copyStaged(vk::VulkanDevice& device, const RenderApi& api, const GpuImage& image, const vk::Buffer& staging,
                const std::vector<VkBufferImageCopy>& regions, bool levelsGiven = false) {
  const vk::Api& vk = device.api();
  device.submitAndWait([&](VkCommandBuffer cmd) {
    image.transition(vk, cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    api.vkCmdCopyBufferToImage(cmd, staging.handle(), image.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               uint32_t(regions.size()), regions.data());
    if (levelsGiven) {
      image.transition(vk, cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                       VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                       VK_ACCESS_SHADER_READ_BIT);
      return;
    }
    generateMipmaps(vk, api, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                    VK_ACCESS_TRANSFER_WRITE_BIT);
  });
}

}  // namespace

void uploadImage(vk::VulkanDevice& device, const RenderApi& api, const GpuImage& image, const Image& source) {
  const bool floats = image.format() == VK_FORMAT_R32G32B32A32_SFLOAT;
  VkDeviceSize bytes = VkDeviceSize(source.width()) * source.height() * (floats ? 16 : 4);
  vk::Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::Buffer::Access::Upload);
  if (floats) std::memcpy(staging.data(), source.data().data(), bytes);
  else packRgba8(source, reinterpret_cast<uint8_t*>(staging.data()));
  copyStaged(device, api, image, staging, {levelZero(VK_IMAGE_ASPECT_COLOR_BIT, source.width(), source.height(), 1)});
}

void uploadLayers(vk::VulkanDevice& device, const RenderApi& api, const GpuImage& image,
                  const std::vector<Image>& sources) {
  const uint32_t w = image.width(), h = image.height();
  const VkDeviceSize layerBytes = VkDeviceSize(w) * h * 4;
  vk::Buffer staging(device, layerBytes * sources.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::Buffer::Access::Upload);
  auto* out = reinterpret_cast<uint8_t*>(staging.data());
  for (const Image& source : sources) {
    if (source.width() != w || source.height() != h)
      throw Error("a texture's pictures have one size: " + std::to_string(source.width()) + "x" +
                  std::to_string(source.height()) + " after " + std::to_string(w) + "x" + std::to_string(h));
    out = packRgba8(source, out);
  }
  // A 3D image's slices are one region of its depth; layers one region each.
  std::vector<VkBufferImageCopy> regions;
  if (image.shape().type == VK_IMAGE_TYPE_3D)
    regions.push_back(levelZero(VK_IMAGE_ASPECT_COLOR_BIT, w, h, uint32_t(sources.size())));
  else
    for (uint32_t layer = 0; layer < sources.size(); ++layer)
      regions.push_back(levelZero(VK_IMAGE_ASPECT_COLOR_BIT, w, h, 1, layer, layerBytes * layer));
  copyStaged(device, api, image, staging, regions);
}

void generateMipmaps(const vk::Api& vk, const RenderApi& api, VkCommandBuffer cmd, const GpuImage& image,
                     VkImageLayout from, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess) {
  constexpr VkPipelineStageFlags kShaders = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
  const uint32_t levels = image.levels();
  if (levels == 1) {
    image.transition(vk, cmd, from, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, srcStage, srcAccess, kShaders,
                     VK_ACCESS_SHADER_READ_BIT);
    return;
  }
  // Level i - 1 becomes a blit source once written; level i a destination.
  image.transitionLevels(vk, cmd, 0, 1, from, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, srcStage, srcAccess,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  image.transitionLevels(vk, cmd, 1, levels - 1, from, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, srcStage, srcAccess,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  int32_t w = int32_t(image.width()), h = int32_t(image.height());
  for (uint32_t level = 1; level < levels; ++level) {
    const int32_t nw = std::max(w / 2, 1), nh = std::max(h / 2, 1);
    VkImageBlit blit{};
    blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
    blit.srcOffsets[1] = {w, h, 1};
    blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    blit.dstOffsets[1] = {nw, nh, 1};
    api.vkCmdBlitImage(cmd, image.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.image(),
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
    image.transitionLevels(vk, cmd, level, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_ACCESS_TRANSFER_READ_BIT);
    w = nw;
    h = nh;
  }
  image.transition(vk, cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                   VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT, kShaders,
                   VK_ACCESS_SHADER_READ_BIT);
}

SamplerCache::~SamplerCache() {
  for (auto& [key, sampler] : samplers_) api_.vkDestroySampler(device_.handle(), sampler, nullptr);
}

VkSampler SamplerCache::get(const Sampling& s, bool compare) {
  const Filter magnify = s.magnify.value_or(s.filter);
  const Wrap wrapV = s.wrapV.value_or(s.wrap), wrapW = s.wrapW.value_or(s.wrap);
  const uint32_t key = uint32_t(s.filter) | uint32_t(s.wrap) << 4 | uint32_t(s.mipmaps) << 8 | uint32_t(compare) << 9 |
                       uint32_t(s.border) << 10 | uint32_t(magnify) << 12 | uint32_t(wrapV) << 14 |
                       uint32_t(wrapW) << 16;
  for (auto& [k, sampler] : samplers_)
    if (k == key) return sampler;
  static const VkSamplerAddressMode kModes[] = {VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER,
                                                VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT};  // by Wrap
  const VkFilter filter = s.filter == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  info.magFilter = magnify == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  info.minFilter = filter;
  info.mipmapMode = s.filter == Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
  info.addressModeU = kModes[size_t(s.wrap)];
  info.addressModeV = kModes[size_t(wrapV)];
  info.addressModeW = kModes[size_t(wrapW)];
  static const VkBorderColor kBorders[] = {VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK, VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK,
                                           VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE};  // by Border
  info.borderColor = kBorders[size_t(s.border)];
  info.maxLod = s.mipmaps ? VK_LOD_CLAMP_NONE : 0.0f;
  info.compareEnable = compare ? VK_TRUE : VK_FALSE;
  info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  VkSampler sampler = VK_NULL_HANDLE;
  vk::check(api_.vkCreateSampler(device_.handle(), &info, nullptr, &sampler), "vkCreateSampler");
  samplers_.emplace_back(key, sampler);
  return sampler;
}

Texture::Texture(vk::VulkanDevice& device, const RenderApi& api, const Image& source, Sampling sampling)
    : samplers_(device, api) {
  // With mipmaps, the levels below the first are generated from it
  // (uploadImage: successive linear halvings).
  const uint32_t levels = sampling.mipmaps ? mipLevelsFor(source.width(), source.height()) : 1;
  image_ = GpuImage(device, api, VK_FORMAT_R8G8B8A8_UNORM, source.width(), source.height(),
                    VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                        (levels > 1 ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0),
                    VK_IMAGE_ASPECT_COLOR_BIT, levels);
  uploadImage(device, api, image_, source);
  sampler_ = samplers_.get(sampling);
}

std::shared_ptr<Texture> Texture::withLevels(vk::VulkanDevice& device, const RenderApi& api,
                                             const std::vector<Image>& levels, Sampling sampling) {
  if (levels.empty()) throw Error("a texture needs at least one picture");
  const uint32_t w = levels[0].width(), h = levels[0].height();
  if (levels.size() > mipLevelsFor(w, h))
    throw Error("a " + std::to_string(w) + "x" + std::to_string(h) + " sampler2D has " +
                std::to_string(mipLevelsFor(w, h)) + " mipmap levels; " + std::to_string(levels.size()) + " given");
  auto t = std::shared_ptr<Texture>(new Texture(device, api));
  t->image_ = GpuImage(device, api, VK_FORMAT_R8G8B8A8_UNORM, w, h,
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                       uint32_t(levels.size()));
  VkDeviceSize bytes = 0;
  for (const Image& l : levels) bytes += VkDeviceSize(l.width()) * l.height() * 4;
  vk::Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::Buffer::Access::Upload);
  auto* out = reinterpret_cast<uint8_t*>(staging.data());
  std::vector<VkBufferImageCopy> regions;
  for (uint32_t i = 0; i < levels.size(); ++i) {
    // Level i of a w x h image is max(1, w >> i) x max(1, h >> i).
    const uint32_t lw = std::max(1u, w >> i), lh = std::max(1u, h >> i);
    if (levels[i].width() != lw || levels[i].height() != lh)
      throw Error("mipmap level " + std::to_string(i) + " of a " + std::to_string(w) + "x" + std::to_string(h) +
                  " sampler2D is " + std::to_string(lw) + "x" + std::to_string(lh) + "; the picture is " +
                  std::to_string(levels[i].width()) + "x" + std::to_string(levels[i].height()));
    VkBufferImageCopy region = levelZero(VK_IMAGE_ASPECT_COLOR_BIT, lw, lh, 1, 0,
                                         VkDeviceSize(out - reinterpret_cast<uint8_t*>(staging.data())));
    region.imageSubresource.mipLevel = i;
    regions.push_back(region);
    out = packRgba8(levels[i], out);
  }
  copyStaged(device, api, t->image_, staging, regions, true);
  sampling.mipmaps = true;  // the sampler reads every level given
  t->sampler_ = t->samplers_.get(sampling);
  return t;
}

std::shared_ptr<Texture> Texture::shadowMap(vk::VulkanDevice& device, const RenderApi& api, const Image& depths,
                                            Sampling sampling) {
  auto t = std::shared_ptr<Texture>(new Texture(device, api));
  t->image_ = GpuImage(device, api, VK_FORMAT_D32_SFLOAT, depths.width(), depths.height(),
                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  vk::Buffer staging(device, VkDeviceSize(depths.width()) * depths.height() * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     vk::Buffer::Access::Upload);
  auto* out = reinterpret_cast<float*>(staging.data());
  for (uint32_t y = 0; y < depths.height(); ++y)
    for (uint32_t x = 0; x < depths.width(); ++x) *out++ = std::clamp(depths.pixel(x, y)[0], 0.0f, 1.0f);
  copyStaged(device, api, t->image_, staging, {levelZero(VK_IMAGE_ASPECT_DEPTH_BIT, depths.width(), depths.height(), 1)});
  sampling.mipmaps = false;
  t->sampler_ = t->samplers_.get(sampling, true);
  return t;
}

Texture::Texture(vk::VulkanDevice& device, const RenderApi& api, SamplerDim dim, const std::vector<Image>& sources,
                 Sampling sampling)
    : samplers_(device, api) {
  if (sources.empty()) throw Error("a texture needs at least one picture");
  const uint32_t w = sources[0].width(), h = sources[0].height();
  image_ = GpuImage(device, api, VK_FORMAT_R8G8B8A8_UNORM, w, h, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT, 1, samplerShape(dim, sources.size(), w, h));
  uploadLayers(device, api, image_, sources);
  sampling.mipmaps = false;  // one level
  sampler_ = samplers_.get(sampling);
}

}  // namespace cgvk::render
