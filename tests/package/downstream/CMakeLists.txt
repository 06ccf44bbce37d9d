# A project of a user of the library: only the installed package, found by CMake. With
# -DWITH_MUJOCO=ON / -DWITH_REPORT=ON it also asks for those components.
cmake_minimum_required(VERSION 3.25)
project(glissade_downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
option(WITH_MUJOCO "use the mujoco component" OFF)
option(WITH_REPORT "use the report component" OFF)
set(components core)
if(WITH_MUJOCO)
  list(APPEND components mujoco)
endif()
if(WITH_REPORT)
  list(APPEND components report)
endif()
find_package(glissade 0.2 CONFIG REQUIRED COMPONENTS ${components})
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE glissade::core $<$<BOOL:${WITH_MUJOCO}>:glissade::mujoco>
                                         $<$<BOOL:${WITH_REPORT}>:glissade::report>)
target_compile_definitions(downstream PRIVATE DOWNSTREAM_WITH_MUJOCO=$<BOOL:${WITH_MUJOCO}>
                                              DOWNSTREAM_WITH_REPORT=$<BOOL:${WITH_REPORT}>)
