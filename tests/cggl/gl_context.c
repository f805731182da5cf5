/* See gl_context.h. */
#include "gl_context.h"

#include <epoxy/egl.h>
#include <stdio.h>
#include <string.h>

static EGLDisplay display = EGL_NO_DISPLAY;
static EGLContext context = EGL_NO_CONTEXT;
static EGLSurface surface = EGL_NO_SURFACE;
static GLuint framebuffer, colour, depth;

static int failed(char *why, unsigned n, const char *what) {
  snprintf(why, n, "%s (EGL error 0x%x)", what, (unsigned)eglGetError());
  return 1;
}

static EGLDisplay openDisplay(void) {
  PFNEGLGETPLATFORMDISPLAYEXTPROC platformDisplay =
      (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  const char *extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (platformDisplay && extensions && strstr(extensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

/* kind: 1 core, 0 compatibility, -1 OpenGL ES 3.0. */
static int makeContext(int kind, int width, int height, char *why, unsigned n) {
  const EGLint renderable = kind < 0 ? EGL_OPENGL_ES3_BIT : EGL_OPENGL_BIT;
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, renderable, EGL_NONE};
  const EGLint anyConfig[] = {EGL_RENDERABLE_TYPE, renderable, EGL_NONE};
  static const EGLint pbufferAttribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
  EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                             EGL_CONTEXT_OPENGL_PROFILE_MASK, 0, EGL_NONE};
  EGLConfig config;
  EGLint count = 0;
  GLenum status;
  contextAttribs[5] = kind > 0 ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
  if (kind < 0) contextAttribs[3] = 0, contextAttribs[4] = EGL_NONE; /* ES 3.0, no profile */
  display = openDisplay();
  if (display == EGL_NO_DISPLAY) return failed(why, n, "no EGL display");
  if (!eglInitialize(display, NULL, NULL)) return failed(why, n, "eglInitialize failed");
  if (!eglBindAPI(kind < 0 ? EGL_OPENGL_ES_API : EGL_OPENGL_API)) return failed(why, n, "EGL lacks the API");
  if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0) {
    if (!eglChooseConfig(display, anyConfig, &config, 1, &count) || count == 0)
      return failed(why, n, "no EGL config for the API");
  }
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (context == EGL_NO_CONTEXT)
    return failed(why, n, kind > 0 ? "no OpenGL 3.3 core context" : kind == 0 ? "no OpenGL 3.3 compatibility context"
                                                                                 : "no OpenGL ES 3.0 context");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    surface = eglCreatePbufferSurface(display, config, pbufferAttribs);
    if (surface == EGL_NO_SURFACE || !eglMakeCurrent(display, surface, surface, context))
      return failed(why, n, "cannot make the context current (surfaceless or with a pbuffer)");
  }
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    snprintf(why, n, "the framebuffer is incomplete (0x%x)", (unsigned)status);
    return 1;
  }
  glViewport(0, 0, width, height);
  return 0;
}

int glTestContext(int core, int width, int height, char *why, unsigned n) {
  return makeContext(core ? 1 : 0, width, height, why, n);
}

int glTestContextES(int width, int height, char *why, unsigned n) { return makeContext(-1, width, height, why, n); }

void glTestContextDone(void) {
  if (context == EGL_NO_CONTEXT) return;
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteRenderbuffers(1, &colour);
  glDeleteRenderbuffers(1, &depth);
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
  eglDestroyContext(display, context);
  eglTerminate(display);
  context = EGL_NO_CONTEXT;
  surface = EGL_NO_SURFACE;
}
