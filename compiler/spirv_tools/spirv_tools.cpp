// validate, optimize and disassemble through SPIRV-Tools.
#include <algorithm>
#include <unordered_map>

#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>
#include <spirv/unified1/spirv.hpp>

#include "spirv_tools/spirv_tools.h"

namespace cgvk::spirv_tools {

namespace {

struct TargetEnvInfo {
  TargetEnv env;
  const char* name;
  spv_target_env spv;
};

constexpr TargetEnvInfo kTargetEnvs[] = {
    {TargetEnv::Vulkan1_0, "vulkan1.0", SPV_ENV_VULKAN_1_0},
    {TargetEnv::Vulkan1_1, "vulkan1.1", SPV_ENV_VULKAN_1_1},
    {TargetEnv::Vulkan1_2, "vulkan1.2", SPV_ENV_VULKAN_1_2},
    {TargetEnv::Vulkan1_3, "vulkan1.3", SPV_ENV_VULKAN_1_3},
};

spv_target_env toSpv(TargetEnv env) {
  for (const auto& e : kTargetEnvs)
    if (e.env == env) return e.spv;
  return SPV_ENV_VULKAN_1_0;
}

// Keeps the first SPIRV-Tools message for the caller's one-line message; later
// ones are usually consequences of the first.
class Messages {
 public:
  spvtools::MessageConsumer consumer() {
    return [this](spv_message_level_t level, const char*, const spv_position_t& pos, const char* text) {
      const char* word = level <= SPV_MSG_ERROR ? "error" : level == SPV_MSG_WARNING ? "warning" : "info";
      std::string line = std::string(word) + ": " + text;
      // spirv-val puts the offending instruction on its own lines; keep only the summary.
      if (size_t nl = line.find('\n'); nl != std::string::npos) line.resize(nl);
      if (pos.index) line += " (word " + std::to_string(pos.index) + ")";
      if (level <= SPV_MSG_ERROR && firstError_.empty()) firstError_ = line;
      if (firstAny_.empty()) firstAny_ = line;
    };
  }
  // The first error, else the first message of any level, else `fallback`.
  std::string first(const char* fallback) const {
    return !firstError_.empty() ? firstError_ : !firstAny_.empty() ? firstAny_ : fallback;
  }

 private:
  std::string firstError_;
  std::string firstAny_;
};

void setMessage(std::string* message, std::string text) {
  if (message) *message = std::move(text);
}

// A module shorter than its five-word header cannot be handed to any tool.
bool hasHeader(const std::vector<uint32_t>& spirv, std::string* message) {
  if (spirv.size() >= 5 && spirv[0] == 0x07230203u) return true;
  setMessage(message, spirv.size() < 5 ? "not a SPIR-V module: " + std::to_string(spirv.size()) +
                                             " words, shorter than the 5-word header"
                                       : "not a SPIR-V module: bad magic number");
  return false;
}

// What a module holds that decides which of the -O1 passes can change it.
struct ModuleShape {
  bool calls = false;          // OpFunctionCall: inlining, dead functions
  bool returns = false;        // a function with several returns: merged before inlining
  bool kills = false;          // OpKill: wrapped in a function before inlining
  bool privates = false;       // Private variables read (loaded, chained into): private-to-local
  bool localLoads = false;     // loads of whole Function variables: stored values to forward
  bool compositeLocals = false;  // struct or array locals read, or functions returning them
  bool localChains = false;    // access chains into Function variables
  bool branches = false;       // more than one block in some function: SSA across blocks, dead branches
  bool inlineTooLarge = false;  // inlining every call would pass kMaxInlinedInstructions
  bool emits = false;          // OpEmitVertex, OpEndPrimitive: a geometry program's outputs are stored more than once
};

// The most instructions -O1's inliner may make of a module: calls nested two
// to a level double the code per level, which a program can make 2^30. Past
// it the calls stay calls.
constexpr uint64_t kMaxInlinedInstructions = 1u << 20;

// Instructions of `fn` with every call inlined, saturating past the limit.
uint64_t inlinedSize(uint32_t fn, const std::unordered_map<uint32_t, std::pair<uint64_t, std::vector<uint32_t>>>& body,
                     std::unordered_map<uint32_t, uint64_t>& memo) {
  if (auto it = memo.find(fn); it != memo.end()) return it->second;
  memo[fn] = kMaxInlinedInstructions + 1;  // a cycle (never valid SPIR-V for Vulkan) stays over
  auto it = body.find(fn);
  uint64_t n = it == body.end() ? 0 : it->second.first;
  if (it != body.end())
    for (uint32_t callee : it->second.second) n = std::min(n + inlinedSize(callee, body, memo), kMaxInlinedInstructions + 1);
  memo[fn] = n;
  return n;
}

ModuleShape shapeOf(const std::vector<uint32_t>& words) {
  ModuleShape m;
  // By id: 1 for an OpTypeStruct or OpTypeArray, 2 for a pointer type into
  // Function storage, 3 for a Function variable, 4 for a Function pointer
  // type to a struct or array, 5 for a variable of one, 6 for a Private
  // variable. Variables only ever stored to are no work for the passes
  // (straight_line.cpp drops them, as spirv-opt's dead-code pass does).
  std::vector<uint8_t> kind;
  auto is = [&](uint32_t id, uint8_t k) { return id < kind.size() && kind[id] == k; };
  if (words.size() >= 5) kind.resize(words[3]);
  int returnsHere = 0;  // in the current function
  // Per function: its instruction count and the functions it calls.
  std::unordered_map<uint32_t, std::pair<uint64_t, std::vector<uint32_t>>> body;
  std::vector<uint32_t> entries;
  uint32_t current = 0;
  for (size_t i = 5; i < words.size();) {
    uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) break;  // validated modules never do this
    const uint32_t* w = &words[i];
    if (current) ++body[current].first;
    switch (w[0] & 0xffffu) {
      case spv::OpEntryPoint:
        if (count >= 3) entries.push_back(w[2]);
        break;
      case spv::OpFunctionEnd: current = 0; break;
      case spv::OpFunctionCall:
        m.calls = true;
        if (current && count >= 4) body[current].second.push_back(w[3]);
        break;
      case spv::OpKill: m.kills = true; break;
      case spv::OpEmitVertex:
      case spv::OpEndPrimitive: m.emits = true; break;
      case spv::OpTypeStruct:
      case spv::OpTypeArray:
        if (count >= 2 && w[1] < kind.size()) kind[w[1]] = 1;
        break;
      case spv::OpTypePointer:
        if (count >= 4 && w[2] == spv::StorageClassFunction && w[1] < kind.size()) kind[w[1]] = is(w[3], 1) ? 4 : 2;
        break;
      case spv::OpFunction:
        if (count >= 3) current = w[2];
        if (count >= 2 && is(w[1], 1)) m.compositeLocals = true;
        returnsHere = 0;
        break;
      case spv::OpReturn:
      case spv::OpReturnValue: m.returns |= ++returnsHere > 1; break;
      case spv::OpAccessChain:
      case spv::OpInBoundsAccessChain:
        if (count >= 2 && (is(w[1], 2) || is(w[1], 4))) m.localChains = true;
        if (count >= 4) {
          m.compositeLocals |= is(w[3], 5);
          m.privates |= is(w[3], 6);
        }
        break;
      case spv::OpBranchConditional:
      case spv::OpSwitch:
      case spv::OpLoopMerge: m.branches = true; break;
      case spv::OpVariable:
        if (count >= 4 && w[3] == spv::StorageClassPrivate && w[2] < kind.size()) kind[w[2]] = 6;
        if (count >= 4 && w[3] == spv::StorageClassFunction && w[2] < kind.size()) kind[w[2]] = is(w[1], 4) ? 5 : 3;
        break;
      case spv::OpLoad:
        if (count >= 4) {
          m.localLoads |= is(w[3], 3) || is(w[3], 5);
          m.compositeLocals |= is(w[3], 5);
          m.privates |= is(w[3], 6);
        }
        break;
      default: break;
    }
    i += count;
  }
  std::unordered_map<uint32_t, uint64_t> memo;
  for (uint32_t e : entries) m.inlineTooLarge |= m.calls && inlinedSize(e, body, memo) > kMaxInlinedInstructions;
  return m;
}

// -O1: cheap cleanups that turn the front end's variables into SSA values and
// drop what is dead, without the loop, if-conversion and vector passes of -O2.
// Chosen from the start of spirv-opt's performance recipe (optimizer.cpp),
// less the passes that changed no module of the samples and the conformance
// suite (dead functions before inlining: the front end emits only called
// ones; single-store elimination; CFG cleanup), and less those the module
// gives nothing to: each pass costs its analyses even when it changes nothing.
// Inlining adds no blocks when every function has one (the front end puts a
// function's return at its end), so without branches there is no SSA to
// build across blocks and no branch or block to fold.
void registerLightPasses(spvtools::Optimizer& opt, const std::vector<uint32_t>& in) {
  ModuleShape m = shapeOf(in);
  if (m.calls && !m.inlineTooLarge) {
    if (m.kills) opt.RegisterPass(spvtools::CreateWrapOpKillPass());
    // Merge-return refuses unreachable blocks (a loop whose body always
    // returns leaves its continue block unreached): dead-branch
    // elimination removes them first, as in spirv-opt's own recipes.
    if (m.returns) opt.RegisterPass(spvtools::CreateDeadBranchElimPass()).RegisterPass(spvtools::CreateMergeReturnPass());
    opt.RegisterPass(spvtools::CreateInlineExhaustivePass())
        .RegisterPass(spvtools::CreateEliminateDeadFunctionsPass());
  }
  if (m.privates) opt.RegisterPass(spvtools::CreatePrivateToLocalPass());
  // The front end forwards what it stored within a block itself (ModuleBuilder);
  // inlining, private-to-local and the composite passes make new loads.
  if (m.localLoads || m.calls || m.privates || m.compositeLocals || m.localChains)
    opt.RegisterPass(spvtools::CreateLocalSingleBlockLoadStoreElimPass());
  if (m.compositeLocals) opt.RegisterPass(spvtools::CreateScalarReplacementPass());
  // Scalar replacement makes access chains of its own.
  if (m.localChains || m.compositeLocals) opt.RegisterPass(spvtools::CreateLocalAccessChainConvertPass());
  // ... and for the loads and stores that scalar replacement and access chain
  // conversion leave, after single-block elimination ran.
  if (m.branches || m.compositeLocals || m.localChains) opt.RegisterPass(spvtools::CreateSSARewritePass());
  if (m.compositeLocals) opt.RegisterPass(spvtools::CreateCopyPropagateArraysPass());
  opt.RegisterPass(spvtools::CreateSimplificationPass());
  if (m.branches) opt.RegisterPass(spvtools::CreateDeadBranchElimPass()).RegisterPass(spvtools::CreateBlockMergePass());
  opt.RegisterPass(spvtools::CreateAggressiveDCEPass());
}

// What registerLightPasses would give only simplification and ADCE:
// simplifyStraightLine does their work on such a module.
bool straightLine(const ModuleShape& m) {
  return !m.calls && !m.returns && !m.kills && !m.privates && !m.localLoads && !m.compositeLocals &&
         !m.localChains && !m.branches && !m.emits;
}

// spirv-opt's loop unroller only unrolls loops that carry the Unroll hint
// (optimizer.hpp, CreateLoopUnrollPass), and Cg has no way to write one. -O3
// wants every loop the unroller can prove safe, so it sets the hint on each
// OpLoopMerge that does not ask for DontUnroll, and clears it afterwards from
// loops that remain, so that drivers see the loops as the program wrote them.
// Returns whether any loop carried the hint before.
bool setUnrollHints(std::vector<uint32_t>& words, bool on) {
  bool had = false;
  for (size_t i = 5; i < words.size();) {
    uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) break;  // validated modules never do this
    // OpLoopMerge %merge %continue LoopControl [parameters]
    if ((words[i] & 0xffffu) == spv::OpLoopMerge && count >= 4) {
      uint32_t& control = words[i + 3];
      had |= (control & spv::LoopControlUnrollMask) != 0;
      if (on && !(control & spv::LoopControlDontUnrollMask)) control |= spv::LoopControlUnrollMask;
      if (!on) control &= ~static_cast<uint32_t>(spv::LoopControlUnrollMask);
    }
    i += count;
  }
  return had;
}

}  // namespace

std::optional<TargetEnv> parseTargetEnv(std::string_view name) {
  for (const auto& e : kTargetEnvs)
    if (name == e.name) return e.env;
  return std::nullopt;
}

const char* targetEnvName(TargetEnv env) {
  for (const auto& e : kTargetEnvs)
    if (e.env == env) return e.name;
  return "vulkan1.0";
}

bool validate(const std::vector<uint32_t>& spirv, TargetEnv env, std::string* message) {
  if (!hasHeader(spirv, message)) return false;
  spvtools::SpirvTools tools(toSpv(env));
  Messages msgs;
  tools.SetMessageConsumer(msgs.consumer());
  // glslang's SpirvToolsValidate: relaxed block layout only for HLSL offsets,
  // scalar layout only with GL_EXT_scalar_block_layout; Cg uses neither.
  spvtools::ValidatorOptions options;
  options.SetRelaxBlockLayout(false);
  options.SetScalarBlockLayout(false);
  options.SetWorkgroupScalarBlockLayout(false);
  // Friendly names (%float rather than %12) cost time superlinear in the
  // module's size (7.6 s of 8 for a 16,000-line program), so the common,
  // valid case goes without them; a rejected module is checked again with
  // them for a readable message.
  options.SetFriendlyNames(false);
  if (tools.Validate(spirv.data(), spirv.size(), options)) return true;
  msgs = Messages();
  tools.SetMessageConsumer(msgs.consumer());
  options.SetFriendlyNames(true);
  tools.Validate(spirv.data(), spirv.size(), options);
  setMessage(message, msgs.first("spirv-val rejected the module"));
  return false;
}

namespace {

// Runs the passes `registerPasses` adds over a valid module.
bool runPasses(const std::vector<uint32_t>& in,
               void (*registerPasses)(spvtools::Optimizer&, const std::vector<uint32_t>& in), TargetEnv env,
               std::vector<uint32_t>* out, std::string* message) {
  spvtools::Optimizer opt(toSpv(env));
  Messages msgs;
  opt.SetMessageConsumer(msgs.consumer());
  registerPasses(opt, in);
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);  // the caller validated, with our options
  out->clear();
  if (opt.Run(in.data(), in.size(), out, options)) return true;
  setMessage(message, "spirv-opt failed: " + msgs.first("no message"));
  return false;
}

void registerPerformancePasses(spvtools::Optimizer& opt, const std::vector<uint32_t>&) {
  opt.RegisterPerformancePasses();
}

// The light passes bring loops into the form the unroller needs (SSA
// induction variables), cheaply enough to measure the unrolled size before
// the expensive passes see it.
void registerLightAndUnroll(spvtools::Optimizer& opt, const std::vector<uint32_t>& in) {
  registerLightPasses(opt, in);
  opt.RegisterPass(spvtools::CreateLoopUnrollPass(true));
}

// -O3: unroll every loop the unroller can prove safe, then -O. A module that
// unrolling grows past kMaxUnrollGrowth gets -O2 instead, before -O spends
// minutes on it.
bool optimizeWithUnrolling(const std::vector<uint32_t>& spirv, TargetEnv env, std::vector<uint32_t>* out,
                           std::string* message) {
  std::vector<uint32_t> hinted = spirv;
  bool programHints = setUnrollHints(hinted, true);
  std::vector<uint32_t> unrolled;
  if (!runPasses(hinted, registerLightAndUnroll, env, &unrolled, message)) return false;
  if (unrolled.size() > kMaxUnrollGrowth * spirv.size())
    return runPasses(spirv, registerPerformancePasses, env, out, message);
  // -O unrolls hinted loops too; the loops left now stay loops.
  if (!programHints) setUnrollHints(unrolled, false);
  return runPasses(unrolled, registerPerformancePasses, env, out, message);
}

// -O1 of a straight-line module through cgvk's own passes, into `out`;
// false when the module is not one or has what only spirv-opt folds.
bool ownPasses(const std::vector<uint32_t>& spirv, int level, std::vector<uint32_t>* out) {
  if (level != 1 || !hasHeader(spirv, nullptr) || !straightLine(shapeOf(spirv))) return false;
  *out = spirv;
  return simplifyStraightLine(*out);
}

bool validOptimized(std::vector<uint32_t>& spirv, std::vector<uint32_t>& out, int level, TargetEnv env,
                    std::string* message) {
  std::string why;
  if (!validate(out, env, &why)) {
    setMessage(message, "module is invalid after optimization at -O" + std::to_string(level) + ": " + why);
    return false;
  }
  spirv = std::move(out);
  return true;
}

// Levels (docs/cgc.md, "Optimization"):
//   0  nothing: the module exactly as the front end emitted it
//   1  registerLightPasses: inlining, SSA, constant folding, dead code
//      (simplifyStraightLine instead, where it does the same)
//   2  spirv-opt -O (RegisterPerformancePasses)
//   3  full unrolling of every loop whose trip count spirv-opt can compute
//      (see setUnrollHints), then -O to fold what the unrolled bodies expose;
//      -O2 when unrolling grows the module past kMaxUnrollGrowth
bool spirvOpt(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message,
              bool validateResult = true) {
  if (level < 0 || level > kMaxOptimizationLevel) {
    setMessage(message, "optimization level " + std::to_string(level) + " is not one of 0..3");
    return false;
  }
  if (level == 0) return true;
  // spirv-opt's -O inlines every call: a module that would grow past the
  // inlining limit gets -O1's passes, which then leave its calls.
  if (level > 1 && shapeOf(spirv).inlineTooLarge) level = 1;
  std::vector<uint32_t> out;
  bool ran = level == 1   ? runPasses(spirv, registerLightPasses, env, &out, message)
             : level == 2 ? runPasses(spirv, registerPerformancePasses, env, &out, message)
                          : optimizeWithUnrolling(spirv, env, &out, message);
  if (!ran) return false;
  if (validateResult) return validOptimized(spirv, out, level, env, message);
  spirv = std::move(out);
  return true;
}

}  // namespace

bool optimizeValidated(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message) {
  std::vector<uint32_t> out;
  if (ownPasses(spirv, level, &out)) return validOptimized(spirv, out, level, env, message);
  return spirvOpt(spirv, level, env, message);
}

bool validateAndOptimize(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message,
                         bool* invalidInput) {
  *invalidInput = false;
  if (level == 0) {
    *invalidInput = !validate(spirv, env, message);
    return !*invalidInput;
  }
  // The module is validated once, after the passes (cgvk's own or
  // spirv-opt's): a third of the whole compile saved. The front end's module
  // is validated after all when they fail or their result does, to say which
  // is at fault. spirv-opt assumes valid input, as glslang gives it its
  // modules unvalidated; the fuzzers hold the front end's modules valid
  // (docs/robustness.md).
  // Either way `spirv` stays the front end's module unless the result passes.
  std::vector<uint32_t> out;
  std::string why;
  if (ownPasses(spirv, level, &out) ? validOptimized(spirv, out, level, env, &why) : spirvOpt(spirv, level, env, &why))
    return true;
  *invalidInput = !validate(spirv, env, message);
  if (!*invalidInput) setMessage(message, why);
  return false;
}

bool optimizeUnvalidated(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message) {
  std::vector<uint32_t> out;
  if (ownPasses(spirv, level, &out)) {
    spirv = std::move(out);
    return true;
  }
  return spirvOpt(spirv, level, env, message, false);
}

bool optimize(std::vector<uint32_t>& spirv, int level, TargetEnv env, std::string* message) {
  // The optimizer assumes valid input; an invalid module could crash it.
  std::string why;
  if (!validate(spirv, env, &why)) {
    setMessage(message, "module is invalid before optimization: " + why);
    return false;
  }
  return optimizeValidated(spirv, level, env, message);
}

std::string disassemble(const std::vector<uint32_t>& spirv, std::string* message) {
  if (!hasHeader(spirv, message)) return {};
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_6);
  Messages msgs;
  tools.SetMessageConsumer(msgs.consumer());
  std::string text;
  // spirv-dis's defaults: names from OpName instead of %12, operands aligned.
  const uint32_t options = SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT;
  if (!tools.Disassemble(spirv, &text, options)) {
    setMessage(message, msgs.first("spirv-dis could not read the module"));
    return {};
  }
  return text;
}

}  // namespace cgvk::spirv_tools
