# omni3d_io: the only library that includes yaml-cpp, OpenImageIO and libdeflate (plain PNGs'
# pixel data, src/png_decode.h). OpenImageIO is called through the module omni3d_oiio
# (libomni3d_oiio.so, src/oiio_codec.h says why), which omni3d_io loads when a process first
# needs it: a process that never does starts without OpenImageIO's 261 shared libraries.
omni3d_library(omni3d_io
  SOURCES src/error.cpp src/config.cpp src/atomic_file.cpp src/output_path.cpp src/image_io.cpp
          src/oiio_module.cpp src/sequence.cpp src/frame_source.cpp src/limits.cpp
          src/yaml_structure.cpp src/parallel.cpp src/progress.cpp src/json_file.cpp
          src/png_decode.cpp src/enum_names.cpp src/renamed.cpp
  DEPS opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})
set_source_files_properties(src/oiio_module.cpp PROPERTIES COMPILE_DEFINITIONS
                            OMNI3D_INSTALL_LIBDIR="${CMAKE_INSTALL_FULL_LIBDIR}")

# The module: in the build tree's lib/ (every executable's build RUNPATH, CMakeLists.txt), and
# installed beside the static libraries (the installed executables' RUNPATH is $ORIGIN/../lib).
add_library(omni3d_oiio MODULE src/oiio_codec.cpp)
target_link_libraries(omni3d_oiio PRIVATE OpenImageIO::OpenImageIO opencv_core)
set_target_properties(omni3d_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
                                             PREFIX lib OUTPUT_NAME omni3d_oiio)
add_dependencies(omni3d_io omni3d_oiio)
install(TARGETS omni3d_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
