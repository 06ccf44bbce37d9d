add_library(glissade_sim STATIC
  check_model.cpp
  mjcf.cpp
  mujoco_model.cpp
  mujoco_plant.cpp
  mujoco_state.cpp
  stepper_plant.cpp
  tracking.cpp
  tracking_controller.cpp
  tracking_metrics.cpp)
target_link_libraries(glissade_sim PUBLIC glissade_dynamics glissade_stepper glissade_problem glissade_io)
target_link_libraries(glissade_sim PRIVATE glissade_io_base mujoco::mujoco nlohmann_json::nlohmann_json)
