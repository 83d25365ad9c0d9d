#pragma once
// cv::findChessboardCornersSB as every omni3d search calls it: the same arguments and result, with
// the calling thread's cv::theRNG() set for the call to the state a new thread's RNG starts from
// (cv::RNG's default) and restored after it.
//
// Why: findChessboardCornersSB draws from cv::theRNG() (its FLANN k-d trees shuffle with
// cv::randShuffle), an RNG per thread that every call advances. Unpinned, whether a borderline
// board is found depends on which images the same thread searched before: on
// tests/data/realdata/fisheye/Fisheye190deg/Fisheye190deg5.jpg the exhaustive search finds the
// 7 x 6 board for 3 of 40 RNG seeds. A set detected on two threads (or one image detected alone
// rather than in its set) then gave different corners from run to run. Pinned, the result is a
// function of the image and the arguments only (OpenCvSb.ResultDoesNotDependOnTheThreadsRng).
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace omni3d {

// cv::findChessboardCornersSB(image, pattern, *corners, flags, *meta), pinned as above.
bool find_chessboard_corners_sb(const cv::Mat& image, cv::Size pattern,
                                std::vector<cv::Point2f>* corners, int flags, cv::Mat* meta);

}  // namespace omni3d
