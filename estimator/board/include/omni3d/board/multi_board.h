#pragma once
// Several checkerboards in one raw omnidirectional image (paper Tables 4 and 5: five boards in a
// room). Each expected board is named and identified by its inner size, so the sizes must be
// distinct (cols x rows and rows x cols count as the same size); with cols + rows odd the corner
// order is unambiguous too (board_detect.h).
//
// Method, on top of the single-board detector's perspective views (board_detect.h):
// 1. Views centred on the strongest saddle-point clusters, then the ring of views around the
//    mirror axis. In each view cv::findChessboardCornersSB with CALIB_CB_LARGER returns a grid of
//    ANY size (at least the smallest expected side); its size names the board.
// 2. A grid is accepted only when the board's white margin surrounds it: samples
//    `margin_check_squares` beyond its outer corners (through the grid's homography in the view)
//    must all be light. A part of a larger board, or a board cut by the view's edge, fails this.
// 3. The accepted board's corners go back to raw pixels, are ordered (order_board_corners) and
//    refined by refine_corners and refine_corners_gnomonic, exactly as the single-board detector
//    does. Its region (the board plus `blank_squares` around it) is then blanked (filled with the
//    mean of the pixels around it) in the image the next views are sampled from, and the same
//    view is searched again for more boards; the saddle clusters are recomputed after each round.
//
//   MultiBoardDetector detector({{"grid1", {9, 6, 0.1}}, {"grid2", {8, 5, 0.1}}}, {});
//   MultiBoardDetection d = detector.detect(image);
//   for (const auto& b : d.boards)  b.found ? use(b.corners_px) : report(b.reason);
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "omni3d/board/board.h"
#include "omni3d/board/board_detect.h"

namespace omni3d {

struct ExpectedBoard {
  std::string name;  // e.g. the scene object's name
  BoardSpec spec;    // inner size identifies it; square_m is carried along for the caller
};

struct MultiBoardOptions {
  // Camera model, view ring, candidate views, cornerSubPix window: as for one board
  // (candidates and try_raw are not used; see saddle_views below).
  BoardDetectionOptions views;
  int saddle_views = 4;  // views at the strongest saddle clusters per round (+ boards missing)
  int rounds = 4;        // rounds of saddle-cluster views (stops early when one finds nothing)
  int max_grids_per_view = 6;          // findChessboardCornersSB calls per view after the first
  double margin_check_squares = 1.25;  // where the light margin is checked, squares beyond the
                                       // outer inner corners (the board's margin must exceed
                                       // margin_check_squares - 1 squares)
  double blank_squares = 1.6;          // blanked region: the grid plus this many squares around
  std::string invalid_reason() const;
};

struct MultiBoardDetection {
  std::vector<BoardDetection> boards;  // one per expected board, in the expected order
  std::vector<std::string> rejected;   // grids seen but not accepted, and why ("7x5 grid: ...")
  int views_searched = 0;
  int found_count() const;
};

class MultiBoardDetector {
 public:
  // Throws EstimationError when two boards share an inner size, std::invalid_argument when an
  // option is invalid.
  MultiBoardDetector(std::vector<ExpectedBoard> boards, MultiBoardOptions options);

  MultiBoardDetection detect(const cv::Mat& image) const;

  const std::vector<ExpectedBoard>& boards() const { return boards_; }

 private:
  std::vector<ExpectedBoard> boards_;
  MultiBoardOptions options_;
};

}  // namespace omni3d
