cmake_minimum_required(VERSION 3.25)
project(glissade VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the Python module and into downstream shared libraries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# Components (docs/install.md): the core (model to solver, problem layer, YAML/JSON I/O) needs
# Eigen, yaml-cpp and nlohmann-json only; the others are optional.
include(CMakeDependentOption)
option(GLISSADE_WITH_MUJOCO "Component mujoco: MJCF, check-model, the tracking and MPC plants (MuJoCo)" ON)
option(GLISSADE_WITH_REPORT "Component report: the HTML report (Node.js and npm at build time)" ON)
# The command and the benchmarks need components; without them they are off.
cmake_dependent_option(GLISSADE_BUILD_CLI "The glissade command (CLI11)" ON
                       "GLISSADE_WITH_MUJOCO;GLISSADE_WITH_REPORT" OFF)
cmake_dependent_option(GLISSADE_BUILD_BENCH "The Google Benchmark suite" ON "GLISSADE_WITH_MUJOCO" OFF)
option(GLISSADE_BUILD_PYTHON "The Python module (pybind11, numpy)" OFF)
option(GLISSADE_NATIVE "Compile with -march=native (for benchmarks on this machine)" OFF)
option(GLISSADE_PORTABLE "Binaries for any x86-64 CPU (SSE2): no AVX2/FMA even where the build machine has them" OFF)
option(GLISSADE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLISSADE_BUILD_TESTS "Build the test suite" ON)
option(GLISSADE_BUILD_FUZZERS "The libFuzzer targets of fuzz/ (Clang; best with GLISSADE_SANITIZE)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
# Vector instructions (docs/install.md): AVX2 and FMA by default where the compiler and the build
# machine have them (MuJoCo's build likewise enables AVX), SSE2 with GLISSADE_PORTABLE, everything
# this machine has with GLISSADE_NATIVE. GLISSADE_CPU_FEATURES lists what the binaries then need;
# they check it at start-up (src/model/cpu_features.cpp) instead of dying of an illegal instruction.
set(GLISSADE_CPU_FEATURES "")
set(GLISSADE_X86_64 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  set(GLISSADE_X86_64 ON)
endif()
if(GLISSADE_NATIVE)
  set(vector_flags -march=native)
elseif(NOT GLISSADE_PORTABLE AND GLISSADE_X86_64)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        GLISSADE_BUILD_MACHINE_HAS_AVX2_FMA)
  unset(CMAKE_REQUIRED_FLAGS)
  if(GLISSADE_BUILD_MACHINE_HAS_AVX2_FMA)
    set(vector_flags -mavx2 -mfma)
  else()
    message(STATUS "glissade: the compiler or this machine lacks AVX2/FMA; building for SSE2")
  endif()
endif()
if(vector_flags)
  add_compile_options(${vector_flags})
  # GCC 12 reports the packet loops of Eigen's assignments between runtime-sized blocks and
  # 3-vectors, which never run for 3 coefficients, as out-of-bounds reads once AVX is on; the
  # sanitizer tree (Clang, AddressSanitizer, the same vector flags) checks the real accesses.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-array-bounds)
  endif()
  if(GLISSADE_X86_64)
    include(CheckCXXSourceCompiles)
    list(JOIN vector_flags " " CMAKE_REQUIRED_FLAGS)
    string(MAKE_C_IDENTIFIER "${CMAKE_REQUIRED_FLAGS}" flavour)
    foreach(feature avx avx2 fma avx512f)
      string(TOUPPER ${feature} macro)
      check_cxx_source_compiles("#ifndef __${macro}__\n#error\n#endif\nint main() { return 0; }" GLISSADE_${flavour}_ENABLES_${macro})
      if(GLISSADE_${flavour}_ENABLES_${macro})
        list(APPEND GLISSADE_CPU_FEATURES ${feature})
      endif()
    endforeach()
    unset(CMAKE_REQUIRED_FLAGS)
  endif()
endif()
# The dense kernels of the Riccati pass (src/solver/dense_products.hpp) use AVX-512F where the
# build machine has it (in their own file; the rest of the build keeps the flags above), unless
# GLISSADE_AVX512 is OFF or the build is portable; with GLISSADE_NATIVE, where -march=native has it.
option(GLISSADE_AVX512 "AVX-512F in the Riccati pass's kernels where the build machine has it" ON)
set(GLISSADE_AVX512_KERNELS OFF)
if(GLISSADE_AVX512 AND GLISSADE_NATIVE AND "avx512f" IN_LIST GLISSADE_CPU_FEATURES)
  set(GLISSADE_AVX512_KERNELS ON)
elseif(GLISSADE_AVX512 AND vector_flags AND GLISSADE_X86_64 AND NOT GLISSADE_NATIVE)
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx512f -mavx2 -mfma")
  check_cxx_source_runs("#include <immintrin.h>\nint main() { __builtin_cpu_init(); if (!__builtin_cpu_supports(\"avx512f\")) return 1; volatile double x = 1.0; return _mm512_reduce_add_pd(_mm512_set1_pd(x)) == 8.0 ? 0 : 1; }"
                        GLISSADE_BUILD_MACHINE_HAS_AVX512F)
  unset(CMAKE_REQUIRED_FLAGS)
  if(GLISSADE_BUILD_MACHINE_HAS_AVX512F)
    set(GLISSADE_AVX512_KERNELS ON)
    list(APPEND GLISSADE_CPU_FEATURES avx512f)
  endif()
endif()
if(GLISSADE_CPU_FEATURES)
  message(STATUS "glissade: the binaries need these CPU features: ${GLISSADE_CPU_FEATURES}")
endif()
if(GLISSADE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GLISSADE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GLISSADE_BUILD_FUZZERS needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++-14 (scripts/install-deps.sh installs it)")
  endif()
  # libFuzzer's coverage instrumentation (fuzz/CMakeLists.txt): "readers" puts it in the modules
  # whose readers the targets fuzz (io, model; the report's reader), so that the numeric code the
  # unit tests of the same tree run stays as fast; "all" in all of the code (the long runs). Every
  # program links the runtime of its callbacks.
  set(GLISSADE_FUZZ_COVERAGE readers CACHE STRING "Code with libFuzzer's coverage instrumentation: readers or all")
  set_property(CACHE GLISSADE_FUZZ_COVERAGE PROPERTY STRINGS readers all)
  if(GLISSADE_FUZZ_COVERAGE STREQUAL "all")
    add_compile_options(-fsanitize=fuzzer-no-link)
  elseif(NOT GLISSADE_FUZZ_COVERAGE STREQUAL "readers")
    message(FATAL_ERROR "GLISSADE_FUZZ_COVERAGE is readers or all, not '${GLISSADE_FUZZ_COVERAGE}'")
  endif()
  add_link_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG 1.6 REQUIRED)  # heightfield images (io/terrain_reader.hpp)
if(GLISSADE_WITH_MUJOCO)
  find_package(mujoco 2.2 REQUIRED)
endif()
if(GLISSADE_BUILD_CLI)
  find_package(CLI11 2.1 CONFIG REQUIRED)
endif()

include(GNUInstallDirs)
set(GLISSADE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/glissade)

# One static library per module (src/<module>/CMakeLists.txt defines glissade_<module> and its
# dependencies on other modules); glissade_core, glissade_mujoco and glissade_report are the
# components (glissade::core, glissade::mujoco, glissade::report when installed); `glissade` is
# all that was built.
add_library(glissade_headers INTERFACE)
target_include_directories(glissade_headers INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(glissade_headers INTERFACE Eigen3::Eigen Threads::Threads)
# Eigen's object layout depends on the vector instructions (alignment of fixed-size members), so
# code that uses glissade's headers, here or in a user's project, is compiled with the same flags.
target_compile_options(glissade_headers INTERFACE ${vector_flags})
add_library(glissade INTERFACE)
add_subdirectory(src)

if(GLISSADE_BUILD_CLI)
  add_subdirectory(apps/glissade)
endif()

if(GLISSADE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(GLISSADE_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(GLISSADE_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(bench)
endif()

if(GLISSADE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The installed package: headers, libraries, glissadeConfig.cmake with the components.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/glissadeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/glissadeConfig.cmake
                              INSTALL_DESTINATION ${GLISSADE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glissadeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glissadeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/glissadeConfigVersion.cmake
        DESTINATION ${GLISSADE_INSTALL_CMAKEDIR})
