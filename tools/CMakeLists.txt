# The command-line tools: each a main and its options over the libraries.
set(t ${CMAKE_CURRENT_SOURCE_DIR})
cgvk_layer(tool_cgc FOLDER ${t}/cgc DEPS cgc_args diag effects INCLUDES ${CGVK_COMPILER_INCLUDES})
# The --opt VALUE / --opt=VALUE reading of cgvk-run and cgvk-preset (a header).
cgvk_layer(tool_options FOLDER ${t}/options PUBLIC options.h)
cgvk_layer(tool_cgvk_run FOLDER ${t}/cgvk-run DEPS job tool_options INCLUDES ${CGVK_RUNTIME_INCLUDES})
cgvk_layer(tool_cgvk_preset FOLDER ${t}/cgvk-preset DEPS preset tool_options INCLUDES ${CGVK_RUNTIME_INCLUDES})
cgvk_layer(tool_cgvk_convert FOLDER ${t}/cgvk-convert DEPS convert tool_options INCLUDES ${CGVK_RUNTIME_INCLUDES})
unset(t)

cgvk_tool(cgc tool_cgc cgvk_compiler nlohmann_json::nlohmann_json)
# cgc's own operator new (tools/cgc/allocator.cpp), where no sanitizer needs
# the C++ allocations to go through its allocator. The unit tests link the
# same objects, so they run on it too.
option(CGVK_CGC_ALLOCATOR "cgc's size-class allocator for C++ objects" ON)
if(CGVK_CGC_ALLOCATOR AND NOT CGVK_SANITIZE AND NOT CGVK_FUZZ)
  target_compile_definitions(cgvk_layer_tool_cgc PRIVATE CGVK_CGC_ALLOCATOR=1)
endif()
# --effect draws through the effect API (cgvk_cg).
cgvk_tool(cgvk-run tool_cgvk_run cgvk_job cgvk_cg nlohmann_json::nlohmann_json)
cgvk_tool(cgvk-preset tool_cgvk_preset cgvk_preset)
cgvk_tool(cgvk-convert tool_cgvk_convert cgvk_convert)

# cgc is linked statically where the toolchain allows (libc6-dev and
# libstdc++-12-dev ship the archives): dynamically linked, the loader's
# relocations and page faults took 5 of the 13 ms of a whole compile of
# C6E4v (docs/performance.md). Sanitized builds stay dynamic.
option(CGVK_STATIC_CGC "Link cgc statically" ON)
if(CGVK_STATIC_CGC AND NOT CGVK_SANITIZE AND NOT CGVK_FUZZ)
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static)
  check_cxx_source_compiles("#include <string>\nint main() { return int(std::string(\"x\").size()) - 1; }"
                            CGVK_CAN_LINK_STATIC)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(CGVK_CAN_LINK_STATIC)
    target_link_options(cgc PRIVATE -static)
  endif()
endif()
