#pragma once
// Realistic image degradations of a rendered sensor image, each off by default (a default
// Degradation leaves the image's bytes unchanged). Applied by finish_image (render.h) in the order
// light meets them:
//   1. defocus: a Gaussian or disc (pill-box) PSF whose size varies with the distance from the
//      image centre, as a mirror's does (its virtual image of the scene is curved, so one focus
//      setting cannot hold it all): size(rho) = centre + (edge - centre) * rho^2;
//      with chromatic aberration (Chromatic below), per colour channel, then read as grey;
//   2. vignetting: cos^4 fall-off, 1 / (1 + k rho^2)^2 with k such that it is 1 - vignetting at
//      rho = 1;
//   (then SensorNoise: read and shot noise, render.h)
//   3. gain, then clamping to [0, 1];
//   4. gamma encoding: value^(1 / gamma);
//   5. quantisation to `quantize_bits` bits;
//   6. a JPEG (MJPEG frame) round trip at `jpeg_quality` (implies 8 bits).
// rho is the distance from the image centre ((w - 1) / 2, (h - 1) / 2) divided by min(w, h) / 2
// (for the shipped sensor the mirror's rim is at rho = 0.96).
// Motion blur over an exposure time is in render_sequence (it needs the trajectory): MotionBlur.
//
//   RenderOptions options;
//   options.degradation.defocus = {DefocusPsf::kGaussian, 1.0, 2.0};  // sigma 1 -> 2 px
//   options.degradation.jpeg_quality = 85;
#include <string>

#include <opencv2/core.hpp>

#include "omni3d/io/enum_names.h"

namespace omni3d::sim {

enum class DefocusPsf {
  kGaussian,  // size = sigma, pixels
  kDisc,      // size = radius of the blur circle (circle of confusion), pixels; anti-aliased
};
const EnumNames<DefocusPsf>& defocus_psf_names();  // "gaussian", "disc"

// Chromatic aberration of a colour camera whose image is read as grey: the scene is grey, so
// each of R, G, B sees the same image through its own optics, and the grey value is the luma
// 0.299 R + 0.587 G + 0.114 B (OpenCV's cvtColor, which a user's detector applies).
//   lateral: red is magnified about the image centre so that a point at rho = 1 moves outward by
//            lateral_px, blue shrunk by the same (a lens's transverse colour: linear in rho);
//   axial:   red's and blue's defocus PSF sizes are green's plus axial_px (longitudinal colour:
//            one focus setting cannot hold all three).
struct Chromatic {
  double lateral_px = 0.0;  // in [0, 10]
  double axial_px = 0.0;    // in [0, 10]
  bool enabled() const { return lateral_px > 0 || axial_px > 0; }
};

struct Defocus {
  DefocusPsf psf = DefocusPsf::kGaussian;
  double centre_px = 0.0;  // PSF size at the image centre (0 and edge_px 0: off)
  double edge_px = 0.0;    // PSF size at rho = 1 (equal to centre_px: uniform)
  bool enabled() const { return centre_px > 0 || edge_px > 0; }
};

// The rig moves during the exposure: each image is the mean of `samples` renders at poses spread
// uniformly over [t - exposure / 2, t + exposure / 2] around the frame's time t, interpolated
// along the trajectory (linear in translation, slerp in rotation; extrapolated at its ends).
struct MotionBlur {
  double exposure_s = 0.0;  // 0: off
  int samples = 5;          // renders per image (>= 2 when on)
  bool enabled() const { return exposure_s > 0; }
};

struct Degradation {
  Defocus defocus;
  Chromatic chromatic;
  double vignetting = 0.0;  // fraction of light lost at rho = 1, in [0, 1)
  double gain = 1.0;        // multiplies the signal after noise, before clamping (> 0)
  // An exposure change between frames (render_sequence): frame i's gain is gain * (1 + this)^(1/2)
  // for odd i and gain / (1 + this)^(1/2) for even i, so consecutive frames differ by 1 + this.
  double frame_gain_change = 0.0;  // in [0, 10]
  double gamma = 1.0;              // encoded = value^(1 / gamma) (> 0; 2.2 as sRGB-like cameras)
  int quantize_bits = 0;           // 0: keep the file's depth; 1-16: rounded to 2^bits - 1 levels
  int jpeg_quality = 0;            // 0: off; 1-100: JPEG round trip at this quality (8-bit values)
  MotionBlur motion;

  std::string invalid_reason() const;
  double gain_of_frame(std::size_t i) const;
};

// Steps 1-2 on a CV_32F image in place.
void apply_optics(const Degradation& degradation, cv::Mat* value);
// Steps 4-6 on a CV_32F image with values in [0, 1], in place.
void apply_encoding(const Degradation& degradation, cv::Mat* value);

// The normalised radius rho of pixel (x, y) in an image of `size` (definition above).
double normalised_radius(int x, int y, cv::Size size);

}  // namespace omni3d::sim
