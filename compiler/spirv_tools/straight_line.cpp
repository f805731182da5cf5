// cgvk's own -O1 for straight-line modules: what spirv-opt's simplification
// and aggressive dead-code passes do to the front end's output when every
// function is one block and no local is read back (docs/performance.md,
// "-O1"). The module is parsed once with SPIRV-Tools' binary parser, which
// says which operands are ids; the passes then work on the words in place:
//
//   1. fold arithmetic on 32-bit constants, constructs of constants,
//      extracts from them and conversions of them into constants (new ones
//      go before the first function), move a negation into a constant
//      factor (and into the constant of a product, quotient, sum or
//      difference it negates), turn a division by a constant into a
//      product, and merge a constant factor or divisor into the product or
//      quotient it scales,
//   2. forward a member of a composite the module constructed or shuffled
//      (OpCompositeExtract of OpCompositeConstruct or OpVectorShuffle),
//   3. fuse a multiply with the add or subtract that uses it into
//      GLSL.std.450 Fma, as spirv-opt's folding rules do,
//   4. keep only what the entry point and the stores to its outputs need:
//      values nothing uses, locals only ever stored to, and the types,
//      constants, names and decorations left without users go.
// A module with anything else spirv-opt would fold is declined (foldable)
// and goes to spirv-opt.
#include <spirv-tools/libspirv.h>
#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "spirv_tools/spirv_tools.h"

namespace cgvk::spirv_tools {

namespace {

struct Inst {
  uint32_t begin = 0;   // first word in Module::words
  uint16_t count = 0;   // words
  uint16_t opcode = 0;
  uint32_t type = 0, result = 0;
  uint32_t firstUse = 0, numUses = 0;  // positions (word offsets from begin) of id operands in Module::uses
  bool inFunction = false;
  bool hoisted = false;  // a constant the passes made: emitted before the first function
  uint32_t word3 = 0;    // an OpExtInst's set
};

struct Module {
  std::vector<uint32_t> words;  // the input, then the words of rewritten instructions
  std::vector<Inst> insts;
  std::vector<uint16_t> uses;   // id-operand positions, per instruction (result ids left out)
  uint32_t bound = 0;
  uint32_t next = 5;  // where the parser's next instruction begins
  bool inFunction = false;

  uint32_t& word(const Inst& i, uint32_t k) { return words[i.begin + k]; }
};

bool isIdOperand(spv_operand_type_t t) {
  return t == SPV_OPERAND_TYPE_ID || t == SPV_OPERAND_TYPE_TYPE_ID || t == SPV_OPERAND_TYPE_SCOPE_ID ||
         t == SPV_OPERAND_TYPE_MEMORY_SEMANTICS_ID;
}

spv_result_t onInstruction(void* user, const spv_parsed_instruction_t* p) {
  auto& m = *static_cast<Module*>(user);
  Inst inst;
  inst.begin = m.next;
  m.next += p->num_words;
  inst.count = p->num_words;
  if (p->num_words > 3) inst.word3 = p->words[3];
  inst.opcode = p->opcode;
  inst.type = p->type_id;
  inst.result = p->result_id;
  if (p->opcode == spv::OpFunction) m.inFunction = true;
  inst.inFunction = m.inFunction;
  if (p->opcode == spv::OpFunctionEnd) m.inFunction = false;
  inst.firstUse = static_cast<uint32_t>(m.uses.size());
  for (uint16_t k = 0; k < p->num_operands; ++k) {
    const spv_parsed_operand_t& o = p->operands[k];
    if (isIdOperand(o.type)) m.uses.push_back(o.offset);
  }
  inst.numUses = static_cast<uint32_t>(m.uses.size()) - inst.firstUse;
  m.insts.push_back(inst);
  return SPV_SUCCESS;
}

// Opcodes that compute a value and do nothing else: unused, they can go.
bool isPure(const Inst& i, uint32_t glsl) {
  uint16_t op = i.opcode;
  if (op == spv::OpExtInst) return glsl && i.count >= 5 && i.word3 == glsl;  // GLSL.std.450 is all values
  return op == spv::OpLoad || op == spv::OpAccessChain || op == spv::OpInBoundsAccessChain || op == spv::OpPhi ||
         op == spv::OpUndef || (op >= spv::OpVectorExtractDynamic && op <= spv::OpTranspose) ||
         (op >= spv::OpSampledImage && op <= spv::OpImageQuerySamples && op != spv::OpImageWrite) ||
         (op >= spv::OpConvertFToU && op <= spv::OpBitcast) || (op >= spv::OpSNegate && op <= spv::OpBitCount) ||
         (op >= spv::OpDPdx && op <= spv::OpFwidthCoarse);
}

// Module-scope declarations that stay only while something uses them.
bool isDeclaration(uint16_t op) {
  return (op >= spv::OpTypeVoid && op <= spv::OpTypeForwardPointer) ||
         (op >= spv::OpConstantTrue && op <= spv::OpSpecConstantOp) || op == spv::OpUndef;
}

// Instructions that only describe another id: kept while it is.
bool describes(uint16_t op) {
  return op == spv::OpName || op == spv::OpMemberName || op == spv::OpDecorate || op == spv::OpMemberDecorate;
}

// The GLSL.std.450 calls spirv-opt folds on float constants
// (const_folding_rules.cpp, FoldFTranscendentalUnary and ...Binary): each
// component computed in double and rounded to float.
struct Transcendental {
  uint32_t number;
  double (*unary)(double);
  double (*binary)(double, double);
};
constexpr Transcendental kTranscendentals[] = {
    {GLSLstd450Sin, [](double x) { return std::sin(x); }, nullptr},
    {GLSLstd450Cos, [](double x) { return std::cos(x); }, nullptr},
    {GLSLstd450Tan, [](double x) { return std::tan(x); }, nullptr},
    {GLSLstd450Asin, [](double x) { return std::asin(x); }, nullptr},
    {GLSLstd450Acos, [](double x) { return std::acos(x); }, nullptr},
    {GLSLstd450Atan, [](double x) { return std::atan(x); }, nullptr},
    {GLSLstd450Exp, [](double x) { return std::exp(x); }, nullptr},
    {GLSLstd450Log, [](double x) { return std::log(x); }, nullptr},
    {GLSLstd450Exp2, [](double x) { return std::exp2(x); }, nullptr},
    {GLSLstd450Log2, [](double x) { return std::log2(x); }, nullptr},
    {GLSLstd450Sqrt, [](double x) { return std::sqrt(x); }, nullptr},
    {GLSLstd450Atan2, nullptr, [](double y, double x) { return std::atan2(y, x); }},
    {GLSLstd450Pow, nullptr, [](double x, double y) { return std::pow(x, y); }},
};

// What spirv-opt leaves as it is even when every operand is a constant:
// a module with these on constants is no reason to give it spirv-opt.
bool keptOnConstants(const Inst& i, const std::vector<uint32_t>& words) {
  switch (i.opcode) {
    case spv::OpMatrixTimesMatrix:
    case spv::OpMatrixTimesScalar:
    case spv::OpOuterProduct:
    case spv::OpFMod:
    case spv::OpFRem:
      return true;
    case spv::OpExtInst: {
      // Of GLSL.std.450 (isPure checked the set): the transcendentals
      // above, FMix and the minimum, maximum and clamp functions fold.
      const uint32_t number = words[i.begin + 4];
      for (const Transcendental& t : kTranscendentals)
        if (t.number == number) return false;
      return number != GLSLstd450FMix && number != GLSLstd450FMin && number != GLSLstd450UMin &&
             number != GLSLstd450SMin && number != GLSLstd450FMax && number != GLSLstd450UMax &&
             number != GLSLstd450SMax && number != GLSLstd450FClamp && number != GLSLstd450UClamp &&
             number != GLSLstd450SClamp;
    }
    default:
      return false;
  }
}

class StraightLine {
 public:
  explicit StraightLine(Module& m) : m_(m), def_(m.bound, -1), repl_(m.bound, 0) {
    // New constants are appended: references into the list must stay valid.
    m_.insts.reserve(m_.insts.size() * 2 + 64);
    for (size_t n = 0; n < m_.insts.size(); ++n) {
      const Inst& i = m_.insts[n];
      if (i.result && i.result < m_.bound) def_[i.result] = static_cast<int32_t>(n);
      if (i.opcode == spv::OpExtInstImport && i.count >= 3 &&
          std::strncmp(reinterpret_cast<const char*>(&m_.word(i, 2)), "GLSL.std.450", (i.count - 2) * 4) == 0)
        glsl_ = i.result;
      if (i.opcode == spv::OpDecorate && i.count >= 3 && m_.word(i, 2) == spv::DecorationNoContraction &&
          m_.word(i, 1) < m_.bound)
        noContraction_.push_back(m_.word(i, 1));
    }
  }

  // False when the module has what spirv-opt's simplification would fold
  // and these passes do not: the caller gives it to spirv-opt instead.
  bool run() {
    // Before the rewrites too: a fused multiply by 1 hides the product
    // (the operations on constants the passes fold themselves).
    for (const Inst& i : m_.insts)
      if (i.inFunction && foldable(i, false)) return false;
    for (size_t n = 0; n < m_.insts.size(); ++n) {
      forwardUses(n);
      Inst& i = m_.insts[n];
      if (!i.inFunction) continue;
      if (foldConstant(i)) continue;
      if (identity(i)) continue;
      negateInto(i);
      moveNegation(i);
      mergeConstants(i);
      mergeChain(i);
      if (i.opcode == spv::OpCompositeExtract) forwardMember(i);
      else if (i.opcode == spv::OpFAdd || i.opcode == spv::OpFSub) fuseMultiply(n);
    }
    markLive();
    for (size_t n = 0; n < m_.insts.size(); ++n)
      if (live_[n] && m_.insts[n].inFunction && foldable(m_.insts[n], true)) return false;
    return true;
  }

  // The module again, less what is dead.
  std::vector<uint32_t> emit() {
    std::vector<uint32_t> out(m_.words.begin(), m_.words.begin() + 5);
    out[3] = m_.bound;
    out.reserve(m_.words.size());
    bool importPlaced = !newGlsl_, hoistedPlaced = false;
    for (size_t n = 0; n < m_.insts.size(); ++n) {
      const Inst& i = m_.insts[n];
      if (i.hoisted) continue;
      if (i.opcode == spv::OpFunction && !hoistedPlaced) {
        for (size_t k = n; k < m_.insts.size(); ++k)
          if (m_.insts[k].hoisted && live_[k])
            out.insert(out.end(), m_.words.begin() + m_.insts[k].begin,
                       m_.words.begin() + m_.insts[k].begin + m_.insts[k].count);
        hoistedPlaced = true;
      }
      if (!importPlaced && i.opcode != spv::OpCapability && i.opcode != spv::OpExtension &&
          i.opcode != spv::OpExtInstImport) {
        // OpExtInstImport "GLSL.std.450": 3 words of name, NUL-padded.
        out.insert(out.end(), {(6u << 16) | spv::OpExtInstImport, newGlsl_, 0x4c534c47u, 0x6474732eu, 0x3035342eu, 0u});
        importPlaced = true;
      }
      if (live_[n]) out.insert(out.end(), m_.words.begin() + i.begin, m_.words.begin() + i.begin + i.count);
    }
    return out;
  }

 private:
  const Inst* defOf(uint32_t id) const {
    return id < def_.size() && def_[id] >= 0 ? &m_.insts[static_cast<size_t>(def_[id])] : nullptr;
  }

  uint32_t componentsOf(uint32_t valueId) const {
    const Inst* v = defOf(valueId);
    const Inst* t = v ? defOf(v->type) : nullptr;
    return t && t->opcode == spv::OpTypeVector && t->count >= 4 ? m_.words[t->begin + 3] : 1;
  }

  bool contractible(uint32_t id) const {
    for (uint32_t d : noContraction_)
      if (d == id) return false;
    return true;
  }

  void forwardUses(size_t n) {
    Inst& i = m_.insts[n];
    for (uint32_t k = 0; k < i.numUses; ++k) {
      uint32_t& id = m_.word(i, m_.uses[i.firstUse + k]);
      if (id < repl_.size() && repl_[id]) id = repl_[id];
    }
  }

  // %r = OpCompositeExtract %t %s k where %s = OpVectorShuffle %a %b c...:
  // component c[k] of %a, or of %b past %a's components.
  bool throughShuffle(Inst& i) {
    if (i.count != 5) return false;
    const Inst* s = defOf(m_.word(i, 3));
    if (!s || s->opcode != spv::OpVectorShuffle || s->count < 5) return false;
    uint32_t k = m_.word(i, 4);
    if (k >= s->count - 5u) return false;
    uint32_t c = m_.words[s->begin + 5 + k];
    uint32_t a = m_.words[s->begin + 3], b = m_.words[s->begin + 4], na = componentsOf(a);
    if (c == 0xffffffffu || c >= na + componentsOf(b)) return false;  // undefined component
    m_.word(i, 3) = c < na ? a : b;
    m_.word(i, 4) = c < na ? c : c - na;
    return true;
  }

  // %r = OpCompositeExtract %t %c k... where %c = OpCompositeConstruct: %r is
  // the constructor's operand (or a member of it).
  void forwardMember(Inst& i) {
    while (throughShuffle(i)) {
    }
    if (i.count < 5) return;
    const Inst* c = defOf(m_.word(i, 3));
    if (!c || c->opcode != spv::OpCompositeConstruct) return;
    const Inst* ct = defOf(c->type);
    if (!ct) return;
    uint32_t index = m_.word(i, 4);
    uint32_t operands = c->count - 3u;
    if (ct->opcode != spv::OpTypeVector) {
      if (index >= operands) return;
      uint32_t member = m_.words[c->begin + 3 + index];
      if (i.count == 5) {
        repl_[i.result] = member;
        return;
      }
      // The remaining indices, into the member.
      std::vector<uint32_t> w(m_.words.begin() + i.begin, m_.words.begin() + i.begin + i.count);
      w.erase(w.begin() + 4);
      w[0] = (static_cast<uint32_t>(w.size()) << 16) | spv::OpCompositeExtract;
      w[3] = member;
      replace(i, w, {1, 3});
      forwardMember(i);
      return;
    }
    for (uint32_t k = 0, first = 0; k < operands; ++k) {
      uint32_t part = m_.words[c->begin + 3 + k];
      uint32_t size = componentsOf(part);
      if (index < first + size) {
        if (size == 1) {
          if (i.count == 5) repl_[i.result] = part;
        } else {
          m_.word(i, 3) = part;
          m_.word(i, 4) = index - first;
          forwardMember(i);
        }
        return;
      }
      first += size;
    }
  }

  // (x * y) + a and a + (x * y): Fma x y a. (x * y) - a: Fma x y -a.
  // a - (x * y): Fma -x y a. The first operand is tried first, as in
  // spirv-opt's MergeMulAddArithmetic and MergeMulSubArithmetic.
  void fuseMultiply(size_t n) {
    Inst& i = m_.insts[n];
    if (i.count != 5 || !contractible(i.result) || sharesFactor(i)) return;
    for (int k = 0; k < 2; ++k) {
      const Inst* mul = defOf(m_.word(i, 3 + k));
      if (!mul || mul->opcode != spv::OpFMul || mul->count != 5 || !contractible(mul->result)) continue;
      uint32_t x = m_.words[mul->begin + 3], y = m_.words[mul->begin + 4];
      uint32_t a = m_.word(i, 3 + (1 - k));
      uint32_t type = i.type, result = i.result, set = glslSet();
      if (i.opcode == spv::OpFAdd) return replaceWithFma(i, x, y, a);
      bool negateAddend = k == 0;
      // A constant is negated in place, as spirv-opt's folding leaves it.
      if (uint32_t c = negatedConstant(negateAddend ? a : x))
        return replaceWithFma(i, negateAddend ? x : c, y, negateAddend ? c : a);
      uint32_t neg = newId();
      uint32_t nx = negateAddend ? x : neg, na = negateAddend ? neg : a;
      // The negation spirv-opt makes is folded in turn (negateInto).
      if (Negation r; contractible(result) && negationOf(negateAddend ? a : x, &r)) {
        replace(i,
                {(5u << 16) | r.op, type, neg, r.first, r.second, (8u << 16) | spv::OpExtInst, type, result, set,
                 GLSLstd450Fma, nx, y, na},
                {1, 3, 4, 6, 8, 10, 11, 12});
        return;
      }
      replace(i,
              {(4u << 16) | spv::OpFNegate, type, neg, negateAddend ? a : x, (8u << 16) | spv::OpExtInst, type, result,
               set, GLSLstd450Fma, nx, y, na},
              {1, 3, 5, 7, 9, 10, 11});
      return;
    }
  }

  // %r = OpExtInst %t GLSL.std.450 Fma x y a, in place of `i`.
  void replaceWithFma(Inst& i, uint32_t x, uint32_t y, uint32_t a) {
    replace(i, {(8u << 16) | spv::OpExtInst, i.type, i.result, glslSet(), GLSLstd450Fma, x, y, a}, {1, 3, 5, 6, 7});
  }

  uint32_t glslSet() {
    if (!glsl_) glsl_ = newGlsl_ = newId();
    return glsl_;
  }

  uint32_t newId() {
    def_.push_back(-1);
    repl_.push_back(0);
    return m_.bound++;
  }

  // ---- Constants ----------------------------------------------------------

  static std::vector<uint32_t> constantKey(uint32_t opcode, uint32_t type, const uint32_t* words, size_t n) {
    std::vector<uint32_t> key = {opcode, type};
    key.insert(key.end(), words, words + n);
    return key;
  }

  // The id of OpConstant / OpConstantComposite `type` `words`: the module's,
  // or a new one emitted before the first function. 0 when there is no room.
  uint32_t constant(uint32_t opcode, uint32_t type, const std::vector<uint32_t>& words) {
    // The module's own constants, indexed on the first fold: most modules
    // fold nothing and need no index.
    if (!constantsIndexed_) {
      constantsIndexed_ = true;
      for (const Inst& i : m_.insts)
        if ((i.opcode == spv::OpConstant || i.opcode == spv::OpConstantComposite) && !i.inFunction)
          constants_.emplace(constantKey(i.opcode, i.type, &m_.word(i, 3), i.count - 3u), i.result);
    }
    std::vector<uint32_t> key = constantKey(opcode, type, words.data(), words.size());
    if (auto it = constants_.find(key); it != constants_.end()) return it->second;
    if (m_.insts.size() == m_.insts.capacity() || words.size() > 0xfff0u) return 0;
    uint32_t id = newId();
    Inst c;
    c.begin = static_cast<uint32_t>(m_.words.size());
    c.count = static_cast<uint16_t>(words.size() + 3);
    c.opcode = static_cast<uint16_t>(opcode);
    c.type = type;
    c.result = id;
    c.hoisted = true;
    m_.words.insert(m_.words.end(), {(static_cast<uint32_t>(c.count) << 16) | opcode, type, id});
    m_.words.insert(m_.words.end(), words.begin(), words.end());
    c.firstUse = static_cast<uint32_t>(m_.uses.size());
    m_.uses.push_back(1);
    if (opcode == spv::OpConstantComposite)
      for (uint16_t k = 0; k < words.size(); ++k) m_.uses.push_back(static_cast<uint16_t>(3 + k));
    c.numUses = static_cast<uint32_t>(m_.uses.size()) - c.firstUse;
    def_[id] = static_cast<int32_t>(m_.insts.size());
    m_.insts.push_back(c);
    constants_.emplace(std::move(key), id);
    return id;
  }

  // A 32-bit float or int scalar type, or a vector of one: its component
  // count and whether it is float. 0 components for anything else.
  std::pair<uint32_t, bool> numericShape(uint32_t type) const {
    const Inst* t = defOf(type);
    uint32_t n = 1;
    if (t && t->opcode == spv::OpTypeVector && t->count == 4) {
      n = m_.words[t->begin + 3];
      t = defOf(m_.words[t->begin + 2]);
    }
    if (!t || t->count < 3 || m_.words[t->begin + 2] != 32) return {0, false};
    if (t->opcode == spv::OpTypeFloat) return {n, true};
    if (t->opcode == spv::OpTypeInt) return {n, false};
    return {0, false};
  }

  // The 32-bit words of a numeric constant's components; empty if `id` is none.
  std::vector<uint32_t> componentBits(uint32_t id, uint32_t n) const {
    const Inst* d = defOf(id);
    if (!d || d->inFunction) return {};
    if (d->opcode == spv::OpConstant && d->count == 4 && n == 1) return {m_.words[d->begin + 3]};
    if (d->opcode != spv::OpConstantComposite || d->count != n + 3) return {};
    std::vector<uint32_t> bits;
    for (uint32_t k = 0; k < n; ++k) {
      std::vector<uint32_t> b = componentBits(m_.words[d->begin + 3 + k], 1);
      if (b.empty()) return {};
      bits.push_back(b[0]);
    }
    return bits;
  }

  // The constant of `type` with these component words.
  uint32_t numericConstant(uint32_t type, const std::vector<uint32_t>& bits) {
    if (bits.size() == 1) return constant(spv::OpConstant, type, bits);
    const Inst* t = defOf(type);
    uint32_t scalar = m_.words[t->begin + 2];
    std::vector<uint32_t> ids;
    for (uint32_t b : bits) {
      uint32_t c = constant(spv::OpConstant, scalar, {b});
      if (!c) return 0;
      ids.push_back(c);
    }
    return constant(spv::OpConstantComposite, type, ids);
  }

  static float asFloat(uint32_t bits) {
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
  }
  static uint32_t bitsOf(float f) {
    uint32_t b;
    std::memcpy(&b, &f, 4);
    return b;
  }

  // op applied to 32-bit components; false where the result is not a
  // finite normal float (or zero), which is left to spirv-opt.
  static bool evaluate(uint16_t op, uint32_t a, uint32_t b, uint32_t* out) {
    float x = asFloat(a), y = asFloat(b), r = 0;
    switch (op) {
      case spv::OpFAdd: r = x + y; break;
      case spv::OpFSub: r = x - y; break;
      case spv::OpFMul: r = x * y; break;
      case spv::OpFDiv: r = x / y; break;
      case spv::OpFNegate: *out = a ^ 0x80000000u; return std::isfinite(x);
      case spv::OpIAdd: *out = a + b; return true;
      case spv::OpISub: *out = a - b; return true;
      case spv::OpIMul: *out = a * b; return true;
      case spv::OpSNegate: *out = 0u - a; return true;
      // Division by 0 and INT_MIN / -1 are undefined (SPIR-V 3.52.13):
      // left as they are. Both divisions round toward zero, as C++'s do.
      case spv::OpSDiv:
        if (b == 0 || (a == 0x80000000u && b == 0xffffffffu)) return false;
        *out = static_cast<uint32_t>(static_cast<int32_t>(a) / static_cast<int32_t>(b));
        return true;
      case spv::OpUDiv:
        if (b == 0) return false;
        *out = a / b;
        return true;
      default: return false;
    }
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(r) || (r != 0 && !std::isnormal(r))) return false;
    *out = bitsOf(r);
    return true;
  }

  uint32_t negatedConstant(uint32_t id) {
    const Inst* d = defOf(id);
    if (!d) return 0;
    auto [n, isFloat] = numericShape(d->type);
    std::vector<uint32_t> bits = n && isFloat ? componentBits(id, n) : std::vector<uint32_t>{};
    if (bits.empty()) return 0;
    for (uint32_t& b : bits)
      if (!evaluate(spv::OpFNegate, b, 0, &b)) return 0;
    return numericConstant(d->type, bits);
  }

  // spirv-opt's RedundantFAdd, RedundantFSub, RedundantFMul and
  // RedundantFDiv: x + 0, 0 + x, x - 0, x * 1, 1 * x and x / 1 are x; x * 0
  // and 0 * x are the 0, and 0 / x is the 0; 0 - x is -x. True where `i` is
  // gone into one of its operands.
  bool identity(Inst& i) {
    const uint16_t op = i.opcode;
    if ((op != spv::OpFAdd && op != spv::OpFSub && op != spv::OpFMul && op != spv::OpFDiv) || i.count != 5 ||
        !contractible(i.result))
      return false;
    const uint32_t a = m_.word(i, 3), b = m_.word(i, 4);
    uint32_t to = 0;
    if (op == spv::OpFAdd) to = isSplat(a, 0) ? b : isSplat(b, 0) ? a : 0;
    if (op == spv::OpFMul) to = isSplat(a, 0) ? a : isSplat(b, 0) ? b : isSplat(a, 1) ? b : isSplat(b, 1) ? a : 0;
    if (op == spv::OpFDiv) to = isSplat(a, 0) || isSplat(b, 1) ? a : 0;
    if (op == spv::OpFSub) {
      if (isSplat(a, 0)) {
        replace(i, {(4u << 16) | spv::OpFNegate, i.type, i.result, b}, {1, 3});
        i.opcode = spv::OpFNegate;
        negateInto(i);  // folded in turn
        return false;
      }
      to = isSplat(b, 0) ? a : 0;
    }
    if (!to) return false;
    repl_[i.result] = to;
    return true;
  }

  // A negation of a product, quotient, sum or difference with a constant
  // operand: -(x * c) and -(c * x) are x * -c, -(x / c) is x / -c, -(c / x)
  // is -c / x, -(x + c) and -(c + x) are -c - x, -(x - c) is c - x and
  // -(c - x) is x - c (spirv-opt's MergeNegateMulDivArithmetic and
  // MergeNegateAddSubArithmetic), where neither is marked NoContraction.
  void negateInto(Inst& i) {
    if (i.opcode != spv::OpFNegate || i.count != 4 || !contractible(i.result)) return;
    Negation r;
    if (!negationOf(m_.word(i, 3), &r)) return;
    replace(i, {(5u << 16) | r.op, i.type, i.result, r.first, r.second}, {1, 3, 4});
    i.opcode = r.op;
  }

  struct Negation {
    uint16_t op = 0;
    uint32_t first = 0, second = 0;
  };

  // What -id becomes under those rules, where it has one of the forms.
  bool negationOf(uint32_t id, Negation* r) {
    const Inst* d = defOf(id);
    if (!d || !d->inFunction || d->count != 5 || !contractible(d->result)) return false;
    const uint16_t op = d->opcode;
    if (op != spv::OpFMul && op != spv::OpFDiv && op != spv::OpFAdd && op != spv::OpFSub) return false;
    const uint32_t a = m_.words[d->begin + 3], b = m_.words[d->begin + 4];
    const bool constantFirst = isConstant(a);
    if (!constantFirst && !isConstant(b)) return false;
    const uint32_t c = constantFirst ? a : b, x = constantFirst ? b : a;
    if (op == spv::OpFMul || op == spv::OpFDiv) {
      const uint32_t negated = negatedConstant(c);
      if (!negated) return false;
      const bool variableFirst = op == spv::OpFMul || !constantFirst;
      *r = {op, variableFirst ? x : negated, variableFirst ? negated : x};
      return true;
    }
    const bool add = op == spv::OpFAdd;
    const uint32_t k = add ? negatedConstant(c) : c;
    if (!k) return false;
    uint32_t first = constantFirst ? k : x, second = constantFirst ? x : k;
    if (!add || !constantFirst) std::swap(first, second);
    *r = {spv::OpFSub, first, second};
    return true;
  }

  // -x * c and -x / c: x * -c and x / -c; c / -x: -c / x (spirv-opt's
  // MergeNegateMulDivArithmetic).
  void moveNegation(Inst& i) {
    if ((i.opcode != spv::OpFMul && i.opcode != spv::OpFDiv) || i.count != 5) return;
    for (uint32_t k = 0; k < 2; ++k) {
      const Inst* neg = defOf(m_.word(i, 3 + k));
      uint32_t other = m_.word(i, 3 + (1 - k));
      if (!neg || !neg->inFunction || neg->opcode != spv::OpFNegate || neg->count != 4 || !isConstant(other)) continue;
      uint32_t c = negatedConstant(other);
      if (!c) return;
      m_.word(i, 3 + k) = m_.words[neg->begin + 3];
      m_.word(i, 3 + (1 - k)) = c;
      return;
    }
  }

  // spirv-opt's float rules for a product or quotient with one constant
  // operand: x / c is x * (1 / c) (ReciprocalFDiv), and a constant merges
  // with the one of a product or quotient that feeds it (MergeMulMul,
  // MergeMulDiv, MergeDivDiv, MergeDivMul): (x * a) * b is x * (a * b),
  // (x / a) * b is x * (b / a), (a / x) * b is (a * b) / x, a / (x * b) is
  // (a / b) / x, a / (x / b) is (a * b) / x, a / (b / x) is (a / b) * x.
  // A rule applies only where its constant is finite and not subnormal,
  // and to no instruction marked NoContraction (precise).
  void mergeConstants(Inst& i) {
    if ((i.opcode != spv::OpFMul && i.opcode != spv::OpFDiv) || i.count != 5 || !contractible(i.result)) return;
    const std::pair<uint32_t, bool> shape = numericShape(i.type);
    const uint32_t n = shape.first;  // (a lambda below uses it: no structured binding for clang 14)
    if (!n || !shape.second) return;
    auto combine = [&](uint16_t op, uint32_t x, uint32_t y) -> uint32_t {
      std::vector<uint32_t> a = componentBits(x, n), b = componentBits(y, n);
      if (a.empty() || b.empty()) return 0;
      for (uint32_t k = 0; k < n; ++k)
        if (!evaluate(op, a[k], b[k], &a[k])) return 0;
      return numericConstant(i.type, a);
    };
    auto set = [&](uint16_t op, uint32_t x, uint32_t y) {
      replace(i, {(5u << 16) | op, i.type, i.result, x, y}, {1, 3, 4});
      i.opcode = op;
    };
    if (i.opcode == spv::OpFDiv && isConstant(m_.word(i, 4))) {
      std::vector<uint32_t> ones(n, bitsOf(1.0f)), r = componentBits(m_.word(i, 4), n);
      bool valid = !r.empty();
      for (uint32_t k = 0; k < n && valid; ++k) valid = evaluate(spv::OpFDiv, ones[k], r[k], &r[k]);
      if (valid) set(spv::OpFMul, m_.word(i, 3), numericConstant(i.type, r));
    }
    uint32_t a = m_.word(i, 3), b = m_.word(i, 4);
    const bool ca = isConstant(a), cb = isConstant(b);
    if (ca == cb || (i.opcode == spv::OpFDiv && !ca)) return;
    const uint32_t c1 = ca ? a : b;
    const Inst* o = defOf(ca ? b : a);
    if (!o || !o->inFunction || o->count != 5 || (o->opcode != spv::OpFMul && o->opcode != spv::OpFDiv) ||
        !contractible(o->result))
      return;
    const uint32_t oa = m_.words[o->begin + 3], ob = m_.words[o->begin + 4];
    const bool oca = isConstant(oa), ocb = isConstant(ob);
    if (oca == ocb) return;
    const uint32_t c2 = oca ? oa : ob, x = oca ? ob : oa;
    const bool oMul = o->opcode == spv::OpFMul;
    // spirv-opt's MergeMulDiv, MergeDivMul and MergeDivDiv leave a quotient
    // whose constant numerator has a zero component, and a constant divided
    // by a product or quotient when either constant has one.
    auto hasZero = [&](uint32_t id) {
      std::vector<uint32_t> bits = componentBits(id, n);
      return std::any_of(bits.begin(), bits.end(), [](uint32_t w) { return (w & 0x7fffffffu) == 0; });
    };
    if ((!oMul && oca && hasZero(c2)) || (i.opcode == spv::OpFDiv && (hasZero(c1) || hasZero(c2)))) return;
    uint32_t m = 0;
    if (i.opcode == spv::OpFMul) {
      if (oMul) {
        if ((m = combine(spv::OpFMul, c1, c2))) set(spv::OpFMul, x, m);
      } else if (!oca) {
        if ((m = combine(spv::OpFDiv, c1, c2))) set(spv::OpFMul, x, m);
      } else if ((m = combine(spv::OpFMul, c1, c2))) {
        set(spv::OpFDiv, m, x);
      }
    } else if (oMul) {
      if ((m = combine(spv::OpFDiv, c1, c2))) set(spv::OpFDiv, m, x);
    } else if (!oca) {
      if ((m = combine(spv::OpFMul, c1, c2))) set(spv::OpFDiv, m, x);
    } else if ((m = combine(spv::OpFDiv, c1, c2))) {
      set(spv::OpFMul, m, x);
    }
  }

  // spirv-opt's MergeAddAdd, MergeAddSub, MergeSubAdd and MergeSubSub: a
  // constant added to, subtracted from or less a sum or difference of x and
  // a constant becomes x with one constant (additions in either order):
  //   (x + k1) + k2 = x + (k1 + k2)   (x - k1) + k2 = x + (k2 - k1)   (k1 - x) + k2 = (k1 + k2) - x
  //   (x + k1) - k2 = x + (k1 - k2)   (x - k1) - k2 = x - (k1 + k2)   (k1 - x) - k2 = (k1 - k2) - x
  //   k2 - (x + k1) = (k2 - k1) - x   k2 - (x - k1) = (k2 + k1) - x   k2 - (k1 - x) = x + (k2 - k1)
  // Where x is a product, a quotient or a negation spirv-opt's other rules
  // come first (a multiply-add, a negation merged): left, for the final
  // check to decline the module.
  void mergeChain(Inst& i) {
    const uint16_t op = i.opcode;
    const bool isFloat = op == spv::OpFAdd || op == spv::OpFSub;
    if ((!isFloat && op != spv::OpIAdd && op != spv::OpISub) || i.count != 5 || (isFloat && !contractible(i.result)))
      return;
    const uint16_t add = isFloat ? spv::OpFAdd : spv::OpIAdd, sub = isFloat ? spv::OpFSub : spv::OpISub;
    const uint32_t a = m_.word(i, 3), b = m_.word(i, 4);
    const bool ca = isConstant(a), cb = isConstant(b);
    if (ca == cb) return;
    const uint32_t k2 = ca ? a : b;
    const Inst* d = defOf(ca ? b : a);
    if (!d || !d->inFunction || d->count != 5 || (d->opcode != add && d->opcode != sub) ||
        (isFloat && !contractible(d->result)))
      return;
    const uint32_t da = m_.words[d->begin + 3], db = m_.words[d->begin + 4];
    const bool dca = isConstant(da), dcb = isConstant(db);
    if (dca == dcb) return;
    const uint32_t k1 = dca ? da : db, x = dca ? db : da;
    const uint16_t xop = opOf(x);
    if (xop == spv::OpFMul || xop == spv::OpFDiv || xop == spv::OpIMul || xop == spv::OpFNegate ||
        xop == spv::OpSNegate)
      return;
    const uint32_t n = numericShape(i.type).first;
    if (!n) return;
    // The inner form: x + k1, x - k1 or k1 - x; the outer: d + k2, d - k2 or k2 - d.
    const int inner = d->opcode == add ? 0 : dca ? 2 : 1;
    const int outer = op == add ? 0 : ca ? 2 : 1;
    // Result x + K, x - K or K - x, and K = p (op) q.
    struct Form { int result; bool addConstants; bool k2First; };
    static constexpr Form kForms[3][3] = {
        {{0, true, false}, {0, false, true}, {2, true, false}},   // d + k2
        {{0, false, false}, {1, true, false}, {2, false, false}},  // d - k2
        {{2, false, true}, {2, true, true}, {0, false, true}},     // k2 - d
    };
    const Form f = kForms[outer][inner];
    std::vector<uint32_t> p = componentBits(f.k2First ? k2 : k1, n), q = componentBits(f.k2First ? k1 : k2, n);
    if (p.empty() || q.empty()) return;
    for (uint32_t k = 0; k < n; ++k)
      if (!evaluate(f.addConstants ? add : sub, p[k], q[k], &p[k])) return;
    const uint32_t K = numericConstant(i.type, p);
    if (!K) return;
    const uint16_t to = f.result == 0 ? add : sub;
    const uint32_t first = f.result == 2 ? K : x, second = f.result == 2 ? x : K;
    replace(i, {(5u << 16) | to, i.type, i.result, first, second}, {1, 3, 4});
    i.opcode = to;
  }

  // Arithmetic on numeric constants, constructs of constants and extracts
  // from them become constants, as spirv-opt's folding makes them.
  bool foldConstant(Inst& i) {
    uint16_t op = i.opcode;
    uint32_t value = 0;
    if (op == spv::OpCompositeConstruct && i.count > 3) {
      const Inst* t = defOf(i.type);
      if (!t) return false;
      std::vector<uint32_t> parts;
      for (uint32_t k = 3; k < i.count; ++k) {
        uint32_t id = m_.word(i, k);
        if (!isConstant(id) || defOf(id)->opcode == spv::OpConstantNull) return false;
        // A vector is built from scalars: a vector operand gives its components.
        const Inst* d = defOf(id);
        if (t->opcode == spv::OpTypeVector && d->opcode == spv::OpConstantComposite)
          parts.insert(parts.end(), m_.words.begin() + d->begin + 3, m_.words.begin() + d->begin + d->count);
        else
          parts.push_back(id);
      }
      value = constant(spv::OpConstantComposite, i.type, parts);
    } else if (op == spv::OpCompositeExtract && i.count >= 5) {
      uint32_t id = m_.word(i, 3);
      for (uint32_t k = 4; k < i.count && id; ++k) {
        const Inst* d = defOf(id);
        uint32_t index = m_.word(i, k);
        id = d && !d->inFunction && d->opcode == spv::OpConstantComposite && index < d->count - 3u
                 ? m_.words[d->begin + 3 + index]
                 : 0;
      }
      value = id;
    } else if ((arithmetic(op) && i.count == 5) ||
               ((op == spv::OpFNegate || op == spv::OpSNegate) && i.count == 4)) {
      auto [n, isFloat] = numericShape(i.type);
      bool floatOp = op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpFMul || op == spv::OpFDiv ||
                     op == spv::OpFNegate;
      if (!n || isFloat != floatOp) return false;
      std::vector<uint32_t> a = componentBits(m_.word(i, 3), n);
      std::vector<uint32_t> b = i.count == 5 ? componentBits(m_.word(i, 4), n) : std::vector<uint32_t>(n, 0);
      if (a.empty() || b.empty()) return false;
      for (uint32_t k = 0; k < n; ++k)
        if (!evaluate(op, a[k], b[k], &a[k])) return false;
      value = numericConstant(i.type, a);
    } else if ((op == spv::OpConvertSToF || op == spv::OpConvertUToF || op == spv::OpConvertFToS ||
                op == spv::OpConvertFToU) &&
               i.count == 4) {
      // Conversions of 32-bit constants, where the result is defined (a
      // float in the integer's range; SPIR-V leaves the others undefined).
      auto [n, isFloat] = numericShape(i.type);
      if (!n || isFloat != (op == spv::OpConvertSToF || op == spv::OpConvertUToF)) return false;
      std::vector<uint32_t> a = componentBits(m_.word(i, 3), n);
      if (a.empty()) return false;
      for (uint32_t& bits : a) {
        float f;
        std::memcpy(&f, &bits, 4);
        if (op == spv::OpConvertSToF) f = static_cast<float>(static_cast<int32_t>(bits));
        if (op == spv::OpConvertUToF) f = static_cast<float>(bits);
        if (op == spv::OpConvertFToS) {
          if (!(f > -2147483649.0f && f < 2147483648.0f)) return false;
          bits = static_cast<uint32_t>(static_cast<int32_t>(f));
        } else if (op == spv::OpConvertFToU) {
          if (!(f > -1.0f && f < 4294967296.0f)) return false;
          bits = static_cast<uint32_t>(f);
        } else {
          std::memcpy(&bits, &f, 4);
        }
      }
      value = numericConstant(i.type, a);
    } else if (op == spv::OpExtInst && i.count >= 6 && m_.word(i, 3) == glsl_) {
      value = foldTranscendental(i);
    }
    if (!value) return false;
    repl_[i.result] = value;
    return true;
  }

  // A transcendental GLSL.std.450 call on float constants, as spirv-opt
  // folds it; 0 where the result is not a finite normal float (or zero),
  // which is left to spirv-opt.
  uint32_t foldTranscendental(const Inst& i) {
    const uint32_t number = m_.word(i, 4);
    const Transcendental* t = nullptr;
    for (const Transcendental& e : kTranscendentals)
      if (e.number == number) t = &e;
    auto [n, isFloat] = numericShape(i.type);
    if (!t || !n || !isFloat || i.count != (t->unary ? 6u : 7u)) return 0;
    std::vector<uint32_t> a = componentBits(m_.word(i, 5), n);
    std::vector<uint32_t> b = t->binary ? componentBits(m_.word(i, 6), n) : std::vector<uint32_t>(n, 0);
    if (a.empty() || b.empty()) return 0;
    for (uint32_t k = 0; k < n; ++k) {
      const float x = asFloat(a[k]), y = asFloat(b[k]);
      if (!std::isfinite(x) || !std::isfinite(y)) return 0;
      const float r = static_cast<float>(t->unary ? t->unary(x) : t->binary(x, y));
      if (!std::isfinite(r) || (r != 0 && !std::isnormal(r))) return 0;
      a[k] = bitsOf(r);
    }
    return numericConstant(i.type, a);
  }

  // Gives `i` the words `w`, with id operands at `idPositions`.
  void replace(Inst& i, const std::vector<uint32_t>& w, const std::vector<uint16_t>& idPositions) {
    i.begin = static_cast<uint32_t>(m_.words.size());
    i.count = static_cast<uint16_t>(w.size());
    m_.words.insert(m_.words.end(), w.begin(), w.end());
    i.firstUse = static_cast<uint32_t>(m_.uses.size());
    m_.uses.insert(m_.uses.end(), idPositions.begin(), idPositions.end());
    i.numUses = static_cast<uint32_t>(idPositions.size());
    i.word3 = w.size() > 3 ? w[3] : 0;
  }

  bool isConstant(uint32_t id) const {
    const Inst* d = defOf(id);
    if (!d || d->inFunction) return false;
    uint16_t op = d->opcode;
    return op == spv::OpConstantTrue || op == spv::OpConstantFalse || op == spv::OpConstant ||
           op == spv::OpConstantComposite || op == spv::OpConstantNull;
  }

  // A constant whose every component is `value` (0 or 1), of any numeric type.
  bool isSplat(uint32_t id, int value) const {
    const Inst* d = defOf(id);
    if (!d || d->inFunction) return false;
    if (d->opcode == spv::OpConstantNull) return value == 0;
    if (d->opcode == spv::OpConstantComposite) {
      for (uint32_t k = 3; k < d->count; ++k)
        if (!isSplat(m_.words[d->begin + k], value)) return false;
      return d->count > 3;
    }
    if (d->opcode != spv::OpConstant || d->count < 4) return false;
    const Inst* t = defOf(d->type);
    if (!t) return false;
    uint32_t bits = m_.words[d->begin + 3];
    if (t->opcode == spv::OpTypeFloat && d->count == 4)
      return value == 0 ? (bits & 0x7fffffffu) == 0 : bits == 0x3f800000u;
    if (t->opcode == spv::OpTypeInt && d->count == 4) return bits == static_cast<uint32_t>(value);
    return true;  // 64-bit constants: leave them to spirv-opt
  }

  uint16_t opOf(uint32_t id) const {
    const Inst* d = defOf(id);
    return d && d->inFunction ? d->opcode : 0;
  }

  // Additions and subtractions merge with each other, products and quotients
  // with each other.
  static int family(uint16_t op) {
    return op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpIAdd || op == spv::OpISub ? 0 : 1;
  }

  static bool arithmetic(uint16_t op) {
    return op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpFMul || op == spv::OpFDiv || op == spv::OpIAdd ||
           op == spv::OpISub || op == spv::OpIMul || op == spv::OpSDiv || op == spv::OpUDiv;
  }

  // What spirv-opt's simplification folds, as far as the front end emits it:
  // operations on constants, constants merged through a chain of
  // arithmetic, additions of 0 and products with 0 or 1, double negations,
  // selects on a constant, extracts through inserts and shuffles, and
  // composites rebuilt from their own members. The test is wider than
  // the rules (an extra spirv-opt run costs time, never code).
  bool foldable(const Inst& i, bool onConstants) const {
    uint16_t op = i.opcode;
    if (i.count != 5 && (op == spv::OpFAdd || op == spv::OpFSub)) return false;  // fused into Fma already
    if (!i.result || !isPure(i, glsl_) || op == spv::OpLoad || op == spv::OpAccessChain ||
        op == spv::OpInBoundsAccessChain || (op >= spv::OpSampledImage && op <= spv::OpImageQuerySamples))
      return false;
    // Value operands: after the type and result, and after an OpExtInst's set.
    uint32_t skip = op == spv::OpExtInst ? 2 : 1;
    bool allConstant = i.numUses > skip;
    for (uint32_t k = skip; k < i.numUses; ++k) allConstant &= isConstant(m_.words[i.begin + m_.uses[i.firstUse + k]]);
    if (allConstant) return onConstants && !keptOnConstants(i, m_.words);
    // mix(x, y, 0) is x and mix(x, y, 1) is y (spirv-opt's RedundantFMix).
    if (op == spv::OpExtInst && i.count == 8 && m_.words[i.begin + 4] == GLSLstd450FMix &&
        (isSplat(m_.words[i.begin + 7], 0) || isSplat(m_.words[i.begin + 7], 1)))
      return true;
    if (i.count < 4) return false;
    uint32_t a = m_.words[i.begin + 3], b = i.count > 4 ? m_.words[i.begin + 4] : 0;
    if (arithmetic(op) && i.count == 5) {
      bool ca = isConstant(a), cb = isConstant(b);
      if (ca || cb) {
        const Inst* other = defOf(ca ? b : a);
        // (Float products and quotients are mergeConstants'.)
        auto floatScaling = [](uint16_t o) { return o == spv::OpFMul || o == spv::OpFDiv; };
        if (other && other->inFunction && arithmetic(other->opcode) && family(other->opcode) == family(op) &&
            other->count == 5 && !(floatScaling(op) && floatScaling(other->opcode)) &&
            (isConstant(m_.words[other->begin + 3]) || isConstant(m_.words[other->begin + 4]))) {
          // Sums and differences are mergeChain's: a chain left after it
          // is one it does not merge.
          const bool additive = op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpIAdd || op == spv::OpISub;
          return additive ? onConstants : true;
        }
      }
      bool add = op == spv::OpFAdd || op == spv::OpIAdd, sub = op == spv::OpFSub || op == spv::OpISub;
      bool mul = op == spv::OpFMul || op == spv::OpIMul;
      // (identity's for floats.)
      const bool floats = op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpFMul || op == spv::OpFDiv;
      const bool redundant = (add && (isSplat(a, 0) || isSplat(b, 0))) || (sub && isSplat(b, 0)) ||
                             (mul && (isSplat(a, 0) || isSplat(b, 0) || isSplat(a, 1) || isSplat(b, 1))) ||
                             (!add && !sub && !mul && isSplat(b, 1));
      if (redundant) return floats ? onConstants : true;
      if (sub && a == b) return true;
      if (add && sharesFactor(i)) return true;
    }
    if ((op == spv::OpVectorTimesScalar || op == spv::OpMatrixTimesScalar) && i.count == 5 &&
        (isSplat(b, 0) || isSplat(b, 1)))
      return true;
    if ((op == spv::OpFNegate || op == spv::OpSNegate || op == spv::OpNot || op == spv::OpLogicalNot) && opOf(a) == op)
      return true;
    // A negated product, quotient, sum or difference with a constant
    // operand: negateInto's for floats.
    if ((op == spv::OpFNegate || op == spv::OpSNegate) && i.count == 4) {
      const Inst* d = defOf(a);
      if (d && d->inFunction && d->count == 5 && arithmetic(d->opcode) &&
          (isConstant(m_.words[d->begin + 3]) || isConstant(m_.words[d->begin + 4])))
        return op == spv::OpFNegate ? onConstants : true;
    }
    // -a + c is c - a, -a - c is -c - a, c - -a is a + c (spirv-opt's
    // MergeNegateAddSubArithmetic); with no constant operand the negation
    // stays, as spirv-opt leaves it.
    bool negated = opOf(a) == spv::OpFNegate || opOf(a) == spv::OpSNegate || opOf(b) == spv::OpFNegate ||
                   opOf(b) == spv::OpSNegate;
    if (negated && i.count == 5 && (op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpIAdd || op == spv::OpISub) &&
        (isConstant(a) || isConstant(b)))
      return true;
    if (negated && i.count == 5 && (op == spv::OpFMul || op == spv::OpFDiv || op == spv::OpIMul) &&
        (isConstant(a) || isConstant(b)))
      return onConstants;  // moveNegation's, or an integer one spirv-opt merges
    if (op == spv::OpSelect && isConstant(a)) return true;
    // (An extract of a construct or a shuffle is forwardMember's; a shuffle
    // of constructs spirv-opt leaves, as it folds shuffles of shuffles only.)
    if (op == spv::OpCompositeExtract && opOf(a) == spv::OpCompositeInsert) return true;
    if (op == spv::OpVectorShuffle && (opOf(a) == spv::OpVectorShuffle || opOf(b) == spv::OpVectorShuffle))
      return true;
    if (op == spv::OpCompositeConstruct && i.count > 3) {
      // Every operand an extract of the same composite at the same indices
      // but the last, which counts up from 0, and that composite of the
      // construct's type (a uniform struct rebuilt in its value type is not).
      const Inst* first = defOf(a);
      if (!first || first->opcode != spv::OpCompositeExtract || first->count < 5) return false;
      const Inst* whole = defOf(m_.words[first->begin + 3]);
      if (first->count == 5 && (!whole || whole->type != i.type)) return false;
      for (uint32_t k = 3; k < i.count; ++k) {
        const Inst* e = defOf(m_.words[i.begin + k]);
        if (!e || e->opcode != spv::OpCompositeExtract || e->count != first->count ||
            !std::equal(m_.words.begin() + e->begin + 3, m_.words.begin() + e->begin + e->count - 1,
                        m_.words.begin() + first->begin + 3) ||
            m_.words[e->begin + e->count - 1] != k - 3)
          return false;
      }
      return true;
    }
    return false;
  }

  // An addition of two products with a factor in common, which spirv-opt
  // makes (a + b) * c (FactorAddMuls): left unfused, and to spirv-opt.
  bool sharesFactor(const Inst& i) const {
    if ((i.opcode != spv::OpFAdd && i.opcode != spv::OpIAdd) || i.count != 5) return false;
    const Inst *ma = defOf(m_.words[i.begin + 3]), *mb = defOf(m_.words[i.begin + 4]);
    if (!ma || !mb || !ma->inFunction || !mb->inFunction || ma->opcode != mb->opcode || ma->count != 5 ||
        mb->count != 5 || (ma->opcode != spv::OpFMul && ma->opcode != spv::OpIMul))
      return false;
    for (uint32_t x = 3; x < 5; ++x)
      for (uint32_t y = 3; y < 5; ++y)
        if (m_.words[ma->begin + x] == m_.words[mb->begin + y]) return true;
    return false;
  }

  // Inputs and resources nothing reads go, as in spirv-opt's ADCE (the
  // reflection keeps them: a runtime may still bind them). Outputs stay.
  bool removableInterface(const Inst& v) const {
    if (v.count < 4) return false;
    uint32_t storage = m_.words[v.begin + 3];
    return storage == spv::StorageClassInput || storage == spv::StorageClassUniform ||
           storage == spv::StorageClassUniformConstant || storage == spv::StorageClassStorageBuffer ||
           storage == spv::StorageClassPushConstant;
  }

  // OpEntryPoint model %fn "name" %interface...: its interface operands
  // are ids after the name; those of removed variables go.
  void dropDeadInterface(Inst& e) {
    std::vector<bool> isId(e.count, false);
    for (uint32_t k = 0; k < e.numUses; ++k) isId[m_.uses[e.firstUse + k]] = true;
    std::vector<uint32_t> out;
    std::vector<uint16_t> positions;
    for (uint16_t pos = 0; pos < e.count; ++pos) {
      uint32_t w = m_.word(e, pos);
      if (isId[pos]) {
        bool dead = pos > 2 && w < def_.size() && def_[w] >= 0 && !live_[static_cast<size_t>(def_[w])];
        if (dead) continue;
        positions.push_back(static_cast<uint16_t>(out.size()));
      }
      out.push_back(w);
    }
    if (out.size() == e.count) return;
    out[0] = (static_cast<uint32_t>(out.size()) << 16) | spv::OpEntryPoint;
    replace(e, out, positions);
  }

  // Private variables are locals here too: a straight-line module has one
  // function.
  bool isLocal(const Inst& v) const {
    return v.opcode == spv::OpVariable && (v.inFunction || (v.count >= 4 && m_.words[v.begin + 3] == spv::StorageClassPrivate));
  }

  // Roots: everything but pure values, declarations, descriptions, Function
  // and Private variables and the stores to those nothing reads. Then what
  // they use.
  void markLive() {
    size_t n = m_.insts.size();
    live_.assign(n, false);
    // Variables used by anything but the pointer of an OpStore.
    std::vector<bool> read(m_.bound, false);
    for (const Inst& i : m_.insts)
      for (uint32_t k = 0; k < i.numUses; ++k) {
        uint16_t pos = m_.uses[i.firstUse + k];
        uint32_t id = m_.words[i.begin + pos];
        if (id < read.size() && !describes(i.opcode) && !(i.opcode == spv::OpStore && pos == 1)) read[id] = true;
      }
    std::vector<size_t> work;
    for (size_t k = 0; k < n; ++k) {
      const Inst& i = m_.insts[k];
      bool root = !(isDeclaration(i.opcode) && i.result) && !describes(i.opcode);
      if (i.inFunction && i.result && isPure(i, glsl_)) root = false;
      if (i.opcode == spv::OpVariable && (isLocal(i) || removableInterface(i))) root = false;
      if (i.opcode == spv::OpStore && i.count >= 3) {
        const Inst* p = defOf(m_.word(i, 1));
        if (p && isLocal(*p) && !read[p->result]) root = false;
      }
      if (root) {
        live_[k] = true;
        work.push_back(k);
      }
    }
    while (!work.empty()) {
      const Inst& i = m_.insts[work.back()];
      work.pop_back();
      for (uint32_t k = 0; k < i.numUses; ++k) {
        uint16_t pos = m_.uses[i.firstUse + k];
        if (i.opcode == spv::OpEntryPoint && pos != 2) continue;  // listing an interface variable is no use
        uint32_t id = m_.words[i.begin + pos];
        if (id >= def_.size() || def_[id] < 0 || live_[static_cast<size_t>(def_[id])]) continue;
        live_[static_cast<size_t>(def_[id])] = true;
        work.push_back(static_cast<size_t>(def_[id]));
      }
    }
    // An entry point lists the interface variables that stay.
    for (Inst& i : m_.insts)
      if (i.opcode == spv::OpEntryPoint) dropDeadInterface(i);
    // Names and decorations follow their target.
    for (size_t k = 0; k < n; ++k) {
      const Inst& i = m_.insts[k];
      if (!describes(i.opcode) || i.count < 2) continue;
      uint32_t target = m_.word(i, 1);
      live_[k] = target < def_.size() && def_[target] >= 0 && live_[static_cast<size_t>(def_[target])];
    }
  }

  Module& m_;
  std::vector<int32_t> def_;     // instruction index by result id
  std::vector<uint32_t> repl_;   // a forwarded id's value
  std::vector<uint32_t> noContraction_;
  std::vector<bool> live_;
  std::map<std::vector<uint32_t>, uint32_t> constants_;
  bool constantsIndexed_ = false;  // OpConstant(Composite) by opcode, type and operands
  uint32_t glsl_ = 0, newGlsl_ = 0;
};

}  // namespace

bool simplifyStraightLine(std::vector<uint32_t>& spirv) {
  if (spirv.size() < 5 || spirv[0] != 0x07230203u) return false;
  // Tables are by id: a bound far past what the words could define is not
  // a module of ours.
  if (spirv[3] > 4 * spirv.size() + 64) return false;
  Module m;
  m.words = spirv;
  m.bound = spirv[3];
  spv_context context = spvContextCreate(SPV_ENV_UNIVERSAL_1_6);
  spv_result_t parsed = spvBinaryParse(context, &m, m.words.data(), m.words.size(), nullptr, onInstruction, nullptr);
  spvContextDestroy(context);
  if (parsed != SPV_SUCCESS) return false;
  StraightLine pass(m);
  if (!pass.run()) return false;
  spirv = pass.emit();
  return true;
}

}  // namespace cgvk::spirv_tools
