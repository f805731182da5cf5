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
 * A vertex+fragment pair draws into the context's framebuffer, whose pixels
 * are then read back:
 *
 *   cgVKSetFramebufferSize(ctx, 64, 64);
 *   cgVKSetTextureParameterub(cgGetNamedParameter(frag, "decal"), 16, 16, texels);
 *   cgVKDrawPrograms(vert, frag, 3, CG_TRIANGLE);
 *   cgVKReadPixelsub(ctx, rgba);                       64 * 64 * 4 bytes
 *
 * and a vertex, geometry and fragment program, combined, the same way:
 *
 *   CGprogram all = cgCombinePrograms3(vert, geom, frag);
 *   cgVKDrawPrograms(all, NULL, 3, CG_TRIANGLE);
 *
 * and with tessellation programs, patches of PATCH_n control points:
 *
 *   CGprogram all = cgCombinePrograms4(vert, control, eval, frag);
 *   cgVKDrawPrograms(all, NULL, 8, CG_PATCH);          two PATCH_4 patches
 *
 * Runs and draws read each bound array once: at the first run or draw after
 * cgVKSetParameterPointer, and again only when a later one needs more
 * vertices than were read. To have changed data read again, call
 * cgVKSetParameterPointer again (the same pointer is fine). Setting a
 * uniform between runs sends only the uniforms that changed. Errors go
 * through cgGetError like the rest of the API.
 */
#ifndef CGVK_CGVK_H
#define CGVK_CGVK_H

#include "Cg/cg.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  /* How cgVKRunVertexProgram evaluates a vertex program (cgVKSetRunMode),
   * and which way the last run went (cgVKGetLastRunMode). */
  CG_VK_RUN_NONE = 0,     /* no successful run yet */
  CG_VK_RUN_AUTO = 1,     /* compute for runs of at least the threshold, where the program allows */
  CG_VK_RUN_GRAPHICS = 2, /* a vertex shader whose outputs transform feedback captures */
  CG_VK_RUN_COMPUTE = 3,  /* the program's compute form: one invocation a vertex on every core or SM */
  /* Framebuffer formats (cgVKSetFramebufferFormat). */
  CG_VK_RGBA8 = 16,       /* 8-bit UNORM: values clamp to 0..1 and round to n/255 */
  CG_VK_RGBA32F = 17,     /* 32-bit float: whatever the fragment program wrote */
  /* Sampler state (cgVKSetSamplerState): filters, wrap modes, border colours. */
  CG_VK_LINEAR = 32,
  CG_VK_NEAREST = 33,
  CG_VK_LINEAR_MIPMAP_LINEAR = 34,   /* trilinear, over mipmaps generated from the texels */
  CG_VK_NEAREST_MIPMAP_NEAREST = 35, /* the nearest texel of the nearest generated level */
  CG_VK_REPEAT = 48,
  CG_VK_CLAMP_TO_EDGE = 49,
  CG_VK_CLAMP_TO_BORDER = 50,
  CG_VK_MIRRORED_REPEAT = 51,
  CG_VK_BORDER_TRANSPARENT_BLACK = 64, /* OpenGL's default border colour */
  CG_VK_BORDER_OPAQUE_BLACK = 65,
  CG_VK_BORDER_OPAQUE_WHITE = 66
} CGVKenum;

/* --- Devices ------------------------------------------------------------ */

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

/* --- Vertex data -------------------------------------------------------- */

/* Binds a varying input to host data: `fsize` floats per vertex (1 up to the
 * input's size; missing components read 0, 0, 0, 1), vertices `stride` bytes
 * apart (0: packed, fsize floats). The data is read at the next run or draw
 * (see above) straight into device memory, strided or not. */
CG_API void CGENTRY cgVKSetParameterPointer(CGparameter param, int fsize, int stride, const float *data);
/* The same for an int or unsigned (int1..int4, uint1..uint4) input: `isize`
 * ints or unsigned ints per vertex, each arriving whole (an integer
 * attribute format), so values past a float's 24 bits stay exact. */
CG_API void CGENTRY cgVKSetParameterPointeri(CGparameter param, int isize, int stride, const int *data);
CG_API void CGENTRY cgVKSetParameterPointerui(CGparameter param, int usize, int stride, const unsigned int *data);

/* --- Running vertex programs -------------------------------------------- */

/* How the context's vertex programs run: CG_VK_RUN_AUTO (the default),
 * CG_VK_RUN_GRAPHICS or CG_VK_RUN_COMPUTE. Under AUTO a run of at least the
 * compute threshold's vertices uses the compute form unless the program has
 * none (matrix varyings, say), and then the graphics one; under COMPUTE such
 * a program's runs fail with CG_PROGRAM_LOAD_ERROR and the compiler's
 * reason. Read at every run. Other values: CG_INVALID_ENUMERANT_ERROR. */
CG_API void CGENTRY cgVKSetRunMode(CGcontext context, CGVKenum mode);
CG_API CGVKenum CGENTRY cgVKGetRunMode(CGcontext context);

/* The vertex count from which CG_VK_RUN_AUTO runs use compute (default
 * 4096; at least 1, else CG_INVALID_PARAMETER_ERROR). */
CG_API void CGENTRY cgVKSetComputeThreshold(CGcontext context, int vertices);
CG_API int CGENTRY cgVKGetComputeThreshold(CGcontext context);

/* Runs the vertex program over `vertexCount` vertices on its context's
 * device, with the uniform values set so far; every varying input must be
 * bound to at least that many vertices. Each form (graphics, compute) builds
 * its pipeline and buffers at its first run and reuses them after. */
CG_API void CGENTRY cgVKRunVertexProgram(CGprogram program, int vertexCount);

/* Which way the program's last run went: CG_VK_RUN_GRAPHICS or
 * CG_VK_RUN_COMPUTE; CG_VK_RUN_NONE before a run, or after one that failed. */
CG_API CGVKenum CGENTRY cgVKGetLastRunMode(CGprogram program);

/* The number of vertices of the program's last run (0 before the first). */
CG_API int CGENTRY cgVKGetVertexCount(CGprogram program);

/* Copies an out parameter's values from the last run: the first `fsize`
 * components of each vertex (1 up to the output's size), vertices `stride`
 * bytes apart in `data` (0: packed). */
CG_API void CGENTRY cgVKGetParameterOutput(CGparameter param, int fsize, int stride, float *data);

/* --- Drawing ------------------------------------------------------------ */

/* The size of the context's framebuffer, in pixels (1 to 16384 each way).
 * Changing it discards the picture of the last draw. Until it is set, draws
 * fail with CG_INVALID_PARAMETER_ERROR. */
CG_API void CGENTRY cgVKSetFramebufferSize(CGcontext context, int width, int height);
/* The size set (0 x 0 before); either pointer may be NULL. */
CG_API void CGENTRY cgVKGetFramebufferSize(CGcontext context, int *width, int *height);
/* CG_VK_RGBA8 (the default) or CG_VK_RGBA32F; discards the picture too. */
CG_API void CGENTRY cgVKSetFramebufferFormat(CGcontext context, CGVKenum format);
/* The colour every draw clears the framebuffer to first (default 0, 0, 0, 0). */
CG_API void CGENTRY cgVKSetClearColor(CGcontext context, float red, float green, float blue, float alpha);

/* Gives a sampler2D or samplerRECT parameter a texture: width x height RGBA
 * texels, the top row first (texture coordinate v = 0), 4 floats (0..1) or
 * 4 bytes per texel; a sampler1D takes one row (height 1). The texels are
 * copied at once; the texture is sampled with linear filtering and repeat
 * wrapping. The analogue of cgGLSetTextureParameter, taking pixels instead
 * of a texture object. */
CG_API void CGENTRY cgVKSetTextureParameter(CGparameter param, int width, int height, const float *rgba);
CG_API void CGENTRY cgVKSetTextureParameterub(CGparameter param, int width, int height, const unsigned char *rgba);
/* The same with `layers` pictures of width x height texels, one after
 * another: a sampler3D's slices (the first at r = 0), a samplerCUBE's six
 * square faces in OpenGL's order (+X, -X, +Y, -Y, +Z, -Z), a
 * sampler1DARRAY's or sampler2DARRAY's layers. A count or size that does
 * not fit the sampler fails the draw that binds it, naming the sampler. */
CG_API void CGENTRY cgVKSetTextureParameterLayers(CGparameter param, int width, int height, int layers,
                                                  const float *rgba);
CG_API void CGENTRY cgVKSetTextureParameterLayersub(CGparameter param, int width, int height, int layers,
                                                    const unsigned char *rgba);

/* How a sampler parameter's texture is sampled from the next draw on, set
 * before or after its texture: `filter` CG_VK_LINEAR (the default),
 * CG_VK_NEAREST, or with mipmaps generated from a 2D texture's texels
 * CG_VK_LINEAR_MIPMAP_LINEAR or CG_VK_NEAREST_MIPMAP_NEAREST, `wrap` CG_VK_REPEAT (the default), CG_VK_CLAMP_TO_EDGE,
 * CG_VK_CLAMP_TO_BORDER or CG_VK_MIRRORED_REPEAT, and the colour read
 * outside 0..1 under CG_VK_CLAMP_TO_BORDER: CG_VK_BORDER_TRANSPARENT_BLACK
 * (the default), CG_VK_BORDER_OPAQUE_BLACK or CG_VK_BORDER_OPAQUE_WHITE. */
CG_API void CGENTRY cgVKSetSamplerState(CGparameter param, CGVKenum filter, CGVKenum wrap, CGVKenum border);

/* Draws `vertexCount` vertices (at least 1) through the vertex program
 * `vertex` (spirvv) and the fragment program `fragment` (spirvf) of one
 * context into its framebuffer, cleared first, as `primitive`: CG_TRIANGLE
 * (a triangle list), CG_LINE (a line list) or CG_POINT (the vertex program
 * must write PSIZE). The picture is what OpenGL shows: clip-space y = +1 is
 * the top row; a depth test (LESS, cleared to 1) is on. Fragment inputs link
 * to vertex outputs by semantic. A uniform that both programs declare by the
 * same name is one value in the draw, the one set last in either program.
 * The pair's pipelines are built at its first draw and reused. A draw
 * rejected for its arguments changes nothing; one that fails on the device
 * (CG_PROGRAM_LOAD_ERROR) leaves no picture.
 *
 * With a geometry program between them: `vertex` is a combined program
 * (cgCombinePrograms) of a vertex, a geometry (spirvg) and a fragment
 * program, and `fragment` NULL; or a combined vertex+geometry program and
 * `fragment` a fragment program. The geometry program's inputs link to the
 * vertex outputs and the fragment inputs to its outputs, by semantic; its
 * uniforms, samplers and buffers are set through its domain program
 * (cgGetProgramDomainProgram). `primitive` is the one it reads: CG_POINT,
 * CG_LINE, CG_TRIANGLE, CG_LINE_ADJ (4 vertices a line) or CG_TRIANGLE_ADJ
 * (6 a triangle); another is CG_INVALID_ENUMERANT_ERROR, as are the two
 * adjacency primitives without a geometry program. A combined program
 * without a vertex domain, or a second argument that is a combined program,
 * is CG_INVALID_PROFILE_ERROR; a combined program with a fragment domain
 * and a fragment program too, or one without and NULL, is
 * CG_INVALID_PARAMETER_ERROR. The device must have the geometryShader
 * feature (lavapipe has it).
 *
 * With tessellation programs: `vertex` is a combined program of a vertex,
 * a tessellation control (spirvtc) and evaluation (spirvte) program, and
 * optionally a geometry program after them, with a fragment program or
 * with `fragment` naming one, as above. The control program reads the
 * vertex outputs, the evaluation program its control points and patch
 * values, and the stage after it its outputs, by semantic. `primitive` is
 * CG_PATCH (NVIDIA's enumerant; the role of OpenGL's GL_PATCHES) and the
 * count a multiple of the control program's PATCH_n. Another primitive
 * with tessellation programs, or CG_PATCH without them, is
 * CG_INVALID_ENUMERANT_ERROR; a count that is not a multiple of the patch
 * size is CG_INVALID_PARAMETER_ERROR; a combined program with a control
 * program but no evaluation program (or the other way round) is
 * CG_INVALID_PROFILE_ERROR. A set that does not link (an evaluation
 * program's PATCH_n other than the control points written, a geometry
 * program that does not read the tessellator's primitives, an input no
 * stage before writes) fails at the first draw with CG_PROGRAM_LOAD_ERROR.
 * The device must have the tessellationShader feature (lavapipe has it).
 * cgVKDrawProgramsIndexed takes the same programs. */
CG_API void CGENTRY cgVKDrawPrograms(CGprogram vertex, CGprogram fragment, int vertexCount, CGenum primitive);
/* The same through `indexCount` indices into the bound vertex arrays,
 * which are read up to the largest index. */
CG_API void CGENTRY cgVKDrawProgramsIndexed(CGprogram vertex, CGprogram fragment, int indexCount,
                                            const unsigned int *indices, CGenum primitive);

/* Whether each draw first clears the framebuffer (CG_TRUE, the default)
 * to the clear colour, depth 1 and stencil 0. With CG_FALSE draws
 * accumulate: each draws onto the picture, depth and stencil the draws
 * before it left (the passes of a technique, blending over each other), until
 * cgVKClear. A picture made while auto-clear was on is kept as the colour to
 * draw onto, with depth 1 and stencil 0. */
CG_API void CGENTRY cgVKSetAutoClear(CGcontext context, CGbool autoClear);
CG_API CGbool CGENTRY cgVKGetAutoClear(CGcontext context);
/* Clears the picture to the clear colour, depth to 1 and stencil to 0 (the
 * picture reads back as the clear colour). CG_INVALID_PARAMETER_ERROR
 * without a framebuffer size. */
CG_API void CGENTRY cgVKClear(CGcontext context);

/* Draws with an effect pass (docs/effects.md, "Passes on Vulkan"): its
 * vertex, geometry (if any) and fragment programs (cgGetPassProgram), and
 * the render state cgSetPassState evaluated for it: depth, stencil,
 * blending, colour mask, culling, front face, polygon mode, line width and
 * depth bias, each Vulkan pipeline field as the pass's states set it, the
 * others at OpenGL's initial values (depth test off). Vertex data and
 * textures are bound on the pass's programs (cgVKSetParameterPointer on
 * cgGetPassProgram(pass, CG_VERTEX_DOMAIN), cgVKSetTextureParameter on an
 * effect parameter or a program's sampler). The pass must be the current
 * one of its context (cgSetPassState; else CG_INVALID_PARAMETER_ERROR); a
 * pass without a vertex or fragment program, or one whose program does not
 * compile, is CG_INVALID_PROGRAM_HANDLE_ERROR. Otherwise as
 * cgVKDrawPrograms (primitives, counts, the framebuffer, cgVKSetAutoClear);
 * a state the device lacks a feature for (fillModeNonSolid, wideLines) is
 * CG_PROGRAM_LOAD_ERROR at the draw. */
CG_API void CGENTRY cgVKDrawPass(CGpass pass, int vertexCount, CGenum primitive);
/* Whether the state passes start from has the depth test on (CG_FALSE,
 * OpenGL's initial state, by default): what an OpenGL application's
 * glEnable(GL_DEPTH_TEST) outside the effect gives, which the Toolkit's
 * CgFX samples make. A pass's DepthTestEnable still decides for it; it
 * takes effect at the next cgSetPassState. */
CG_API void CGENTRY cgVKSetPassDepthTest(CGcontext context, CGbool enable);
/* The same through `indexCount` indices, as cgVKDrawProgramsIndexed. */
CG_API void CGENTRY cgVKDrawPassIndexed(CGpass pass, int indexCount, const unsigned int *indices, CGenum primitive);

/* Copies the last draw's picture: width x height RGBA pixels, the top row
 * first, as 4 floats (0..1 for CG_VK_RGBA8) or 4 bytes (floats clamped to
 * 0..1 and rounded) each. CG_INVALID_PARAMETER_ERROR before a draw. */
CG_API void CGENTRY cgVKReadPixels(CGcontext context, float *rgba);
CG_API void CGENTRY cgVKReadPixelsub(CGcontext context, unsigned char *rgba);

#ifdef __cplusplus
}
#endif

#endif /* CGVK_CGVK_H */
