#include "omni3d/features/descriptor_distance.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include <Eigen/Core>

#include "distance_kernels.h"
#include "omni3d/io/enum_names.h"

namespace omni3d {
namespace {

namespace dk = distance_kernels;

// The product in Eigen (as compiled for the library's baseline instructions).
cv::Mat portable_distances(const cv::Mat& query, const cv::Mat& train) {
  using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Map = Eigen::Map<const Rows, 0, Eigen::OuterStride<>>;
  const Map q(query.ptr<float>(), query.rows, query.cols,
              Eigen::OuterStride<>(static_cast<Eigen::Index>(query.step1())));
  const Map t(train.ptr<float>(), train.rows, train.cols,
              Eigen::OuterStride<>(static_cast<Eigen::Index>(train.step1())));
  Rows dot = q * t.transpose();
  const Eigen::VectorXf q2 = q.rowwise().squaredNorm(), t2 = t.rowwise().squaredNorm();
  cv::Mat all(query.rows, train.rows, CV_32F);
  for (int i = 0; i < query.rows; ++i) {
    float* row = all.ptr<float>(i);
    for (int j = 0; j < train.rows; ++j) {
      row[j] = std::sqrt(std::max(q2[i] + t2[j] - 2.0f * dot(i, j), 0.0f));
    }
  }
  return all;
}

bool portable_whole_bytes(const float* row, int cols) {
  for (int c = 0; c < cols; ++c) {
    if (!(row[c] >= 0.0f && row[c] <= 255.0f && row[c] == std::floor(row[c]))) return false;
  }
  return true;
}

float squared_norm(const float* row, int cols) {
  float s = 0.0f;
  for (int c = 0; c < cols; ++c) s += row[c] * row[c];
  return s;
}

std::vector<float> squared_norms(const cv::Mat& d, std::size_t padded_rows) {
  std::vector<float> norms(padded_rows, 0.0f);
  for (int r = 0; r < d.rows; ++r) norms[r] = squared_norm(d.ptr<float>(r), d.cols);
  return norms;
}

// Train rows padded to dk's packing (distance_kernels.h).
std::size_t padded_rows(int rows) {
  constexpr int kRows = dk::kLanes * dk::kBlockMultiple;
  return static_cast<std::size_t>((rows + kRows - 1) / kRows * kRows);
}

// The train descriptors in dk's blocks, zero-padded.
std::vector<float> packed_blocks(const cv::Mat& train) {
  const std::size_t blocks = padded_rows(train.rows) / dk::kLanes;
  std::vector<float> packed(blocks * train.cols * dk::kLanes, 0.0f);
  for (int r = 0; r < train.rows; ++r) {
    const float* row = train.ptr<float>(r);
    float* lane = packed.data() +
                  static_cast<std::size_t>(r / dk::kLanes) * train.cols * dk::kLanes +
                  r % dk::kLanes;
    for (int c = 0; c < train.cols; ++c) lane[c * dk::kLanes] = row[c];
  }
  return packed;
}

cv::Mat simd_distances(const cv::Mat& query, const cv::Mat& train, DistanceKernel kernel) {
  cv::Mat all(query.rows, train.rows, CV_32F);
  if (all.empty()) return all;
  const std::vector<float> packed = packed_blocks(train);
  const std::vector<float> q2 = squared_norms(query, query.rows);
  const std::vector<float> t2 = squared_norms(train, padded_rows(train.rows));
  dk::Problem p;
  p.query = query.ptr<float>();
  p.query_step = query.step1();
  p.query_norms = q2.data();
  p.query_rows = query.rows;
  p.packed_train = packed.data();
  p.train_norms = t2.data();
  p.train_rows = train.rows;
  p.cols = train.cols;
  p.out = all.ptr<float>();
  p.out_step = all.step1();
  if (kernel == DistanceKernel::kAvx512) {
    dk::distances_avx512(p);
  } else {
    dk::distances_avx2(p);
  }
  return all;
}

// The train descriptors as dk's byte quads (distance_kernels.h), and 128 sum(t) of each.
std::vector<std::uint8_t> packed_byte_blocks(const cv::Mat& train, int quads,
                                             std::vector<std::int32_t>& offsets) {
  const std::size_t padded = padded_rows(train.rows);
  std::vector<std::uint8_t> packed(padded * quads * 4, 0);
  offsets.assign(padded, 0);
  for (int r = 0; r < train.rows; ++r) {
    const float* row = train.ptr<float>(r);
    std::uint8_t* lane =
        packed.data() +
        (static_cast<std::size_t>(r / dk::kLanes) * quads * dk::kLanes + r % dk::kLanes) * 4;
    for (int c = 0; c < train.cols; ++c) {
      const auto value = static_cast<std::uint8_t>(row[c]);
      lane[(c / 4) * dk::kLanes * 4 + c % 4] = value;
      offsets[r] += 128 * value;
    }
  }
  return packed;
}

// The query descriptors less 128 as signed bytes, four to an int32 (zeros past the last).
std::vector<std::int32_t> query_byte_quads(const cv::Mat& query, int quads) {
  std::vector<std::int32_t> out(static_cast<std::size_t>(query.rows) * quads, 0);
  for (int r = 0; r < query.rows; ++r) {
    const float* row = query.ptr<float>(r);
    auto* bytes = reinterpret_cast<std::int8_t*>(out.data() + static_cast<std::size_t>(r) * quads);
    for (int c = 0; c < query.cols; ++c) {
      bytes[c] = static_cast<std::int8_t>(static_cast<int>(row[c]) - 128);
    }
  }
  return out;
}

cv::Mat byte_distances(const cv::Mat& query, const cv::Mat& train) {
  cv::Mat all(query.rows, train.rows, CV_32F);
  if (all.empty()) return all;
  const int quads = (train.cols + 3) / 4;
  std::vector<std::int32_t> offsets;
  const std::vector<std::uint8_t> packed = packed_byte_blocks(train, quads, offsets);
  const std::vector<std::int32_t> q = query_byte_quads(query, quads);
  const std::vector<float> q2 = squared_norms(query, query.rows);
  const std::vector<float> t2 = squared_norms(train, padded_rows(train.rows));
  dk::ByteProblem p;
  p.query_quads = q.data();
  p.query_norms = q2.data();
  p.query_rows = query.rows;
  p.packed_train = packed.data();
  p.train_offsets = offsets.data();
  p.train_norms = t2.data();
  p.train_rows = train.rows;
  p.quads = quads;
  p.out = all.ptr<float>();
  p.out_step = all.step1();
  dk::distances_avx512_vnni(p);
  return all;
}

std::vector<DistanceKernel> detect_kernels() {
  std::vector<DistanceKernel> kernels{DistanceKernel::kPortable};
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    kernels.push_back(DistanceKernel::kAvx2);
  }
  // (BMI2 for the epipolar band's bytes, distance_kernels.h; every AVX-512 CPU has it.)
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("bmi2")) {
    kernels.push_back(DistanceKernel::kAvx512);
    if (__builtin_cpu_supports("avx512vnni")) kernels.push_back(DistanceKernel::kAvx512Vnni);
  }
  return kernels;
}

// The kernels this CPU runs, found once.
const std::vector<DistanceKernel>& cpu_kernels() {
  static const std::vector<DistanceKernel> kernels = detect_kernels();
  return kernels;
}

}  // namespace

std::string to_string(DistanceKernel kernel) {
  static const EnumNames<DistanceKernel> names{{DistanceKernel::kPortable, "portable"},
                                               {DistanceKernel::kAvx2, "avx2"},
                                               {DistanceKernel::kAvx512, "avx512"},
                                               {DistanceKernel::kAvx512Vnni, "avx512vnni"}};
  return names.name(kernel);
}

std::vector<DistanceKernel> available_distance_kernels() { return cpu_kernels(); }

void check_distance_kernel(DistanceKernel kernel, const std::string& who) {
  const std::vector<DistanceKernel>& kernels = cpu_kernels();
  if (std::find(kernels.begin(), kernels.end(), kernel) == kernels.end()) {
    throw std::invalid_argument(who + ": this CPU lacks the " + to_string(kernel) +
                                " distance kernel");
  }
}

DistanceKernel best_distance_kernel() {
  static const DistanceKernel best = cpu_kernels().back();
  return best;
}

bool whole_byte_descriptors(const cv::Mat& d, DistanceKernel kernel) {
  check_distance_kernel(kernel, "whole_byte_descriptors");
  if (d.type() != CV_32F || d.cols > 128) return false;
  for (int r = 0; r < d.rows; ++r) {
    const float* row = d.ptr<float>(r);
    const bool whole = kernel == DistanceKernel::kAvx512 || kernel == DistanceKernel::kAvx512Vnni
                           ? dk::whole_bytes_avx512(row, d.cols)
                       : kernel == DistanceKernel::kAvx2 ? dk::whole_bytes_avx2(row, d.cols)
                                                         : portable_whole_bytes(row, d.cols);
    if (!whole) return false;
  }
  return true;
}

cv::Mat whole_byte_distances(const cv::Mat& query, const cv::Mat& train, DistanceKernel kernel) {
  check_distance_kernel(kernel, "whole_byte_distances");
  switch (kernel) {
    case DistanceKernel::kPortable:
      return portable_distances(query, train);
    case DistanceKernel::kAvx512Vnni:
      return byte_distances(query, train);
    default:
      return simd_distances(query, train, kernel);
  }
}

}  // namespace omni3d
