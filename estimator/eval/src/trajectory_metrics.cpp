#include "omni3d/eval/trajectory_metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "omni3d/io/error.h"

namespace omni3d::eval {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

void require_pairs(const AssociatedPairs& pairs, int n, const char* what) {
  if (pairs.size() < n) {
    throw EstimationError(std::string(what) + ": needs at least " + std::to_string(n) +
                          " associated poses, got " + std::to_string(pairs.size()));
  }
}

double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

// The first pose j >= i whose path length from pose i reaches `length` (d: distances_travelled),
// or -1 when the path ends before.
int segment_end(const std::vector<double>& d, int i, double length) {
  const auto j = std::lower_bound(d.begin() + i, d.end(), d[i] + length);
  return j == d.end() ? -1 : static_cast<int>(j - d.begin());
}

// E = (ref_i^-1 ref_j)^-1 (est_i^-1 est_j): the error of the estimated motion from i to j.
Rigid3d relative_error(const AssociatedPairs& pairs, int i, int j) {
  const Rigid3d ref_ij = pairs.reference[i].inverse() * pairs.reference[j];
  const Rigid3d est_ij = pairs.estimate[i].inverse() * pairs.estimate[j];
  return ref_ij.inverse() * est_ij;
}

Alignment umeyama_alignment(const AssociatedPairs& pairs, bool with_scale) {
  Eigen::Matrix3Xd est(3, pairs.size()), ref(3, pairs.size());
  for (int i = 0; i < pairs.size(); ++i) {
    est.col(i) = pairs.estimate[i].translation;
    ref.col(i) = pairs.reference[i].translation;
  }
  const Eigen::Matrix4d m = Eigen::umeyama(est, ref, with_scale);
  Alignment a;
  a.scale = with_scale ? m.topLeftCorner<3, 3>().determinant() > 0
                             ? std::cbrt(m.topLeftCorner<3, 3>().determinant())
                             : 1.0
                       : 1.0;
  a.reference_from_estimate = Rigid3d(Eigen::Matrix3d(m.topLeftCorner<3, 3>() / a.scale),
                                      Eigen::Vector3d(m.topRightCorner<3, 1>()));
  return a;
}

}  // namespace

ErrorStatistics error_statistics(const std::vector<double>& values) {
  ErrorStatistics s;
  if (values.empty()) return s;
  s.count = static_cast<int>(values.size());
  s.rmse = rms(values);
  s.mean = mean(values);
  s.median = median(values);
  for (double v : values) s.sse += v * v;
  double variance = 0;
  for (double v : values) variance += (v - s.mean) * (v - s.mean);
  s.std_dev = std::sqrt(variance / static_cast<double>(values.size()));
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

const EnumNames<AlignmentKind>& alignment_kind_names() {
  static const EnumNames<AlignmentKind> names{{AlignmentKind::kNone, "none"},
                                              {AlignmentKind::kFirstPose, "first_pose"},
                                              {AlignmentKind::kSE3, "se3"},
                                              {AlignmentKind::kSim3, "sim3"}};
  return names;
}

std::string to_string(AlignmentKind kind) { return alignment_kind_names().name(kind); }

AlignmentKind alignment_kind_from_string(const std::string& name) {
  return alignment_kind_names().parse(name, "alignment");
}

Rigid3d Alignment::apply(const Rigid3d& world_from_body) const {
  const Rigid3d scaled(world_from_body.rotation, scale * world_from_body.translation);
  return reference_from_estimate * scaled;
}

Alignment align(const AssociatedPairs& pairs, AlignmentKind kind) {
  Alignment a;
  switch (kind) {
    case AlignmentKind::kNone:
      break;
    case AlignmentKind::kFirstPose:
      require_pairs(pairs, 1, "first-pose alignment");
      a.reference_from_estimate = pairs.reference.front() * pairs.estimate.front().inverse();
      break;
    case AlignmentKind::kSE3:
    case AlignmentKind::kSim3:
      require_pairs(pairs, 3, "Umeyama alignment");
      a = umeyama_alignment(pairs, kind == AlignmentKind::kSim3);
      break;
  }
  a.kind = kind;
  return a;
}

AbsoluteError absolute_trajectory_error(const AssociatedPairs& pairs, const Alignment& alignment) {
  require_pairs(pairs, 1, "absolute trajectory error");
  AbsoluteError r;
  r.alignment = alignment;
  r.pairs = pairs.size();
  for (int i = 0; i < pairs.size(); ++i) {
    const Rigid3d aligned = alignment.apply(pairs.estimate[i]);
    r.errors_m.push_back((aligned.translation - pairs.reference[i].translation).norm());
    r.rotation_errors_deg.push_back(rotation_angle_between(aligned, pairs.reference[i]) *
                                    kRadToDeg);
  }
  r.rmse_m = rms(r.errors_m);
  r.mean_m = mean(r.errors_m);
  r.median_m = median(r.errors_m);
  r.max_m = *std::max_element(r.errors_m.begin(), r.errors_m.end());
  r.rotation_rmse_deg = rms(r.rotation_errors_deg);
  return r;
}

RelativeError relative_pose_error(const AssociatedPairs& pairs,
                                  const std::vector<double>& lengths_m) {
  require_pairs(pairs, 2, "relative pose error");
  const std::vector<double> d = distances_travelled(pairs.reference);
  RelativeError r;
  std::vector<double> all_t, all_r;
  for (double length : lengths_m) {
    if (!(length > 0)) throw std::invalid_argument("relative_pose_error: lengths must be > 0");
    RelativeErrorAtLength at;
    at.length_m = length;
    std::vector<double> t_pct, r_deg_m, t_m;
    for (int i = 0; i < pairs.size(); ++i) {
      const int j = segment_end(d, i, length);
      if (j < 0) break;
      const Rigid3d e = relative_error(pairs, i, j);
      t_m.push_back(e.translation.norm());
      t_pct.push_back(e.translation.norm() / length * 100.0);
      r_deg_m.push_back(Eigen::AngleAxisd(e.rotation).angle() * kRadToDeg / length);
    }
    if (t_pct.empty()) continue;
    at.segments = static_cast<int>(t_pct.size());
    at.translation_pct = mean(t_pct);
    at.rotation_deg_per_m = mean(r_deg_m);
    at.translation_rmse_m = rms(t_m);
    all_t.insert(all_t.end(), t_pct.begin(), t_pct.end());
    all_r.insert(all_r.end(), r_deg_m.begin(), r_deg_m.end());
    r.lengths.push_back(at);
  }
  r.translation_pct = mean(all_t);
  r.rotation_deg_per_m = mean(all_r);
  return r;
}

const EnumNames<DeltaUnit>& delta_unit_names() {
  static const EnumNames<DeltaUnit> names{{DeltaUnit::kFrames, "frames"},
                                          {DeltaUnit::kMetres, "m"}};
  return names;
}

std::string to_string(DeltaUnit unit) { return delta_unit_names().name(unit); }

RelativePairErrors relative_pose_errors(const AssociatedPairs& pairs, double delta,
                                        DeltaUnit unit) {
  if (!(delta > 0) || (unit == DeltaUnit::kFrames && delta != std::floor(delta))) {
    throw std::invalid_argument("relative_pose_errors: delta must be > 0 (whole in frames)");
  }
  require_pairs(pairs, 2, "relative pose error");
  const std::vector<double> d = distances_travelled(pairs.reference);
  RelativePairErrors r;
  r.delta = delta;
  r.unit = unit;
  const int frames = unit == DeltaUnit::kFrames ? static_cast<int>(std::min(delta, 1e9)) : 0;
  for (int i = 0; i < pairs.size(); ++i) {
    const int j = unit == DeltaUnit::kMetres  ? segment_end(d, i, delta)
                  : frames < pairs.size() - i ? i + frames
                                              : -1;
    if (j < 0) break;
    const Rigid3d e = relative_error(pairs, i, j);
    r.first.push_back(i);
    r.second.push_back(j);
    r.translation_m.push_back(e.translation.norm());
    r.rotation_deg.push_back(Eigen::AngleAxisd(e.rotation).angle() * kRadToDeg);
  }
  if (r.first.empty()) {
    std::ostringstream message;
    message << "relative pose error: no two poses are " << delta << " " << to_string(unit)
            << " apart (" << pairs.size() << " poses, path " << d.back() << " m)";
    throw EstimationError(message.str());
  }
  r.translation = error_statistics(r.translation_m);
  r.rotation = error_statistics(r.rotation_deg);
  return r;
}

Drift drift(const AssociatedPairs& pairs) {
  require_pairs(pairs, 2, "drift");
  const Alignment first = align(pairs, AlignmentKind::kFirstPose);
  const std::vector<double> d = distances_travelled(pairs.reference);
  Drift r;
  r.path_length_m = d.back();
  if (!(r.path_length_m > 0)) throw EstimationError("drift: the reference does not move");
  std::vector<double> pct;
  for (int k = 0; k < pairs.size(); ++k) {
    const double e =
        (first.apply(pairs.estimate[k]).translation - pairs.reference[k].translation).norm();
    r.max_error_m = std::max(r.max_error_m, e);
    if (d[k] >= 0.1 * r.path_length_m) pct.push_back(e / d[k] * 100.0);
    if (k + 1 == pairs.size()) r.final_error_m = e;
  }
  r.final_pct = r.final_error_m / r.path_length_m * 100.0;
  r.mean_pct = mean(pct);
  return r;
}

AssociatedPairs associate(const Trajectory& estimate, const Trajectory& reference, double max_dt) {
  AssociatedPairs pairs;
  std::size_t j = 0;
  for (const TimedPose& e : estimate) {
    while (j < reference.size() && reference[j].t < e.t - max_dt) ++j;
    // The nearest reference stamp (both lists increase, so the search only moves forward).
    while (j + 1 < reference.size() &&
           std::abs(reference[j + 1].t - e.t) < std::abs(reference[j].t - e.t)) {
      ++j;
    }
    if (j < reference.size() && std::abs(reference[j].t - e.t) <= max_dt) {
      pairs.t.push_back(e.t);
      pairs.estimate.push_back(e.world_from_body);
      pairs.reference.push_back(reference[j].world_from_body);
    }
  }
  return pairs;
}

std::vector<double> distances_travelled(const std::vector<Rigid3d>& poses) {
  std::vector<double> d(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    d[i] = d[i - 1] + (poses[i].translation - poses[i - 1].translation).norm();
  }
  return d;
}

}  // namespace omni3d::eval
