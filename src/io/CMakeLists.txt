# glissade_io_base: strict YAML access, the JSON reader and atomic file output (used by every
# loader, no model dependency; result directories committed as a whole). glissade_io: scenarios, plans and summaries.
add_library(glissade_io_base STATIC yaml_reader.cpp json_reader.cpp atomic_file.cpp result_files.cpp)
target_link_libraries(glissade_io_base PUBLIC glissade_headers yaml-cpp nlohmann_json::nlohmann_json)

add_library(glissade_io STATIC optimization.cpp plan_io.cpp scenario.cpp sweep.cpp terrain_reader.cpp)
target_link_libraries(glissade_io PUBLIC glissade_io_base glissade_problem glissade_solver glissade_model PRIVATE nlohmann_json::nlohmann_json PNG::PNG)
