find_package(benchmark REQUIRED)

add_executable(bench_reference bench_reference.cpp)
target_link_libraries(bench_reference PRIVATE reference_stages skinning_gl benchmark::benchmark)
target_compile_definitions(bench_reference PRIVATE SKINNING_SOURCE_DIR="${SKINNING_SOURCE_DIR}")
