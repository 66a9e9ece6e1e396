# The generator of assets/human and assets/short_human. A library as well as a program, so that a test can check that the
# committed files are exactly what this code produces.

add_library(make_human_lib STATIC
  detmath.cpp
  body_plan.cpp
  body_warp.cpp
  skeleton.cpp
  body_sdf.cpp
  lattice.cpp
  marching_cubes.cpp
  skin_weights.cpp
  poses.cpp
  make_human.cpp
)
target_include_directories(make_human_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(make_human_lib PUBLIC skinning_core)
# The committed files must come out bit for bit the same from every build type and compiler, so no
# fused multiply-adds even where -march would allow them (clang contracts by default, GCC does not).
target_compile_options(make_human_lib PRIVATE -ffp-contract=off)

add_executable(make_human main.cpp)
target_link_libraries(make_human PRIVATE make_human_lib)
