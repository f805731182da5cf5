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

}  // namespace

std::optional<SemanticInfo> resolveSemantic(std::string_view written, SemanticUse use, bool* known) {
  *known = false;
  Spelling s(written);
  if (!s.fits || s.indexDigits() > 3) return std::nullopt;
  for (const Alias& a : kAliases) {
    if (!a.base && s.text == a.spelling) {
      s.split(a.target);
      break;
    }
    if (a.base && s.base == a.spelling) {
      s.base = a.target;
      break;
    }
  }
  for (const Row& r : kRows) {
    if (s.base != r.base) continue;
    if (s.index < r.first || s.index > r.last) continue;
    *known = true;
    if (r.use != use) continue;
    SemanticInfo info;
    bool indexed = r.last > r.first;
    info.canonical = std::string(s.base);
    if (indexed) info.canonical += std::to_string(s.index);
    info.location = r.location < 0 ? -1 : r.location + static_cast<int32_t>(s.index - r.first);
    info.builtin = r.builtin;
    info.index = s.index;
    return info;
  }
  return std::nullopt;
}

std::string semanticIndexRange(std::string_view written, SemanticUse use) {
  Spelling s(written);
  if (!s.fits) return "";
  for (const Alias& a : kAliases)
    if (a.base && s.base == a.spelling) s.base = a.target;
  for (const Row& r : kRows)
    if (r.use == use && s.base == r.base && r.last > r.first)
      return std::string(s.base) + std::to_string(r.first) + "-" + std::to_string(r.last);
  return "";
}

}  // namespace cgvk
