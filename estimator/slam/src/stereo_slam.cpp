#include "omni3d/slam/stereo_slam.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "omni3d/features/temporal_matching.h"
#include "omni3d/io/stopwatch.h"

namespace omni3d {
namespace {

Eigen::Vector2d pixel_of(const SensorFeatures& f, int i) {
  return Eigen::Vector2d(f.keypoints[i].pt.x, f.keypoints[i].pt.y);
}

std::vector<int> index_of_low(const StereoMatches& stereo, int low_size) {
  std::vector<int> of_low(low_size, -1);
  for (int s = 0; s < static_cast<int>(stereo.size()); ++s) of_low[stereo[s].low] = s;
  return of_low;
}

}  // namespace

template <typename Associations>
std::vector<FrameObservation> frame_observations(const FrameFeatures& features,
                                                 const StereoMatches& stereo,
                                                 const Associations& associations) {
  const std::vector<int> stereo_of_low = index_of_low(stereo, features.low.size());
  std::vector<FrameObservation> out;
  for (const auto& a : associations) {
    out.push_back({a.landmark, Sensor::kLow, pixel_of(features.low, a.low_feature)});
    const int s = stereo_of_low[a.low_feature];
    if (s >= 0) out.push_back({a.landmark, Sensor::kHigh, pixel_of(features.high, stereo[s].high)});
  }
  return out;
}

const EnumNames<MotionInitialisation>& motion_initialisation_names() {
  static const EnumNames<MotionInitialisation> names{
      {MotionInitialisation::kAbsolutePose, "absolute_pose"},
      {MotionInitialisation::kEssential, "essential"}};
  return names;
}

MotionInitialisation motion_initialisation_from_string(const std::string& name) {
  return motion_initialisation_names().parse(name, "initialisation");
}

std::string to_string(MotionInitialisation m) { return motion_initialisation_names().name(m); }

std::string to_string(TrackState s) {
  static const EnumNames<TrackState> names{{TrackState::kInitialised, "initialised"},
                                           {TrackState::kTracking, "tracking"},
                                           {TrackState::kRelocalised, "relocalised"},
                                           {TrackState::kLost, "lost"},
                                           {TrackState::kSkipped, "skipped"}};
  return names.name(s);
}

std::string SlamOptions::invalid_reason() const {
  if (min_inliers < 4) return "min_inliers must be >= 4";
  if (local_window < 1) return "local_window must be >= 1";
  if (relocalise_keyframes < 0) return "relocalise_keyframes must be >= 0";
  if (!(temporal_ratio > 0 && temporal_ratio <= 1)) return "temporal_ratio must be in (0, 1]";
  if (!(odometry_gate > 0)) return "odometry_gate must be > 0";
  if (odometry_local_ba_below_shared < 0) return "odometry_local_ba_below_shared must be >= 0";
  if (!(odometry_gate_vision_m >= 0 && odometry_gate_vision_rad >= 0)) {
    return "odometry_gate_vision_m and odometry_gate_vision_rad must be >= 0";
  }
  if (!(keyframe_tracked_ratio >= 0 && keyframe_tracked_ratio <= 1)) {
    return "keyframe_tracked_ratio must be in [0, 1]";
  }
  return "";
}

StereoSlam::StereoSlam(const StereoRig& rig, const SlamOptions& options)
    : rig_(rig), options_(options) {
  if (const std::string why = options.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("SlamOptions: " + why);
  }
}

FrameLog StereoSlam::skip(int frame, double t, const std::string& why) {
  FrameLog log;
  log.frame = frame;
  log.t = t;
  log.state = TrackState::kSkipped;
  log.message = why;
  Rigid3d predicted;
  if (!lost_ && predict(t, &predicted)) {  // no pose from vision: the odometry's
    const int k = poses_.back().keyframe;
    poses_.push_back({frame, t, k, world_from_keyframe(k).inverse() * predicted, {}});
    log.message += "; pose from the odometry";
  }
  return log;
}

void StereoSlam::set_odometry(Odometry odometry) {
  if (const std::string why = odometry.noise.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("Odometry: " + why);
  }
  odometry_ = std::move(odometry);
}

bool StereoSlam::predict(double t, Rigid3d* world_from_low) const {
  if (poses_.empty() || odometry_.empty()) return false;
  const FramePose& last = poses_.back();
  RelativeMotion m;
  if (!odometry_.motion(last.t, t, &m)) return false;
  *world_from_low = world_from_keyframe(last.keyframe) * last.keyframe_from_low * low_motion(m);
  return true;
}

std::string StereoSlam::odometry_disagreement(int ref, double t,
                                              const Rigid3d& world_from_low) const {
  RelativeMotion m;
  if (odometry_.empty() || !odometry_.motion(map_.keyframes[ref].t, t, &m)) return "";
  for (int i = 0; i < 6; ++i) {
    const double vision =
        i < 3 ? options_.odometry_gate_vision_m : options_.odometry_gate_vision_rad;
    m.sigma[i] = std::hypot(m.sigma[i], vision);
  }
  const double distance =
      relative_motion_residual(m, world_from_keyframe(ref), world_from_low).norm();
  if (distance <= options_.odometry_gate) return "";
  return "disagrees with the odometry (Mahalanobis distance " + std::to_string(distance) + ")";
}

SensorFeatures lift_physical(const PhysicalCamera<double>& camera, const SensorFeatures& features) {
  if (!features.origins.empty()) return features;
  SensorFeatures out;
  for (int i = 0; i < features.size(); ++i) {
    const cv::Point2f& pt = features.keypoints[i].pt;
    const std::optional<MirrorHit> ray = camera.lift(Eigen::Vector2d(pt.x, pt.y));
    if (!ray) continue;
    out.keypoints.push_back(features.keypoints[i]);
    out.descriptors.push_back(features.descriptors.row(i));
    out.bearings.push_back(ray->reflected);
    out.origins.push_back(ray->point);
  }
  return out;
}

FrameFeatures lift_physical(const PhysicalRig& rig, const FrameFeatures& features) {
  return {lift_physical(rig.low, features.low), lift_physical(rig.high, features.high)};
}

void StereoSlam::set_physical(const PhysicalRig& rig) {
  if (const std::string why = rig.low.invalid_reason() + rig.high.invalid_reason(); !why.empty()) {
    throw std::invalid_argument("PhysicalRig: " + why);
  }
  rig_.high_from_low = rig.high_from_low;
  options_.bundle.physical = std::make_shared<const PhysicalRig>(rig);
  options_.absolute.noncentral = true;  // GP3P: the rays have their own origins
}

FrameLog StereoSlam::track(int frame, double t, const FrameFeatures& features) {
  if (!physical()) return track_lifted(frame, t, features);
  return track_lifted(frame, t, lift_physical(*options_.bundle.physical, features));
}

FrameLog StereoSlam::track_lifted(int frame, double t, const FrameFeatures& features) {
  FrameLog log;
  log.frame = frame;
  log.t = t;
  log.features_low = features.low.size();
  log.features_high = features.high.size();
  if (std::min(log.features_low, log.features_high) < options_.min_features) {
    return skip(frame, t,
                "too few features (" + std::to_string(log.features_low) + " low, " +
                    std::to_string(log.features_high) + " high)");
  }
  Stopwatch watch(Stopwatch::kThreadCpu);
  StereoMatches stereo = match_stereo(features.low, features.high, rig_.high_from_low,
                                      options_.norm_type, options_.stereo);
  log.stereo_seconds = watch.lap();
  log.stereo_matches = static_cast<int>(stereo.size());
  if (log.stereo_matches < options_.min_stereo_matches) {
    FrameLog skipped =
        skip(frame, t, "too few stereo matches (" + std::to_string(log.stereo_matches) + ")");
    skipped.features_low = log.features_low;
    skipped.features_high = log.features_high;
    skipped.stereo_matches = log.stereo_matches;
    return skipped;
  }
  if (localise_) return localise(std::move(log), features, stereo);
  if (map_.keyframes.empty() || lost_) {
    Rigid3d start = poses_.empty() ? Rigid3d()
                                   : world_from_keyframe(poses_.back().keyframe) *
                                         poses_.back().keyframe_from_low;
    const bool odometry = predict(t, &start);
    if (lost_) ++segment_;
    log.state = lost_ ? TrackState::kLost : TrackState::kInitialised;
    if (lost_)
      log.message = std::string("tracking lost: re-initialised at the ") +
                    (odometry ? "odometry's pose" : "last pose") + " (new map segment)";
    lost_ = false;
    add_keyframe(frame, t, start, features, std::move(stereo), {});
    log.keyframe = true;
    return log;
  }
  const int last = static_cast<int>(map_.keyframes.size()) - 1;
  Located located;
  int ref = last;
  std::string failures;
  for (; ref >= std::max(0, last - options_.relocalise_keyframes); --ref) {
    watch.lap();
    located = locate(ref, features, stereo);
    if (located.success) located.why_not = odometry_disagreement(ref, t, located.world_from_low);
    located.success = located.success && located.why_not.empty();
    log.pose_seconds += watch.lap() - located.temporal_seconds;
    log.temporal_seconds += located.temporal_seconds;
    if (located.success) break;
    failures += (failures.empty() ? "" : "; ") + std::string("keyframe ") +
                std::to_string(map_.keyframes[ref].frame) + ": " + located.why_not;
  }
  std::string recognised;
  if (!located.success && options_.relocalise_in_map) {
    watch.lap();
    ref = relocalise_in_map(features, stereo, std::max(0, last - options_.relocalise_keyframes),
                            &located, &recognised);
    log.pose_seconds += watch.lap();
    if (!located.success) failures += "; the map: " + recognised;
  }
  if (!located.success) {
    lost_ = true;
    FrameLog lost = track_lifted(frame, t, features);  // re-initialises
    lost.message += " [" + failures + "]";
    lost.temporal_seconds = log.temporal_seconds;
    lost.pose_seconds = log.pose_seconds;
    return lost;
  }
  segment_ = map_.keyframes[ref].segment;  // relocalised into an older segment continues it
  log.temporal_matches = located.temporal_matches;
  log.inliers = static_cast<int>(located.associations.size());
  log.state = ref == last ? TrackState::kTracking : TrackState::kRelocalised;
  if (ref != last)
    log.message = "relocalised against keyframe of frame " +
                  std::to_string(map_.keyframes[ref].frame) +
                  (recognised.empty() ? "" : " (" + recognised + ")");
  const Rigid3d last_from_cur = world_from_keyframe(last).inverse() * located.world_from_low;
  if (!needs_keyframe(ref, last_from_cur, log.inliers)) {
    poses_.push_back({frame, t, last, last_from_cur,
                      frame_observations(features, stereo, located.associations)});
    watch.lap();
    refine_frame(&poses_.back(), {});
    log.refine_seconds = watch.lap();
    if (log.message.empty() &&
        last_from_cur.translation.norm() < options_.keyframe_min_translation_m)
      log.message = "still: not a keyframe";
    return log;
  }
  add_keyframe(frame, t, located.world_from_low, features, std::move(stereo), located.associations);
  log.keyframe = true;
  if (options_.local_bundle_adjustment) log.ba_seconds = local_bundle_adjustment();
  if (std::string rejoined;
      options_.relocalise_in_map && segment_ > 0 &&
      rejoin_segment(static_cast<int>(map_.keyframes.size()) - 1, &rejoined)) {
    log.message += (log.message.empty() ? "" : "; ") + rejoined;
  }
  std::string loop_message;
  if (options_.loop_closure &&
      close_loop(static_cast<int>(map_.keyframes.size()) - 1, &loop_message)) {
    log.message += (log.message.empty() ? "" : "; ") + loop_message;
    log.loop_frame = loops_.back().matched_frame;
  }
  return log;
}

StereoSlam::Located StereoSlam::locate(int ref, const FrameFeatures& cur,
                                       const StereoMatches& stereo) const {
  Located out;
  Stopwatch watch(Stopwatch::kThreadCpu);
  const KeyframeData& data = data_[ref];
  // The essential matrix takes every match; the absolute pose only those of landmarks.
  const std::vector<FeatureMatch> low =
      options_.initialisation == MotionInitialisation::kEssential
          ? match_temporal(data.features.low, cur.low, options_.norm_type, options_.temporal_ratio)
          : match_temporal(data.features.low, data.low_with_landmark, cur.low, options_.norm_type,
                           options_.temporal_ratio);
  out.temporal_matches = static_cast<int>(low.size());
  std::vector<BodyRay> rays;
  std::vector<Eigen::Vector3d> points;
  std::vector<Association> candidates;
  for (const FeatureMatch& m : low) {
    const int l = data.landmark_of_low[m.previous];
    if (l < 0) continue;
    rays.push_back({ray_origin(cur.low, m.current), cur.low.bearings[m.current]});
    points.push_back(map_.landmarks[l].point_in_world);
    candidates.push_back({m.current, l});
  }
  if (options_.absolute.noncentral) {
    const Rigid3d low_from_high = rig_.high_from_low.inverse();
    for (const FeatureMatch& m :
         match_temporal(data.features.high, data.high_with_landmark, cur.high, options_.norm_type,
                        options_.temporal_ratio)) {
      const int l = data.landmark_of_high[m.previous];
      if (l < 0) continue;
      rays.push_back(
          {low_from_high.translation + low_from_high.rotation * ray_origin(cur.high, m.current),
           low_from_high.rotation * cur.high.bearings[m.current]});
      points.push_back(map_.landmarks[l].point_in_world);
      candidates.push_back({-1, l});  // high rays constrain the pose; associations are low ones
    }
  }
  out.temporal_seconds = watch.lap();
  if (static_cast<int>(rays.size()) < options_.min_inliers) {
    out.why_not = "too few tracked landmarks (" + std::to_string(rays.size()) + ")";
    return out;
  }
  AbsolutePoseOptions absolute = options_.absolute;
  absolute.random_seed = options_.absolute.random_seed + static_cast<std::uint64_t>(ref);
  const AbsolutePoseReport pose = estimate_absolute_pose(rays, points, absolute);
  bool have_pose = pose.success;
  out.world_from_low = pose.world_from_body;
  if (options_.initialisation == MotionInitialisation::kEssential) {
    bool ok = false;
    const Rigid3d m = essential_motion(ref, data, cur, stereo, low, &out.why_not, &ok);
    if (ok) {
      out.world_from_low = m;
      have_pose = true;
    }  // else: E degenerate (e.g. no motion): the absolute pose stands in, if any
  }
  if (!have_pose) {
    if (out.why_not.empty()) out.why_not = "no absolute pose consensus";
    return out;
  }
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (candidates[i].low_feature < 0) continue;
    if (ray_angular_error(out.world_from_low, rays[i], points[i]) <= absolute.max_error_rad) {
      out.associations.push_back(candidates[i]);
    }
  }
  if (static_cast<int>(out.associations.size()) < options_.min_inliers) {
    out.why_not = "too few inliers (" + std::to_string(out.associations.size()) + ")";
    return out;
  }
  out.success = true;
  return out;
}

Rigid3d StereoSlam::essential_motion(int ref, const KeyframeData& data, const FrameFeatures& cur,
                                     const StereoMatches& stereo,
                                     const std::vector<FeatureMatch>& low, std::string* why_not,
                                     bool* ok) const {
  std::vector<Eigen::Vector3d> previous, current, points_previous, points_current;
  const std::vector<int> cur_stereo = index_of_low(stereo, cur.low.size());
  for (const FeatureMatch& m : low) {
    previous.push_back(data.features.low.bearings[m.previous]);
    current.push_back(cur.low.bearings[m.current]);
    const int sp = data.stereo_of_low[m.previous], sc = cur_stereo[m.current];
    if (sp >= 0 && sc >= 0) {
      points_previous.push_back(data.stereo[sp].point_in_low);
      points_current.push_back(stereo[sc].point_in_low);
    }
  }
  EssentialMotionOptions options = options_.essential;
  options.relative.random_seed += static_cast<std::uint64_t>(ref);
  const EssentialMotion m =
      estimate_motion_essential(previous, current, points_previous, points_current, options);
  *ok = m.success;
  if (!m.success) {
    *why_not = "essential matrix: " + m.why_not;
    return Rigid3d();
  }
  return world_from_keyframe(ref) * m.current_from_previous.inverse();
}

void StereoSlam::add_keyframe(int frame, double t, const Rigid3d& world_from_low,
                              FrameFeatures features, StereoMatches stereo,
                              const std::vector<Association>& associations) {
  const int k = static_cast<int>(map_.keyframes.size());
  Keyframe kf;
  kf.frame = frame;
  kf.t = t;
  kf.segment = segment_;
  kf.set_world_from_low(world_from_low);
  map_.keyframes.push_back(kf);
  KeyframeData data;
  data.stereo_of_low = index_of_low(stereo, features.low.size());
  data.landmark_of_low.assign(features.low.size(), -1);
  data.landmark_of_high.assign(features.high.size(), -1);
  auto observe = [&](int l, int low_feature) {
    map_.landmarks[l].observations.push_back(
        {k, Sensor::kLow, pixel_of(features.low, low_feature)});
    data.landmark_of_low[low_feature] = l;
    const int s = data.stereo_of_low[low_feature];
    if (s < 0) return;
    map_.landmarks[l].observations.push_back(
        {k, Sensor::kHigh, pixel_of(features.high, stereo[s].high)});
    data.landmark_of_high[stereo[s].high] = l;
  };
  for (const Association& a : associations) observe(a.landmark, a.low_feature);
  for (const StereoMatch& s : stereo) {
    if (data.landmark_of_low[s.low] >= 0) continue;
    map_.landmarks.push_back({world_from_low * s.point_in_low, {}});
    observe(static_cast<int>(map_.landmarks.size()) - 1, s.low);
  }
  index_landmarks(&data);
  data.features = std::move(features);
  data.stereo = std::move(stereo);
  data_.push_back(std::move(data));
  poses_.push_back({frame, t, k, Rigid3d(), {}});
  RelativeMotion motion;
  if (k > 0 && odometry_.motion(map_.keyframes[k - 1].t, t, &motion)) {
    motion.from = k - 1;
    motion.to = k;
    motions_.push_back(motion);
  }
}

void StereoSlam::index_landmarks(KeyframeData* data) {
  data->low_with_landmark.clear();
  data->high_with_landmark.clear();
  for (int i = 0; i < static_cast<int>(data->landmark_of_low.size()); ++i) {
    if (data->landmark_of_low[i] >= 0) data->low_with_landmark.push_back(i);
  }
  for (int i = 0; i < static_cast<int>(data->landmark_of_high.size()); ++i) {
    if (data->landmark_of_high[i] >= 0) data->high_with_landmark.push_back(i);
  }
  data->landmarks = static_cast<int>(data->low_with_landmark.size());
}

bool StereoSlam::needs_keyframe(int ref, const Rigid3d& last_from_cur, int inliers) const {
  if (ref != static_cast<int>(map_.keyframes.size()) - 1) return true;  // relocalised
  const double moved = last_from_cur.translation.norm();
  const double turned = Eigen::AngleAxisd(last_from_cur.rotation).angle();
  if (moved < options_.keyframe_min_translation_m && turned < options_.keyframe_min_rotation_rad) {
    return false;
  }
  if (moved >= options_.keyframe_max_translation_m ||
      turned >= options_.keyframe_max_rotation_rad) {
    return true;
  }
  return inliers < options_.keyframe_min_tracked ||
         inliers < options_.keyframe_tracked_ratio * data_[ref].landmarks;
}

double StereoSlam::local_bundle_adjustment() {
  BundleAdjustmentOptions options = options_.bundle;
  options.motions.clear();
  for (const RelativeMotion& m : motions_) {
    if (shared_landmarks(m.from, m.to) < options_.odometry_local_ba_below_shared) {
      options.motions.push_back(m);
    }
  }
  options.variable_keyframes.clear();
  const int last = static_cast<int>(map_.keyframes.size()) - 1;
  for (int k = std::max(0, last - options_.local_window + 1); k <= last; ++k) {
    if (map_.keyframes[k].segment == segment_) options.variable_keyframes.push_back(k);
  }
  local_reports_.push_back(bundle_adjust(rig_, options, &map_));
  return local_reports_.back().seconds;
}

int StereoSlam::shared_landmarks(int a, int b) const {
  int shared = 0;
  for (const int feature : data_[b].low_with_landmark) {
    const int id = data_[b].landmark_of_low[feature];
    if (id < 0) continue;
    const Landmark& l = map_.landmarks[id];
    shared += std::any_of(l.observations.begin(), l.observations.end(),
                          [&](const Observation& o) { return o.keyframe == a; });
  }
  return shared;
}

BundleAdjustmentReport StereoSlam::finish() {
  if (localise_) return {};  // the map is fixed; each frame was refined as it was located
  BundleAdjustmentOptions options = options_.bundle;
  options.variable_keyframes = global_window(map_).variable_keyframes;
  options.motions = motions_;
  const BundleAdjustmentReport report = bundle_adjust(rig_, options, &map_);
  // The frames between keyframes on the adjusted map: the landmarks the global BA solved.
  const std::vector<char> solved = seen_by_two_keyframes(map_);
  for (FramePose& pose : poses_) refine_frame(&pose, solved);
  return report;
}

void StereoSlam::refine_frame(FramePose* pose, const std::vector<char>& use) const {
  if (pose->observations.empty()) return;
  Rigid3d world_from_low = world_from_keyframe(pose->keyframe) * pose->keyframe_from_low;
  if (refine_frame_pose(rig_, map_, pose->observations, options_.bundle, use, &world_from_low)) {
    pose->keyframe_from_low = world_from_keyframe(pose->keyframe).inverse() * world_from_low;
  }
}

eval::Trajectory StereoSlam::trajectory() const {
  eval::Trajectory out;
  for (const FramePose& p : poses_) {
    out.push_back({p.t, world_from_keyframe(p.keyframe) * p.keyframe_from_low});
  }
  return out;
}

}  // namespace omni3d

namespace omni3d {

FrameLog StereoSlam::localise(FrameLog log, const FrameFeatures& features,
                              const StereoMatches& stereo) {
  Stopwatch watch(Stopwatch::kThreadCpu);
  Located located;
  int ref = -1;
  std::string why;
  if (localise_ref_ >= 0) {
    located = locate(localise_ref_, features, stereo);
    if (located.success) ref = localise_ref_;
    if (ref < 0) {
      why = "keyframe of frame " + std::to_string(map_.keyframes[localise_ref_].frame) + ": " +
            located.why_not + "; ";
    }
  }
  if (ref < 0 || static_cast<int>(located.associations.size()) < options_.keyframe_min_tracked) {
    Located other;
    std::string recognised;
    const int candidate = relocalise_in_map(
        features, stereo, static_cast<int>(map_.keyframes.size()), &other, &recognised);
    if (candidate >= 0 && (ref < 0 || other.associations.size() > located.associations.size())) {
      ref = candidate;
      located = std::move(other);
    }
    why += recognised;
  }
  log.pose_seconds = watch.lap();
  if (ref < 0) {
    localise_ref_ = -1;
    log.state = TrackState::kLost;
    log.message = "not located in the map: " + why;
    return log;
  }
  log.state = localise_ref_ >= 0 ? TrackState::kTracking : TrackState::kRelocalised;
  if (localise_ref_ < 0) {
    log.message = "located in the map at the keyframe of frame " +
                  std::to_string(map_.keyframes[ref].frame) + " (" + why + ")";
  }
  localise_ref_ = ref;
  log.temporal_matches = located.temporal_matches;
  log.inliers = static_cast<int>(located.associations.size());
  poses_.push_back({log.frame, log.t, ref,
                    world_from_keyframe(ref).inverse() * located.world_from_low,
                    frame_observations(features, stereo, located.associations)});
  refine_frame(&poses_.back(), {});
  log.refine_seconds = watch.lap();
  return log;
}

}  // namespace omni3d
