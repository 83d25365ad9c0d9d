# The layering of docs/ARCHITECTURE.md, checked: includes and CMake link dependencies of every
# library and of the command line against the graph that the document's table states.
# targets.txt: every library and executable outside tests/, `target: LINK_LIBRARIES`.
function(omni3d_collect_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|EXECUTABLE)$")
      get_target_property(links ${target} LINK_LIBRARIES)
      if(NOT links)
        set(links "")
      endif()
      string(APPEND ${out} "${target}: ${links}\n")
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    if(NOT subdir MATCHES "^${CMAKE_SOURCE_DIR}/tests(/|$)")
      omni3d_collect_targets(${subdir} ${out})
    endif()
  endforeach()
  set(${out} "${${out}}" PARENT_SCOPE)
endfunction()

set(omni3d_targets "")
omni3d_collect_targets(${CMAKE_SOURCE_DIR} omni3d_targets)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${omni3d_targets}")

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)
add_test(NAME architecture.layers
         COMMAND ${Python3_EXECUTABLE} ${check} --root ${CMAKE_SOURCE_DIR}
                 --doc ${CMAKE_SOURCE_DIR}/docs/ARCHITECTURE.md
                 --targets ${CMAKE_CURRENT_BINARY_DIR}/targets.txt)
# The check itself: on a small tree whose library includes one it may not, links one it may not
# and, doing no file I/O, includes <fstream>, it must name all three and fail.
add_test(NAME architecture.layers_catches_violations
         COMMAND ${Python3_EXECUTABLE} ${check} --root ${CMAKE_CURRENT_SOURCE_DIR}/violations
                 --doc ${CMAKE_CURRENT_SOURCE_DIR}/violations/ARCHITECTURE.md
                 --targets ${CMAKE_CURRENT_SOURCE_DIR}/violations/targets.txt)
set_tests_properties(architecture.layers_catches_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "low/src/low.cpp:[0-9]+: low includes <embree3/rtcore.h>; only high may include embree3/.*low/src/low.cpp:[0-9]+: low includes <omni3d/high/high.h>, but low may include only: nothing.*low/src/low.cpp:[0-9]+: low includes <fstream>, which reads or writes files.*low/CMakeLists.txt: omni3d_low links omni3d_high, but low may not include high")
