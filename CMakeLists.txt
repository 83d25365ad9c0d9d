cmake_minimum_required(VERSION 3.25)
project(omni3d VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OMNI3D_WERROR "Treat compiler warnings as errors (CI sets this)" OFF)
option(OMNI3D_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMNI3D_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(OMNI3D_SANITIZE "Build with ASan and UBSan (scripts/sanitize.sh)" OFF)
option(OMNI3D_FUZZ "Also build the libFuzzer executable, with clang (scripts/fuzz.sh)" OFF)
option(OMNI3D_TSAN "Build with ThreadSanitizer (scripts/tsan.sh)" OFF)
# scripts/build.sh main turns it on for a fresh build/: 8 sources a compiler run, so the headers
# they share (Eigen, OpenCV, Ceres, json) are parsed once a batch. Same results.
option(OMNI3D_UNITY "Compile the libraries and the omni3d command line as unity files" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Every dependency comes from Debian 12's packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d features2d ccalib videoio)
find_package(Ceres 2.1 REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # no CMake config before 1.15

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
# GCC 12 at -O3 reports false -Wrestrict warnings inside std::string concatenation
# (GCC bug 105329, fixed in GCC 13); it says nothing about our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(OMNI3D_WERROR)
  add_compile_options(-Werror)
endif()
include(cmake/sanitizers.cmake)

include(cmake/omni3dInstall.cmake)
# Where executables find omni3d_io's OpenImageIO module (io/CMakeLists.txt): the build tree's
# lib/, and installed, the library folder beside their bin/.
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# omni3d_library(NAME SOURCES... DEPS...): one library per folder, public headers in include/.
function(omni3d_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${OMNI3D_UNITY})
  omni3d_install_library(${name})
endfunction()

add_subdirectory(io)
add_subdirectory(capture)
add_subdirectory(estimator)
add_subdirectory(camera_files)
add_subdirectory(sim)
add_subdirectory(reports)
add_subdirectory(calib_report)
add_subdirectory(pipelines)
add_subdirectory(runner)
add_subdirectory(apps)
# Files that repeat a name of another file of their library in an anonymous namespace (a helper
# function, a struct) stay out of the unity files. (Files with their own compile options, as
# sim's vectorised ones, are left out by CMake.)
foreach(entry IN ITEMS
        "omni3d_calib;estimator/calib/src/physical_calibration.cpp"
        "omni3d_geometry;estimator/geometry/src/triangulation.cpp"
        "omni3d_calib_report;calib_report/src/rig_stage.cpp"
        "omni3d_runner;runner/src/stages/calibration.cpp"
        "omni3d_runner;runner/src/stages/mirror_fidelity.cpp"
        "omni3d_runner;runner/src/stages/physical_calibration.cpp"
        "omni3d_runner;runner/src/stages/design_tolerances.cpp"
        "omni3d_runner;runner/src/stages/physical_slam.cpp")
  list(GET entry 0 target)
  list(GET entry 1 file)
  set_source_files_properties(${file} TARGET_DIRECTORY ${target}
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endforeach()
omni3d_install_package()

if(OMNI3D_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # omni3d_test(NAME SOURCES... DEPS...): a GoogleTest binary registered with ctest.
  function(omni3d_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
    target_compile_definitions(${name} PRIVATE OMNI3D_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               OMNI3D_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    set_property(GLOBAL APPEND PROPERTY OMNI3D_TEST_TARGETS ${name})
  endfunction()
  add_subdirectory(tests)
endif()
if(OMNI3D_FUZZ AND NOT OMNI3D_BUILD_TESTS)
  add_subdirectory(tests/fuzz)  # the fuzz build: the fuzzing executable and what it links
endif()
