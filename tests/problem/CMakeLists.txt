# The problem layer (problem/): cost terms against finite differences, stages, absolute time, and
# a cost term registered from outside the library (docs/extending.md).
glissade_add_test(NAME test_stage_problem SOURCES test_stage_problem.cpp LIBS glissade_problem glissade_solver)
glissade_add_test(NAME test_custom_term SOURCES test_custom_term.cpp LIBS glissade_io)
glissade_add_test(NAME test_initial_guess SOURCES test_initial_guess.cpp LIBS glissade_problem)
glissade_add_test(NAME test_rollout_diagnosis SOURCES test_rollout_diagnosis.cpp LIBS glissade_problem)
glissade_add_test(NAME test_plan_metrics SOURCES test_plan_metrics.cpp LIBS glissade_problem)
glissade_add_test(NAME test_contact_coefficients SOURCES test_contact_coefficients.cpp LIBS glissade_io)
glissade_add_test(NAME test_friction_power SOURCES test_friction_power.cpp LIBS glissade_problem)
