# omni3d_features: the SLAM front end (paper section 4.1): features in the mirror disc, lifted to
# bearings; stereo matches low <-> high on the sphere (eq 16); temporal matches with the ratio
# test and a mutual check.
omni3d_library(omni3d_features
  SOURCES src/features.cpp src/sift.cpp src/stereo_matching.cpp src/temporal_matching.cpp
          src/stereo_front_end.cpp src/descriptor_distance.cpp src/distance_kernels.cpp
  DEPS omni3d_geometry omni3d_model omni3d_io opencv_core opencv_features2d Threads::Threads
  PRIVATE_DEPS omni3d_image opencv_imgproc)
