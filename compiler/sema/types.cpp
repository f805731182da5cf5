#include "sema/types.h"

#include <cstring>

namespace cgvk {

namespace {

std::string kindKey(const Type& t) {
  std::string k = std::to_string(static_cast<int>(t.kind)) + ":" + std::to_string(static_cast<int>(t.scalar)) + ":" +
                  std::to_string(t.rows) + ":" + std::to_string(t.cols) + ":" + std::to_string(t.arraySize) + ":" +
                  std::to_string(static_cast<int>(t.dim)) + ":";
  k += std::to_string(reinterpret_cast<uintptr_t>(t.element));
  return k;
}

const char* const kSamplerNames[] = {"sampler1D", "sampler2D", "sampler3D", "samplerCUBE", "samplerRECT"};

}  // namespace

ValueType Type::valueType() const {
  ValueType v;
  v.scalar = scalar;
  v.rows = kind == TypeKind::Matrix ? rows : 1;
  v.columns = cols;
  v.matrix = kind == TypeKind::Matrix;
  v.name = name;
  return v;
}

TypeTable::TypeTable() {
  Type v;
  v.kind = TypeKind::Void;
  v.name = "void";
  void_ = intern(v);
  Type e;
  e.kind = TypeKind::Error;
  e.name = "<error>";
  error_ = intern(e);
  Type s;
  s.kind = TypeKind::String;
  s.name = "string";
  string_ = intern(s);
}

const Type* TypeTable::intern(Type t) {
  std::string key = kindKey(t);
  auto it = byKey_.find(key);
  if (it != byKey_.end()) return it->second.get();
  auto p = std::make_unique<Type>(std::move(t));
  const Type* raw = p.get();
  byKey_.emplace(std::move(key), std::move(p));
  return raw;
}

const Type* TypeTable::scalar(ScalarKind k) {
  Type t;
  t.kind = TypeKind::Scalar;
  t.scalar = k;
  t.name = scalarName(k);
  return intern(t);
}

const Type* TypeTable::vector(ScalarKind k, uint32_t n) {
  Type t;
  t.kind = TypeKind::Vector;
  t.scalar = k;
  t.cols = n;
  t.name = std::string(k == ScalarKind::UInt ? "uint" : scalarName(k)) + std::to_string(n);
  return intern(t);
}

const Type* TypeTable::matrix(ScalarKind k, uint32_t rows, uint32_t cols) {
  Type t;
  t.kind = TypeKind::Matrix;
  t.scalar = k;
  t.rows = rows;
  t.cols = cols;
  t.name = std::string(k == ScalarKind::UInt ? "uint" : scalarName(k)) + std::to_string(rows) + "x" +
           std::to_string(cols);
  return intern(t);
}

const Type* TypeTable::withScalar(const Type* shape, ScalarKind k) {
  switch (shape->kind) {
    case TypeKind::Scalar: return scalar(k);
    case TypeKind::Vector: return vector(k, shape->cols);
    case TypeKind::Matrix: return matrix(k, shape->rows, shape->cols);
    default: return shape;
  }
}

const Type* TypeTable::array(const Type* element, uint32_t size) {
  Type t;
  t.kind = TypeKind::Array;
  t.element = element;
  t.arraySize = size;
  t.elements = element->elements * size;
  t.name = element->name + "[" + std::to_string(size) + "]";
  return intern(t);
}

const Type* TypeTable::sampler(SamplerDim dim) {
  Type t;
  t.kind = TypeKind::Sampler;
  t.dim = dim;
  t.name = kSamplerNames[static_cast<int>(dim)];
  return intern(t);
}

const Type* TypeTable::structType(const StructDecl* decl, std::string name, std::vector<const Type*> fields,
                                  std::vector<std::string> names) {
  auto t = std::make_unique<Type>();
  t->kind = TypeKind::Struct;
  t->decl = decl;
  t->name = std::move(name);
  t->fields = std::move(fields);
  t->fieldNames = std::move(names);
  t->elements = 0;
  for (const Type* f : t->fields) t->elements += f->elements;
  structs_.push_back(std::move(t));
  return structs_.back().get();
}

const Type* TypeTable::builtin(std::string_view name) {
  if (name == "void") return void_;
  if (name == "string") return string_;
  if (name == "sampler") return sampler(SamplerDim::Dim2D);
  for (int i = 0; i < 5; ++i)
    if (name == kSamplerNames[i]) return sampler(static_cast<SamplerDim>(i));
  struct Base {
    const char* name;
    ScalarKind kind;
  };
  // double lowers to float: the vertex and fragment profiles had no doubles.
  static const Base bases[] = {{"float", ScalarKind::Float}, {"half", ScalarKind::Half},
                               {"fixed", ScalarKind::Fixed}, {"int", ScalarKind::Int},
                               {"bool", ScalarKind::Bool},   {"double", ScalarKind::Float},
                               {"uint", ScalarKind::UInt}};
  for (const Base& b : bases) {
    size_t len = std::strlen(b.name);
    if (name.substr(0, len) != b.name) continue;
    std::string_view rest = name.substr(len);
    if (rest.empty()) return scalar(b.kind);
    auto dim = [](char c) { return c >= '1' && c <= '4'; };
    if (rest.size() == 1 && dim(rest[0])) return vector(b.kind, rest[0] - '0');
    if (rest.size() == 3 && dim(rest[0]) && rest[1] == 'x' && dim(rest[2]))
      return matrix(b.kind, rest[0] - '0', rest[2] - '0');
  }
  return nullptr;
}

}  // namespace cgvk
