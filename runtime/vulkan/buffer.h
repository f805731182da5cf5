// A Vulkan buffer in host-visible, host-coherent memory, mapped for its
// whole life: the runtime writes inputs and uniforms straight into it, and
// reads what the device wrote through a HostView: straight out of it where
// the memory is host-cached, else out of a host-cached copy.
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
  // Whether host reads of the mapping go through the CPU's caches.
  bool hostCached() const { return hostCached_; }

 private:
  void release() noexcept;

  const Api* api_ = nullptr;
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  bool hostCached_ = false;
};

// What the host reads of a buffer the device writes. Where the buffer's
// memory is host-cached (lavapipe, integrated GPUs) that is the mapping
// itself. Otherwise (a discrete GPU's device-local memory, which the host
// reads uncached, a bus round trip a load) the first read after each run
// copies the bytes into host-cached memory in one transfer on the device.
class HostView {
 public:
  // After a run: the next read copies again.
  void stale() { fresh_ = false; }
  // The first `size` bytes of `source` (made with
  // VK_BUFFER_USAGE_TRANSFER_SRC_BIT) as the device last wrote them.
  const std::byte* read(VulkanDevice& device, const Buffer& source, VkDeviceSize size);

 private:
  Buffer staging_;
  bool fresh_ = false;
};

}  // namespace cgvk::vk
