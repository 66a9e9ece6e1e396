# The grader. Student code never runs in the grader's own process:
#   student_runner  the child process that runs one task on a submission's stage functions; it
#                   finds them in libstages.so, which the grader compiles from the student's
#                   stages.cpp and puts first on LD_LIBRARY_PATH (no relinking of the project)
#   grade           the grader: builds the submission, runs the runner on it and on the
#                   reference, compares, diagnoses and reports

# In the student kit there is no reference/: the grader then runs in public mode, against the
# reference's answers recorded when the kit was made (golden/golden_file.hpp).
if(NOT DEFINED SKINNING_HAS_REFERENCE)
  if(EXISTS ${PROJECT_SOURCE_DIR}/reference/stages.cpp)
    set(SKINNING_HAS_REFERENCE ON)
  else()
    set(SKINNING_HAS_REFERENCE OFF)
  endif()
endif()

# Every libstages.so the runner loads; `no_stages` is also what it is linked against: any
# libstages.so can stand in at run time.
function(grader_stages_library target source folder)
  add_library(${target} SHARED ${source})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME stages
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${folder})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/framework)
  target_link_libraries(${target} PRIVATE glm::glm)
endfunction()
grader_stages_library(no_stages_shared runner/no_stages.cpp no_stages)
if(SKINNING_HAS_REFERENCE)
  grader_stages_library(reference_stages_shared ${PROJECT_SOURCE_DIR}/reference/stages.cpp reference)
endif()

add_executable(student_runner
  runner/runner_main.cpp
  runner/tasks.cpp
  runner/bone_uniforms.cpp
  runner/uniform_calls.cpp
  runner/wire.cpp
)
target_include_directories(student_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Exported: a student's libstages.so calls into the framework (the bone_pose maths, the GL function
# pointers) and finds those symbols in the runner, which uses both itself.
target_link_libraries(student_runner PRIVATE no_stages_shared skinning_gl)
set_target_properties(student_runner PROPERTIES ENABLE_EXPORTS ON SKIP_BUILD_RPATH ON)

# How the grader compiles a submission's stages.cpp: this build's compiler, at -O1 without debug
# information (two thirds of the time of -O2 -g, and the stages are not where time goes). Never
# with this build's sanitizers: they are there to test the project's code, and in a student's code
# they would turn a crash into a sanitizer report instead of the signal the student should see.
get_target_property(framework_includes skinning_core INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(glm_includes glm::glm INTERFACE_INCLUDE_DIRECTORIES)
list(REMOVE_ITEM glm_includes /usr/include) # a system directory: -I would break #include_next
set(recipe_flags -O1)
set(recipe_lines "compiler=${CMAKE_CXX_COMPILER}")
foreach(flag -std=c++20 -Wall -Wextra -fPIC -shared ${recipe_flags} ${SKINNING_GLM_FLAGS})
  string(APPEND recipe_lines "\nflag=${flag}")
endforeach()
foreach(dir ${framework_includes} ${glm_includes})
  string(APPEND recipe_lines "\ninclude=${dir}")
endforeach()
string(APPEND recipe_lines "\nsanitized=$<BOOL:${SKINNING_SANITIZE}>")
string(APPEND recipe_lines "\nrunner=$<TARGET_FILE:student_runner>")
if(SKINNING_HAS_REFERENCE)
  string(APPEND recipe_lines "\nreference_library_dir=$<TARGET_FILE_DIR:reference_stages_shared>")
  # Made by `grade --write-golden` (the test fixture golden_data; scripts/make-kit.sh for the kit).
  string(APPEND recipe_lines "\ngolden=${CMAKE_BINARY_DIR}/golden/public.golden")
else()
  string(APPEND recipe_lines "\ngolden=${PROJECT_SOURCE_DIR}/grader/golden/public.golden")
endif()
string(APPEND recipe_lines "\nno_stages_library_dir=$<TARGET_FILE_DIR:no_stages_shared>")
string(APPEND recipe_lines "\nsource_dir=${PROJECT_SOURCE_DIR}\n")
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/grader_recipe.txt CONTENT "${recipe_lines}")

# Every sentence a student reads, in English and Russian (messages/translate.hpp).
add_library(grader_messages STATIC
  messages/catalog.cpp
  messages/language.cpp
  messages/russian_animation_checks.cpp
  messages/russian_bonus_checks.cpp
  messages/russian_grading.cpp
  messages/russian_reports.cpp
  messages/russian_static_checks.cpp
  messages/translate.cpp
)
target_include_directories(grader_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The bottom layer (base/): fingerprints, UTF-8, files written whole (header-only).
add_library(grader_base STATIC base/fingerprint.cpp base/utf8.cpp)
target_include_directories(grader_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_base PRIVATE PkgConfig::XXHASH)

# What a grading finds (core/report.hpp): written by the checks, read by the report writers.
add_library(grader_report_model STATIC core/report.cpp)
target_include_directories(grader_report_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_report_model PUBLIC grader_messages grader_base)

add_subdirectory(report)

# Everything below the top layer (grading/) and above base/: the layers runner, sandbox, submission, core,
# images, checks, golden, intake and similarity, in the order in which they may include each other
# (tests/test_layers.cpp holds it).
add_library(grader_core STATIC
  core/config.cpp
  core/shader_cache.cpp
  core/task_runner.cpp
  checks/compare.cpp
  checks/context.cpp
  images/image_plugin.cpp
  images/image_service_client.cpp
  golden/golden_file.cpp
  golden/golden_source.cpp
  checks/images.cpp
  checks/stage1_static_pose.cpp
  checks/stage2_bone_uniforms.cpp
  checks/skinning_capture.cpp
  checks/stage3_skinning.cpp
  checks/stage4_interpolation.cpp
  checks/stage5_easing.cpp
  checks/stage6_dual_quaternions.cpp
  checks/timing.cpp
  images/image_service.cpp
  intake/archive.cpp
  intake/class_input.cpp
  intake/class_layout.cpp
  intake/entry_name.cpp
  intake/gather.cpp
  runner/wire.cpp
  sandbox/child_process.cpp
  sandbox/process_tree.cpp
  sandbox/sandbox.cpp
  similarity/compare_submissions.cpp
  similarity/sim_output.cpp
  submission/build_stages.cpp
  submission/submission.cpp
)
target_include_directories(grader_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Every child runs behind the guard (sandbox/guard_main.cpp): libc alone, as it starts per child.
add_executable(sandbox_guard sandbox/guard_main.cpp)
# Never with the sanitizers: it runs under the child's limit on address space, in which
# AddressSanitizer cannot reserve its shadow memory (and the runner's sanitized builds are told so).
set_property(TARGET sandbox_guard PROPERTY COMPILE_OPTIONS "")
set_property(TARGET sandbox_guard PROPERTY LINK_OPTIONS "")
# Paths of this build, given to the one file that uses each rather than to all of grader_core: the
# other files' compiles stay alike in every build folder (the kit's too), which a compiler cache can share.
set_property(SOURCE sandbox/child_process.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRADER_SANDBOX_GUARD="$<TARGET_FILE:sandbox_guard>")
add_dependencies(grader_core sandbox_guard)
# The mistake models' code computes the stages' answers (checks/mistake_models.hpp): the instructor's
# grader links it; the student kit leaves instructor_only/ out, and its grader takes their answers
# from the golden data.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/instructor_only/mistake_models.cpp)
  target_sources(grader_core PRIVATE
    instructor_only/blend_ways.cpp
    instructor_only/composition_ways.cpp
    instructor_only/dq_skinning_ways.cpp
    instructor_only/easing_ways.cpp
    instructor_only/mistake_models.cpp
    instructor_only/skinning_ways.cpp
  )
else()
  target_sources(grader_core PRIVATE checks/no_mistake_models.cpp)
endif()
find_package(nlohmann_json 3 REQUIRED)
# skinning_gl for reading shaders and writing images; the stage functions are never linked here.
target_link_libraries(grader_core PUBLIC grader_report_model skinning_gl nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::ARCHIVE)

# The image comparison (images/frame_compare.hpp), in two forms: the image service, which keeps
# OpenImageIO loaded between gradings (images/image_service.hpp), and the plugin that the grader
# opens at run time where the service does not answer.
add_library(grader_frame_compare OBJECT images/frame_compare.cpp)
set_target_properties(grader_frame_compare PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(grader_frame_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grader_frame_compare PUBLIC PkgConfig::OIIO)
add_library(grader_images MODULE $<TARGET_OBJECTS:grader_frame_compare>)
target_link_libraries(grader_images PRIVATE grader_frame_compare)
add_executable(grader_image_service images/image_service_main.cpp images/image_service.cpp)
target_link_libraries(grader_image_service PRIVATE grader_frame_compare)
set_property(SOURCE images/image_plugin.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRADER_IMAGE_PLUGIN="$<TARGET_FILE:grader_images>")
set_property(SOURCE images/image_service_client.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GRADER_IMAGE_SERVICE="$<TARGET_FILE:grader_image_service>")

# The top layer: what drives a grading (one submission, its hidden checks, a class) and writes its
# reports, above both the checks and the report writers.
add_library(grader_grading STATIC
  grading/class_grading.cpp
  grading/grade.cpp
  grading/hidden_checks.cpp
  grading/watch.cpp
)
target_link_libraries(grader_grading PUBLIC grader_core grader_report)

add_executable(grade main.cpp)
target_link_libraries(grade PRIVATE grader_grading)
target_compile_definitions(grade PRIVATE GRADER_RECIPE="${CMAKE_BINARY_DIR}/grader_recipe.txt"
  GRADER_CACHE_DIR="${CMAKE_BINARY_DIR}/grader-cache")
# The grader runs these: build them with it.
add_dependencies(grade student_runner no_stages_shared grader_images grader_image_service)
if(SKINNING_HAS_REFERENCE)
  add_dependencies(grade reference_stages_shared)
endif()
