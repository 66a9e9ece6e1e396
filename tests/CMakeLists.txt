find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GoogleTest)

# One test program per file; LIBS are what it links besides GoogleTest, DEFINITIONS extra
# preprocessor definitions (such as the path of a program the test runs). SERIAL: its tests run
# with no other test beside them (they stop or take over something every grading uses).
# FIXTURES: ctest fixtures its tests need (golden: the golden data of public mode, below).
# SETS_UP FIXTURE FILTER: the tests that match the gtest filter FILTER set up the ctest fixture FIXTURE
# (what they leave behind, another test needs).
# A program that links a library of the project runs the project's code in its own process: its
# tests get the label in-process, and the sanitizer build (preset asan) runs those. A program that
# links none only starts the project's programs (the grader, on submissions): those are tested in
# the plain build, where a grading takes 1 s instead of 13, and the sanitizer build leaves them out.
function(skinning_test name)
  cmake_parse_arguments(ARG "SERIAL" "" "LIBS;DEFINITIONS;FIXTURES;SETS_UP" ${ARGN})
  set(labels runs-programs)
  foreach(lib IN LISTS ARG_LIBS)
    if(TARGET ${lib} AND NOT lib MATCHES "::")
      set(labels in-process)
    endif()
  endforeach()
  if(SKINNING_SANITIZE AND labels STREQUAL "runs-programs")
    return() # not run there: not built there
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}" ${ARG_DEFINITIONS})
  # The reports in English whatever the developer's locale (a Russian LANG gives Russian reports,
  # which the tests that read English diagnoses would not recognise); InRussian asks for --lang ru.
  set(properties RUN_SERIAL ${ARG_SERIAL} ENVIRONMENT LC_ALL=C.UTF-8 LABELS ${labels})
  if(ARG_FIXTURES)
    list(APPEND properties FIXTURES_REQUIRED "${ARG_FIXTURES}")
  endif()
  if(ARG_SETS_UP)
    list(GET ARG_SETS_UP 0 fixture)
    list(GET ARG_SETS_UP 1 filter)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
      PROPERTIES ${properties} FIXTURES_SETUP ${fixture})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${filter}" PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  endif()
endfunction()

# Programs only (the grader, the compiler): the plain build runs them (see skinning_test).
if(NOT SKINNING_SANITIZE)
  # The golden data of public mode (grade --write-golden), where the recipe's grader finds it: the
  # tests that grade as the student kit does (grade --public) need it.
  add_test(NAME golden_data COMMAND grade --write-golden ${CMAKE_BINARY_DIR}/golden/public.golden)
  set_tests_properties(golden_data PROPERTIES FIXTURES_SETUP golden LABELS runs-programs)
endif()

skinning_test(test_bone_pose LIBS skinning_core)
skinning_test(test_reference_stages LIBS reference_stages skinning_gl)
skinning_test(test_reference_skinning LIBS reference_stages skinning_gl)
set(program_paths REFERENCE_PROGRAM="$<TARGET_FILE:skinning_reference>" STUDENT_PROGRAM="$<TARGET_FILE:skinning_student>")
skinning_test(test_headless_render LIBS skinning_gl
  DEFINITIONS ${program_paths} SLIDE_FIGURES_PROGRAM="$<TARGET_FILE:slide_figures>")
add_dependencies(test_headless_render slide_figures) # a tool the default build leaves out
skinning_test(test_window LIBS skinning_gl DEFINITIONS ${program_paths})
# The student kit (scripts/make-kit.sh) exported from this build, checked for the solution, unpacked
# and built from scratch; then every command of its README and of the handout, student/README.md
# (and README.ru.md), and a grading of the skeleton and of the reference's files (minutes). The
# plain build only. It leaves the built kit in ${CMAKE_BINARY_DIR}/student-kit (fixture student_kit).
if(NOT SKINNING_SANITIZE)
  add_test(NAME student_kit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kit/test_kit.sh
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  # Not alone: its build and gradings leave a core free much of the time, which the other tests fill
  # (its limits are CPU time, which the load does not change). The longest test, and the first of
  # the chain student_kit, student_kit_corpus that bounds the whole run: started first, and counted
  # as the two processors its build runs on, so that fewer tests crowd it.
  set_tests_properties(student_kit PROPERTIES TIMEOUT 3600 COST 10000 PROCESSORS 2 LABELS "handout;kit"
    ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2;LC_ALL=C.UTF-8" FIXTURES_SETUP student_kit)
  # The kit's grader on the project's corpus (every mutant, correct variant, written-apart submission
  # and the skeleton), as classes, against the reports this build's grader gave the same cases in
  # test_grader_mutants (fixture corpus): it has only the mistake models' answers, not their code,
  # and must grade alike (minutes; started as soon as it can: it waits for both fixtures).
  add_test(NAME student_kit_corpus COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kit/test_kit_corpus.sh
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(student_kit_corpus PROPERTIES TIMEOUT 1800 COST 5000 LABELS "handout;kit"
    ENVIRONMENT "LC_ALL=C.UTF-8" FIXTURES_REQUIRED "student_kit;corpus")
  # The workflow a course runs on GitHub's macOS and Windows runners (ci/github/window-program.yml),
  # read as GitHub reads it; and the check refuses a copy that builds on Linux instead.
  add_test(NAME window_program_workflow COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/kit/check_ci_files.py
    window-workflow ${PROJECT_SOURCE_DIR}/ci/github/window-program.yml)
  add_test(NAME window_program_workflow_refuses_a_linux_runner COMMAND bash -c
    "sed s/macos-latest/ubuntu-latest/ \"$1\" >\"$2\" && ! python3 \"$3\" window-workflow \"$2\""
    workflow ${PROJECT_SOURCE_DIR}/ci/github/window-program.yml ${CMAKE_CURRENT_BINARY_DIR}/linux-runner.yml
    ${CMAKE_CURRENT_SOURCE_DIR}/kit/check_ci_files.py)
  set_tests_properties(window_program_workflow window_program_workflow_refuses_a_linux_runner PROPERTIES
    LABELS kit)
  # The preset window-only from scratch: configures without the headless libraries, builds the
  # window program alone, and that program runs and refuses what it cannot do (about a minute).
  add_test(NAME window_only_build COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_only_build.sh
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/window_only_test)
  set_tests_properties(window_only_build PROPERTIES TIMEOUT 900 COST 100 LABELS kit
    ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2;LC_ALL=C.UTF-8")
endif()
if(NOT SKINNING_SANITIZE)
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
endif()
skinning_test(test_loader LIBS skinning_core GTest::gmock)
skinning_test(test_human_assets LIBS make_human_lib skinning_core)
skinning_test(test_reports LIBS grader_report GTest::gmock nlohmann_json::nlohmann_json)
skinning_test(test_messages LIBS grader_messages)
skinning_test(test_layers)
skinning_test(test_platform_results LIBS grader_report nlohmann_json::nlohmann_json)
# SANITIZED_BUILD: the second model's gradings are left out under the sanitizers (see the test).
# CORPUS_REPORTS: where the gradings of the corpus on the first model keep their report.json for the
# test student_kit_corpus (below): those tests set up its fixture corpus.
skinning_test(test_grader_mutants LIBS nlohmann_json::nlohmann_json FIXTURES golden
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" SANITIZED_BUILD=$<BOOL:${SKINNING_SANITIZE}>
    CORPUS_REPORTS="${CMAKE_BINARY_DIR}/corpus-reports"
  SETS_UP corpus "Submissions/Mutant.*:Submissions/CorrectVariant.*:Submissions/WrittenApart.*:Skeleton.*")
# One submission graded in the test's own process (the checks under the sanitizers too).
skinning_test(test_grading_in_process LIBS grader_grading nlohmann_json::nlohmann_json
  DEFINITIONS GRADER_RECIPE="${CMAKE_BINARY_DIR}/grader_recipe.txt" GRADER_CACHE_DIR="${CMAKE_BINARY_DIR}/grader-cache")
skinning_test(test_grader_config LIBS grader_core)
skinning_test(test_golden_data LIBS grader_core)
skinning_test(test_grader_timing LIBS grader_core)
# grade --watch with files saved as editors save them (a minute: several gradings).
skinning_test(test_watch DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>"
  GRADER_CACHE_DIR="${CMAKE_BINARY_DIR}/grader-cache")
# The similarity check of a class with the real tester (similarity-tester), in the test's own process.
skinning_test(test_similarity LIBS grader_core grader_report nlohmann_json::nlohmann_json)
# Stage 6 (bonus): its cases graded as classes, on both models, in both languages, in public mode.
skinning_test(test_stage6 LIBS nlohmann_json::nlohmann_json FIXTURES golden
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" GOLDEN_FILE="${CMAKE_BINARY_DIR}/golden/public.golden")
skinning_test(test_grader_class LIBS nlohmann_json::nlohmann_json PkgConfig::ARCHIVE
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" SANITIZED_BUILD=$<BOOL:${SKINNING_SANITIZE}>)
skinning_test(test_intake LIBS grader_core PkgConfig::ARCHIVE)
skinning_test(test_build_stages LIBS grader_core DEFINITIONS GRADER_RECIPE="${CMAKE_BINARY_DIR}/grader_recipe.txt")
skinning_test(test_child_process LIBS grader_core)
# Whose fault a child's failure is (checks/context.hpp): real runs of the runner.
skinning_test(test_fault_blame LIBS grader_core DEFINITIONS GRADER_RECIPE="${CMAKE_BINARY_DIR}/grader_recipe.txt")
skinning_test(test_html_report LIBS grader_report nlohmann_json::nlohmann_json
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" BUILD_DIR="${CMAKE_BINARY_DIR}"
  SANITIZED_BUILD=$<BOOL:${SKINNING_SANITIZE}>)
skinning_test(test_shader_cache LIBS grader_core)
skinning_test(test_sandbox LIBS grader_core DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>")
skinning_test(test_grader_cli LIBS nlohmann_json::nlohmann_json FIXTURES golden
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" GOLDEN_FILE="${CMAKE_BINARY_DIR}/golden/public.golden")
# Serial: they kill, stop and impersonate the image service that the other tests' gradings use.
skinning_test(test_image_service SERIAL LIBS grader_core
  DEFINITIONS GRADE_PROGRAM="$<TARGET_FILE:grade>" IMAGE_SERVICE_PROGRAM="$<TARGET_FILE:grader_image_service>")

if(TARGET test_grader_mutants)
  # A submission that writes the public checks' answers into its code (tests/tools/make_hardcoded.cpp),
  # made from the golden data by the test HardCoded: the hidden checks must catch it.
  add_executable(make_hardcoded tools/make_hardcoded.cpp)
  target_link_libraries(make_hardcoded PRIVATE grader_core reference_stages)
  target_compile_definitions(test_grader_mutants PRIVATE MAKE_HARDCODED_PROGRAM="$<TARGET_FILE:make_hardcoded>"
    GOLDEN_FILE="${CMAKE_BINARY_DIR}/golden/public.golden")
  add_dependencies(test_grader_mutants make_hardcoded)
endif()

# Grading as root with the project, its build, the submission, --out and TMPDIR in folders no other
# user may enter (0700): the reports of a grading elsewhere, and with bubblewrap off one message at
# the start. Skipped (77) when not root or when unshare --mount is not permitted. The plain build
# only: it runs the grade program, whose sandbox test_sandbox tests in-process under the sanitizers.
if(NOT SKINNING_SANITIZE)
  add_test(NAME grade_in_private_folders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/grade_in_private_folders.sh
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(grade_in_private_folders PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS runs-programs
    ENVIRONMENT LC_ALL=C.UTF-8)
endif()

# The window program and the kit on other systems (tests/portability/), each a script taking the
# project and a work folder (build/<test>): minutes each, so behind the label portability, which the
# default test preset leaves out (ctest --preset portability runs them). Plain build only.
#   windows_cross_build  the window program cross-compiled with MinGW-w64 against GLFW built from
#                        Debian's source package, run under Wine on Xvfb, its window captured and
#                        checked (about 2 minutes, more with the first install of its packages);
#   devcontainer_root    the dev container's steps (.devcontainer/) in a fresh Debian 12 root
#                        (debootstrap, entered with bubblewrap): install, build, grade the skeleton
#                        and the reference, the headless pictures. Needs root (else it skips) and
#                        Debian's mirror; about 400 MB downloaded the first time (kept in its work
#                        folder's cache), about 8 minutes.
function(portability_test name script timeout)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/portability/${script}
    ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/${name})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${timeout} LABELS portability
    ENVIRONMENT "SKINNING_KIT_BUILD=${CMAKE_BINARY_DIR};CMAKE_BUILD_PARALLEL_LEVEL=2;LC_ALL=C.UTF-8")
endfunction()
if(NOT SKINNING_SANITIZE)
  portability_test(windows_cross_build windows_cross.sh 1800)
  portability_test(devcontainer_root devcontainer_root.sh 3600)
endif()

# The importer of rigged characters (tools/model_import): its bridge on a 90-joint rig built by the test.
if(TARGET model_import)
  skinning_test(test_import_rig LIBS model_import)
  # The FBX and Collada reader: a character written by assimp's exporters and read back.
  skinning_test(test_read_assimp LIBS model_import)
  add_executable(make_test_rig tools/make_test_rig.cpp)
  target_link_libraries(make_test_rig PRIVATE model_import)
  target_include_directories(make_test_rig PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  skinning_test(test_import_model LIBS model_import DEFINITIONS IMPORT_MODEL_PROGRAM="$<TARGET_FILE:import-model>")
  add_dependencies(test_import_model import-model)
  # make-kit.sh --model: a kit whose character is an imported one (the kit is not built).
  if(NOT SKINNING_SANITIZE)
    add_test(NAME kit_with_imported_character COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kit/test_kit_model.sh
      ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
    set_tests_properties(kit_with_imported_character PROPERTIES TIMEOUT 600 LABELS kit
      ENVIRONMENT "LC_ALL=C.UTF-8")
  endif()
  # The model exporter: the library in-process, the program export-gltf for its exit codes and messages.
  skinning_test(test_export_gltf LIBS model_import DEFINITIONS EXPORT_GLTF_PROGRAM="$<TARGET_FILE:export-gltf>")
  add_dependencies(test_export_gltf export-gltf)
endif()
