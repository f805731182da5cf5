// Device-level entry points for rendering, resolved with the device's own
// vkGetDeviceProcAddr so that the capture path's table stays as it is.
#pragma once

#include "vulkan/device.h"

namespace cgvk::render {

struct RenderApi {
#define CGVK_RENDER_FN(name) PFN_##name name = nullptr;
#include "render/render_api.def"

  // Throws cgvk::Error naming the first function the device lacks.
  explicit RenderApi(const vk::VulkanDevice& device);
};

}  // namespace cgvk::render
