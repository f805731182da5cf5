# What every test program shares (tests/support): files and scratch folders,
# the source and bin folders, running programs, float comparisons, and the
# validated lavapipe device (device.h, header-only: it needs the runtime that
# only device tests link).
add_library(cgvk_test_support STATIC files.cpp process.cpp)
target_include_directories(cgvk_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(cgvk_test_support PRIVATE cgvk_warnings)
target_compile_definitions(cgvk_test_support PRIVATE CGVK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CGVK_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
