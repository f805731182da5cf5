// Host-visible buffers; see buffer.h.
#include "vulkan/buffer.h"

#include <utility>

namespace cgvk::vk {

Buffer::Buffer(VulkanDevice& device, VkDeviceSize size, VkBufferUsageFlags usage, Access access)
    : api_(&device.api()), device_(device.handle()), size_(size) {
  if (size == 0) throw Error("internal error: a Vulkan buffer of 0 bytes was requested");
  try {
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(api_->vkCreateBuffer(device_, &info, nullptr, &buffer_), "vkCreateBuffer");
    VkMemoryRequirements req;
    api_->vkGetBufferMemoryRequirements(device_, buffer_, &req);
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = device.memoryType(
        req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
        access == Access::Upload ? VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT : VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    hostCached_ = device.memoryFlags(alloc.memoryTypeIndex) & VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
    VkResult r = api_->vkAllocateMemory(device_, &alloc, nullptr, &memory_);
    if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
      throw Error("out of memory allocating a " + std::to_string(size) + "-byte buffer on Vulkan device '" +
                  device.info().name + "'");
    check(r, "vkAllocateMemory");
    check(api_->vkBindBufferMemory(device_, buffer_, memory_, 0), "vkBindBufferMemory");
    check(api_->vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
  } catch (...) {
    release();
    throw;
  }
}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    api_ = std::exchange(other.api_, nullptr);
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
    hostCached_ = std::exchange(other.hostCached_, false);
  }
  return *this;
}

void Buffer::release() noexcept {
  if (!api_) return;
  if (buffer_) api_->vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) api_->vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  size_ = 0;
}

const std::byte* HostView::read(VulkanDevice& device, const Buffer& source, VkDeviceSize size) {
  if (source.hostCached() && !device.stagesReadback()) return source.data();
  if (fresh_) return staging_.data();
  if (size > staging_.size())
    staging_ = Buffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, Buffer::Access::Readback);
  device.submitAndWait([&](VkCommandBuffer cmd) {
    const Api& api = device.api();
    // Whatever wrote `source` in earlier submissions, then the copy, then the host.
    VkMemoryBarrier barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    barrier.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    api.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &barrier,
                             0, nullptr, 0, nullptr);
    const VkBufferCopy region{0, 0, size};
    api.vkCmdCopyBuffer(cmd, source.handle(), staging_.handle(), 1, &region);
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    api.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                             nullptr, 0, nullptr);
  });
  device.checkValidation("reading the outputs back");
  fresh_ = true;
  return staging_.data();
}

}  // namespace cgvk::vk
