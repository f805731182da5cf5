// A Vulkan buffer in host-visible, host-coherent memory, mapped for its
// whole life: the runtime writes inputs and uniforms straight into it and
// reads captured outputs straight out of it, with no staging copies.
#pragma once

#include <cstddef>

#include "vulkan/device.h"

namespace cgvk::vk {

class Buffer {
 public:
  // What the memory is for decides which memory type is preferred:
  // Upload favours device-local memory (read by the device), Readback
  // favours host-cached memory (read by the host).
  enum class Access { Upload, Readback };

  Buffer() = default;
  Buffer(VulkanDevice& device, VkDeviceSize size, VkBufferUsageFlags usage, Access access);
  ~Buffer() { release(); }
  Buffer(Buffer&& other) noexcept { *this = std::move(other); }
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  std::byte* data() const { return static_cast<std::byte*>(mapped_); }
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

 private:
  void release() noexcept;

  const Api* api_ = nullptr;
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace cgvk::vk
