/* What the C99 test programs of the Cg API share (the .c files of tests/capi): a failure
 * count that becomes the exit status, and the check that the last Cg call
 * left no error. C, not C++: those programs show that cg.h serves C. */
#ifndef CGVK_TEST_CG_CHECK_H
#define CGVK_TEST_CG_CHECK_H

#include <stdio.h>

#include <Cg/cg.h>

static int failures = 0;

/* Counts a failure, naming `during`, where the last Cg call left an error. */
static void checkError(const char *during) {
  CGerror error;
  const char *text = cgGetLastErrorString(&error);
  if (error != CG_NO_ERROR) {
    fprintf(stderr, "FAIL Cg error during %s: %s\n", during, text);
    ++failures;
  }
}

#endif
