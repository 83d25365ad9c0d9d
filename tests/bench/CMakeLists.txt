# Google Benchmark programs (not run by ctest; see each file's header for the command).
find_package(benchmark REQUIRED)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE omni3d_sim benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
