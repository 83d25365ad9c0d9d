# omni3d as a library: `cmake --install` into a fresh tree, and a separate project built against it.
add_test(NAME install.consumer_project
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set_tests_properties(install.consumer_project PROPERTIES TIMEOUT 300)
