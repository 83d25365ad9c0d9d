# End-to-end: real scenario files through the real command line, with their checks.
# omni3d_scenario_test(NAME SCENARIO [TIMEOUT s] [BASELINE]): `omni3d run SCENARIO --check` must
# exit 0; with BASELINE also against its stored baseline in tests/baselines/ (the CI gate: a
# metric worse than its baseline by more than the scenario's tolerance fails). The gate runs the
# paper scenarios' fast variants: exact projections, 2 x 2 samples, the fast Table 1. Their reports are
# the fixture e2e_reports, which the browser test loads (tests/reports).
set(OMNI3D_BASELINES ${CMAKE_SOURCE_DIR}/tests/baselines)
function(omni3d_scenario_test name scenario)
  cmake_parse_arguments(ARG "BASELINE" "TIMEOUT" "" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(gate)
  if(ARG_BASELINE)
    set(gate --baseline ${OMNI3D_BASELINES})
  endif()
  add_test(NAME e2e.${name}
           COMMAND omni3d run ${CMAKE_SOURCE_DIR}/${scenario}
                   --out ${CMAKE_BINARY_DIR}/e2e_out/${name} --check --threads 1 ${gate})
  set_tests_properties(e2e.${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} FIXTURES_SETUP e2e_reports)
endfunction()

omni3d_scenario_test(mirror_fidelity scenarios/model/mirror_fidelity.yaml)
# Issue 25: the physical (non-central) calibration beside the unified one, three placements.
omni3d_scenario_test(physical_calibration_small scenarios/model/physical_calibration_small.yaml)
# ... and Table 5's triangulation with both models (issue 25 part 3), three placements.
omni3d_scenario_test(physical_triangulation_small scenarios/model/physical_triangulation_small.yaml)
# ... and the SLAM's ATE with both models on a rendered drive (issue 25 part 3), one placement.
omni3d_scenario_test(physical_slam_small scenarios/model/physical_slam_small.yaml)
# Tables 1-2 on 30 rendered 1024 x 1024 views: the calibration gate of issue 5.
omni3d_scenario_test(table1_calibration scenarios/paper/table1_calibration.yaml TIMEOUT 1200)
# Table 4 on seven rendered 1024 x 1024 positions along the rail (five boards detected in each),
# with the exact-projection stages of the same file.
omni3d_scenario_test(table4_rail scenarios/paper/table4_rail.yaml TIMEOUT 300 BASELINE)
# Table 3 on six rendered 1024 x 1024 pairs (issue 6): baseline norm error <= 0.01 %.
omni3d_scenario_test(table3_relpose_render scenarios/paper/table3_relpose_render.yaml TIMEOUT 600)
# Table 5's pipeline on a rendered pair at 2 x 2 samples (detection of five grids, triangulation),
# and the figure itself at 8 x 8 samples: below the paper on every grid (issue 6).
omni3d_scenario_test(table5_grids_detection scenarios/paper/table5_grids_detection.yaml TIMEOUT 300 BASELINE)
omni3d_scenario_test(table5_triangulation_render scenarios/paper/table5_triangulation_render.yaml TIMEOUT 600)
# Design sweeps (baseline, resolution, mirror): the runner's sweep on a real stage, with checks.
omni3d_scenario_test(triangulation_designs scenarios/design/triangulation_designs.yaml)
# Table 1 on degraded renders (defocus 1.5 px, noise, 8 bits, JPEG 85), 8 + 3 views at 2 x 2
# samples (the full one: scenarios/paper/table1_degraded.yaml), and corner refinement against
# truth on three hard points of the degradation sweep (scenarios/corners/degradation_sweep.yaml).
omni3d_scenario_test(table1_degraded_small scenarios/corners/table1_degraded_small.yaml TIMEOUT 600)
omni3d_scenario_test(corner_sweep_small scenarios/corners/corner_sweep_small.yaml TIMEOUT 300)
# The design study: 24 designs (baseline x mirror x resolution x noise) and a target.
omni3d_scenario_test(design_study scenarios/design/design_study.yaml)
# The paper scenarios on exact projections (seconds), gated too.
omni3d_scenario_test(table3_relpose scenarios/paper/table3_relpose.yaml BASELINE)
omni3d_scenario_test(table5_triangulation scenarios/paper/table5_triangulation.yaml BASELINE)
# The gate's fast calibration, and a deliberate regression: with the gnomonic corner refinement
# switched off it must fail (status 4) on a metric worse than its baseline, the message naming
# the metric, the baseline and the tolerance, although every absolute threshold still holds.
omni3d_scenario_test(table1_calibration_fast scenarios/paper/fast/table1_calibration_fast.yaml
                     TIMEOUT 600 BASELINE)
set(regression_out ${CMAKE_BINARY_DIR}/e2e_regression/raw_corners)
add_test(NAME e2e.gate_fails_without_corner_refinement
         COMMAND sh -c "rm -rf '${regression_out}'; \"$0\" run \"$1\" --out '${regression_out}' --check --threads 1 --baseline '${OMNI3D_BASELINES}' --set calibration.corner_refinement=raw; echo \"exit status $?\"; cat '${regression_out}/table1_calibration_fast/junit.xml'"
                 $<TARGET_FILE:omni3d> ${CMAKE_SOURCE_DIR}/scenarios/paper/fast/table1_calibration_fast.yaml)
set_tests_properties(e2e.gate_fails_without_corner_refinement PROPERTIES TIMEOUT 600
  PASS_REGULAR_EXPRESSION "exit status 4.*calibration.table1.mean_px = [0-9.e-]+ meets max 0.05; worse than its baseline [0-9.e-]+ by [0-9.e-]+, more than the tolerance [0-9.e-]+ \\(relative 0.25")
# Section 5.4's SLAM on a 6 m, 512 x 512 rendered drive along the building front (issue 10).
omni3d_scenario_test(slam_facade_small scenarios/paper/slam_facade_small.yaml TIMEOUT 300)
# Issue 23: the SLAM with the wheel odometry as motion prior over harder drives (3 m steps with
# heavy noise, an exposure change, little texture), never worse than the odometry; the full sweep
# is scenarios/slam/robustness.yaml.
omni3d_scenario_test(slam_robustness_small scenarios/slam/robustness_small.yaml TIMEOUT 300)
# Issue 24: `omni3d eval` on that run's truth and SLAM trajectory gives the scenario's ATE, drift
# and RPE, and numpy's APE and RPE from the same files; its report (with figures) is one of those
# the browser test loads.
set_tests_properties(e2e.slam_facade_small PROPERTIES
                     FIXTURES_SETUP "e2e_reports;e2e_slam_facade_small")
add_test(NAME e2e.eval_slam_facade_small
         COMMAND ${OMNI3D_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/eval_matches_scenario.py
                 $<TARGET_FILE:omni3d> ${CMAKE_BINARY_DIR}/e2e_out/slam_facade_small/slam_facade_small
                 ${CMAKE_BINARY_DIR}/e2e_out/eval_slam_facade_small)
set_tests_properties(e2e.eval_slam_facade_small PROPERTIES TIMEOUT 120
                     FIXTURES_REQUIRED e2e_slam_facade_small FIXTURES_SETUP e2e_reports)
# Issue 13: the fast design study as a Slurm job array + merge on a private single-node Slurm,
# compared byte for byte with the local run; skipped where slurmctld/slurmd cannot start. Label
# `slurm` (ctest -LE slurm leaves it out).
add_test(NAME e2e.slurm_sweep
         COMMAND ${CMAKE_SOURCE_DIR}/tests/e2e/slurm_sweep_test.sh $<TARGET_FILE:omni3d>
                 ${CMAKE_SOURCE_DIR}/scenarios/design/fast/design_study_fast.yaml)
set_tests_properties(e2e.slurm_sweep PROPERTIES TIMEOUT 120 LABELS slurm SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
# Table 3 on six rendered pairs with boards whose cols + rows is even (issue 12): the corner order
# of each pair decided by the pairs' agreement; baseline error <= 0.01 % as with odd boards.
omni3d_scenario_test(table3_relpose_render_8x6 scenarios/paper/table3_relpose_render_8x6.yaml TIMEOUT 300)
omni3d_scenario_test(table3_relpose_render_9x7 scenarios/paper/table3_relpose_render_9x7.yaml TIMEOUT 300)
# Several scenarios into one --out (as scripts/reproduce.sh runs scenarios/paper): the front page
# index.html, which the browser tests load (fixture paper_index, tests/reports).
add_test(NAME e2e.paper_index
         COMMAND omni3d run ${CMAKE_SOURCE_DIR}/scenarios/paper/table3_relpose.yaml
                 ${CMAKE_SOURCE_DIR}/scenarios/paper/table5_triangulation.yaml
                 --out ${CMAKE_BINARY_DIR}/e2e_out/paper_index --check --threads 1)
set_tests_properties(e2e.paper_index PROPERTIES TIMEOUT 300
                     FIXTURES_SETUP "e2e_reports;paper_index")
