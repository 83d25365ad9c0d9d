#include "omni3d/pipelines/capture.h"

#include <stdexcept>

namespace omni3d::pipelines {

capture::CaptureReport capture_sequence(const capture::CaptureOptions& options,
                                        const std::filesystem::path& out,
                                        const std::atomic<bool>& stop, std::ostream& log) {
  const capture::CaptureReport r = capture::capture_stereo(options, out, stop);
  log << "captured " << r.written << " pairs into " << out.string() << " (stopped by "
      << r.stopped_by << "): skew mean " << r.mean_abs_skew_ms << " ms, max " << r.max_abs_skew_ms
      << " ms; dropped (skew) " << r.pairing.dropped_skew << "; frames lost " << r.lost[0] << " + "
      << r.lost[1] << "; lost to the writer " << r.lost_to_writer << "\n";
  if (r.stopped_by.rfind("write failed", 0) == 0) throw std::runtime_error(r.stopped_by);
  return r;
}

}  // namespace omni3d::pipelines
