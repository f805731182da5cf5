// Instance, validation layer, device choice and logical device creation.
#include "vulkan/device.h"

#include <chrono>
#include <cstring>
#include <string_view>
#include <thread>

#include "vulkan/device_select.h"

namespace cgvk::vk {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
// A run that has not finished after this long is taken as a hung device.
constexpr uint64_t kSubmitTimeoutNs = 120ull * 1000 * 1000 * 1000;

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  std::string text = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error: " : "warning: ";
  if (data && data->pMessageIdName) text += std::string(data->pMessageIdName) + ": ";
  text += data && data->pMessage ? data->pMessage : "(no message)";
  std::lock_guard<std::mutex> lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;  // never abort the call: the runtime reports instead
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onValidationMessage;
  info.pUserData = log;
  return info;
}

std::string versionString(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v));
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated-gpu";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual-gpu";
    default: return "other";
  }
}

}  // namespace

VulkanDevice::VulkanDevice(const DeviceOptions& options) : options_(options) {
  try {
    api_.loadGlobal();
    createInstance();
    choosePhysicalDevice();
    createDevice();
  } catch (...) {
    destroy();
    throw;
  }
  checkValidation("device creation");
}

VulkanDevice::~VulkanDevice() { destroy(); }

void VulkanDevice::destroy() noexcept {
  if (device_) {
    api_.vkDeviceWaitIdle(device_);
    if (timestamps_) api_.vkDestroyQueryPool(device_, timestamps_, nullptr);
    if (fence_) api_.vkDestroyFence(device_, fence_, nullptr);
    if (pool_) api_.vkDestroyCommandPool(device_, pool_, nullptr);
    api_.vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (messenger_) {
    api_.vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) {
    api_.vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
}

void VulkanDevice::createInstance() {
  uint32_t loaderVersion = VK_API_VERSION_1_0;
  if (api_.vkEnumerateInstanceVersion) api_.vkEnumerateInstanceVersion(&loaderVersion);
  if (loaderVersion < VK_API_VERSION_1_3)
    throw Error("the Vulkan loader supports Vulkan " + versionString(loaderVersion) + "; cgvk needs 1.3");

  std::vector<const char*> layers, extensions;
  if (options_.validation) {
    uint32_t count = 0;
    api_.vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> present(count);
    api_.vkEnumerateInstanceLayerProperties(&count, present.data());
    bool found = false;
    for (const auto& layer : present) found = found || std::strcmp(layer.layerName, kValidationLayer) == 0;
    if (!found)
      throw Error(std::string("the Vulkan validation layer ") + kValidationLayer +
                  " is not installed (Debian: apt-get install vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);  // the layer provides it
  }

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "cgvk";
  app.pEngineName = "cgvk";
  app.apiVersion = VK_API_VERSION_1_3;

  // Chained into instance creation so that vkCreateInstance/vkDestroyInstance
  // are checked as well.
  VkDebugUtilsMessengerCreateInfoEXT debugInfo = messengerInfo(log_.get());
  // Synchronization validation catches a missing barrier before readback,
  // which core validation does not.
  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &debugInfo;

  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pNext = options_.validation ? &features : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkResult r = api_.vkCreateInstance(&info, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw Error("no Vulkan driver (ICD) found: vkCreateInstance reports VK_ERROR_INCOMPATIBLE_DRIVER (Debian: "
                "apt-get install mesa-vulkan-drivers for lavapipe; check VK_DRIVER_FILES/VK_ICD_FILENAMES)");
  check(r, "vkCreateInstance");
  api_.loadInstance(instance_);
  if (options_.validation) {
    if (!api_.vkCreateDebugUtilsMessengerEXT) throw Error("the validation layer does not provide VK_EXT_debug_utils");
    VkDebugUtilsMessengerCreateInfoEXT messenger = messengerInfo(log_.get());
    check(api_.vkCreateDebugUtilsMessengerEXT(instance_, &messenger, nullptr, &messenger_),
          "vkCreateDebugUtilsMessengerEXT");
  }
}

void VulkanDevice::choosePhysicalDevice() {
  uint32_t count = 0;
  VkResult r = api_.vkEnumeratePhysicalDevices(instance_, &count, nullptr);
  if (r == VK_ERROR_INITIALIZATION_FAILED) count = 0;  // the loader found no driver at all
  else check(r, "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  if (count) check(api_.vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(count);

  std::vector<std::string> names;
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p;
    api_.vkGetPhysicalDeviceProperties(d, &p);
    names.emplace_back(p.deviceName);
  }
  uint32_t index = selectDevice(names, effectiveSelection(options_.select));
  physical_ = devices[index];

  VkPhysicalDeviceDriverProperties driver{};
  driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
  xfb_.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TRANSFORM_FEEDBACK_PROPERTIES_EXT;
  xfb_.pNext = &driver;
  VkPhysicalDeviceProperties2 props{};
  props.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
  props.pNext = &xfb_;
  api_.vkGetPhysicalDeviceProperties2(physical_, &props);
  xfb_.pNext = nullptr;
  limits_ = props.properties.limits;
  api_.vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

  info_.name = names[index];
  info_.driverName = driver.driverName;
  info_.type = deviceTypeName(props.properties.deviceType);
  spinMicroseconds_ = options_.spinMicroseconds != DeviceOptions::kSpinAuto ? options_.spinMicroseconds
                      : info_.type != "cpu" && std::thread::hardware_concurrency() > 1 ? 2000
                                                                                        : 0;
  info_.apiVersion = props.properties.apiVersion;
  info_.index = index;

  const std::string who = "Vulkan device '" + info_.name + "'";
  if (info_.apiVersion < VK_API_VERSION_1_3)
    throw Error(who + " supports Vulkan " + versionString(info_.apiVersion) + "; cgvk needs 1.3");

  uint32_t extCount = 0;
  api_.vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extCount, nullptr);
  std::vector<VkExtensionProperties> exts(extCount);
  api_.vkEnumerateDeviceExtensionProperties(physical_, nullptr, &extCount, exts.data());
  bool hasXfb = false;
  for (const auto& e : exts) hasXfb = hasXfb || std::strcmp(e.extensionName, VK_EXT_TRANSFORM_FEEDBACK_EXTENSION_NAME) == 0;

  VkPhysicalDeviceTransformFeedbackFeaturesEXT xfbFeatures{};
  xfbFeatures.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TRANSFORM_FEEDBACK_FEATURES_EXT;
  VkPhysicalDeviceVulkan13Features v13{};
  v13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  v13.pNext = hasXfb ? &xfbFeatures : nullptr;
  VkPhysicalDeviceFeatures2 features{};
  features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  features.pNext = &v13;
  api_.vkGetPhysicalDeviceFeatures2(physical_, &features);
  // Vertex outputs are read back through transform feedback.
  if (!hasXfb || !xfbFeatures.transformFeedback)
    throw Error(who + " lacks transform feedback (VK_EXT_transform_feedback), which cgvk needs to read vertex "
                "outputs back");
  if (!v13.dynamicRendering) throw Error(who + " lacks dynamicRendering");
  int64_ = features.features.shaderInt64 == VK_TRUE;
  geometry_ = features.features.geometryShader == VK_TRUE;
  tessellation_ = features.features.tessellationShader == VK_TRUE;
  fillModeNonSolid_ = features.features.fillModeNonSolid == VK_TRUE;
  wideLines_ = features.features.wideLines == VK_TRUE;

  uint32_t familyCount = 0;
  api_.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  api_.vkGetPhysicalDeviceQueueFamilyProperties(physical_, &familyCount, families.data());
  bool found = false;
  for (uint32_t i = 0; i < familyCount && !found; ++i) {
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      queueFamily_ = i;
      timestampBits_ = families[i].timestampValidBits;
      found = true;
    }
  }
  if (!found) throw Error(who + " has no graphics queue");
}

VkFormatFeatureFlags VulkanDevice::bufferFeatures(VkFormat format) const {
  VkFormatProperties props{};
  api_.vkGetPhysicalDeviceFormatProperties(physical_, format, &props);
  return props.bufferFeatures;
}

void VulkanDevice::createDevice() {
  float priority = 1.0f;
  VkDeviceQueueCreateInfo queue{};
  queue.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queue.queueFamilyIndex = queueFamily_;
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;

  VkPhysicalDeviceTransformFeedbackFeaturesEXT xfb{};
  xfb.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_TRANSFORM_FEEDBACK_FEATURES_EXT;
  xfb.transformFeedback = VK_TRUE;
  VkPhysicalDeviceVulkan13Features v13{};
  v13.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES;
  v13.pNext = &xfb;
  v13.dynamicRendering = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{};
  features.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2;
  features.pNext = &v13;
  features.features.shaderInt64 = int64_ ? VK_TRUE : VK_FALSE;
  features.features.geometryShader = geometry_ ? VK_TRUE : VK_FALSE;
  features.features.tessellationShader = tessellation_ ? VK_TRUE : VK_FALSE;
  features.features.fillModeNonSolid = fillModeNonSolid_ ? VK_TRUE : VK_FALSE;
  features.features.wideLines = wideLines_ ? VK_TRUE : VK_FALSE;

  const char* extensions[] = {VK_EXT_TRANSFORM_FEEDBACK_EXTENSION_NAME};
  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.pNext = &features;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = 1;
  info.ppEnabledExtensionNames = extensions;
  check(api_.vkCreateDevice(physical_, &info, nullptr, &device_), "vkCreateDevice");
  api_.loadDevice(device_);
  if (!api_.vkCmdBindTransformFeedbackBuffersEXT || !api_.vkCmdBeginTransformFeedbackEXT ||
      !api_.vkCmdEndTransformFeedbackEXT)
    throw Error("Vulkan device '" + info_.name + "' does not provide the VK_EXT_transform_feedback functions");
  api_.vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);

  VkCommandPoolCreateInfo pool{};
  pool.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
  pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pool.queueFamilyIndex = queueFamily_;
  check(api_.vkCreateCommandPool(device_, &pool, nullptr, &pool_), "vkCreateCommandPool");
  VkCommandBufferAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
  alloc.commandPool = pool_;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  check(api_.vkAllocateCommandBuffers(device_, &alloc, &commands_), "vkAllocateCommandBuffers");
  VkFenceCreateInfo fence{};
  fence.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
  check(api_.vkCreateFence(device_, &fence, nullptr, &fence_), "vkCreateFence");
  if (options_.timestamps) {
    if (timestampBits_ == 0)
      throw Error("Vulkan device '" + info_.name + "' cannot time submits: its queue has no timestamps");
    VkQueryPoolCreateInfo queries{};
    queries.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    queries.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queries.queryCount = 2;
    check(api_.vkCreateQueryPool(device_, &queries, nullptr, &timestamps_), "vkCreateQueryPool");
  }
}

std::vector<std::string> VulkanDevice::validationMessages() const {
  std::lock_guard<std::mutex> lock(log_->mutex);
  return log_->messages;
}

void VulkanDevice::checkValidation(const char* during) {
  if (!options_.validation || !options_.failOnValidation) return;
  std::lock_guard<std::mutex> lock(log_->mutex);
  if (log_->reported == log_->messages.size()) return;
  std::string text = std::string("Vulkan validation failed during ") + during + ":";
  for (size_t i = log_->reported; i < log_->messages.size(); ++i) text += "\n  " + log_->messages[i];
  log_->reported = log_->messages.size();
  throw Error(text);
}

uint32_t VulkanDevice::memoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                                  VkMemoryPropertyFlags preferred) const {
  for (VkMemoryPropertyFlags want : {required | preferred, required}) {
    for (uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
      if ((typeBits & (1u << i)) && (memory_.memoryTypes[i].propertyFlags & want) == want) return i;
    }
  }
  throw Error("Vulkan device '" + info_.name + "' has no host-visible, host-coherent memory for this buffer");
}

void VulkanDevice::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  std::lock_guard<std::mutex> lock(submitMutex_);
  check(api_.vkResetCommandBuffer(commands_, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(api_.vkBeginCommandBuffer(commands_, &begin), "vkBeginCommandBuffer");
  if (timestamps_) {
    api_.vkCmdResetQueryPool(commands_, timestamps_, 0, 2);
    api_.vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, timestamps_, 0);
  }
  record(commands_);
  if (timestamps_) api_.vkCmdWriteTimestamp(commands_, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, timestamps_, 1);
  check(api_.vkEndCommandBuffer(commands_), "vkEndCommandBuffer");
  VkSubmitInfo submit{};
  submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &commands_;
  check(api_.vkQueueSubmit(queue_, 1, &submit, fence_), "vkQueueSubmit");
  wait();
  check(api_.vkResetFences(device_, 1, &fence_), "vkResetFences");
  if (timestamps_) readTimestamps();
}

void VulkanDevice::wait() {
  if (spinMicroseconds_ > 0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(spinMicroseconds_);
    while (api_.vkGetFenceStatus(device_, fence_) == VK_NOT_READY && std::chrono::steady_clock::now() < until) {
    }
  }
  VkResult r = api_.vkWaitForFences(device_, 1, &fence_, VK_TRUE, kSubmitTimeoutNs);
  if (r == VK_TIMEOUT) throw Error("Vulkan device '" + info_.name + "' did not finish the run within 120 s");
  check(r, "vkWaitForFences");
}

void VulkanDevice::readTimestamps() {
  uint64_t ticks[2] = {};
  check(api_.vkGetQueryPoolResults(device_, timestamps_, 0, 2, sizeof ticks, ticks, sizeof ticks[0],
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
        "vkGetQueryPoolResults");
  // Only the low timestampValidBits bits count; the counter may wrap between the two.
  const uint64_t mask = timestampBits_ >= 64 ? ~0ull : (1ull << timestampBits_) - 1;
  lastDeviceSeconds_ = double((ticks[1] - ticks[0]) & mask) * limits_.timestampPeriod * 1e-9;
}

double VulkanDevice::lastDeviceSeconds() const {
  std::lock_guard<std::mutex> lock(submitMutex_);
  return lastDeviceSeconds_;
}

}  // namespace cgvk::vk

namespace cgvk {

std::shared_ptr<Device> Device::create(const DeviceOptions& options) {
  return std::make_shared<vk::VulkanDevice>(options);
}

}  // namespace cgvk
