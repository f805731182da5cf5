// The Vulkan device behind cgvk::Device: instance, validation messages,
// physical device choice, logical device, queue and one command buffer.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cgvk/runtime.h"
#include "vulkan/loader.h"

namespace cgvk::vk {

// Messages from the validation layer. The debug callback may run on any
// thread the driver uses, hence the lock.
struct ValidationLog {
  mutable std::mutex mutex;
  std::vector<std::string> messages;
  size_t reported = 0;  // messages already thrown by checkValidation
};

class VulkanDevice final : public Device {
 public:
  explicit VulkanDevice(const DeviceOptions& options);
  ~VulkanDevice() override;
  VulkanDevice(const VulkanDevice&) = delete;
  VulkanDevice& operator=(const VulkanDevice&) = delete;

  const DeviceInfo& info() const override { return info_; }
  std::vector<std::string> validationMessages() const override;
  double lastDeviceSeconds() const override;

  // With validation and failOnValidation: throws an Error holding every
  // message sent since the last throw. `during` names what was being done.
  void checkValidation(const char* during);

  const Api& api() const { return api_; }
  VkDevice handle() const { return device_; }
  const VkPhysicalDeviceLimits& limits() const { return limits_; }
  const VkPhysicalDeviceTransformFeedbackPropertiesEXT& captureLimits() const { return xfb_; }
  // shaderInt64, enabled when the device has it (compute batches' 64-bit stores).
  bool int64() const { return int64_; }
  // The geometryShader feature (enabled where the device has it).
  bool geometryShader() const { return geometry_; }
  // The tessellationShader feature (enabled where the device has it).
  bool tessellationShader() const { return tessellation_; }
  // fillModeNonSolid (line and point polygon modes) and wideLines (line
  // widths other than 1), enabled where the device has them.
  bool fillModeNonSolid() const { return fillModeNonSolid_; }
  bool wideLines() const { return wideLines_; }
  // What buffers of `format` may be used for (vkGetPhysicalDeviceFormatProperties).
  VkFormatFeatureFlags bufferFeatures(VkFormat format) const;

  // A memory type among `typeBits` with all `required` flags, preferring one
  // that also has `preferred`; throws when there is none.
  uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) const;
  VkMemoryPropertyFlags memoryFlags(uint32_t type) const { return memory_.memoryTypes[type].propertyFlags; }

  // Whether HostView copies what the device wrote into host-cached memory
  // even where it lies in host-cached memory already: off unless set, for
  // tests of that path on devices whose memory is all host-cached.
  bool stagesReadback() const { return stageReadback_; }
  void setStagesReadback(bool on) { stageReadback_ = on; }

  // How long a run polls for its end before sleeping: DeviceOptions::
  // spinMicroseconds, kSpinAuto resolved for this device.
  uint32_t spinMicroseconds() const { return spinMicroseconds_; }

  // The compute form's store width on this device, where the runtime
  // picks it: `measure` runs at the first call only, and its answer stays
  // (program::cpuWideStores).
  bool wideStores(const std::function<bool()>& measure) const {
    std::call_once(wideStoresOnce_, [&] { wideStores_ = measure(); });
    return wideStores_;
  }

  // Records commands with `record`, submits them and waits for completion.
  // Serialized by a lock: the queue and the command buffer are shared.
  void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

 private:
  void createInstance();
  void choosePhysicalDevice();
  void createDevice();
  void destroy() noexcept;
  void wait();
  void readTimestamps();

  uint32_t spinMicroseconds_ = 0;
  mutable std::once_flag wideStoresOnce_;
  mutable bool wideStores_ = true;
  DeviceOptions options_;
  DeviceInfo info_;
  Api api_;
  std::unique_ptr<ValidationLog> log_ = std::make_unique<ValidationLog>();
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkPhysicalDeviceLimits limits_{};
  VkPhysicalDeviceTransformFeedbackPropertiesEXT xfb_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  uint32_t queueFamily_ = 0;
  bool int64_ = false;
  bool geometry_ = false;
  bool tessellation_ = false;
  bool fillModeNonSolid_ = false;
  bool wideLines_ = false;
  bool stageReadback_ = false;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  VkQueryPool timestamps_ = VK_NULL_HANDLE;  // two queries, with DeviceOptions::timestamps
  uint32_t timestampBits_ = 0;                // the queue's timestampValidBits
  double lastDeviceSeconds_ = -1;             // guarded by submitMutex_
  mutable std::mutex submitMutex_;
};

}  // namespace cgvk::vk
