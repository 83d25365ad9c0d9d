# End-to-end: real scenario files through the real command line, with their checks.
# omni3d_scenario_test(NAME SCENARIO [TIMEOUT s]): `omni3d run SCENARIO --check` must exit 0.
function(omni3d_scenario_test name scenario)
  cmake_parse_arguments(ARG "" "TIMEOUT" "" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME e2e.${name}
           COMMAND omni3d run ${CMAKE_SOURCE_DIR}/${scenario}
                   --out ${CMAKE_BINARY_DIR}/e2e_out/${name} --check --threads 1)
  set_tests_properties(e2e.${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
endfunction()

omni3d_scenario_test(mirror_fidelity scenarios/model/mirror_fidelity.yaml)
# Tables 1-2 on 30 rendered 1024 x 1024 views: the calibration gate of issue 5.
omni3d_scenario_test(table1_calibration scenarios/paper/table1_calibration.yaml TIMEOUT 1200)
# Table 4 on seven rendered 1024 x 1024 positions along the rail (five boards detected in each),
# with the exact-projection stages of the same file.
omni3d_scenario_test(table4_rail scenarios/paper/table4_rail.yaml TIMEOUT 300)
# Table 3 on six rendered 1024 x 1024 pairs (issue 6): baseline norm error <= 0.01 %.
omni3d_scenario_test(table3_relpose_render scenarios/paper/table3_relpose_render.yaml TIMEOUT 600)
# Table 5's pipeline on a rendered pair at 2 x 2 samples (detection of five grids, triangulation),
# and the figure itself at 8 x 8 samples: below the paper on every grid (issue 6).
omni3d_scenario_test(table5_grids_detection scenarios/paper/table5_grids_detection.yaml TIMEOUT 300)
omni3d_scenario_test(table5_triangulation_render scenarios/paper/table5_triangulation_render.yaml TIMEOUT 600)
# Design sweeps (baseline, resolution, mirror): the runner's sweep on a real stage, with checks.
omni3d_scenario_test(triangulation_designs scenarios/design/triangulation_designs.yaml)
# Section 5.4's SLAM on a 6 m, 512 x 512 rendered drive along the building front (issue 10).
omni3d_scenario_test(slam_facade_small scenarios/paper/slam_facade_small.yaml TIMEOUT 300)
