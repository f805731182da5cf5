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
#include "diag/diag.h"
#include "glslang_peer.h"
#include "preprocess/preprocess.h"
#include "sema/sema.h"
#include "spirv/lower.h"
#include "syntax/parser.h"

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

// Program index, optimization level (0: none; 1: cgvk's -O1 and glslang's optimizer).
void BM_Cgvk(benchmark::State& state) {
  const Program& p = kPrograms[state.range(0)];
  const std::string source = readFile(p.file);
  cgvk::CompileOptions options;
  options.entry = p.entry;
  options.optimizationLevel = int(state.range(1));
  if (!cgvk::compile(source, p.file, options).ok()) state.SkipWithError("cgvk failed to compile");
  for (auto _ : state) benchmark::DoNotOptimize(cgvk::compile(source, p.file, options).spirv.size());
  state.SetLabel(std::string(p.entry) + (state.range(1) ? " optimized" : " unoptimized"));
}

// The front end alone (preprocess, parse, check, lower to SPIR-V), the work
// glslang's parse + GlslangToSpv does: neither validates. cgvk::compile adds
// spirv-val on every module, which glslang's library leaves to the caller.
// Returns the module's size in words, 0 after errors.
size_t frontEnd(const std::string& source, const char* file, const char* entry) {
  cgvk::SourceManager sm;
  cgvk::DiagList diags(sm);
  uint32_t id = sm.add(file, source);
  cgvk::PreprocessResult pp = cgvk::preprocess(sm, id, {}, diags);
  std::unique_ptr<cgvk::TranslationUnit> tu = cgvk::parse(std::move(pp.tokens), diags);
  cgvk::TypeTable types;
  std::unique_ptr<cgvk::EntryInterface> iface = cgvk::check(*tu, types, {entry, cgvk::Stage::Vertex, true}, diags);
  cgvk::Reflection reflection;
  return iface && !diags.hasErrors() ? cgvk::lower(*tu, *iface, types, {}, diags, &reflection).size() : 0;
}

void BM_CgvkFrontEnd(benchmark::State& state) {
  const Program& p = kPrograms[state.range(0)];
  const std::string source = readFile(p.file);
  if (frontEnd(source, p.file, p.entry) == 0) state.SkipWithError("cgvk's front end failed");
  for (auto _ : state) benchmark::DoNotOptimize(frontEnd(source, p.file, p.entry));
  state.SetLabel(std::string(p.entry) + " front end, unoptimized, not validated");
}

void BM_Glslang(benchmark::State& state) {
  static cgvk::bench::GlslangProcess process;
  const Program& p = kPrograms[state.range(0)];
  const std::string source = readFile(p.file);
  const bool optimize = state.range(1) != 0;
  cgvk::bench::glslangCompile(source, p.entry, optimize);  // warm-up: the first builds glslang's symbol tables
  for (auto _ : state) benchmark::DoNotOptimize(cgvk::bench::glslangCompile(source, p.entry, optimize).size());
  state.SetLabel(std::string(p.entry) + (optimize ? " optimized" : " unoptimized"));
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

void BM_CgvkScaling(benchmark::State& state) {
  const std::string source = generated(int(state.range(0)));
  const auto lines = std::count(source.begin(), source.end(), '\n');
  cgvk::CompileOptions options;
  options.optimizationLevel = 0;  // the front end and lowering; spirv-opt is glslang's too
  if (!cgvk::compile(source, "generated.cg", options).ok()) state.SkipWithError("generated program failed");
  for (auto _ : state) benchmark::DoNotOptimize(cgvk::compile(source, "generated.cg", options).spirv.size());
  state.counters["lines"] = double(lines);
  state.counters["ns_per_line"] =
      benchmark::Counter(double(lines) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The same without spirv-val: what of the growth is the front end's.
void BM_CgvkFrontEndScaling(benchmark::State& state) {
  const std::string source = generated(int(state.range(0)));
  const auto lines = std::count(source.begin(), source.end(), '\n');
  if (frontEnd(source, "generated.cg", "main") == 0) state.SkipWithError("generated program failed");
  for (auto _ : state) benchmark::DoNotOptimize(frontEnd(source, "generated.cg", "main"));
  state.counters["lines"] = double(lines);
  state.counters["ns_per_line"] =
      benchmark::Counter(double(lines) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_Cgvk)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CgvkFrontEnd)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Glslang)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CgvkScaling)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgvkFrontEndScaling)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
