// Resolves the rendering entry points; see render_api.h.
#include "render/render_api.h"

#include <string>

namespace cgvk::render {

RenderApi::RenderApi(const vk::VulkanDevice& device) {
  const vk::Api& api = device.api();
#define CGVK_RENDER_FN(fn)                                                                            \
  fn = reinterpret_cast<PFN_##fn>(api.vkGetDeviceProcAddr(device.handle(), #fn));                     \
  if (!fn) throw Error(std::string("Vulkan device '") + device.info().name + "' does not provide " #fn);
#include "render/render_api.def"
}

}  // namespace cgvk::render
