# The conformance suite (docs/testing.md): lit over tests/conformance, one
# CTest test labelled `conformance`. It needs cgc and cgvk-run built and
# lavapipe; it writes ${CMAKE_BINARY_DIR}/conformance/summary.md.
# lit and the tools come from tests/lit/LitTools.cmake.
string(REPLACE "--param=" "--param;" run_suite_params "${CGVK_LIT_PARAMS}")
add_test(NAME conformance
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/run_suite.py
    --bin ${CMAKE_BINARY_DIR}/bin --out ${CMAKE_BINARY_DIR}/conformance --lit ${CGVK_LIT} ${run_suite_params} -j 2)
set_tests_properties(conformance PROPERTIES LABELS conformance TIMEOUT 1200
  ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;LP_NUM_THREADS=1")

# Every optimization level computes what -O1 computes (tools/levels.py).
add_test(NAME conformance_levels
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/levels.py --bin ${CMAKE_BINARY_DIR}/bin -j 2)
set_tests_properties(conformance_levels PROPERTIES LABELS conformance TIMEOUT 1200
  ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;LP_NUM_THREADS=1")
