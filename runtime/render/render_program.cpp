// RenderProgram over Vulkan: a vertex and a fragment module (and between
// them tessellation control and evaluation modules, a geometry module, or
// both) linked by varying location, drawn with dynamic rendering into
// offscreen targets and read back. The vertex program's descriptors stay in
// set 0; the fragment program's move to set 1, and those of the stages
// present of geometry, tessellation control and evaluation to 2, 3, ... in
// that order (all are compiled to set 0).
#include <type_traits>
#include <cstring>
#include <map>
#include <set>
#include <span>

#include "cgvk/render.h"
#include "program/spirv_scan.h"
#include "program/uniform_block.h"
#include "program/varyings.h"
#include "render/cube_faces.h"
#include "render/gpu_image.h"
#include "render/link.h"
#include "render/pipeline.h"
#include "render/render_target.h"
#include "render/spirv_patch.h"

namespace cgvk {
namespace {

using program::describeVarying;
using program::describeVaryings;


// The stage each input primitive of a geometry program is drawn with.
Primitive drawnPrimitive(InputPrimitive p) {
  switch (p) {
    case InputPrimitive::Point: return Primitive::Points;
    case InputPrimitive::Line: return Primitive::Lines;
    case InputPrimitive::LineAdj: return Primitive::LinesAdjacency;
    case InputPrimitive::TriangleAdj: return Primitive::TrianglesAdjacency;
    case InputPrimitive::Triangle: break;
  }
  return Primitive::Triangles;
}

const char* primitiveWord(Primitive p) {
  switch (p) {
    case Primitive::Points: return "Points";
    case Primitive::Lines: return "Lines";
    case Primitive::LinesAdjacency: return "LinesAdjacency";
    case Primitive::TrianglesAdjacency: return "TrianglesAdjacency";
    case Primitive::Patches: return "Patches";
    case Primitive::Triangles: break;
  }
  return "Triangles";
}

// The locations a module's entry reads (a geometry module's input arrays too).
std::set<uint32_t> inputLocations(const std::vector<uint32_t>& spirv) {
  std::set<uint32_t> locations;
  for (auto [location, components] : render::interfaceComponents(spirv, spv::StorageClassInput))
    locations.insert(location);
  return locations;
}

std::vector<Varying> fragmentInputs(const CompileResult& fragment) {
  try {
    return program::reflectModule(fragment.spirv).inputs;
  } catch (const Error&) {
    return fragment.reflection.inputs;  // a module the scan cannot describe keeps every output
  }
}

// One vertex attribute location and its buffer (full input width, missing
// components filled with 0, 0, 0, 1).
struct InputSlot {
  uint32_t location = 0;
  uint32_t components = 0;
  ScalarKind scalar = ScalarKind::Float;  // Float (half and fixed too), Int or UInt
  vk::Buffer buffer;
  uint32_t vertices = 0;
  bool bound = false;
  std::string what;  // for messages
};

// The primitive a tessellation evaluation program makes, which a geometry
// program after it reads.
InputPrimitive tessellatedPrimitive(const Reflection& e) {
  if (e.pointMode) return InputPrimitive::Point;
  return e.domain == TessDomain::Isolines ? InputPrimitive::Line : InputPrimitive::Triangle;
}

VkShaderStageFlags stageBit(Stage s) {
  switch (s) {
    case Stage::Vertex: return VK_SHADER_STAGE_VERTEX_BIT;
    case Stage::Fragment: return VK_SHADER_STAGE_FRAGMENT_BIT;
    case Stage::Geometry: return VK_SHADER_STAGE_GEOMETRY_BIT;
    case Stage::TessControl: return VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT;
    case Stage::TessEval: return VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT;
  }
  return VK_SHADER_STAGE_VERTEX_BIT;
}

// One stage's uniforms and samplers.
struct StageState {
  Stage stage = Stage::Vertex;
  CompileResult module;
  program::UniformBlock uniforms;
  vk::Buffer uniformBuffer;
  std::vector<vk::Buffer> bufferBuffers;  // the Cg buffers', in Reflection::buffers order
  // What each sampler (by reflection.samplers index) is bound to, kept
  // alive: a render::Texture or a RenderTarget.
  std::vector<std::shared_ptr<const void>> textures;
};

class VulkanRenderProgram final : public RenderProgram {
 public:
  // Stages without SPIR-V are absent.
  VulkanRenderProgram(std::shared_ptr<vk::VulkanDevice> device, RenderStages stages, RenderOptions options);
  ~VulkanRenderProgram() override { device_->api().vkDeviceWaitIdle(device_->handle()); }

  const Reflection& vertexReflection() const override { return stages_[0].module.reflection; }
  const Reflection& fragmentReflection() const override { return stages_[1].module.reflection; }
  const Reflection* geometryReflection() const override { return reflectionOf(Stage::Geometry); }
  const Reflection* tessControlReflection() const override { return reflectionOf(Stage::TessControl); }
  const Reflection* tessEvalReflection() const override { return reflectionOf(Stage::TessEval); }
  const Reflection* reflectionOf(Stage stage) const {
    for (const StageState& s : stages_)
      if (s.stage == stage) return &s.module.reflection;
    return nullptr;
  }
  void setUniform(std::string_view path, std::span<const float> values) override { setUniformAny(path, values); }
  void setBuffer(Stage stage, uint32_t index, std::span<const std::byte> bytes) override {
    for (StageState& s : stages_)
      if (s.stage == stage) return s.uniforms.setBuffer(stageName(stage), index, bytes);
    throw Error(std::string("setBuffer: the program has no ") + stageName(stage) + " stage");
  }
  void setUniform(std::string_view path, std::span<const int32_t> values) override { setUniformAny(path, values); }
  void setUniform(std::string_view path, std::span<const uint32_t> values) override { setUniformAny(path, values); }
  void setInput(std::string_view key, std::span<const float> data, uint32_t components) override {
    setInputAny(key, data, components);
  }
  void setInput(std::string_view key, std::span<const int32_t> data, uint32_t components) override {
    setInputAny(key, data, components);
  }
  void setInput(std::string_view key, std::span<const uint32_t> data, uint32_t components) override {
    setInputAny(key, data, components);
  }
  template <typename T>
  void setInputAny(std::string_view key, std::span<const T> data, uint32_t components);
  void setIndices(std::span<const uint32_t> indices) override;
  using RenderProgram::setTexture;
  void setTexture(std::string_view samplerPath, const Image& image, Sampling sampling) override;
  void setTexture(std::string_view samplerPath, const std::vector<Image>& pictures, Sampling sampling) override;
  void setTexture(std::string_view samplerPath, std::shared_ptr<RenderTarget> target, Sampling sampling) override;
  Image draw(Primitive primitive, uint32_t count, uint32_t width, uint32_t height,
             std::array<float, 4> clear) override;
  void drawInto(RenderTarget& target, Primitive primitive, uint32_t count, std::array<float, 4> clear) override;
  void drawOnto(RenderTarget& target, Primitive primitive, uint32_t count) override;
  void setRenderState(const RenderState& state) override { state_ = state; }
  const RenderState& renderState() const override { return state_; }
  std::shared_ptr<Device> device() const override { return device_; }

 private:
  template <typename T>
  void setUniformAny(std::string_view path, std::span<const T> values);
  void checkReady(Primitive primitive, uint32_t count) const;
  void resizeTargets(uint32_t width, uint32_t height);
  void resizeDepth(uint32_t width, uint32_t height);
  void uploadUniforms();
  // The draws into (`keep` false: cleared to `clear`) and onto a target.
  void drawOn(RenderTarget& target, Primitive primitive, uint32_t count, std::array<float, 4> clear, bool keep);
  // Binds every sampler named `path` in either program; `texture` keeps
  // the image alive. Throws naming the samplers when none is.
  void bindSampler(std::string_view path, const std::shared_ptr<const void>& texture, VkImageView view,
                   VkSampler sampler);

  // Declared first so that it is destroyed last.
  std::shared_ptr<vk::VulkanDevice> device_;
  render::RenderApi api_;
  render::SamplerCache samplers_{*device_, api_};
  RenderOptions options_;
  RenderState state_;
  std::vector<StageState> stages_;  // by descriptor set: vertex, fragment, then geometry, tess control, tess eval
  std::vector<InputSlot> slots_;
  vk::Buffer indexBuffer_;
  uint32_t indexCount_ = 0;
  uint32_t maxIndex_ = 0;
  std::unique_ptr<render::RenderPipelines> pipelines_;
  render::GpuImage color_, depth_;
  vk::Buffer readback_;
};

VulkanRenderProgram::VulkanRenderProgram(std::shared_ptr<vk::VulkanDevice> device, RenderStages st,
                                         RenderOptions options)
    : device_(std::move(device)), api_(*device_), options_(std::move(options)), state_(options_.state) {
  device_->checkValidation("a previous call");
  const bool hasGeometry = !st.geometry.spirv.empty();
  const bool hasTess = !st.tessControl.spirv.empty() || !st.tessEval.spirv.empty();
  if (hasGeometry && st.geometry.reflection.stage == Stage::Geometry && !device_->geometryShader())
    throw Error("the device lacks the geometryShader feature, which drawing a geometry program needs");
  if (hasTess && (st.tessControl.spirv.empty() || st.tessEval.spirv.empty()))
    throw Error(std::string("the tessellation ") + (st.tessEval.spirv.empty() ? "control" : "evaluation") +
                " program has no " + (st.tessEval.spirv.empty() ? "evaluation" : "control") +
                " program beside it; tessellation takes both");
  if (hasTess && !device_->tessellationShader())
    throw Error("the device lacks the tessellationShader feature, which drawing tessellation programs needs");
  // The inputs the fragment module declares: the optimizer may have removed
  // some that the reflection lists (unused in the program). Those need no
  // output before them, and outputs nothing reads become private.
  std::set<uint32_t> consumed;
  for (const Varying& in : fragmentInputs(st.fragment))
    if (in.location >= 0) consumed.insert(uint32_t(in.location));
  Reflection read = st.fragment.reflection;
  std::erase_if(read.inputs, [&](const Varying& v) { return v.location >= 0 && !consumed.count(uint32_t(v.location)); });
  // The stages before the fragment program, in pipeline order. Likewise
  // each later one's inputs: what its module declares is what the stage
  // before must write.
  std::vector<CompileResult*> chain = {&st.vertex};
  if (hasTess) chain.insert(chain.end(), {&st.tessControl, &st.tessEval});
  if (hasGeometry) chain.push_back(&st.geometry);
  std::vector<Reflection> declared;
  declared.reserve(chain.size());
  std::vector<const Reflection*> links;
  for (size_t i = 0; i < chain.size(); ++i) {
    declared.push_back(chain[i]->reflection);
    if (i > 0) {
      const std::set<uint32_t> gathered = inputLocations(chain[i]->spirv);
      std::erase_if(declared.back().inputs,
                    [&](const Varying& v) { return v.location >= 0 && !gathered.count(uint32_t(v.location)); });
    }
    links.push_back(&declared.back());
  }
  links.push_back(&read);
  if (chain.size() == 1) render::checkLink(*links[0], *links[1]);
  else if (chain.size() == 2 && hasGeometry) render::checkLink(*links[0], *links[1], *links[2]);
  else render::checkLink(links);
  if (hasTess && hasGeometry && st.geometry.reflection.inputPrimitive != tessellatedPrimitive(st.tessEval.reflection))
    throw Error(std::string("the geometry program reads ") + primitiveName(st.geometry.reflection.inputPrimitive) +
                " primitives; the tessellation evaluation program makes " +
                primitiveName(tessellatedPrimitive(st.tessEval.reflection)) + " ones");
  CompileResult& last = *chain.back();
  if (options_.convention == ClipConvention::OpenGL) last.spirv = render::remapClipDepth(last.spirv);
  last.spirv = render::privatizeOutputs(last.spirv, consumed);
  // A vertex or evaluation program's outputs the next stage does not read
  // become private (a control program's are arrays of the patch: kept).
  for (size_t i = 0; i + 1 < chain.size(); ++i)
    if (chain[i]->reflection.stage != Stage::TessControl)
      chain[i]->spirv = render::privatizeOutputs(chain[i]->spirv, inputLocations(chain[i + 1]->spirv));
  // What the fragment program observes follows OpenGL's picture too: WPOS
  // counts rows from the bottom, ddy grows upwards.
  bool pushesHeight = false;
  if (options_.convention == ClipConvention::OpenGL)
    st.fragment.spirv = render::openGLWindowY(st.fragment.spirv, &pushesHeight);
  stages_.reserve(5);
  auto addStage = [&](Stage stage, CompileResult& module) {
    if (!stages_.empty()) module.spirv = render::moveDescriptorSet(module.spirv, 0, uint32_t(stages_.size()));
    stages_.emplace_back();
    stages_.back().stage = stage;
    stages_.back().module = std::move(module);
  };
  addStage(Stage::Vertex, st.vertex);
  addStage(Stage::Fragment, st.fragment);
  if (hasGeometry) addStage(Stage::Geometry, st.geometry);
  if (hasTess) {
    addStage(Stage::TessControl, st.tessControl);
    addStage(Stage::TessEval, st.tessEval);
  }

  render::PipelineDesc desc;
  for (StageState& s : stages_) {
    const std::vector<uint32_t>* spirv = &s.module.spirv;
    const std::string entry = render::entryPointName(s.module.spirv);
    switch (s.stage) {
      case Stage::Vertex: desc.vertexSpirv = spirv, desc.vertexEntry = entry; break;
      case Stage::Fragment: desc.fragmentSpirv = spirv, desc.fragmentEntry = entry; break;
      case Stage::Geometry: desc.geometrySpirv = spirv, desc.geometryEntry = entry; break;
      case Stage::TessControl:
        desc.tessControlSpirv = spirv, desc.tessControlEntry = entry;
        desc.patchControlPoints = s.module.reflection.patchVertices;
        break;
      case Stage::TessEval: desc.tessEvalSpirv = spirv, desc.tessEvalEntry = entry; break;
    }
  }
  desc.lowerLeftDomain = options_.convention == ClipConvention::OpenGL;
  desc.colorFormat = render::vulkanFormat(options_.color);
  desc.depthTest = options_.depthTest;
  desc.flipY = options_.convention == ClipConvention::OpenGL;
  desc.fragmentPushesHeight = pushesHeight;
  for (uint32_t s = 0; s < stages_.size(); ++s) {
    const Reflection& r = stages_[s].module.reflection;
    render::SetDesc set;
    set.stage = stageBit(stages_[s].stage);
    if (r.uniformBlockSize > 0) set.uniformBinding = int32_t(r.uniformBinding);
    for (const Sampler& smp : r.samplers) {
      if (smp.shadow && smp.dim != SamplerDim::Dim2D && smp.dim != SamplerDim::Rect)
        throw Error("sampler '" + smp.path + "': shadow (depth-compare) textures are 2D or RECT yet");
      set.samplerBindings.push_back(smp.binding);
    }
    for (const UniformBuffer& b : r.buffers) {
      if (b.set != r.uniformSet)
        throw Error("buffer '" + b.name + "' is at set " + std::to_string(b.set) + "; a stage's bindings share set " +
                    std::to_string(r.uniformSet));
      set.bufferBindings.push_back(b.binding);
    }
    desc.sets.push_back(set);
    stages_[s].uniforms = program::UniformBlock(r);
    stages_[s].textures.resize(r.samplers.size());
  }

  // Vertex inputs: one slot per location (aliasing semantics share one).
  std::map<uint32_t, size_t> byLocation;
  for (const Varying& v : vertexReflection().inputs) {
    if (v.location < 0) continue;
    const ScalarKind scalar = v.type.scalar == ScalarKind::Int || v.type.scalar == ScalarKind::UInt
                                  ? v.type.scalar
                                  : v.type.scalar == ScalarKind::Bool ? ScalarKind::Int : ScalarKind::Float;
    auto [it, fresh] = byLocation.emplace(uint32_t(v.location), slots_.size());
    if (fresh) {
      slots_.emplace_back();
      slots_.back().location = uint32_t(v.location);
      slots_.back().what = describeVarying(v);
      slots_.back().scalar = scalar;
    } else if (slots_[it->second].scalar != scalar) {
      throw Error("varying inputs " + slots_[it->second].what + " and " + describeVarying(v) +
                  " share a location with different scalar kinds");
    }
    slots_[it->second].components = std::max(slots_[it->second].components, v.type.components());
  }
  for (const InputSlot& s : slots_) desc.attributes.push_back({s.location, s.components, s.scalar});
  pipelines_ = std::make_unique<render::RenderPipelines>(*device_, api_, desc);

  for (uint32_t s = 0; s < stages_.size(); ++s) {
    const Reflection& r = stages_[s].module.reflection;
    for (const UniformBuffer& b : r.buffers) {
      VkDeviceSize size = std::max<VkDeviceSize>((VkDeviceSize(b.size) + 15) / 16 * 16, 16);
      stages_[s].bufferBuffers.emplace_back(*device_, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                            vk::Buffer::Access::Upload);
      pipelines_->bindUniformBuffer(uint32_t(s), b.binding, stages_[s].bufferBuffers.back().handle(), size);
    }
    if (r.uniformBlockSize == 0) continue;
    VkDeviceSize size = (VkDeviceSize(r.uniformBlockSize) + 15) / 16 * 16;
    stages_[s].uniformBuffer =
        vk::Buffer(*device_, size, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::Buffer::Access::Upload);
    pipelines_->bindUniformBuffer(uint32_t(s), r.uniformBinding, stages_[s].uniformBuffer.handle(), size);
  }
  device_->checkValidation("pipeline creation");
}

template <typename T>
void VulkanRenderProgram::setUniformAny(std::string_view path, std::span<const T> values) {
  device_->checkValidation("a previous call");
  bool found = false;
  for (StageState& s : stages_) {
    bool names = true;
    try {
      program::locateUniform(s.uniforms.members(), path);
    } catch (const Error&) {
      names = false;
    }
    if (!names) continue;
    s.uniforms.set(path, values);  // a size error here is the caller's, and is thrown
    found = true;
  }
  if (found) return;
  std::vector<UniformMember> all;
  for (const StageState& s : stages_)
    all.insert(all.end(), s.uniforms.members().begin(), s.uniforms.members().end());
  throw Error("unknown uniform '" + std::string(path) + "' in any of the programs; " +
              program::nearbyUniformNames(all, path));
}

template <typename T>
void VulkanRenderProgram::setInputAny(std::string_view key, std::span<const T> data, uint32_t components) {
  device_->checkValidation("a previous call");
  const program::InputBinding b = program::checkInputBinding(vertexReflection().inputs, key, data.size(), components);
  const Varying& v = vertexReflection().inputs[b.found[0]];
  InputSlot* slot = nullptr;
  for (InputSlot& s : slots_) slot = s.location == uint32_t(v.location) ? &s : slot;
  if (!slot) throw Error("varying input " + describeVarying(v) + " is a built-in and takes no data");
  if (b.vertices == 0) throw Error(b.what + ": no vertices");
  VkDeviceSize bytes = VkDeviceSize(b.vertices) * slot->components * 4;
  if (bytes > slot->buffer.size())  // the device is idle between draws, so a buffer is reused in place
    slot->buffer = vk::Buffer(*device_, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vk::Buffer::Access::Upload);
  // Missing components read as Vulkan and OpenGL fill them: (0, 0, 0, 1);
  // an integer input takes whole numbers in its range (program::inputWord).
  static constexpr double kDefaults[4] = {0, 0, 0, 1};
  auto* words = reinterpret_cast<uint32_t*>(slot->buffer.data());
  for (size_t vert = 0; vert < b.vertices; ++vert)
    for (uint32_t k = 0; k < slot->components; ++k) {
      const double value = k < components ? double(data[vert * components + k]) : kDefaults[k];
      *words++ = program::inputWord(value, slot->scalar, std::is_floating_point_v<T>, b.what, vert, v.type);
    }
  slot->vertices = uint32_t(b.vertices);
  slot->bound = true;
}

void VulkanRenderProgram::setIndices(std::span<const uint32_t> indices) {
  device_->checkValidation("a previous call");
  indexCount_ = uint32_t(indices.size());
  maxIndex_ = 0;
  for (uint32_t i : indices) maxIndex_ = std::max(maxIndex_, i);
  if (indices.empty()) return;
  VkDeviceSize bytes = indices.size_bytes();
  if (bytes > indexBuffer_.size())
    indexBuffer_ = vk::Buffer(*device_, bytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, vk::Buffer::Access::Upload);
  std::memcpy(indexBuffer_.data(), indices.data(), bytes);
}

void VulkanRenderProgram::bindSampler(std::string_view path, const std::shared_ptr<const void>& texture,
                                      VkImageView view, VkSampler sampler) {
  bool found = false;
  for (uint32_t s = 0; s < stages_.size(); ++s) {
    const auto& samplers = stages_[s].module.reflection.samplers;
    for (size_t i = 0; i < samplers.size(); ++i) {
      if (samplers[i].path != path) continue;
      stages_[s].textures[i] = texture;
      pipelines_->bindTexture(s, samplers[i].binding, view, sampler);
      found = true;
    }
  }
  if (found) return;
  std::string names;
  for (const StageState& s : stages_)
    for (const Sampler& smp : s.module.reflection.samplers) names += (names.empty() ? "'" : ", '") + smp.path + "'";
  throw Error("unknown sampler '" + std::string(path) + "'; the samplers are " +
              (names.empty() ? std::string("none") : names));
}

void VulkanRenderProgram::setTexture(std::string_view path, const Image& image, Sampling sampling) {
  setTexture(path, std::vector<Image>{image}, sampling);
}

void VulkanRenderProgram::setTexture(std::string_view path, const std::vector<Image>& pictures, Sampling sampling) {
  device_->checkValidation("a previous call");
  const Sampler* named = nullptr;
  for (const StageState& s : stages_)
    for (const Sampler& smp : s.module.reflection.samplers)
      if (smp.path == path && !named) named = &smp;
  if (!named) bindSampler(path, nullptr, VK_NULL_HANDLE, VK_NULL_HANDLE);  // throws, naming the samplers
  std::shared_ptr<render::Texture> texture;
  try {
    // 2D pictures keep the path with mipmaps; the shape checks the count.
    if (pictures.empty()) throw Error("a texture needs at least one picture");
    // A cube from one picture: a cross or a strip of its six faces.
    std::vector<Image> cut;
    if (named->dim == SamplerDim::Cube && pictures.size() == 1) cut = render::cubeFaces(pictures[0]);
    const std::vector<Image>& given = cut.empty() ? pictures : cut;
    // A sampler2D given several pictures: its mipmap levels, level 0 first.
    const bool levels = named->dim == SamplerDim::Dim2D && !named->shadow && given.size() > 1;
    if (!levels) render::samplerShape(named->dim, given.size(), given[0].width(), given[0].height());
    // A depth-compare sampler's picture holds depths in its red channel.
    texture = levels          ? render::Texture::withLevels(*device_, api_, given, sampling)
              : named->shadow ? render::Texture::shadowMap(*device_, api_, pictures[0], sampling)
              : named->dim == SamplerDim::Dim2D || named->dim == SamplerDim::Rect
                  ? std::make_shared<render::Texture>(*device_, api_, pictures[0], sampling)
                  : std::make_shared<render::Texture>(*device_, api_, named->dim, given, sampling);
  } catch (const Error& e) {
    throw Error("sampler '" + std::string(path) + "': " + e.what());
  }
  bindSampler(path, texture, texture->view(), texture->sampler());
  device_->checkValidation("texture upload");
}

void VulkanRenderProgram::setTexture(std::string_view path, std::shared_ptr<RenderTarget> target, Sampling sampling) {
  device_->checkValidation("a previous call");
  auto* vkTarget = dynamic_cast<render::VulkanRenderTarget*>(target.get());
  if (!vkTarget) throw Error("sampler '" + std::string(path) + "': no render target given");
  if (&vkTarget->device() != device_.get())
    throw Error("sampler '" + std::string(path) + "': the render target belongs to another device");
  for (const StageState& s : stages_)
    for (const Sampler& smp : s.module.reflection.samplers)
      if (smp.path == path && ((smp.dim != SamplerDim::Dim2D && smp.dim != SamplerDim::Rect) || smp.shadow))
        throw Error("sampler '" + std::string(path) +
                    "': a render target is a 2D colour picture; this sampler is not a sampler2D or samplerRECT of colours");
  sampling.mipmaps = sampling.mipmaps && vkTarget->mipmapped();
  VkSampler sampler = samplers_.get(sampling);
  bindSampler(path, std::shared_ptr<const RenderTarget>(std::move(target)), vkTarget->image().view(), sampler);
}

void VulkanRenderProgram::checkReady(Primitive primitive, uint32_t count) const {
  if (count == 0) throw Error("draw of 0 vertices");
  const uint32_t needed = indexCount_ ? maxIndex_ + 1 : count;
  if (indexCount_ && count > indexCount_)
    throw Error("draw of " + std::to_string(count) + " indices; only " + std::to_string(indexCount_) + " are set");
  for (const InputSlot& s : slots_) {
    if (!s.bound) throw Error("varying input " + s.what + " is not bound (setInput)");
    if (s.vertices < needed)
      throw Error("varying input " + s.what + " has " + std::to_string(s.vertices) + " vertices; the draw reads " +
                  std::to_string(needed));
  }
  for (const StageState& st : stages_)
    for (size_t i = 0; i < st.textures.size(); ++i)
      if (!st.textures[i]) throw Error("sampler '" + st.module.reflection.samplers[i].path + "' has no texture (setTexture)");
  if (const Reflection* c = tessControlReflection()) {
    if (primitive != Primitive::Patches)
      throw Error(std::string("a program with tessellation stages is drawn with Primitive::Patches (of the control "
                              "program's ") + std::to_string(c->patchVertices) + " control points), not Primitive::" +
                  primitiveWord(primitive));
    if (count % c->patchVertices != 0)
      throw Error("draw of " + std::to_string(count) + " vertices: patches of " + std::to_string(c->patchVertices) +
                  " control points take a multiple of " + std::to_string(c->patchVertices));
    return;
  }
  if (primitive == Primitive::Patches)
    throw Error("Primitive::Patches feeds tessellation programs; this program has none");
  if (const Reflection* g = geometryReflection()) {
    const Primitive wanted = drawnPrimitive(g->inputPrimitive);
    if (primitive != wanted)
      throw Error(std::string("the geometry program reads ") + primitiveName(g->inputPrimitive) +
                  " primitives, so it is drawn with Primitive::" + primitiveWord(wanted) + ", not Primitive::" +
                  primitiveWord(primitive));
    bool size = false;
    for (const Varying& o : g->outputs) size = size || o.builtin == "PointSize";
    if (g->outputPrimitive == OutputPrimitive::Point && !size)
      throw Error("a geometry program that emits points must emit PSIZE (Vulkan has no default point size)");
    return;
  }
  if (primitive == Primitive::LinesAdjacency || primitive == Primitive::TrianglesAdjacency)
    throw Error(std::string("Primitive::") + primitiveWord(primitive) + " feeds a geometry program (LINE_ADJ or "
                "TRIANGLE_ADJ); this program has none");
  if (primitive == Primitive::Points) {
    bool size = false;
    for (const Varying& o : vertexReflection().outputs) size = size || o.builtin == "PointSize";
    if (!size) throw Error("drawing points needs a vertex program that writes PSIZE (Vulkan has no default point size)");
  }
}

void VulkanRenderProgram::resizeDepth(uint32_t width, uint32_t height) {
  if (!options_.depthTest || (depth_ && depth_.width() == width && depth_.height() == height)) return;
  depth_ = render::GpuImage(*device_, api_, render::kDepthStencilFormat, width, height,
                            VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                            VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT);
}

void VulkanRenderProgram::resizeTargets(uint32_t width, uint32_t height) {
  resizeDepth(width, height);
  if (color_ && color_.width() == width && color_.height() == height) return;
  color_ = render::GpuImage(*device_, api_, render::vulkanFormat(options_.color), width, height,
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                            VK_IMAGE_ASPECT_COLOR_BIT);
  VkDeviceSize texel = options_.color == ColorFormat::RGBA32F ? 16 : 4;
  readback_ = vk::Buffer(*device_, VkDeviceSize(width) * height * texel, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                         vk::Buffer::Access::Readback);
}

void VulkanRenderProgram::uploadUniforms() {
  for (StageState& s : stages_) {
    if (!s.uniforms.dirty()) continue;
    if (s.uniformBuffer) std::memcpy(s.uniformBuffer.data(), s.uniforms.bytes().data(), s.uniforms.bytes().size());
    for (size_t i = 0; i < s.bufferBuffers.size(); ++i)
      std::memcpy(s.bufferBuffers[i].data(), s.uniforms.bufferBytes(i).data(), s.uniforms.bufferBytes(i).size());
    s.uniforms.clearDirty();
  }
}

void VulkanRenderProgram::drawInto(RenderTarget& target, Primitive primitive, uint32_t count,
                                   std::array<float, 4> clear) {
  drawOn(target, primitive, count, clear, false);
}

void VulkanRenderProgram::drawOnto(RenderTarget& target, Primitive primitive, uint32_t count) {
  drawOn(target, primitive, count, {}, true);
}

void VulkanRenderProgram::drawOn(RenderTarget& target, Primitive primitive, uint32_t count,
                                 std::array<float, 4> clear, bool keep) {
  device_->checkValidation("a previous call");
  auto* vkTarget = dynamic_cast<render::VulkanRenderTarget*>(&target);
  if (!vkTarget || &vkTarget->device() != device_.get())
    throw Error("drawInto: the render target belongs to another device");
  if (target.format() != options_.color)
    throw Error("drawInto: the render target's format is not the program's colour format (RenderOptions::color)");
  for (const StageState& st : stages_)
    for (const auto& bound : st.textures)
      if (bound.get() == static_cast<const void*>(&target))
        throw Error("drawInto: the program samples the target it would draw into");
  checkReady(primitive, count);
  uploadUniforms();
  std::vector<VkBuffer> vertexBuffers;
  for (const InputSlot& s : slots_) vertexBuffers.push_back(s.buffer.handle());
  const render::GpuImage* depth = options_.depthTest ? &vkTarget->depthStencil() : nullptr;
  render::DrawTargets targets{&vkTarget->image(), depth, VK_NULL_HANDLE, clear, keep};
  const RenderState drawn = render::drawnState(state_, options_.blend);
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    vkTarget->beginDraw(cmd, keep);
    pipelines_->recordRendering(cmd, primitive, drawn, targets, vertexBuffers,
                                indexCount_ ? indexBuffer_.handle() : VK_NULL_HANDLE, count);
    vkTarget->endDraw(cmd);
  });
  device_->checkValidation("drawing");
}

Image VulkanRenderProgram::draw(Primitive primitive, uint32_t count, uint32_t width, uint32_t height,
                                std::array<float, 4> clear) {
  device_->checkValidation("a previous call");
  checkReady(primitive, count);
  resizeTargets(width, height);
  uploadUniforms();
  std::vector<VkBuffer> vertexBuffers;
  for (const InputSlot& s : slots_) vertexBuffers.push_back(s.buffer.handle());
  render::DrawTargets targets{&color_, options_.depthTest ? &depth_ : nullptr, readback_.handle(), clear};
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    pipelines_->record(cmd, primitive, render::drawnState(state_, options_.blend), targets, vertexBuffers,
                       indexCount_ ? indexBuffer_.handle() : VK_NULL_HANDLE, count);
  });
  device_->checkValidation("drawing");

  Image image(width, height);
  const size_t n = size_t(width) * height * 4;
  if (options_.color == ColorFormat::RGBA32F) {
    std::memcpy(image.data().data(), readback_.data(), n * sizeof(float));
  } else {
    const auto* bytes = reinterpret_cast<const uint8_t*>(readback_.data());
    for (size_t i = 0; i < n; ++i) image.data()[i] = bytes[i] / 255.0f;
  }
  return image;
}

}  // namespace

std::shared_ptr<RenderProgram> RenderProgram::fromCompiled(std::shared_ptr<Device> device, CompileResult vertex,
                                                           CompileResult fragment, RenderOptions options) {
  auto vkDevice = std::dynamic_pointer_cast<vk::VulkanDevice>(device);
  if (!vkDevice) throw Error("internal error: the device is not a cgvk Vulkan device");
  RenderStages stages;
  stages.vertex = std::move(vertex);
  stages.fragment = std::move(fragment);
  return std::make_shared<VulkanRenderProgram>(std::move(vkDevice), std::move(stages), std::move(options));
}

std::shared_ptr<RenderProgram> RenderProgram::fromCompiled(std::shared_ptr<Device> device, CompileResult vertex,
                                                           CompileResult geometry, CompileResult fragment,
                                                           RenderOptions options) {
  auto vkDevice = std::dynamic_pointer_cast<vk::VulkanDevice>(device);
  if (!vkDevice) throw Error("internal error: the device is not a cgvk Vulkan device");
  if (geometry.spirv.empty()) throw Error("the geometry program has no SPIR-V module");
  RenderStages stages;
  stages.vertex = std::move(vertex);
  stages.geometry = std::move(geometry);
  stages.fragment = std::move(fragment);
  return std::make_shared<VulkanRenderProgram>(std::move(vkDevice), std::move(stages), std::move(options));
}

std::shared_ptr<RenderProgram> RenderProgram::fromCompiled(std::shared_ptr<Device> device, RenderStages stages,
                                                           RenderOptions options) {
  auto vkDevice = std::dynamic_pointer_cast<vk::VulkanDevice>(device);
  if (!vkDevice) throw Error("internal error: the device is not a cgvk Vulkan device");
  return std::make_shared<VulkanRenderProgram>(std::move(vkDevice), std::move(stages), std::move(options));
}

namespace {

// One stage of fromFiles: the file compiled with the stage's options, or a
// CompileError naming the stage and the file.
CompileResult compileStage(const std::string& path, const std::string& entry, Stage stage, CompileOptions o) {
  o.entry = entry;
  o.stage = stage;
  if (stage == Stage::Vertex) o.vertexMode = VertexOutputMode::Graphics;
  CompileResult r = compileFile(path, o);
  if (!r.ok())
    throw CompileError(std::string("cannot compile ") + stageName(stage) + " program '" + path + "'", r.diagnostics);
  return r;
}

}  // namespace

std::shared_ptr<RenderProgram> RenderProgram::fromFiles(std::shared_ptr<Device> device, const std::string& vertexPath,
                                                        const std::string& vertexEntry,
                                                        const std::string& fragmentPath,
                                                        const std::string& fragmentEntry, RenderOptions options) {
  CompileResult v = compileStage(vertexPath, vertexEntry, Stage::Vertex, options.vertex);
  CompileResult f = compileStage(fragmentPath, fragmentEntry, Stage::Fragment, options.fragment);
  return fromCompiled(std::move(device), std::move(v), std::move(f), std::move(options));
}

std::shared_ptr<RenderProgram> RenderProgram::fromFiles(std::shared_ptr<Device> device, const std::string& vertexPath,
                                                        const std::string& vertexEntry, const std::string& geometryPath,
                                                        const std::string& geometryEntry,
                                                        const std::string& fragmentPath,
                                                        const std::string& fragmentEntry, RenderOptions options) {
  CompileResult v = compileStage(vertexPath, vertexEntry, Stage::Vertex, options.vertex);
  CompileResult g = compileStage(geometryPath, geometryEntry, Stage::Geometry, options.geometry);
  CompileResult f = compileStage(fragmentPath, fragmentEntry, Stage::Fragment, options.fragment);
  return fromCompiled(std::move(device), std::move(v), std::move(g), std::move(f), std::move(options));
}

std::shared_ptr<RenderProgram> RenderProgram::fromFiles(std::shared_ptr<Device> device, const RenderFiles& files,
                                                        RenderOptions options) {
  RenderStages stages;
  auto compileIf = [](const StageFile& f, Stage stage, const CompileOptions& o) {
    return f.path.empty() ? CompileResult{} : compileStage(f.path, f.entry, stage, o);
  };
  if (files.vertex.path.empty() || files.fragment.path.empty())
    throw Error("RenderProgram::fromFiles: a vertex and a fragment program are needed");
  stages.vertex = compileIf(files.vertex, Stage::Vertex, options.vertex);
  stages.tessControl = compileIf(files.tessControl, Stage::TessControl, options.tessControl);
  stages.tessEval = compileIf(files.tessEval, Stage::TessEval, options.tessEval);
  stages.geometry = compileIf(files.geometry, Stage::Geometry, options.geometry);
  stages.fragment = compileIf(files.fragment, Stage::Fragment, options.fragment);
  return fromCompiled(std::move(device), std::move(stages), std::move(options));
}

}  // namespace cgvk
