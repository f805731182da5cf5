// Runtime figures (issue 8, items 5-7): the key-frame blend through the
// compute batch path against a plain C++ loop of the same math (one thread
// and all cores), cgvk's SPIR-V against glslang's for the same source run by
// the same runtime, and start-up and small-run costs.
//
// CGVK_BENCH_VERTICES=N (default 1048576) sets the batch size; CGVK_DEVICE
// picks the device (lavapipe by default). Counters: vertices_per_s, and
// GB_per_s counting the bytes each run reads and writes in the layout it uses;
// with CGVK_BENCH_PEAK_GB_PER_S=P (3350 for the H100), of_peak: GB_per_s / P.
// CGVK_BENCH_DEVICE_TIME=1 times each run on the device as well
// (DeviceOptions::timestamps): device_ms, device_GB_per_s and device_of_peak
// count the device's time alone, without submitting and waiting.
// CGVK_BENCH_SPIN_US=N polls for each run's end for up to N us before
// sleeping (DeviceOptions::spinMicroseconds; unset, the device's default,
// 2000 on GPUs and 0 on CPU devices; 0 sleeps at once); CGVK_BENCH_LOCAL_SIZE=N sets
// the compute form's workgroup size (CompileOptions::computeLocalSize).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "cgvk/runtime.h"
#include "glslang_peer.h"

namespace {

uint32_t batchVertices() {
  const char* env = std::getenv("CGVK_BENCH_VERTICES");
  return env && *env ? uint32_t(std::strtoul(env, nullptr, 10)) : (1u << 20);
}

// The source tree: CGVK_BENCH_SOURCE_DIR when the binary runs on another machine.
std::string path(const char* relative) {
  const char* env = std::getenv("CGVK_BENCH_SOURCE_DIR");
  return std::string(env && *env ? env : CGVK_SOURCE_DIR) + "/" + relative;
}

std::string readFile(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// CGVK_BENCH_DUMP=DIR: BM_GeneratedCode writes both modules there to compare
// (spirv-dis, benchmarks/jit_instructions.py).
void writeModule(const std::string& file, const std::vector<uint32_t>& spirv) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(spirv.data()), std::streamsize(spirv.size() * sizeof(uint32_t)));
  if (!out) std::fprintf(stderr, "cannot write %s\n", file.c_str());
}

uint32_t envNumber(const char* name) {
  const char* env = std::getenv(name);
  return env && *env ? uint32_t(std::strtoul(env, nullptr, 10)) : 0;
}

std::shared_ptr<cgvk::Device> device() {
  static std::shared_ptr<cgvk::Device> d = [] {
    cgvk::DeviceOptions o;
    o.timestamps = envNumber("CGVK_BENCH_DEVICE_TIME") != 0;
    if (const char* spin = std::getenv("CGVK_BENCH_SPIN_US"); spin && *spin)
      o.spinMicroseconds = envNumber("CGVK_BENCH_SPIN_US");
    auto made = cgvk::Device::create(o);
    std::fprintf(stderr, "device: %s (%s, %s)\n", made->info().name.c_str(), made->info().driverName.c_str(),
                 made->info().type.c_str());
    return made;
  }();
  return d;
}

std::vector<float> values(size_t n, uint32_t seed, float lo, float hi) {
  std::vector<float> v(n);
  uint32_t x = seed * 2654435761u + 1u;
  for (size_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    v[i] = lo + (hi - lo) * float(x >> 8) / float(1u << 24);
  }
  return v;
}

const float kMatrix[16] = {1.2f, 0.1f, 0.3f, 0.5f, 0.0f, 1.6f, -0.2f, 0.25f,
                           0.0f, 0.0f, -1.02f, -0.2f, 0.0f, 0.05f, -1.0f, 0.0f};
const float kEye[3] = {0, 0, 5}, kLight[3] = {3, 4, 2}, kLightColor[4] = {1, 0.9f, 0.8f, 1};

struct Data {
  explicit Data(uint32_t n)
      : n(n), a(values(n * 3ull, 1, -2, 2)), b(values(n * 3ull, 2, -2, 2)), na(values(n * 3ull, 3, -1, 1)),
        nb(values(n * 3ull, 4, -1, 1)), color(values(n * 4ull, 5, 0, 1)), uv(values(n * 2ull, 6, 0, 1)) {}
  uint32_t n;
  std::vector<float> a, b, na, nb, color, uv;
};
const Data& data() {
  static Data d(batchVertices());
  return d;
}

enum Program { kKeyFrame = 0, kLitKeyFrame = 1 };

void bind(cgvk::VertexProgram& p, Program which, const Data& d) {
  p.setInput("POSITION", d.a, 3);
  p.setInput("TEXCOORD1", d.b, 3);
  p.setInput("TEXCOORD0", d.uv, 2);
  p.setUniform("keyFrameBlend", {0.4f});
  p.setUniform("modelViewProj", std::span<const float>(kMatrix, 16));
  if (which == kKeyFrame) {
    p.setInput("COLOR", d.color, 4);
  } else {
    p.setInput("NORMAL", d.na, 3);
    p.setInput("TEXCOORD2", d.nb, 3);
    p.setUniform("light.eyePosition", std::span<const float>(kEye, 3));
    p.setUniform("light.lightPosition", std::span<const float>(kLight, 3));
    p.setUniform("light.lightColor", std::span<const float>(kLightColor, 4));
    p.setUniform("light.specularExponent", {12.0f});
    p.setUniform("light.ambient", {0.1f});
  }
}

cgvk::CompileOptions options(Program which) {
  cgvk::CompileOptions o;
  o.entry = which == kKeyFrame ? "C6E3v_keyFrame" : "C6E4v_litKeyFrame";
  o.computeLocalSize = envNumber("CGVK_BENCH_LOCAL_SIZE");
  return o;
}
const char* file(Program which) {
  return which == kKeyFrame ? "samples/keyframe/C6E3v_keyFrame.cg" : "samples/keyframe/C6E4v_litKeyFrame.cg";
}

// Bytes a run moves in the compute layout: each stream read or written once.
double streamBytes(const cgvk::Reflection& r) {
  double bytes = 0;
  for (const auto* list : {&r.inputs, &r.outputs})
    for (const cgvk::Varying& v : *list) bytes += v.computeStride;
  return bytes;
}

// The device's memory bandwidth in GB/s (CGVK_BENCH_PEAK_GB_PER_S), 0 when not given.
double peakGBPerSecond() {
  const char* env = std::getenv("CGVK_BENCH_PEAK_GB_PER_S");
  return env && *env ? std::strtod(env, nullptr) : 0.0;
}

// deviceSeconds: a run's mean time on the device (runs()), negative when not timed.
void report(benchmark::State& state, uint32_t n, double bytesPerVertex, double deviceSeconds = -1) {
  const double gigabytes = double(n) * bytesPerVertex * 1e-9;
  const double peak = peakGBPerSecond();
  state.counters["vertices_per_s"] = benchmark::Counter(double(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["GB_per_s"] = benchmark::Counter(gigabytes, benchmark::Counter::kIsIterationInvariantRate);
  if (peak > 0 && bytesPerVertex > 0)
    state.counters["of_peak"] = benchmark::Counter(gigabytes / peak, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes_per_vertex"] = bytesPerVertex;
  if (deviceSeconds <= 0) return;
  state.counters["device_ms"] = deviceSeconds * 1e3;
  if (bytesPerVertex <= 0) return;
  state.counters["device_GB_per_s"] = gigabytes / deviceSeconds;
  if (peak > 0) state.counters["device_of_peak"] = gigabytes / deviceSeconds / peak;
}

// Times the state's runs of p over n vertices; returns a run's mean time on
// the device (CGVK_BENCH_DEVICE_TIME), or a negative value when not timed.
double runs(benchmark::State& state, cgvk::VertexProgram& p, uint32_t n) {
  double deviceSeconds = 0;
  for (auto _ : state) {
    p.run(n);
    deviceSeconds += device()->lastDeviceSeconds();
  }
  return state.iterations() > 0 ? deviceSeconds / double(state.iterations()) : -1;
}

// Binds the program's data, runs it once (its buffers and descriptors made), then times its runs.
double timeRuns(benchmark::State& state, cgvk::VertexProgram& p, Program which, const Data& d) {
  bind(p, which, d);
  p.run(d.n);
  return runs(state, p, d.n);
}

// Arg 0: program; arg 1: 0 = Compute mode, 1 = Graphics (transform feedback).
void BM_Batch(benchmark::State& state) {
  const Program which = Program(state.range(0));
  const bool graphics = state.range(1) != 0;
  const Data& d = data();
  auto p = cgvk::VertexProgram::fromFile(device(), path(file(which)), options(which),
                                         {graphics ? cgvk::RunMode::Graphics : cgvk::RunMode::Compute});
  const double deviceSeconds = timeRuns(state, *p, which, d);
  report(state, d.n, graphics ? 0.0 : streamBytes(p->reflection()), deviceSeconds);
  state.SetLabel(std::string(options(which).entry) + (graphics ? " graphics" : " compute") + " on " +
                 device()->info().name + ", " + std::to_string(d.n) + " vertices");
}

// A run with its outputs read back: args program, mode (0 = Compute,
// 1 = Graphics) and how (0: output(), a new vector each, as cgvk-run does;
// 1: outputStrided() into arrays the caller keeps, as the C API does).
// GB_per_s counts the output values delivered. On a discrete GPU the
// outputs lie in its memory and the first read of each after a run copies
// it into host-cached memory.
void BM_RunAndRead(benchmark::State& state) {
  const Program which = Program(state.range(0));
  const bool graphics = state.range(1) != 0, kept = state.range(2) != 0;
  const Data& d = data();
  auto p = cgvk::VertexProgram::fromFile(device(), path(file(which)), options(which),
                                         {graphics ? cgvk::RunMode::Graphics : cgvk::RunMode::Compute});
  bind(*p, which, d);
  double bytes = 0;
  std::vector<std::vector<float>> arrays;
  for (const cgvk::Varying& v : p->reflection().outputs) {
    bytes += 4.0 * v.type.components();
    if (kept) arrays.emplace_back(size_t(d.n) * v.type.components());
  }
  auto runAndRead = [&] {
    p->run(d.n);
    const auto& outputs = p->reflection().outputs;
    for (size_t i = 0; i < outputs.size(); ++i) {
      if (kept) p->outputStrided(outputs[i].name, arrays[i].data(), outputs[i].type.components(), 0);
      else benchmark::DoNotOptimize(p->output(outputs[i].name).data());
    }
    benchmark::ClobberMemory();
  };
  runAndRead();  // buffers, host copies and the kept arrays' pages made before timing
  for (auto _ : state) runAndRead();
  report(state, d.n, bytes);
  state.SetLabel(std::string(options(which).entry) + (graphics ? " graphics" : " compute") + ", run and read" +
                 (kept ? " into kept arrays" : "") + ", on " + device()->info().name);
}

// The compute form's shape set by hand instead of by the device: args
// program, vertices an invocation (1, 2 or 4) and 64-bit stores (0 or 1).
// The runtime's own choice (BM_Batch) is 4 and 64-bit on CPUs, 1 and 32-bit
// on GPUs; this compares the others on the same device.
void BM_BatchShape(benchmark::State& state) {
  const Program which = Program(state.range(0));
  const Data& d = data();
  cgvk::CompileOptions o = options(which);
  o.computeVertices = uint32_t(state.range(1));
  o.computeWideStores = state.range(2) != 0;
  auto p = cgvk::VertexProgram::fromFile(device(), path(file(which)), o, {cgvk::RunMode::Compute});
  const double deviceSeconds = timeRuns(state, *p, which, d);
  report(state, d.n, streamBytes(p->reflection()), deviceSeconds);
  state.SetLabel(std::string(o.entry) + " compute, " + std::to_string(o.computeVertices) + " vertices an invocation, " +
                 (o.computeWideStores ? "64" : "32") + "-bit stores, on " + device()->info().name);
}

// The same math in plain C++, over the packed arrays the caller holds.
void keyFrameRange(const Data& d, float blend, float* pos, float* uv, float* color, size_t lo, size_t hi) {
  for (size_t v = lo; v < hi; ++v) {
    float p[3];
    for (int k = 0; k < 3; ++k) p[k] = d.a[v * 3 + k] + blend * (d.b[v * 3 + k] - d.a[v * 3 + k]);
    for (int r = 0; r < 4; ++r)
      pos[v * 4 + r] = kMatrix[r * 4] * p[0] + kMatrix[r * 4 + 1] * p[1] + kMatrix[r * 4 + 2] * p[2] + kMatrix[r * 4 + 3];
    uv[v * 2] = d.uv[v * 2];
    uv[v * 2 + 1] = d.uv[v * 2 + 1];
    for (int k = 0; k < 4; ++k) color[v * 4 + k] = d.color[v * 4 + k];
  }
}

inline void normalize3(float* x) {
  float l = 1.0f / std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  x[0] *= l, x[1] *= l, x[2] *= l;
}

void litKeyFrameRange(const Data& d, float blend, float* pos, float* uv, float* color, size_t lo, size_t hi) {
  for (size_t v = lo; v < hi; ++v) {
    float p[3], n[3], l[3], e[3], h[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = d.a[v * 3 + k] + blend * (d.b[v * 3 + k] - d.a[v * 3 + k]);
      n[k] = d.na[v * 3 + k] + blend * (d.nb[v * 3 + k] - d.na[v * 3 + k]);
    }
    normalize3(n);
    for (int r = 0; r < 4; ++r)
      pos[v * 4 + r] = kMatrix[r * 4] * p[0] + kMatrix[r * 4 + 1] * p[1] + kMatrix[r * 4 + 2] * p[2] + kMatrix[r * 4 + 3];
    uv[v * 2] = d.uv[v * 2];
    uv[v * 2 + 1] = d.uv[v * 2 + 1];
    for (int k = 0; k < 3; ++k) l[k] = kLight[k] - p[k], e[k] = kEye[k] - p[k];
    normalize3(l);
    normalize3(e);
    for (int k = 0; k < 3; ++k) h[k] = l[k] + e[k];
    normalize3(h);
    float diffuse = std::max(0.0f, l[0] * n[0] + l[1] * n[1] + l[2] * n[2]);
    float specular = std::pow(std::max(0.0f, h[0] * n[0] + h[1] * n[1] + h[2] * n[2]), 12.0f);
    for (int k = 0; k < 4; ++k) color[v * 4 + k] = kLightColor[k] * (0.1f + diffuse + specular);
  }
}

// A thread count argument: 0 is all cores.
unsigned threadsArg(const benchmark::State& state, int arg) {
  return state.range(arg) ? unsigned(state.range(arg)) : std::max(1u, std::thread::hardware_concurrency());
}

// Runs part(t) for each of `threads` shares: on the caller's thread for one,
// else on a thread each.
template <typename Part>
void onThreads(unsigned threads, Part part) {
  if (threads == 1) return part(0u);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(part, t);
  for (auto& th : pool) th.join();
}

// Arg 0: program; arg 1: threads (0 = all cores).
void BM_Native(benchmark::State& state) {
  const Program which = Program(state.range(0));
  const Data& d = data();
  const unsigned threads = threadsArg(state, 1);
  std::vector<float> pos(d.n * 4ull), uv(d.n * 2ull), color(d.n * 4ull);
  auto kernel = which == kKeyFrame ? keyFrameRange : litKeyFrameRange;
  for (auto _ : state) {
    onThreads(threads, [&](unsigned t) {
      kernel(d, 0.4f, pos.data(), uv.data(), color.data(), size_t(d.n) * t / threads, size_t(d.n) * (t + 1) / threads);
    });
    benchmark::DoNotOptimize(pos.data());
    benchmark::ClobberMemory();
  }
  const double bytes = which == kKeyFrame ? (12 + 12 + 16 + 8) + (16 + 8 + 16) : (12 * 4 + 8) + (16 + 8 + 16);
  report(state, d.n, bytes);
  state.SetLabel(std::string(options(which).entry) + " C++ -O3, " + std::to_string(threads) + " thread(s)");
}

// The machine's ceiling for C6E3v's bytes, with nothing computed: each
// thread sums its share of the four input arrays (48 bytes a vertex) and
// clears its share of the three output arrays with memset (40 bytes; glibc
// uses streaming stores for blocks this large). Arg: threads (0 = all cores).
void BM_NativeBandwidth(benchmark::State& state) {
  const Data& d = data();
  const unsigned threads = threadsArg(state, 0);
  std::vector<float> pos(d.n * 4ull), uv(d.n * 2ull), color(d.n * 4ull);
  std::vector<uint32_t> sums(threads);
  auto part = [&](unsigned t) {
    const size_t lo = size_t(d.n) * t / threads, hi = size_t(d.n) * (t + 1) / threads;
    uint32_t s = 0;  // integer sums of the bits, so the loop vectorizes
    for (const auto& [in, k] : {std::pair{&d.a, 3}, {&d.b, 3}, {&d.color, 4}, {&d.uv, 2}})
      for (size_t i = lo * k; i < hi * k; ++i) s += std::bit_cast<uint32_t>((*in)[i]);
    sums[t] = s;
    for (const auto& [out, k] : {std::pair{&pos, 4}, {&uv, 2}, {&color, 4}})
      std::memset(out->data() + lo * k, 0, (hi - lo) * k * sizeof(float));
  };
  for (auto _ : state) {
    onThreads(threads, part);
    benchmark::DoNotOptimize(sums.data());
    benchmark::DoNotOptimize(pos.data());
    benchmark::ClobberMemory();
  }
  report(state, d.n, 48 + 40);
  state.SetLabel("C6E3v's bytes, read and cleared, " + std::to_string(threads) + " thread(s)");
}

// The instructions of a module and those inside its functions.
std::pair<size_t, size_t> instructionCounts(const std::vector<uint32_t>& words) {
  size_t all = 0, body = 0;
  bool inFunction = false;
  for (size_t i = 5; i < words.size();) {
    uint32_t op = words[i] & 0xffff, len = words[i] >> 16;
    if (len == 0) break;
    ++all;
    if (op == 54) inFunction = true;  // OpFunction
    if (inFunction) ++body;
    if (op == 56) inFunction = false;  // OpFunctionEnd
    i += len;
  }
  return {all, body};
}

// C6E3v through the compute batch path with the SPIR-V of cgvk (arg 0) or
// glslang (arg 1, the seed source plus benchmarks/keyframe_batch.hlsl with
// the same interface, optimized by glslang), same runtime, same reflection.
void BM_GeneratedCode(benchmark::State& state) {
  static cgvk::bench::GlslangProcess process;
  const bool peer = state.range(0) != 0;
  const Data& d = data();
  cgvk::CompileOptions o = options(kKeyFrame);
  o.vertexMode = cgvk::VertexOutputMode::Compute;
  cgvk::CompileResult module = cgvk::compileFile(path(file(kKeyFrame)), o);
  if (peer) {
    std::string source = readFile(path(file(kKeyFrame))) + "\n" + readFile(path("benchmarks/keyframe_batch.hlsl"));
    module.spirv = cgvk::bench::glslangCompileEntry(source, "main", "batchMain", true);
  }
  auto counts = instructionCounts(module.spirv);
  if (const char* dir = std::getenv("CGVK_BENCH_DUMP"))
    writeModule(std::string(dir) + (peer ? "/glslang.spv" : "/cgvk.spv"), module.spirv);
  auto p = cgvk::VertexProgram::fromCompiledCompute(device(), module);
  bind(*p, kKeyFrame, d);
  p->run(d.n);
  // Both modules must compute the same values before their speeds compare.
  static std::vector<float> reference;
  std::vector<float> clip = p->output("oPosition");
  if (reference.empty()) reference = clip;
  for (size_t i = 0; i < clip.size(); ++i)
    if (std::fabs(clip[i] - reference[i]) > 1e-5f * std::max(1.0f, std::fabs(reference[i]))) {
      state.SkipWithError("cgvk's and glslang's modules disagree");
      return;
    }
  const double deviceSeconds = runs(state, *p, d.n);
  report(state, d.n, streamBytes(p->reflection()), deviceSeconds);
  state.counters["instructions"] = double(counts.first);
  state.counters["function_instructions"] = double(counts.second);
  state.SetLabel(std::string(peer ? "glslang" : "cgvk") + " SPIR-V, C6E3v compute on " + device()->info().name);
}

// A program that copies one float4 stream to another (16 bytes read, 16
// written a vertex), in the compute form.
std::shared_ptr<cgvk::VertexProgram> copyProgram() {
  cgvk::CompileOptions o;
  o.entry = "copy";
  return cgvk::VertexProgram::fromSource(device(), "float4 copy(float4 p : POSITION) : POSITION { return p; }",
                                         "copy.cg", o, {cgvk::RunMode::Compute});
}

// The bandwidth ceiling through the same runtime: the copy over the batch.
void BM_Copy(benchmark::State& state) {
  const Data& d = data();
  auto p = copyProgram();
  p->setInput("POSITION", d.color, 4);
  p->run(d.n);
  const double deviceSeconds = runs(state, *p, d.n);
  report(state, d.n, streamBytes(p->reflection()), deviceSeconds);
  state.SetLabel("float4 copy, compute on " + device()->info().name);
}

// What a run costs beyond its vertices: the float4 copy over one workgroup's
// 64 vertices, so the time is the command buffer's recording, its submit and
// the wait for the device.
void BM_EmptyRun(benchmark::State& state) {
  auto p = copyProgram();
  std::vector<float> v = values(64 * 4, 7, 0, 1);
  p->setInput("POSITION", v, 4);
  p->run(64);
  const double deviceSeconds = runs(state, *p, 64);
  if (deviceSeconds > 0) state.counters["device_us"] = deviceSeconds * 1e6;
  state.SetLabel("float4 copy of 64 vertices, compute on " + device()->info().name);
}

// Creating a device, then compiling a program and building its pipeline.
void BM_CreateDevice(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(cgvk::Device::create().get());
}
void BM_CreateProgram(benchmark::State& state) {
  const bool compute = state.range(0) != 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(cgvk::VertexProgram::fromFile(device(), path(file(kLitKeyFrame)), options(kLitKeyFrame),
                                                           {compute ? cgvk::RunMode::Compute : cgvk::RunMode::Graphics})
                                 .get());
  state.SetLabel(compute ? "C6E4v compute" : "C6E4v graphics");
}

// One small run end to end: bind 100 vertices, set a uniform, run, read an output.
void BM_SmallRun(benchmark::State& state) {
  const bool compute = state.range(0) != 0;
  Data d(100);
  auto p = cgvk::VertexProgram::fromFile(device(), path(file(kLitKeyFrame)), options(kLitKeyFrame),
                                         {compute ? cgvk::RunMode::Compute : cgvk::RunMode::Graphics});
  bind(*p, kLitKeyFrame, d);
  float blend = 0;
  for (auto _ : state) {
    bind(*p, kLitKeyFrame, d);
    p->setUniform("keyFrameBlend", {blend += 0.001f});
    p->run(100);
    benchmark::DoNotOptimize(p->output("color").data());
  }
  state.SetLabel(compute ? "C6E4v compute, 100 vertices" : "C6E4v graphics, 100 vertices");
}

}  // namespace

BENCHMARK(BM_Batch)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_RunAndRead)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_BatchShape)->ArgsProduct({{0, 1}, {1, 4}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_Native)->ArgsProduct({{0, 1}, {1, 0}})->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_NativeBandwidth)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_GeneratedCode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_Copy)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_EmptyRun)->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_CreateDevice)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CreateProgram)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmallRun)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->UseRealTime();

BENCHMARK_MAIN();
