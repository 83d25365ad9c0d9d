#pragma once
// Every number reported in section 5 of the paper (Boutteau et al. 2010), as named constants, so
// that stages put the paper's value beside ours by name and never by retyping it:
//
//   table.rows.push_back({"Mean error (px)", paper::kTable1MeanErrorPx, our_mean});
//
// Units as printed in the paper (pixels, millimetres, percent).
#include <array>

namespace omni3d::paper {

// Table 1: calibration on synthetic (POV-Ray) images, 150 points, pixels.
inline constexpr double kTable1MeanErrorPx = 0.24;
inline constexpr double kTable1StdErrorPx = 0.11;
inline constexpr int kTable1NumPoints = 150;

// Table 2: calibration on real images (held-out set), pixels.
inline constexpr double kTable2MeanErrorPx = 0.44;
inline constexpr double kTable2StdErrorPx = 0.26;

// Table 3: relative pose of the two sensors on synthetic images (true baseline 100 mm, sensors
// aligned): rotation matrix (row major) and translation in mm; the norm error of T is 0.05 %.
inline constexpr std::array<double, 9> kTable3Rotation = {1.0000,  -0.0001, 0.0006,  //
                                                          0.0001,  1.0000,  0.0005,  //
                                                          -0.0006, -0.0005, 1.0000};
inline constexpr std::array<double, 3> kTable3TranslationMm = {-0.413, 0.142, 99.948};
inline constexpr double kTable3TrueBaselineMm = 100.0;
inline constexpr double kTable3TranslationNormMm = 99.95;       // as stated in the text
inline constexpr double kTable3TranslationNormErrorPct = 0.05;  // as stated in the text

// Table 4: displacement along a graduated rail on real images, mm: true and estimated.
inline constexpr std::array<double, 6> kTable4DisplacementMm = {100, 200, 300, 400, 500, 600};
inline constexpr std::array<double, 6> kTable4EstimatedMm = {100.13, 200.77, 296.48,
                                                             393.66, 494.70, 594.60};
inline constexpr double kTable4MaxErrorPct = 0.9;  // "less than 0.9 %" in the text

// Table 5: triangulation of five grids on three walls (real images), mm.
inline constexpr int kTable5NumGrids = 5;
inline constexpr std::array<double, 5> kTable5MeanErrorMm = {5.843, 15.529, 13.182, 3.794, 12.872};
inline constexpr std::array<double, 5> kTable5StdErrorMm = {2.616, 4.500, 2.420, 2.504, 7.485};
// Relative 3D error stated in the text: about 1 % at 1 m and about 10 % at 10 m.
inline constexpr double kTriangulationErrorPctAt1m = 1.0;
inline constexpr double kTriangulationErrorPctAt10m = 10.0;

// Section 5.4: SLAM on a 30 m real sequence; mean error about 12 %.
inline constexpr double kSlamSequenceLengthM = 30.0;
inline constexpr double kSlamMeanErrorPct = 12.0;

// Section 5.2: baseline of the synthetic stereo set-up, metres.
inline constexpr double kSyntheticBaselineM = 0.10;

}  // namespace omni3d::paper
