# A project of its own that uses an installed omni3d: find_package, a namespaced target, and the
# unified model's projection (tests/install builds and runs it against a fresh install tree).
cmake_minimum_required(VERSION 3.25)
project(omni3d_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(omni3d 0.1 REQUIRED)
add_executable(project_point project_point.cpp)
target_link_libraries(project_point PRIVATE omni3d::model)
