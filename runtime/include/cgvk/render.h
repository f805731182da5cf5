// Rendering with a vertex+fragment pair of Cg programs (or a vertex,
// geometry and fragment triple), offscreen.
//
//   auto device = cgvk::Device::create();
//   auto prog = cgvk::RenderProgram::fromFiles(device, "litKeyFrame.cg", "C6E4v_litKeyFrame",
//                                              "textured.cg", "texturedColor");
//   prog->setUniform("keyFrameBlend", {0.25f});
//   prog->setInput("POSITION", positionsA, 3);
//   prog->setTexture("decal", cgvk::Image::load("skin.bmp"));
//   prog->setIndices(indices);
//   cgvk::Image picture = prog->draw(cgvk::Primitive::Triangles, indexCount, 256, 256);
//   picture.savePng("frame.png");
//
// By default the picture is what OpenGL would show for the same programs
// (docs/samples.md, "Conventions"): clip-space y = +1 is the image's top
// row and clip z from -w to w maps to depth 0..1. Errors throw cgvk::Error.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/runtime.h"

namespace cgvk {

// An RGBA picture, top row first, 4 floats per pixel (0..1 for 8-bit
// sources and targets; float targets keep whatever the program wrote).
class Image {
 public:
  Image() = default;
  Image(uint32_t width, uint32_t height, std::array<float, 4> fill = {0, 0, 0, 0});

  // Reads a PNG or BMP file (any bit depth stb_image reads; grey and RGB
  // gain alpha 1). Throws cgvk::Error naming the file.
  static Image load(const std::string& path);

  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  std::array<float, 4> pixel(uint32_t x, uint32_t y) const;
  void setPixel(uint32_t x, uint32_t y, std::array<float, 4> rgba);
  // The pixel as 8-bit values, rounded as a UNORM8 target stores them.
  std::array<uint8_t, 4> pixel8(uint32_t x, uint32_t y) const;
  // Copies `src` with its top-left corner at (x, y), clipped to this image.
  void blit(const Image& src, uint32_t x, uint32_t y);
  std::vector<float>& data() { return rgba_; }
  const std::vector<float>& data() const { return rgba_; }

  // Writes an 8-bit RGBA PNG (values clamped to 0..1).
  void savePng(const std::string& path) const;

 private:
  uint32_t width_ = 0, height_ = 0;
  std::vector<float> rgba_;
};

// Writes `frames` (all the same size) as an animated PNG that loops
// forever, each frame shown for `delayMs`. Viewers without APNG support
// show the first frame.
void saveAnimatedPng(const std::string& path, const std::vector<Image>& frames, uint32_t delayMs);

// The adjacency lists feed a geometry program that reads LINE_ADJ or
// TRIANGLE_ADJ (4 or 6 vertices a primitive); they draw nothing without one.
// Patches: lists of a tessellation control program's PATCH_n control points.
enum class Primitive : uint8_t { Triangles, Points, Lines, LinesAdjacency, TrianglesAdjacency, Patches };
// RGBA8: 8-bit UNORM; RGBA32F: 32-bit float; SRGBA8: 8-bit sRGB-encoded
// (drawing encodes linear values, sampling decodes them).
enum class ColorFormat : uint8_t { RGBA8, RGBA32F, SRGBA8 };

// How a program samples a texture. The default is what setTexture always
// did: linear filtering, repeat wrapping, no mipmaps. ClampToBorder reads
// transparent black (OpenGL's default border colour) outside 0..1.
enum class Filter : uint8_t { Linear, Nearest };
enum class Wrap : uint8_t { Repeat, ClampToEdge, ClampToBorder, MirroredRepeat };
// The colour ClampToBorder reads: Vulkan's three fixed ones.
enum class Border : uint8_t { TransparentBlack, OpaqueBlack, OpaqueWhite };
struct Sampling {
  Filter filter = Filter::Linear;
  Wrap wrap = Wrap::Repeat;
  // Filter between mipmap levels too (trilinear, or nearest level with
  // Filter::Nearest): a 2D texture from a picture gets its levels generated
  // (successive linear halvings); a render target has them only when made
  // with mipmaps. Other kinds of texture have one level.
  bool mipmaps = false;
  Border border = Border::TransparentBlack;
  // Where set, the magnification filter, and the wrap modes of the second
  // and third coordinates, apart from `filter` and `wrap` (a CgFX
  // sampler_state's MagFilter, AddressV and AddressW).
  std::optional<Filter> magnify{};
  std::optional<Wrap> wrapV{}, wrapW{};
};

// A colour image kept on the device: programs draw into it
// (RenderProgram::drawInto) and sample it (RenderProgram::setTexture), so
// the passes of a multi-pass effect never go through the host. With
// mipmaps, every draw regenerates the levels below the first (box filter).
class RenderTarget {
 public:
  // Cleared to transparent black.
  static std::shared_ptr<RenderTarget> create(std::shared_ptr<Device> device, uint32_t width, uint32_t height,
                                              ColorFormat format = ColorFormat::RGBA8, bool mipmaps = false);
  // Holding `image`, stored in `format` (8-bit formats round as
  // Image::pixel8 does).
  static std::shared_ptr<RenderTarget> fromImage(std::shared_ptr<Device> device, const Image& image,
                                                 ColorFormat format = ColorFormat::RGBA8, bool mipmaps = false);
  virtual ~RenderTarget() = default;
  virtual uint32_t width() const = 0;
  virtual uint32_t height() const = 0;
  virtual ColorFormat format() const = 0;
  virtual bool mipmapped() const = 0;
  // Reads the first level back (8-bit formats as 0..1, sRGB as stored).
  virtual Image read() const = 0;
};
// OpenGL: y = +1 at the top row, z in -w..w. Vulkan: y = +1 at the bottom
// row, z in 0..w, the module left as compiled.
enum class ClipConvention : uint8_t { OpenGL, Vulkan };
enum class Blend : uint8_t { None, Alpha, Additive };

// The fixed-function state of a draw, in OpenGL's terms (a CgFX pass's
// render state, docs/effects.md): each field becomes the Vulkan pipeline
// field named beside it, and every distinct state gets a pipeline of its
// own. The enumerators follow Vulkan's orders (VkCompareOp, VkBlendFactor,
// VkBlendOp, VkStencilOp).
enum class CompareOp : uint8_t { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class BlendFactor : uint8_t {
  Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha, DstAlpha,
  OneMinusDstAlpha, ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha, SrcAlphaSaturate
};
enum class BlendOp : uint8_t { Add, Subtract, ReverseSubtract, Min, Max };
enum class StencilOp : uint8_t { Keep, Zero, Replace, IncrementClamp, DecrementClamp, Invert, IncrementWrap, DecrementWrap };
// Faces as the picture shows them: with ClipConvention::OpenGL the winding
// is OpenGL's, so CullMode::Back culls what glCullFace(GL_BACK) culls.
enum class CullMode : uint8_t { None, Front, Back, FrontAndBack };
enum class FrontFace : uint8_t { CounterClockwise, Clockwise };
// Line and Point need the device's fillModeNonSolid feature.
enum class PolygonMode : uint8_t { Fill, Line, Point };
struct StencilFace {                      // VkStencilOpState
  CompareOp compare = CompareOp::Always;  // compareOp
  StencilOp fail = StencilOp::Keep, depthFail = StencilOp::Keep, pass = StencilOp::Keep;
  uint32_t reference = 0, compareMask = 0xFF, writeMask = 0xFF;
  auto operator<=>(const StencilFace&) const = default;
};
struct RenderState {
  // VkPipelineDepthStencilStateCreateInfo; a target without depth
  // (RenderOptions::depthTest false) leaves depth and stencil off whatever
  // these say. The stencil values are 8 bits.
  bool depthTest = true;                    // depthTestEnable
  CompareOp depthCompare = CompareOp::Less;  // depthCompareOp
  bool depthWrite = true;                   // depthWriteEnable
  bool stencilTest = false;                 // stencilTestEnable
  StencilFace front, back;                  // front, back
  // VkPipelineColorBlendAttachmentState and blendConstants.
  bool blend = false;
  BlendFactor srcColor = BlendFactor::One, dstColor = BlendFactor::Zero;
  BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
  BlendOp colorOp = BlendOp::Add, alphaOp = BlendOp::Add;
  std::array<float, 4> blendConstant{0, 0, 0, 0};
  std::array<bool, 4> colorWrite{true, true, true, true};  // colorWriteMask: R, G, B, A
  // VkPipelineRasterizationStateCreateInfo. A width other than 1 needs the
  // device's wideLines feature.
  CullMode cull = CullMode::None;
  FrontFace frontFace = FrontFace::CounterClockwise;
  PolygonMode polygon = PolygonMode::Fill;
  float lineWidth = 1.0f;
  bool depthBias = false;                  // depthBiasEnable, as glPolygonOffset(slope, constant)
  float depthBiasSlope = 0, depthBiasConstant = 0;
  // OpenGL's initial state: what glEnable/glDepthFunc/... give before any
  // call (depth test off), the state a CgFX pass starts from.
  static RenderState openGL() {
    RenderState s;
    s.depthTest = false;
    return s;
  }
  auto operator<=>(const RenderState&) const = default;
};

struct RenderOptions {
  CompileOptions vertex;    // entry and stage are set by fromFiles/fromSource
  CompileOptions fragment;
  ColorFormat color = ColorFormat::RGBA8;
  bool depthTest = true;    // a D32 depth target, cleared to 1, LESS
  ClipConvention convention = ClipConvention::OpenGL;
  Blend blend = Blend::None;
  CompileOptions geometry;  // a triple's geometry program (last, to keep the members' order above)
  CompileOptions tessControl, tessEval;  // the tessellation programs of RenderFiles
  // The state draws start with (RenderProgram::setRenderState changes it).
  // The default is the one above: depth test LESS, no blending. A `blend`
  // other than None replaces its blending (and turns depth writes off).
  RenderState state;
};

// The programs of a render set: a vertex and a fragment program, and
// between them any of a tessellation control and evaluation pair and a
// geometry program (each absent where its module is empty).
struct RenderStages {
  CompileResult vertex, tessControl, tessEval, geometry, fragment;
};
// Their files and entries (an empty path: no such stage), compiled with
// RenderOptions' options of each stage.
struct StageFile {
  std::string path, entry;
};
struct RenderFiles {
  StageFile vertex, tessControl, tessEval, geometry, fragment;
};

// A linked vertex+fragment pair with its pipelines, uniforms, inputs and
// textures. Not thread-safe: use one per thread.
class RenderProgram {
 public:
  static std::shared_ptr<RenderProgram> fromFiles(std::shared_ptr<Device> device, const std::string& vertexPath,
                                                  const std::string& vertexEntry, const std::string& fragmentPath,
                                                  const std::string& fragmentEntry, RenderOptions options = {});
  // From modules compiled separately: the vertex one with
  // VertexOutputMode::Graphics, the fragment one with Stage::Fragment.
  // Their varyings must link by location (every fragment input needs a
  // vertex output at its semantic's location), else an Error names the
  // semantic.
  static std::shared_ptr<RenderProgram> fromCompiled(std::shared_ptr<Device> device, CompileResult vertex,
                                                     CompileResult fragment, RenderOptions options = {});
  // A vertex, geometry and fragment triple: the geometry program (compiled
  // with Stage::Geometry) reads the vertex outputs as its AttribArray inputs
  // and its emitted vertices are rasterized. Its inputs link to the vertex
  // outputs and the fragment inputs to its outputs as above; draws take the
  // Primitive of its input primitive (POINT: Points, LINE: Lines, LINE_ADJ:
  // LinesAdjacency, TRIANGLE: Triangles, TRIANGLE_ADJ: TrianglesAdjacency).
  // Needs the device's geometryShader feature. Its uniforms and samplers
  // are set as the other programs' (setUniform, setTexture,
  // setBuffer(Stage::Geometry, ...)).
  static std::shared_ptr<RenderProgram> fromFiles(std::shared_ptr<Device> device, const std::string& vertexPath,
                                                  const std::string& vertexEntry, const std::string& geometryPath,
                                                  const std::string& geometryEntry, const std::string& fragmentPath,
                                                  const std::string& fragmentEntry, RenderOptions options = {});
  static std::shared_ptr<RenderProgram> fromCompiled(std::shared_ptr<Device> device, CompileResult vertex,
                                                     CompileResult geometry, CompileResult fragment,
                                                     RenderOptions options = {});
  // Any set of stages (RenderStages), tessellation included: the control
  // program (Stage::TessControl) reads the vertex outputs as its
  // AttribArray inputs, the evaluation program (Stage::TessEval) reads the
  // control points it writes (its PATCH_n must be their number) and its
  // PATCHn values, and the stage after it (geometry or fragment) links to
  // its outputs. Draws take Primitive::Patches of the control program's
  // PATCH_n vertices each. Needs the device's tessellationShader feature
  // (geometryShader for a geometry stage); each stage's uniforms and
  // samplers are set as the others' (setBuffer(Stage::TessControl, ...)).
  // The stages after the fragment program take descriptor sets 2 and up in
  // the order geometry, tessellation control, tessellation evaluation.
  static std::shared_ptr<RenderProgram> fromCompiled(std::shared_ptr<Device> device, RenderStages stages,
                                                     RenderOptions options = {});
  static std::shared_ptr<RenderProgram> fromFiles(std::shared_ptr<Device> device, const RenderFiles& files,
                                                  RenderOptions options = {});
  virtual ~RenderProgram() = default;

  virtual const Reflection& vertexReflection() const = 0;
  virtual const Reflection& fragmentReflection() const = 0;
  // The geometry program's, or null for a pair.
  virtual const Reflection* geometryReflection() const = 0;
  // The tessellation programs', or null without them.
  virtual const Reflection* tessControlReflection() const = 0;
  virtual const Reflection* tessEvalReflection() const = 0;

  // Sets a uniform in whichever programs declare `path` (all that do);
  // paths and value order as VertexProgram::setUniform.
  virtual void setUniform(std::string_view path, std::span<const float> values) = 0;
  virtual void setUniform(std::string_view path, std::span<const int32_t> values) = 0;
  virtual void setUniform(std::string_view path, std::span<const uint32_t> values) = 0;  // uint above 2^31 - 1
  // Sets the bytes of Cg buffer `index` (BUFFER[n], a named uniform block:
  // Reflection::buffers) of one stage's program, as the Cg runtime's
  // cgSetProgramBuffer gives them: the buffer's layout (every scalar, vector
  // and matrix row a 16-byte register), at least the buffer's size (more is
  // left unread). Throws for an index the program has no buffer at.
  virtual void setBuffer(Stage stage, uint32_t index, std::span<const std::byte> bytes) = 0;
  void setUniform(std::string_view path, std::initializer_list<float> values) {
    setUniform(path, std::span<const float>(values.begin(), values.size()));
  }
  // Binds a vertex input by semantic or parameter name, as
  // VertexProgram::setInput; missing components read (0, 0, 0, 1).
  virtual void setInput(std::string_view semanticOrName, std::span<const float> data, uint32_t componentsPerVertex) = 0;
  // An int or uint input (BLENDINDICES, int ATTRn) takes integers; float
  // data for one must hold whole numbers, and integers may feed a float
  // input. Missing components read (0, 0, 0, 1).
  virtual void setInput(std::string_view semanticOrName, std::span<const int32_t> data,
                        uint32_t componentsPerVertex) = 0;
  virtual void setInput(std::string_view semanticOrName, std::span<const uint32_t> data,
                        uint32_t componentsPerVertex) = 0;
  // Draws indexed from now on (an empty span goes back to non-indexed).
  virtual void setIndices(std::span<const uint32_t> indices) = 0;
  // Binds a sampler of either program to a copy of `image`, sampled with
  // linear filtering and repeat wrapping unless `sampling` says otherwise:
  // a sampler2D or samplerRECT, or a sampler1D given one row.
  void setTexture(std::string_view samplerPath, const Image& image) { setTexture(samplerPath, image, Sampling{}); }
  virtual void setTexture(std::string_view samplerPath, const Image& image, Sampling sampling) = 0;
  // Binds a sampler of any dimension to pictures of one size: a sampler3D's
  // slices (the first at r = 0), a samplerCUBE's six faces in OpenGL's order
  // (+X, -X, +Y, -Y, +Z, -Z; each face's top row first, as OpenGL uploads
  // them) or one picture of them all (a cross or a strip: render/cube_faces.h),
  // an array's layers, or the one picture of the others. Several pictures
  // for a sampler2D are its mipmap levels, level 0 first, each half the one
  // before. A shadow (depth-compare) sampler's picture holds depths in its
  // red channel.
  virtual void setTexture(std::string_view samplerPath, const std::vector<Image>& pictures, Sampling sampling) = 0;
  // Binds a sampler to a target (kept alive while bound), as it is when
  // drawn: later draws into the target show in this program's next draw.
  virtual void setTexture(std::string_view samplerPath, std::shared_ptr<RenderTarget> target,
                          Sampling sampling = {}) = 0;

  // Draws `count` vertices (or indices, after setIndices) into a fresh
  // width x height target cleared to `clear`, and reads it back.
  virtual Image draw(Primitive primitive, uint32_t count, uint32_t width, uint32_t height,
                     std::array<float, 4> clear = {0, 0, 0, 0}) = 0;
  // Draws into `target` (cleared to `clear`), which stays on the device.
  // Its format must be RenderOptions::color, and the program must not
  // sample it.
  virtual void drawInto(RenderTarget& target, Primitive primitive, uint32_t count,
                        std::array<float, 4> clear = {0, 0, 0, 0}) = 0;
  // Draws onto what `target` holds: its colour, and the depth and stencil
  // values of the draws into and onto it since its last drawInto (a target
  // keeps one depth/stencil image for all programs that draw on it), so
  // the passes of a multi-pass effect accumulate. A target never drawn
  // into has depth 1 and stencil 0.
  virtual void drawOnto(RenderTarget& target, Primitive primitive, uint32_t count) = 0;
  // The render state of the draws from now on.
  virtual void setRenderState(const RenderState& state) = 0;
  virtual const RenderState& renderState() const = 0;

  virtual std::shared_ptr<Device> device() const = 0;
};

}  // namespace cgvk
