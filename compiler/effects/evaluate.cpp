// Effect expressions evaluated to values: literals, enumerants, effect
// parameters, constructors (`int2(SrcAlpha, One)`), brace lists, and the
// arithmetic, comparison and logical operators, component by component.
#include <cmath>
#include <cstdint>

#include "effects/effect.h"
#include "effects/states.h"

namespace cgvk::effects {

namespace {

using T = Value::Type;

Evaluation fail(std::string why) { return {Value{}, std::move(why)}; }

Value scalar(T type, double n) {
  Value v;
  v.type = type;
  v.scalars.push_back({n, {}});
  return v;
}

// The wider of two numeric types: float over int over bool.
T wider(T a, T b) {
  if (a == T::Float || b == T::Float) return T::Float;
  if (a == T::Int || b == T::Int) return T::Int;
  return T::Bool;
}

bool numeric(const Value& v) { return v.type == T::Bool || v.type == T::Int || v.type == T::Float; }

// "float4x4" -> (Float, 4, 4); "int2" -> (Int, 1, 2); false for other names.
bool constructorType(std::string_view name, T* type, int* rows, int* columns) {
  struct Base { std::string_view name; T type; };
  constexpr Base bases[] = {{"bool", T::Bool}, {"int", T::Int}, {"float", T::Float}, {"half", T::Float},
                            {"fixed", T::Float}, {"double", T::Float}};
  for (const Base& b : bases) {
    if (name.substr(0, b.name.size()) != b.name) continue;
    std::string_view rest = name.substr(b.name.size());
    *type = b.type;
    *rows = 1;
    *columns = 1;
    if (rest.empty()) return true;
    if (rest.size() == 1 && rest[0] >= '1' && rest[0] <= '4') {
      *columns = rest[0] - '0';
      return true;
    }
    if (rest.size() == 3 && rest[1] == 'x' && rest[0] >= '1' && rest[0] <= '4' && rest[2] >= '1' && rest[2] <= '4') {
      *rows = rest[0] - '0';
      *columns = rest[2] - '0';
      return true;
    }
    return false;
  }
  return false;
}

double convert(T to, double n) {
  if (to == T::Bool) return n != 0 ? 1 : 0;
  if (to == T::Int) return std::trunc(n);
  return n;
}

Evaluation unary(const std::string& op, Value v) {
  if (!numeric(v)) return fail("operator '" + op + "' needs a number");
  for (Scalar& s : v.scalars) {
    s.enumerant.clear();
    if (op == "-") s.number = -s.number;
    else if (op == "!") s.number = s.number == 0 ? 1 : 0;
    else if (op == "~") s.number = static_cast<double>(~static_cast<int32_t>(s.number));
  }
  if (op == "!") v.type = T::Bool;
  if (op == "~") v.type = T::Int;
  return {std::move(v), {}};
}

Evaluation binary(const std::string& op, const Value& a, const Value& b) {
  if (!numeric(a) || !numeric(b)) return fail("operator '" + op + "' needs numbers");
  size_t n = std::max(a.scalars.size(), b.scalars.size());
  if (a.scalars.size() != n && a.scalars.size() != 1) return fail("operands of '" + op + "' differ in size");
  if (b.scalars.size() != n && b.scalars.size() != 1) return fail("operands of '" + op + "' differ in size");
  const Value& shape = a.scalars.size() == n ? a : b;
  Value r;
  r.type = wider(a.type, b.type);
  r.rows = shape.rows;
  r.columns = shape.columns;
  bool logical = op == "==" || op == "!=" || op == "<" || op == ">" || op == "<=" || op == ">=" || op == "&&" ||
                 op == "||";
  for (size_t i = 0; i < n; ++i) {
    double x = a.scalars[a.scalars.size() == 1 ? 0 : i].number;
    double y = b.scalars[b.scalars.size() == 1 ? 0 : i].number;
    auto xi = static_cast<int64_t>(x), yi = static_cast<int64_t>(y);
    double z = 0;
    if (op == "+") z = x + y;
    else if (op == "-") z = x - y;
    else if (op == "*") z = x * y;
    else if (op == "/") {
      if (r.type != T::Float && yi == 0) return fail("division by zero");
      z = r.type == T::Float ? x / y : static_cast<double>(xi / yi);
    } else if (op == "%") {
      if (yi == 0) return fail("division by zero");
      z = r.type == T::Float ? std::fmod(x, y) : static_cast<double>(xi % yi);
    } else if (op == "==") z = x == y;
    else if (op == "!=") z = x != y;
    else if (op == "<") z = x < y;
    else if (op == ">") z = x > y;
    else if (op == "<=") z = x <= y;
    else if (op == ">=") z = x >= y;
    else if (op == "&&") z = x != 0 && y != 0;
    else if (op == "||") z = x != 0 || y != 0;
    else if (op == "&") z = static_cast<double>(xi & yi);
    else if (op == "|") z = static_cast<double>(xi | yi);
    else if (op == "^") z = static_cast<double>(xi ^ yi);
    else if (op == "<<") z = static_cast<double>(static_cast<int32_t>(static_cast<uint32_t>(xi) << (yi & 31)));
    else if (op == ">>") z = static_cast<double>(static_cast<int32_t>(xi) >> (yi & 31));
    else return fail("operator '" + op + "' has no constant value");
    r.scalars.push_back({z, {}});
  }
  if (logical) r.type = T::Bool;
  else if (op == "&" || op == "|" || op == "^" || op == "<<" || op == ">>") r.type = T::Int;
  return {std::move(r), {}};
}

// Flattens values into one of `type` (constructors and brace lists).
Evaluation gather(const std::vector<Value>& parts, T type, int rows, int columns) {
  Value r;
  r.type = type;
  r.rows = static_cast<uint8_t>(rows);
  r.columns = static_cast<uint8_t>(columns);
  for (const Value& p : parts) {
    if (!numeric(p)) return fail(std::string("a ") + valueTypeName(p.type) + " inside a numeric value");
    for (const Scalar& s : p.scalars) r.scalars.push_back({convert(type, s.number), s.enumerant});
  }
  return {std::move(r), {}};
}

}  // namespace

Evaluation evaluate(const Expr& e, const StateInfo* state, const ParameterLookup& lookup) {
  using Kind = Expr::Kind;
  switch (e.kind) {
    case Kind::Number: return {scalar(e.integer ? T::Int : T::Float, e.number), {}};
    case Kind::Bool: return {scalar(T::Bool, e.number), {}};
    case Kind::Null: {
      Value v;
      v.type = T::Null;
      return {v, {}};
    }
    case Kind::String: {
      Value v;
      v.type = T::String;
      v.text = e.text;
      return {v, {}};
    }
    case Kind::Name: {
      if (state) {
        std::string_view spelled = findEnumerant(*state, e.text);
        if (!spelled.empty()) {
          Value v = scalar(T::Int, 0);
          v.scalars[0].enumerant = std::string(spelled);
          return {v, {}};
        }
      }
      if (const Value* p = lookup ? lookup(e.text) : nullptr) {
        if (p->type == T::None) return fail("effect parameter '" + e.text + "' has no constant value");
        return {*p, {}};
      }
      if (state)
        return fail("'" + e.text + "' is neither a value of " + state->name + " nor an effect parameter");
      return fail("'" + e.text + "' is not an effect parameter");
    }
    case Kind::Construct:
    case Kind::List: {
      std::vector<Value> parts;
      for (const Expr& o : e.operands) {
        Evaluation x = evaluate(o, state, lookup);
        if (!x.error.empty()) return x;
        parts.push_back(std::move(x.value));
      }
      size_t count = 0;
      T widest = T::Bool;
      for (const Value& p : parts) {
        count += p.scalars.size();
        if (numeric(p)) widest = wider(widest, p.type);
      }
      if (e.kind == Kind::List) {
        if (parts.size() == 1 && !numeric(parts[0])) return {parts[0], {}};
        return gather(parts, widest, 1, static_cast<int>(count));
      }
      T type;
      int rows, columns;
      if (!constructorType(e.text, &type, &rows, &columns))
        return fail("'" + e.text + "(...)' has no constant value");
      size_t want = static_cast<size_t>(rows * columns);
      if (count == 1 && want > 1) {  // float4(0): every component
        Evaluation one = gather(parts, type, 1, 1);
        if (!one.error.empty()) return one;
        one.value.scalars.assign(want, one.value.scalars[0]);
        one.value.rows = static_cast<uint8_t>(rows);
        one.value.columns = static_cast<uint8_t>(columns);
        return one;
      }
      if (count != want)
        return fail(e.text + " needs " + std::to_string(want) + " values, got " + std::to_string(count));
      return gather(parts, type, rows, columns);
    }
    case Kind::Unary: {
      Evaluation x = evaluate(e.operands[0], state, lookup);
      if (!x.error.empty()) return x;
      if (e.text == "+") return x;
      return unary(e.text, std::move(x.value));
    }
    case Kind::Binary: {
      Evaluation x = evaluate(e.operands[0], state, lookup);
      if (!x.error.empty()) return x;
      Evaluation y = evaluate(e.operands[1], state, lookup);
      if (!y.error.empty()) return y;
      return binary(e.text, x.value, y.value);
    }
    case Kind::Index: {
      Evaluation x = evaluate(e.operands[0], state, lookup);
      if (!x.error.empty()) return x;
      Evaluation i = evaluate(e.operands[1], nullptr, lookup);
      if (!i.error.empty()) return i;
      if (!numeric(x.value) || !numeric(i.value) || i.value.scalars.size() != 1)
        return fail("'" + e.source + "' cannot be indexed");
      auto at = static_cast<int64_t>(i.value.scalars[0].number);
      size_t width = x.value.rows > 1 ? x.value.columns : 1;
      size_t count = x.value.scalars.size() / width;
      if (at < 0 || static_cast<size_t>(at) >= count)
        return fail("index " + std::to_string(at) + " is outside '" + e.operands[0].source + "'");
      Value r;
      r.type = x.value.type;
      r.columns = static_cast<uint8_t>(width);
      r.scalars.assign(x.value.scalars.begin() + at * width, x.value.scalars.begin() + (at + 1) * width);
      return {std::move(r), {}};
    }
    case Kind::Call: return fail("'" + e.source + "' has no constant value");
  }
  return fail("'" + e.source + "' has no constant value");
}

}  // namespace cgvk::effects
