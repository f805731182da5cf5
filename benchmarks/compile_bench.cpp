// In-process compile latency: cgvk::compile against glslang's library on the
// same sources (the seed programs are also valid HLSL), after warm-up, with
// and without optimization; and compile time per line of generated
// programs from 100 to 100,000 lines (issue 8, items 3 and 4).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "cgvk/compiler.h"
#include "glslang_peer.h"

namespace {

struct Program {
  const char* file;
  const char* entry;
};
constexpr Program kPrograms[] = {{"samples/keyframe/C6E3v_keyFrame.cg", "C6E3v_keyFrame"},
                                 {"samples/keyframe/C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame"}};

std::string readFile(const std::string& path) {
  // CGVK_BENCH_SOURCE_DIR: the checkout on another machine (benchmarks/device.sh).
  const char* dir = std::getenv("CGVK_BENCH_SOURCE_DIR");
  std::ifstream in(std::string(dir ? dir : CGVK_SOURCE_DIR) + "/" + path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Program index, optimization level (0: none; 1: cgvk's -O1 and glslang's
// optimizer), validation (1: spirv-val, cgvk's default; 0: none, glslang's
// library's default). Equal settings compare like with like.
std::string label(const Program& p, const benchmark::State& state) {
  return std::string(p.entry) + (state.range(1) ? " optimized" : " unoptimized") +
         (state.range(2) ? ", validated" : ", not validated");
}

void BM_Cgvk(benchmark::State& state) {
  const Program& p = kPrograms[state.range(0)];
  const std::string source = readFile(p.file);
  cgvk::CompileOptions options;
  options.entry = p.entry;
  options.optimizationLevel = int(state.range(1));
  options.validate = state.range(2) != 0;
  if (!cgvk::compile(source, p.file, options).ok()) state.SkipWithError("cgvk failed to compile");
  for (auto _ : state) benchmark::DoNotOptimize(cgvk::compile(source, p.file, options).spirv.size());
  state.SetLabel(label(p, state));
}

void BM_Glslang(benchmark::State& state) {
  static cgvk::bench::GlslangProcess process;
  const Program& p = kPrograms[state.range(0)];
  const std::string source = readFile(p.file);
  const bool optimize = state.range(1) != 0, validate = state.range(2) != 0;
  cgvk::bench::glslangCompile(source, p.entry, optimize, validate);  // warm-up: the first builds glslang's symbol tables
  for (auto _ : state)
    benchmark::DoNotOptimize(cgvk::bench::glslangCompile(source, p.entry, optimize, validate).size());
  state.SetLabel(label(p, state));
}

// A generated program of about `lines` lines: many small functions, every
// fourth with an expression nested 24 deep, all called from main.
std::string generated(int lines) {
  std::string s;
  int functions = std::max(1, lines / 6);
  for (int f = 0; f < functions; ++f) {
    s += "float f" + std::to_string(f) + "(float x, float3 v) {\n";
    s += "  float y = x * 1.5 + v.y;\n";
    if (f % 4 == 0) {
      std::string e = "x";
      for (int d = 0; d < 24; ++d) e = "(" + e + (d % 2 ? " * 0.75" : " + v.z") + ")";
      s += "  y = y + " + e + ";\n";
    } else {
      s += "  y = y * y - dot(v, float3(x, y, 1));\n";
    }
    s += "  if (y > 4) y = y - x; else y = y + 1;\n";
    s += "  return y;\n}\n";
  }
  s += "float4 main(float4 p : POSITION) : POSITION {\n  float a = p.x;\n";
  for (int f = 0; f < functions; ++f) s += "  a = f" + std::to_string(f) + "(a, p.xyz);\n";
  s += "  return float4(a, p.y, p.z, 1);\n}\n";
  return s;
}

// Per line, at -O0 (the front end and lowering; spirv-opt is glslang's
// too), with spirv-val (1) and without (0): what of the growth is the
// front end's.
void BM_CgvkScaling(benchmark::State& state) {
  const std::string source = generated(int(state.range(0)));
  const auto lines = std::count(source.begin(), source.end(), '\n');
  cgvk::CompileOptions options;
  options.optimizationLevel = 0;
  options.validate = state.range(1) != 0;
  if (!cgvk::compile(source, "generated.cg", options).ok()) state.SkipWithError("generated program failed");
  for (auto _ : state) benchmark::DoNotOptimize(cgvk::compile(source, "generated.cg", options).spirv.size());
  state.counters["lines"] = double(lines);
  state.counters["ns_per_line"] =
      benchmark::Counter(double(lines) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(options.validate ? "validated" : "not validated");
}

}  // namespace

BENCHMARK(BM_Cgvk)->ArgsProduct({{0, 1}, {0, 1}, {1, 0}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Glslang)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CgvkScaling)->ArgsProduct({{100, 1000, 10000, 100000}, {1, 0}})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
