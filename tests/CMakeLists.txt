find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# One test program per file; LIBS are what it links besides GoogleTest, DEFINITIONS extra
# preprocessor definitions (such as the path of a program the test runs).
function(skinning_test name)
  cmake_parse_arguments(ARG "" "" "LIBS;DEFINITIONS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}" ${ARG_DEFINITIONS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

skinning_test(test_bone_pose LIBS skinning_core)
skinning_test(test_reference_stages LIBS reference_stages skinning_gl)
skinning_test(test_reference_skinning LIBS reference_stages skinning_gl)
set(program_paths REFERENCE_PROGRAM="$<TARGET_FILE:skinning_reference>" STUDENT_PROGRAM="$<TARGET_FILE:skinning_student>")
skinning_test(test_headless_render LIBS skinning_gl DEFINITIONS ${program_paths})
skinning_test(test_window LIBS skinning_gl DEFINITIONS ${program_paths})
skinning_test(test_loader LIBS skinning_core GTest::gmock)
skinning_test(test_human_assets LIBS make_human_lib skinning_core)
skinning_test(test_reports LIBS grader_report GTest::gmock nlohmann_json::nlohmann_json)
skinning_test(test_grader_mutants LIBS nlohmann_json::nlohmann_json DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>")
