# The layers' include views (cmake/Layers.cmake) at work: a file of a layer
# sees its own folder and its dependencies' public headers, nothing else.
# Each case compiles one #include against a layer's view; an include that
# runs across (lower/ reaching sema's private sema_impl.h) or backwards
# (syntax/ reaching lower/) must fail because the file is not there, and the
# public headers of a dependency must compile, so that the view is not
# merely empty.
#
#   cmake -DCXX=c++ -DLAYERS=BUILD/layers -DSRC=SOURCE -DWORK=DIR -P layering_test.cmake
foreach(var CXX LAYERS SRC WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "layering_test.cmake needs -D${var}=...")
  endif()
endforeach()

# layer | header it includes | whether it may
set(cases
  lower sema/sema.h yes
  lower syntax/ast.h yes
  sema syntax/parser.h yes
  lower sema/sema_impl.h no
  lower syntax/parser_impl.h no
  syntax lower/lower.h no
  syntax sema/types.h no
  preprocess syntax/ast.h no)

file(MAKE_DIRECTORY ${WORK})
set(failures 0)
while(cases)
  list(POP_FRONT cases layer header allowed)
  string(MAKE_C_IDENTIFIER "${layer}_${header}" name)
  file(WRITE ${WORK}/${name}.cpp "#include \"${header}\"\n")
  execute_process(
    COMMAND ${CXX} -std=c++20 -fsyntax-only -I${LAYERS}/${layer} -I${SRC}/compiler/include -I${SRC}/grammar
            ${WORK}/${name}.cpp
    RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_QUIET)
  if(allowed STREQUAL yes AND NOT status EQUAL 0)
    message(SEND_ERROR "${layer} may include ${header}, but it does not compile:\n${errors}")
    math(EXPR failures "${failures} + 1")
  elseif(allowed STREQUAL no AND status EQUAL 0)
    message(SEND_ERROR "${layer} must not see ${header}, but its view has it")
    math(EXPR failures "${failures} + 1")
  elseif(allowed STREQUAL no AND NOT errors MATCHES "No such file|not found")
    message(SEND_ERROR "${layer} including ${header} failed for another reason than a missing file:\n${errors}")
    math(EXPR failures "${failures} + 1")
  else()
    message(STATUS "${layer} -> ${header}: ${allowed}, as it should")
  endif()
endwhile()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} layering case(s) wrong")
endif()
