find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# One test program per file; LIBS are what it links besides GoogleTest, DEFINITIONS extra
# preprocessor definitions (such as the path of a program the test runs). SERIAL: its tests run
# with no other test beside them (they stop or take over something every grading uses).
function(skinning_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "LIBS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}" ${ARG_DEFINITIONS})
  if(ARG_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

skinning_test(test_bone_pose LIBS skinning_core)
skinning_test(test_reference_stages LIBS reference_stages skinning_gl)
skinning_test(test_reference_skinning LIBS reference_stages skinning_gl)
set(program_paths REFERENCE_PROGRAM="$<TARGET_FILE:skinning_reference>" STUDENT_PROGRAM="$<TARGET_FILE:skinning_student>")
skinning_test(test_headless_render LIBS skinning_gl DEFINITIONS ${program_paths})
skinning_test(test_window LIBS skinning_gl DEFINITIONS ${program_paths})
# The student handout: every command of student/README.md (and README.ru.md) in a fresh copy of the
# project, the first build included (minutes: alone, on two cores). The plain build only.
if(NOT SKINNING_SANITIZE)
  add_test(NAME handout_commands COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/handout_commands.sh
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/handout_test)
  set_tests_properties(handout_commands PROPERTIES TIMEOUT 3600 RUN_SERIAL ON LABELS handout
    ENVIRONMENT CMAKE_BUILD_PARALLEL_LEVEL=2)
endif()
# The check in framework/math/bone_pose.hpp that glm::quat stores (w, x, y, z): the project's compiler
# on a file that includes stages.hpp must stop with the check's message without the GLM definitions,
# and compile with them (so that the failure is the check's, not a broken command line).
# PASS_REGULAR_EXPRESSION alone, not with WILL_FAIL, which would invert the match.
set(quat_layout_compile ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/framework
  ${CMAKE_CURRENT_SOURCE_DIR}/compile_checks/quat_layout.cpp)
add_test(NAME quat_layout_check_fires COMMAND ${quat_layout_compile})
set_tests_properties(quat_layout_check_fires PROPERTIES
  PASS_REGULAR_EXPRESSION "glm::quat must store \\(w, x, y, z\\) in memory: compile with -DGLM_FORCE_QUAT_DATA_WXYZ")
add_test(NAME quat_layout_check_passes COMMAND ${quat_layout_compile} ${SKINNING_GLM_FLAGS})
skinning_test(test_loader LIBS skinning_core GTest::gmock)
skinning_test(test_human_assets LIBS make_human_lib skinning_core)
skinning_test(test_reports LIBS grader_report GTest::gmock nlohmann_json::nlohmann_json)
# SANITIZED_BUILD: the second model's gradings are left out under the sanitizers (see the test).
skinning_test(test_grader_mutants LIBS nlohmann_json::nlohmann_json
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" SANITIZED_BUILD=$<BOOL:${SKINNING_SANITIZE}>)
skinning_test(test_grader_config LIBS grader_core)
skinning_test(test_grader_timing LIBS grader_core)
skinning_test(test_grader_class LIBS nlohmann_json::nlohmann_json DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>")
skinning_test(test_child_process LIBS grader_core)
skinning_test(test_shader_cache LIBS grader_core)
skinning_test(test_sandbox LIBS grader_core DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>")
skinning_test(test_grader_cli LIBS nlohmann_json::nlohmann_json DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>")
# Serial: they kill, stop and impersonate the image service that the other tests' gradings use.
skinning_test(test_image_service SERIAL LIBS grader_core
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" IMAGE_SERVICE_PROGRAM="$<TARGET_FILE:grader_image_service>")
