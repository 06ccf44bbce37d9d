# The installed package: this build installed into a scratch prefix with `cmake --install`, and a
# small downstream project (downstream/) configured against it with find_package(glissade CONFIG
# REQUIRED COMPONENTS core [mujoco] [report]) for the components this build has, built, and run
# on a shipped scenario; the components it does not have must be refused.
add_test(NAME Package.DownstreamProjectBuildsAgainstTheInstalledComponents
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/emerging_gait.yaml
                 -DWITH_MUJOCO=${GLISSADE_WITH_MUJOCO} -DWITH_REPORT=${GLISSADE_WITH_REPORT} -DSANITIZE=${GLISSADE_SANITIZE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
set_tests_properties(Package.DownstreamProjectBuildsAgainstTheInstalledComponents PROPERTIES LABELS package TIMEOUT 900)
