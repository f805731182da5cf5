// Render pipelines; see pipeline.h.
#include "render/pipeline.h"

#include "render/render_state.h"
#include "render/spirv_patch.h"

namespace cgvk::render {
namespace {

VkShaderModule makeModule(const vk::Api& vk, VkDevice dev, const std::vector<uint32_t>& spirv) {
  VkShaderModuleCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
  info.codeSize = spirv.size() * sizeof(uint32_t);
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  vk::check(vk.vkCreateShaderModule(dev, &info, nullptr, &module), "vkCreateShaderModule");
  return module;
}

VkPrimitiveTopology topology(Primitive p) {
  switch (p) {
    case Primitive::Points: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    case Primitive::Lines: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case Primitive::LinesAdjacency: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST_WITH_ADJACENCY;
    case Primitive::TrianglesAdjacency: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY;
    case Primitive::Patches: return VK_PRIMITIVE_TOPOLOGY_PATCH_LIST;
    default: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  }
}

const VkFormat kFloatFormats[] = {VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT,
                                  VK_FORMAT_R32G32B32A32_SFLOAT};
const VkFormat kIntFormats[] = {VK_FORMAT_R32_SINT, VK_FORMAT_R32G32_SINT, VK_FORMAT_R32G32B32_SINT,
                                VK_FORMAT_R32G32B32A32_SINT};
const VkFormat kUintFormats[] = {VK_FORMAT_R32_UINT, VK_FORMAT_R32G32_UINT, VK_FORMAT_R32G32B32_UINT,
                                 VK_FORMAT_R32G32B32A32_UINT};

}  // namespace

RenderState drawnState(const RenderState& state, Blend blend) {
  if (blend == Blend::None) return state;
  RenderState s = state;
  s.blend = true;
  s.srcColor = BlendFactor::SrcAlpha;
  s.dstColor = blend == Blend::Additive ? BlendFactor::One : BlendFactor::OneMinusSrcAlpha;
  s.colorOp = s.alphaOp = BlendOp::Add;
  s.srcAlpha = BlendFactor::One;
  s.dstAlpha = BlendFactor::OneMinusSrcAlpha;
  s.depthWrite = false;  // translucent layers do not occlude
  return s;
}

RenderPipelines::RenderPipelines(vk::VulkanDevice& device, const RenderApi& api, PipelineDesc desc)
    : device_(device), api_(api), desc_(std::move(desc)) {
  const vk::Api& vk = device_.api();
  VkDevice dev = device_.handle();
  try {
    uint32_t uniforms = 0, samplers = 0;
    for (const SetDesc& s : desc_.sets) {
      std::vector<VkDescriptorSetLayoutBinding> bindings;
      if (s.uniformBinding >= 0) {
        bindings.push_back({uint32_t(s.uniformBinding), VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, s.stage, nullptr});
        ++uniforms;
      }
      for (uint32_t b : s.samplerBindings) {
        bindings.push_back({b, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, s.stage, nullptr});
        ++samplers;
      }
      for (uint32_t b : s.bufferBindings) {
        bindings.push_back({b, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, s.stage, nullptr});
        ++uniforms;
      }
      VkDescriptorSetLayoutCreateInfo info{};
      info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
      info.bindingCount = uint32_t(bindings.size());
      info.pBindings = bindings.data();
      VkDescriptorSetLayout layout = VK_NULL_HANDLE;
      vk::check(vk.vkCreateDescriptorSetLayout(dev, &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
      setLayouts_.push_back(layout);
    }
    std::vector<VkDescriptorPoolSize> sizes;
    if (uniforms) sizes.push_back({VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms});
    if (samplers) sizes.push_back({VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, samplers});
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = uint32_t(setLayouts_.size());
    poolInfo.poolSizeCount = uint32_t(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    vk::check(vk.vkCreateDescriptorPool(dev, &poolInfo, nullptr, &pool_), "vkCreateDescriptorPool");
    sets_.resize(setLayouts_.size());
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool_;
    alloc.descriptorSetCount = uint32_t(setLayouts_.size());
    alloc.pSetLayouts = setLayouts_.data();
    vk::check(vk.vkAllocateDescriptorSets(dev, &alloc, sets_.data()), "vkAllocateDescriptorSets");

    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = uint32_t(setLayouts_.size());
    layoutInfo.pSetLayouts = setLayouts_.data();
    VkPushConstantRange heightRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4};
    if (desc_.fragmentPushesHeight) {
      layoutInfo.pushConstantRangeCount = 1;
      layoutInfo.pPushConstantRanges = &heightRange;
    }
    vk::check(vk.vkCreatePipelineLayout(dev, &layoutInfo, nullptr, &layout_), "vkCreatePipelineLayout");
    vertexModule_ = makeModule(vk, dev, *desc_.vertexSpirv);
    if (desc_.geometrySpirv) geometryModule_ = makeModule(vk, dev, *desc_.geometrySpirv);
    if (desc_.tessControlSpirv) tessControlModule_ = makeModule(vk, dev, *desc_.tessControlSpirv);
    if (desc_.tessEvalSpirv) tessEvalModule_ = makeModule(vk, dev, *desc_.tessEvalSpirv);
    // Vulkan leaves the components of a fragment input that the stage
    // before it does not write undefined; OpenGL reads them as (0, 0, 0, 1).
    const std::vector<uint32_t>& before = desc_.geometrySpirv   ? *desc_.geometrySpirv
                                          : desc_.tessEvalSpirv ? *desc_.tessEvalSpirv
                                                                : *desc_.vertexSpirv;
    fragmentModule_ = makeModule(
        vk, dev, fitFragmentInputs(*desc_.fragmentSpirv, interfaceComponents(before, spv::StorageClassOutput)));
    // The optimizer may have removed inputs the reflection lists; an
    // attribute for one of them draws the validation layer's warning.
    for (auto [location, components] : interfaceComponents(*desc_.vertexSpirv, spv::StorageClassInput))
      vertexInputs_.insert(location);
  } catch (...) {
    destroy();
    throw;
  }
}

void RenderPipelines::destroy() noexcept {
  const vk::Api& vk = device_.api();
  VkDevice dev = device_.handle();
  for (auto& [key, p] : pipelines_) vk.vkDestroyPipeline(dev, p, nullptr);
  pipelines_.clear();
  if (vertexModule_) vk.vkDestroyShaderModule(dev, vertexModule_, nullptr);
  if (fragmentModule_) vk.vkDestroyShaderModule(dev, fragmentModule_, nullptr);
  if (geometryModule_) vk.vkDestroyShaderModule(dev, geometryModule_, nullptr);
  if (tessControlModule_) vk.vkDestroyShaderModule(dev, tessControlModule_, nullptr);
  if (tessEvalModule_) vk.vkDestroyShaderModule(dev, tessEvalModule_, nullptr);
  if (layout_) vk.vkDestroyPipelineLayout(dev, layout_, nullptr);
  if (pool_) vk.vkDestroyDescriptorPool(dev, pool_, nullptr);
  for (VkDescriptorSetLayout l : setLayouts_) vk.vkDestroyDescriptorSetLayout(dev, l, nullptr);
  vertexModule_ = fragmentModule_ = geometryModule_ = tessControlModule_ = tessEvalModule_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  setLayouts_.clear();
}

void RenderPipelines::bindUniformBuffer(uint32_t set, uint32_t binding, VkBuffer buffer, VkDeviceSize size) {
  VkDescriptorBufferInfo info{buffer, 0, size};
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = sets_[set];
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  write.pBufferInfo = &info;
  device_.api().vkUpdateDescriptorSets(device_.handle(), 1, &write, 0, nullptr);
}

void RenderPipelines::bindTexture(uint32_t set, uint32_t binding, VkImageView view, VkSampler sampler) {
  VkDescriptorImageInfo info{sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = sets_[set];
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &info;
  device_.api().vkUpdateDescriptorSets(device_.handle(), 1, &write, 0, nullptr);
}

VkPipeline RenderPipelines::pipeline(Primitive primitive, const RenderState& state) {
  auto found = pipelines_.find({primitive, state});
  if (found != pipelines_.end()) return found->second;
  PipelineState fixed;
  pipelineState(state, desc_.depthTest, device_, &fixed);
  std::vector<VkPipelineShaderStageCreateInfo> stages;
  auto addStage = [&](VkShaderStageFlagBits stage, VkShaderModule module, const std::string& entry) {
    if (!module) return;
    VkPipelineShaderStageCreateInfo s{};
    s.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    s.stage = stage;
    s.module = module;
    s.pName = entry.c_str();
    stages.push_back(s);
  };
  addStage(VK_SHADER_STAGE_VERTEX_BIT, vertexModule_, desc_.vertexEntry);
  addStage(VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT, tessControlModule_, desc_.tessControlEntry);
  addStage(VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, tessEvalModule_, desc_.tessEvalEntry);
  addStage(VK_SHADER_STAGE_GEOMETRY_BIT, geometryModule_, desc_.geometryEntry);
  addStage(VK_SHADER_STAGE_FRAGMENT_BIT, fragmentModule_, desc_.fragmentEntry);

  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  for (uint32_t i = 0; i < desc_.attributes.size(); ++i) {
    const AttributeDesc& a = desc_.attributes[i];
    bindings.push_back({i, a.components * 4, VK_VERTEX_INPUT_RATE_VERTEX});
    const VkFormat* formats = a.scalar == ScalarKind::Int    ? kIntFormats
                              : a.scalar == ScalarKind::UInt ? kUintFormats
                                                             : kFloatFormats;
    if (vertexInputs_.count(a.location)) attributes.push_back({a.location, i, formats[a.components - 1], 0});
  }
  VkPipelineVertexInputStateCreateInfo vertexInput{};
  vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  vertexInput.vertexBindingDescriptionCount = uint32_t(bindings.size());
  vertexInput.pVertexBindingDescriptions = bindings.data();
  vertexInput.vertexAttributeDescriptionCount = uint32_t(attributes.size());
  vertexInput.pVertexAttributeDescriptions = attributes.data();

  VkPipelineInputAssemblyStateCreateInfo assembly{};
  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = topology(primitive);

  VkPipelineTessellationDomainOriginStateCreateInfo origin{};
  origin.sType = VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_DOMAIN_ORIGIN_STATE_CREATE_INFO;
  origin.domainOrigin = desc_.lowerLeftDomain ? VK_TESSELLATION_DOMAIN_ORIGIN_LOWER_LEFT
                                              : VK_TESSELLATION_DOMAIN_ORIGIN_UPPER_LEFT;
  VkPipelineTessellationStateCreateInfo tessellation{};
  tessellation.sType = VK_STRUCTURE_TYPE_PIPELINE_TESSELLATION_STATE_CREATE_INFO;
  tessellation.pNext = &origin;
  tessellation.patchControlPoints = desc_.patchControlPoints;

  VkPipelineViewportStateCreateInfo viewport{};
  viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineMultisampleStateCreateInfo multisample{};
  multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamicState{};
  dynamicState.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
  dynamicState.dynamicStateCount = 2;
  dynamicState.pDynamicStates = dynamic;

  VkPipelineRenderingCreateInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc_.colorFormat;
  rendering.depthAttachmentFormat = desc_.depthTest ? kDepthStencilFormat : VK_FORMAT_UNDEFINED;
  rendering.stencilAttachmentFormat = rendering.depthAttachmentFormat;

  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.pNext = &rendering;
  info.stageCount = uint32_t(stages.size());
  info.pStages = stages.data();
  info.pTessellationState = tessControlModule_ ? &tessellation : nullptr;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &fixed.raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &fixed.depth;
  info.pColorBlendState = &fixed.blend;
  info.pDynamicState = &dynamicState;
  info.layout = layout_;
  VkPipeline made = VK_NULL_HANDLE;
  vk::check(device_.api().vkCreateGraphicsPipelines(device_.handle(), VK_NULL_HANDLE, 1, &info, nullptr, &made),
            "vkCreateGraphicsPipelines");
  pipelines_.emplace(std::pair{primitive, state}, made);
  return made;
}

void RenderPipelines::recordRendering(VkCommandBuffer cmd, Primitive primitive, const RenderState& state,
                                      const DrawTargets& t, const std::vector<VkBuffer>& vertexBuffers,
                                      VkBuffer indices, uint32_t count) {
  const vk::Api& vk = device_.api();
  VkPipeline pipe = pipeline(primitive, state);
  const uint32_t w = t.color->width(), h = t.color->height();
  // Cleared depth starts from any layout; kept depth is where the draw
  // before left it.
  if (t.depth)
    t.depth->transition(vk, cmd, t.load ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                        VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                        VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                        VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
  VkRenderingAttachmentInfo color{};
  color.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
  color.imageView = t.color->attachmentView();
  color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.loadOp = t.load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  for (int i = 0; i < 4; ++i) color.clearValue.color.float32[i] = t.clear[size_t(i)];
  VkRenderingAttachmentInfo depth{};
  depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
  depth.imageView = t.depth ? t.depth->view() : VK_NULL_HANDLE;
  depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depth.loadOp = t.load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;  // a later draw onto the target keeps it
  depth.clearValue.depthStencil = {1.0f, 0};
  VkRenderingInfo rendering{};
  rendering.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
  rendering.renderArea = {{0, 0}, {w, h}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color;
  rendering.pDepthAttachment = t.depth ? &depth : nullptr;
  rendering.pStencilAttachment = t.depth ? &depth : nullptr;
  vk.vkCmdBeginRendering(cmd, &rendering);

  vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipe);
  vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, uint32_t(sets_.size()), sets_.data(), 0,
                             nullptr);
  // OpenGL's picture: a viewport of negative height starting at the bottom
  // row puts clip y = +1 on row 0 (Vulkan 1.3, 24.9 "Controlling the
  // Viewport"; negative heights are core since 1.1).
  VkViewport viewport{0.0f, 0.0f, float(w), float(h), 0.0f, 1.0f};
  if (desc_.flipY) {
    viewport.y = float(h);
    viewport.height = -float(h);
  }
  api_.vkCmdSetViewport(cmd, 0, 1, &viewport);
  if (desc_.fragmentPushesHeight) {
    const float height = float(h);
    vk.vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4, &height);
  }
  VkRect2D scissor{{0, 0}, {w, h}};
  api_.vkCmdSetScissor(cmd, 0, 1, &scissor);
  if (!vertexBuffers.empty()) {
    std::vector<VkDeviceSize> offsets(vertexBuffers.size(), 0);
    vk.vkCmdBindVertexBuffers(cmd, 0, uint32_t(vertexBuffers.size()), vertexBuffers.data(), offsets.data());
  }
  if (indices) {
    api_.vkCmdBindIndexBuffer(cmd, indices, 0, VK_INDEX_TYPE_UINT32);
    api_.vkCmdDrawIndexed(cmd, count, 1, 0, 0, 0);
  } else {
    vk.vkCmdDraw(cmd, count, 1, 0, 0);
  }
  vk.vkCmdEndRendering(cmd);
}

void RenderPipelines::record(VkCommandBuffer cmd, Primitive primitive, const RenderState& state, const DrawTargets& t,
                             const std::vector<VkBuffer>& vertexBuffers, VkBuffer indices, uint32_t count) {
  const vk::Api& vk = device_.api();
  const uint32_t w = t.color->width(), h = t.color->height();
  t.color->transition(vk, cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  recordRendering(cmd, primitive, state, t, vertexBuffers, indices, count);

  t.color->transition(vk, cmd, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {w, h, 1};
  api_.vkCmdCopyImageToBuffer(cmd, t.color->image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, t.readback, 1, &region);
  VkBufferMemoryBarrier barrier{};
  barrier.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.buffer = t.readback;
  barrier.size = VK_WHOLE_SIZE;
  vk.vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &barrier,
                          0, nullptr);
}

}  // namespace cgvk::render
