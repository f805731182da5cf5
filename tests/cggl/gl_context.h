/*
 * A headless OpenGL context for the cgGL tests: EGL on Mesa's surfaceless
 * platform (EGL_MESA_platform_surfaceless), else the default display, with
 * a framebuffer object of RGBA8 colour and 32-bit float depth to draw into.
 * A test that cannot have one exits with SKIP_CODE (ctest's
 * SKIP_RETURN_CODE), saying why.
 */
#ifndef CGVK_TESTS_GL_CONTEXT_H
#define CGVK_TESTS_GL_CONTEXT_H

#include <epoxy/gl.h>

#define SKIP_CODE 77

/* Makes a context of OpenGL 3.3 or later current: core profile if `core`,
 * else compatibility, and binds a width x height framebuffer. 0 on success;
 * else nonzero with the reason in `why`. */
int glTestContext(int core, int width, int height, char *why, unsigned whySize);
/* The same with an OpenGL ES 3.0 context. */
int glTestContextES(int width, int height, char *why, unsigned whySize);
/* Releases the context and its framebuffer. */
void glTestContextDone(void);

#endif
