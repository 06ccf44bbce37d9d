# The problem layer: stages, cost stacks, registered cost terms (one file each under terms/),
# initial guesses, plans.
file(GLOB cost_terms CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/terms/*.cpp)
add_library(glissade_problem STATIC
  activation.cpp
  contact_coefficients.cpp
  cost_registry.cpp
  cost_stack.cpp
  cost_term.cpp
  cost_term_check.cpp
  initial_guess.cpp
  plan.cpp
  rollout_diagnosis.cpp
  shooting_problem.cpp
  stage.cpp
  stage_problem.cpp
  ${cost_terms})
target_link_libraries(glissade_problem PUBLIC glissade_stepper glissade_numerics glissade_io_base)
