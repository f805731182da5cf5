#include "lower/builder.h"

#include <algorithm>
#include <cstring>

namespace cgvk {

void ModuleBuilder::emit(Words& w, spv::Op o, std::initializer_list<uint32_t> lead, Operands operands) {
  w.push_back(static_cast<uint32_t>((lead.size() + operands.size() + 1) << 16) | static_cast<uint32_t>(o));
  w.insert(w.end(), lead.begin(), lead.end());
  w.insert(w.end(), operands.begin(), operands.end());
}

// The literal string sits between `lead` and `operands`: UTF-8 bytes,
// NUL-terminated, padded to whole words (SPIR-V 2.2.1).
void ModuleBuilder::emitWithString(Words& w, spv::Op o, std::initializer_list<uint32_t> lead, std::string_view s,
                                   Operands operands) {
  size_t stringWords = (s.size() + 4) / 4;
  w.push_back(static_cast<uint32_t>((lead.size() + stringWords + operands.size() + 1) << 16) | static_cast<uint32_t>(o));
  w.insert(w.end(), lead.begin(), lead.end());
  size_t at = w.size();
  w.resize(at + stringWords, 0);
  std::memcpy(w.data() + at, s.data(), s.size());
  w.insert(w.end(), operands.begin(), operands.end());
}

ModuleBuilder::ModuleBuilder(uint32_t version) : version_(version), slots_(256) {
  // Room for a small program's module, so the sections rarely grow.
  for (Words* w : {&debug_, &annotations_, &globals_, &functions_, &fnBody_}) w->reserve(512);
  for (Words* w : {&entryPoints_, &fnHeader_, &fnLocals_, &cacheKeys_, &maybeUnused_}) w->reserve(64);
}

size_t ModuleBuilder::hashWords(const uint32_t* w, size_t n) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the words
  for (size_t i = 0; i < n; ++i) h = (h ^ w[i]) * 0x100000001b3ull;
  return static_cast<size_t>(h ^ (h >> 32));
}

// The slot holding `key`, or the empty one where it belongs.
ModuleBuilder::Slot& ModuleBuilder::slotFor(const uint32_t* key, size_t n) {
  size_t mask = slots_.size() - 1;
  for (size_t i = hashWords(key, n) & mask;; i = (i + 1) & mask) {
    Slot& s = slots_[i];
    if (s.id == 0) return s;
    if (s.length == n && std::equal(key, key + n, cacheKeys_.begin() + s.offset)) return s;
  }
}

void ModuleBuilder::growCache() {
  std::vector<Slot> old(slots_.size() * 2);
  old.swap(slots_);
  for (const Slot& s : old)
    if (s.id) slotFor(cacheKeys_.data() + s.offset, s.length) = s;
}

void ModuleBuilder::capability(spv::Capability c) {
  if (std::find(caps_.begin(), caps_.end(), c) == caps_.end()) caps_.push_back(c);
}

uint32_t ModuleBuilder::glslExt() {
  if (!glsl_) {
    glsl_ = id();
    emitWithString(extImports_, spv::OpExtInstImport, {glsl_}, "GLSL.std.450");
  }
  return glsl_;
}

void ModuleBuilder::entryPoint(spv::ExecutionModel model, uint32_t fn, std::string_view n, Operands iface) {
  emitWithString(entryPoints_, spv::OpEntryPoint, {static_cast<uint32_t>(model), fn}, n, iface);
}

void ModuleBuilder::executionMode(uint32_t fn, spv::ExecutionMode mode, Operands operands) {
  emit(execModes_, spv::OpExecutionMode, {fn, static_cast<uint32_t>(mode)}, operands);
}

void ModuleBuilder::name(uint32_t target, std::string_view n) {
  markUsed({target});  // a named local is the program's own, kept at every level
  if (named_.size() <= target) named_.resize(target + 1 + target / 2, 0);
  if (named_[target]) return;  // a value another name already has (ModuleBuilder::rebuilt)
  named_[target] = 1;
  emitWithString(debug_, spv::OpName, {target}, n);
}

void ModuleBuilder::memberName(uint32_t type, uint32_t member, std::string_view n) {
  emitWithString(debug_, spv::OpMemberName, {type, member}, n);
}

void ModuleBuilder::decorate(uint32_t target, spv::Decoration d, Operands operands) {
  markUsed({target});
  emit(annotations_, spv::OpDecorate, {target, static_cast<uint32_t>(d)}, operands);
}

void ModuleBuilder::memberDecorate(uint32_t type, uint32_t member, spv::Decoration d, Operands operands) {
  emit(annotations_, spv::OpMemberDecorate, {type, member, static_cast<uint32_t>(d)}, operands);
}

// Types and constants are made once each: the opcode and operands are the key.
uint32_t ModuleBuilder::cached(spv::Op o, bool hasType, Operands head, Operands tail) {
  // The key goes at the end of cacheKeys_; it stays there only if it is new.
  size_t offset = cacheKeys_.size();
  cacheKeys_.push_back(static_cast<uint32_t>(o));
  cacheKeys_.insert(cacheKeys_.end(), head.begin(), head.end());
  cacheKeys_.insert(cacheKeys_.end(), tail.begin(), tail.end());
  size_t length = cacheKeys_.size() - offset;
  Slot& slot = slotFor(cacheKeys_.data() + offset, length);
  if (slot.id) {
    cacheKeys_.resize(offset);
    return slot.id;
  }
  uint32_t r = id();
  slot = {static_cast<uint32_t>(offset), static_cast<uint32_t>(length), r};
  if (++cached_ * 2 > slots_.size()) growCache();
  // The words after the opcode: [result type,] the id, the rest of the key.
  globals_.push_back(static_cast<uint32_t>(length + 1) << 16 | static_cast<uint32_t>(o));
  const uint32_t* h = head.begin();
  if (hasType) globals_.push_back(*h++);
  globals_.push_back(r);
  globals_.insert(globals_.end(), h, head.end());
  globals_.insert(globals_.end(), tail.begin(), tail.end());
  return r;
}

uint32_t ModuleBuilder::typeVoid() { return cached(spv::OpTypeVoid, false, {}); }
uint32_t ModuleBuilder::typeBool() { return cached(spv::OpTypeBool, false, {}); }
uint32_t ModuleBuilder::typeInt(bool s) { return cached(spv::OpTypeInt, false, {32, s ? 1u : 0u}); }
uint32_t ModuleBuilder::typeUint64() { return cached(spv::OpTypeInt, false, {64, 0}); }
uint32_t ModuleBuilder::typeFloat() { return cached(spv::OpTypeFloat, false, {32}); }
uint32_t ModuleBuilder::typeVector(uint32_t c, uint32_t n) {
  uint32_t r = cached(spv::OpTypeVector, false, {c, n});
  shapes_.try_emplace(r, n, c);
  return r;
}
// Matrix needs no OpCapability of its own: Shader, which every module
// declares, implicitly declares it.
uint32_t ModuleBuilder::typeMatrix(uint32_t col, uint32_t n) {
  uint32_t r = cached(spv::OpTypeMatrix, false, {col, n});
  shapes_.try_emplace(r, n, col);
  return r;
}
uint32_t ModuleBuilder::typeArray(uint32_t e, uint32_t length, bool unique) {
  uint32_t len = constUint(length);
  uint32_t r;
  if (unique) {
    r = id();
    emit(globals_, spv::OpTypeArray, {r, e, len});
  } else {
    r = cached(spv::OpTypeArray, false, {e, len});
  }
  if (length <= kMaxForwardedMembers) shapes_.try_emplace(r, length, e);
  return r;
}
uint32_t ModuleBuilder::typeRuntimeArray(uint32_t e) {
  uint32_t r = id();
  emit(globals_, spv::OpTypeRuntimeArray, {r, e});
  return r;
}
uint32_t ModuleBuilder::typeStruct(Operands members) {
  uint32_t r = id();
  emit(globals_, spv::OpTypeStruct, {r}, members);
  if (members.size() <= kMaxForwardedMembers) shapes_[r].assign(members.begin(), members.end());
  return r;
}
uint32_t ModuleBuilder::typePointer(spv::StorageClass sc, uint32_t t) {
  uint32_t r = cached(spv::OpTypePointer, false, {static_cast<uint32_t>(sc), t});
  pointee_.try_emplace(r, t);
  return r;
}
uint32_t ModuleBuilder::typeFunction(uint32_t ret, Operands params) {
  return cached(spv::OpTypeFunction, false, {ret}, params);
}
uint32_t ModuleBuilder::typeImage(spv::Dim dim, bool depth, bool arrayed, uint32_t sampledType) {
  if (dim == spv::Dim1D) capability(spv::CapabilitySampled1D);
  if (dim == spv::DimRect) capability(spv::CapabilitySampledRect);
  if (dim == spv::DimBuffer) capability(spv::CapabilitySampledBuffer);
  return cached(spv::OpTypeImage, false,
                {sampledType ? sampledType : typeFloat(), static_cast<uint32_t>(dim), depth ? 1u : 0u, arrayed ? 1u : 0u, 0, 1,
                 static_cast<uint32_t>(spv::ImageFormatUnknown)});
}
uint32_t ModuleBuilder::typeSampledImage(uint32_t image) { return cached(spv::OpTypeSampledImage, false, {image}); }

uint32_t ModuleBuilder::constInt(int32_t v) {
  uint32_t r = cached(spv::OpConstant, true, {typeInt(true), static_cast<uint32_t>(v)});
  intConstants_.try_emplace(r, static_cast<uint32_t>(v));
  return r;
}
uint32_t ModuleBuilder::constUint(uint32_t v) {
  uint32_t r = cached(spv::OpConstant, true, {typeInt(false), v});
  intConstants_.try_emplace(r, v);
  return r;
}
uint32_t ModuleBuilder::constFloat(float v) {
  uint32_t bits;
  std::memcpy(&bits, &v, 4);
  return cached(spv::OpConstant, true, {typeFloat(), bits});
}
uint32_t ModuleBuilder::constBool(bool v) {
  return cached(v ? spv::OpConstantTrue : spv::OpConstantFalse, true, {typeBool()});
}
uint32_t ModuleBuilder::constComposite(uint32_t type, Operands parts) {
  return cached(spv::OpConstantComposite, true, {type}, parts);
}
uint32_t ModuleBuilder::constNull(uint32_t type) {
  uint32_t r = cached(spv::OpConstantNull, true, {type});
  nulls_.try_emplace(r, type);
  return r;
}

uint32_t ModuleBuilder::globalVariable(uint32_t pointerType, spv::StorageClass sc, uint32_t init) {
  uint32_t r = id();
  if (init)
    emit(globals_, spv::OpVariable, {pointerType, r, static_cast<uint32_t>(sc), init});
  else
    emit(globals_, spv::OpVariable, {pointerType, r, static_cast<uint32_t>(sc)});
  if (sc == spv::StorageClassPrivate) {
    setRoot(r, r | kTouched);
    privates_.push_back(r);
    if (auto t = pointee_.find(pointerType); t != pointee_.end()) pointee_[r] = t->second;
  }
  return r;
}

void ModuleBuilder::beginFunction(uint32_t fn, uint32_t returnType, uint32_t fnType) {
  inFunction_ = true;
  firstBlock_ = true;
  fnHeader_.clear();
  fnLocals_.clear();
  fnBody_.clear();
  known_.clear();
  splats_.clear();
  chains_.clear();
  constructs_.clear();
  extracts_.clear();
  emit(fnHeader_, spv::OpFunction, {returnType, fn, static_cast<uint32_t>(spv::FunctionControlMaskNone), fnType});
}

uint32_t ModuleBuilder::functionParameter(uint32_t type) {
  uint32_t r = id();
  emit(fnHeader_, spv::OpFunctionParameter, {type, r});
  return r;
}

uint32_t ModuleBuilder::localVariable(uint32_t pointerType, uint32_t init) {
  uint32_t r = id();
  setRoot(r, r);
  if (auto t = pointee_.find(pointerType); t != pointee_.end()) pointee_[r] = t->second;
  if (init)
    emit(fnLocals_, spv::OpVariable, {pointerType, r, static_cast<uint32_t>(spv::StorageClassFunction), init});
  else
    emit(fnLocals_, spv::OpVariable, {pointerType, r, static_cast<uint32_t>(spv::StorageClassFunction)});
  return r;
}

void ModuleBuilder::label(uint32_t l) {
  if (blockOpen_) op(spv::OpBranch, {l});  // fall through into the new block
  if (firstBlock_) {
    emit(fnHeader_, spv::OpLabel, {l});
    firstBlock_ = false;
  } else {
    emit(fnBody_, spv::OpLabel, {l});
  }
  blockOpen_ = true;
  known_.clear();
  splats_.clear();
}

void ModuleBuilder::setRoot(uint32_t id, uint32_t variable) {
  if (roots_.size() <= id) roots_.resize(id + 1 + id / 2, 0);
  roots_[id] = variable;
}

void ModuleBuilder::forget(uint32_t variable) {
  for (size_t i = 0; i < known_.size(); ++i)
    if (known_[i].first == variable) {
      known_[i] = known_.back();
      known_.pop_back();
      return;
    }
}

void ModuleBuilder::markUsed(Operands operands) {
  for (uint32_t w : operands)
    if (uint32_t v = rootOf(w)) {
      roots_[v] |= kTouched;
      if (w != v && w < chainUsed_.size()) chainUsed_[w] = 1;
    }
}

uint32_t ModuleBuilder::knownValue(uint32_t variable) const {
  for (const auto& [v, known] : known_)
    if (v == variable) return known;
  return 0;
}

// Whether every index along `indices` names a member of a type with a shape.
bool ModuleBuilder::forwardable(uint32_t type, const std::vector<uint32_t>& indices) const {
  for (uint32_t k : indices) {
    auto s = shapes_.find(type);
    if (s == shapes_.end() || k >= s->second.size()) return false;
    type = s->second[k];
  }
  return true;
}

// Member k of `whole`, a value of composite `type`: a constructor's operand,
// a null member of a null, or an extract.
uint32_t ModuleBuilder::memberOf(uint32_t whole, uint32_t type, uint32_t k) {
  const uint32_t memberType = shapes_.at(type)[k];
  if (auto c = constructs_.find(whole); c != constructs_.end() && c->second.size() == shapes_.at(type).size())
    return c->second[k];
  if (nulls_.count(whole)) return constNull(memberType);
  return value(spv::OpCompositeExtract, memberType, {whole, k});
}

uint32_t ModuleBuilder::memberAt(uint32_t whole, uint32_t type, const std::vector<uint32_t>& indices) {
  for (uint32_t k : indices) {
    whole = memberOf(whole, type, k);
    type = shapes_.at(type)[k];
  }
  return whole;
}

// `whole` with the member at indices[at...] replaced by `part`.
uint32_t ModuleBuilder::withMember(uint32_t whole, uint32_t type, const std::vector<uint32_t>& indices, size_t at,
                                   uint32_t part) {
  if (at == indices.size()) return part;
  const std::vector<uint32_t> members = shapes_.at(type);
  std::vector<uint32_t> parts(members.size());
  for (uint32_t k = 0; k < members.size(); ++k) {
    if (k != indices[at])
      parts[k] = memberOf(whole, type, k);
    else
      parts[k] = withMember(at + 1 == indices.size() ? 0 : memberOf(whole, type, k), members[k], indices, at + 1, part);
  }
  return value(spv::OpCompositeConstruct, type, parts);
}

void ModuleBuilder::forgetUsed(Operands operands) {
  if (known_.empty()) return;
  for (uint32_t w : operands)
    if (uint32_t v = rootOf(w)) forget(v);
}

void ModuleBuilder::op(spv::Op o, Operands operands) {
  if (o == spv::OpStore && operands.size() >= 2) {
    uint32_t pointer = *operands.begin(), stored = *(operands.begin() + 1), v = rootOf(pointer);
    if (v && v != pointer && operands.size() == 2)
      if (auto c = chains_.find(pointer); c != chains_.end())
        if (uint32_t known = knownValue(v)) {
          uint32_t whole = withMember(known, pointee_.at(v), c->second.indices, 0, stored);
          forget(v);
          known_.push_back({v, whole});
          markUsed({stored});
          emit(fnBody_, spv::OpStore, {}, {v, whole});
          return;
        }
    if (v && v != pointer && pointer < chainUsed_.size()) chainUsed_[pointer] = 1;
    if (v) forget(v);
    if (v && v == pointer && operands.size() == 2)
      known_.push_back({v, stored});
    else if (v)
      roots_[v] |= kTouched;  // through a chain, or with memory operands
    markUsed({stored});
  } else {
    forgetUsed(operands);
    markUsed(operands);
  }
  emit(fnBody_, o, {}, operands);
  switch (o) {
    case spv::OpBranch: case spv::OpBranchConditional: case spv::OpReturn: case spv::OpReturnValue:
    case spv::OpKill: case spv::OpUnreachable:
      blockOpen_ = false;
      break;
    default:
      break;
  }
}

uint32_t ModuleBuilder::value(spv::Op o, uint32_t type, Operands operands) {
  uint32_t first = operands.size() ? *operands.begin() : 0;
  uint32_t v = rootOf(first);
  bool wholeLoad = o == spv::OpLoad && v == first && v && operands.size() == 1;
  if (wholeLoad)
    if (uint32_t known = knownValue(v)) return known;
  if (o == spv::OpLoad && v && v != first && operands.size() == 1)
    if (auto c = chains_.find(first); c != chains_.end())
      if (uint32_t known = knownValue(v)) return memberAt(known, pointee_.at(v), c->second.indices);
  if (o == spv::OpFunctionCall)  // the callee may write a private variable
    std::erase_if(known_, [&](const std::pair<uint32_t, uint32_t>& k) {
      return std::find(privates_.begin(), privates_.end(), k.first) != privates_.end();
    });
  bool splat = o == spv::OpCompositeConstruct && operands.size() > 1 &&
               std::all_of(operands.begin(), operands.end(), [&](uint32_t x) { return x == first; });
  if (splat)
    for (const auto& [t, scalar, made] : splats_)
      if (t == type && scalar == first) return made;
  if (o == spv::OpCompositeConstruct)
    if (uint32_t whole = rebuilt(type, operands)) return whole;
  bool chain = (o == spv::OpAccessChain || o == spv::OpInBoundsAccessChain) && v;
  // A chain into a variable with constant indices, straight or through
  // another such chain: recorded, the variable not touched by it (yet).
  Chain recorded;
  auto base = chain && first != v ? chains_.find(first) : chains_.end();
  if (chain && (first == v || base != chains_.end()) && pointee_.count(v)) {
    recorded.variable = v;
    if (base != chains_.end()) {
      recorded.base = first;
      recorded.indices = base->second.indices;
    }
    for (auto it = operands.begin() + 1; it != operands.end() && recorded.variable; ++it) {
      auto c = intConstants_.find(*it);
      if (c == intConstants_.end()) recorded.variable = 0;
      else recorded.indices.push_back(c->second);
    }
    if (recorded.variable && !forwardable(pointee_.at(v), recorded.indices)) recorded.variable = 0;
  }
  if (o != spv::OpLoad && !chain) forgetUsed(operands);
  if (recorded.variable)
    markUsed(Operands(operands.begin() + 1, operands.end()));
  else
    markUsed(operands);
  uint32_t r = id();
  emit(fnBody_, o, {type, r}, operands);
  if (wholeLoad) known_.push_back({v, r});
  if (splat) splats_.push_back({type, first, r});
  if (chain) setRoot(r, v);
  if (recorded.variable) {
    if (chainUsed_.size() <= r) chainUsed_.resize(r + 1 + r / 2, 0);
    chains_.emplace(r, std::move(recorded));
  }
  if (o == spv::OpCompositeConstruct) constructs_[r].assign(operands.begin(), operands.end());
  if (o == spv::OpCompositeExtract && operands.size() == 2) extracts_[r] = {first, *(operands.begin() + 1)};
  typeOf_[r] = type;
  return r;
}

uint32_t ModuleBuilder::rebuilt(uint32_t type, Operands operands) const {
  if (operands.size() < 2) return 0;
  auto e = extracts_.find(*operands.begin());
  if (e == extracts_.end()) return 0;
  const uint32_t whole = e->second.first;
  auto t = typeOf_.find(whole);
  auto s = shapes_.find(type);
  if (t == typeOf_.end() || t->second != type || s == shapes_.end() || s->second.size() != operands.size()) return 0;
  uint32_t k = 0;
  for (uint32_t x : operands) {
    auto m = extracts_.find(x);
    if (m == extracts_.end() || m->second.first != whole || m->second.second != k++) return 0;
  }
  return whole;
}

uint32_t ModuleBuilder::ext(uint32_t type, uint32_t instruction, Operands operands) {
  forgetUsed(operands);
  markUsed(operands);
  uint32_t set = glslExt();
  uint32_t r = id();
  emit(fnBody_, spv::OpExtInst, {type, r, set, instruction}, operands);
  return r;
}

namespace {

// Keeps in `w` the instructions `keep` is true of.
template <typename Keep>
void keepOnly(std::vector<uint32_t>& w, Keep keep) {
  size_t out = 0;
  for (size_t at = 0, n; at < w.size(); at += n) {
    n = w[at] >> 16;
    if (!keep(&w[at])) continue;
    if (out != at) std::copy(w.begin() + at, w.begin() + at + n, w.begin() + out);
    out += n;
  }
  w.resize(out);
}

}  // namespace

// fnLocals_ holds only OpVariables (result type, id, storage, [initializer]);
// a dead one's stores are whole stores, three words each.
void ModuleBuilder::dropDeadLocals() {
  bool any = false;
  for (size_t at = 0; at < fnLocals_.size() && !any; at += fnLocals_[at] >> 16) any = dead(fnLocals_[at + 2]);
  if (!any) return;
  keepOnly(fnLocals_, [&](const uint32_t* i) {
    if (!dead(i[2])) return true;
    maybeUnused_.push_back(i[1]);  // the pointer type
    if ((i[0] >> 16) > 4) maybeUnused_.push_back(i[4]);  // the initializer
    return false;
  });
  keepOnly(fnBody_, [&](const uint32_t* i) {
    if ((i[0] & 0xffff) != spv::OpStore || rootOf(i[1]) != i[1] || !dead(i[1])) return true;
    maybeUnused_.push_back(i[2]);  // the value stored
    return false;
  });
}

// Drops the pointer types and constants in maybeUnused_ that nothing else
// names. Only globals and functions refer to them, and names and
// decorations by their first operand (the entry point's interface is
// variables, execution modes are literals). Any other word equal to one,
// a literal or an opcode that happens to match, keeps it.
void ModuleBuilder::dropUnusedGlobals() {
  if (maybeUnused_.empty()) return;
  auto [lo, hi] = std::minmax_element(maybeUnused_.begin(), maybeUnused_.end());
  uint32_t first = *lo, span = *hi - *lo;
  std::vector<uint8_t> seen(span + 1, 0);  // 1: a candidate; 2: named once (its definition); 3: used
  for (uint32_t c : maybeUnused_) seen[c - first] = 1;
  auto count = [&](uint32_t x) {
    if (uint32_t k = x - first; k <= span && seen[k] && seen[k] < 3) ++seen[k];
  };
  for (const Words* w : {&debug_, &annotations_})
    for (size_t at = 0; at < w->size(); at += (*w)[at] >> 16) count((*w)[at + 1]);
  for (const Words* w : {&globals_, &functions_})
    for (uint32_t x : *w) count(x);
  keepOnly(globals_, [&](const uint32_t* i) {
    auto o = static_cast<spv::Op>(i[0] & 0xffff);
    bool constant = o == spv::OpConstant || o == spv::OpConstantNull || o == spv::OpConstantComposite ||
                    o == spv::OpConstantTrue || o == spv::OpConstantFalse;
    uint32_t k = (o == spv::OpTypePointer ? i[1] : constant ? i[2] : first - 1) - first;
    return k > span || seen[k] != 2;
  });
  maybeUnused_.clear();
}

// Chains that every store and load through forwarded: nothing uses them.
void ModuleBuilder::dropUnusedChains() {
  if (chains_.empty()) return;
  // A chain used keeps the chains it continues.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [id, c] : chains_)
      if (chainUsed_[id] && c.base && !chainUsed_[c.base]) {
        chainUsed_[c.base] = 1;
        changed = true;
      }
  }
  keepOnly(fnBody_, [&](const uint32_t* i) {
    auto o = static_cast<spv::Op>(i[0] & 0xffff);
    if ((o != spv::OpAccessChain && o != spv::OpInBoundsAccessChain) || !chains_.count(i[2]) || chainUsed_[i[2]])
      return true;
    maybeUnused_.push_back(i[1]);  // the pointer type
    for (uint32_t k = 4; k < (i[0] >> 16); ++k) maybeUnused_.push_back(i[k]);  // the indices
    return false;
  });
}

void ModuleBuilder::endFunction() {
  dropUnusedChains();
  dropDeadLocals();
  functions_.insert(functions_.end(), fnHeader_.begin(), fnHeader_.end());
  functions_.insert(functions_.end(), fnLocals_.begin(), fnLocals_.end());
  functions_.insert(functions_.end(), fnBody_.begin(), fnBody_.end());
  emit(functions_, spv::OpFunctionEnd, {});
  inFunction_ = false;
  blockOpen_ = false;
}

std::vector<uint32_t> ModuleBuilder::finish() {
  dropUnusedGlobals();
  Words out = {spv::MagicNumber, version_, 0 /* generator: unregistered */, next_, 0};
  capability(spv::CapabilityShader);
  size_t total = out.size() + 2 * caps_.size() + extImports_.size() + 3;
  for (Words* w : {&entryPoints_, &execModes_, &debug_, &annotations_, &globals_, &functions_}) total += w->size();
  out.reserve(total);
  for (spv::Capability c : caps_) emit(out, spv::OpCapability, {static_cast<uint32_t>(c)});
  out.insert(out.end(), extImports_.begin(), extImports_.end());
  emit(out, spv::OpMemoryModel, {static_cast<uint32_t>(spv::AddressingModelLogical),
                                  static_cast<uint32_t>(spv::MemoryModelGLSL450)});
  for (Words* w : {&entryPoints_, &execModes_, &debug_, &annotations_, &globals_, &functions_})
    out.insert(out.end(), w->begin(), w->end());
  return out;
}

}  // namespace cgvk
