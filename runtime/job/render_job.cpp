// cgvk-run's rendering path; see render_job.h.
#include "job/render_job.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cgvk/render.h"
#include "job/emitted.h"
#include "job/job.h"
#include "job/spirv_module.h"

namespace cgvk::run {
namespace {

using nlohmann::json;

constexpr int kExitCompile = 1, kExitUsage = 2, kExitRuntime = 3;
// Keys the rendering job adds to cgvk-run's; they are taken out before the
// rest is checked by parseJob.
constexpr const char* kRenderKeys[] = {"primitive", "indices", "textures", "sampling", "clear"};

// A texture's sampler state from the job: {"filter": "nearest", "wrap":
// "clamp_to_edge", "border": "opaque_white"}, each key optional.
Sampling samplingNamed(const std::string& name, const json& j) {
  const std::string what = "sampling of '" + name + "'";
  if (!j.is_object()) throw JobError(what + " expects an object of filter, wrap and border");
  Sampling s;
  auto pick = [&](const char* key, std::initializer_list<const char*> names) -> int {
    if (!j.contains(key)) return -1;
    const json& v = j[key];
    int i = 0;
    for (const char* n : names) {
      if (v.is_string() && v.get<std::string>() == n) return i;
      ++i;
    }
    std::string list;
    for (const char* n : names) list += (list.empty() ? "" : ", ") + std::string(n);
    throw JobError(what + ": '" + key + "' expects one of " + list);
  };
  for (auto& [key, value] : j.items())
    if (key != "filter" && key != "wrap" && key != "border" && key != "mipmaps")
      throw JobError(what + ": unknown key '" + key + "' (filter, wrap, border, mipmaps)");
  if (int f = pick("filter", {"linear", "nearest"}); f >= 0) s.filter = Filter(f);
  if (int w = pick("wrap", {"repeat", "clamp_to_edge", "clamp_to_border", "mirrored_repeat"}); w >= 0) s.wrap = Wrap(w);
  if (int b = pick("border", {"transparent_black", "opaque_black", "opaque_white"}); b >= 0) s.border = Border(b);
  if (j.contains("mipmaps")) {
    if (!j["mipmaps"].is_boolean()) throw JobError(what + ": 'mipmaps' expects true or false");
    s.mipmaps = j["mipmaps"].get<bool>();
  }
  return s;
}

struct RenderArgs {
  std::string vertexFile, fragmentFile, job, png, pixels, device;
  std::string fragmentSpirv, fragmentReflect, rewritten;  // --fragment-spirv, --fragment-reflect, --rewritten
  std::string geometryFile, geometrySpirv, geometryReflect;  // --geometry, --geometry-spirv, --geometry-reflect
  std::string vertexEntry = "main", fragmentEntry = "main", geometryEntry = "main";
  // --tess-control C.cg -tcentry NAME, --tess-eval E.cg -teentry NAME
  std::string tessControlFile, tessEvalFile, tessControlEntry = "main", tessEvalEntry = "main";
  uint32_t width = 256, height = 256;
  int level = 1;  // -O0 .. -O3, for both programs
  bool printEmitted = false;  // a geometry program, no fragment program, no picture: job/emitted.h
  bool validation = false;
  std::vector<Define> defines;
  std::vector<std::string> includeDirs;
};

struct Usage {
  std::string message;
};

RenderArgs parse(const std::vector<std::string_view>& args) {
  RenderArgs r;
  bool gentryGiven = false, tcentryGiven = false, teentryGiven = false;
  auto next = [&](size_t& i) -> std::string {
    if (i + 1 >= args.size()) throw Usage{std::string(args[i]) + " needs a value"};
    return std::string(args[++i]);
  };
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (a == "-entry" || a == "--entry") r.vertexEntry = next(i);
    else if (a == "-fentry" || a == "--fentry") r.fragmentEntry = next(i);
    else if (a == "--fragment") r.fragmentFile = next(i);
    else if (a == "-gentry" || a == "--gentry") {
      r.geometryEntry = next(i);
      gentryGiven = true;
    }
    else if (a == "--geometry") r.geometryFile = next(i);
    else if (a == "--tess-control") r.tessControlFile = next(i);
    else if (a == "--tess-eval") r.tessEvalFile = next(i);
    else if (a == "-tcentry" || a == "--tcentry") {
      r.tessControlEntry = next(i);
      tcentryGiven = true;
    } else if (a == "-teentry" || a == "--teentry") {
      r.tessEvalEntry = next(i);
      teentryGiven = true;
    }
    else if (a == "--geometry-spirv") r.geometrySpirv = next(i);
    else if (a == "--geometry-reflect") r.geometryReflect = next(i);
    else if (a == "--fragment-spirv") r.fragmentSpirv = next(i);
    else if (a == "--fragment-reflect") r.fragmentReflect = next(i);
    else if (a == "--rewritten") r.rewritten = next(i);
    else if (a == "--job") r.job = next(i);
    else if (a == "--png") r.png = next(i);
    else if (a == "--pixels") r.pixels = next(i);
    else if (a == "--device") r.device = next(i);
    else if (a == "--validation") r.validation = true;
    else if (std::optional<int> level = optimizationLevel(a)) r.level = *level;
    else if (a == "--size") {
      std::string s = next(i);
      unsigned w = 0, h = 0;
      char x = 0, extra = 0;
      std::istringstream in(s);
      if (!(in >> w >> x >> h) || x != 'x' || (in >> extra) || w == 0 || h == 0 || w > 16384 || h > 16384)
        throw Usage{"--size expects WIDTHxHEIGHT (1..16384 each), got '" + s + "'"};
      r.width = w;
      r.height = h;
    } else if (a.substr(0, 2) == "-D" && a.size() > 2) {
      std::string def(a.substr(2));
      size_t eq = def.find('=');
      Define d;
      d.name = def.substr(0, eq);
      if (eq != std::string::npos) d.value = def.substr(eq + 1);
      r.defines.push_back(d);
    } else if (a.substr(0, 2) == "-I" && a.size() > 2) {
      r.includeDirs.emplace_back(a.substr(2));
    } else if (!a.empty() && a[0] == '-') {
      throw Usage{"unknown option '" + std::string(a) + "' for rendering"};
    } else if (r.vertexFile.empty()) {
      r.vertexFile = std::string(a);
    } else {
      throw Usage{"more than one vertex source file ('" + r.vertexFile + "' and '" + std::string(a) + "')"};
    }
  }
  if (r.vertexFile.empty()) throw Usage{"no vertex source file given"};
  r.printEmitted = (!r.geometryFile.empty() || !r.geometrySpirv.empty()) && r.fragmentFile.empty() &&
                   r.fragmentSpirv.empty() && r.png.empty() && r.pixels.empty();
  if (!r.printEmitted && r.fragmentFile.empty() == r.fragmentSpirv.empty())
    throw Usage{"rendering needs one fragment program: --fragment F.cg or --fragment-spirv F.spv"};
  if ((!r.fragmentReflect.empty() || !r.rewritten.empty()) && r.fragmentSpirv.empty())
    throw Usage{std::string(r.rewritten.empty() ? "--fragment-reflect" : "--rewritten") + " goes with --fragment-spirv"};
  if (!r.geometryFile.empty() && !r.geometrySpirv.empty())
    throw Usage{"one geometry program: --geometry G.cg or --geometry-spirv G.spv, not both"};
  if (gentryGiven && r.geometryFile.empty()) throw Usage{"-gentry names the entry of --geometry G.cg"};
  if (tcentryGiven && r.tessControlFile.empty()) throw Usage{"-tcentry names the entry of --tess-control C.cg"};
  if (teentryGiven && r.tessEvalFile.empty()) throw Usage{"-teentry names the entry of --tess-eval E.cg"};
  if (r.tessControlFile.empty() != r.tessEvalFile.empty())
    throw Usage{"tessellation takes both programs: --tess-control C.cg and --tess-eval E.cg"};
  if (r.printEmitted && !r.tessControlFile.empty())
    throw Usage{"printing what a geometry program emits takes a vertex and a geometry program, no tessellation "
                "programs; to run tessellation, draw a picture (--fragment F.cg --png OUT.png)"};
  if (!r.geometryReflect.empty() && r.geometrySpirv.empty())
    throw Usage{"--geometry-reflect goes with --geometry-spirv"};
  if (r.job.empty()) throw Usage{"no job given (--job JOB.json)"};
  if (!r.printEmitted && r.png.empty() && r.pixels.empty())
    throw Usage{"rendering needs --png OUT.png or --pixels OUT.json"};
  return r;
}

// --pixels: every pixel of a float target as JSON, top row first, each
// [r, g, b, a] as the program wrote it (no clamping, no 8-bit rounding).
void savePixels(const Image& image, const std::string& path) {
  std::ofstream out(path);
  out << "{\"width\": " << image.width() << ", \"height\": " << image.height() << ", \"pixels\": [";
  for (uint32_t y = 0; y < image.height(); ++y) {
    for (uint32_t x = 0; x < image.width(); ++x) {
      std::array<float, 4> p = image.pixel(x, y);
      out << (x || y ? ",\n" : "\n") << json(std::vector<float>(p.begin(), p.end())).dump();
    }
  }
  out << "\n]}\n";
  if (!out) throw Error("cannot write '" + path + "'");
}

Primitive primitiveNamed(const json& j) {
  constexpr const char* kExpects =
      "'primitive' expects \"triangles\", \"points\", \"lines\", \"lines_adjacency\", \"triangles_adjacency\" or "
      "\"patches\"";
  if (!j.is_string()) throw JobError(kExpects);
  std::string s = j.get<std::string>();
  if (s == "triangles") return Primitive::Triangles;
  if (s == "points") return Primitive::Points;
  if (s == "lines") return Primitive::Lines;
  if (s == "lines_adjacency") return Primitive::LinesAdjacency;
  if (s == "triangles_adjacency") return Primitive::TrianglesAdjacency;
  if (s == "patches") return Primitive::Patches;
  throw JobError(std::string(kExpects) + ", got \"" + s + "\"");
}

}  // namespace

bool wantsRender(const std::vector<std::string_view>& args) {
  for (std::string_view a : args)
    if (a == "--fragment" || a == "--fragment-spirv" || a == "--geometry" || a == "--geometry-spirv" ||
        a == "--tess-control" || a == "--tess-eval")
      return true;
  return false;
}

int renderMain(const std::vector<std::string_view>& argv) {
  RenderArgs args;
  try {
    args = parse(argv);
  } catch (const Usage& e) {
    std::cerr << "cgvk-run: " << e.message << "\n";
    return kExitUsage;
  }
  CompileOptions vo, fo, go;
  vo.entry = args.vertexEntry;
  fo.entry = args.fragmentEntry;
  go.entry = args.geometryEntry;
  vo.optimizationLevel = fo.optimizationLevel = go.optimizationLevel = args.level;
  fo.stage = Stage::Fragment;
  go.stage = Stage::Geometry;
  vo.defines = fo.defines = go.defines = args.defines;
  vo.includeDirs = fo.includeDirs = go.includeDirs = args.includeDirs;
  const bool hasGeometry = !args.geometryFile.empty() || !args.geometrySpirv.empty();
  CompileResult v = compileFile(args.vertexFile, vo);
  CompileResult g, f, tc, te;
  const bool hasTess = !args.tessControlFile.empty();
  if (hasTess) {
    CompileOptions o = go;
    o.entry = args.tessControlEntry;
    o.stage = Stage::TessControl;
    tc = compileFile(args.tessControlFile, o);
    o.entry = args.tessEvalEntry;
    o.stage = Stage::TessEval;
    te = compileFile(args.tessEvalFile, o);
  }
  try {
    if (!args.geometryFile.empty()) g = compileFile(args.geometryFile, go);
    else if (!args.geometrySpirv.empty()) g = geometryModule(args.geometrySpirv, args.geometryReflect);
  } catch (const Error& e) {
    std::cerr << "cgvk-run: " << e.what() << "\n";
    return kExitUsage;
  }
  if (args.printEmitted) {
    // No fragment program: what the geometry program emits is printed.
  } else if (args.fragmentSpirv.empty()) {
    f = compileFile(args.fragmentFile, fo);
  } else if (v.ok() && (!hasGeometry || g.ok()) && (!hasTess || (tc.ok() && te.ok()))) {
    try {
      // Its inputs move to the locations of what the stage before it writes.
      f = fragmentModule(args.fragmentSpirv, args.fragmentReflect,
                         hasGeometry ? g.reflection : hasTess ? te.reflection : v.reflection);
      if (!args.rewritten.empty()) writeSpirv(args.rewritten, f.spirv);
    } catch (const Error& e) {
      std::cerr << "cgvk-run: " << e.what() << "\n";
      return kExitUsage;
    }
  }
  for (const CompileResult* r : {&v, &tc, &te, &g, &f})
    if (!r->diagnostics.empty()) std::cerr << renderDiagnostics(r->diagnostics, DiagnosticFormat::Cgc);
  if (!v.ok() || (!args.printEmitted && !f.ok()) || (hasGeometry && !g.ok()) ||
      (hasTess && (!tc.ok() || !te.ok())))
    return kExitCompile;

  // The job's uniforms may belong to any of the programs: check them
  // against a reflection holding all their uniform leaves.
  Reflection both = v.reflection;
  for (const CompileResult* other : {&f, &g, &tc, &te})
    for (const UniformMember& m : other->reflection.uniforms) {
      bool dup = false;
      for (const UniformMember& u : both.uniforms) dup = dup || u.path == m.path;
      if (!dup) both.uniforms.push_back(m);
    }
  Job job;
  Primitive primitive = Primitive::Triangles;
  std::vector<uint32_t> indices;
  std::vector<std::pair<std::string, std::vector<std::string>>> textures;  // each sampler's pictures
  std::map<std::string, Sampling> sampling;
  std::array<float, 4> clear{0, 0, 0, 0};
  try {
    std::ifstream in(args.job);
    if (!in) throw JobError("cannot read the job file");
    json doc = json::parse(in);
    if (!doc.is_object()) throw JobError("a job is a JSON object");
    if (doc.contains("primitive")) primitive = primitiveNamed(doc["primitive"]);
    if (doc.contains("indices")) {
      // A list, and each index a uint32: nlohmann would iterate a lone number
      // as a list of one and wrap a larger one.
      const json& list = doc["indices"];
      const char* what = "'indices' expects a list of non-negative integers below 2^32";
      if (!list.is_array()) throw JobError(what);
      for (const json& i : list) {
        if (!i.is_number_unsigned() || i.get<uint64_t>() > std::numeric_limits<uint32_t>::max())
          throw JobError(what);
        indices.push_back(i.get<uint32_t>());
      }
    }
    if (doc.contains("textures")) {
      if (!doc["textures"].is_object())
        throw JobError("'textures' expects an object of sampler names and image files");
      const auto base = std::filesystem::path(args.job).parent_path();
      // One file, or a list: a sampler3D's slices, a samplerCUBE's six
      // faces (+X, -X, +Y, -Y, +Z, -Z), an array's layers.
      for (auto& [name, files] : doc["textures"].items()) {
        const std::string what = "texture '" + name + "' expects an image file name or a list of them";
        std::vector<std::string> paths;
        for (const json& file : files.is_array() ? files : json::array({files})) {
          if (!file.is_string()) throw JobError(what);
          paths.push_back((base / file.get<std::string>()).string());
        }
        if (paths.empty()) throw JobError(what);
        textures.emplace_back(name, std::move(paths));
      }
    }
    if (doc.contains("sampling")) {
      if (!doc["sampling"].is_object()) throw JobError("'sampling' expects an object of sampler names and sampler states");
      for (auto& [name, state] : doc["sampling"].items()) {
        bool textured = false;
        for (const auto& t : textures) textured = textured || t.first == name;
        if (!textured) throw JobError("'sampling' names '" + name + "', which has no texture in 'textures'");
        sampling[name] = samplingNamed(name, state);
      }
    }
    if (doc.contains("clear")) {
      const json& c = doc["clear"];
      if (!c.is_array() || c.size() != 4) throw JobError("'clear' expects 4 numbers (RGBA)");
      for (size_t i = 0; i < 4; ++i) {
        if (!c[i].is_number()) throw JobError("'clear' expects 4 numbers (RGBA)");
        clear[i] = c[i].get<float>();
      }
    }
    for (const char* k : kRenderKeys) doc.erase(k);
    job = parseJob(doc.dump(), both);
  } catch (const JobError& e) {
    std::cerr << "cgvk-run: " << args.job << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "cgvk-run: " << args.job << ": cannot load the job: " << e.what() << "\n";
    return kExitUsage;
  }

  if (args.printEmitted) {
    try {
      DeviceOptions d;
      d.select = args.device;
      d.validation = args.validation;
      std::cout << runEmitted(Device::create(d), std::move(v), std::move(g), job, primitive, indices);
      std::cout.flush();
    } catch (const Error& e) {
      std::cerr << "cgvk-run: " << e.what() << "\n";
      return kExitRuntime;
    }
    return std::cout ? 0 : kExitRuntime;
  }
  try {
    DeviceOptions d;
    d.select = args.device;
    d.validation = args.validation;
    auto device = Device::create(d);
    RenderOptions options;
    if (!args.pixels.empty()) options.color = ColorFormat::RGBA32F;  // the values themselves, for --pixels
    RenderStages stages;
    stages.vertex = std::move(v);
    stages.tessControl = std::move(tc);
    stages.tessEval = std::move(te);
    stages.geometry = std::move(g);
    stages.fragment = std::move(f);
    auto program = RenderProgram::fromCompiled(device, std::move(stages), options);
    for (const UniformValue& u : job.uniforms) {
      if (u.unsignedInts) program->setUniform(u.path, asUnsigned(u.ints));
      else if (u.integers) program->setUniform(u.path, std::span<const int32_t>(u.ints));
      else program->setUniform(u.path, std::span<const float>(u.floats));
    }
    for (const InputValue& in : job.inputs) {
      if (in.unsignedInts) program->setInput(in.key, asUnsigned(in.ints), in.components);
      else if (in.integers) program->setInput(in.key, std::span<const int32_t>(in.ints), in.components);
      else program->setInput(in.key, std::span<const float>(in.floats), in.components);
    }
    for (const auto& [name, files] : textures) {
      std::vector<Image> pictures;
      for (const std::string& file : files) pictures.push_back(Image::load(file));
      auto state = sampling.find(name);
      program->setTexture(name, pictures, state == sampling.end() ? Sampling{} : state->second);
    }
    uint32_t count = job.vertexCount;
    if (!indices.empty()) {
      program->setIndices(indices);
      count = uint32_t(indices.size());
    }
    auto start = std::chrono::steady_clock::now();
    Image image = program->draw(primitive, count, args.width, args.height, clear);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!args.png.empty()) image.savePng(args.png);
    if (!args.pixels.empty()) savePixels(image, args.pixels);
    std::cout << "{\"device\": " << json(device->info().name).dump();
    if (!args.png.empty()) std::cout << ", \"png\": " << json(args.png).dump();
    if (!args.pixels.empty()) std::cout << ", \"pixels\": " << json(args.pixels).dump();
    std::cout << ", \"width\": " << args.width << ", \"height\": " << args.height << ", \"vertices\": " << count
              << ", \"drawMs\": " << ms << "}\n";
  } catch (const Error& e) {
    std::cerr << "cgvk-run: " << e.what() << "\n";
    return kExitRuntime;
  }
  return 0;
}

}  // namespace cgvk::run
