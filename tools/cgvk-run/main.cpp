// cgvk-run: compiles a Cg vertex program (or takes a SPIR-V module another
// compiler made, --spirv), runs it over a job's vertices on a Vulkan device
// (lavapipe by default) and prints every output as JSON; with --fragment
// (and --geometry) it draws them to a picture instead, and with --geometry
// alone prints what the geometry program emits.
//
// Exit status: 0 success, 1 compile error, 2 bad command line or bad job,
// 3 device or run failure.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/runtime.h"
#include "effect_run.h"  // --effect: draw a CgFX technique's passes
#include "job/job.h"
#include "job/render_job.h"  // --fragment: draw a vertex+fragment pair to a PNG
#include "job/spirv_module.h"  // --spirv: run a module cgvk did not compile
#include "options/options.h"

namespace {

using cgvk::tools::isOption;
using cgvk::tools::optionValue;
using cgvk::tools::UsageError;

constexpr int kExitCompile = 1;
constexpr int kExitUsage = 2;
constexpr int kExitRuntime = 3;

constexpr const char* kUsage =
    "usage: cgvk-run FILE.cg [-entry NAME] [-DNAME[=VALUE]] [-UNAME] [-IDIR] [-O0..-O3] --job JOB.json\n"
    "                [--device SELECTION] [--validation] [--mode graphics|compute|auto]\n"
    "       cgvk-run --spirv FILE.spv [--reflect FILE.json] --job JOB.json [--device SEL] [--validation]\n"
    "       cgvk-run V.cg -entry V --fragment F.cg -fentry F --job JOB.json --png OUT.png [--size WxH]\n"
    "                [--pixels OUT.json] (every pixel of a float target as JSON, instead of or beside --png)\n"
    "                (--fragment-spirv F.spv [--fragment-reflect F.json] instead of --fragment F.cg -fentry F:\n"
    "                a fragment module another compiler made, its inputs moved to the vertex outputs'\n"
    "                locations by semantic)\n"
    "                [--geometry G.cg -gentry G] (a geometry program between them; or --geometry-spirv G.spv\n"
    "                [--geometry-reflect G.json], a module with Cg's locations; the job's primitive is\n"
    "                the one it reads: points, lines, lines_adjacency, triangles, triangles_adjacency)\n"
    "                [--tess-control C.cg -tcentry C --tess-eval E.cg -teentry E] (tessellation control and\n"
    "                evaluation programs after the vertex program, both or neither; the job's primitive\n"
    "                is patches, each the control program's PATCH_n vertices)\n"
    "                (draws the pair into a PNG; the job gains primitive, indices, textures, clear:\n"
    "                docs/jobs.md)\n"
    "       cgvk-run --effect FX.cgfx --technique T [--pass P] --job JOB.json --png OUT.png [--size WxH]\n"
    "                [--depth-test] (passes start with the depth test on, as after glEnable(GL_DEPTH_TEST))\n"
    "                (draws the technique's passes in order, or pass P alone, through the effect API:\n"
    "                uniforms are effect parameters, textures effect samplers: docs/jobs.md)\n"
    "       cgvk-run V.cg -entry V --geometry G.cg -gentry G --job JOB.json\n"
    "                (no --fragment, no --png: prints what the geometry program emits, each vertex's\n"
    "                outputs as below, with \"primitive\" and \"primitives\": docs/jobs.md)\n"
    "  -entry NAME       the vertex program's entry function (default main)\n"
    "  -DNAME[=VALUE]    define a preprocessor macro; -UNAME undefines one\n"
    "  -IDIR             add an include directory\n"
    "  -O0 .. -O3        optimization level, as cgc's (default -O1); with --fragment for every program\n"
    "  --spirv FILE.spv  run a vertex module another compiler made (glslang, say) instead of a Cg file;\n"
    "                    its interface comes from its decorations: inputs by OpName or HLSL semantic\n"
    "                    (glslang -fhlsl_functionality1), uniforms by block member name\n"
    "  --reflect FILE    with --spirv: `cgc -reflect` JSON of the program the module came from; its\n"
    "                    names and semantics bind varyings by location, its uniforms are checked\n"
    "                    against the module's block\n"
    "  --rewritten FILE  with --spirv or --fragment-spirv: also write the module as cgvk-run rewrote it\n"
    "                    (capture decorations, moved locations), for spirv-val\n"
    "  --job JOB.json    the uniforms and inputs, for example\n"
    "                    {\"uniforms\": {\"keyFrameBlend\": 0.53, \"modelViewProj\": [[1,0,0,0], ...rows],\n"
    "                                  \"light\": {\"eyePosition\": [0,0,5], ...}},\n"
    "                     \"inputs\": {\"POSITION\": [[x,y,z], ...], \"positionB\": [[x,y,z], ...]}}\n"
    "                    (inputs by semantic or parameter name; uniforms left out keep their\n"
    "                    initializer or 0; \"vertexCount\": N for programs without inputs)\n"
    "  --device SEL      Vulkan device: index or name substring (default lavapipe; also CGVK_DEVICE)\n"
    "  --validation      enable the Vulkan validation layer; any message fails the run\n"
    "  --mode MODE       graphics (transform feedback, the default), compute (the batch path:\n"
    "                    every core or SM), or auto (compute from 4096 vertices); same values\n"
    "Prints {\"device\": ..., \"outputs\": [{\"name\", \"semantic\", \"type\", \"values\"}, ...]} on stdout.\n"
    "Exit status: 0 success, 1 compile error, 2 bad command line or job, 3 device or run failure.\n";

struct Options {
  std::string file;
  std::string spirv, reflect, rewritten;  // --spirv, --reflect, --rewritten
  std::string job;
  std::string device;
  bool validation = false;
  cgvk::RunMode mode = cgvk::RunMode::Graphics;
  cgvk::CompileOptions compile;
  bool levelGiven = false;  // -O: compiles a source file, so not with --spirv
};

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

Options parseCommandLine(const std::vector<std::string_view>& args) {
  Options o;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (a == "-entry" || isOption(a, "--entry")) {
      o.compile.entry = optionValue(args, i, startsWith(a, "--") ? "--entry" : "-entry");
    } else if (isOption(a, "--spirv")) {
      o.spirv = optionValue(args, i, "--spirv");
    } else if (isOption(a, "--rewritten")) {
      o.rewritten = optionValue(args, i, "--rewritten");
    } else if (isOption(a, "--reflect")) {
      o.reflect = optionValue(args, i, "--reflect");
    } else if (isOption(a, "--job")) {
      o.job = optionValue(args, i, "--job");
    } else if (isOption(a, "--device")) {
      o.device = optionValue(args, i, "--device");
      if (o.device.empty()) throw UsageError{"--device needs a value"};
    } else if (isOption(a, "--mode")) {
      std::string mode = optionValue(args, i, "--mode");
      if (mode == "graphics") o.mode = cgvk::RunMode::Graphics;
      else if (mode == "compute") o.mode = cgvk::RunMode::Compute;
      else if (mode == "auto") o.mode = cgvk::RunMode::Auto;
      else throw UsageError{"--mode takes graphics, compute or auto, not '" + mode + "'"};
    } else if (a == "--validation") {
      o.validation = true;
    } else if (std::optional<int> level = cgvk::run::optimizationLevel(a)) {
      o.compile.optimizationLevel = *level;
      o.levelGiven = true;
    } else if (startsWith(a, "-D")) {
      std::string def = a.size() > 2 ? std::string(a.substr(2)) : optionValue(args, i, "-D");
      size_t eq = def.find('=');
      cgvk::Define d;
      d.name = def.substr(0, eq);
      if (eq != std::string::npos) d.value = def.substr(eq + 1);
      if (d.name.empty()) throw UsageError{"-D needs a macro name"};
      o.compile.defines.push_back(d);
    } else if (startsWith(a, "-U")) {
      cgvk::Define d;
      d.name = a.size() > 2 ? std::string(a.substr(2)) : optionValue(args, i, "-U");
      d.undefine = true;
      if (d.name.empty()) throw UsageError{"-U needs a macro name"};
      o.compile.defines.push_back(d);
    } else if (startsWith(a, "-I")) {
      std::string dir = a.size() > 2 ? std::string(a.substr(2)) : optionValue(args, i, "-I");
      if (dir.empty()) throw UsageError{"-I needs a directory"};
      o.compile.includeDirs.push_back(dir);
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      throw UsageError{"unknown option '" + std::string(a) + "'"};
    } else if (o.file.empty()) {
      o.file = std::string(a);
    } else {
      throw UsageError{"more than one source file ('" + o.file + "' and '" + std::string(a) + "')"};
    }
  }
  if (!o.spirv.empty()) {
    if (!o.file.empty()) throw UsageError{"--spirv runs a module instead of a source file; '" + o.file + "' is extra"};
    if (!o.compile.defines.empty() || !o.compile.includeDirs.empty() || o.compile.entry != "main" || o.levelGiven)
      throw UsageError{"-entry, -D, -U, -I and -O compile a source file; --spirv runs a module as it is"};
    if (o.mode != cgvk::RunMode::Graphics) throw UsageError{"--spirv runs in graphics mode only"};
  } else if (!o.reflect.empty() || !o.rewritten.empty()) {
    throw UsageError{std::string(o.reflect.empty() ? "--rewritten" : "--reflect") + " goes with --spirv"};
  }
  if (o.file.empty() && o.spirv.empty()) throw UsageError{"no source file given"};
  if (o.job.empty()) throw UsageError{"no job given (--job JOB.json)"};
  o.compile.stage = cgvk::Stage::Vertex;
  o.compile.vertexMode = cgvk::VertexOutputMode::TransformFeedback;
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  for (std::string_view a : args) {
    if (a == "-h" || a == "-help" || a == "--help") {
      std::cout << kUsage;
      return 0;
    }
  }
  if (cgvk::run::wantsEffect(args)) return cgvk::run::effectMain(args);  // effect_run.cpp
  if (cgvk::run::wantsRender(args)) return cgvk::run::renderMain(args);  // runtime/job/render_job.cpp  // runtime/job/render_job.cpp
  Options options;
  try {
    options = parseCommandLine(args);
  } catch (const UsageError& e) {
    std::cerr << "cgvk-run: " << e.message << "\n" << kUsage;
    return kExitUsage;
  }

  cgvk::CompileResult compiled;
  if (!options.spirv.empty()) {
    try {
      compiled = cgvk::run::captureModule(options.spirv, options.reflect);
      if (!options.rewritten.empty()) cgvk::run::writeSpirv(options.rewritten, compiled.spirv);
    } catch (const cgvk::Error& e) {
      std::cerr << "cgvk-run: " << e.what() << "\n";
      return kExitUsage;
    }
  } else {
    compiled = cgvk::compileFile(options.file, options.compile);
  }
  if (!compiled.diagnostics.empty())
    std::cerr << cgvk::renderDiagnostics(compiled.diagnostics, cgvk::DiagnosticFormat::Cgc);
  if (!compiled.ok()) {
    if (compiled.diagnostics.empty()) std::cerr << options.file << ": error: the compiler produced no code\n";
    return kExitCompile;
  }

  // The job is checked against the reflection before any device work, so a
  // bad job fails fast and names its item.
  cgvk::run::Job job;
  try {
    job = cgvk::run::readJob(options.job, compiled.reflection);
  } catch (const cgvk::run::JobError& e) {
    std::cerr << "cgvk-run: " << options.job << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {  // out of memory on a huge job, say
    std::cerr << "cgvk-run: " << options.job << ": cannot load the job: " << e.what() << "\n";
    return kExitUsage;
  }

  try {
    cgvk::DeviceOptions deviceOptions;
    deviceOptions.select = options.device;
    deviceOptions.validation = options.validation;
    auto device = cgvk::Device::create(deviceOptions);
    // Other modes compile their own forms (runtime/program/compute_program.cpp);
    // the interface, and so the job, is the same.
    auto program = options.mode == cgvk::RunMode::Graphics
                       ? cgvk::VertexProgram::fromCompiled(device, std::move(compiled))
                       : cgvk::VertexProgram::fromFile(device, options.file, options.compile, {options.mode});
    cgvk::run::applyJob(job, *program);
    program->run(job.vertexCount);
    std::cout << cgvk::run::renderOutputs(*program);
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "cgvk-run: cannot write the output\n";
      return kExitRuntime;
    }
  } catch (const cgvk::Error& e) {
    std::cerr << "cgvk-run: " << e.what() << "\n";
    return kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "cgvk-run: internal error: " << e.what() << "\n";
    return kExitRuntime;
  }
  return 0;
}
