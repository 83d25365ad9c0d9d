#pragma once
// The map folder of `omni3d slam SEQ --save-map MAP` and `omni3d slam SEQ2 --map MAP --localise`
// (docs/slam.md "Map format"), version kSlamMapVersion:
//
//   MAP/.omni3d-output  the marker: omni3d wrote the folder (and may replace it as a whole)
//   MAP/map.json        {"format": "omni3d slam map", "version": 1, "features": "sift",
//                        "keyframes": [{"frame", "t", "segment",
//                                       "low_from_world": {"rotation": [w, x, y, z],
//                                                          "translation": [x, y, z]}}],
//                        "landmarks": [{"point": [x, y, z],
//                                       "observations": [[keyframe, sensor, u, v], ...]}]}
//                       sensor 0 = low, 1 = high; world = the first low frame of the mapping run
//   MAP/features.yml    OpenCV FileStorage (matrices in base64): "version", and "keyframes", one
//                       map per keyframe of map.json, each with "low" and "high": the features of
//                       that sensor that observe a landmark: "keypoints" (N x 7: x, y, size,
//                       angle, response, octave, class_id, as cv::KeyPoint), "bearings" (N x 3,
//                       unit, in the sensor frame), "descriptors" (N rows), "landmarks" (N
//                       indices into map.json's landmarks)
//   MAP/stereo_calib.yaml  the stereo calibration the map was made with (stereo_calib_file.h);
//                       a map saved before issue 28 has it as MAP/rig.yaml, still read
//
// Reading checks every key (an InputError names the file and the key), the version, that the map
// was made with `rig` and `features` (the run's), and that the parts agree
// (FixedSlamMap::invalid_reason).
#include <filesystem>
#include <string>

#include "omni3d/model/stereo_rig.h"
#include "omni3d/slam/stereo_slam.h"

namespace omni3d::pipelines {

inline constexpr int kSlamMapVersion = 1;

struct SlamMapFolder {
  FixedSlamMap map;
  StereoRig rig;
  std::string features;  // the detector's name (sift, orb, akaze): descriptors of one kind
};

// Through a StagingDir (checked as an output folder named by `flag`): the folder appears, or is
// replaced, only when complete.
void write_slam_map(const std::filesystem::path& folder, const SlamMapFolder& map,
                    const std::string& flag);
SlamMapFolder read_slam_map(const std::filesystem::path& folder, const StereoRig& rig,
                            const std::string& features);

// InputError naming MAP/stereo_calib.yaml and the part (low, high, high_from_low) when the map's
// calibration is not `rig` (the --stereo-calib and --calib-* of the run): parameters within 1e-6
// relative, poses 1e-6 m / rad.
void check_same_rig(const std::filesystem::path& folder, const StereoRig& map_rig,
                    const StereoRig& rig);

}  // namespace omni3d::pipelines
