find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per file; `libs` are what it links besides GoogleTest.
function(skinning_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

