# The framework: what students use but do not edit.
#   skinning_core  maths and model data, loading and validation: pure functions, no OpenGL
#   skinning_gl    OpenGL plumbing (function loading, contexts, shaders, meshes, images) and the app
# The app calls the stage functions of stages.hpp; each program links one implementation of them
# (student/ or reference/).

add_library(skinning_core STATIC
  math/bone_pose.cpp
  model/load_model.cpp
  model/save_model.cpp
)
target_include_directories(skinning_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skinning_core PUBLIC glm::glm)

add_library(skinning_gl STATIC
  gl/gl.cpp
  gl/gpu_mesh.cpp
  gl/render_target.cpp
  gl/shader.cpp
  gl/vertex_capture.cpp
  app/animation.cpp
  app/camera.cpp
  app/options.cpp
  app/scene_renderer.cpp
  app/skeleton_lines.cpp
  app/window_run.cpp
)
target_include_directories(skinning_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# <GL/glcorearb.h>: the system's where the compiler finds it (Linux, MinGW-w64), else the copy in
# third_party/khronos/ (macOS and Visual Studio ship none).
option(SKINNING_OWN_GL_HEADERS "Use framework/third_party/khronos/ even where the system has the GL headers" OFF)
include(CheckIncludeFileCXX)
check_include_file_cxx(GL/glcorearb.h SKINNING_SYSTEM_HAS_GLCOREARB)
if(NOT SKINNING_SYSTEM_HAS_GLCOREARB OR SKINNING_OWN_GL_HEADERS)
  target_include_directories(skinning_gl SYSTEM PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/third_party/khronos)
endif()
target_link_libraries(skinning_gl PUBLIC skinning_core glfw)
if(SKINNING_WINDOW_ONLY)
  # No OSMesa and no OpenImageIO: app/window_only.cpp stands in for the headless run and the image
  # files, and the command line refuses the flags that need them (app/options.cpp).
  target_sources(skinning_gl PRIVATE app/window_only.cpp)
  target_compile_definitions(skinning_gl PRIVATE SKINNING_HEADLESS=0)
else()
  target_sources(skinning_gl PRIVATE gl/headless_context.cpp gl/image_file.cpp app/headless_run.cpp)
  target_compile_definitions(skinning_gl PRIVATE SKINNING_HEADLESS=1)
  # OSMesa's headers only: the library is opened at run time (gl/headless_context.cpp), hence dl.
  target_include_directories(skinning_gl PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(skinning_gl PUBLIC PkgConfig::OIIO ${CMAKE_DL_LIBS})
endif()

# One program per implementation of the stages: `stages` is an OBJECT library with stages.cpp,
# `vertex_shader` the default skinning shader, relative to the source root (stage 6's is the same
# name with _dq).
function(skinning_program name stages vertex_shader)
  string(REPLACE ".vert" "_dq.vert" dq_vertex_shader "${vertex_shader}")
  add_executable(${name} ${PROJECT_SOURCE_DIR}/framework/app/main.cpp)
  target_link_libraries(${name} PRIVATE ${stages} skinning_gl)
  target_compile_definitions(${name} PRIVATE SKINNING_PROGRAM="${name}"
    SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}" SKINNING_VERTEX_SHADER="${vertex_shader}"
    SKINNING_DQ_VERTEX_SHADER="${dq_vertex_shader}")
endfunction()
