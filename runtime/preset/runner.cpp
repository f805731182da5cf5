// Running a preset; see runner.h.
#include "preset/runner.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "preset/passes.h"
#include "preset/stock.h"

namespace cgvk::preset {
namespace {

// The quad: corners (0,0), (1,0), (0,1), (1,1) as two triangles.
const std::vector<uint32_t> kQuadIndices = {0, 1, 2, 2, 1, 3};
// Vertex y = 1 (clip y = +1, the image's top row) meets texture v = 0 (the
// top row of every texture), so images stay upright through every pass, as
// RetroArch's flipped vertex set does for frames stored top row first.
const std::vector<float> kPositions = {0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 1, 1, 1, 0, 1};
const std::vector<float> kTexCoords = {0, 1, 1, 1, 0, 0, 1, 0};
const std::vector<float> kWhite = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
const std::vector<float> kUnbound = {0, 0, 0, 0};  // one component: the rest read (0, 0, 1)
// mul(modelViewProj, position) for position (x, y, 0, 1) is (2x - 1, 2y - 1, 0, 1):
// RetroArch's ortho(0, 1, 0, 1, -1, 1), row by row.
const std::vector<float> kModelViewProj = {2, 0, 0, -1, 0, 2, 0, -1, 0, 0, -1, 0, 0, 0, 0, 1};

// Sets a uniform to `values`, fitted to its leaf's size and kind.
void setUniform(RenderProgram& program, const UniformMember& m, std::vector<float> values) {
  values.resize(m.type.components() * std::max(m.arraySize, 1u), 0.0f);
  if (m.type.scalar == ScalarKind::Float || m.type.scalar == ScalarKind::Half || m.type.scalar == ScalarKind::Fixed) {
    program.setUniform(m.path, std::span<const float>(values));
  } else {
    std::vector<int32_t> ints(values.begin(), values.end());
    program.setUniform(m.path, std::span<const int32_t>(ints));
  }
}

// The first `components` of each vertex's `from` values (`from` per vertex).
std::vector<float> narrowed(const std::vector<float>& data, uint32_t from, uint32_t components) {
  if (components >= from) return data;
  std::vector<float> out;
  for (size_t v = 0; v < data.size() / from; ++v)
    out.insert(out.end(), data.begin() + long(v * from), data.begin() + long(v * from + components));
  return out;
}

void setInput(RenderProgram& program, const InputBinding& in, const std::vector<float>& data, uint32_t components) {
  const uint32_t n = std::min(components, in.components);
  program.setInput(in.name, narrowed(data, components, n), n);
}

}  // namespace

struct PresetRunner::CompiledPass {
  std::shared_ptr<RenderProgram> program;
  PassBindings bindings;
  uint32_t frameCountMod = 0;
};

// One frame's textures and sizes.
struct PresetRunner::Frame {
  const Plan* plan = nullptr;
  uint32_t frameCount = 0;
  std::shared_ptr<RenderTarget> original;
  std::vector<std::shared_ptr<RenderTarget>> history;  // PREV, PREV1, ...: the original or black
  std::vector<std::shared_ptr<RenderTarget>> outputs;  // by pass, then the viewport for the final blit
};

PresetRunner::PresetRunner(std::shared_ptr<Device> device, Preset preset)
    : device_(std::move(device)), preset_(std::move(preset)) {
  std::vector<PassSource> sources = readPassSources(preset_, parameters_, warnings_);
  const std::vector<std::string> aliases = passAliases(preset_), lookups = lookupNames(preset_);
  // The stock pass of the final blit comes last, reading the last pass's output.
  sources.push_back({std::string(kStockSource), "stock.cg"});
  for (uint32_t i = 0; i < sources.size(); ++i) {
    const bool stock = i == preset_.passes.size();
    CompileResult v = compilePass(sources[i], Stage::Vertex, i, aliases);
    CompileResult f = compilePass(sources[i], Stage::Fragment, i, aliases);
    auto pass = std::make_unique<CompiledPass>();
    try {
      pass->bindings = bindPass(v.reflection, f.reflection, i, aliases, lookups, parameters_);
    } catch (const Error& e) {
      throw PresetError(sources[i].path, 0, e.what());
    }
    for (std::string& w : pass->bindings.warnings) warnings_.push_back(sources[i].path + ": " + w);
    RenderOptions o;
    o.color = stock ? ColorFormat::RGBA8 : outputFormat(preset_, i);
    o.depthTest = false;
    pass->program = RenderProgram::fromCompiled(device_, std::move(v), std::move(f), o);
    pass->program->setIndices(kQuadIndices);
    if (!stock) pass->frameCountMod = preset_.passes[i].frameCountMod;
    passes_.push_back(std::move(pass));
  }

  for (const LookupTexture& t : preset_.textures) {
    Image image;
    try {
      image = Image::load(t.path);
    } catch (const Error& e) {
      throw PresetError(preset_.file, t.line, "lookup texture '" + t.name + "': " + e.what());
    }
    lookups_.push_back(RenderTarget::fromImage(device_, image, ColorFormat::RGBA8, t.mipmap));
    lookupSampling_.push_back({t.linear ? Filter::Linear : Filter::Nearest, t.wrap, t.mipmap});
  }
}

PresetRunner::~PresetRunner() = default;

namespace {

// The quad's coordinates for a picture of `used` pixels in a texture of
// `texture`: u from 0 to used / texture, v from 0 (the top row) down to
// used / texture; the whole texture when the two agree.
std::vector<float> texCoordsIn(Size used, Size texture) {
  const float u = float(used.width) / float(texture.width), v = float(used.height) / float(texture.height);
  std::vector<float> out = kTexCoords;
  for (size_t i = 0; i < out.size(); i += 2) {
    out[i] *= u;
    out[i + 1] *= v;
  }
  return out;
}

// The quad's corners for drawing into the top-left `used` pixels of a
// `texture`-sized target (its top rows: clip y = +1 is the top row).
std::vector<float> positionsIn(Size used, Size texture) {
  const float x = float(used.width) / float(texture.width), y = float(used.height) / float(texture.height);
  std::vector<float> out = kPositions;
  for (size_t i = 0; i < out.size(); i += 4) {
    out[i] *= x;
    out[i + 1] = 1.0f - (1.0f - out[i + 1]) * y;
  }
  return out;
}

// `image` in the top-left corner of a `texture`-sized one, the rest
// transparent black; `image` itself when the sizes agree.
Image inTopLeftCorner(const Image& image, Size texture) {
  if (texture.width == image.width() && texture.height == image.height()) return image;
  Image out(texture.width, texture.height);
  for (uint32_t y = 0; y < image.height(); ++y)
    for (uint32_t x = 0; x < image.width(); ++x) out.setPixel(x, y, image.pixel(x, y));
  return out;
}

}  // namespace

void PresetRunner::drawPass(const CompiledPass& pass, uint32_t index, const Frame& frame) {
  const Plan& plan = *frame.plan;
  RenderProgram& program = *pass.program;
  const Size source = index == 0 ? plan.input : plan.passes[index - 1].size;
  const Size sourceTexture = index == 0 ? plan.inputTexture : plan.passes[index - 1].texture;
  const Size output = index < plan.passes.size() ? plan.passes[index].size : plan.viewport;
  const Size outputTexture = index < plan.passes.size() ? plan.passes[index].texture : plan.viewport;
  auto sizeOf = [&](const TextureRef& t) {
    return t.kind == TextureRef::Kind::PassOutput ? plan.passes[t.index].size : plan.input;
  };
  auto textureSizeOf = [&](const TextureRef& t) {
    return t.kind == TextureRef::Kind::PassOutput ? plan.passes[t.index].texture : plan.inputTexture;
  };
  auto targetOf = [&](const TextureRef& t) {
    if (t.kind == TextureRef::Kind::Original) return frame.original;
    if (t.kind == TextureRef::Kind::Previous) return frame.history[t.index];
    return frame.outputs[t.index];
  };
  auto samplingOf = [&](const TextureRef& t) {
    return t.kind == TextureRef::Kind::PassOutput ? plan.passes[t.index].sampling : plan.originalSampling;
  };

  using UW = UniformBinding::What;
  auto valueOf = [&](const UniformBinding& u) -> std::vector<float> {
    Size s = u.ofPass ? source : sizeOf(u.texture);
    if (u.what == UW::OutputSize && u.ofPass) s = output;
    // Textures are as large as their pictures, or RetroArch's GL textures.
    if (u.what == UW::TextureSize) s = u.ofPass ? sourceTexture : textureSizeOf(u.texture);
    switch (u.what) {
      case UW::VideoSize:
      case UW::TextureSize:
      case UW::OutputSize: return {float(s.width), float(s.height)};
      case UW::FrameCount: return {float(pass.frameCountMod ? frame.frameCount % pass.frameCountMod : frame.frameCount)};
      case UW::FrameDirection: return {1.0f};
      case UW::ModelViewProj: return kModelViewProj;
      case UW::Parameter: return {parameters_[u.index].value};
    }
    return {};
  };
  for (const UniformBinding& u : pass.bindings.uniforms) setUniform(program, u.member, valueOf(u));
  for (const SamplerBinding& b : pass.bindings.samplers) {
    switch (b.what) {
      case SamplerBinding::What::Source:
        if (index == 0) program.setTexture(b.path, frame.original, plan.originalSampling);
        else program.setTexture(b.path, frame.outputs[index - 1], plan.passes[index - 1].sampling);
        break;
      case SamplerBinding::What::Texture: program.setTexture(b.path, targetOf(b.texture), samplingOf(b.texture)); break;
      case SamplerBinding::What::Lookup: program.setTexture(b.path, lookups_[b.lookup], lookupSampling_[b.lookup]); break;
    }
  }
  using IW = InputBinding::What;
  for (const InputBinding& in : pass.bindings.inputs) {
    switch (in.what) {
      case IW::Position: setInput(program, in, positionsIn(output, outputTexture), 4); break;
      case IW::TexCoord:
        setInput(program, in,
                 in.value.ofPass ? texCoordsIn(source, sourceTexture)
                                 : texCoordsIn(sizeOf(in.value.texture), textureSizeOf(in.value.texture)),
                 2);
        break;
      case IW::LutTexCoord: setInput(program, in, kTexCoords, 2); break;
      case IW::Color: setInput(program, in, kWhite, 4); break;
      case IW::Unbound: setInput(program, in, kUnbound, 1); break;
      case IW::Constant: {
        std::vector<float> one = valueOf(in.value), all;
        one.resize(in.components, 0.0f);
        for (size_t v = 0; v < kPositions.size() / 4; ++v) all.insert(all.end(), one.begin(), one.end());
        setInput(program, in, all, in.components);
        break;
      }
    }
  }
  program.drawInto(*frame.outputs[index], Primitive::Triangles, uint32_t(kQuadIndices.size()));
}

Image PresetRunner::run(const Image& input, const RunOptions& options) {
  const Plan plan = planPasses(preset_, {input.width(), input.height()}, options.viewport, options.glTextures);
  Frame frame;
  frame.plan = &plan;
  frame.original = RenderTarget::fromImage(device_, inTopLeftCorner(input, plan.inputTexture), ColorFormat::RGBA8,
                                           plan.originalMipmaps);
  std::shared_ptr<RenderTarget> black = RenderTarget::create(device_, plan.inputTexture.width, plan.inputTexture.height,
                                                             ColorFormat::RGBA8, plan.originalMipmaps);
  for (uint32_t i = 0; i < plan.passes.size(); ++i)
    frame.outputs.push_back(RenderTarget::create(device_, plan.passes[i].texture.width, plan.passes[i].texture.height,
                                                 plan.passes[i].format, plan.passes[i].mipmaps));
  if (plan.finalBlit)
    frame.outputs.push_back(RenderTarget::create(device_, plan.viewport.width, plan.viewport.height));
  for (uint32_t f = 0; f < std::max(options.frames, 1u); ++f) {
    frame.frameCount = options.firstFrame + f;
    // The input does not change, so PREVn holds it once n + 1 frames have passed.
    frame.history.clear();
    for (uint32_t k = 0; k < kHistoryFrames; ++k) frame.history.push_back(f > k ? frame.original : black);
    for (uint32_t i = 0; i < plan.passes.size(); ++i) drawPass(*passes_[i], i, frame);
    if (plan.finalBlit) drawPass(*passes_.back(), uint32_t(plan.passes.size()), frame);
  }
  Image out = frame.outputs.back()->read();
  for (size_t i = 3; i < out.data().size(); i += 4) out.data()[i] = 1.0f;
  return out;
}

}  // namespace cgvk::preset
