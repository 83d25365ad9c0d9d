#pragma once
// The stereo SLAM of section 4: per frame, features and stereo matches (omni3d_features), the
// motion from the last keyframe (absolute pose from its landmarks, or the paper's essential matrix
// with eq 18's scale), keyframes, a local bundle adjustment over a sliding window, and a global
// one at the end. A frame that cannot be used is reported and skipped; when tracking against the
// last keyframe fails the older keyframes are tried (relocalised), and when all fail tracking is
// re-initialised at the last pose in a new map segment (lost). Nothing here reads truth.
//
//   StereoSlam slam(rig, SlamOptions{});
//   for (frame ...) { FrameLog log = slam.track(i, t, front_end.features(low_img, high_img)); }
//   slam.finish();                                   // global BA
//   eval::Trajectory tum = slam.trajectory();        // world_from_low, world = first low frame
//
// With the physical (non-central) models (set_physical, issue 25) every bearing is a ray with its
// own origin on the mirror: the stereo matches are triangulated between the rays' origins, the
// motion is OpenGV's GP3P on rays of both sensors and both origins, and the BA reprojects through
// the physical models. The paper's essential-matrix initialisation still takes the rays'
// directions as central bearings.
#include <memory>
#include <string>
#include <vector>

#include "omni3d/eval/trajectory.h"
#include "omni3d/features/features.h"
#include "omni3d/features/stereo_matching.h"
#include "omni3d/features/temporal_matching.h"
#include "omni3d/io/enum_names.h"
#include "omni3d/model/physical_rig.h"
#include "omni3d/model/stereo_rig.h"
#include "omni3d/slam/absolute_pose.h"
#include "omni3d/slam/bundle_adjustment.h"
#include "omni3d/slam/motion_essential.h"
#include "omni3d/slam/odometry.h"
#include "omni3d/slam/slam_map.h"

namespace omni3d {

enum class MotionInitialisation {
  kAbsolutePose,  // P3P / GP3P on the last keyframe's landmarks (OpenGV)
  kEssential,     // the paper: E on bearings at k-1, k, scale from eq 18
};
const EnumNames<MotionInitialisation>&
motion_initialisation_names();  // "absolute_pose", "essential"
// std::invalid_argument for a name not in the table.
MotionInitialisation motion_initialisation_from_string(const std::string& name);
std::string to_string(MotionInitialisation m);

struct SlamOptions {
  StereoMatchOptions stereo;
  double temporal_ratio = 0.8;  // ratio test of the temporal matches
  int norm_type = 4;            // cv::NORM_L2 (SIFT); cv::NORM_HAMMING = 6 for ORB/AKAZE
  MotionInitialisation initialisation = MotionInitialisation::kAbsolutePose;
  AbsolutePoseOptions absolute;
  EssentialMotionOptions essential;
  int min_features = 40;        // per image, else the frame is skipped
  int min_stereo_matches = 15;  // else the frame is skipped
  int min_inliers = 15;         // tracked landmarks needed to accept a motion
  // Keyframes, after ORB-SLAM's and basalt's criteria: a tracked frame that moved less than the
  // minimum since the last keyframe (standing still) is never one; otherwise it is one when it
  // moved or turned beyond the maximum, when it tracks fewer than keyframe_min_tracked landmarks,
  // or when it tracks less than keyframe_tracked_ratio of the last keyframe's landmarks (the view
  // has changed). Other frames are tracked against the last keyframe's landmarks and keep their
  // pose relative to it; they add nothing to the map and to the BA.
  double keyframe_min_translation_m = 0.05;
  double keyframe_min_rotation_rad = 0.05;
  double keyframe_max_translation_m = 1.0;
  double keyframe_max_rotation_rad = 0.25;
  int keyframe_min_tracked = 100;
  double keyframe_tracked_ratio = 0.5;
  int local_window = 5;          // keyframes optimised by the local BA
  int relocalise_keyframes = 5;  // older keyframes tried when the last one fails
  // When those fail too: place recognition (the loop closure's vote, loop_min_votes) over the rest
  // of the map, then the absolute pose on the winner's landmarks, before a new segment is begun;
  // and each keyframe of a segment begun so searches the map before it (rejoin_segment).
  bool relocalise_in_map = true;
  BundleAdjustmentOptions bundle;  // robust loss, iterations (variable_keyframes unused)
  bool local_bundle_adjustment = true;
  // Loop closure: each new keyframe votes (nearest descriptors, ratio test) among the keyframes at
  // least loop_min_separation older; the winner with loop_min_votes is checked geometrically
  // (absolute pose on its landmarks, loop_min_inliers); then a pose graph spreads the correction,
  // the loop's landmarks are merged and a global BA runs.
  bool loop_closure = false;
  int loop_min_separation = 15;
  int loop_min_votes = 30;
  int loop_min_inliers = 30;
  int loop_query_features = 500;         // strongest features of the new keyframe that vote
  int loop_features_per_keyframe = 300;  // descriptors of each old keyframe in the vote
  // With odometry (set_odometry): a pose from vision whose motion from its keyframe differs from
  // the odometry's by more than this Mahalanobis distance (odometry_sigma) is refused.
  double odometry_gate = 8.0;
  // The gate's allowance for the error of the vision pose itself (before any refinement), added
  // in quadrature to the odometry's sigmas: the gate refuses gross errors (a pose 0.9 m off on
  // a 1 m step), not a vision pose a centimetre off a step whose odometry is good to a
  // millimetre sideways (a forward-looking wide-angle lens lost frames so).
  double odometry_gate_vision_m = 0.02;
  double odometry_gate_vision_rad = 0.01;
  // The odometry's factor between consecutive keyframes enters the local BA only where vision
  // ties them weakly: when they share fewer landmarks than this (a new segment shares none); the
  // global BA takes every factor. Where vision is good the local BA, and so which frames become
  // keyframes, is then that of vision alone: the odometry's weight there is negligible, yet its
  // factors nudged the map enough to change a borderline keyframe, and the façade's ATE moves by
  // millimetres with any such change (docs/slam.md). 0: never in the local BA.
  int odometry_local_ba_below_shared = 200;
  std::string invalid_reason() const;
};

enum class TrackState { kInitialised, kTracking, kRelocalised, kLost, kSkipped };
std::string to_string(TrackState s);  // "initialised", "tracking", "relocalised", "lost", "skipped"

struct FrameLog {
  int frame = -1;
  double t = 0;
  int features_low = 0, features_high = 0;
  int stereo_matches = 0;
  // low <-> low against the keyframe tracked from: of its features with a landmark (absolute
  // pose), of all of them (essential matrix)
  int temporal_matches = 0;
  int inliers = 0;  // landmarks consistent with the accepted motion
  bool keyframe = false;
  double ba_seconds = 0;  // local BA after this frame (0 when none)
  // CPU time of the tracking thread in the other stages (reported, never in a file; a loaded
  // machine does not inflate it): stereo matching; temporal matching and the motion (absolute pose
  // or essential matrix), over every keyframe tried; the motion-only BA of a frame that is no
  // keyframe.
  double stereo_seconds = 0, temporal_seconds = 0, pose_seconds = 0, refine_seconds = 0;
  TrackState state = TrackState::kSkipped;
  int loop_frame = -1;  // a loop closed at this keyframe: the frame of the keyframe it matched
  std::string message;  // why skipped / lost / relocalised
};

// A keyframe's features and the landmark each one observes (-1: none), as a saved map holds them.
struct SlamKeyframeFeatures {
  FrameFeatures features;
  std::vector<int> landmark_of_low, landmark_of_high;  // per feature of each sensor
};
// A map to localise in: its keyframes (poses), landmarks and the keyframes' features.
struct FixedSlamMap {
  SlamMap map;
  std::vector<SlamKeyframeFeatures> keyframes;  // one per map.keyframes
  // std::invalid_argument's text when the parts disagree (sizes, indices out of range), else "".
  std::string invalid_reason() const;
};

class StereoSlam {
 public:
  StereoSlam(const StereoRig& rig, const SlamOptions& options);
  // Localisation in a fixed map: each frame is located against the keyframe the last frame was
  // (its landmarks), and by place recognition over the whole map when that fails or tracks fewer
  // than keyframe_min_tracked; nothing is added to the map and nothing adjusted (no BA, no loop
  // closure); a frame not located is lost and has no pose. The absolute pose initialisation is
  // used whatever `options` says (a saved map has no stereo matches for the essential matrix).
  StereoSlam(const StereoRig& rig, const SlamOptions& options, FixedSlamMap map);
  bool localising() const { return localise_; }
  // Every keyframe's features and landmarks, for saving the map.
  std::vector<SlamKeyframeFeatures> keyframe_features() const;

  FrameLog track(int frame, double t, const FrameFeatures& features);
  // A frame whose images could not be read or used at all.
  FrameLog skip(int frame, double t, const std::string& why);
  // The global bundle adjustment over every keyframe.
  BundleAdjustmentReport finish();
  // Wheel odometry as the motion prior (issue 23), before the first frame: it gates the poses
  // from vision, gives a pose to the frames that vision cannot (skipped, lost: the new segment
  // starts there), and ties consecutive keyframes in the local and global BA.
  void set_odometry(Odometry odometry);
  // The physical models of both sensors and their relative pose, before the first frame: each
  // frame's features are lifted through them (lift_physical; those that do not lift are dropped),
  // and the rig of the constructor then serves only for its unified models' gates (pixels to
  // radians); its high_from_low is this rig's.
  void set_physical(const PhysicalRig& rig);
  bool physical() const { return options_.bundle.physical != nullptr; }

  // world_from_low of every frame that has a pose, world = the low sensor at the first one.
  eval::Trajectory trajectory() const;
  const SlamMap& map() const { return map_; }
  const std::vector<BundleAdjustmentReport>& local_reports() const { return local_reports_; }
  struct LoopClosure {
    int frame = -1, matched_frame = -1, inliers = 0, votes = 0;
    BundleAdjustmentReport global;
    // trajectory() up to this closure's frame: as it was, after the pose graph, after the BA.
    eval::Trajectory before, after_pose_graph, after;
  };
  const std::vector<LoopClosure>& loops() const { return loops_; }

 private:
  struct KeyframeData {
    FrameFeatures features;
    StereoMatches stereo;
    std::vector<int> stereo_of_low;     // index into stereo per low feature, or -1
    std::vector<int> landmark_of_low;   // landmark per low feature, or -1
    std::vector<int> landmark_of_high;  // landmark per high feature, or -1
    int landmarks = 0;                  // low features with a landmark
    // The features with a landmark, ascending: all that tracking against this keyframe can use
    // (the absolute pose), so the only ones its temporal matching takes.
    std::vector<int> low_with_landmark, high_with_landmark;
  };
  struct FramePose {
    int frame;
    double t;
    int keyframe;
    Rigid3d keyframe_from_low;
    std::vector<FrameObservation> observations;  // a frame that is no keyframe: what it tracked
  };
  struct Association {
    int low_feature, landmark;
  };
  struct Located {
    bool success = false;
    std::string why_not;
    Rigid3d world_from_low;
    int temporal_matches = 0;
    std::vector<Association> associations;  // inliers of the accepted pose
    double temporal_seconds = 0;            // of the matching (the rest of locate() is the motion)
  };

  Located locate(int ref, const FrameFeatures& cur, const StereoMatches& stereo) const;
  Rigid3d essential_motion(int ref, const KeyframeData& ref_data, const FrameFeatures& cur,
                           const StereoMatches& stereo, const std::vector<FeatureMatch>& low,
                           std::string* why_not, bool* ok) const;
  void add_keyframe(int frame, double t, const Rigid3d& world_from_low, FrameFeatures features,
                    StereoMatches stereo, const std::vector<Association>& associations);
  // Whether a frame tracked against keyframe `ref` at last_from_cur with `inliers` becomes one.
  bool needs_keyframe(int ref, const Rigid3d& last_from_cur, int inliers) const;
  double local_bundle_adjustment();
  // Landmarks that keyframes a and b both observe.
  int shared_landmarks(int a, int b) const;
  // Motion-only BA of a frame that is no keyframe, held to landmarks that `use` accepts (all when
  // empty); its pose is kept relative to its keyframe.
  void refine_frame(FramePose* pose, const std::vector<char>& use) const;
  // After keyframe k was added: place recognition, geometric check, pose graph, merge, global BA.
  bool close_loop(int k, std::string* message);
  int vote_loop_candidate(int k, int* votes) const;
  // Place recognition: the keyframe among 0..last_candidate that the strongest low descriptors
  // of `cur` vote for (at least loop_min_votes), or -1; *votes = the best count. The ratio test
  // against the descriptors of all those keyframes (the loop closure's), or within each keyframe
  // (relocalisation: neighbouring keyframes share landmarks, whose descriptors would fail it).
  int vote_keyframe(const SensorFeatures& cur, int last_candidate, int* votes,
                    bool within_each) const;
  // Place recognition over the keyframes older than `older_than`, then the absolute pose on the
  // winner's landmarks: the keyframe located against (*located), or -1 and *why.
  int relocalise_in_map(const FrameFeatures& cur, const StereoMatches& stereo, int older_than,
                        Located* located, std::string* why) const;
  // A segment begun by a loss (segment_ > 0) rejoins the map when its new keyframe k is located
  // by place recognition among the keyframes before the segment: the segment's keyframes and
  // landmarks are moved rigidly into the map's frame, the loop's landmarks merged, and the
  // segment takes the matched keyframe's.
  bool rejoin_segment(int k, std::string* message);
  // track() of a localising StereoSlam (log has the features and stereo matches).
  FrameLog localise(FrameLog log, const FrameFeatures& features, const StereoMatches& stereo);
  static void index_landmarks(KeyframeData* data);
  void correct_with_pose_graph(int j, int k, const Rigid3d& world_from_k);
  void merge_landmarks(int k, const std::vector<Association>& associations);
  Rigid3d world_from_keyframe(int k) const { return map_.keyframes[k].world_from_low(); }
  // The last pose moved by the odometry to time t; false without odometry there or a pose.
  bool predict(double t, Rigid3d* world_from_low) const;
  // "" when the pose from vision agrees with the odometry's motion from keyframe ref (or there
  // is no odometry), else why not.
  std::string odometry_disagreement(int ref, double t, const Rigid3d& world_from_low) const;
  Odometry odometry_;
  std::vector<RelativeMotion> motions_;
  // track() on features already lifted (lift_physical) when physical().
  FrameLog track_lifted(int frame, double t,
                        const FrameFeatures& features);  // between consecutive keyframes

  StereoRig rig_;
  SlamOptions options_;
  SlamMap map_;
  std::vector<KeyframeData> data_;
  std::vector<FramePose> poses_;
  std::vector<BundleAdjustmentReport> local_reports_;
  std::vector<LoopClosure> loops_;
  int segment_ = 0;
  bool lost_ = false;
  bool localise_ = false;
  int localise_ref_ = -1;  // localising: the keyframe the last frame was located against
};

// Each feature's pixel lifted through the physical model: bearings = its reflected ray's
// direction, origins = the ray's point on the mirror (sensor frame); a feature whose pixel does not
// see the mirror is dropped (keypoint, descriptor, bearing). Features that already have origins
// are returned as they are.
SensorFeatures lift_physical(const PhysicalCamera<double>& camera, const SensorFeatures& features);
FrameFeatures lift_physical(const PhysicalRig& rig, const FrameFeatures& features);

}  // namespace omni3d
