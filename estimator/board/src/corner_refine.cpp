#include "omni3d/board/corner_refine.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "omni3d/io/error.h"

namespace omni3d {
namespace {

using Camera = UnifiedCamera<double>;

// The plane tangent to the viewing sphere at bearing d: a point t = (t1, t2) is the ray
// d + t1 e1 + t2 e2 (the gnomonic projection, which maps great circles to lines).
struct TangentPatch {
  Eigen::Vector3d d, e1, e2;
  Eigen::Matrix2d raw_from_tangent;  // J = d pixel / d t at t = 0
  Eigen::Matrix2d tangent_from_raw;  // its inverse
  Eigen::Vector2d centre_px;         // the pixel of d
  double oversampling = 1;
  double centre = 0;  // patch pixel of d (both axes)
  int size = 0;

  // Patch pixel -> tangent-plane point: the patch looks like the raw image near d, magnified.
  Eigen::Vector2d tangent(double x, double y) const {
    return tangent_from_raw * (Eigen::Vector2d(x - centre, y - centre) / oversampling);
  }
  bool raw(const Eigen::Vector2d& t, const Camera& camera, Eigen::Vector2d* px) const {
    return camera.project(d + t.x() * e1 + t.y() * e2, px);
  }
  // Raw pixel -> patch pixel, through its ray's point in the tangent plane; false behind the
  // plane.
  // `ray`: camera.lift of the pixel.
  bool in_patch(const Eigen::Vector3d& ray, Eigen::Vector2d* q) const {
    if (!(ray.dot(d) > 1e-6)) return false;
    const Eigen::Vector3d t = ray / ray.dot(d) - d;
    *q = oversampling * raw_from_tangent * Eigen::Vector2d(t.dot(e1), t.dot(e2)) +
         Eigen::Vector2d::Constant(centre);
    return true;
  }
};

// The bend of the board's two lines through a corner in its patch, from the neighbouring corners
// (the model's residual curvature: an approximate model, a camera off the mirror's focus). A
// board line is a great circle only under the exact central model; otherwise it stays curved in
// the tangent plane, and a curve breaks the point symmetry the fit relies on (a bias of about
// the curvature x the window squared). The patch is then sampled through
//   q -> q + sum_lines alpha_i^2 bend_i,
// alpha_i the coordinate along line i in the basis of the two lines' directions at the corner:
// each line's parabola through its corners becomes straight again.
struct PatchBend {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // the corner's estimate, patch pixels
  Eigen::Matrix2d to_line_coordinates = Eigen::Matrix2d::Identity();  // q - centre -> alpha
  Eigen::Vector2d bend[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};  // per alpha^2

  Eigen::Vector2d warp(const Eigen::Vector2d& q) const {
    const Eigen::Vector2d alpha = to_line_coordinates * (q - centre);
    return q + alpha.x() * alpha.x() * bend[0] + alpha.y() * alpha.y() * bend[1];
  }
};

// Three corners of one board line at board steps s (one of them 0, the corner refined), in patch
// pixels: the parabola p(s) = p0 + a s + b s^2 through them; its direction a and its bend (the
// part of b across a) per squared patch pixel along the line.
void line_parabola(const int s[3], const Eigen::Vector2d p[3], Eigen::Vector2d* a,
                   Eigen::Vector2d* bend) {
  Eigen::Matrix3d v;
  for (int i = 0; i < 3; ++i) v.row(i) << 1.0, s[i], static_cast<double>(s[i]) * s[i];
  const Eigen::Matrix3d inv = v.inverse();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  *a = Eigen::Vector2d::Zero();
  for (int i = 0; i < 3; ++i) {
    *a += inv(1, i) * p[i];
    b += inv(2, i) * p[i];
  }
  const Eigen::Vector2d along = a->normalized();
  *bend = (b - b.dot(along) * along) / a->squaredNorm();
}

// The patch tangent at ray d (camera.lift of the corner's pixel).
bool make_patch(const Camera& camera, const Eigen::Vector3d& ray, double oversampling,
                int half_size, TangentPatch* patch) {
  patch->d = ray;
  const Eigen::Vector3d& d = patch->d;
  const Eigen::Vector3d helper =
      std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  patch->e1 = helper.cross(d).normalized();
  patch->e2 = d.cross(patch->e1);
  Eigen::Vector2d px;
  Eigen::Matrix<double, 2, 3> d_px_d_point;
  if (!camera.project(d, &px, &d_px_d_point)) return false;
  patch->raw_from_tangent << d_px_d_point * patch->e1, d_px_d_point * patch->e2;
  if (!(std::abs(patch->raw_from_tangent.determinant()) > 1e-9)) return false;
  patch->tangent_from_raw = patch->raw_from_tangent.inverse();
  patch->centre_px = px;
  patch->oversampling = oversampling;
  patch->size = 2 * half_size + 1;
  patch->centre = half_size;
  return true;
}

// A corner's place in its board: the grid the neighbours are read from and its row and column.
// The grid's rays are lifted once (`GridRays`) and read by the corner's own patch and its up to
// four neighbours' bends: 2 lifts a corner in the bent pass instead of 6 (the same calls on the
// same pixels, so the same bits; the model's iterative undistortion was 4.5 % of render 0's
// refinement in perf).
struct GridRays {
  std::vector<Eigen::Vector3d> ray;
  std::vector<char> lifted;  // camera.lift succeeded
};
GridRays lift_grid(const Camera& camera, const std::vector<Eigen::Vector2d>& grid) {
  GridRays rays{std::vector<Eigen::Vector3d>(grid.size()), std::vector<char>(grid.size())};
  for (size_t k = 0; k < grid.size(); ++k) rays.lifted[k] = camera.lift(grid[k], &rays.ray[k]);
  return rays;
}
struct GridPlace {
  const BoardSpec& board;
  const GridRays& rays;  // of the grid the neighbours are read from
  int row, col;
};

// The bend of the patch at corner `place` (PatchBend), from its current estimate (patch pixel
// `here`) and two neighbours along each line (both sides, or two on one side at the board's
// edge). No bend (the plain tangent patch) when a neighbour cannot be put in the patch.
PatchBend make_bend(const TangentPatch& patch, const GridPlace& place,
                    const Eigen::Vector2d& here) {
  PatchBend bend;
  bend.centre = here;
  Eigen::Matrix2d directions;
  for (int line = 0; line < 2; ++line) {
    const int dr = line == 1 ? 1 : 0, dc = line == 0 ? 1 : 0;
    const int at = line == 0 ? place.col : place.row;
    const int size = line == 0 ? place.board.cols : place.board.rows;
    const int first = std::clamp(at - 1, 0, size - 3) - at;  // steps -1..1, 0..2 or -2..0
    int steps[3];
    Eigen::Vector2d points[3];
    for (int i = 0; i < 3; ++i) {
      steps[i] = first + i;
      if (steps[i] == 0) {
        points[i] = here;
      } else {
        const int k = place.board.index(place.row + dr * steps[i], place.col + dc * steps[i]);
        if (!place.rays.lifted[k] || !patch.in_patch(place.rays.ray[k], &points[i])) {
          return PatchBend{here};
        }
      }
    }
    Eigen::Vector2d a;
    line_parabola(steps, points, &a, &bend.bend[line]);
    directions.col(line) = a.normalized();
  }
  if (!(std::abs(directions.determinant()) > 0.05)) return PatchBend{here};
  bend.to_line_coordinates = directions.inverse();
  return bend;
}

// The patch pixel (x, y)'s raw pixel: through the bend, the tangent plane and the model.
bool patch_to_raw(const Camera& camera, const TangentPatch& patch, const PatchBend& bend, double x,
                  double y, Eigen::Vector2d* px) {
  const Eigen::Vector2d q = bend.warp(Eigen::Vector2d(x, y));
  return patch.raw(patch.tangent(q.x(), q.y()), camera, px);
}

// The 4-point Lagrange interpolation along one axis of the patch (`step` pixels between nodes):
// for each pixel, its stencil's first node and the four weights (exact for cubics).
constexpr int kMapStep = 4;
// The coarse pass's (fit_patch): 16 times kMapStep's error, about 1e-3 px, against its 0.01.
constexpr int kCoarseMapStep = 8;
constexpr int kWindowMargin = 2;  // BlurredWindow's pixels beyond the coarse patch's taps
// Patch pixels the symmetry fit may move in its first region (fit_region). 0 (was 2, issue 26
// refinehalf): the region still lets the centre move about a pixel (its pixel's neighbours), more
// than any fit moved on refine_bench's three views (none of their 240 fits needed the full
// region), and a 28 x 28 region instead of 32 x 32 is a quarter fewer samples.
constexpr int kFitMove = 0;
struct Stencil {
  int first = 0;
  double w[4] = {0, 0, 0, 0};
  float wf[4] = {0, 0, 0, 0};  // w in float, the map's
};
std::vector<Stencil> stencils(int size, int nodes, int step) {
  std::vector<Stencil> out(size);
  for (int x = 0; x < size; ++x) {
    Stencil& s = out[x];
    s.first = std::clamp(x / step - 1, 0, nodes - 4);
    const double u = static_cast<double>(x - s.first * step) / step;
    s.w[0] = -(u - 1) * (u - 2) * (u - 3) / 6;
    s.w[1] = u * (u - 2) * (u - 3) / 2;
    s.w[2] = -u * (u - 1) * (u - 3) / 2;
    s.w[3] = u * (u - 1) * (u - 2) / 6;
    for (int k = 0; k < 4; ++k) s.wf[k] = static_cast<float>(s.w[k]);
  }
  return out;
}

// stencils(size, nodes, step), made once per thread: a patch's sizes follow its window (a few
// dozen keys), and making them with their vector was 2 % of render 0's refinement in perf. A
// std::map, so the reference to one stays valid when another is added.
const std::vector<Stencil>& cached_stencils(int size, int nodes, int step) {
  thread_local std::map<std::array<int, 3>, std::vector<Stencil>> made;
  const std::array<int, 3> key{size, nodes, step};
  auto it = made.find(key);
  if (it == made.end()) it = made.emplace(key, stencils(size, nodes, step)).first;
  return it->second;
}

// The patch's map (patch pixel -> raw pixel) over `rect` of the patch: exact at every
// step-th pixel (kMapStep) from its corner (and a node row and column beyond its edge), cubic
// between, separably. The map is smooth over a patch (its largest error on tests/data/realdata and
// on renders: 7e-5 px, against cv::remap's 1/32 px steps of its fixed-point coordinates), and 16
// times fewer projections make the patches 2.5 times cheaper (issue 26). Interpolated in float
// from the first node, in planes of x and y, four pixels at once (issue 26 refinehalf: in double,
// a pixel at a time, the interpolation cost more than the projections; per patch 25 -> 11 k
// cycles coarse, 49 -> 24 k fine on refine_bench). False when a node leaves the model's domain.
struct PatchMap {
  cv::Rect rect;            // patch pixels
  Eigen::Vector2d origin;   // raw pixel of the rect's first node
  std::vector<float> x, y;  // raw pixel of each less the origin, row-major (float: within
                            // 32 px of it, rounding 4e-6 px against the map's 7e-5)
  Eigen::Vector2d lo, hi;   // their bounding box, raw pixels
};
// The y pass: out = sum_k w_k rows[k * w], four rows of w floats `w` apart, and the running
// bounds of the outputs.
void interpolate_rows(const float* rows, int w, const double wy[4], float* out, float* lo,
                      float* hi) {
  const float w0 = static_cast<float>(wy[0]), w1 = static_cast<float>(wy[1]),
              w2 = static_cast<float>(wy[2]), w3 = static_cast<float>(wy[3]);
  int x = 0;
#if CV_SIMD128
  cv::v_float32x4 vlo = cv::v_setall_f32(*lo), vhi = cv::v_setall_f32(*hi);
  for (; x + 4 <= w; x += 4) {
    const float* r = rows + x;
    cv::v_float32x4 v = cv::v_load(r) * cv::v_setall_f32(w0);
    v = cv::v_muladd(cv::v_load(r + w), cv::v_setall_f32(w1), v);
    v = cv::v_muladd(cv::v_load(r + 2 * w), cv::v_setall_f32(w2), v);
    v = cv::v_muladd(cv::v_load(r + 3 * w), cv::v_setall_f32(w3), v);
    cv::v_store(out + x, v);
    vlo = cv::v_min(vlo, v);
    vhi = cv::v_max(vhi, v);
  }
  *lo = cv::v_reduce_min(vlo);
  *hi = cv::v_reduce_max(vhi);
#endif
  for (; x < w; ++x) {
    const float* r = rows + x;
    out[x] = w0 * r[0] + w1 * r[w] + w2 * r[2 * w] + w3 * r[3 * w];
    *lo = std::min(*lo, out[x]);
    *hi = std::max(*hi, out[x]);
  }
}
// The x pass: rows[j * w + x] = sum_k along_x[x].wf[k] node[j * nx + along_x[x].first + k] on
// each of the ny node rows. Four pixels whose stencils share their first node (every group of 4
// from x = 0 at a step of 4) at once, each lane the scalar sum's order, so its bits: a pixel at a
// time it was about a tenth of the fine patch (32 x 9 pixels, two components).
void interpolate_node_rows(const float* node, int nx, int ny, const std::vector<Stencil>& along_x,
                           int w, float* rows) {
  int x = 0;
#if CV_SIMD128
  for (; x + 4 <= w && along_x[x].first == along_x[x + 3].first; x += 4) {
    cv::v_float32x4 wk[4];
    cv::v_transpose4x4(cv::v_load(along_x[x].wf), cv::v_load(along_x[x + 1].wf),
                       cv::v_load(along_x[x + 2].wf), cv::v_load(along_x[x + 3].wf), wk[0], wk[1],
                       wk[2], wk[3]);
    for (int j = 0; j < ny; ++j) {
      const float* n = node + j * nx + along_x[x].first;
      cv::v_float32x4 v = wk[0] * cv::v_setall_f32(n[0]);
      for (int k = 1; k < 4; ++k) v = cv::v_muladd(wk[k], cv::v_setall_f32(n[k]), v);
      cv::v_store(rows + j * w + x, v);
    }
  }
#endif
  for (; x < w; ++x) {
    const Stencil& st = along_x[x];
    const float w0 = st.wf[0], w1 = st.wf[1], w2 = st.wf[2], w3 = st.wf[3];
    for (int j = 0; j < ny; ++j) {
      const float* n = node + j * nx + st.first;
      rows[j * w + x] = w0 * n[0] + w1 * n[1] + w2 * n[2] + w3 * n[3];
    }
  }
}
bool patch_map(const Camera& camera, const TangentPatch& patch, const PatchBend& bend,
               const cv::Rect& rect, int step, PatchMap* map) {
  const int nx = std::max(4, (rect.width - 1 + step - 1) / step + 1);
  const int ny = std::max(4, (rect.height - 1 + step - 1) / step + 1);
  std::array<float, 2 * 16 * 16> node_storage;
  std::vector<float> node_heap;
  float* node = node_storage.data();
  if (2 * nx * ny > static_cast<int>(node_storage.size())) {
    node_heap.resize(static_cast<size_t>(2 * nx * ny));
    node = node_heap.data();
  }
  float* node_y = node + nx * ny;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Eigen::Vector2d px;
      if (!patch_to_raw(camera, patch, bend, rect.x + i * step, rect.y + j * step, &px)) {
        return false;
      }
      if (i == 0 && j == 0) map->origin = px;
      node[j * nx + i] = static_cast<float>(px.x() - map->origin.x());
      node_y[j * nx + i] = static_cast<float>(px.y() - map->origin.y());
    }
  }
  const std::vector<Stencil>& along_x = cached_stencils(rect.width, nx, step);
  const std::vector<Stencil>& along_y = cached_stencils(rect.height, ny, step);
  // Along x on every node row (both components), then along y.
  const int w = rect.width;
  thread_local std::vector<float> rows;  // reused (every element is written)
  rows.resize(static_cast<size_t>(2 * ny * w));
  interpolate_node_rows(node, nx, ny, along_x, w, rows.data());
  interpolate_node_rows(node_y, nx, ny, along_x, w, rows.data() + ny * w);
  map->rect = rect;
  map->x.resize(static_cast<size_t>(rect.area()));
  map->y.resize(static_cast<size_t>(rect.area()));
  float lo[2] = {1e30f, 1e30f}, hi[2] = {-1e30f, -1e30f};
  for (int y = 0; y < rect.height; ++y) {
    const Stencil& st = along_y[y];
    interpolate_rows(&rows[st.first * w], w, st.w, &map->x[y * w], &lo[0], &hi[0]);
    interpolate_rows(&rows[(ny + st.first) * w], w, st.w, &map->y[y * w], &lo[1], &hi[1]);
  }
  map->lo = map->origin + Eigen::Vector2d(lo[0], lo[1]);
  map->hi = map->origin + Eigen::Vector2d(hi[0], hi[1]);
  return true;
}

// The raw image blurred (Gaussian, `sigma` raw pixels) over `box`: the patches' blur, made once
// per corner in raw space and shared by its straight and bent patches. A patch looks like the
// raw image near the corner (its map is J^-1 then J, magnified by `oversampling`), so a Gaussian
// of sigma raw pixels is the patch's Gaussian of sigma x oversampling patch pixels to first order.
struct BlurredWindow {
  cv::Rect box;    // raw pixels (empty: none yet)
  cv::Mat pixels;  // CV_32F, box.size()
};

// The window's taps of a sample at raw pixels lo..hi: bilinear reads pixels floor .. floor + 1,
// bicubic floor - 1 .. floor + 2.
cv::Rect taps_box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int interpolation) {
  const int before = interpolation == cv::INTER_CUBIC ? 1 : 0;
  const int x0 = static_cast<int>(std::floor(lo.x())) - before;
  const int y0 = static_cast<int>(std::floor(lo.y())) - before;
  const int x1 = static_cast<int>(std::floor(hi.x())) + before + 2;
  const int y1 = static_cast<int>(std::floor(hi.y())) + before + 2;
  return cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

// One separable pass of the symmetric kernel k[0..2r] (k[r + i] == k[r - i]): out[x] =
// sum_i k[r + i] in[x + i * stride] for i in -r..r, over n outputs.
#if CV_SIMD128
// kVectors vectors of outputs from x: each lane's sum in symmetric_pass's order, so its bits. One
// vector a pass was bound by its sum's chain (an add's latency a tap, 21 taps): 4 independent
// sums, one broadcast of each tap for them, take about a quarter of the cycles (issue 26 refine4).
template <int kVectors>
inline void symmetric_block(const float* in, int stride, const float* k, int r, float* out) {
  cv::v_float32x4 sum[kVectors];
  const cv::v_float32x4 centre = cv::v_setall_f32(k[r]);
  for (int v = 0; v < kVectors; ++v) sum[v] = cv::v_load(in + 4 * v) * centre;
  for (int i = 1; i <= r; ++i) {
    const cv::v_float32x4 tap = cv::v_setall_f32(k[r + i]);
    const float* before = in - i * stride;
    const float* after = in + i * stride;
    for (int v = 0; v < kVectors; ++v) {
      sum[v] = cv::v_muladd(cv::v_load(before + 4 * v) + cv::v_load(after + 4 * v), tap, sum[v]);
    }
  }
  for (int v = 0; v < kVectors; ++v) cv::v_store(out + 4 * v, sum[v]);
}
#endif
void symmetric_pass(const float* in, int stride, const float* k, int r, int n, float* out) {
  int x = 0;
#if CV_SIMD128
  // Blocks of up to 16 outputs; the last one ends at n and may recompute a few outputs of the one
  // before (each output depends on its own taps only, so the same values): 25 outputs (the
  // windows' width) as 16 + 12.
  while (n >= 4 && x < n) {
    int vectors = std::min(4, (n - x + 3) / 4);
    while (4 * vectors > n) --vectors;
    const int at = std::min(x, n - 4 * vectors);
    switch (vectors) {
      case 4:
        symmetric_block<4>(in + at, stride, k, r, out + at);
        break;
      case 3:
        symmetric_block<3>(in + at, stride, k, r, out + at);
        break;
      case 2:
        symmetric_block<2>(in + at, stride, k, r, out + at);
        break;
      default:
        symmetric_block<1>(in + at, stride, k, r, out + at);
        break;
    }
    x = at + 4 * vectors;
  }
#endif
  for (; x < n; ++x) {
    const float* c = in + x;
    float sum = c[0] * k[r];
    for (int i = 1; i <= r; ++i) sum += (c[-i * stride] + c[i * stride]) * k[r + i];
    out[x] = sum;
  }
}

// `box` of the image blurred by the separable kernel (CV_32F, 2r + 1 taps), rows then columns, as
// cv::sepFilter2D on a view whose taps stay inside the image (up to float rounding; a third of its
// CPU on these 30 x 30 windows, whose cost was OpenCV's per-call set-up). False when the taps
// leave the image (then sepFilter2D's border is needed).
bool blur_inside(const cv::Mat& gray, const cv::Rect& box, const cv::Mat& kernel, cv::Mat* out) {
  const int r = kernel.rows / 2;
  const cv::Rect taps(box.x - r, box.y - r, box.width + 2 * r, box.height + 2 * r);
  if ((taps & cv::Rect(0, 0, gray.cols, gray.rows)) != taps) return false;
  const float* k = kernel.ptr<float>(0);
  thread_local cv::Mat rows;  // reused: a window's size repeats corner to corner
  rows.create(taps.height, box.width, CV_32F);
  for (int y = 0; y < taps.height; ++y) {
    symmetric_pass(gray.ptr<float>(taps.y + y) + box.x, 1, k, r, box.width, rows.ptr<float>(y));
  }
  out->create(box.size(), CV_32F);
  const int stride = static_cast<int>(rows.step1());
  for (int y = 0; y < box.height; ++y) {
    symmetric_pass(rows.ptr<float>(y + r), stride, k, r, box.width, out->ptr<float>(y));
  }
  return true;
}

// *window made to cover `needed`: kept when it does, else blurred again over `needed` and
// `margin` pixels around it (the bent patch is centred on the straight one's result, which moved
// a little). False when `needed` leaves the image.
bool cover(const cv::Mat& gray, const cv::Rect& needed, double sigma, int margin,
           BlurredWindow* window) {
  if (!window->box.empty() && (window->box & needed) == needed) return true;
  const cv::Rect image(0, 0, gray.cols, gray.rows);
  if ((needed & image) != needed) return false;
  window->box = cv::Rect(needed.x - margin, needed.y - margin, needed.width + 2 * margin,
                         needed.height + 2 * margin) &
                image;
  // On a view, sepFilter2D reads the pixels around it (the border only at the image's edge).
  // GaussianBlur's kernel (cv::getGaussianKernel, in soft floating point) made once per sigma.
  if (sigma > 0) {
    thread_local double kernel_sigma = -1;
    thread_local cv::Mat kernel;
    if (sigma != kernel_sigma) {
      const int size = cvRound(sigma * 8 + 1) | 1;  // GaussianBlur's for a float image
      kernel = cv::getGaussianKernel(size, sigma, CV_32F);
      kernel_sigma = sigma;
    }
    if (!blur_inside(gray, window->box, kernel, &window->pixels)) {
      cv::sepFilter2D(gray(window->box), window->pixels, CV_32F, kernel, kernel);
    }
  } else {
    window->pixels = gray(window->box);
  }
  return true;
}

// Keys' cubic convolution weights (a = -0.5, Catmull-Rom: exact for quadratics) of the taps at
// floor - 1 .. floor + 2 for the fraction t.
inline void cubic_weights(float t, float w[4]) {
  w[0] = ((-0.5f * t + 1) * t - 0.5f) * t;
  w[1] = (1.5f * t - 2.5f) * t * t + 1;
  w[2] = ((-1.5f * t + 2) * t + 0.5f) * t;
  w[3] = (0.5f * t - 0.5f) * t * t;
}

// One bicubic sample: the 4 x 4 pixels from S (row step `step`), separable weights wx, wy.
inline float cubic_sample(const float* S, size_t step, const float wx[4], const float wy[4]) {
#if CV_SIMD128
  const cv::v_float32x4 w = cv::v_load(wx);
  cv::v_float32x4 acc = cv::v_load(S) * cv::v_setall_f32(wy[0]);
  acc = cv::v_muladd(cv::v_load(S + step), cv::v_setall_f32(wy[1]), acc);
  acc = cv::v_muladd(cv::v_load(S + 2 * step), cv::v_setall_f32(wy[2]), acc);
  acc = cv::v_muladd(cv::v_load(S + 3 * step), cv::v_setall_f32(wy[3]), acc);
  return cv::v_reduce_sum(acc * w);
#else
  float sum = 0;
  for (int r = 0; r < 4; ++r, S += step) {
    sum += wy[r] * (wx[0] * S[0] + wx[1] * S[1] + wx[2] * S[2] + wx[3] * S[3]);
  }
  return sum;
#endif
}

#if CV_SIMD128
// Four bicubic samples at window coordinates (u, v) (>= 1, their taps inside the window): the
// weights of the four pixels computed at once (Keys, as cubic_weights), each pixel's 4 x 4 taps
// reduced by rows, the four results stored at `out` (half the CPU of one sample at a time).
inline void cubic_samples4(const float* origin, size_t step, const cv::v_float32x4& u,
                           const cv::v_float32x4& v, float* out) {
  const cv::v_int32x4 iu = cv::v_trunc(u), iv = cv::v_trunc(v);
  const auto weights = [](const cv::v_float32x4& t, cv::v_float32x4 w[4]) {
    const cv::v_float32x4 half = cv::v_setall_f32(0.5f), one = cv::v_setall_f32(1.f);
    const cv::v_float32x4 t2 = t * t;
    w[0] = ((one - half * t) * t - half) * t;
    w[1] = (cv::v_setall_f32(1.5f) * t - cv::v_setall_f32(2.5f)) * t2 + one;
    w[2] = ((cv::v_setall_f32(2.f) - cv::v_setall_f32(1.5f) * t) * t + half) * t;
    w[3] = (half * t - half) * t2;
  };
  cv::v_float32x4 wx[4], wy[4], px[4], py[4];
  weights(u - cv::v_cvt_f32(iu), wx);
  weights(v - cv::v_cvt_f32(iv), wy);
  cv::v_transpose4x4(wx[0], wx[1], wx[2], wx[3], px[0], px[1], px[2], px[3]);
  cv::v_transpose4x4(wy[0], wy[1], wy[2], wy[3], py[0], py[1], py[2], py[3]);
  int i[4], j[4];
  cv::v_store(i, iu);
  cv::v_store(j, iv);
  cv::v_float32x4 rows[4];
  for (int k = 0; k < 4; ++k) {
    const float* S = origin + (j[k] - 1) * step + (i[k] - 1);
    const cv::v_float32x4 h =
        cv::v_reduce_sum4(cv::v_load(S) * px[k], cv::v_load(S + step) * px[k],
                          cv::v_load(S + 2 * step) * px[k], cv::v_load(S + 3 * step) * px[k]);
    rows[k] = h * py[k];
  }
  cv::v_store(out, cv::v_reduce_sum4(rows[0], rows[1], rows[2], rows[3]));
}
#endif

// The patch over map.rect from the window (which covers the map's taps) by bilinear or bicubic
// (Keys) interpolation with exact weights (cv::remap rounds its coordinates to 1/32 pixel).
cv::Mat sample_window(const BlurredWindow& window, const PatchMap& map, int interpolation) {
  cv::Mat out(map.rect.size(), CV_32F);
  const cv::Mat& src = window.pixels;
  const size_t step = src.step1();
  const float* origin = src.ptr<float>(0);
  const bool cubic = interpolation == cv::INTER_CUBIC;
  // Window coordinates: the map's relative to the window's corner (u, v >= 0: cover).
  const float ox = static_cast<float>(map.origin.x() - window.box.x),
              oy = static_cast<float>(map.origin.y() - window.box.y);
  const float* px = map.x.data();
  const float* py = map.y.data();
  for (int y = 0; y < out.rows; ++y) {
    float* o = out.ptr<float>(y);
    int x = 0;
#if CV_SIMD128
    if (cubic) {
      for (; x + 4 <= out.cols; x += 4, px += 4, py += 4) {
        cubic_samples4(origin, step, cv::v_load(px) + cv::v_setall_f32(ox),
                       cv::v_load(py) + cv::v_setall_f32(oy), o + x);
      }
    }
#endif
    for (; x < out.cols; ++x, ++px, ++py) {
      const float u = *px + ox, v = *py + oy;
      const int i = static_cast<int>(u), j = static_cast<int>(v);
      const float tx = u - static_cast<float>(i), ty = v - static_cast<float>(j);
      if (cubic) {
        float wx[4], wy[4];
        cubic_weights(tx, wx);
        cubic_weights(ty, wy);
        o[x] = cubic_sample(origin + (j - 1) * step + (i - 1), step, wx, wy);
      } else {
        const float* r0 = origin + j * step + i;
        const float* r1 = r0 + step;
        o[x] = (1 - ty) * ((1 - tx) * r0[0] + tx * r0[1]) + ty * ((1 - tx) * r1[0] + tx * r1[1]);
      }
    }
  }
  return out;
}

// Lanczos-4 weights (sinc(d) sinc(d / 4), normalised to sum 1) of the 8 taps at distances
// u + 3 - k, per phase u = p / kLanczosPhases in [0, 1].
constexpr int kLanczosPhases = 1024;
std::vector<float> make_lanczos_weights() {
  std::vector<float> table((kLanczosPhases + 1) * 8);
  for (int p = 0; p <= kLanczosPhases; ++p) {
    double w[8], sum = 0;
    for (int k = 0; k < 8; ++k) {
      const double a = std::numbers::pi * (static_cast<double>(p) / kLanczosPhases + 3 - k);
      w[k] = std::abs(a) < 1e-9 ? 1.0 : 4 * std::sin(a) * std::sin(a / 4) / (a * a);
      sum += w[k];
    }
    for (int k = 0; k < 8; ++k) table[p * 8 + k] = static_cast<float>(w[k] / sum);
  }
  return table;
}

// One Lanczos-4 sample: the 8 x 8 pixels from S (row step `step`), separable weights wx, wy.
float lanczos_sample(const float* S, size_t step, const float* wx, const float* wy) {
#if CV_SIMD128
  const cv::v_float32x4 wx0 = cv::v_load(wx), wx1 = cv::v_load(wx + 4);
  cv::v_float32x4 acc = cv::v_setzero_f32();
  for (int r = 0; r < 8; ++r, S += step) {
    const cv::v_float32x4 row = cv::v_load(S) * wx0 + cv::v_load(S + 4) * wx1;
    acc = cv::v_muladd(row, cv::v_setall_f32(wy[r]), acc);
  }
  return cv::v_reduce_sum(acc);
#else
  float sum = 0;
  for (int r = 0; r < 8; ++r, S += step) {
    float row = 0;
    for (int k = 0; k < 8; ++k) row += S[k] * wx[k];
    sum += row * wy[r];
  }
  return sum;
#endif
}

}  // namespace

bool resample_lanczos4(const cv::Mat& gray, const cv::Mat& map_x, const cv::Mat& map_y,
                       cv::Mat* out) {
  static const std::vector<float> weights = make_lanczos_weights();
  out->create(map_x.size(), CV_32F);
  const size_t step = gray.step1();
  for (int y = 0; y < map_x.rows; ++y) {
    const float* mx = map_x.ptr<float>(y);
    const float* my = map_y.ptr<float>(y);
    float* o = out->ptr<float>(y);
    for (int x = 0; x < map_x.cols; ++x) {
      // cvRound, not std::lround (a libm call; a tenth of the resampling).
      const int ix = cvRound(mx[x] * kLanczosPhases), iy = cvRound(my[x] * kLanczosPhases);
      const int x0 = ix / kLanczosPhases - 3, y0 = iy / kLanczosPhases - 3;
      if (!(ix >= 0 && iy >= 0 && x0 >= 0 && y0 >= 0 && x0 + 8 <= gray.cols &&
            y0 + 8 <= gray.rows)) {
        return false;
      }
      o[x] = lanczos_sample(gray.ptr<float>(y0) + x0, step, &weights[(ix % kLanczosPhases) * 8],
                            &weights[(iy % kLanczosPhases) * 8]);
    }
  }
  return true;
}

namespace {

// The patch map's derivatives at patch pixel q0 (central differences over kMapStep pixels): its
// Jacobian (raw pixels per patch pixel) and the second derivatives xx, xy, yy of its two
// components (raw pixels per squared patch pixel).
struct MapCurvature {
  Eigen::Matrix2d jacobian;
  double xx[2], xy[2], yy[2];
};
bool map_curvature(const Camera& camera, const TangentPatch& patch, const PatchBend& bend,
                   const Eigen::Vector2d& q0, MapCurvature* k) {
  const double h = kMapStep;
  Eigen::Vector2d p[3][3];
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i < 3; ++i) {
      if (!patch_to_raw(camera, patch, bend, q0.x() + (i - 1) * h, q0.y() + (j - 1) * h,
                        &p[j][i])) {
        return false;
      }
    }
  }
  k->jacobian << (p[1][2] - p[1][0]) / (2 * h), (p[2][1] - p[0][1]) / (2 * h);
  const Eigen::Vector2d xx = (p[1][2] - 2 * p[1][1] + p[1][0]) / (h * h);
  const Eigen::Vector2d yy = (p[2][1] - 2 * p[1][1] + p[0][1]) / (h * h);
  const Eigen::Vector2d xy = (p[2][2] - p[0][2] - p[2][0] + p[0][0]) / (4 * h * h);
  for (int c = 0; c < 2; ++c) {
    k->xx[c] = xx[c];
    k->xy[c] = xy[c];
    k->yy[c] = yy[c];
  }
  return true;
}

// The patch as if blurred in patch space (a Gaussian of s patch pixels), from `blurred`, the raw
// image blurred by s / oversampling raw pixels and sampled through the map (a border of 2
// pixels around the result, for the differences). Through the map's curvature k a raw Gaussian is,
// in the patch, a kernel whose covariance varies across the patch (F: the map's Jacobian off its
// value at q0) and that is skewed (third cumulant kappa); and its mean is shifted (returned by
// the caller: the fit's centre + that shift is the patch blur's). To first order in k:
//   I = B - kappa : d3 B / 6 + s^2 F : d2 B.
cv::Mat undo_raw_blur_curvature(const cv::Mat& blurred, const MapCurvature& k, double s,
                                double oversampling, const Eigen::Vector2d& q0) {
  const int rows = blurred.rows - 4, cols = blurred.cols - 4;
  cv::Mat out(rows, cols, CV_32F);
  const double os = oversampling, s2 = s * s, c4 = os * s2 * s2;
  const double kxxx = -3 * c4 * k.xx[0], kyyy = -3 * c4 * k.yy[1];
  const double kxxy = -c4 * (k.xx[1] + 2 * k.xy[0]), kxyy = -c4 * (k.yy[0] + 2 * k.xy[1]);
  const Eigen::Matrix2d f0 = os * k.jacobian - Eigen::Matrix2d::Identity();
  // s^2 F : d2 B = s^2 (Fxx Bxx + (Fxy + Fyx) Bxy + Fyy Byy), F linear in (dx, dy).
  const float axx = static_cast<float>(s2 * f0(0, 0)), bxx = static_cast<float>(s2 * os * k.xx[0]),
              cxx = static_cast<float>(s2 * os * k.xy[0]);
  const float ayy = static_cast<float>(s2 * f0(1, 1)), byy = static_cast<float>(s2 * os * k.xy[1]),
              cyy = static_cast<float>(s2 * os * k.yy[1]);
  const float axy = static_cast<float>(s2 * (f0(0, 1) + f0(1, 0))),
              bxy = static_cast<float>(s2 * os * (k.xy[0] + k.xx[1])),
              cxy = static_cast<float>(s2 * os * (k.yy[0] + k.xy[1]));
  // -kappa : d3 B / 6 with the differences' factors (1/2) folded in.
  const float kx3 = static_cast<float>(-kxxx / 12), ky3 = static_cast<float>(-kyyy / 12);
  const float kx2y = static_cast<float>(-kxxy / 4), kxy2 = static_cast<float>(-kxyy / 4);
  const int step = static_cast<int>(blurred.step1());
  for (int y = 0; y < rows; ++y) {
    const float* b = blurred.ptr<float>(y + 2) + 2;
    float* o = out.ptr<float>(y);
    const float dy = static_cast<float>(y + 2 - q0.y());
    const float dx0 = static_cast<float>(2 - q0.x());
    for (int x = 0; x < cols; ++x, ++b) {
      const float dx = dx0 + static_cast<float>(x);
      const float* up = b - step;
      const float* down = b + step;
      const float lx = b[1] - 2 * b[0] + b[-1], ly = down[0] - 2 * b[0] + up[0];
      const float hxy = 0.25f * ((down[1] - down[-1]) - (up[1] - up[-1]));
      const float d3x = b[2] - 2 * b[1] + 2 * b[-1] - b[-2];
      const float d3y = b[2 * step] - 2 * down[0] + 2 * up[0] - b[-2 * step];
      const float d2xy = (down[1] - 2 * down[0] + down[-1]) - (up[1] - 2 * up[0] + up[-1]);
      const float dx2y = (down[1] - 2 * b[1] + up[1]) - (down[-1] - 2 * b[-1] + up[-1]);
      const float blur = (axx + bxx * dx + cxx * dy) * lx + (axy + bxy * dx + cxy * dy) * hxy +
                         (ayy + byy * dx + cyy * dy) * ly;
      const float skew = kx3 * d3x + kx2y * d2xy + kxy2 * dx2y + ky3 * d3y;
      o[x] = b[0] + blur + skew;
    }
  }
  return out;
}

// The patch within `region`, blurred: from the corner's blurred raw window (bilinear or
// bicubic), or (interpolation 4) Lanczos-resampled from the raw image over the whole patch and
// blurred within the region. False when a sample falls off the image or off the model's domain.
bool sample_patch(const cv::Mat& gray, const Camera& camera, const TangentPatch& patch,
                  const PatchBend& bend, const CornerRefineOptions& options, double blur_sigma_px,
                  bool coarse, const cv::Rect& region, const Eigen::Vector2d& start,
                  BlurredWindow* window, cv::Mat* out, Eigen::Vector2d* shift) {
  *shift = Eigen::Vector2d::Zero();
  if (options.interpolation != cv::INTER_LANCZOS4) {
    const int interpolation = coarse ? cv::INTER_LINEAR : options.interpolation;
    const int border = blur_sigma_px > 0 && !coarse ? 2 : 0;
    const cv::Rect sampled(region.x - border, region.y - border, region.width + 2 * border,
                           region.height + 2 * border);
    PatchMap map;
    if (!patch_map(camera, patch, bend, sampled, coarse ? kCoarseMapStep : kMapStep, &map)) {
      return false;
    }
    // The coarse pass's window is made for the fine one (bicubic's taps, a margin for its move)
    // it precedes; a fine pass's only for itself (without a bent pass, the only patch: a quarter
    // less blur on Fisheye1_1's 25 x 25 windows).
    if (!cover(gray, taps_box(map.lo, map.hi, options.interpolation), blur_sigma_px,
               coarse ? kWindowMargin : 0, window)) {
      return false;
    }
    const cv::Mat blurred = sample_window(*window, map, interpolation);
    if (!border) {
      *out = blurred;
      return true;
    }
    MapCurvature k;
    if (!map_curvature(camera, patch, bend, start, &k)) return false;
    const double s = blur_sigma_px * options.oversampling;
    *out = undo_raw_blur_curvature(blurred, k, s, options.oversampling,
                                   start - Eigen::Vector2d(sampled.x, sampled.y));
    *shift =
        -0.5 * options.oversampling * s * s * Eigen::Vector2d(k.xx[0] + k.yy[0], k.xx[1] + k.yy[1]);
    return true;
  }
  PatchMap map;
  const cv::Rect whole(0, 0, patch.size, patch.size);
  if ((region & whole) != region || !patch_map(camera, patch, bend, whole, kMapStep, &map)) {
    return false;
  }
  if (!(map.lo.minCoeff() >= 1 && map.hi.x() <= gray.cols - 2 && map.hi.y() <= gray.rows - 2)) {
    return false;
  }
  cv::Mat map_x(patch.size, patch.size, CV_32F), map_y(patch.size, patch.size, CV_32F);
  for (int k = 0; k < patch.size * patch.size; ++k) {
    map_x.at<float>(k) = static_cast<float>(map.origin.x() + map.x[k]);
    map_y.at<float>(k) = static_cast<float>(map.origin.y() + map.y[k]);
  }
  cv::Mat resampled;
  if (!resample_lanczos4(gray, map_x, map_y, &resampled)) {
    cv::remap(gray, resampled, map_x, map_y, cv::INTER_LANCZOS4, cv::BORDER_REPLICATE);
  }
  if (!(blur_sigma_px > 0)) {
    *out = resampled(region).clone();
    return true;
  }
  // On a view, GaussianBlur reads the pixels around it (the border only at the patch's edge).
  cv::GaussianBlur(resampled(region), *out, cv::Size(0, 0), blur_sigma_px * options.oversampling);
  return true;
}

// The part of a patch the symmetry fit reads from `start`, with a pixel around it for the
// gradients: its points c within `move` pixels of the start (else it fails), its samples c +- x
// within a radius of c, and a bilinear sample reads the next pixel.
cv::Rect fit_region(const Eigen::Vector2d& start, int radius, int move) {
  const int reach = radius + move + 2;
  const int x = static_cast<int>(std::floor(start.x())),
            y = static_cast<int>(std::floor(start.y()));
  return cv::Rect(x - reach, y - reach, 2 * reach + 2, 2 * reach + 2);
}

// The centre of point symmetry of `image` near *centre: the c minimising
// sum_x w(x) (I(c + x) - I(c - x))^2 over a disc of `radius` pixels (Gauss-Newton, Gaussian
// weights). Two straight lines crossing at c make a pattern point-symmetric about c under any
// perspective, and a symmetric blur keeps it so. False when it does not converge near the start.
// The offsets x of a half disc of `radius` pixels (x and -x pair up), their Gaussian weights
// (symmetric_centre's, the same at every iteration) and their steps in a row-major image of
// `width` pixels.
struct DiscOffset {
  int index;
  double w;
  float wf;  // w in float, for the SIMD sums
};
std::vector<DiscOffset> half_disc(int radius, int width) {
  const double sigma2 = 0.25 * radius * radius;
  std::vector<DiscOffset> offsets;
  for (int dy = 0; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      if ((dy == 0 && dx <= 0) || dx * dx + dy * dy > radius * radius) continue;
      const double w = std::exp(-0.5 * (dx * dx + dy * dy) / sigma2);
      offsets.push_back({dy * width + dx, w, static_cast<float>(w)});
    }
  }
  return offsets;
}

// The patch and its two gradients (I, d/dx, d/dy, and a 0 for SIMD loads), interleaved per
// pixel of `part`, row-major.
struct FitImage {
  cv::Rect part;
  std::vector<float> pixels;  // 4 a pixel
};

// The patch within `part` and its 3 x 3 Sobel gradients (/ 8; the image mirrored at its edge
// without repeating the edge pixel, as cv::Sobel: the same up to float rounding, in a third of
// the time of two cv::Sobel calls on the part).
// *out's storage is reused (every pixel is written): zeroing a new one was a tenth of fit_patch.
void fit_image(const cv::Mat& image, const cv::Rect& part, FitImage* out) {
  const auto mirrored = [](int i, int n) { return i < 0 ? -i : i >= n ? 2 * n - 2 - i : i; };
  FitImage& f = *out;
  f.part = part;
  f.pixels.resize(4 * static_cast<size_t>(part.area()));
  for (int y = 0; y < part.height; ++y) {
    const int row = part.y + y;
    const float* above = image.ptr<float>(mirrored(row - 1, image.rows));
    const float* here = image.ptr<float>(row);
    const float* below = image.ptr<float>(mirrored(row + 1, image.rows));
    int x = 0;
#if CV_SIMD128
    // Four pixels at once where their neighbours are inside the image (no mirroring; the same
    // sums in the same order, so the same bits as below).
    const cv::v_float32x4 eighth = cv::v_setall_f32(0.125f), two = cv::v_setall_f32(2.f);
    for (; part.x >= 1 && x + 4 <= part.width && part.x + x + 5 <= image.cols; x += 4) {
      const int col = part.x + x;
      const auto at = [col](const float* p, int dx) { return cv::v_load(p + col + dx); };
      const cv::v_float32x4 dx = (at(above, 1) - at(above, -1)) +
                                 two * (at(here, 1) - at(here, -1)) +
                                 (at(below, 1) - at(below, -1));
      const cv::v_float32x4 dy = (at(below, -1) - at(above, -1)) +
                                 two * (at(below, 0) - at(above, 0)) +
                                 (at(below, 1) - at(above, 1));
      cv::v_store_interleave(&f.pixels[4 * static_cast<size_t>(y * part.width + x)], at(here, 0),
                             dx * eighth, dy * eighth, cv::v_setzero_f32());
    }
#endif
    for (; x < part.width; ++x) {
      const int col = part.x + x;
      const int l = mirrored(col - 1, image.cols), r = mirrored(col + 1, image.cols);
      const float dx = (above[r] - above[l]) + 2 * (here[r] - here[l]) + (below[r] - below[l]);
      const float dy =
          (below[l] - above[l]) + 2 * (below[col] - above[col]) + (below[r] - above[r]);
      float* p = &f.pixels[4 * static_cast<size_t>(y * part.width + x)];
      p[0] = here[col];
      p[1] = dx / 8;
      p[2] = dy / 8;
      p[3] = 0.f;
    }
  }
}

// One Gauss-Newton step's sums at c: h = sum w j j^T and g = sum w j r, r = I(c + x) - I(c - x)
// and j its gradient, by bilinear samples. c + x and c - x (x whole pixels) share c's fraction: one
// set of weights and one bounds check (the disc's extremes) for all of them. False when a sample
// leaves the image's part.
bool symmetry_sums(const FitImage& f, const std::vector<DiscOffset>& offsets, int radius,
                   const Eigen::Vector2d& c, Eigen::Matrix2d* h, Eigen::Vector2d* g) {
  const double floor_x = std::floor(c.x()), floor_y = std::floor(c.y());
  const int x0 = static_cast<int>(floor_x) - f.part.x, y0 = static_cast<int>(floor_y) - f.part.y;
  const int width = f.part.width;
  if (x0 - radius < 0 || y0 - radius < 0 || x0 + radius + 1 >= width ||
      y0 + radius + 1 >= f.part.height) {
    return false;
  }
  const double fx = c.x() - floor_x, fy = c.y() - floor_y;
  const double w[4] = {(1 - fy) * (1 - fx), (1 - fy) * fx, fy * (1 - fx), fy * fx};
  const float* at = &f.pixels[4 * static_cast<size_t>(y0 * width + x0)];
#if CV_SIMD128
  // The same sums in float, four channels at once: d = (r, dr/dx, dr/dy, 0), and the two columns
  // w d dr/dx and w d dr/dy of the outer product (float's rounding, 1e-7 of the sums, moves the
  // converged centre by far less than the fit's 1e-4 px steps).
  cv::v_float32x4 wk[4];
  for (int k = 0; k < 4; ++k) wk[k] = cv::v_setall_f32(static_cast<float>(w[k]));
  cv::v_float32x4 by_x = cv::v_setzero_f32(), by_y = cv::v_setzero_f32();
  // The four taps of c + x and of c - x from one pointer each (an index a tap cost three
  // instructions of address arithmetic).
  const ptrdiff_t tap[4] = {0, 4, 4 * static_cast<ptrdiff_t>(width), 4 * (width + 1)};
  for (const DiscOffset& o : offsets) {
    const float* plus = at + 4 * static_cast<ptrdiff_t>(o.index);
    const float* minus = at - 4 * static_cast<ptrdiff_t>(o.index);
    cv::v_float32x4 d = cv::v_setzero_f32();
    for (int k = 0; k < 4; ++k) {
      d = cv::v_muladd(wk[k], cv::v_load(plus + tap[k]) - cv::v_load(minus + tap[k]), d);
    }
    const cv::v_float32x4 wd = d * cv::v_setall_f32(o.wf);
    by_x = cv::v_muladd(wd, cv::v_setall_f32(cv::v_extract_n<1>(d)), by_x);
    by_y = cv::v_muladd(wd, cv::v_setall_f32(cv::v_extract_n<2>(d)), by_y);
  }
  float sx[4], sy[4];
  cv::v_store(sx, by_x);
  cv::v_store(sy, by_y);
  *h << sx[1], sx[2], sx[2], sy[2];
  *g << sx[0], sy[0];
  return true;
#else
  const int corner[4] = {0, 1, width, width + 1};
  double hxx = 0, hxy = 0, hyy = 0, gx = 0, gy = 0;
  for (const DiscOffset& o : offsets) {
    double d[3] = {0, 0, 0};  // the image and its gradients at c + x less those at c - x
    for (int k = 0; k < 4; ++k) {
      const float* plus = at + 4 * (o.index + corner[k]);
      const float* minus = at + 4 * (corner[k] - o.index);
      for (int i = 0; i < 3; ++i) d[i] += w[k] * (plus[i] - minus[i]);
    }
    hxx += o.w * d[1] * d[1];
    hxy += o.w * d[1] * d[2];
    hyy += o.w * d[2] * d[2];
    gx += o.w * d[1] * d[0];
    gy += o.w * d[2] * d[0];
  }
  *h << hxx, hxy, hxy, hyy;
  *g << gx, gy;
  return true;
#endif
}

bool symmetric_centre(const cv::Mat& image, int radius, double tolerance, Eigen::Vector2d* centre) {
  // The gradients a pixel inside the image's edge, from the pixels around them.
  thread_local FitImage f;
  fit_image(image, cv::Rect(1, 1, image.cols - 2, image.rows - 2), &f);
  // The offsets for this radius and width, made once (their Gaussian weights: 190 exp a patch).
  thread_local std::vector<DiscOffset> offsets;
  thread_local int offsets_radius = -1, offsets_width = -1;
  if (radius != offsets_radius || f.part.width != offsets_width) {
    offsets = half_disc(radius, f.part.width);
    offsets_radius = radius;
    offsets_width = f.part.width;
  }
  const Eigen::Vector2d start = *centre;
  Eigen::Vector2d c = start;
  for (int it = 0; it < 30; ++it) {
    Eigen::Matrix2d h;
    Eigen::Vector2d g;
    if (!symmetry_sums(f, offsets, radius, c, &h, &g)) return false;
    if (!(std::abs(h.determinant()) > 1e-12)) return false;
    const Eigen::Vector2d step = -h.ldlt().solve(g);
    c += step;
    if (!((c - start).norm() < 0.5 * radius)) return false;
    if (step.norm() < tolerance) break;
  }
  *centre = c;
  return true;
}

// Half-size of the window at corner (r, c): a fraction of the distance to its nearest neighbour.
int window_at(const BoardSpec& board, const std::vector<Eigen::Vector2d>& corners, int r, int c,
              const CornerRefineOptions& options) {
  double nearest = 1e30;
  for (const auto& [dr, dc] : {std::pair{0, 1}, {0, -1}, {1, 0}, {-1, 0}}) {
    if (r + dr < 0 || r + dr >= board.rows || c + dc < 0 || c + dc >= board.cols) continue;
    nearest = std::min(nearest,
                       (corners[board.index(r + dr, c + dc)] - corners[board.index(r, c)]).norm());
  }
  return std::clamp(static_cast<int>(options.window_factor * nearest), 2, options.max_window);
}

// The corner in `image` (the patch over the fit's region, in its pixels) from the start
// *in_image, by `fit` (the symmetry fit to steps of `tolerance` pixels); false when it does not
// converge.
bool fit_in_patch(const cv::Mat& image, int window_patch, CornerFit fit, double tolerance,
                  Eigen::Vector2d* in_image) {
  if (fit == CornerFit::kSymmetry) {
    return symmetric_centre(image, window_patch, tolerance, in_image);
  }
  std::vector<cv::Point2f> point = {
      cv::Point2f(static_cast<float>(in_image->x()), static_cast<float>(in_image->y()))};
  cv::cornerSubPix(image, point, cv::Size(window_patch, window_patch), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  *in_image = Eigen::Vector2d(point[0].x, point[0].y);
  return true;
}

// The corner in one patch from `start` (patch pixels): the symmetry fit first over the region
// for moves of up to kFitMove pixels (the fit's start is the previous estimate: on the real sets
// and the sweep's renders the corner moves less), again over the region for half a window when
// it leaves that one (the fit's own limit; the same samples, so the same result); cornerSubPix
// over the whole patch. `coarse` (the straight pass before the bent one, whose result only
// bends and starts the bent patch): bilinear, the raw blur's curvature left (about 0.01 px) and
// the fit's steps to 0.01 px. False when it does not converge.
bool fit_patch(const cv::Mat& gray, const Camera& camera, const TangentPatch& patch,
               const PatchBend& bend, const CornerRefineOptions& options, int window_patch,
               double blur_sigma_px, bool coarse, const Eigen::Vector2d& start,
               BlurredWindow* blurred, Eigen::Vector2d* in_patch) {
  const int full_move = (window_patch + 1) / 2;
  for (const int move : {std::min(kFitMove, full_move), full_move}) {
    const cv::Rect region = options.fit == CornerFit::kSymmetry
                                ? fit_region(start, window_patch, move)
                                : cv::Rect(0, 0, patch.size, patch.size);
    cv::Mat image;
    Eigen::Vector2d shift;
    if (!sample_patch(gray, camera, patch, bend, options, blur_sigma_px, coarse, region, start,
                      blurred, &image, &shift)) {
      return false;
    }
    const Eigen::Vector2d tl(region.x, region.y);
    Eigen::Vector2d in_image = start - tl;
    if (fit_in_patch(image, window_patch, options.fit, coarse ? 1e-2 : 1e-4, &in_image)) {
      *in_patch = in_image + tl + shift;
      return true;
    }
    if (options.fit != CornerFit::kSymmetry || move == full_move) return false;
  }
  return false;
}

// One corner: `iterations` patches, each centred on the previous estimate, and bent along the
// board's lines through it (PatchBend) when `place` names the grid its neighbours are read from;
// *window: the corner's blurred raw pixels (made or extended here, kept for its next patch).
// False when a patch cannot be built or the corner runs away (more than half a window from its
// start).
bool refine_one(const cv::Mat& gray, const Camera& camera, int window,
                const CornerRefineOptions& options, int iterations, bool coarse,
                const GridPlace* place, BlurredWindow* blurred, Eigen::Vector2d* corner) {
  const int window_patch = static_cast<int>(std::lround(window * options.oversampling));
  // The blur stays well inside the window, away from the neighbouring corners.
  const double blur_sigma_px = std::min(options.blur_sigma_px, options.max_blur_fraction * window);
  const int half_size = window_patch + 2 +
                        static_cast<int>(std::ceil(options.oversampling * (1 + 3 * blur_sigma_px)));
  Eigen::Vector2d estimate = *corner;
  for (int it = 0; it < iterations; ++it) {
    // The first patch of a bent pass is at the grid's pixel, whose ray `place` holds.
    Eigen::Vector3d ray;
    const int k = place ? place->board.index(place->row, place->col) : 0;
    if (place && it == 0) {
      if (!place->rays.lifted[k]) return false;
      ray = place->rays.ray[k];
    } else if (!camera.lift(estimate, &ray)) {
      return false;
    }
    TangentPatch patch;
    if (!make_patch(camera, ray, options.oversampling, half_size, &patch)) return false;
    // Start at the current estimate's place in the patch (its centre up to the lift's error).
    const Eigen::Vector2d offset =
        patch.oversampling * (estimate - patch.centre_px) + Eigen::Vector2d::Constant(patch.centre);
    const PatchBend bend = place ? make_bend(patch, *place, offset) : PatchBend{offset};
    Eigen::Vector2d in_patch;
    if (!fit_patch(gray, camera, patch, bend, options, window_patch, blur_sigma_px, coarse, offset,
                   blurred, &in_patch)) {
      return false;
    }
    const Eigen::Vector2d q = bend.warp(in_patch);
    if (!patch.raw(patch.tangent(q.x(), q.y()), camera, &estimate)) return false;
  }
  if (!((estimate - *corner).norm() < 0.5 * window)) return false;
  *corner = estimate;
  return true;
}

// The bent pass (CornerRefineOptions::bend_lines): every corner the straight pass refined, once
// more in a patch bent along the lines through the straight pass's neighbours (a start's errors,
// up to cornerSubPix's window, would bend it wrongly). A corner whose bent patch fails is refined
// in a fine straight patch instead (when the straight pass was coarse), else keeps its straight
// result.
void refine_bent(const cv::Mat& gray, const BoardSpec& board, const Camera& camera,
                 const CornerRefineOptions& options, const std::vector<int>& windows,
                 const std::vector<bool>& refined, bool coarse, std::vector<BlurredWindow>* blurred,
                 std::vector<Eigen::Vector2d>* corners) {
  const GridRays straight = lift_grid(camera, *corners);
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const int k = board.index(r, c);
      if (!refined[k]) continue;
      const GridPlace place{board, straight, r, c};
      if (!refine_one(gray, camera, windows[k], options, 1, false, &place, &(*blurred)[k],
                      &(*corners)[k]) &&
          coarse) {
        refine_one(gray, camera, windows[k], options, 1, false, nullptr, &(*blurred)[k],
                   &(*corners)[k]);
      }
    }
  }
}

}  // namespace

std::string CornerRefineOptions::invalid_reason() const {
  if (max_window < 2) return "max_window must be >= 2";
  if (min_window < 2) return "min_window must be >= 2";
  if (!(window_factor > 0 && window_factor <= 0.5)) return "window_factor must be in (0, 0.5]";
  if (!(oversampling >= 1 && oversampling <= 8)) return "oversampling must be in [1, 8]";
  if (iterations < 1) return "iterations must be >= 1";
  if (!(blur_sigma_px >= 0 && blur_sigma_px <= 3)) return "blur_sigma_px must be in [0, 3]";
  if (!(max_blur_fraction >= 0 && max_blur_fraction <= 1)) {
    return "max_blur_fraction must be in [0, 1]";
  }
  if (interpolation != cv::INTER_LINEAR && interpolation != cv::INTER_CUBIC &&
      interpolation != cv::INTER_LANCZOS4) {
    return "interpolation must be 1 (bilinear), 2 (bicubic) or 4 (Lanczos)";
  }
  return "";
}

CornerRefineSummary refine_corners_gnomonic(const cv::Mat& gray, const BoardSpec& board,
                                            const Camera& camera,
                                            const CornerRefineOptions& options,
                                            std::vector<Eigen::Vector2d>* corners) {
  if (const std::string reason = options.invalid_reason(); !reason.empty()) {
    throw std::invalid_argument("corner refinement options: " + reason);
  }
  if (gray.type() != CV_32F) throw std::invalid_argument("corner refinement: gray must be CV_32F");
  if (static_cast<int>(corners->size()) != board.corner_count()) {
    throw EstimationError("corner refinement: " + std::to_string(corners->size()) +
                          " corners for a board of " + std::to_string(board.corner_count()));
  }
  // Windows from the input positions, so that every corner sees the same start.
  const std::vector<Eigen::Vector2d> start = *corners;
  CornerRefineSummary summary;
  std::vector<int> windows(corners->size());
  std::vector<bool> refined(corners->size(), false);
  std::vector<BlurredWindow> blurred(corners->size());
  // Before a bent pass the straight one is coarse (fit_patch), but not in the reference method.
  const bool coarse = options.bend_lines && options.fit == CornerFit::kSymmetry &&
                      options.interpolation != cv::INTER_LANCZOS4;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.cols; ++c) {
      const int k = board.index(r, c);
      windows[k] = window_at(board, start, r, c, options);
      if (windows[k] < options.min_window) {
        ++summary.small;
      } else if (refine_one(gray, camera, windows[k], options, options.iterations, coarse, nullptr,
                            &blurred[k], &(*corners)[k])) {
        ++summary.refined;
        refined[k] = true;
      } else {
        ++summary.kept;
      }
    }
  }
  if (options.bend_lines) {
    refine_bent(gray, board, camera, options, windows, refined, coarse, &blurred, corners);
  }
  return summary;
}

double grid_roughness(const BoardSpec& board, const std::vector<Eigen::Vector2d>& corners) {
  double sum = 0;
  int count = 0;
  const auto add = [&](int r, int c, int dr, int dc) {
    const auto at = [&](int i) { return corners[board.index(r + i * dr, c + i * dc)]; };
    sum += (at(0) - 3 * at(1) + 3 * at(2) - at(3)).squaredNorm();
    ++count;
  };
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c + 3 < board.cols; ++c) add(r, c, 0, 1);
  }
  for (int c = 0; c < board.cols; ++c) {
    for (int r = 0; r + 3 < board.rows; ++r) add(r, c, 1, 0);
  }
  return count > 0 ? sum / count : 0.0;
}

bool choose_smoother_grid(const BoardSpec& board, const std::vector<Eigen::Vector2d>& second,
                          std::vector<Eigen::Vector2d>* first) {
  if (!(grid_roughness(board, second) < grid_roughness(board, *first))) return false;
  *first = second;
  return true;
}

}  // namespace omni3d
