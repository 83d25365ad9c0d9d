#pragma once
// Sub-pixel refinement of checkerboard corners in a raw omnidirectional image, in local
// perspective (gnomonic) patches.
//
// In the raw image the board's edges are arcs, not the straight lines of cv::cornerSubPix's
// model, which biases it (~0.05-0.09 px on noise-free renders). Under a central camera model a
// board line is a great circle of the viewing sphere, so in the gnomonic projection onto the plane
// tangent to the sphere at the corner's bearing it is straight again (exactly with the sensor's
// exact model; nearly so with an approximate one over a patch of a few pixels). Per corner:
//   1. lift the pixel to its bearing d; J = d pixel / d (tangent-plane coordinates) at d; the
//      patch is the tangent plane seen through J^-1 (so that it looks like the raw image
//      locally, `oversampling` patch pixels per raw pixel), its map to raw pixels projected
//      through the model at every 4th patch pixel and cubic between (at most 7e-5 px from the
//      projection on tests/data/realdata: issue 26);
//   2. the blurred patch (a Gaussian of blur_sigma_px raw pixels), by default (interpolation 2,
//      issue 26's refinefast) without resampling the raw image: the raw image is blurred once
//      per corner in raw space around it (shared by its patches), sampled bicubically through
//      the map over the part the fit reads, and what a raw-space blur does differently from a
//      patch-space one undone to first order in the map's curvature (a covariance varying
//      across the patch, a skew, a shift: about 0.01-0.02 px on the sweep's mirror renders
//      left in, 0.0002 px at most after; see undo_raw_blur_curvature); the reference
//      (interpolation 4: the raw image Lanczos-resampled over the whole patch, then blurred in
//      patch space) is kept for the tests: corners within 0.0007 px of it on noise-free renders;
//   3. find the corner in the blurred patch: by default the centre of point symmetry (two
//      straight lines crossing make a pattern point-symmetric about the crossing under any
//      perspective; Gauss-Newton on sum w (I(c+x) - I(c-x))^2, over a region for moves within
//      about a pixel first), or cv::cornerSubPix; map the result back through the same model;
//   4. repeat from the refined corner (`iterations`; once by default);
//   5. (bend_lines) once more in a patch bent so that the board's two lines through the corner,
//      parabolas through it and two neighbours each (from step 4's grid), are straight in it: a
//      board line is straight in the tangent plane only under the exact central model, and its
//      curve under the detector's approximate one (xi = 1 from the mirror circle) biased the fit
//      by about 0.007 px on clean renders of mirrors unlike ours (issue 26; CornerRefineBend).
//      Steps 1-4 are then coarse (bilinear, no curvature correction, map nodes every 8 patch
//      pixels, steps to 0.01 px): they only bend and start this pass.
// CPU per corner against the reference method (build/tests/bench/refine_bench, issue 26
// refinefast): VMRImage3 130 -> 53 us (two patches), Fisheye1_1 68 -> 44 us (one), a 1024 x 1024
// render 126 -> 52 us; the degradation sweep's mean of point means 0.035413 -> 0.035268 px (144
// of 144 checks), the real sets' calibration rms and recall unchanged (docs/realdata.md). Then
// (issue 26 refinehalf) the same method at under half that CPU, on the same machine beside
// refinefast's build: VMRImage3 55 -> 25 us, Fisheye1_1 40 -> 18 us, the render 53 -> 25 us
// (the map in float, bicubic samples, the blur, the Sobel gradients and the Gauss-Newton sums
// four at a time in SIMD, a smaller first fit region); every sweep point's mean within 5e-8 px.
//
//   refine_corners_gnomonic(gray, board, camera, {}, &corners);   // gray: float image
//
// An optional choice between refinements (choose_smoother_grid; off in the detector since issue
// 26: the gnomonic grid measured better against truth at every point of the degradation sweep, and
// on a board near the rim of a mirror unlike ours the smoother grid was cornerSubPix's, 0.064 px
// from the truth against 0.015): a board's corners lie on
// smooth curves, so the third differences of the corners along its rows and columns (zero for any
// mapping that is quadratic along them) measure what the refinement added that is not smooth:
// noise, and biases that alternate with the corners' colour polarity (an illumination gradient
// across a patch, JPEG blocks); but a bias that varies smoothly along the board (cornerSubPix's on
// curved edges) is invisible to them. Measured against truth over blur, noise, JPEG, distance,
// tilt and mirrors: scenarios/corners/.
#include <Eigen/Core>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/board/board.h"
#include "omni3d/model/unified_camera.h"

namespace omni3d {

// How the corner is found in the patch.
enum class CornerFit {
  kCornerSubPix,  // cv::cornerSubPix (gradients orthogonal to the corner direction)
  kSymmetry,      // the centre of point symmetry of the patch (Gauss-Newton)
};

struct CornerRefineOptions {
  CornerFit fit = CornerFit::kSymmetry;
  int max_window = 7;  // half-size limit of the window, raw pixels
  // Window half-size / distance to the nearest grid neighbour. 0.5 (was 0.35, issue 26): the
  // whole checkerboard is point-symmetric about each corner, so the window may reach halfway to
  // the neighbours; on boards tilted 60 deg (whose nearest neighbour is the foreshortened one)
  // the worst board's mean error fell from 0.025 to 0.020 px; with the bent pass, against main
  // in degradation_sweep.yaml: lower at 34 of 48 points, 0.0023 px higher at most (vignetting).
  double window_factor = 0.5;
  // Corners with a smaller window keep their input. 2 (every window): the point-symmetry fit
  // gains on small boards too (issue 12: degradation_sweep at 1.0 / 1.5 m, mean 0.083 -> 0.044 /
  // 0.206 -> 0.068 px against truth; tilt 65 deg p95 0.70 -> 0.14 px; real MiniOmni calibration
  // rms 0.469 -> 0.444 px). 4 was measured when the patch fit was cornerSubPix's.
  int min_window = 2;
  double oversampling = 1.5;  // patch pixels per raw pixel (>= 1)
  // Patches re-centred on the refined corner (>= 1). 1 (was 2, issue 26): a board line is straight
  // in the plane tangent at any bearing near the corner, so the second patch gained nothing: in
  // degradation_sweep.yaml the mean error was lower at 46 of 59 points, 0.00028 px higher at most
  // (mean of the points' means 0.03571 -> 0.03566 px); the real sets' calibration rms and recall
  // unchanged (realdata_detect); the refinement half (Fisheye1: 11 -> 5.7 ms per image).
  int iterations = 1;
  // Gaussian blur of the patch before cornerSubPix (sigma in raw pixels; 0: none). An X-junction
  // is point-symmetric, so a symmetric blur keeps its centre while smoothing the box-filtered
  // edges that bias cornerSubPix's gradients.
  double blur_sigma_px = 2.5;
  double max_blur_fraction = 0.35;  // the blur's sigma is at most this fraction of the window
  // How the patch is sampled (cv::remap's codes): 2 (default) bicubic, 1 bilinear, of the raw
  // image blurred once per corner in raw space, its curvature's effect undone (step 2 above);
  // 4: the reference, the raw image Lanczos-resampled over the whole patch (resample_lanczos4)
  // and blurred in patch space (the method before issue 26's refinefast: 2-3 times the CPU, the
  // same corners within 0.0002 px per sweep point; tests compare the two).
  int interpolation = 2;
  // Then the bent pass (step 5 above): the model's residual curvature (an approximate model, a
  // camera off the mirror's focus) taken out along the board's lines.
  bool bend_lines = true;
  std::string invalid_reason() const;
};

// Statistics of one refinement, for reports and tests.
struct CornerRefineSummary {
  int refined = 0;  // corners moved by the gnomonic refinement
  int kept = 0;     // corners left as they were (no ray, patch off the image, or a run-away move)
  int small = 0;    // corners left as they were because their window is below min_window
};

// Refines `corners` (BoardSpec order, raw pixels) in gnomonic patches under `camera`; corners the
// model cannot lift, or whose patch leaves the image, keep their input position. gray: CV_32F.
CornerRefineSummary refine_corners_gnomonic(const cv::Mat& gray, const BoardSpec& board,
                                            const UnifiedCamera<double>& camera,
                                            const CornerRefineOptions& options,
                                            std::vector<Eigen::Vector2d>* corners);

// The raw image (CV_32F) at every point of a map (CV_32F, raw pixels) by Lanczos-4 interpolation
// (8 x 8 taps, OpenCV's kernel) with weights at 1/1024 pixel steps: cv::remap's INTER_LANCZOS4
// rounds its coordinates to 1/32 pixel, and its 64 weights per point are table reads (2-3 times
// slower on the patches; issue 26). False, with `out` undefined, when a point's taps leave the
// image.
bool resample_lanczos4(const cv::Mat& gray, const cv::Mat& map_x, const cv::Mat& map_y,
                       cv::Mat* out);

// The roughness of a grid (BoardSpec order, pixels): the mean squared third difference
// c[i] - 3 c[i+1] + 3 c[i+2] - c[i+3] along every row and column (px^2, both axes; its
// noise-only value is 40 sigma^2 for independent corner errors of sigma per axis). 0 when no line
// has 4 corners.
double grid_roughness(const BoardSpec& board, const std::vector<Eigen::Vector2d>& corners);

// Of two refinements of one grid, the smoother (grid_roughness); `first` on a tie. Returns whether
// `second` was chosen.
bool choose_smoother_grid(const BoardSpec& board, const std::vector<Eigen::Vector2d>& second,
                          std::vector<Eigen::Vector2d>* first);

}  // namespace omni3d
