// cgvk-run --effect; see effect_run.h.
#include "effect_run.h"

#include <cctype>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "Cg/cg.h"
#include "Cg/cgVK.h"
#include "cgvk/render.h"

namespace cgvk::run {
namespace {

using nlohmann::json;

struct Failure {
  int status;
  std::string message;
};

struct EffectArgs {
  std::string effect, technique, pass, job, png, device;
  int width = 256, height = 256;
  bool validation = false;
  bool depthTest = false;  // --depth-test: the application's glEnable(GL_DEPTH_TEST)
};

EffectArgs parse(const std::vector<std::string_view>& args) {
  EffectArgs r;
  auto next = [&](size_t& i) {
    if (i + 1 >= args.size()) throw Failure{2, std::string(args[i]) + " needs a value"};
    return std::string(args[++i]);
  };
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--effect") r.effect = next(i);
    else if (a == "--technique") r.technique = next(i);
    else if (a == "--pass") r.pass = next(i);
    else if (a == "--job") r.job = next(i);
    else if (a == "--png") r.png = next(i);
    else if (a == "--device") r.device = next(i);
    else if (a == "--validation") r.validation = true;
    else if (a == "--depth-test") r.depthTest = true;
    else if (a == "--size") {
      const std::string s = next(i);
      const size_t x = s.find('x');
      try {
        r.width = std::stoi(s.substr(0, x));
        r.height = std::stoi(s.substr(x + 1));
      } catch (const std::exception&) {
        r.width = 0;
      }
      if (x == std::string::npos || r.width < 1 || r.height < 1 || r.width > 16384 || r.height > 16384)
        throw Failure{2, "--size expects WIDTHxHEIGHT (1..16384 each), got '" + s + "'"};
    } else {
      throw Failure{2, "--effect takes --technique, --pass, --job, --png, --size, --depth-test, --device and --validation; not '" +
                           std::string(a) + "'"};
    }
  }
  if (r.effect.empty() || r.technique.empty() || r.job.empty() || r.png.empty())
    throw Failure{2, "--effect FX.cgfx needs --technique T, --job JOB.json and --png OUT.png"};
  return r;
}

// The error the last call recorded, as a failure of `status`.
void check(int status, const std::string& what) {
  CGerror error = CG_NO_ERROR;
  const char* text = cgGetLastErrorString(&error);
  if (error != CG_NO_ERROR) throw Failure{status, what + ": " + (text ? text : "error")};
}

void flatten(const json& j, std::vector<float>* out) {
  if (j.is_array()) {
    for (const json& e : j) flatten(e, out);
  } else if (j.is_number() || j.is_boolean()) {
    out->push_back(j.is_boolean() ? (j.get<bool>() ? 1.0f : 0.0f) : j.get<float>());
  } else {
    throw Failure{2, "a uniform or input value must be numbers"};
  }
}

// The varying input of `program` with that semantic (without case) or name.
CGparameter inputNamed(CGprogram program, const std::string& key) {
  for (CGparameter p = cgGetFirstLeafParameter(program, CG_PROGRAM); p; p = cgGetNextLeafParameter(p)) {
    if (cgGetParameterVariability(p) != CG_VARYING || cgGetParameterDirection(p) != CG_IN) continue;
    const char* semantic = cgGetParameterSemantic(p);
    std::string s = semantic ? semantic : "", k = key;
    for (char& c : s) c = char(std::toupper(static_cast<unsigned char>(c)));
    for (char& c : k) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (s == k || key == cgGetParameterName(p)) return p;
  }
  return nullptr;
}

struct Input {
  std::string key;
  std::vector<float> values;
  int components = 0;
};

int run(const EffectArgs& a) {
  std::ifstream in(a.job);
  if (!in) throw Failure{2, "cannot read the job " + a.job};
  json job;
  try {
    in >> job;
  } catch (const json::exception& e) {
    throw Failure{2, a.job + ": " + e.what()};
  }
  const std::string folder = a.job.find('/') == std::string::npos ? "" : a.job.substr(0, a.job.rfind('/') + 1);

  CGcontext ctx = cgCreateContext();
  if (!a.device.empty()) cgVKSetDevice(ctx, a.device.c_str());
  if (a.validation) cgVKSetValidation(ctx, CG_TRUE);
  CGeffect effect = cgCreateEffectFromFile(ctx, a.effect.c_str(), nullptr);
  if (!effect) {
    const char* listing = cgGetLastListing(ctx);
    throw Failure{1, "cannot read " + a.effect + (listing ? std::string(":\n") + listing : std::string())};
  }
  CGtechnique tech = cgGetNamedTechnique(effect, a.technique.c_str());
  if (!tech) throw Failure{2, a.effect + " has no technique '" + a.technique + "'"};
  if (!cgValidateTechnique(tech)) {
    const char* listing = cgGetLastListing(ctx);
    throw Failure{1, "technique " + a.technique + " does not validate:\n" + (listing ? listing : "")};
  }
  std::vector<CGpass> passes;
  for (CGpass p = cgGetFirstPass(tech); p; p = cgGetNextPass(p))
    if (a.pass.empty() || a.pass == cgGetPassName(p)) passes.push_back(p);
  if (passes.empty()) throw Failure{2, "technique " + a.technique + " has no pass '" + a.pass + "'"};

  const json uniforms = job.value("uniforms", json::object()), textures = job.value("textures", json::object()),
             inputRows = job.value("inputs", json::object());
  for (const auto& [name, value] : uniforms.items()) {
    CGparameter p = cgGetNamedEffectParameter(effect, name.c_str());
    if (!p) throw Failure{2, a.job + ": the effect has no parameter '" + name + "'"};
    std::vector<float> v;
    flatten(value, &v);
    cgSetParameterValuefr(p, int(v.size()), v.data());
    check(2, a.job + ": uniform '" + name + "'");
  }
  // A texture is a file, or a list of files: a samplerCUBE's six faces, a
  // sampler3D's slices (cgVKSetTextureParameterLayers).
  for (const auto& [name, files] : textures.items()) {
    CGparameter p = cgGetNamedEffectParameter(effect, name.c_str());
    if (!p) throw Failure{2, a.job + ": the effect has no sampler '" + name + "'"};
    std::vector<float> texels;
    uint32_t width = 0, height = 0;
    const json list = files.is_array() ? files : json::array({files});
    for (const json& file : list) {
      const std::string path = file.get<std::string>();
      Image picture = Image::load(path.size() && path[0] == '/' ? path : folder + path);
      width = picture.width(), height = picture.height();
      texels.insert(texels.end(), picture.data().begin(), picture.data().end());
    }
    cgVKSetTextureParameterLayers(p, int(width), int(height), int(list.size()), texels.data());
    check(2, a.job + ": texture '" + name + "'");
  }
  std::vector<Input> inputs;
  for (const auto& [key, rows] : inputRows.items()) {
    Input input{key, {}, rows.empty() || !rows[0].is_array() ? 1 : int(rows[0].size())};
    flatten(rows, &input.values);
    inputs.push_back(std::move(input));
  }
  std::vector<unsigned int> indices = job.value("indices", std::vector<unsigned int>{});
  const std::string primitive = job.value("primitive", std::string("triangles"));
  const CGenum prim = primitive == "points" ? CG_POINT : primitive == "lines" ? CG_LINE : CG_TRIANGLE;
  int count = job.value("vertexCount", 0);
  if (count == 0 && !inputs.empty()) count = int(inputs[0].values.size()) / inputs[0].components;
  if (!indices.empty()) count = int(indices.size());

  cgVKSetFramebufferSize(ctx, a.width, a.height);
  if (job.contains("clear")) {
    std::vector<float> c;
    flatten(job["clear"], &c);
    if (c.size() != 4) throw Failure{2, "'clear' expects 4 numbers (RGBA)"};
    cgVKSetClearColor(ctx, c[0], c[1], c[2], c[3]);
  }
  cgVKSetPassDepthTest(ctx, a.depthTest ? CG_TRUE : CG_FALSE);
  cgVKSetAutoClear(ctx, CG_FALSE);
  cgVKClear(ctx);
  for (CGpass pass : passes) {
    CGprogram vertex = cgGetPassProgram(pass, CG_VERTEX_DOMAIN);
    for (const Input& input : inputs) {
      CGparameter p = vertex ? inputNamed(vertex, input.key) : nullptr;
      if (p) cgVKSetParameterPointer(p, input.components, 0, input.values.data());
    }
    cgSetPassState(pass);
    check(3, "pass " + std::string(cgGetPassName(pass)));
    if (indices.empty()) cgVKDrawPass(pass, count, prim);
    else cgVKDrawPassIndexed(pass, count, indices.data(), prim);
    check(3, "drawing pass " + std::string(cgGetPassName(pass)));
    cgResetPassState(pass);
  }
  std::vector<float> rgba(size_t(a.width) * size_t(a.height) * 4);
  cgVKReadPixels(ctx, rgba.data());
  Image picture(uint32_t(a.width), uint32_t(a.height));
  picture.data() = rgba;
  picture.savePng(a.png);
  std::cout << "{\"device\": " << json(cgVKGetDeviceString(ctx)).dump() << ", \"png\": " << json(a.png).dump()
            << ", \"passes\": " << passes.size() << "}\n";
  cgDestroyContext(ctx);
  return 0;
}

}  // namespace

bool wantsEffect(const std::vector<std::string_view>& args) {
  for (std::string_view a : args)
    if (a == "--effect") return true;
  return false;
}

int effectMain(const std::vector<std::string_view>& args) {
  try {
    return run(parse(args));
  } catch (const Failure& f) {
    std::cerr << "cgvk-run: " << f.message << "\n";
    return f.status;
  } catch (const std::exception& e) {
    std::cerr << "cgvk-run: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace cgvk::run
