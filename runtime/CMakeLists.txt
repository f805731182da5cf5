# The runtime library over Vulkan, and cgvk-run.
file(GLOB CGVK_RUNTIME_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/vulkan/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/program/*.cpp)
list(FILTER CGVK_RUNTIME_SOURCES EXCLUDE REGEX "(_main|_test)\\.cpp$")

add_library(cgvk_runtime STATIC ${CGVK_RUNTIME_SOURCES})
add_library(cgvk::runtime ALIAS cgvk_runtime)
set_target_properties(cgvk_runtime PROPERTIES EXPORT_NAME runtime OUTPUT_NAME cgvk-runtime)
target_include_directories(cgvk_runtime
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgvk_runtime PUBLIC cgvk_compiler PRIVATE cgvk_warnings Vulkan::Vulkan)

file(GLOB CGVK_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp)
list(FILTER CGVK_RUN_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_executable(cgvk-run ${CGVK_RUN_SOURCES})
target_include_directories(cgvk-run PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cgvk-run PRIVATE cgvk_runtime cgvk_warnings nlohmann_json::nlohmann_json)
