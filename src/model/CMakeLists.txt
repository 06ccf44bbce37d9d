add_library(glissade_model STATIC model.cpp so3.cpp state.cpp robot_loader.cpp joint_values.cpp urdf.cpp xml.cpp
            cpu_features.cpp)
target_link_libraries(glissade_model PUBLIC glissade_headers glissade_io_base)
# The start-up check of the CPU (include/glissade/model/cpu_features.hpp): compiled without AVX,
# told what the build needs, and kept in every program that links the core.
set(needs "")
foreach(feature ${GLISSADE_CPU_FEATURES})
  string(TOUPPER ${feature} macro)
  list(APPEND needs GLISSADE_NEEDS_${macro}=1)
endforeach()
set_source_files_properties(cpu_features.cpp PROPERTIES COMPILE_DEFINITIONS "${needs}")
if(GLISSADE_X86_64)
  set_source_files_properties(cpu_features.cpp PROPERTIES COMPILE_OPTIONS "-mno-avx")
endif()
target_link_options(glissade_model INTERFACE "LINKER:--undefined=glissade_check_cpu_features")
