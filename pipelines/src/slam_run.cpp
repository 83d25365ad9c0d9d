#include <algorithm>
#include <cstdio>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "omni3d/capture/live_source.h"
#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/progress.h"
#include "omni3d/pipelines/slam.h"
#include "omni3d/pipelines/slam_map_file.h"

namespace omni3d::pipelines {
namespace {

// What the progress line says of the last frame.
std::string frame_detail(const FrameLog& f) {
  char text[128];
  std::snprintf(text, sizeof text, "%-11s features %4d/%4d  stereo %4d  inliers %4d",
                to_string(f.state).c_str(), f.features_low, f.features_high, f.stereo_matches,
                f.inliers);
  return text;
}

int segment_count(const SlamMap& map) {
  std::vector<int> segments;
  for (const Keyframe& k : map.keyframes) segments.push_back(k.segment);
  std::sort(segments.begin(), segments.end());
  return static_cast<int>(std::unique(segments.begin(), segments.end()) - segments.begin());
}

nlohmann::json loop_closures_json(const SequenceSlamResult& result) {
  nlohmann::json loops = nlohmann::json::array();
  for (const StereoSlam::LoopClosure& l : result.loops) {
    loops.push_back({{"frame", l.frame},
                     {"matched_frame", l.matched_frame},
                     {"votes", l.votes},
                     {"inliers", l.inliers}});
  }
  return loops;
}

nlohmann::json summary_json(const SlamSource& args, const SlamOutputs& outputs,
                            const SequenceSlamResult& result, const SourceCounts& counts) {
  nlohmann::json summary = {{"frames", result.frames.size()},
                            {"poses", result.trajectory.size()},
                            {"keyframes", result.map.keyframes.size()},
                            {"landmarks", result.map.landmarks.size()},
                            {"skipped", result.count(TrackState::kSkipped)},
                            {"lost", result.count(TrackState::kLost)},
                            {"relocalised", result.count(TrackState::kRelocalised)},
                            {"odometry_prior", result.odometry_prior},
                            {"segments", segment_count(result.map)},
                            {"localised_in_map", outputs.localised}};
  summary["loop_closures"] = loop_closures_json(result);
  if (result.global_done) {
    summary["global_ba"] = {{"initial_rms_px", result.global.initial_rms_px},
                            {"final_rms_px", result.global.final_rms_px},
                            {"solver", result.global.linear_solver}};
  }
  if (args.realtime || args.live) {
    summary[args.live ? "live" : "realtime"] = {
        {"delivered", counts.delivered}, {"late", counts.late}, {"dropped", counts.dropped}};
  }
  return summary;
}

void print_result(const SlamSource& args, const SequenceSlamResult& result,
                  const SourceCounts& counts, const std::optional<capture::CaptureReport>& capture,
                  std::ostream& log) {
  log << "slam: " << result.trajectory.size() << " poses of " << result.frames.size() << " frames, "
      << result.map.keyframes.size() << " keyframes, " << result.count(TrackState::kLost)
      << " lost, " << result.count(TrackState::kSkipped) << " skipped";
  if (args.realtime || args.live) {
    log << "; " << (args.live ? "live" : "realtime") << ": " << counts.late
        << " frames late (dropped)";
  }
  if (counts.stopped) log << "; replay stopped by a signal";
  if (capture) {
    log << "; capture stopped by " << capture->stopped_by << ", " << capture->pairs.size()
        << " pairs" << (args.record.empty() ? "" : ", recorded in " + args.record);
  }
  log << (result.global_done ? "; " + result.global.brief() : "") << "\n";
}

}  // namespace

std::unique_ptr<FrameSource> open_slam_source(const SlamSource& args, std::atomic<bool>& stop) {
  if (args.live) {
    return std::make_unique<capture::LivePairSource>(args.capture, args.record, stop);
  }
  Sequence sequence = read_sequence(args.sequence);
  require_stereo_sequence(sequence, args.sequence, "SEQUENCE");
  std::unique_ptr<RealtimePacer> pacer;
  if (args.realtime) {
    pacer = std::make_unique<RealtimePacer>(steady_clock(), LateFrames::kDrop, &stop);
  }
  return std::make_unique<SequenceSource>(std::move(sequence), args.max_frames, std::move(pacer));
}

void run_slam_to_folder(const SlamSource& args, FrameSource& source, const StereoRig& rig,
                        const SequenceSlamOptions& options, const SlamOutputs& outputs,
                        std::ostream& log) {
  std::unique_ptr<ProgressLine> progress;  // made at the first frame, which knows the total
  const SequenceSlamResult result =
      run_source_slam(source, rig, options, [&](const FrameLog& f, int, int total) {
        if (!progress)
          progress = std::make_unique<ProgressLine>("slam", total, "frames", !outputs.quiet);
        progress->step(frame_detail(f));
        if (f.state == TrackState::kLost || f.state == TrackState::kRelocalised ||
            (f.state == TrackState::kSkipped)) {
          progress->note("slam: frame " + std::to_string(f.frame) + " " + to_string(f.state) +
                         ": " + f.message);
        }
      });
  if (progress) progress->finish();
  // A live capture's report; its device failure is rethrown once the outputs are written.
  std::optional<capture::CaptureReport> capture;
  std::exception_ptr failure;
  if (auto* live = dynamic_cast<capture::LivePairSource*>(&source)) {
    try {
      capture = live->finish();
    } catch (const capture::DeviceError&) {
      failure = std::current_exception();
    }
  }
  StagingDir out(outputs.out);  // the folder appears, or is replaced, only when complete
  write_slam_outputs(out.path(), result);
  write_json_atomic(out.path() / "summary.json",
                    summary_json(args, outputs, result, source.counts()));
  out.commit();
  if (!outputs.save_map.empty()) {
    write_slam_map(outputs.save_map,
                   {{result.map, result.keyframe_features}, rig, outputs.features}, "--save-map");
  }
  print_result(args, result, source.counts(), capture, log);
  if (failure) std::rethrow_exception(failure);
  if (const std::string why = tracking_failure(result); !why.empty()) throw EstimationError(why);
}

}  // namespace omni3d::pipelines
