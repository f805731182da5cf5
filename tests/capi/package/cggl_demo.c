/*
 * A cgGL program built against the installed package (cgvk::cggl): it
 * compiles with NVIDIA's cgGL declarations and links libepoxy and EGL
 * through find_package(cgvk). With no GL context current nothing is
 * supported, which is what it checks.
 */
#include <epoxy/gl.h>
#include <stdio.h>

#include <Cg/cgGL.h>

int main(void) {
  CGcontext context = cgCreateContext();
  const int ok = !cgGLIsProfileSupported(CG_PROFILE_GLSLV) && cgGLGetLatestProfile(CG_GL_VERTEX) == CG_PROFILE_UNKNOWN &&
                 cgGetProfile("arbvp1") == CG_PROFILE_ARBVP1;
  cgDestroyContext(context);
  printf("cgGL without a context: %s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
