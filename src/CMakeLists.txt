# Modules in dependency order; each defines glissade_<module> (io also glissade_io_base).
foreach(module io numerics model dynamics contact stepper problem solver sim mpc report)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
    if(TARGET glissade_${module})
      target_link_libraries(glissade INTERFACE glissade_${module})
    endif()
  endif()
endforeach()
