# Figures for the slides (slides/CMakeLists.txt runs it): the easing curve from the reference's
# ease() and the rest pose with its skeleton. Built only with the slide figures.
add_executable(slide_figures EXCLUDE_FROM_ALL main.cpp)
target_link_libraries(slide_figures PRIVATE reference_stages skinning_gl)
target_compile_definitions(slide_figures PRIVATE SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}")
