# Modules in dependency order; each defines glissade_<module> (io also glissade_io_base). The
# components are INTERFACE libraries over them: glissade_core, glissade_mujoco, and the report
# library itself; each is installed with its headers and its own export set.
set(core_modules io numerics model dynamics contact stepper problem solver)
foreach(module ${core_modules})
  add_subdirectory(${module})
endforeach()
add_library(glissade_core INTERFACE)
set(core_libraries glissade_io_base glissade_io glissade_numerics glissade_model glissade_dynamics glissade_contact
    glissade_stepper glissade_problem glissade_solver)
target_link_libraries(glissade_core INTERFACE ${core_libraries})
set_target_properties(glissade_core PROPERTIES EXPORT_NAME core)
target_link_libraries(glissade INTERFACE glissade_core)

# install(component-export libraries... HEADERS modules...)
function(glissade_install_component export)
  cmake_parse_arguments(C "" "" "TARGETS;MODULES" ${ARGN})
  install(TARGETS ${C_TARGETS} EXPORT ${export} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT ${export} NAMESPACE glissade:: DESTINATION ${GLISSADE_INSTALL_CMAKEDIR})
  foreach(module ${C_MODULES})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/glissade/${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glissade)
  endforeach()
endfunction()
glissade_install_component(glissadeCoreTargets TARGETS glissade_headers glissade_core ${core_libraries}
                           MODULES ${core_modules})

if(GLISSADE_WITH_MUJOCO)
  add_subdirectory(sim)
  add_subdirectory(mpc)
  add_library(glissade_mujoco INTERFACE)
  target_link_libraries(glissade_mujoco INTERFACE glissade_sim glissade_mpc)
  set_target_properties(glissade_mujoco PROPERTIES EXPORT_NAME mujoco)
  target_link_libraries(glissade INTERFACE glissade_mujoco)
  glissade_install_component(glissadeMujocoTargets TARGETS glissade_mujoco glissade_sim glissade_mpc MODULES sim mpc)
endif()

if(GLISSADE_WITH_REPORT)
  add_subdirectory(report)
  set_target_properties(glissade_report PROPERTIES EXPORT_NAME report)
  target_link_libraries(glissade INTERFACE glissade_report)
  glissade_install_component(glissadeReportTargets TARGETS glissade_report MODULES report)
endif()
