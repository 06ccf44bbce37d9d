# The Python module glissade._glissade (pybind11): the library's API on numpy arrays. Built by
# `pip install .` (setup.py runs CMake) or with -DGLISSADE_BUILD_PYTHON=ON; docs/python.md.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(sources src/module.cpp src/model.cpp src/numerics.cpp src/stepper.cpp src/problem.cpp src/solver.cpp src/io.cpp)
if(GLISSADE_WITH_MUJOCO)
  list(APPEND sources src/sim.cpp)
endif()
if(GLISSADE_WITH_REPORT)
  list(APPEND sources src/report.cpp)
endif()
pybind11_add_module(_glissade ${sources})
target_link_libraries(_glissade PRIVATE glissade nlohmann_json::nlohmann_json)
target_compile_definitions(_glissade PRIVATE
  GLISSADE_WITH_MUJOCO=$<BOOL:${GLISSADE_WITH_MUJOCO}> GLISSADE_WITH_REPORT=$<BOOL:${GLISSADE_WITH_REPORT}>
  GLISSADE_VERSION="${PROJECT_VERSION}")
# The package as it is installed: glissade/ with the module next to its Python files.
set_target_properties(_glissade PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/glissade)
# The build tree's python/ is the package too (PYTHONPATH=build/python): its Python files, and the
# type stubs generated from the built module (setup.py installs them with it).
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/glissade)
set(package_sources glissade/__init__.py glissade/report.py glissade/batch.py glissade/py.typed)
add_custom_command(OUTPUT ${package_dir}/_glissade.pyi
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_sources} ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/stubgen.py ${package_dir}/_glissade.pyi
  DEPENDS _glissade tools/stubgen.py ${package_sources}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "glissade Python package and its type stubs"
  VERBATIM)
add_custom_target(glissade_python_package ALL DEPENDS ${package_dir}/_glissade.pyi)
