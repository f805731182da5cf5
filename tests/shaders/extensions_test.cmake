# cgvk_shader_extension (cmake/cgvkShaders.cmake) against cgc itself: every
# profile `cgc -help` lists must get an extension from the rule, and the
# same one cgc gives an output it names itself (the target of `cgc -M`
# without -o), so a profile added to cgc cannot leave cgvk_add_shaders
# without a name for its output or with another name than cgc's.
#
#   cmake -DSRC=... -DCGC=... -DWORK=... -P extensions_test.cmake
include(${SRC}/cmake/cgvkShaders.cmake)

execute_process(COMMAND ${CGC} -help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cgc -help failed (${rc})")
endif()
# The profiles are the lines `  NAME  description` between "profiles:" and
# the next blank line.
string(REGEX MATCH "\nprofiles:\n([^\n]+\n)+" section "${help}")
string(REGEX MATCHALL "\n  [a-z0-9_]+ " names "${section}")
set(profiles)
foreach(name ${names})
  string(STRIP "${name}" name)
  list(APPEND profiles ${name})
endforeach()
list(LENGTH profiles count)
if(count LESS 2)
  message(FATAL_ERROR "found no profiles in cgc -help:\n${help}")
endif()

file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/probe.cg "float4 main(float4 p : POSITION) : POSITION { return p; }\n")
set(failures)
foreach(profile ${profiles})
  cgvk_shader_extension(${profile} extension)
  execute_process(COMMAND ${CGC} -M -profile ${profile} ${WORK}/probe.cg
                  OUTPUT_VARIABLE rule RESULT_VARIABLE rc)
  string(REGEX MATCH "^probe([^:]*):" target "${rule}")
  if(NOT extension)
    list(APPEND failures "${profile}: cgvk_shader_extension gives no extension")
  elseif(NOT rc EQUAL 0 OR NOT target)
    list(APPEND failures "${profile}: cgc -M gave no rule (${rc}): ${rule}")
  elseif(NOT CMAKE_MATCH_1 STREQUAL extension)
    list(APPEND failures "${profile}: cgvk_shader_extension gives ${extension}, cgc names the output ${CMAKE_MATCH_1}")
  endif()
endforeach()
if(failures)
  string(REPLACE ";" "\n  " failures "${failures}")
  message(FATAL_ERROR "profiles of cgc -help (${profiles}):\n  ${failures}")
endif()
message(STATUS "${count} profiles, each with its extension: ${profiles}")
