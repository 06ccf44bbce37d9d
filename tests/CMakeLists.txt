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

# Test-only helpers (allocation counter, random trees); finite differences live in the library.
add_library(glissade_testing STATIC support/allocation_counter.cpp support/random_model.cpp
  support/command_runner.cpp support/dome_ground.cpp)
target_include_directories(glissade_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(glissade_testing PUBLIC glissade_contact GTest::gtest)

foreach(module model dynamics contact stepper problem solver mpc sim io report numerics apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
