#include "distance_kernels.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace omni3d::distance_kernels {
namespace {

// Train blocks per panel: 16 blocks of 16 descriptors of 128 (128 KiB as floats, 32 KiB as bytes)
// stay in L2 while every group of query rows passes over them.
constexpr int kPanelBlocks = 16;

// Pointers to query rows i .. i + R - 1; rows past the last repeat it (computed, never stored).
template <int R>
void query_rows(const Problem& p, int i, const float* (&rows)[R]) {
  for (int r = 0; r < R; ++r) rows[r] = p.query + std::min(i + r, p.query_rows - 1) * p.query_step;
}

// sqrt(max(|q|^2 + |t|^2 - 2 q.t, 0)), lane by lane.
__attribute__((target("avx2,fma"))) __m256 distance_avx2(__m256 q2, __m256 t2, __m256 dot) {
  const __m256 d2 = _mm256_sub_ps(_mm256_add_ps(q2, t2), _mm256_add_ps(dot, dot));
  return _mm256_sqrt_ps(_mm256_max_ps(d2, _mm256_setzero_ps()));
}

// (The masked forms with every lane set: GCC 12's unmasked ones pass _mm512_undefined_ps, which
// -Wmaybe-uninitialized rejects.)
__attribute__((target("avx512f"))) __m512 distance_avx512(__m512 q2, __m512 t2, __m512 dot) {
  const __m512 zero = _mm512_setzero_ps();
  const __m512 d2 = _mm512_sub_ps(_mm512_add_ps(q2, t2), _mm512_add_ps(dot, dot));
  return _mm512_mask_sqrt_ps(zero, 0xffff, _mm512_mask_max_ps(zero, 0xffff, d2, zero));
}

// One block of R query rows x 16 train rows, in 2 registers of 8 per query row.
template <int R>
__attribute__((target("avx2,fma"))) void block_avx2(const Problem& p, int i, int block) {
  const float* q[R];
  query_rows<R>(p, i, q);
  __m256 lo[R], hi[R];
  for (int r = 0; r < R; ++r) lo[r] = hi[r] = _mm256_setzero_ps();
  const float* t = p.packed_train + static_cast<std::size_t>(block) * p.cols * kLanes;
  for (int k = 0; k < p.cols; ++k, t += kLanes) {
    const __m256 t_lo = _mm256_loadu_ps(t), t_hi = _mm256_loadu_ps(t + 8);
    for (int r = 0; r < R; ++r) {
      const __m256 qk = _mm256_broadcast_ss(q[r] + k);
      lo[r] = _mm256_fmadd_ps(qk, t_lo, lo[r]);
      hi[r] = _mm256_fmadd_ps(qk, t_hi, hi[r]);
    }
  }
  const int first = block * kLanes, valid = std::min(kLanes, p.train_rows - first);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i keep_lo = _mm256_cmpgt_epi32(_mm256_set1_epi32(valid), lane);
  const __m256i keep_hi = _mm256_cmpgt_epi32(_mm256_set1_epi32(valid - 8), lane);
  const __m256 t2_lo = _mm256_loadu_ps(p.train_norms + first);
  const __m256 t2_hi = _mm256_loadu_ps(p.train_norms + first + 8);
  for (int r = 0; r < R && i + r < p.query_rows; ++r) {
    const __m256 q2 = _mm256_set1_ps(p.query_norms[i + r]);
    float* out = p.out + (i + r) * p.out_step + first;
    _mm256_maskstore_ps(out, keep_lo, distance_avx2(q2, t2_lo, lo[r]));
    _mm256_maskstore_ps(out + 8, keep_hi, distance_avx2(q2, t2_hi, hi[r]));
  }
}

// The lanes of the block starting at train row `first` that hold a train row.
__mmask16 valid_lanes(int train_rows, int first) {
  const int valid = std::clamp(train_rows - first, 0, kLanes);
  return static_cast<__mmask16>((1u << valid) - 1u);
}

// B blocks of R query rows x 16 train rows, one register per query row and block.
template <int R, int B>
__attribute__((target("avx512f"))) void blocks_avx512(const Problem& p, int i, int block) {
  const float* q[R];
  query_rows<R>(p, i, q);
  __m512 acc[R][B];
  for (int r = 0; r < R; ++r) {
    for (int b = 0; b < B; ++b) acc[r][b] = _mm512_setzero_ps();
  }
  const std::size_t block_size = static_cast<std::size_t>(p.cols) * kLanes;
  const float* t = p.packed_train + block * block_size;
  for (int k = 0; k < p.cols; ++k, t += kLanes) {
    __m512 tk[B];
    for (int b = 0; b < B; ++b) tk[b] = _mm512_loadu_ps(t + b * block_size);
    for (int r = 0; r < R; ++r) {
      const __m512 qk = _mm512_set1_ps(q[r][k]);
      for (int b = 0; b < B; ++b) acc[r][b] = _mm512_fmadd_ps(qk, tk[b], acc[r][b]);
    }
  }
  for (int b = 0; b < B; ++b) {
    const int first = (block + b) * kLanes;
    const __mmask16 keep = valid_lanes(p.train_rows, first);
    const __m512 t2 = _mm512_loadu_ps(p.train_norms + first);
    for (int r = 0; r < R && i + r < p.query_rows; ++r) {
      const __m512 q2 = _mm512_set1_ps(p.query_norms[i + r]);
      _mm512_mask_storeu_ps(p.out + (i + r) * p.out_step + first, keep,
                            distance_avx512(q2, t2, acc[r][b]));
    }
  }
}

// B blocks of R query rows x 16 train rows from byte products, one register per row and block.
template <int R, int B>
__attribute__((target("avx512f,avx512vnni"))) void byte_blocks_avx512(const ByteProblem& p, int i,
                                                                      int block) {
  const std::int32_t* q[R];
  for (int r = 0; r < R; ++r) q[r] = p.query_quads + std::min(i + r, p.query_rows - 1) * p.quads;
  __m512i acc[R][B];
  for (int r = 0; r < R; ++r) {
    for (int b = 0; b < B; ++b) acc[r][b] = _mm512_setzero_si512();
  }
  const std::size_t block_size = static_cast<std::size_t>(p.quads) * kLanes * 4;
  const std::uint8_t* t = p.packed_train + block * block_size;
  for (int kk = 0; kk < p.quads; ++kk, t += kLanes * 4) {
    __m512i tk[B];
    for (int b = 0; b < B; ++b) tk[b] = _mm512_loadu_si512(t + b * block_size);
    for (int r = 0; r < R; ++r) {
      const __m512i qk = _mm512_set1_epi32(q[r][kk]);
      for (int b = 0; b < B; ++b) acc[r][b] = _mm512_dpbusd_epi32(acc[r][b], tk[b], qk);
    }
  }
  const __m512 zero = _mm512_setzero_ps();
  for (int b = 0; b < B; ++b) {
    const int first = (block + b) * kLanes;
    const __mmask16 keep = valid_lanes(p.train_rows, first);
    const __m512 t2 = _mm512_loadu_ps(p.train_norms + first);
    const __m512i offset = _mm512_loadu_si512(p.train_offsets + first);
    for (int r = 0; r < R && i + r < p.query_rows; ++r) {
      const __m512 q2 = _mm512_set1_ps(p.query_norms[i + r]);
      const __m512 dot = _mm512_mask_cvtepi32_ps(zero, 0xffff, _mm512_add_epi32(acc[r][b], offset));
      _mm512_mask_storeu_ps(p.out + (i + r) * p.out_step + first, keep,
                            distance_avx512(q2, t2, dot));
    }
  }
}

// Whether every lane of v holds a whole number in 0..255 (ordered comparisons: NaN fails).
__attribute__((target("avx2"))) bool whole_byte_lanes_avx2(__m256 v) {
  const __m256 whole = _mm256_cmp_ps(v, _mm256_round_ps(v, _MM_FROUND_TO_ZERO), _CMP_EQ_OQ);
  const __m256 low = _mm256_cmp_ps(v, _mm256_setzero_ps(), _CMP_GE_OQ);
  const __m256 high = _mm256_cmp_ps(v, _mm256_set1_ps(255.0f), _CMP_LE_OQ);
  return _mm256_movemask_ps(_mm256_and_ps(whole, _mm256_and_ps(low, high))) == 0xff;
}

__attribute__((target("avx512f"))) bool whole_byte_lanes_avx512(__m512 v) {
  const __m512 truncated = _mm512_mask_roundscale_ps(v, 0xffff, v, _MM_FROUND_TO_ZERO);
  __mmask16 ok = _mm512_cmp_ps_mask(v, truncated, _CMP_EQ_OQ);
  ok = _mm512_mask_cmp_ps_mask(ok, v, _mm512_setzero_ps(), _CMP_GE_OQ);
  return _mm512_mask_cmp_ps_mask(ok, v, _mm512_set1_ps(255.0f), _CMP_LE_OQ) == 0xffff;
}

// Panels of train blocks, each swept by every group of R query rows, B blocks at a time.
template <int R, int B, typename Task, typename Blocks>
void sweep(const Task& p, Blocks blocks_at) {
  const int blocks = (p.train_rows + kLanes - 1) / kLanes;
  for (int b0 = 0; b0 < blocks; b0 += kPanelBlocks) {
    const int b1 = std::min(blocks, b0 + kPanelBlocks);
    for (int i = 0; i < p.query_rows; i += R) {
      for (int b = b0; b < b1; b += B) blocks_at(p, i, b);
    }
  }
}

}  // namespace

void distances_avx2(const Problem& p) { sweep<4, 1>(p, block_avx2<4>); }

// 6 x 32: 12 accumulators hide the FMA latency, 8 loads per 12 FMAs keep within the load ports.
void distances_avx512(const Problem& p) { sweep<6, 2>(p, blocks_avx512<6, 2>); }

void distances_avx512_vnni(const ByteProblem& p) { sweep<6, 2>(p, byte_blocks_avx512<6, 2>); }

// The values past the last are loaded as zeros, which pass.
__attribute__((target("avx2"))) bool whole_bytes_avx2(const float* row, int cols) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (int c = 0; c < cols; c += 8) {
    const __m256i load = _mm256_cmpgt_epi32(_mm256_set1_epi32(cols - c), lane);
    if (!whole_byte_lanes_avx2(_mm256_maskload_ps(row + c, load))) return false;
  }
  return true;
}

__attribute__((target("avx512f"))) bool whole_bytes_avx512(const float* row, int cols) {
  for (int c = 0; c < cols; c += 16) {
    const int left = cols - c;
    const auto load = static_cast<__mmask16>(left >= 16 ? 0xffffu : (1u << left) - 1u);
    if (!whole_byte_lanes_avx512(_mm512_maskz_loadu_ps(load, row + c))) return false;
  }
  return true;
}

// a * b and a + b rounded to nearest by the rounding forms of the intrinsics, which the compiler
// never fuses into a multiply-add (masked, every lane set: see distance_avx512).
constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
__attribute__((target("avx512f"))) __m512d mul_avx512(__m512d a, __m512d b) {
  return _mm512_mask_mul_round_pd(_mm512_setzero_pd(), 0xff, a, b, kNearest);
}
__attribute__((target("avx512f"))) __m512d add_avx512(__m512d a, __m512d b) {
  return _mm512_mask_add_round_pd(_mm512_setzero_pd(), 0xff, a, b, kNearest);
}

// The band's bits of 8 bearings (those of `load`) as 0 / 1 bytes.
__attribute__((target("avx512f,bmi2"))) std::uint64_t plane_band_bytes(
    __m512d nx, __m512d ny, __m512d nz, __m512d limit, const double* x, const double* y,
    const double* z, __mmask8 load) {
  const __m512d xy = add_avx512(mul_avx512(nx, _mm512_maskz_loadu_pd(load, x)),
                                mul_avx512(ny, _mm512_maskz_loadu_pd(load, y)));
  const __m512d d = add_avx512(xy, mul_avx512(nz, _mm512_maskz_loadu_pd(load, z)));
  const __mmask8 in = _mm512_mask_cmp_pd_mask(load, _mm512_abs_pd(d), limit, _CMP_LE_OQ);
  return _pdep_u64(in, 0x0101010101010101ull);  // bit k -> byte k
}

__attribute__((target("avx512f,bmi2"))) void plane_band_avx512(const double normal[3],
                                                               const double* x, const double* y,
                                                               const double* z, int n,
                                                               double max_abs, unsigned char* row) {
  const __m512d nx = _mm512_set1_pd(normal[0]), ny = _mm512_set1_pd(normal[1]);
  const __m512d nz = _mm512_set1_pd(normal[2]), limit = _mm512_set1_pd(max_abs);
  int j = 0;
  for (; j + 8 <= n; j += 8) {
    const std::uint64_t bytes = plane_band_bytes(nx, ny, nz, limit, x + j, y + j, z + j, 0xff);
    std::memcpy(row + j, &bytes, sizeof bytes);
  }
  if (j == n) return;
  const auto load = static_cast<__mmask8>((1u << (n - j)) - 1u);
  const std::uint64_t bytes = plane_band_bytes(nx, ny, nz, limit, x + j, y + j, z + j, load);
  std::memcpy(row + j, &bytes, n - j);
}

}  // namespace omni3d::distance_kernels
