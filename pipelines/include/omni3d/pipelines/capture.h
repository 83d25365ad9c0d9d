#pragma once
// The capture of `omni3d capture`: a stereo sequence from two V4L2 cameras (capture_stereo,
// capture/stereo_capture.h: pairing by nearest time stamp, --max-skew, the sequence folder
// written as the pairs come), then its summary line on `log`.
//
//   capture::CaptureOptions options;  ...   // devices, stream, limits (apps/capture_flags.h)
//   const capture::CaptureReport r = pipelines::capture_sequence(options, "SEQ", stop, std::cout);
#include <atomic>
#include <filesystem>
#include <ostream>

#include "omni3d/capture/stereo_capture.h"

namespace omni3d::pipelines {

// Records until `stop` (a signal's flag), options.frames pairs or options.duration_s. A device's
// failure propagates (capture::DeviceError); a failed write ends the capture with what was written
// and, once the summary is on `log`, throws std::runtime_error naming it.
capture::CaptureReport capture_sequence(const capture::CaptureOptions& options,
                                        const std::filesystem::path& out,
                                        const std::atomic<bool>& stop, std::ostream& log);

}  // namespace omni3d::pipelines
