# omni3d_io: the only library that includes yaml-cpp, OpenImageIO and libdeflate (plain PNGs'
# pixel data, src/png_decode.h).
omni3d_library(omni3d_io
  SOURCES src/error.cpp src/config.cpp src/atomic_file.cpp src/output_path.cpp src/image_io.cpp
          src/sequence.cpp src/frame_source.cpp src/limits.cpp src/yaml_structure.cpp
          src/parallel.cpp src/progress.cpp src/json_file.cpp src/png_decode.cpp
          src/enum_names.cpp src/renamed.cpp
  DEPS opencv_core nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp OpenImageIO::OpenImageIO PkgConfig::LIBDEFLATE opencv_imgcodecs)
