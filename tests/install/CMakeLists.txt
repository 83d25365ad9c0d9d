# omni3d as a library: `cmake --install` into a fresh tree, and a separate project built against it.
add_test(NAME install.consumer_project
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set_tests_properties(install.consumer_project PROPERTIES TIMEOUT 300)
# The command line from its install prefix alone: no source or build path in the binary; a
# scenario of <prefix>/share/omni3d runs with its figures (issue 28).
add_test(NAME install.runs_from_prefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_installed.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR})
set_tests_properties(install.runs_from_prefix PROPERTIES TIMEOUT 300)
