# End-to-end: real scenario files through the real command line, with their checks.
# omni3d_scenario_test(NAME SCENARIO): `omni3d run SCENARIO --check` must exit 0.
function(omni3d_scenario_test name scenario)
  add_test(NAME e2e.${name}
           COMMAND omni3d run ${CMAKE_SOURCE_DIR}/${scenario}
                   --out ${CMAKE_BINARY_DIR}/e2e_out/${name} --check --threads 1)
  set_tests_properties(e2e.${name} PROPERTIES TIMEOUT 300)
endfunction()

omni3d_scenario_test(mirror_fidelity scenarios/model/mirror_fidelity.yaml)
