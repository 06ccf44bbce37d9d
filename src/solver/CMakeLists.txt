add_library(glissade_solver STATIC
  dense_products.cpp
  feedback_policy.cpp
  ilqr.cpp
  linear_quadratic_problem.cpp
  riccati.cpp
  thread_pool.cpp)
target_link_libraries(glissade_solver PUBLIC glissade_problem)
# The vector kernels of dense_products.hpp: AVX2/FMA where the build has them, and within such a
# build AVX-512F where configured (CMakeLists.txt; the AVX-512 kernel uses the AVX2 file's
# transpose); that file alone gets -mavx512f.
if("avx2" IN_LIST GLISSADE_CPU_FEATURES AND "fma" IN_LIST GLISSADE_CPU_FEATURES)
  target_sources(glissade_solver PRIVATE dense_products_avx2.cpp)
  target_compile_definitions(glissade_solver PRIVATE GLISSADE_AVX2_KERNELS=1)
  if(GLISSADE_AVX512_KERNELS)
    target_sources(glissade_solver PRIVATE dense_products_avx512.cpp)
    target_compile_definitions(glissade_solver PRIVATE GLISSADE_AVX512_KERNELS=1)
    if(NOT GLISSADE_NATIVE)
      set_source_files_properties(dense_products_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
    endif()
  endif()
endif()
