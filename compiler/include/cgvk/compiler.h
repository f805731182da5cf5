// The cgvk compiler: Cg source in, validated SPIR-V and its reflection out.
//
//   cgvk::CompileOptions opts;
//   opts.entry = "C6E3v_keyFrame";
//   cgvk::CompileResult r = cgvk::compile(source, "keyframe.cg", opts);
//   if (!r.ok()) std::cerr << cgvk::renderDiagnostics(r.diagnostics, cgvk::DiagnosticFormat::Cgc);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/diagnostics.h"
#include "cgvk/reflection.h"

namespace cgvk {

// How a vertex program's entry point is wrapped.
enum class VertexOutputMode : uint8_t {
  Graphics,           // a vertex shader: inputs at attribute locations, outputs as varyings
  TransformFeedback,  // the same, with every output captured by transform feedback
  Compute,            // a compute shader: inputs and outputs in storage buffers
};

struct Define {
  std::string name;
  std::string value = "1";
  bool undefine = false;  // -UNAME
};

struct CompileOptions {
  std::string entry = "main";
  Stage stage = Stage::Vertex;
  std::vector<Define> defines;
  std::vector<std::string> includeDirs;
  int optimizationLevel = 1;  // 0: as emitted; 1..3: spirv-opt pipelines
  VertexOutputMode vertexMode = VertexOutputMode::Graphics;
  bool warningsAsErrors = false;
  bool noWarnings = false;
  // The Vulkan environment the module is validated and optimized for:
  // "vulkan1.0" (default) .. "vulkan1.3". Modules are SPIR-V 1.0 either way.
  std::string targetEnv = "vulkan1.0";
  // Check the whole file without an entry point and emit nothing (cgc -noentry).
  bool noEntry = false;
  // Validate every module with spirv-val (SPIRV-Tools), before and after
  // optimization. Off, the module goes out as the front end and the
  // optimizer made it, the way glslang's library (SpvOptions::validate,
  // off by default) and DXC -Vd work: for hosts that compile the same
  // trusted programs again and again (hot reload), where validation is most
  // of an unoptimized compile. A fault of cgvk's would then reach the driver
  // instead of being reported as an internal error.
  bool validate = true;
  // Compute batch mode (VertexOutputMode::Compute): the vertices each
  // invocation runs (1, 2 or 4; 0 takes 1, or lets the runtime pick for its
  // device), and whether outputs are stored as 64-bit words where their
  // words pair up (the module then declares Int64: the device needs
  // shaderInt64). The runtime runs four vertices an invocation with 64-bit
  // stores on CPU devices, where lavapipe stores each lane's words one at a
  // time, and one vertex with 32-bit stores on GPUs, whose lanes' stores
  // combine.
  uint32_t computeVertices = 0;
  bool computeWideStores = false;
  // Compute batch mode: the invocations a workgroup (0 takes 64, or lets
  // the runtime pick for its device: 256 on CPU devices, at most their
  // limit, where each workgroup is one task of lavapipe's thread pool; 64
  // on GPUs). The runtime checks it against the device's limits.
  uint32_t computeLocalSize = 0;
  // Geometry programs (Stage::Geometry), cgc's -po options of gp4gp and
  // gp5gp: the most vertices an invocation emits (Vertices=N; 0 takes the
  // count the compiler finds where emitVertex's calls are countable, else
  // kMaxGeometryVertices), the instances of each primitive (Invocations=N,
  // 1..32), and the primitives when the entry names none (-po TRIANGLE,
  // -po LINE_OUT): the words before the entry function take precedence.
  uint32_t geometryVertices = 0;
  uint32_t geometryInvocations = 1;
  std::optional<InputPrimitive> geometryInput;
  std::optional<OutputPrimitive> geometryOutput;
  // Tessellation programs (Stage::TessControl, Stage::TessEval): the
  // control points a control program writes (cgc's -po Vertices=N; 0: as
  // many as it reads, PATCH_n), and words that stand in for those before
  // the entry function where it has none of their kind (-po PATCH_16, -po
  // QUADS, SPACE_FRACTIONAL_ODD, ORDER_CCW, POINT_MODE).
  uint32_t tessVertices = 0;
  std::vector<std::string> tessellationWords;
};


struct CompileResult {
  std::vector<uint32_t> spirv;  // empty when compilation failed
  Reflection reflection;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> includedFiles;  // every file #included, in order (depfiles)

  bool ok() const { return !spirv.empty() && !hasErrors(diagnostics); }
};

struct PreprocessOutput {
  std::string text;
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> includedFiles;
  bool ok() const { return !hasErrors(diagnostics); }
};

// Compiles one Cg program. `fileName` names the source in diagnostics and is
// the folder that quoted includes are searched from first.
CompileResult compile(std::string_view source, std::string_view fileName, const CompileOptions& options);

// Reads the file and compiles it; an unreadable file is an error diagnostic.
CompileResult compileFile(const std::string& path, const CompileOptions& options);

// Preprocesses only (cgc -E); `lineMarkers` adds #line lines (cgc -E without -P).
PreprocessOutput preprocessOnly(std::string_view source, std::string_view fileName, const CompileOptions& options,
                                bool lineMarkers);

// SPIR-V disassembly of a module, as spirv-dis prints it.
std::string disassemble(const std::vector<uint32_t>& spirv);

// The compiler's version string.
const char* versionString();

}  // namespace cgvk
