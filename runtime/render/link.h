// Linking a vertex program's outputs to a fragment program's inputs.
#pragma once

#include <vector>

#include "cgvk/reflection.h"

namespace cgvk::render {

// Both programs were compiled separately; the compiler gives every varying
// a location fixed by its semantic (grammar/semantics.def), so they link
// when every fragment input finds a vertex output at its location of the
// same scalar kind, and both are vectors (of any sizes: fitFragmentInputs
// fills what a wider input misses) or matrices of one size. Throws
// cgvk::Error naming the first fragment input that does not.
void checkLink(const Reflection& vertex, const Reflection& fragment);
// With a geometry program between them: its AttribArray inputs link to the
// vertex outputs the same way (none wider than what is written), and the
// fragment inputs to what it emits.
void checkLink(const Reflection& vertex, const Reflection& geometry, const Reflection& fragment);
// Any set, in pipeline order: vertex, then tessellation control and
// evaluation (both or neither; the evaluation program's PATCH_n the control
// points the control program writes), geometry, and fragment last; each
// program's inputs link to the outputs of the one before as above (PATCHn
// values to PATCHn values).
void checkLink(const std::vector<const Reflection*>& stages);

}  // namespace cgvk::render
