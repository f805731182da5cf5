// Render targets; see render_target.h.
#include "render/render_target.h"

#include <cstring>

#include "program/compute_program.h"
#include "render/pipeline.h"

namespace cgvk::render {
namespace {

constexpr VkPipelineStageFlags kShaderStages = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;

}  // namespace

VulkanRenderTarget::VulkanRenderTarget(std::shared_ptr<vk::VulkanDevice> device, uint32_t width, uint32_t height,
                                       ColorFormat format, bool mipmaps)
    : device_(std::move(device)), api_(*device_), format_(format) {
  device_->checkValidation("a previous call");
  image_ = GpuImage(*device_, api_, vulkanFormat(format), width, height,
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                        VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT, mipmaps ? mipLevelsFor(width, height) : 1);
  const vk::Api& vk = device_->api();
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    image_.transition(vk, cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkClearColorValue black{};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, image_.levels(), 0, 1};
    api_.vkCmdClearColorImage(cmd, image_.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
    image_.transition(vk, cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, kShaderStages,
                      VK_ACCESS_SHADER_READ_BIT);
  });
  device_->checkValidation("creating a render target");
}

void VulkanRenderTarget::upload(const Image& image) const {
  if (image.width() != width() || image.height() != height())
    throw Error("an image of " + std::to_string(image.width()) + "x" + std::to_string(image.height()) +
                " pixels does not fit a target of " + std::to_string(width()) + "x" + std::to_string(height()));
  uploadImage(*device_, api_, image_, image);
  device_->checkValidation("uploading an image");
}

Image VulkanRenderTarget::read() const {
  device_->checkValidation("a previous call");
  const bool floats = format_ == ColorFormat::RGBA32F;
  const size_t n = size_t(width()) * height() * 4;
  vk::Buffer readback(*device_, n * (floats ? 4 : 1), VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::Buffer::Access::Readback);
  const vk::Api& vk = device_->api();
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    image_.transitionLevels(vk, cmd, 0, 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                            VK_ACCESS_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width(), height(), 1};
    api_.vkCmdCopyImageToBuffer(cmd, image_.image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.handle(), 1,
                                &region);
    image_.transitionLevels(vk, cmd, 0, 1, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                            kShaderStages, VK_ACCESS_SHADER_READ_BIT);
    VkBufferMemoryBarrier barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = readback.handle();
    barrier.size = VK_WHOLE_SIZE;
    vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1,
                            &barrier, 0, nullptr);
  });
  device_->checkValidation("reading a render target");
  Image out(width(), height());
  if (floats) {
    std::memcpy(out.data().data(), readback.data(), n * sizeof(float));
  } else {
    const auto* bytes = reinterpret_cast<const uint8_t*>(readback.data());
    for (size_t i = 0; i < n; ++i) out.data()[i] = bytes[i] / 255.0f;
  }
  return out;
}

void VulkanRenderTarget::beginDraw(VkCommandBuffer cmd, bool keep) const {
  // Contents that are cleared may start from any layout; earlier reads (any
  // stage) must finish first.
  image_.transitionLevels(device_->api(), cmd, 0, 1,
                          keep ? VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0,
                          VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  if (image_.levels() > 1)  // the mipmap blits expect every level in one layout
    image_.transitionLevels(device_->api(), cmd, 1, image_.levels() - 1, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0,
                            VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
}

const GpuImage& VulkanRenderTarget::depthStencil() const {
  if (depth_) return depth_;
  depth_ = GpuImage(*device_, api_, kDepthStencilFormat, width(), height(),
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                    VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
  const vk::Api& vk = device_->api();
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    depth_.transition(vk, cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                      VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkClearDepthStencilValue cleared{1.0f, 0};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, 0, 1, 0, 1};
    api_.vkCmdClearDepthStencilImage(cmd, depth_.image(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &cleared, 1, &range);
    depth_.transition(vk, cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                      VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  });
  device_->checkValidation("clearing a depth/stencil image");
  return depth_;
}

void VulkanRenderTarget::endDraw(VkCommandBuffer cmd) const {
  generateMipmaps(device_->api(), api_, cmd, image_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                  VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
}

}  // namespace cgvk::render

namespace cgvk {

std::shared_ptr<RenderTarget> RenderTarget::create(std::shared_ptr<Device> device, uint32_t width, uint32_t height,
                                                   ColorFormat format, bool mipmaps) {
  return std::make_shared<render::VulkanRenderTarget>(program::vulkanDevice(device), width, height, format,
                                                      mipmaps);
}

std::shared_ptr<RenderTarget> RenderTarget::fromImage(std::shared_ptr<Device> device, const Image& image,
                                                      ColorFormat format, bool mipmaps) {
  auto target = std::make_shared<render::VulkanRenderTarget>(program::vulkanDevice(device), image.width(),
                                                             image.height(), format, mipmaps);
  target->upload(image);
  return target;
}

}  // namespace cgvk
