// Sensor effects after rendering: blur, optics (degrade.h), Gaussian read noise plus shot noise,
// gain, clamping, encoding (degrade.h). The noise of each pixel is a hash of (seed, pixel index),
// so it does not depend on threads or order.
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "omni3d/sim/render.h"
#include "omni3d/sim/texture.h"

namespace omni3d::sim {

namespace {

double standard_normal(std::uint64_t seed, std::int64_t index) {
  // Box-Muller on two hashed uniforms; u1 in (0, 1] keeps the log finite.
  const double u1 = 1.0 - hash_uniform(seed, index, 0);
  const double u2 = hash_uniform(seed, index, 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace

cv::Mat finish_image(const RenderedImage& image, const RenderOptions& options, std::uint64_t seed) {
  cv::Mat value = image.radiance.clone();
  const SensorNoise& noise = options.noise;
  if (noise.blur_sigma_px > 0) {
    cv::GaussianBlur(value, value, cv::Size(0, 0), noise.blur_sigma_px, noise.blur_sigma_px,
                     cv::BORDER_REPLICATE);
  }
  apply_optics(options.degradation, &value);
  const double gain = options.degradation.gain;
  const bool noisy = noise.read_sigma > 0 || noise.shot_scale > 0;
  for (int y = 0; y < value.rows; ++y) {
    float* row = value.ptr<float>(y);
    for (int x = 0; x < value.cols; ++x) {
      double v = std::max(0.0, static_cast<double>(row[x]));
      if (noisy) {
        const double sigma = std::sqrt(noise.read_sigma * noise.read_sigma + noise.shot_scale * v);
        v += sigma * standard_normal(seed, static_cast<std::int64_t>(y) * value.cols + x);
      }
      if (gain != 1.0) v *= gain;
      row[x] = static_cast<float>(std::clamp(v, 0.0, 1.0));
    }
  }
  apply_encoding(options.degradation, &value);
  return value;  // write_image quantises to 8/16 bit (rounding) or keeps floats for EXR
}

}  // namespace omni3d::sim
