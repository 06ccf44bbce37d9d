glissade_add_test(NAME contact_projection_test SOURCES test_cone_projection.cpp
                  LIBS glissade_contact LABELS unit)
glissade_add_test(NAME contact_model_test SOURCES test_contact_model.cpp
                  LIBS glissade_contact LABELS unit)
glissade_add_test(NAME contact_cone_qp_test SOURCES test_cone_qp.cpp
                  LIBS glissade_contact LABELS unit)
glissade_add_test(NAME contact_coulomb_test SOURCES test_coulomb.cpp
                  LIBS glissade_contact LABELS unit)
glissade_add_test(NAME contact_ground_test SOURCES test_ground.cpp
                  LIBS glissade_contact glissade_numerics LABELS unit)
glissade_add_test(NAME contact_terrain_test SOURCES test_terrain.cpp
                  LIBS glissade_contact glissade_numerics LABELS unit)
glissade_add_test(NAME contact_per_contact_mu_test SOURCES test_per_contact_mu.cpp
                  LIBS glissade_contact LABELS unit)
