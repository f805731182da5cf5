// Tessellation programs (Cg 3.1, gp5tcp and gp5tep): the words before the
// entry (`gp5tcp PATCH_16`, `gp5tep QUADS PATCH_16 SPACE_FRACTIONAL_EVEN
// ORDER_CCW`), else cgc's -po words, which give AttribArray<T> its length;
// the entry's parameters: a control program reads the patch's control
// points and its own (CONTROLPOINT_ID), writes its control point's outputs,
// the tessellation levels (EDGETESS, INNERTESS) and per-patch values
// (PATCH); an evaluation program reads the control points, the patch
// values and its place in the patch (UV, TESSCOORD) and writes what a
// vertex program writes.
#include <charconv>

#include "sema/sema_impl.h"
#include "sema/semantics.h"

namespace cgvk {

namespace {

std::optional<TessDomain> domainWord(std::string_view w) {
  if (w == "QUADS") return TessDomain::Quads;
  if (w == "TRIANGLES") return TessDomain::Triangles;
  // ISOLINES is the manual's word; LINES reads the same.
  if (w == "ISOLINES" || w == "LINES") return TessDomain::Isolines;
  return std::nullopt;
}

std::optional<TessSpacing> spacingWord(std::string_view w) {
  for (auto s : {TessSpacing::Equal, TessSpacing::FractionalOdd, TessSpacing::FractionalEven})
    if (w == tessWord(s)) return s;
  return std::nullopt;
}

std::optional<TessOrder> orderWord(std::string_view w) {
  for (auto o : {TessOrder::Cw, TessOrder::Ccw})
    if (w == tessWord(o)) return o;
  return std::nullopt;
}

bool perPatchBuiltin(const std::string& b) {
  return b == "InvocationId" || b == "PrimitiveId" || b == "TessCoord" || b == "TessLevelOuter" ||
         b == "TessLevelInner";
}

bool perPatchSemantic(const InterfaceVar& v) { return v.semantic.rfind("PATCH", 0) == 0; }

}  // namespace

// The function named as the entry whose words are this compile's: a file
// may hold a control and an evaluation program both named `main`
// (tess_simple.cg).
FunctionDecl* Checker::stageEntry() {
  FunctionDecl* entry = nullptr;
  for (auto& f : tu_.functions)
    if (f->name == opts_.entry && f->body && profileFit(f.get(), false) >= 0) entry = f.get();
  return entry;
}

void Checker::findTessellationWords() {
  FunctionDecl* entry = stageEntry();
  if (!entry) return;  // reported with the entry
  const bool control = opts_.stage == Stage::TessControl;
  TessWords t;
  std::optional<TessSpacing> spacing;
  std::optional<TessOrder> order;
  bool ok = true;
  // The -po words first; the entry's own replace them, and two of one kind there are an error.
  auto apply = [&](std::string_view w, bool own, Loc loc) {
    auto misplaced = [&](const char* what) {
      diags_.report(DiagId::TessellationWord, loc,
                    "'" + std::string(w) + "' before '" + entry->name + "' is " + what +
                        "; a tessellation control program names only its patch size (PATCH_n)",
                    static_cast<uint32_t>(w.size()));
      ok = false;
    };
    auto repeated = [&](bool same) {
      if (own && !same) {
        diags_.report(DiagId::TessellationWord, loc,
                      "'" + std::string(w) + "' before '" + entry->name + "' contradicts an earlier word of its kind",
                      static_cast<uint32_t>(w.size()));
        ok = false;
      }
    };
    if (w.size() > 6 && w.substr(0, 6) == "PATCH_") {
      uint32_t n = 0;
      std::string_view digits = w.substr(6);
      auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
      if (ec != std::errc() || end != digits.data() + digits.size() || n < 1 || n > kMaxPatchVertices) {
        diags_.report(DiagId::PatchSize, loc,
                      "'" + std::string(w) + "': a patch has 1 to " + std::to_string(kMaxPatchVertices) +
                          " control points (PATCH_1 .. PATCH_" + std::to_string(kMaxPatchVertices) + ")",
                      static_cast<uint32_t>(w.size()));
        ok = false;
        return;
      }
      repeated(t.patch == 0 || t.patch == n);
      t.patch = n;
    } else if (auto d = domainWord(w)) {
      if (control) return misplaced("an evaluation program's domain");
      repeated(!t.domain || *t.domain == *d);
      t.domain = d;
    } else if (auto s = spacingWord(w)) {
      if (control) return misplaced("an evaluation program's spacing");
      repeated(!spacing || *spacing == *s);
      spacing = s;
    } else if (auto o = orderWord(w)) {
      if (control) return misplaced("an evaluation program's winding");
      repeated(!order || *order == *o);
      order = o;
    } else if (w == "POINT_MODE") {
      if (control) return misplaced("an evaluation program's point mode");
      t.pointMode = true;
    }
  };
  for (const std::string& w : opts_.tessellationWords) apply(w, false, entry->loc);
  // The entry's words replace -po's of their kind.
  TessWords fromOptions = t;
  t = TessWords{};
  std::optional<TessSpacing> optionSpacing = spacing;
  std::optional<TessOrder> optionOrder = order;
  spacing.reset();
  order.reset();
  for (std::string_view w : entry->prefixes) apply(w, true, entry->prefixLoc);
  if (!t.patch) t.patch = fromOptions.patch;
  if (!t.domain) t.domain = fromOptions.domain;
  if (!spacing) spacing = optionSpacing;
  if (!order) order = optionOrder;
  t.pointMode = t.pointMode || fromOptions.pointMode;
  t.spacing = spacing.value_or(TessSpacing::Equal);
  t.order = order.value_or(TessOrder::Cw);
  if (!ok) return;
  if (!t.patch) {
    diags_.report(DiagId::NoPatchSize, entry->loc,
                  std::string("tessellation ") + (control ? "control" : "evaluation") + " entry '" + entry->name +
                      "' names no patch size; write PATCH_n (1 to 32 control points) before it (or -po PATCH_n)",
                  static_cast<uint32_t>(entry->name.size()));
    return;
  }
  if (!control && !t.domain) {
    diags_.report(DiagId::NoDomain, entry->loc,
                  "tessellation evaluation entry '" + entry->name +
                      "' names no domain; write QUADS, TRIANGLES or ISOLINES before it (or -po QUADS)",
                  static_cast<uint32_t>(entry->name.size()));
    return;
  }
  tessWords_ = t;
  attribArrayLength_ = t.patch;
}

// A control program reads the patch (AttribArray inputs), its own control
// point (other varyings, and CONTROLPOINT_ID) and per-primitive built-ins;
// it writes one control point's outputs, the levels (float arrays of at
// most 4 and 2) and PATCHn. An evaluation program's varying inputs are
// AttribArrays, except its place (UV, TESSCOORD), the levels and PATCHn.
void Checker::finishTessellation(FunctionDecl* entry, EntryInterface& iface) {
  if (!tessWords_) return;  // reported: no patch size or domain
  const bool control = opts_.stage == Stage::TessControl;
  iface.patchVertices = tessWords_->patch;
  iface.outputControlPoints = control ? (opts_.tessVertices ? opts_.tessVertices : tessWords_->patch) : 0;
  iface.domain = tessWords_->domain.value_or(TessDomain::Triangles);
  iface.spacing = tessWords_->spacing;
  iface.order = tessWords_->order;
  iface.pointMode = tessWords_->pointMode;
  auto report = [&](const InterfaceVar& v, const std::string& why) {
    const VarDecl* p = v.param >= 0 ? entry->params[size_t(v.param)].get() : nullptr;
    diags_.report(DiagId::TessellationParameter, v.loc, "'" + v.path + "' (" + v.semantic + ") " + why,
                  static_cast<uint32_t>(p ? p->name.size() : entry->name.size()));
  };
  for (const InterfaceVar& v : iface.inputs) {
    const bool single = perPatchBuiltin(v.builtin) || perPatchSemantic(v);
    if (v.vertices != 0 && !v.fieldPath.empty())
      report(v, "is an AttribArray of a struct, which is not supported; declare an AttribArray for each varying");
    else if (v.vertices != 0 && single)
      report(v, "is one value a patch, not an AttribArray");
    else if (!control && v.vertices == 0 && !single)
      report(v, "is one value a control point; declare it AttribArray<" + v.type->name + ">");
    else if (control && v.vertices == 0 && !single && iface.outputControlPoints > iface.patchVertices)
      report(v, "is this control point's input, but the program writes " + std::to_string(iface.outputControlPoints) +
                    " control points of the " + std::to_string(iface.patchVertices) +
                    " it reads; declare it AttribArray<" + v.type->name + ">");
    if ((v.builtin == "TessCoord") && (!v.type->isFloatLike() || v.type->kind == TypeKind::Matrix))
      report(v, "is a float, float2 or float3 (u, v, w)");
  }
  for (const std::vector<InterfaceVar>* list : {&iface.inputs, &iface.outputs})
    for (const InterfaceVar& v : *list) {
      if (v.builtin != "TessLevelOuter" && v.builtin != "TessLevelInner") continue;
      const uint32_t most = v.builtin == "TessLevelOuter" ? 4 : 2;
      const Type* t = v.type;
      if (t->kind != TypeKind::Array || !t->element->isFloatLike() || t->element->kind != TypeKind::Scalar ||
          t->arraySize > most)
        report(v, "is an array of at most " + std::to_string(most) + " float levels (float l[" +
                      std::to_string(most) + "])");
    }
}

}  // namespace cgvk
