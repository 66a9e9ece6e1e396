# The reference solution (stages.cpp, skinning.vert) and its program: skinning_reference.
add_library(reference_stages OBJECT stages.cpp)
target_link_libraries(reference_stages PUBLIC skinning_gl)
skinning_program(skinning_reference reference_stages "reference/skinning.vert")
