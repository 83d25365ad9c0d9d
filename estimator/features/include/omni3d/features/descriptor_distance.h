#pragma once
// Every Euclidean distance between two sets of SIFT descriptors as OpenCV 4.6 gives them (whole
// numbers 0..255 stored as floats, at most 128 of them), from |a|^2 + |b|^2 - 2 a.b: each product
// and partial sum is a whole number below 2^24, exact in float in any order, so every kernel below
// gives cv::batchDistance's distances to the bit. The kernel is chosen at run time from the CPU's
// instructions (AVX-512 VNNI's byte products, AVX-512F, AVX2 with FMA, or the portable Eigen
// product, the reference every kernel is tested against). What a user sees (issue 28): the
// facade's SLAM, 61 frames at 1024^2, `omni3d slam SEQ --out D --quiet`, 12.2 s of CPU (user +
// sys) with the best kernel against 14.5 s with best_distance_kernel() made to return kPortable
// (the same trajectory.tum and map.ply bytes): about 19 % more frames/s on two cores.
//
//   if (whole_byte_descriptors(q) && whole_byte_descriptors(t)) {
//     cv::Mat d = whole_byte_distances(q, t);  // d.at<float>(i, j) = |q.row(i) - t.row(j)|
//   }
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace omni3d {

// kAvx512Vnni: the dot products from byte products in 32-bit whole numbers (as exact).
enum class DistanceKernel { kPortable, kAvx2, kAvx512, kAvx512Vnni };
std::string to_string(DistanceKernel kernel);  // "portable", "avx2", "avx512", "avx512vnni"

// The kernels this CPU runs, the portable one first.
std::vector<DistanceKernel> available_distance_kernels();
// The fastest of them (the last).
DistanceKernel best_distance_kernel();
// std::invalid_argument naming `who` unless `kernel` is one of them (the functions below call it:
// an instruction the CPU lacks would end the process).
void check_distance_kernel(DistanceKernel kernel, const std::string& who);

// Whether `d` is CV_32F, at most 128 columns, every value a whole number in 0..255 (checked with
// `kernel`'s instructions).
bool whole_byte_descriptors(const cv::Mat& d, DistanceKernel kernel = best_distance_kernel());

// query.rows x train.rows CV_32F distances; both whole_byte_descriptors(), of one length (not
// checked here).
cv::Mat whole_byte_distances(const cv::Mat& query, const cv::Mat& train,
                             DistanceKernel kernel = best_distance_kernel());

}  // namespace omni3d
