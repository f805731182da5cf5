/* LD_PRELOAD shim for scripts/toolkit-gl-examples.py: takes one frame of a
 * GLUT program that loops in glutMainLoop and ends it.
 *
 * glutSwapBuffers is wrapped: each frame before the last asks GLUT for
 * another (glutPostRedisplay, as the examples without an idle function
 * draw only when exposed); at frame CAPTURE_FRAMES (default 3) the back
 * buffer is read with glReadPixels, written as a binary PPM to CAPTURE_PPM,
 * and the process exits with status 0. (Every program of
 * examples/OpenGL/basic is double-buffered: single-buffered ones, which
 * would be taken at glFlush, are not handled.)
 * glXSwapIntervalSGI, which the examples ask for through GLEW, is answered
 * by a no-op: on Xvfb with Mesa's software GLX it fails with the X error
 * GLXBadContextTag, which ends the program; the interval changes no picture.
 *
 * cc -shared -fPIC toolkit-gl-capture.c -o capture.so -ldl -lGL -lglut */
#define _GNU_SOURCE
#include <GL/glut.h>
#include <GL/glx.h>
#include <dlfcn.h>
#include <string.h>
#include <stdio.h>
#include <stdlib.h>

static int frames;

static int wanted_frames(void) {
  const char* s = getenv("CAPTURE_FRAMES");
  int n = s ? atoi(s) : 3;
  return n > 0 ? n : 3;
}

static void write_frame(GLenum buffer) {
  const char* path = getenv("CAPTURE_PPM");
  int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
  if (!path || w <= 0 || h <= 0) {
    fprintf(stderr, "capture: no CAPTURE_PPM or no window (%d x %d)\n", w, h);
    exit(3);
  }
  unsigned char* rgb = malloc((size_t)w * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(buffer);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
  FILE* f = fopen(path, "wb");
  if (!f || !rgb) {
    fprintf(stderr, "capture: cannot write %s\n", path);
    exit(3);
  }
  fprintf(f, "P6\n%d %d\n255\n", w, h);
  for (int y = h - 1; y >= 0; --y) /* GL's rows are bottom up */
    fwrite(rgb + (size_t)y * w * 3, 3, (size_t)w, f);
  fclose(f);
  free(rgb);
  fprintf(stderr, "capture: frame %d written (%d x %d)\n", frames, w, h);
  fflush(stderr);
  _Exit(0); /* no atexit handlers: GLUT's and the driver's teardown are not measured */
}

/* Takes the back buffer at the wanted frame; before it, asks for the next. */
void glutSwapBuffers(void) {
  static void (*real)(void);
  if (!real) real = (void (*)(void))dlsym(RTLD_NEXT, "glutSwapBuffers");
  if (++frames >= wanted_frames()) write_frame(GL_BACK);
  glutPostRedisplay();
  real();
}

static int no_swap_interval(int interval) { return (void)interval, 0; }

typedef void (*Proc)(void);
static Proc lookup(const char* wrapped, const GLubyte* name) {
  if (!strcmp((const char*)name, "glXSwapIntervalSGI")) return (Proc)no_swap_interval;
  Proc (*real)(const GLubyte*) = (Proc(*)(const GLubyte*))dlsym(RTLD_NEXT, wrapped);
  return real(name);
}
Proc glXGetProcAddressARB(const GLubyte* name) { return lookup("glXGetProcAddressARB", name); }
Proc glXGetProcAddress(const GLubyte* name) { return lookup("glXGetProcAddress", name); }
