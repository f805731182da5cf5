# The installed package, used as an application would use it (ctest -L package):
#   1. cmake --install the build into a fresh prefix, then move the prefix
#      elsewhere (a package is found wherever it lies);
#   2. build tests/capi/package out of tree with find_package(cgvk) from a
#      clean build folder: its two cgvk_add_shaders calls on one target
#      (SPIR-V and GLSL), checked for their names, their contents and the cgc
#      that made them (the installed one); then run the C program;
#   3. build the same C program with `pkg-config --cflags --libs cgvk`, run it.
# Both runs execute C6E3v_keyFrame and C6E4v_litKeyFrame from the installed
# samples on lavapipe and check their outputs.
#
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DC_COMPILER=... -P package_test.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR C_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "package_test.cmake needs -D${var}=...")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(REPLACE ";" " " line "${ARGN}")
    message(FATAL_ERROR "failed (${status}): ${line}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/staged)
file(RENAME ${WORK_DIR}/staged ${prefix})
foreach(installed bin/cgc bin/cgvk-run include/Cg/cg.h include/Cg/cgVK.h include/cgvk/runtime.h
                  include/cgvk/compiler.h share/cgvk/samples/keyframe/C6E4v_litKeyFrame.cg)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "the install lacks ${installed}")
  endif()
endforeach()
set(samples ${prefix}/share/cgvk/samples/keyframe)

# find_package(cgvk), from a project that enables C only.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/capi/package -B ${WORK_DIR}/consumer -G Ninja
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
include(${CMAKE_CURRENT_LIST_DIR}/package_shaders.cmake)
check_package_shaders(${WORK_DIR}/consumer ${prefix}/bin/cgc)
run(${WORK_DIR}/consumer/keyframe_demo ${samples})
if(EXISTS ${WORK_DIR}/consumer/cggl_demo)
  run(${WORK_DIR}/consumer/cggl_demo)
endif()

# pkg-config, found through the installed .pc alone.
file(GLOB_RECURSE pc_files ${prefix}/*/cgvk.pc)
list(LENGTH pc_files pc_count)
if(NOT pc_count EQUAL 1)
  message(FATAL_ERROR "expected one installed cgvk.pc, found: ${pc_files}")
endif()
get_filename_component(pc_dir ${pc_files} DIRECTORY)
set(ENV{PKG_CONFIG_PATH} ${pc_dir})
execute_process(COMMAND pkg-config --cflags --libs cgvk RESULT_VARIABLE status OUTPUT_VARIABLE flags
                ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "pkg-config --cflags --libs cgvk failed: ${err}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
run(${C_COMPILER} -std=c99 -Wall -Wextra -Wpedantic -Werror ${SOURCE_DIR}/tests/capi/package/keyframe_demo.c
    -o ${WORK_DIR}/keyframe_demo_pc ${flags})
run(${WORK_DIR}/keyframe_demo_pc ${samples})
