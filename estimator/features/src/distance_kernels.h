#pragma once
// The SIMD distance kernels behind whole_byte_distances (descriptor_distance.h), in a TU of their
// own with no Eigen in it: each function carries its own target attribute, so that nothing
// inline is compiled for two instruction sets.
#include <cstddef>
#include <cstdint>

namespace omni3d::distance_kernels {

// Train descriptors go in blocks of kLanes, element-interleaved: element k of the block's lane l
// (train row block * kLanes + l) is at packed_train[(block * cols + k) * kLanes + l]; the rows past
// the last are zeros, up to a whole number of kBlockMultiple blocks.
constexpr int kLanes = 16;
constexpr int kBlockMultiple = 2;

struct Problem {
  const float* query = nullptr;  // query_rows rows of cols floats, query_step apart
  std::size_t query_step = 0;
  const float* query_norms = nullptr;  // |q|^2 of each query row
  int query_rows = 0;
  const float* packed_train = nullptr;  // as above
  const float* train_norms = nullptr;   // |t|^2 of each train row, zeros to the packing's end
  int train_rows = 0;
  int cols = 0;
  float* out = nullptr;  // query_rows rows of train_rows distances, out_step floats apart
  std::size_t out_step = 0;
};

// The same for AVX-512 VNNI's byte products (vpdpbusd: unsigned bytes times signed bytes, four
// to a 32-bit lane): q.t = t.(q - 128) + 128 sum(t), every term a whole number, so the same dots.
// Train rows as bytes in blocks of kLanes, four elements (a quad) to a lane: quad kk of the block's
// lane l at packed_train[((block * quads + kk) * kLanes + l) * 4], zeros past the last row and
// element, whole kBlockMultiple blocks.
struct ByteProblem {
  const std::int32_t* query_quads = nullptr;  // query_rows x quads: (q - 128) as 4 signed bytes
  const float* query_norms = nullptr;
  int query_rows = 0;
  const std::uint8_t* packed_train = nullptr;
  const std::int32_t* train_offsets = nullptr;  // 128 sum(t) of each train row, zeros to the end
  const float* train_norms = nullptr;           // as in Problem
  int train_rows = 0;
  int quads = 0;  // elements / 4, rounded up
  float* out = nullptr;
  std::size_t out_step = 0;
};

// out(i, j) = sqrt(max(|q_i|^2 + |t_j|^2 - 2 q_i.t_j, 0)), the dot products in float.
void distances_avx2(const Problem& p);             // needs AVX2 and FMA
void distances_avx512(const Problem& p);           // needs AVX-512F
void distances_avx512_vnni(const ByteProblem& p);  // needs AVX-512F and AVX-512 VNNI

// row[j] = |(normal[0] x[j] + normal[1] y[j]) + normal[2] z[j]| <= max_abs, j < n, in doubles
// rounded as written (no fused multiply-add): the bits of the portable loop.
void plane_band_avx512(const double normal[3], const double* x, const double* y, const double* z,
                       int n, double max_abs, unsigned char* row);  // needs AVX-512F and BMI2

// Whether every one of `cols` values is a whole number in 0..255 (NaN is not).
bool whole_bytes_avx2(const float* row, int cols);    // needs AVX2
bool whole_bytes_avx512(const float* row, int cols);  // needs AVX-512F

}  // namespace omni3d::distance_kernels
