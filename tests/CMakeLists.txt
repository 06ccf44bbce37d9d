# glissade_add_test(NAME <name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>]
#                   [TIMEOUT <s>])
# LIBS:   the module libraries the test needs (default: all of glissade).
# LABELS: "unit" runs in every configuration (also under the sanitizers);
#         "acceptance" runs in the Release configuration only.
function(glissade_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LIBS)
    set(T_LIBS glissade)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(GLISSADE_SANITIZE AND NOT "unit" IN_LIST T_LABELS)
    return()
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} glissade_testing GTest::gtest_main GTest::gmock)
  target_compile_definitions(${T_NAME} PRIVATE GLISSADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# glissade_add_cli_test(<glissade_add_test arguments>): a test that runs the built command
# (GLISSADE_CLI is its path); none without the command.
function(glissade_add_cli_test)
  if(NOT GLISSADE_BUILD_CLI)
    return()
  endif()
  cmake_parse_arguments(T "" "NAME" "" ${ARGN})
  glissade_add_test(${ARGN})
  if(TARGET ${T_NAME})  # acceptance tests do not exist in sanitizer builds
    target_compile_definitions(${T_NAME} PRIVATE GLISSADE_CLI="$<TARGET_FILE:glissade_cli>")
    add_dependencies(${T_NAME} glissade_cli)
  endif()
endfunction()

# Test-only helpers (allocation counter, random trees); finite differences live in the library.
add_library(glissade_testing STATIC support/allocation_counter.cpp support/random_model.cpp
  support/command_runner.cpp support/dome_ground.cpp support/patch_ground.cpp support/scaled_robot.cpp)
target_include_directories(glissade_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(glissade_testing PUBLIC glissade_contact GTest::gtest)

# The core's tests need the core alone; the others their components (and the command).
set(test_modules model dynamics contact stepper problem solver io package)
if(GLISSADE_WITH_MUJOCO)
  list(APPEND test_modules sim mpc)
endif()
if(GLISSADE_BUILD_CLI)
  list(APPEND test_modules report apps battery)
endif()
foreach(module ${test_modules})
  add_subdirectory(${module})
endforeach()
