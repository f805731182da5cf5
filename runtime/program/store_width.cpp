// The compute form's store width on a CPU device. llvmpipe stores a lane's
// words one at a time, whatever their width, and which width is faster
// depends on the processor: with the same Mesa 22.3 and LLVM 15, 64-bit
// stores took C6E3v's batch 25% to 40% less time than 32-bit ones on an
// AMD EPYC host and a third to a half more on two Intel Xeon hosts, C6E4v's
// alike (docs/performance.md, "lavapipe compute, the store width"). So the
// default follows the processor's vendor, CGVK_COMPUTE_STORE_BITS=32 or 64
// sets it, and CGVK_COMPUTE_STORE_BITS=probe times a probe with C6E3v's
// outputs in both widths at the device's first compute program (two
// pipelines and ten runs: 15 to 30 ms on two cores) and keeps the faster.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

#include "program/compute_program.h"
#include "vulkan/device.h"

namespace cgvk::program {
namespace {

// C6E3v's outputs (float4, float2, float4: 40 bytes a vertex) from two inputs.
constexpr const char* kProbe =
    "void probe(float4 p : POSITION, float2 t : TEXCOORD0, out float4 oP : POSITION,\n"
    "           out float2 oT : TEXCOORD0, out float4 oC : COLOR0) {\n"
    "  oP = p; oT = t; oC = p.wzyx;\n"
    "}\n";
constexpr uint32_t kProbeVertices = 1 << 14;  // a run of 0.13 to 0.3 ms on two cores
constexpr int kRounds = 4;                    // each form's fastest run of these counts
constexpr double kMargin = 1.05;              // 32-bit only where clearly faster

std::shared_ptr<VertexProgram> probe(const std::shared_ptr<vk::VulkanDevice>& device, bool wide,
                                     const std::vector<float>& values) {
  CompileOptions o;
  o.entry = "probe";
  o.vertexMode = VertexOutputMode::Compute;
  o.computeVertices = 4;
  o.computeWideStores = wide;
  o.computeLocalSize = cpuLocalSize(*device);
  CompileResult module = compile(kProbe, "store_probe.cg", o);
  if (!module.ok()) throw Error("the store-width probe did not compile");
  std::shared_ptr<VertexProgram> p = makeComputeProgram(device, std::move(module));
  p->setInput("POSITION", std::span<const float>(values), 4);
  p->setInput("TEXCOORD0", std::span<const float>(values).first(size_t(kProbeVertices) * 2), 2);
  p->run(kProbeVertices);  // buffers and descriptors made before timing
  return p;
}

double seconds(VertexProgram& p) {
  const auto start = std::chrono::steady_clock::now();
  p.run(kProbeVertices);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool measure(const std::shared_ptr<vk::VulkanDevice>& device) {
  std::vector<float> values(size_t(kProbeVertices) * 4);
  for (size_t i = 0; i < values.size(); ++i) values[i] = float(i % 1021) * 0.25f;
  try {
    std::shared_ptr<VertexProgram> forms[2] = {probe(device, false, values), probe(device, true, values)};
    double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int round = 0; round < kRounds; ++round)  // interleaved, so a busy moment costs both
      for (int wide = 0; wide < 2; ++wide) best[wide] = std::min(best[wide], seconds(*forms[wide]));
    return !(best[0] * kMargin < best[1]);
  } catch (const Error&) {
    return true;  // a probe that cannot run decides nothing: the default stands
  }
}

// The processor this runs on is Intel's (CPUID's vendor string).
bool intelProcessor() {
#if defined(__x86_64__) || defined(__i386__)
  unsigned max = 0, ebx = 0, ecx = 0, edx = 0;
  if (!__get_cpuid(0, &max, &ebx, &ecx, &edx)) return false;
  return ebx == 0x756e6547 && edx == 0x49656e69 && ecx == 0x6c65746e;  // "Genu" "ineI" "ntel"
#else
  return false;
#endif
}

}  // namespace

bool cpuWideStores(const std::shared_ptr<vk::VulkanDevice>& device) {
  if (!device->int64()) return false;
  const char* env = std::getenv("CGVK_COMPUTE_STORE_BITS");
  const std::string_view bits = env ? env : "";
  if (bits == "64") return true;
  if (bits == "32") return false;
  if (bits == "probe") return device->wideStores([&] { return measure(device); });
  if (!bits.empty()) throw Error("CGVK_COMPUTE_STORE_BITS is '" + std::string(bits) + "'; expected 32, 64 or probe");
  return !intelProcessor();
}

}  // namespace cgvk::program
