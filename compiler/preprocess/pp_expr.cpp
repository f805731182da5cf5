// The controlling expressions of #if and #elif (C99 6.10.1): integer constant
// expressions (6.6) over intmax_t and uintmax_t, here 64 bits, with C's
// operators, precedence, usual arithmetic conversions and short-circuiting.
// Identifiers left after macro replacement are 0 (6.10.1p4).
#include <cctype>
#include <limits>

#include "preprocess/pp_internal.h"

namespace cgvk::pp {

namespace {

// A value of the expression: its bits, and whether its type is uintmax_t.
struct Value {
  uint64_t bits = 0;
  bool isUnsigned = false;
  int64_t s() const { return static_cast<int64_t>(bits); }
  bool truth() const { return bits != 0; }
};

Value signedValue(int64_t v) { return {static_cast<uint64_t>(v), false}; }

class Evaluator {
 public:
  Evaluator(const PTokens& toks, Loc where, DiagList& diags) : toks_(toks), where_(where), diags_(diags) {}

  std::optional<bool> run() {
    if (toks_.empty()) {
      error(where_, "#if or #elif without an expression");
      return std::nullopt;
    }
    Value v = comma(true);
    if (!failed_ && pos_ < toks_.size()) unexpected();
    if (failed_) return std::nullopt;
    return v.truth();
  }

 private:
  const Token* peek() const { return pos_ < toks_.size() ? &toks_[pos_].tok : nullptr; }
  bool at(Tok k) const { return peek() && peek()->is(k); }
  Loc here() const { return peek() ? peek()->where() : (toks_.empty() ? where_ : toks_.back().tok.where()); }

  void error(Loc at, std::string message) {
    if (!failed_) diags_.report(DiagId::PreprocessorError, at, std::move(message));
    failed_ = true;
  }
  void unexpected() {
    if (!peek()) {
      error(here(), "the preprocessor expression ends early");
    } else {
      error(here(), "'" + std::string(peek()->text) + "' is not valid in a preprocessor expression here");
    }
  }

  // expression: conditional (',' conditional)*. A comma is allowed where GCC
  // and Clang allow it (C99 6.6p3 only forbids it where it is evaluated).
  Value comma(bool eval) {
    Value v = conditional(eval);
    while (!failed_ && at(Tok::Comma)) {
      ++pos_;
      v = conditional(eval);
    }
    return v;
  }

  // conditional: binary ('?' expression ':' conditional)?  (6.5.15)
  Value conditional(bool eval) {
    if (++depth_ > kMaxExpressionDepth) {
      if (!failed_)
        diags_.report(DiagId::LimitExceeded, here(),
                      "preprocessor expression nested more than " + std::to_string(kMaxExpressionDepth) + " deep");
      failed_ = true;
      return {};
    }
    Value c = binary(1, eval);
    if (!failed_ && at(Tok::Question)) {
      ++pos_;
      Value a = comma(eval && c.truth());
      if (!failed_ && !at(Tok::Colon)) {
        error(here(), "expected ':' in a conditional preprocessor expression");
      } else if (!failed_) {
        ++pos_;
        Value b = conditional(eval && !c.truth());
        // The result has the usual arithmetic conversions of both arms (6.5.15p5).
        Value r = c.truth() ? a : b;
        r.isUnsigned = a.isUnsigned || b.isUnsigned;
        c = r;
      }
    }
    --depth_;
    return c;
  }

  // Precedence climbing over the binary operators of precedence >= `min`.
  Value binary(int min, bool eval) {
    Value left = unary(eval);
    for (;;) {
      if (failed_ || !peek()) return left;
      Tok op = peek()->kind;
      int p = binaryPrecedence(op);
      if (p == 0 || p < min) return left;
      Loc opLoc = peek()->where();
      ++pos_;
      // && and || do not evaluate their right operand when the left decides (6.5.13-14).
      bool rightEval = eval && !(op == Tok::AmpAmp && !left.truth()) && !(op == Tok::PipePipe && left.truth());
      Value right = binary(p + 1, rightEval);
      if (failed_) return left;
      left = apply(op, left, right, eval, opLoc);
    }
  }

  Value apply(Tok op, Value a, Value b, bool eval, Loc opLoc) {
    bool u = a.isUnsigned || b.isUnsigned;  // usual arithmetic conversions
    auto cmp = [&](bool lt, bool eq, bool gt) {
      bool less = u ? a.bits < b.bits : a.s() < b.s();
      bool equal = a.bits == b.bits;
      return signedValue((less && lt) || (equal && eq) || (!less && !equal && gt));
    };
    switch (op) {
      case Tok::PipePipe: return signedValue(a.truth() || b.truth());
      case Tok::AmpAmp: return signedValue(a.truth() && b.truth());
      case Tok::Pipe: return {a.bits | b.bits, u};
      case Tok::Caret: return {a.bits ^ b.bits, u};
      case Tok::Amp: return {a.bits & b.bits, u};
      case Tok::EqualEqual: return cmp(false, true, false);
      case Tok::NotEqual: return cmp(true, false, true);
      case Tok::Less: return cmp(true, false, false);
      case Tok::Greater: return cmp(false, false, true);
      case Tok::LessEqual: return cmp(true, true, false);
      case Tok::GreaterEqual: return cmp(false, true, true);
      case Tok::Plus: return {a.bits + b.bits, u};  // wraps: no undefined overflow here
      case Tok::Minus: return {a.bits - b.bits, u};
      case Tok::Star: return {a.bits * b.bits, u};
      case Tok::Slash:
      case Tok::Percent: {
        if (b.bits == 0) {
          if (eval) error(opLoc, "division by zero in a preprocessor expression");
          return {0, u};
        }
        bool div = op == Tok::Slash;
        if (u) return {div ? a.bits / b.bits : a.bits % b.bits, true};
        // INT64_MIN / -1 overflows: it wraps to INT64_MIN, remainder 0.
        if (a.s() == std::numeric_limits<int64_t>::min() && b.s() == -1) return {div ? a.bits : 0, false};
        return signedValue(div ? a.s() / b.s() : a.s() % b.s());
      }
      case Tok::Shl:
      case Tok::Shr: {
        // The left operand's type; counts outside 0..63 are undefined in C:
        // a negative count shifts the other way and a large one empties, as GCC does.
        int64_t count = b.isUnsigned && b.bits > 64 ? 64 : b.s();
        bool left = op == Tok::Shl;
        if (count < 0) {
          left = !left;
          count = count < -64 ? 64 : -count;
        }
        if (left) return {count >= 64 ? 0 : a.bits << count, a.isUnsigned};
        if (a.isUnsigned) return {count >= 64 ? 0 : a.bits >> count, true};
        if (count >= 64) return signedValue(a.s() < 0 ? -1 : 0);
        return signedValue(a.s() >> count);
      }
      default: return a;
    }
  }

  // unary: ('+' | '-' | '~' | '!') unary | primary  (6.5.3.3)
  Value unary(bool eval) {
    const Token* t = peek();
    if (!t) {
      unexpected();
      return {};
    }
    if (t->is(Tok::Plus) || t->is(Tok::Minus) || t->is(Tok::Tilde) || t->is(Tok::Bang)) {
      if (++depth_ > kMaxExpressionDepth) {
        if (!failed_)
          diags_.report(DiagId::LimitExceeded, t->where(),
                        "preprocessor expression nested more than " + std::to_string(kMaxExpressionDepth) + " deep");
        failed_ = true;
        return {};
      }
      ++pos_;
      Value v = unary(eval);
      --depth_;
      switch (t->kind) {
        case Tok::Minus: return {0 - v.bits, v.isUnsigned};
        case Tok::Tilde: return {~v.bits, v.isUnsigned};
        case Tok::Bang: return signedValue(!v.truth());
        default: return v;
      }
    }
    return primary(eval);
  }

  // primary: integer-literal | identifier | '(' expression ')'
  Value primary(bool eval) {
    const Token* t = peek();
    if (t->is(Tok::LParen)) {
      ++pos_;
      Value v = comma(eval);
      if (!failed_ && !at(Tok::RParen)) {
        error(here(), "expected ')' in a preprocessor expression");
      } else if (!failed_) {
        ++pos_;
      }
      return v;
    }
    if (t->is(Tok::Identifier)) {
      ++pos_;
      return {};
    }
    if (t->is(Tok::IntLiteral)) {
      ++pos_;
      return literal(*t);
    }
    if (t->is(Tok::FloatLiteral)) {
      error(t->where(), "floating-point literal '" + std::string(t->text) + "' in a preprocessor expression");
    } else if (t->is(Tok::StringLiteral)) {
      error(t->where(), "string literal in a preprocessor expression");
    } else {
      unexpected();
    }
    return {};
  }

  // An integer constant (6.4.4.1): decimal, octal or hex, suffixes u and l.
  Value literal(const Token& t) {
    std::string_view s = t.text;
    size_t i = 0;
    unsigned base = 10;
    if (s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
      base = 16;
      i = 2;
    } else if (s[0] == '0') {
      base = 8;
    }
    uint64_t v = 0;
    bool overflow = false;
    size_t digits = 0;
    for (; i < s.size(); ++i, ++digits) {
      char c = s[i];
      unsigned d;
      if (c >= '0' && c <= '9') d = static_cast<unsigned>(c - '0');
      else if (base == 16 && std::isxdigit(static_cast<unsigned char>(c))) d = static_cast<unsigned>(std::tolower(c) - 'a' + 10);
      else break;
      if (d >= base) break;
      if (v > (std::numeric_limits<uint64_t>::max() - d) / base) overflow = true;
      v = v * base + d;
    }
    bool isUnsigned = false;
    size_t ls = 0;
    for (; i < s.size(); ++i) {
      char c = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i])));
      if (c == 'u' && !isUnsigned) isUnsigned = true;
      else if (c == 'l' && ls < 2) ++ls;
      else break;
    }
    if (i < s.size() || (base == 16 && digits == 0)) {
      error(t.where(), "invalid integer literal '" + std::string(s) + "' in a preprocessor expression");
      return {};
    }
    if (overflow) {
      error(t.where(), "integer literal '" + std::string(s) + "' is too large");
      return {};
    }
    // Too large for intmax_t: the literal is unsigned (GCC does so for decimals too).
    if (v > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) isUnsigned = true;
    return {v, isUnsigned};
  }

  const PTokens& toks_;
  Loc where_;
  DiagList& diags_;
  size_t pos_ = 0;
  int depth_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<bool> evaluateCondition(const PTokens& toks, Loc where, DiagList& diags) {
  return Evaluator(toks, where, diags).run();
}

}  // namespace cgvk::pp
