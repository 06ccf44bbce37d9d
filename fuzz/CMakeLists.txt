# libFuzzer targets for the readers of the boundary (GLISSADE_BUILD_FUZZERS; docs/reliability.md,
# "Fuzzing"): fuzz_<name> from <name>.cpp, each feeding its input to the library's reader, where
# glissade::InputError is the expected outcome of bad input and anything else a finding.
#
#   ctest -L fuzz           Fuzz.<name>: a bounded run (GLISSADE_FUZZ_TIME seconds) from the seeds
#                           below, one fuzzer at a time; fails on any finding
#   build target fuzz_<name>_long
#                           a recorded long run (GLISSADE_FUZZ_RUNS executions; `make fuzz` builds
#                           each in turn), findings to GLISSADE_FUZZ_FINDINGS; fuzz_long: all of
#                           them in one build (whose libraries are not rebuilt between the runs)
#
# Seeds: the tests' bad-input files, the shipped robots and scenarios, and fuzz/corpus/<name>;
# each run copies them into a fresh corpus in the build tree (run_fuzzer.cmake).
set(GLISSADE_FUZZ_TIME 15 CACHE STRING "Seconds of each bounded fuzz run of ctest -L fuzz")
set(GLISSADE_FUZZ_RUNS 1000000 CACHE STRING "Executions of each long fuzz run (target fuzz_long)")
set(GLISSADE_FUZZ_FINDINGS ${PROJECT_BINARY_DIR}/fuzz-findings CACHE PATH
    "Where the long fuzz runs write crashing inputs")
set(fuzz_options -timeout=10 -rss_limit_mb=2048)

# GLISSADE_FUZZ_COVERAGE=readers (top-level CMakeLists.txt): coverage feedback from the reader
# modules only (with "all" every library already has it).
if(GLISSADE_FUZZ_COVERAGE STREQUAL "readers")
  foreach(library glissade_io_base glissade_io glissade_model)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()

# The summary is read by the report. Without the report component (no Node.js to bundle its page)
# the target compiles the component's report.cpp itself, with a page template that holds only the
# data placeholder, so it still runs the real summary reader.
if(TARGET glissade_report)
  set(report_library glissade_report)
  if(GLISSADE_FUZZ_COVERAGE STREQUAL "readers")
    target_compile_options(glissade_report PRIVATE -fsanitize=fuzzer-no-link)
  endif()
else()
  add_library(glissade_fuzz_report STATIC ${PROJECT_SOURCE_DIR}/src/report/report.cpp page_template_data_only.cpp)
  target_include_directories(glissade_fuzz_report PRIVATE ${PROJECT_SOURCE_DIR}/src/report)
  target_link_libraries(glissade_fuzz_report PUBLIC glissade_io_base PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(glissade_fuzz_report PRIVATE -fsanitize=fuzzer-no-link)
  set(report_library glissade_fuzz_report)
endif()

add_custom_target(fuzz_long)

# glissade_add_fuzzer(<name> LIBS <libraries...> SEEDS <globs relative to the source tree...> DICT <file>)
function(glissade_add_fuzzer name)
  cmake_parse_arguments(F "" "DICT" "LIBS;SEEDS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${name}.cpp)
  target_link_libraries(${target} PRIVATE ${F_LIBS})
  target_compile_definitions(${target} PRIVATE GLISSADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)

  list(JOIN F_SEEDS "|" seeds)
  set(run ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSEEDS=${seeds}
          -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/dict/${F_DICT})
  if(GLISSADE_BUILD_TESTS)
    list(JOIN fuzz_options "|" options)
    add_test(NAME Fuzz.${name}
             COMMAND ${run} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}
                     -DOPTIONS=-max_total_time=${GLISSADE_FUZZ_TIME}|${options} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    math(EXPR timeout "${GLISSADE_FUZZ_TIME} * 3 + 120")
    # One fuzzer at a time (each takes a core for its whole run), started early (COST) so that the
    # unit tests run beside them rather than after.
    set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout} RESOURCE_LOCK glissade_fuzzer
                                                 COST 1000)
  endif()

  list(JOIN fuzz_options "|" options)
  add_custom_target(${target}_long
    COMMAND ${run} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/long/${name} -DFINDINGS=${GLISSADE_FUZZ_FINDINGS}
            -DOPTIONS=-runs=${GLISSADE_FUZZ_RUNS}|${options} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake
    DEPENDS ${target} VERBATIM USES_TERMINAL)
  add_dependencies(fuzz_long ${target}_long)
endfunction()

glissade_add_fuzzer(robot_yaml LIBS glissade_model DICT yaml_robot.dict
  SEEDS tests/model/data/*.yaml models/anymal/*.yaml models/hopper/*.yaml fuzz/corpus/robot_yaml/*)
glissade_add_fuzzer(urdf LIBS glissade_model DICT urdf.dict
  SEEDS tests/model/data/*.urdf models/anymal/*.urdf models/hopper/*.urdf fuzz/corpus/urdf/*)
glissade_add_fuzzer(scenario LIBS glissade_io DICT scenario.dict
  SEEDS scenarios/*.yaml fuzz/corpus/scenario/*)
glissade_add_fuzzer(plan LIBS glissade_io DICT json.dict
  SEEDS fuzz/corpus/plan/*)
glissade_add_fuzzer(summary LIBS ${report_library} DICT json.dict
  SEEDS fuzz/corpus/summary/*)
