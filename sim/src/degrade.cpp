// Image degradations (degrade.h): defocus, chromatic aberration, vignetting, gamma, quantisation,
// JPEG.
#include "omni3d/sim/degrade.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace omni3d::sim {

std::string Degradation::invalid_reason() const {
  if (!(defocus.centre_px >= 0 && defocus.edge_px >= 0 && defocus.centre_px <= 20 &&
        defocus.edge_px <= 20)) {
    return "defocus sizes must be in [0, 20] px";
  }
  if (!(chromatic.lateral_px >= 0 && chromatic.lateral_px <= 10 && chromatic.axial_px >= 0 &&
        chromatic.axial_px <= 10)) {
    return "chromatic lateral_px and axial_px must be in [0, 10]";
  }
  if (!(vignetting >= 0 && vignetting < 1)) return "vignetting must be in [0, 1)";
  if (!(gain > 0 && gain <= 100)) return "gain must be in (0, 100]";
  if (!(frame_gain_change >= 0 && frame_gain_change <= 10)) {
    return "frame_gain_change must be in [0, 10]";
  }
  if (!(gamma > 0 && gamma <= 10)) return "gamma must be in (0, 10]";
  if (quantize_bits < 0 || quantize_bits > 16) return "quantize_bits must be in [0, 16]";
  if (jpeg_quality < 0 || jpeg_quality > 100) return "jpeg_quality must be in [0, 100]";
  if (!(motion.exposure_s >= 0)) return "motion blur exposure must be >= 0";
  if (motion.enabled() && (motion.samples < 2 || motion.samples > 64)) {
    return "motion blur samples must be in [2, 64]";
  }
  return "";
}

double Degradation::gain_of_frame(std::size_t i) const {
  const double half = std::sqrt(1.0 + frame_gain_change);
  return i % 2 ? gain * half : gain / half;
}

double normalised_radius(int x, int y, cv::Size size) {
  const double dx = x - (size.width - 1) / 2.0, dy = y - (size.height - 1) / 2.0;
  return std::hypot(dx, dy) / (std::min(size.width, size.height) / 2.0);
}

namespace {

// A disc of `radius` pixels, each kernel cell weighted by the fraction of it inside the disc
// (8 x 8 sub-samples), normalised to sum 1.
cv::Mat disc_kernel(double radius) {
  const int half = static_cast<int>(std::ceil(radius));
  cv::Mat kernel(2 * half + 1, 2 * half + 1, CV_32F);
  constexpr int kSub = 8;
  for (int y = -half; y <= half; ++y) {
    for (int x = -half; x <= half; ++x) {
      int inside = 0;
      for (int a = 0; a < kSub; ++a) {
        for (int b = 0; b < kSub; ++b) {
          const double sx = x - 0.5 + (a + 0.5) / kSub, sy = y - 0.5 + (b + 0.5) / kSub;
          inside += sx * sx + sy * sy <= radius * radius;
        }
      }
      kernel.at<float>(y + half, x + half) = static_cast<float>(inside);
    }
  }
  const double total = cv::sum(kernel)[0];
  if (total > 0) {
    kernel /= total;
  } else {
    kernel.at<float>(half, half) = 1.0f;  // a radius below the sub-sample spacing
  }
  return kernel;
}

cv::Mat blurred(const cv::Mat& value, DefocusPsf psf, double size) {
  if (size <= 0) return value.clone();
  cv::Mat out;
  if (psf == DefocusPsf::kGaussian) {
    cv::GaussianBlur(value, out, cv::Size(0, 0), size, size, cv::BORDER_REPLICATE);
  } else {
    cv::filter2D(value, out, CV_32F, disc_kernel(size), cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  }
  return out;
}

// The PSF size at each pixel varies smoothly, so the image is blurred at a few sizes (at most
// 0.25 px apart) and each pixel interpolates linearly between the two that bracket its size.
void apply_defocus(const Defocus& defocus, cv::Mat* value) {
  const cv::Size size = value->size();
  const auto psf_size = [&](double rho) {
    return std::max(0.0, defocus.centre_px + (defocus.edge_px - defocus.centre_px) * rho * rho);
  };
  const double rho_max = normalised_radius(0, 0, size);
  const double s0 = std::min(psf_size(0), psf_size(rho_max));
  const double s1 = std::max(psf_size(0), psf_size(rho_max));
  const int levels = std::clamp(static_cast<int>(std::ceil((s1 - s0) / 0.25)) + 1, 1, 64);
  if (levels == 1) {
    *value = blurred(*value, defocus.psf, s0);
    return;
  }
  const double step = (s1 - s0) / (levels - 1);
  std::vector<cv::Mat> level(levels);
  for (int i = 0; i < levels; ++i) level[i] = blurred(*value, defocus.psf, s0 + i * step);
  for (int y = 0; y < size.height; ++y) {
    float* out = value->ptr<float>(y);
    for (int x = 0; x < size.width; ++x) {
      const double at =
          std::clamp((psf_size(normalised_radius(x, y, size)) - s0) / step, 0.0, levels - 1.0);
      const int i = std::min(static_cast<int>(at), levels - 2);
      const double f = at - i;
      out[x] = static_cast<float>((1 - f) * level[i].ptr<float>(y)[x] +
                                  f * level[i + 1].ptr<float>(y)[x]);
    }
  }
}

// `value` magnified by `scale` about the image centre of normalised_radius (bicubic).
cv::Mat magnified(const cv::Mat& value, double scale) {
  const double cx = (value.cols - 1) / 2.0, cy = (value.rows - 1) / 2.0;
  const cv::Matx23d to_output(scale, 0, cx * (1 - scale), 0, scale, cy * (1 - scale));
  cv::Mat out;
  cv::warpAffine(value, out, to_output, value.size(), cv::INTER_CUBIC, cv::BORDER_REPLICATE);
  return out;
}

// Chromatic: red and blue through their own magnification and defocus, green through the
// defocus alone, mixed to luma.
void apply_chromatic(const Degradation& degradation, cv::Mat* value) {
  const double half_side = std::min(value->cols, value->rows) / 2.0;
  const double shift = degradation.chromatic.lateral_px / half_side;
  Defocus colour_defocus = degradation.defocus;
  colour_defocus.centre_px += degradation.chromatic.axial_px;
  colour_defocus.edge_px += degradation.chromatic.axial_px;
  const auto channel = [&](double scale, const Defocus& defocus) {
    cv::Mat c = scale == 1.0 ? value->clone() : magnified(*value, scale);
    if (defocus.enabled()) apply_defocus(defocus, &c);
    return c;
  };
  const cv::Mat red = channel(1.0 + shift, colour_defocus);
  const cv::Mat green = channel(1.0, degradation.defocus);
  const cv::Mat blue = channel(1.0 - shift, colour_defocus);
  *value = 0.299 * red + 0.587 * green + 0.114 * blue;
}

void apply_vignetting(double vignetting, cv::Mat* value) {
  const double k = 1.0 / std::sqrt(1.0 - vignetting) - 1.0;  // (1 + k)^-2 = 1 - vignetting
  for (int y = 0; y < value->rows; ++y) {
    float* row = value->ptr<float>(y);
    for (int x = 0; x < value->cols; ++x) {
      const double rho = normalised_radius(x, y, value->size());
      const double falloff = 1.0 + k * rho * rho;
      row[x] = static_cast<float>(row[x] / (falloff * falloff));
    }
  }
}

cv::Mat to_8bit(const cv::Mat& value) {
  cv::Mat bytes;
  value.convertTo(bytes, CV_8U, 255.0);  // rounds and saturates
  return bytes;
}

}  // namespace

void apply_optics(const Degradation& degradation, cv::Mat* value) {
  if (degradation.chromatic.enabled()) {
    apply_chromatic(degradation, value);
  } else if (degradation.defocus.enabled()) {
    apply_defocus(degradation.defocus, value);
  }
  if (degradation.vignetting > 0) apply_vignetting(degradation.vignetting, value);
}

void apply_encoding(const Degradation& degradation, cv::Mat* value) {
  if (degradation.gamma != 1.0) cv::pow(*value, 1.0 / degradation.gamma, *value);
  if (degradation.quantize_bits > 0 && degradation.jpeg_quality == 0) {
    const double levels = std::ldexp(1.0, degradation.quantize_bits) - 1;
    for (int y = 0; y < value->rows; ++y) {
      float* row = value->ptr<float>(y);
      for (int x = 0; x < value->cols; ++x) {
        row[x] = static_cast<float>(std::round(row[x] * levels) / levels);
      }
    }
  }
  if (degradation.jpeg_quality > 0) {
    std::vector<unsigned char> bytes;
    cv::imencode(".jpg", to_8bit(*value), bytes,
                 {cv::IMWRITE_JPEG_QUALITY, degradation.jpeg_quality});
    cv::imdecode(bytes, cv::IMREAD_GRAYSCALE).convertTo(*value, CV_32F, 1.0 / 255);
  }
}

const EnumNames<DefocusPsf>& defocus_psf_names() {
  static const EnumNames<DefocusPsf> names{{DefocusPsf::kGaussian, "gaussian"},
                                           {DefocusPsf::kDisc, "disc"}};
  return names;
}

}  // namespace omni3d::sim
