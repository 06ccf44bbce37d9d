add_library(glissade_contact STATIC contact_model.cpp cone_projection.cpp cone_qp.cpp de_saxce.cpp ground.cpp terrain.cpp)
target_link_libraries(glissade_contact PUBLIC glissade_model)
