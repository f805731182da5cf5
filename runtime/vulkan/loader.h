// The Vulkan entry points, loaded from the loader library at run time.
//
// Built with VK_NO_PROTOTYPES so that no file calls Vulkan except through
// an Api table; a missing loader then becomes a cgvk::Error naming the fix.
#pragma once

#include <vulkan/vulkan.h>

namespace cgvk::vk {

struct Api {
#define CGVK_VK_GLOBAL(name) PFN_##name name = nullptr;
#define CGVK_VK_INSTANCE(name) PFN_##name name = nullptr;
#define CGVK_VK_DEVICE(name) PFN_##name name = nullptr;
#include "vulkan/functions.def"

  // Opens libvulkan.so.1 (once per process) and resolves the global entry
  // points; throws cgvk::Error when there is no loader.
  void loadGlobal();
  // Resolves instance-level entry points; extension ones may stay null.
  void loadInstance(VkInstance instance);
  // Resolves device-level entry points; extension ones may stay null.
  void loadDevice(VkDevice device);
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" for a VkResult.
const char* resultName(VkResult result);

// Throws cgvk::Error("<what> failed: <result>") unless result is VK_SUCCESS.
void check(VkResult result, const char* what);

}  // namespace cgvk::vk
