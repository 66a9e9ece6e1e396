# The student's stages (stages.cpp) and the program that shows them: skinning_student.
add_library(student_stages OBJECT stages.cpp)
target_link_libraries(student_stages PUBLIC skinning_gl)
skinning_program(skinning_student student_stages "shaders/skinning.vert")
