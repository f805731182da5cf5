/* Force-included (gcc -include) by scripts/toolkit-gl-examples.py
 * --declare-missing: the parts of NVIDIA's cg.h that 24 of the 26 programs
 * of the Toolkit's examples/OpenGL/basic call and cgvk's cg.h does not
 * declare yet,
 * so that the rest of the way (loading, binding, drawing) can be measured.
 * Values are NVIDIA's (Cg 3.1 cg.h). cgvk sets every value at once (the
 * immediate mode), which the deferred mode's bind or update also reaches, so
 * the mode is accepted and updating has nothing left to pass. */
#ifndef CGVK_TOOLKIT_GL_MISSING_H
#define CGVK_TOOLKIT_GL_MISSING_H
#include <Cg/cg.h>
#define CG_IMMEDIATE_PARAMETER_SETTING ((CGenum)4132)
#define CG_DEFERRED_PARAMETER_SETTING ((CGenum)4133)
static inline void cgSetParameterSettingMode(CGcontext context, CGenum mode) { (void)context, (void)mode; }
static inline void cgUpdateProgramParameters(CGprogram program) { (void)program; }
#endif
