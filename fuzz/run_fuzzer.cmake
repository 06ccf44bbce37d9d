# cmake -DFUZZER=<target binary> -DSOURCE_DIR=<source tree> -DWORK_DIR=<dir in the build tree>
#       -DSEEDS=<glob|glob...> [-DDICT=<file>] [-DOPTIONS=<option|option...>] [-DFINDINGS=<dir>]
#       -P run_fuzzer.cmake
# One libFuzzer run (fuzz/CMakeLists.txt): the seed files (globs relative to SOURCE_DIR) are
# copied into a fresh WORK_DIR/corpus, the only corpus the fuzzer is given (it writes the inputs
# it keeps there; the source tree is never written), and the fuzzer runs in WORK_DIR with OPTIONS
# (e.g. -max_total_time=15|-timeout=10), writing a crashing input to FINDINGS (default
# WORK_DIR/findings) and its output to WORK_DIR/fuzz.log. Fails on any finding (crash, escaping
# exception, sanitizer report, leak, timeout, out of memory); prints the executions, time and
# coverage of the run either way.
foreach(var FUZZER SOURCE_DIR WORK_DIR SEEDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT FINDINGS)
  set(FINDINGS ${WORK_DIR}/findings)
endif()
get_filename_component(name ${FUZZER} NAME)

set(corpus ${WORK_DIR}/corpus)
file(REMOVE_RECURSE ${corpus})
file(MAKE_DIRECTORY ${corpus} ${FINDINGS})
string(REPLACE "|" ";" patterns "${SEEDS}")
set(seeds 0)
foreach(pattern ${patterns})
  file(GLOB files LIST_DIRECTORIES false ${SOURCE_DIR}/${pattern})
  foreach(file ${files})
    # Seeds of different directories may share a name: prefix the directory's.
    get_filename_component(dir ${file} DIRECTORY)
    get_filename_component(dir ${dir} NAME)
    get_filename_component(base ${file} NAME)
    configure_file(${file} ${corpus}/${dir}_${base} COPYONLY)
    math(EXPR seeds "${seeds} + 1")
  endforeach()
endforeach()
if(seeds EQUAL 0)
  message(FATAL_ERROR "${name}: no seed files match ${SEEDS} in ${SOURCE_DIR}")
endif()

string(REPLACE "|" ";" options "${OPTIONS}")
if(DICT)
  list(APPEND options -dict=${DICT})
endif()
set(log ${WORK_DIR}/fuzz.log)
set(artifacts ${FINDINGS}/${name}-crash-* ${FINDINGS}/${name}-leak-* ${FINDINGS}/${name}-timeout-* ${FINDINGS}/${name}-oom-*)
file(GLOB earlier ${artifacts})
# UndefinedBehaviorSanitizer's reports with their stack (ASan's come with one).
if(NOT DEFINED ENV{UBSAN_OPTIONS})
  set(ENV{UBSAN_OPTIONS} print_stacktrace=1)
endif()
string(TIMESTAMP start "%s" UTC)
execute_process(COMMAND ${FUZZER} ${options} -print_final_stats=1 -artifact_prefix=${FINDINGS}/${name}- ${corpus}
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE result OUTPUT_FILE ${log} ERROR_FILE ${log})
string(TIMESTAMP end "%s" UTC)
math(EXPR seconds "${end} - ${start}")

# (The log is handled as one string: its lines hold brackets and semicolons, which CMake lists do
# not keep apart.)
file(READ ${log} output)
set(executions "?")
if(output MATCHES "stat::number_of_executed_units: *([0-9]+)")
  set(executions ${CMAKE_MATCH_1})
endif()
set(coverage "")
string(REGEX MATCHALL "DONE +cov: [0-9]+ ft: [0-9]+ corp: [^ ]+" done "${output}")
if(done MATCHES "(cov: [0-9]+ ft: [0-9]+ corp: [^ ]+)$")
  set(coverage "${CMAKE_MATCH_1}")
endif()
file(GLOB findings ${artifacts})
if(earlier)
  list(REMOVE_ITEM findings ${earlier})
endif()
if(NOT result EQUAL 0 OR findings)
  string(LENGTH "${output}" length)
  if(length GREATER 12000)
    math(EXPR from "${length} - 12000")
    string(SUBSTRING "${output}" ${from} -1 output)
  endif()
  message("${output}")
  message(FATAL_ERROR "${name}: FINDING (exit ${result}) after ${executions} executions in ${seconds} s; "
                      "input: ${findings}; log: ${log}")
endif()
message("${name}: ${executions} executions in ${seconds} s from ${seeds} seeds, ${coverage}, no crash (log: ${log})")
