// Loading the Vulkan loader with dlopen, and VkResult names.
#include "vulkan/loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include "cgvk/runtime.h"

namespace cgvk::vk {
namespace {

PFN_vkGetInstanceProcAddr openLoader() {
  // The library stays open for the life of the process: unloading it while
  // another Device still runs would pull the code from under it.
  static std::once_flag once;
  static PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    // CGVK_VULKAN_LOADER names the loader library when it is not installed
    // where the dynamic linker looks (a loader unpacked beside the program).
    std::vector<std::string> names = {"libvulkan.so.1", "libvulkan.so"};
    if (const char* path = std::getenv("CGVK_VULKAN_LOADER"); path && *path) names = {path};
    void* lib = nullptr;
    std::string why;
    for (const std::string& name : names) {
      lib = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (lib) break;
      if (why.empty()) {
        const char* error = dlerror();
        why = error ? error : "unknown reason";
      }
    }
    if (!lib) {
      failure = "no Vulkan loader: cannot open " + names.front() + " (" + why +
                "); install the Vulkan loader (Debian: apt-get install libvulkan1 mesa-vulkan-drivers) or name it "
                "with CGVK_VULKAN_LOADER";
      return;
    }
    getInstanceProcAddr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(lib, "vkGetInstanceProcAddr"));
    if (!getInstanceProcAddr) failure = "the Vulkan loader " + names.front() + " has no vkGetInstanceProcAddr";
  });
  if (!getInstanceProcAddr) throw Error(failure);
  return getInstanceProcAddr;
}

}  // namespace

void Api::loadGlobal() {
  PFN_vkGetInstanceProcAddr gipa = openLoader();
#define CGVK_VK_GLOBAL(name) name = reinterpret_cast<PFN_##name>(gipa(nullptr, #name));
#define CGVK_VK_INSTANCE(name)
#define CGVK_VK_DEVICE(name)
#include "vulkan/functions.def"
  if (!vkCreateInstance || !vkEnumerateInstanceExtensionProperties || !vkEnumerateInstanceLayerProperties)
    throw Error("the Vulkan loader lacks vkCreateInstance; it is too old or broken");
}

void Api::loadInstance(VkInstance instance) {
  PFN_vkGetInstanceProcAddr gipa = openLoader();
  std::string missing;
#define CGVK_VK_GLOBAL(name)
#define CGVK_VK_INSTANCE(name)                                          \
  name = reinterpret_cast<PFN_##name>(gipa(instance, #name));           \
  if (!name) missing += std::string(missing.empty() ? "" : ", ") + #name;
#define CGVK_VK_INSTANCE_EXT(name) name = reinterpret_cast<PFN_##name>(gipa(instance, #name));
#define CGVK_VK_DEVICE(name)
#include "vulkan/functions.def"
  if (!missing.empty()) throw Error("the Vulkan loader lacks instance functions (Vulkan 1.3 needed): " + missing);
}

void Api::loadDevice(VkDevice device) {
  std::string missing;
#define CGVK_VK_GLOBAL(name)
#define CGVK_VK_INSTANCE(name)
#define CGVK_VK_DEVICE(name)                                                 \
  name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(device, #name));   \
  if (!name) missing += std::string(missing.empty() ? "" : ", ") + #name;
#define CGVK_VK_DEVICE_EXT(name) name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(device, #name));
#include "vulkan/functions.def"
  if (!missing.empty()) throw Error("the Vulkan device lacks functions (Vulkan 1.3 needed): " + missing);
}

const char* resultName(VkResult result) {
  switch (result) {
#define CGVK_RESULT(r) \
  case r: return #r;
    CGVK_RESULT(VK_SUCCESS)
    CGVK_RESULT(VK_NOT_READY)
    CGVK_RESULT(VK_TIMEOUT)
    CGVK_RESULT(VK_INCOMPLETE)
    CGVK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
    CGVK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    CGVK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
    CGVK_RESULT(VK_ERROR_DEVICE_LOST)
    CGVK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
    CGVK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
    CGVK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
    CGVK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
    CGVK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
    CGVK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
    CGVK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
    CGVK_RESULT(VK_ERROR_FRAGMENTED_POOL)
    CGVK_RESULT(VK_ERROR_UNKNOWN)
    CGVK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
    CGVK_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    CGVK_RESULT(VK_ERROR_FRAGMENTATION)
    CGVK_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    CGVK_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
    CGVK_RESULT(VK_ERROR_INVALID_SHADER_NV)
#undef CGVK_RESULT
    default: return "an unknown VkResult";
  }
}

void check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) throw Error(std::string(what) + " failed: " + resultName(result));
}

}  // namespace cgvk::vk
