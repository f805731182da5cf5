/*
 * Cg/cgVK.h: running Cg programs on Vulkan, in the spirit of cgGL.h.
 *
 * Each context owns one Vulkan device, created at its first use (lavapipe
 * unless cgVKSetDevice or the CGVK_DEVICE environment variable picks
 * another). A vertex program runs over host arrays bound to its varying
 * inputs and leaves every output readable until its next run:
 *
 *   cgVKSetParameterPointer(cgGetNamedParameter(prog, "positionA"), 3, 0, positions);
 *   ...
 *   cgVKRunVertexProgram(prog, vertexCount);
 *   cgVKGetParameterOutput(cgGetNamedParameter(prog, "oPosition"), 4, 0, clip);
 *
 * Like cgGL's client arrays, a bound pointer is read at every run, so the
 * data must stay valid until the last run that uses it. Errors go through
 * cgGetError like the rest of the API.
 *
 * Drawing a vertex+fragment pair into an image is not offered yet: the C++
 * runtime has no rendering path to build it on.
 */
#ifndef CGVK_CGVK_H
#define CGVK_CGVK_H

#include "Cg/cg.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Picks the context's Vulkan device before its first use: "" for the
 * default (lavapipe, or CGVK_DEVICE when set), a device index ("1"), or a
 * name substring ("H100"). CG_INVALID_PARAMETER_ERROR once the device exists. */
CG_API void CGENTRY cgVKSetDevice(CGcontext context, const char *device);

/* With CG_TRUE, the context's device is created with the Khronos validation
 * layer, and any message it sends fails the call that caused it
 * (CG_PROGRAM_LOAD_ERROR, the message in cgGetLastErrorString). Only before
 * the device exists, like cgVKSetDevice. */
CG_API void CGENTRY cgVKSetValidation(CGcontext context, CGbool enable);

/* The name of the context's device ("llvmpipe (LLVM 15.0.6, 256 bits)"),
 * creating it if needed; NULL, with an error recorded, if there is none. */
CG_API const char *CGENTRY cgVKGetDeviceString(CGcontext context);

/* Binds a varying input to host data: `fsize` floats per vertex (1 up to the
 * input's size; missing components read 0, 0, 0, 1), vertices `stride` bytes
 * apart (0: packed, fsize floats). */
CG_API void CGENTRY cgVKSetParameterPointer(CGparameter param, int fsize, int stride, const float *data);

/* Runs the vertex program over `vertexCount` vertices on its context's
 * device, with the uniform values set so far; every varying input must be
 * bound to at least that many vertices. */
CG_API void CGENTRY cgVKRunVertexProgram(CGprogram program, int vertexCount);

/* The number of vertices of the program's last run (0 before the first). */
CG_API int CGENTRY cgVKGetVertexCount(CGprogram program);

/* Copies an out parameter's values from the last run: the first `fsize`
 * components of each vertex (1 up to the output's size), vertices `stride`
 * bytes apart in `data` (0: packed). */
CG_API void CGENTRY cgVKGetParameterOutput(CGparameter param, int fsize, int stride, float *data);

#ifdef __cplusplus
}
#endif

#endif /* CGVK_CGVK_H */
