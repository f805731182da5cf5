# What `cmake --install` puts under the prefix:
#   bin/                  cgc, cgvk-run, cgvk-preset
#   include/cgvk/         compiler.h, reflection.h, diagnostics.h, semantics.h, runtime.h (C++)
#   include/Cg/           cg.h, cgVK.h (the Cg runtime's C API), cgGL.h (where cgGL is built)
#   lib/                  libcgvk-compiler.a, libcgvk-runtime.a, libcgvk-render.a, libcgvk-cg.a, libcgvk-cggl.a
#   lib/cmake/cgvk/       find_package(cgvk): cgvk::compiler, cgvk::runtime, cgvk::render, cgvk::cg, cgvk::cggl
#   lib/pkgconfig/cgvk.pc pkg-config cgvk
#   share/cgvk/samples/   the seed programs
#
# The libraries are static, so the exported targets carry their link
# dependencies (SPIRV-Tools, SPIRV-Cross, ...) and cgvkConfig.cmake finds
# those packages again in the consumer; cgvk.pc lists them on its Libs line.
include(CMakePackageConfigHelpers)

set(CGVK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/cgvk)

# cgvk_warnings travels only as a link-only dependency of the libraries; it
# adds no flags to consumers.
set_target_properties(cgvk_warnings PROPERTIES EXPORT_NAME warnings)
set_target_properties(cgvk_render PROPERTIES EXPORT_NAME render OUTPUT_NAME cgvk-render)
install(TARGETS cgvk_compiler cgvk_runtime cgvk_render cgvk_cg cgvk_warnings EXPORT cgvkTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cgc cgvk-run cgvk-preset RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/compiler/include/cgvk ${PROJECT_SOURCE_DIR}/runtime/include/cgvk
                  ${PROJECT_SOURCE_DIR}/runtime/include/Cg
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
# cgGL where it was built (libepoxy and EGL found): find_package(cgvk)
# finds those again for cgvk::cggl.
if(TARGET cgvk_cggl)
  set(CGVK_INSTALL_CGGL ON)
  install(TARGETS cgvk_cggl EXPORT cgvkTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
else()
  set(CGVK_INSTALL_CGGL OFF)
  install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_INCLUDEDIR}/Cg/cgGL.h\")")
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/samples/keyframe DESTINATION ${CMAKE_INSTALL_DATADIR}/cgvk/samples
  FILES_MATCHING PATTERN "*.cg")

install(EXPORT cgvkTargets NAMESPACE cgvk:: DESTINATION ${CGVK_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/cgvkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/cgvkConfig.cmake INSTALL_DESTINATION ${CGVK_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/cgvkConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cgvkConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/cgvkConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/cgvkShaders.cmake DESTINATION ${CGVK_INSTALL_CMAKEDIR})

# pkg-config: the prefix is found from the .pc file's own place, so the
# package may be installed under any --prefix. Static libraries need their
# dependencies on the Libs line; they are named by the archives this build
# linked, as Debian's SPIRV-Cross has no .pc for its static libraries.
# (compiler/ imports SPIRV-Cross in its own scope; import it here as well.)
foreach(pkg spirv_cross_core spirv_cross_glsl spirv_cross_hlsl spirv_cross_msl)
  find_package(${pkg} REQUIRED)
endforeach()
file(RELATIVE_PATH CGVK_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" CGVK_PC_TO_PREFIX "${CGVK_PC_TO_PREFIX}")
set(CGVK_PC_DEPENDENCIES)
foreach(dep SPIRV-Tools-opt SPIRV-Tools-static spirv-cross-msl spirv-cross-hlsl spirv-cross-glsl spirv-cross-core)
  string(APPEND CGVK_PC_DEPENDENCIES " $<TARGET_LINKER_FILE:${dep}>")
endforeach()
foreach(lib z ${CMAKE_DL_LIBS})
  string(APPEND CGVK_PC_DEPENDENCIES " -l${lib}")
endforeach()
configure_file(${CMAKE_CURRENT_LIST_DIR}/cgvk.pc.in ${CMAKE_CURRENT_BINARY_DIR}/cgvk.pc.gen @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/cgvk.pc INPUT ${CMAKE_CURRENT_BINARY_DIR}/cgvk.pc.gen)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/cgvk.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
