# Benchmarks (issue 8): Google Benchmark binaries for the in-process figures;
# benchmarks/run.sh adds the whole-process ones and prints one table.
find_package(benchmark REQUIRED)
find_package(glslang REQUIRED)  # after Threads (the top level finds it first)

add_executable(cgvk_compile_bench compile_bench.cpp)
target_link_libraries(cgvk_compile_bench PRIVATE cgvk_compiler cgvk_warnings benchmark::benchmark
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_compile_definitions(cgvk_compile_bench PRIVATE CGVK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(cgvk_throughput_bench throughput_bench.cpp)
target_link_libraries(cgvk_throughput_bench PRIVATE cgvk_runtime cgvk_warnings benchmark::benchmark Threads::Threads
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_compile_definitions(cgvk_throughput_bench PRIVATE CGVK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Runs on machines with other C++ runtimes too (the H100 machine: see docs/performance.md).
target_link_options(cgvk_throughput_bench PRIVATE -static-libstdc++ -static-libgcc)
