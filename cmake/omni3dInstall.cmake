# `cmake --install` of omni3d as a library: headers, the static libraries and omni3dConfig.cmake
# with namespaced targets (omni3d::model, omni3d::calib, omni3d::geometry, ...), so that another
# project does
#
#   find_package(omni3d REQUIRED)
#   target_link_libraries(app PRIVATE omni3d::model)
#
# tests/install builds such a project (tests/install/consumer) against an installed tree.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# omni3d_<x> is installed and exported as omni3d::<x>; the same name works inside this build.
function(omni3d_install_library name)
  string(REGEX REPLACE "^omni3d_" "" short ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
  add_library(omni3d::${short} ALIAS ${name})
  install(TARGETS ${name} EXPORT omni3dTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# After every library and the command line exist: the export set, the config and its version.
function(omni3d_install_package)
  set(dir ${CMAKE_INSTALL_LIBDIR}/cmake/omni3d)
  install(EXPORT omni3dTargets NAMESPACE omni3d:: DESTINATION ${dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/omni3dConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/omni3dConfig.cmake INSTALL_DESTINATION ${dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/omni3dConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/omni3dConfig.cmake
                ${PROJECT_BINARY_DIR}/omni3dConfigVersion.cmake DESTINATION ${dir})
  if(TARGET omni3d)
    install(TARGETS omni3d RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    # What `omni3d run` resolves scenarios' relative paths against (apps/cmd_run.cpp).
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/scenes
                      ${PROJECT_SOURCE_DIR}/designs DESTINATION ${CMAKE_INSTALL_DATADIR}/omni3d)
  endif()
endfunction()
