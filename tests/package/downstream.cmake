# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DSCENARIO=... -DWITH_MUJOCO=ON|OFF
#       -DWITH_REPORT=ON|OFF [-DSANITIZE=ON] -P downstream.cmake
# Installs BUILD_DIR into WORK_DIR/prefix, builds the downstream project against it with the
# components the build has and runs it; a component the build does not have must be refused.
# A sanitized build's libraries need the sanitizers in the downstream program too (SANITIZE).
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}\n${output}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
set(expected include/glissade/problem/stage_problem.hpp lib/cmake/glissade/glissadeConfig.cmake
    lib/cmake/glissade/glissadeConfigVersion.cmake lib/cmake/glissade/glissadeCoreTargets.cmake)
set(absent)
foreach(component mujoco report)
  string(TOUPPER ${component} COMPONENT)
  string(SUBSTRING ${component} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${component} 1 -1 rest)
  if(WITH_${COMPONENT})
    list(APPEND expected lib/cmake/glissade/glissade${first}${rest}Targets.cmake)
  else()
    list(APPEND absent ${component})
  endif()
endforeach()
foreach(path ${expected})
  if(NOT EXISTS ${WORK_DIR}/prefix/${path})
    message(FATAL_ERROR "the installation has no ${path}")
  endif()
endforeach()

set(sanitizers)
if(SANITIZE)
  set(sanitizers -DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
    -DWITH_MUJOCO=${WITH_MUJOCO} -DWITH_REPORT=${WITH_REPORT} ${sanitizers})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/downstream ${SCENARIO} ${WORK_DIR}/result)
message("${output}")
if(NOT output MATCHES "robot anymal, step: ok, knots: 10, status: [a-z]")
  message(FATAL_ERROR "unexpected output of the downstream program:\n${output}")
endif()
if(WITH_MUJOCO AND NOT output MATCHES "mujoco: 10 steps executed, completed: yes")
  message(FATAL_ERROR "the mujoco component did not execute the plan:\n${output}")
endif()
if(WITH_REPORT AND (NOT output MATCHES "report: " OR NOT EXISTS ${WORK_DIR}/result/report.html))
  message(FATAL_ERROR "the report component wrote no report:\n${output}")
endif()

# A component this build does not have is refused by find_package(... REQUIRED COMPONENTS).
foreach(component ${absent})
  string(TOUPPER ${component} COMPONENT)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/refused-${component}
                          -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DWITH_${COMPONENT}=ON
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(result EQUAL 0 OR NOT output MATCHES "${component}")
    message(FATAL_ERROR "find_package accepted the missing component ${component}:\n${output}")
  endif()
  message("component ${component}: refused, as it was not built")
endforeach()
