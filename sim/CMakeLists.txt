# omni3d_sim: the Embree ray tracer, scenes, ground truth, POV-Ray export (issue 3, 4).
# Only this library includes Embree (privately).
omni3d_library(omni3d_sim
  SOURCES src/design.cpp src/scene_io.cpp src/obj_loader.cpp src/texture.cpp src/tracer.cpp
          src/render.cpp src/render_cache.cpp src/reflected_rays.cpp src/finish.cpp src/degrade.cpp src/trajectory.cpp src/truth.cpp src/sequence.cpp
          src/pov_geometry.cpp src/povray_runner.cpp src/pov_export.cpp src/renderer_agreement.cpp
          src/wide_angle_lens.cpp
  DEPS omni3d_model omni3d_io opencv_core
  PRIVATE_DEPS embree opencv_imgproc opencv_imgcodecs Threads::Threads nlohmann_json::nlohmann_json)
# The batch loop of ReflectedRays vectorises only when sqrt need not set errno and selects may
# evaluate both sides; it has an AVX2 clone, kept bit-identical to the baseline one by no FMA
# contraction. None of these options changes a computed value (no fast-math).
# texture.cpp's batch loops likewise (AVX-512 and AVX2 clones), tracer.cpp's packet filling,
# render.cpp's box filter.
set_source_files_properties(src/reflected_rays.cpp src/texture.cpp src/tracer.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
if(OMNI3D_TSAN)
  # No clones under ThreadSanitizer, which breaks their load-time resolver (src/target_clones.h).
  set_property(SOURCE src/reflected_rays.cpp src/texture.cpp src/tracer.cpp src/render.cpp
    APPEND PROPERTY COMPILE_DEFINITIONS OMNI3D_TSAN)
endif()
