add_library(glissade_scenario_checks STATIC scenario_checks.cpp)
target_link_libraries(glissade_scenario_checks PUBLIC glissade_io GTest::gtest)
target_compile_definitions(glissade_scenario_checks PRIVATE GLISSADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

glissade_add_test(NAME test_scenario SOURCES test_scenario.cpp
  LIBS glissade_scenario_checks nlohmann_json::nlohmann_json)
glissade_add_test(NAME test_gaits SOURCES test_gaits.cpp
  LIBS glissade_scenario_checks LABELS acceptance TIMEOUT 1200)
glissade_add_test(NAME test_slipping SOURCES test_slipping.cpp
  LIBS glissade_scenario_checks LABELS acceptance TIMEOUT 1800)
glissade_add_test(NAME test_json_reader SOURCES test_json_reader.cpp LIBS glissade_io)
# The limits on absurd values (io/scenario.hpp, io/yaml_reader.hpp) and corrupted plan files.
glissade_add_test(NAME test_scenario_limits SOURCES test_scenario_limits.cpp LIBS glissade_io)
glissade_add_test(NAME test_plan_reader SOURCES test_plan_reader.cpp LIBS glissade_io nlohmann_json::nlohmann_json)
glissade_add_test(NAME test_atomic_file SOURCES test_atomic_file.cpp LIBS glissade_io_base)
glissade_add_test(NAME test_balance_guess SOURCES test_balance_guess.cpp LIBS glissade_io)
glissade_add_test(NAME test_terrain_reader SOURCES test_terrain_reader.cpp LIBS glissade_io PNG::PNG)
