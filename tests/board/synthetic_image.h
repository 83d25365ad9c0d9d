#pragma once
// A known-answer raw omnidirectional image of a checkerboard: every pixel is lifted through a
// unified model and intersected with the board plane (2x2 supersampling). Dark outside the
// mirror's rim and on the camera's own reflection at the centre; a textured background.
// Degradations (blur, uneven light, vignetting, noise) are separate steps.
#include <opencv2/imgproc.hpp>
#include <random>

#include "omni3d/board/board.h"
#include "omni3d/model/rigid3.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d::testing {

// The sim's pattern: the square at the first inner corner's upper left is dark; a one-square
// white margin.
inline double board_reflectance(const BoardSpec& board, double x, double y) {
  const double fx = std::floor(x / board.square_m) + 1, fy = std::floor(y / board.square_m) + 1;
  if (fx < -1 || fy < -1 || fx > board.cols + 1 || fy > board.rows + 1) return -1;  // off board
  if (fx < 0 || fy < 0 || fx > board.cols || fy > board.rows) return 0.95;          // margin
  return (static_cast<long>(fx + fy) % 2 == 0) ? 0.05 : 0.95;
}

// Radiance seen along a ray: the board where the ray meets it, else a smooth background; -1 off
// the mirror (beyond the rim or on the camera's own reflection).
inline double radiance(const BoardSpec& board, const Rigid3d& sensor_from_board,
                       const Eigen::Vector3d& ray, double rim_zs, bool* on_board) {
  *on_board = false;
  if (ray.z() < rim_zs || ray.z() > 0.93) return -1;
  const Eigen::Vector3d normal = sensor_from_board.rotation * Eigen::Vector3d::UnitZ();
  const double lambda = normal.dot(sensor_from_board.translation) / normal.dot(ray);
  if (lambda > 0) {
    const Eigen::Vector3d on = sensor_from_board.inverse() * (lambda * ray);
    const double r = board_reflectance(board, on.x(), on.y());
    if (r >= 0) {
      *on_board = true;
      return r;
    }
  }
  return 0.35 + 0.15 * std::sin(7 * std::atan2(ray.y(), ray.x())) * std::cos(9 * ray.z());
}

// 1 sample per pixel off the board, 8x8 on it (and next to it), so corners are exact to ~0.01 px.
inline cv::Mat render_board_image(const UnifiedCamera<double>& camera, const BoardSpec& board,
                                  const Rigid3d& sensor_from_board, int size, double rim_zs) {
  cv::Mat image(size, size, CV_32F, cv::Scalar(0));
  cv::Mat board_mask(size, size, CV_8U, cv::Scalar(0));
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      Eigen::Vector3d ray;
      bool on_board = false;
      if (!camera.lift(Eigen::Vector2d(u, v), &ray)) continue;
      image.at<float>(v, u) = static_cast<float>(
          std::max(0.0, radiance(board, sensor_from_board, ray, rim_zs, &on_board)));
      board_mask.at<uchar>(v, u) = on_board ? 255 : 0;
    }
  }
  cv::dilate(board_mask, board_mask, cv::Mat(), cv::Point(-1, -1), 2);
  constexpr int kSub = 8;
  for (int v = 0; v < size; ++v) {
    for (int u = 0; u < size; ++u) {
      if (!board_mask.at<uchar>(v, u)) continue;
      double sum = 0;
      for (int s = 0; s < kSub * kSub; ++s) {
        const Eigen::Vector2d px(u - 0.5 + (s % kSub + 0.5) / kSub,
                                 v - 0.5 + (s / kSub + 0.5) / kSub);
        Eigen::Vector3d ray;
        bool on_board = false;
        if (camera.lift(px, &ray)) {
          sum += std::max(0.0, radiance(board, sensor_from_board, ray, rim_zs, &on_board));
        }
      }
      image.at<float>(v, u) = static_cast<float>(sum / (kSub * kSub));
    }
  }
  return image;
}

// Blur, a light gradient across the image times vignetting, and Gaussian noise.
inline cv::Mat degrade(const cv::Mat& image, double blur_sigma, double noise_sigma, unsigned seed) {
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(0, 0), blur_sigma);
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, static_cast<float>(noise_sigma));
  const double c = (image.cols - 1) / 2.0;
  for (int v = 0; v < out.rows; ++v) {
    for (int u = 0; u < out.cols; ++u) {
      const double r2 = ((u - c) * (u - c) + (v - c) * (v - c)) / (c * c);
      const double light = (0.4 + 0.6 * u / out.cols) * (1 - 0.4 * r2);
      float& p = out.at<float>(v, u);
      p = std::clamp(static_cast<float>(p * light) + noise(rng), 0.0f, 1.0f);
    }
  }
  return out;
}

}  // namespace omni3d::testing
