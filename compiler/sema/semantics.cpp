#include "sema/semantics.h"

#include <string>

namespace cgvk {

namespace {

// Spellings as string_views: the lookups compare lengths before bytes.
struct Row {
  SemanticUse use;
  std::string_view base;
  uint32_t first, last;
  int32_t location;
  const char* builtin;
};

const Row kRows[] = {
#define SEMANTIC(use, base, first, last, location, builtin) {SemanticUse::use, base, first, last, location, builtin},
#define SEMANTIC_ALIAS(spelling, canonical)
#define SEMANTIC_BASE_ALIAS(spelling, base)
#include "semantics.def"
#undef SEMANTIC
#undef SEMANTIC_ALIAS
#undef SEMANTIC_BASE_ALIAS
};

struct Alias {
  std::string_view spelling;
  std::string_view target;
  bool base;  // a base alias keeps the index that follows it
};

const Alias kAliases[] = {
#define SEMANTIC(use, base, first, last, location, builtin)
#define SEMANTIC_ALIAS(spelling, canonical) {spelling, canonical, false},
#define SEMANTIC_BASE_ALIAS(spelling, base) {spelling, base, true},
#include "semantics.def"
#undef SEMANTIC
#undef SEMANTIC_ALIAS
#undef SEMANTIC_BASE_ALIAS
};

}  // namespace

const char* semanticUseName(SemanticUse use) {
  switch (use) {
    case SemanticUse::VertexIn: return "a vertex program input";
    case SemanticUse::VertexOut: return "a vertex program output";
    case SemanticUse::FragmentIn: return "a fragment program input";
    case SemanticUse::FragmentOut: return "a fragment program output";
    case SemanticUse::GeometryIn: return "a geometry program input";
    case SemanticUse::GeometryOut: return "a geometry program output";
    case SemanticUse::TessControlIn: return "a tessellation control program input";
    case SemanticUse::TessControlOut: return "a tessellation control program output";
    case SemanticUse::TessEvalIn: return "a tessellation evaluation program input";
    case SemanticUse::TessEvalOut: return "a tessellation evaluation program output";
  }
  return "";
}

namespace {

// A written semantic, upper-cased and split into its base and index:
// "texcoord12" is TEXCOORD and 12. Every semantic and alias is short; a
// spelling longer than the buffer names none (`fits` is false).
struct Spelling {
  char upper[32];
  std::string_view text, base;
  uint32_t index = 0;
  bool fits = false;

  Spelling(const Spelling&) = delete;  // the views point into `upper`
  Spelling& operator=(const Spelling&) = delete;
  explicit Spelling(std::string_view written) {
    if (written.size() > sizeof upper) return;
    for (size_t i = 0; i < written.size(); ++i) {
      char c = written[i];
      upper[i] = c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
    }
    text = std::string_view(upper, written.size());
    fits = true;
    split(text);
  }

  // Sets base and index from `t` (trailing digits are the index).
  void split(std::string_view t) {
    size_t d = t.size();
    while (d > 0 && t[d - 1] >= '0' && t[d - 1] <= '9') --d;
    base = t.substr(0, d);
    index = 0;
    if (t.size() - d > 3) return;  // more digits than any semantic has: no index parsed that could overflow
    for (size_t i = d; i < t.size(); ++i) index = index * 10 + static_cast<uint32_t>(t[i] - '0');
  }
  uint32_t indexDigits() const { return static_cast<uint32_t>(text.size() - base.size()); }
};

// Folds an alias into the semantic it stands for (DIFFUSE: COLOR0, TEX3:
// TEXCOORD3); aliases name no other alias, so one pass does.
void foldAlias(Spelling& s) {
  for (const Alias& a : kAliases) {
    if (!a.base && s.text == a.spelling) return s.split(a.target);
    if (a.base && s.base == a.spelling) {
      s.base = a.target;
      return;
    }
  }
}

// The first row of `base` with `index` in its range, in `use` or, without
// one, in any use.
const Row* findRow(std::string_view base, uint32_t index, std::optional<SemanticUse> use) {
  for (const Row& r : kRows)
    if (base == r.base && index >= r.first && index <= r.last && (!use || r.use == *use)) return &r;
  return nullptr;
}

// The canonical spelling of `index` of row `r`: an indexed base with it.
std::string spell(const Row& r, uint32_t index) {
  return r.last > r.first ? std::string(r.base) + std::to_string(index) : std::string(r.base);
}

std::string upper(std::string_view written) {
  std::string out(written);
  for (char& c : out) c = c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c;
  return out;
}

}  // namespace

std::optional<SemanticInfo> resolveSemantic(std::string_view written, SemanticUse use, bool* known) {
  bool ignored = false;
  if (!known) known = &ignored;
  *known = false;
  Spelling s(written);
  if (!s.fits || s.indexDigits() > 3) return std::nullopt;
  foldAlias(s);
  *known = findRow(s.base, s.index, std::nullopt) != nullptr;
  const Row* r = findRow(s.base, s.index, use);
  if (!r) return std::nullopt;
  SemanticInfo info;
  info.canonical = spell(*r, s.index);
  info.location = r->location < 0 ? -1 : r->location + static_cast<int32_t>(s.index - r->first);
  info.builtin = r->builtin;
  info.index = s.index;
  return info;
}

SemanticName nameSemantic(std::string_view written) {
  SemanticName n;
  Spelling s(written);
  if (!s.fits || s.indexDigits() > 3) {  // no semantic: the spelling as it is
    n.canonical = n.base = upper(written);
    return n;
  }
  const std::string digits(s.text.substr(s.base.size()));
  foldAlias(s);
  n.base = std::string(s.base);
  n.index = s.index;
  const Row* r = findRow(s.base, s.index, std::nullopt);
  n.known = r != nullptr;
  n.canonical = r ? spell(*r, s.index) : n.base + digits;
  return n;
}

std::string canonicalSemantic(std::string_view written) { return nameSemantic(written).canonical; }

std::string builtinSemantic(std::string_view builtin, SemanticUse use) {
  for (const Row& r : kRows)
    if (r.use == use && !builtin.empty() && builtin == r.builtin) return spell(r, r.first);
  return "";
}

std::string semanticAtLocation(int32_t location, SemanticUse use) {
  for (const Row& r : kRows) {
    if (r.use != use || r.location < 0 || location < r.location) continue;
    const auto index = r.first + static_cast<uint32_t>(location - r.location);
    if (index <= r.last) return spell(r, index);
  }
  return "";
}

std::string semanticIndexRange(std::string_view written, SemanticUse use) {
  Spelling s(written);
  if (!s.fits) return "";
  foldAlias(s);
  for (const Row& r : kRows)
    if (r.use == use && s.base == r.base && r.last > r.first)
      return std::string(s.base) + std::to_string(r.first) + "-" + std::to_string(r.last);
  return "";
}

}  // namespace cgvk
