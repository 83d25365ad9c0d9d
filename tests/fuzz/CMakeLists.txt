# Fuzzing every loader of user files (README.md here). The targets are one table
# (fuzz_targets.cpp). With OMNI3D_FUZZ (clang) omni3d_fuzz is the libFuzzer executable; with the
# tests, omni3d_fuzz_replay runs each target once on every file of its seed corpus and of its
# regression inputs (fuzz.replay.TARGET in ctest).
set(OMNI3D_FUZZ_TARGETS
    scenario scene design trajectory calibration opencv_omnidir kalibr corners stereo_calib image
    sequence_index trajectory_file odometry baseline variant_result)

add_library(omni3d_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(omni3d_fuzz_targets PUBLIC
  omni3d_runner omni3d_pipelines omni3d_sim omni3d_slam omni3d_stereo omni3d_calib omni3d_camera_files omni3d_eval omni3d_io)

if(OMNI3D_FUZZ)
  add_executable(omni3d_fuzz fuzz_main.cpp)
  target_link_libraries(omni3d_fuzz PRIVATE omni3d_fuzz_targets)
  target_link_options(omni3d_fuzz PRIVATE -fsanitize=fuzzer)
endif()
if(OMNI3D_BUILD_TESTS)
  add_executable(omni3d_fuzz_replay replay_main.cpp)
  target_link_libraries(omni3d_fuzz_replay PRIVATE omni3d_fuzz_targets)
  set_property(GLOBAL APPEND PROPERTY OMNI3D_TEST_TARGETS omni3d_fuzz_replay)
  foreach(target ${OMNI3D_FUZZ_TARGETS})
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
      list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
    endif()
    add_test(NAME fuzz.replay.${target} COMMAND omni3d_fuzz_replay ${target} ${inputs})
    set_tests_properties(fuzz.replay.${target} PROPERTIES TIMEOUT 120)
    # pending/TARGET: inputs that still crash or hang on main, waiting for a fix that another
    # branch is making (README.md lists them); disabled until they move to corpus/.
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pending/${target})
      add_test(NAME fuzz.pending.${target}
               COMMAND omni3d_fuzz_replay ${target} ${CMAKE_CURRENT_SOURCE_DIR}/pending/${target})
      set_tests_properties(fuzz.pending.${target} PROPERTIES TIMEOUT 60 DISABLED TRUE)
    endif()
  endforeach()
endif()
