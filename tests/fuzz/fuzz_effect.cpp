// libFuzzer target: raw bytes through the effect reader (compiler/effects/):
// the Effect and its diagnostics, every state and annotation evaluated again
// with the parameters' defaults, each compile statement's program source and
// the effect's JSON. Finds crashes, hangs and internal errors in the reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "effects/effect.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace cgvk;
  std::string text(reinterpret_cast<const char*>(data), size);
  // A folder that does not exist: quoted includes find nothing beside it.
  effects::EffectResult r = effects::readEffect(text, "/nonexistent/fuzz.cgfx", CompileOptions{});
  test::abortOnInternalError(r.diagnostics, "effect");
  test::abortOnEmptyDiagnostic(r.diagnostics, "effect");
  auto lookup = [&](std::string_view n) -> const effects::Value* {
    const effects::Parameter* p = r.effect.parameter(n);
    return p ? &p->value : nullptr;
  };
  for (const effects::Technique& t : r.effect.techniques)
    for (const effects::Pass& p : t.passes)
      for (const effects::StateAssignment& s : p.states) (void)effects::evaluate(s.expression, nullptr, lookup);
  std::vector<std::string> none(r.effect.programs.size());
  for (size_t k = 0; k < r.effect.programs.size(); ++k) {
    effects::ProgramSource ps;
    std::string error;
    (void)effects::programSource(r, k, &ps, &error);
  }
  (void)effects::effectJson(r, none, none);
  return 0;
}
