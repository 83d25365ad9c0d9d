# The program that the sequence tests start, kill and starve (fork + exec: no inherited threads).
add_executable(sequence_writer_child sequence_writer_child.cpp)
target_link_libraries(sequence_writer_child PRIVATE omni3d_io)

omni3d_test(io_tests
  SOURCES output_path_test.cpp staging_dir_test.cpp config_test.cpp config_threads_test.cpp limits_test.cpp
          image_io_test.cpp json_file_test.cpp error_test.cpp enum_names_test.cpp
          sequence_test.cpp frame_source_test.cpp parallel_test.cpp progress_test.cpp
          png_decode_test.cpp renamed_test.cpp
  DEPS omni3d_io opencv_imgcodecs opencv_imgproc ZLIB::ZLIB)
add_dependencies(io_tests sequence_writer_child)
target_compile_definitions(io_tests
  PRIVATE OMNI3D_SEQUENCE_WRITER_CHILD="$<TARGET_FILE:sequence_writer_child>")
