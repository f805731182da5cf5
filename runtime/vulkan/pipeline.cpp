// The capture pipeline; see pipeline.h.
#include "vulkan/pipeline.h"

namespace cgvk::vk {

VkPipelineRasterizationStateCreateInfo discardedRasterization() {
  VkPipelineRasterizationStateCreateInfo raster{};
  raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  raster.rasterizerDiscardEnable = VK_TRUE;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1.0f;
  return raster;
}

CapturePipeline::CapturePipeline(VulkanDevice& device, const CapturePipelineDesc& desc)
    : device_(device), desc_(desc) {
  const Api& vk = device_.api();
  VkDevice dev = device_.handle();
  VkShaderModule module = VK_NULL_HANDLE;
  try {
    if (desc_.hasUniforms) {
      for (uint32_t set = 0; set <= desc_.uniformSet; ++set) {
        VkDescriptorSetLayoutBinding binding{};
        binding.binding = desc_.uniformBinding;
        binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        binding.descriptorCount = 1;
        binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT;
        VkDescriptorSetLayoutCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
        bool mine = set == desc_.uniformSet;
        info.bindingCount = mine ? 1 : 0;
        info.pBindings = mine ? &binding : nullptr;
        VkDescriptorSetLayout layout = VK_NULL_HANDLE;
        check(vk.vkCreateDescriptorSetLayout(dev, &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
        setLayouts_.push_back(layout);
      }
      VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
      VkDescriptorPoolCreateInfo poolInfo{};
      poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
      poolInfo.maxSets = 1;
      poolInfo.poolSizeCount = 1;
      poolInfo.pPoolSizes = &size;
      check(vk.vkCreateDescriptorPool(dev, &poolInfo, nullptr, &pool_), "vkCreateDescriptorPool");
      VkDescriptorSetAllocateInfo alloc{};
      alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
      alloc.descriptorPool = pool_;
      alloc.descriptorSetCount = 1;
      alloc.pSetLayouts = &setLayouts_.back();
      check(vk.vkAllocateDescriptorSets(dev, &alloc, &set_), "vkAllocateDescriptorSets");
    }
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = static_cast<uint32_t>(setLayouts_.size());
    layoutInfo.pSetLayouts = setLayouts_.data();
    check(vk.vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");

    VkShaderModuleCreateInfo moduleInfo{};
    moduleInfo.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    moduleInfo.codeSize = desc_.spirv->size() * sizeof(uint32_t);
    moduleInfo.pCode = desc_.spirv->data();
    check(vk.vkCreateShaderModule(dev, &moduleInfo, nullptr, &module), "vkCreateShaderModule");

    VkPipelineShaderStageCreateInfo stage{};
    stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stage.stage = VK_SHADER_STAGE_VERTEX_BIT;
    stage.module = module;
    stage.pName = desc_.entry.c_str();

    std::vector<VkVertexInputBindingDescription> bindings;
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (uint32_t i = 0; i < desc_.attributes.size(); ++i) {
      const VertexAttribute& a = desc_.attributes[i];
      bindings.push_back({i, a.stride, VK_VERTEX_INPUT_RATE_VERTEX});
      // A binding without an attribute keeps the buffers' numbering.
      if (a.consumed) attributes.push_back({a.location, i, a.format, 0});
    }
    VkPipelineVertexInputStateCreateInfo vertexInput{};
    vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
    vertexInput.vertexBindingDescriptionCount = static_cast<uint32_t>(bindings.size());
    vertexInput.pVertexBindingDescriptions = bindings.data();
    vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
    vertexInput.pVertexAttributeDescriptions = attributes.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{};
    assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
    // Line lists, not points: a vertex shader drawing points must write
    // PointSize (VUID-VkGraphicsPipelineCreateInfo-Vertex-07722), which
    // the capture contract leaves out. A line list captures its vertices in
    // the same order, two per primitive (see captureVertexCount).
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;

    VkPipelineRasterizationStateCreateInfo raster = discardedRasterization();

    VkPipelineRenderingCreateInfo rendering{};
    rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;

    VkGraphicsPipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
    info.pNext = &rendering;
    info.stageCount = 1;
    info.pStages = &stage;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pRasterizationState = &raster;
    info.layout = layout_;
    check(vk.vkCreateGraphicsPipelines(dev, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_), "vkCreateGraphicsPipelines");
    vk.vkDestroyShaderModule(dev, module, nullptr);  // the pipeline keeps what it needs
  } catch (...) {
    if (module) vk.vkDestroyShaderModule(dev, module, nullptr);
    destroy();
    throw;
  }
}

void CapturePipeline::destroy() noexcept {
  const Api& vk = device_.api();
  VkDevice dev = device_.handle();
  if (pipeline_) vk.vkDestroyPipeline(dev, pipeline_, nullptr);
  if (layout_) vk.vkDestroyPipelineLayout(dev, layout_, nullptr);
  if (pool_) vk.vkDestroyDescriptorPool(dev, pool_, nullptr);  // frees set_
  for (VkDescriptorSetLayout l : setLayouts_) vk.vkDestroyDescriptorSetLayout(dev, l, nullptr);
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  setLayouts_.clear();
}

void CapturePipeline::bindUniformBuffer(VkBuffer buffer, VkDeviceSize size) {
  VkDescriptorBufferInfo info{buffer, 0, size};
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = set_;
  write.dstBinding = desc_.uniformBinding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  write.pBufferInfo = &info;
  device_.api().vkUpdateDescriptorSets(device_.handle(), 1, &write, 0, nullptr);
}

void CapturePipeline::record(VkCommandBuffer cmd, const std::vector<VkBuffer>& vertexBuffers, VkBuffer capture,
                             VkDeviceSize captureSize, uint32_t vertexCount) const {
  const Api& vk = device_.api();
  vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  if (desc_.hasUniforms)
    vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, desc_.uniformSet, 1, &set_, 0, nullptr);
  if (!vertexBuffers.empty()) {
    std::vector<VkDeviceSize> offsets(vertexBuffers.size(), 0);
    vk.vkCmdBindVertexBuffers(cmd, 0, static_cast<uint32_t>(vertexBuffers.size()), vertexBuffers.data(),
                              offsets.data());
  }
  // Draws must sit in a render pass instance; one without attachments is
  // enough since nothing is rasterized.
  VkRenderingInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
  rendering.renderArea = {{0, 0}, {1, 1}};
  rendering.layerCount = 1;
  vk.vkCmdBeginRendering(cmd, &rendering);
  VkDeviceSize offset = 0;
  vk.vkCmdBindTransformFeedbackBuffersEXT(cmd, 0, 1, &capture, &offset, &captureSize);
  vk.vkCmdBeginTransformFeedbackEXT(cmd, 0, 0, nullptr, nullptr);
  vk.vkCmdDraw(cmd, vertexCount, 1, 0, 0);
  vk.vkCmdEndTransformFeedbackEXT(cmd, 0, 0, nullptr, nullptr);
  vk.vkCmdEndRendering(cmd);

  // Captured values must be visible to the host before readback.
  VkBufferMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  barrier.srcAccessMask = VK_ACCESS_TRANSFORM_FEEDBACK_WRITE_BIT_EXT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = capture;
  barrier.offset = 0;
  barrier.size = captureSize;
  vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFORM_FEEDBACK_BIT_EXT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr,
                          1, &barrier, 0, nullptr);
}

}  // namespace cgvk::vk
