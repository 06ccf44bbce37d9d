add_library(glissade_model STATIC model.cpp so3.cpp state.cpp robot_loader.cpp joint_values.cpp urdf.cpp xml.cpp)
target_link_libraries(glissade_model PUBLIC glissade_headers glissade_io_base)
