// CgFX effects: a .cgfx file read into its parameters (with annotations,
// semantics, defaults and sampler states), techniques and passes (with their
// state assignments and compile statements), beside the ordinary Cg program
// the file also is (Cg 3.1 reference manual, "CgFX"; grammar/cg.ebnf, the
// effect rules).
//
// One entry function, readEffect: the file is preprocessed once, the effect
// constructs are read from its tokens, and what remains (the declarations a
// program sees) is kept as preprocessed text, which programOf turns into
// the source of one compile statement's program for cgvk::compile.
//
// State values are kept as expressions as well as values: a state written
// with effect parameters (`DepthFunc = myFunc;`, `BlendColor = tint * 2;`)
// is evaluated again by `evaluate` with the parameters' current values.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cgvk/compiler.h"
#include "cgvk/diagnostics.h"

namespace cgvk::effects {

// Where a construct was written: the file as the diagnostics name it, and
// its line (1-based).
struct Place {
  std::string file;
  uint32_t line = 0;
};

// The program domains a compile statement may compile for, from the state it
// is assigned to (grammar/effect_states.def, PROGRAM_STATE).
enum class Domain : uint8_t { Vertex, Fragment, Geometry, TessControl, TessEval };
const char* domainName(Domain d);  // "vertex", "fragment", "geometry", ...

// A value: what an annotation, a default or a state assignment holds.
// Numbers and enumerants are kept row by row; an enumerant keeps its
// canonical spelling (as the state table writes it) beside its number.
struct Scalar {
  double number = 0;
  std::string enumerant;  // "SrcAlpha"; empty for a number or bool
};

struct Value {
  enum class Type : uint8_t { None, Bool, Int, Float, String, Reference, Null };
  Type type = Type::None;
  uint8_t rows = 1, columns = 1;  // float4: 1 x 4, float4x4: 4 x 4, scalars 1 x 1
  std::vector<Scalar> scalars;    // rows * columns of them (Bool, Int, Float)
  std::string text;               // String: its text; Reference: the parameter named
};
const char* valueTypeName(Value::Type t);  // "bool", "int", "float", "string", "reference", "null"

// An expression of the effect: a state's or annotation's value, a compile
// argument, an array index. Names refer to effect parameters or enumerants.
struct Expr {
  enum class Kind : uint8_t { Number, Bool, String, Name, Construct, List, Unary, Binary, Index, Call, Null };
  Kind kind = Kind::Number;
  Place place;
  bool integer = false;   // Number: written without a point or exponent
  double number = 0;      // Number, Bool (0 or 1)
  std::string text;       // String's text, Name, Construct's and Call's type or function, Unary/Binary operator
  std::vector<Expr> operands;
  std::string source;     // the expression as written (spelled from its tokens)
};

struct Annotation {
  std::string type;  // "string", "float3", ...
  std::string name;
  Value value;
  Place place;
};

// A state assignment: `Name[index] = value;` in a pass or a sampler_state.
struct StateAssignment {
  std::string state;          // the table's spelling ("BlendFunc"), or as written for an application state
  bool known = true;          // false: not a standard state (an application registers it, cgCreateState)
  std::optional<Expr> index;  // `LightPosition[1]`
  Expr expression;            // the value as written
  Value value;                // evaluated with the parameters' defaults
  int program = -1;           // a compile statement (Effect::programs) or -1
  // `VertexProgram = Torus[select];`: the program array, and its compile
  // statements the index chooses from (`program` is the one the defaults choose).
  std::string programArray;
  std::vector<int> choices;
  Place place;
};

// `compile PROFILE "OPTIONS" entry(arguments)`.
struct CompileStatement {
  Domain domain = Domain::Vertex;
  std::string profile;        // as written: "vp40", "latest", "gp4gp"
  std::string targetProfile;  // cgvk's profile for the domain ("spirvv"); empty where refused
  std::string refused;        // why cgvk cannot compile it ("no tessellation control profile"), else empty
  std::string options;        // the string of profile options, if any
  std::string entry;
  std::vector<Expr> arguments;  // bound to the entry's uniform parameters in order
  Place place;
};

struct Parameter {
  std::string type;      // as written: "float4x4", "sampler2D", "texture", "string", "float[3]"
  std::string name;
  std::string semantic;  // "WORLDVIEWPROJECTION", "" if none
  bool isUniform = true;         // false for static and const globals (not effect parameters)
  std::vector<Annotation> annotations;
  std::optional<Expr> initializer;
  Value value;                   // the default, evaluated where constant
  std::vector<StateAssignment> samplerStates;  // `= sampler_state { ... }`
  std::vector<int> programs;     // vertexshader, pixelshader, ...: its compile statements, in order
  bool effectOnly = false;       // texture, string and program parameters: not seen by programs
  Place place;
};

struct Pass {
  std::string name;  // "p0"; empty for a pass without a name
  std::vector<Annotation> annotations;
  std::vector<StateAssignment> states;
  Place place;
};

struct Technique {
  std::string name;
  std::vector<Annotation> annotations;
  std::vector<Pass> passes;
  Place place;
};

struct Effect {
  std::vector<Parameter> parameters;  // every global variable, in order
  std::vector<Technique> techniques;
  std::vector<CompileStatement> programs;  // every compile statement, in order
  const Parameter* parameter(std::string_view name) const;
};

// A function of the effect's declarations, as a compile statement binds it:
// the text before its name (return type, geometry primitive words), its
// parameters and the semantic after them.
struct Function {
  struct Param {
    std::string text;  // as written, spelled from its tokens: "uniform float3 lightPosition"
    std::string name;
    bool uniform = false;
  };
  std::string name;
  std::string head;      // "float4", "TRIANGLE void"
  std::vector<Param> params;
  std::string semantic;  // ": COLOR", or empty
};

struct EffectResult {
  Effect effect;
  // The Cg declarations programs see, as preprocessed text with #line
  // markers to the original files: the file without its effect constructs
  // (techniques, annotations, sampler_state blocks, texture and string
  // parameters).
  std::string programText;
  std::vector<Function> functions;  // every function (overloads and profile-qualified ones too), in order
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> includedFiles;
  bool ok() const { return !hasErrors(diagnostics); }
};

// Reads an effect file. `options` gives the -D and -I of the compile;
// entry and stage are unused.
EffectResult readEffect(std::string_view source, std::string_view fileName, const CompileOptions& options);

// The source, entry name and profile that compile statement `index` of the
// effect compiles: the effect's declarations and, where the statement binds
// arguments, an entry function that calls the written one with them.
// Returns false with `error` set (a message for a diagnostic) where the entry
// is not defined or takes fewer uniform parameters than the statement binds.
struct ProgramSource {
  std::string text;
  std::string entry;
  std::string profile;  // cgvk's profile ("spirvv")
};
bool programSource(const EffectResult& effect, size_t index, ProgramSource* out, std::string* error);

// The value of `e` with the parameters' current values: `lookup` gives a
// parameter's value, or nullptr for a name that is no parameter. A name is
// first an enumerant of `state` (nullptr: none; the state table's set, case
// aside), then a parameter. Used at read time with the defaults and by a
// runtime when a parameter changes.
struct StateInfo;
struct Evaluation {
  Value value;
  std::string error;  // why it has no value ("'x' is not an effect parameter"); empty when it has one
};
using ParameterLookup = std::function<const Value*(std::string_view name)>;
Evaluation evaluate(const Expr& e, const StateInfo* state, const ParameterLookup& lookup);

// The effect as JSON (docs/cgc.md, "Effect reflection"); `programReflections`
// holds, for each compile statement, its program's reflection JSON (cgc
// -reflect's document) or an empty string where it did not compile.
std::string effectJson(const EffectResult& effect, const std::vector<std::string>& programReflections,
                       const std::vector<std::string>& programErrors);

}  // namespace cgvk::effects
