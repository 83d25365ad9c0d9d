# omni3d_image: the raw catadioptric image itself: the mirror's border circle (paper Fig 3) and
# the grey-level normalisation every detector starts from.
omni3d_library(omni3d_image
  SOURCES src/mirror_circle.cpp
  DEPS Eigen3::Eigen opencv_core
  PRIVATE_DEPS opencv_imgproc)
