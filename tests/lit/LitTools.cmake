# The programs cgvk's lit suites need besides its own (tests/cgc, tests/conformance):
# found here, once, with Debian's llvm-14 folders as hints, and passed to lit as
# parameters (tests/lit/tool_paths.py). A missing one stops the configure with its
# package's name, rather than failing tests one by one inside lit.
#
#   CGVK_LIT_COMMAND  the command that runs lit: Python and lit.py
#   CGVK_LIT_PARAMS   --param=NAME=PATH for each tool
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(CGVK_LLVM_HINTS /usr/lib/llvm-14/bin /usr/lib/llvm-14/build/utils/lit)
find_program(CGVK_LIT NAMES lit.py lit HINTS ${CGVK_LLVM_HINTS} DOC "LLVM's lit (llvm-14-tools)")

# cache variable | program | Debian package
set(cgvk_lit_tools
  CGVK_FILECHECK FileCheck llvm-14-tools
  CGVK_NOT not llvm-14-tools
  CGVK_SPIRV_VAL spirv-val spirv-tools
  CGVK_SPIRV_DIS spirv-dis spirv-tools
  CGVK_GLSLANG glslangValidator glslang-tools)
set(missing "")
if(NOT CGVK_LIT OR NOT EXISTS "${CGVK_LIT}")
  string(APPEND missing "\n  lit (llvm-14-tools)")
endif()
set(CGVK_LIT_PARAMS "")
while(cgvk_lit_tools)
  list(POP_FRONT cgvk_lit_tools var program package)
  find_program(${var} NAMES ${program} ${program}-14 HINTS ${CGVK_LLVM_HINTS} DOC "${program} (${package})")
  if(${var} AND EXISTS "${${var}}")
    list(APPEND CGVK_LIT_PARAMS "--param=${program}=${${var}}")
  else()
    string(APPEND missing "\n  ${program} (${package})")
  endif()
endwhile()
if(missing)
  message(FATAL_ERROR "The lit suites (cgc_lit, conformance) need programs not found:${missing}\n"
    "Install the packages (scripts/install-deps.sh), or name a program with -D<VAR>=PATH "
    "(CGVK_LIT, CGVK_FILECHECK, CGVK_NOT, CGVK_SPIRV_VAL, CGVK_SPIRV_DIS, CGVK_GLSLANG).")
endif()
set(CGVK_LIT_COMMAND ${Python3_EXECUTABLE} ${CGVK_LIT})
