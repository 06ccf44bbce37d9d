# The bad-input battery (issue 20, docs/reliability.md "Bad-input battery"): hundreds of bad
# inputs over every subcommand of the built command, each checked against the exit-code and
# output contract. A Python 3 runner (standard library only) with the cases as data.
if(NOT GLISSADE_BUILD_CLI)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "glissade: no Python 3 interpreter; the bad-input battery is not registered")
  return()
endif()
add_test(NAME battery
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_battery.py
                 --cli $<TARGET_FILE:glissade_cli> --source ${PROJECT_SOURCE_DIR})
set_tests_properties(battery PROPERTIES LABELS battery TIMEOUT 600)
