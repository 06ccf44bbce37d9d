# Google Benchmark suite (one binary). Modules add their benchmark files to this list.
set(GLISSADE_BENCH_SOURCES
  bench_main.cpp
  bench_robots.cpp
  contact_bench.cpp
  dynamics_bench.cpp
  solver_bench.cpp
  stepper_bench.cpp
  terrain_bench.cpp
)
add_executable(glissade_bench ${GLISSADE_BENCH_SOURCES})
target_link_libraries(glissade_bench PRIVATE glissade benchmark::benchmark mujoco::mujoco)
target_compile_definitions(glissade_bench PRIVATE GLISSADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
