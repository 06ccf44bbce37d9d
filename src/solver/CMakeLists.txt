add_library(glissade_solver STATIC
  ilqr.cpp
  linear_quadratic_problem.cpp
  riccati.cpp
  thread_pool.cpp)
target_link_libraries(glissade_solver PUBLIC glissade_problem)
