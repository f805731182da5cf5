# The layering of cmake/Layers.cmake, checked against the views it makes
# (ctest -L layering): includes across or against the pipeline fail.
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DLAYERS=${CMAKE_BINARY_DIR}/layers
          -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.cmake)
set_tests_properties(layering PROPERTIES LABELS layering TIMEOUT 120)
