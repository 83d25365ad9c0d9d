// The sequence folder (io/SEQUENCE.md): EuRoC ASL layout, and the older render layout on read.
#include "omni3d/io/sequence.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "omni3d/io/atomic_file.h"
#include "omni3d/io/error.h"
#include "omni3d/io/limits.h"
#include "omni3d/io/parallel.h"
#include "omni3d/io/renamed.h"

namespace omni3d {
namespace fs = std::filesystem;

namespace {

constexpr const char* kCsvHeader = "#timestamp [ns],filename\n";

fs::path camera_dir(const fs::path& dir, int camera) {
  return dir / ("cam" + std::to_string(camera));
}

fs::path beside(const fs::path& dir, const char* name) {
  const fs::path file = dir / name;
  return fs::is_regular_file(file) ? file : fs::path();
}

// Frame t_ns (listed in file:line) at most limits::kMaxFrameGapNs after the previous frame: a
// realtime replay sleeps for the gap. t_ns >= previous_ns (frames in time order).
void check_frame_gap(std::int64_t previous_ns, std::int64_t t_ns, const fs::path& file, int line) {
  const std::uint64_t gap =
      static_cast<std::uint64_t>(t_ns) - static_cast<std::uint64_t>(previous_ns);
  if (gap <= static_cast<std::uint64_t>(limits::kMaxFrameGapNs)) return;
  std::ostringstream message;
  message << "the frame at " << t_ns << " ns comes " << static_cast<double>(gap) * 1e-9
          << " s after the previous one (" << previous_ns << " ns), above the limit of "
          << static_cast<double>(limits::kMaxFrameGapNs) * 1e-9 << " s between frames";
  throw InputError(file.string(), line, "", message.str());
}

// ---- EuRoC layout ---------------------------------------------------------------------------

struct CsvEntry {
  std::int64_t t_ns = 0;
  fs::path image;
  int line = 0;
};

std::string trimmed(const std::string& s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

std::optional<std::int64_t> parse_ns(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return {};
  try {
    size_t used = 0;
    const long long value = std::stoll(text, &used);
    return used == text.size() ? std::optional<std::int64_t>(value) : std::nullopt;
  } catch (const std::out_of_range&) {
    return {};
  }
}

CsvEntry parse_csv_line(const std::string& line, const fs::path& csv, int number) {
  const size_t comma = line.find(',');
  const std::string t = comma == std::string::npos ? "" : trimmed(line.substr(0, comma));
  const std::string name = comma == std::string::npos ? "" : trimmed(line.substr(comma + 1));
  const std::optional<std::int64_t> t_ns = parse_ns(t);
  if (!t_ns || name.empty() || name.find(',') != std::string::npos) {
    throw InputError(csv.string(), number, "",
                     "expected '<timestamp [ns]>,<filename>', got '" + trimmed(line) + "'");
  }
  if (name.find('/') != std::string::npos || name == "." || name == "..") {
    throw InputError(
        csv.string(), number, name,
        "expected a file name in " + (csv.parent_path() / "data").string() + ", not a path");
  }
  const fs::path image = csv.parent_path() / "data" / name;
  if (!fs::is_regular_file(image)) {
    throw InputError(csv.string(), number, name, "listed image is missing: " + image.string());
  }
  return {*t_ns, image, number};
}

// Entries of camN/data.csv by time; duplicate times are an error.
std::map<std::int64_t, CsvEntry> read_data_csv(const fs::path& csv) {
  std::istringstream in(read_text_file(csv));  // a regular file of bounded size (io/limits.h)
  std::map<std::int64_t, CsvEntry> entries;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    const CsvEntry entry = parse_csv_line(text, csv, number);
    const auto [it, inserted] = entries.emplace(entry.t_ns, entry);
    if (!inserted) {
      throw InputError(csv.string(), number, "",
                       "timestamp " + std::to_string(entry.t_ns) + " already listed on line " +
                           std::to_string(it->second.line));
    }
  }
  return entries;
}

std::vector<SequenceFrame> read_euroc_frames(const fs::path& dir) {
  const fs::path low_csv = camera_dir(dir, 0) / "data.csv";
  const fs::path high_csv = camera_dir(dir, 1) / "data.csv";
  const std::map<std::int64_t, CsvEntry> low = read_data_csv(low_csv);
  std::map<std::int64_t, CsvEntry> high;
  const bool stereo = fs::exists(high_csv);
  if (stereo) high = read_data_csv(high_csv);
  std::vector<SequenceFrame> frames;
  for (const auto& [t_ns, entry] : low) {
    if (!frames.empty()) check_frame_gap(frames.back().t_ns, t_ns, low_csv, entry.line);
    SequenceFrame frame{t_ns, entry.image, {}};
    if (stereo) {
      const auto it = high.find(t_ns);
      if (it == high.end()) {
        throw InputError(
            low_csv.string(), entry.line, "",
            "unpaired frame: no image at " + std::to_string(t_ns) + " in " + high_csv.string());
      }
      frame.high = it->second.image;
      high.erase(it);
    }
    frames.push_back(std::move(frame));
  }
  // The writer lists cam1 before cam0 (cam0 is the commit log), and cam1 was read after cam0: cam1
  // entries past cam0's last are pairs a writer is committing while we read (cam0 lists them now)
  // or, at most one, a pair a kill interrupted between the two appends.
  const std::int64_t last_low = low.empty() ? -1 : low.rbegin()->first;
  if (high.size() > 1 && high.begin()->first > last_low) {
    for (const auto& [t_ns, entry] : read_data_csv(low_csv)) high.erase(t_ns);
  }
  if (high.size() == 1 && high.begin()->first > last_low) high.clear();
  if (!high.empty()) {
    const CsvEntry& extra = high.begin()->second;
    throw InputError(
        high_csv.string(), extra.line, "",
        "unpaired frame: no image at " + std::to_string(extra.t_ns) + " in " + low_csv.string());
  }
  return frames;
}

// ---- the older render layout: frames/NNNNNN_<sensor>.png -------------------------------------

fs::path old_image(const fs::path& dir, const fs::path& name, const fs::path& listed_in, int line) {
  const fs::path image = dir / name;
  if (!fs::is_regular_file(image)) {
    throw InputError(listed_in.string(), line, name.string(),
                     "listed image is missing: " + image.string());
  }
  return image;
}

// Times and image names from truth.json: frames[i].time, frames[i].sensors[s].image.
std::vector<SequenceFrame> old_frames_from_truth(const fs::path& dir, const fs::path& truth_file) {
  nlohmann::json truth;
  try {
    truth = nlohmann::json::parse(read_text_file(truth_file));
    std::vector<SequenceFrame> frames;
    for (const nlohmann::json& f : truth.at("frames")) {
      const nlohmann::json& sensors = f.at("sensors");
      SequenceFrame frame{sequence_time_ns(f.at("time").get<double>()), {}, {}};
      frame.low = old_image(dir, sensors.at(0).at("image").get<std::string>(), truth_file, 0);
      if (sensors.size() > 1) {
        frame.high = old_image(dir, sensors.at(1).at("image").get<std::string>(), truth_file, 0);
      }
      frames.push_back(std::move(frame));
    }
    return frames;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(truth_file.string(), 0, "frames", e.what());
  }
}

// Times from trajectory_truth.tum (line k is frame k), images frames/NNNNNN_{low,high}.png.
std::vector<SequenceFrame> old_frames_from_tum(const fs::path& dir, const fs::path& tum) {
  std::istringstream in(read_text_file(tum));
  std::vector<SequenceFrame> frames;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (trimmed(line).empty() || trimmed(line)[0] == '#') continue;
    std::istringstream fields(line);
    double t = 0;
    if (!(fields >> t))
      throw InputError(tum.string(), number, "", "expected 't tx ty tz qx qy qz qw'");
    char name[32];
    const int index = static_cast<int>(frames.size());
    std::snprintf(name, sizeof(name), "frames/%06d_low.png", index);
    SequenceFrame frame{sequence_time_ns(t), old_image(dir, name, tum, number), {}};
    std::snprintf(name, sizeof(name), "frames/%06d_high.png", index);
    if (fs::exists(dir / name)) frame.high = dir / name;
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<SequenceFrame> read_old_render_frames(const fs::path& dir) {
  if (fs::path truth = beside(dir, "truth.json"); !truth.empty()) {
    return old_frames_from_truth(dir, truth);
  }
  if (fs::path tum = beside(dir, "trajectory_truth.tum"); !tum.empty()) {
    return old_frames_from_tum(dir, tum);
  }
  throw InputError((dir / "frames").string(), 0, "",
                   "an older render folder needs truth.json or trajectory_truth.tum for its times");
}

void check_frames(const fs::path& dir, std::vector<SequenceFrame>& frames) {
  std::stable_sort(frames.begin(), frames.end(),
                   [](const SequenceFrame& a, const SequenceFrame& b) { return a.t_ns < b.t_ns; });
  const bool stereo = !frames.empty() && !frames.front().high.empty();
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].high.empty() == stereo) {
      throw InputError(dir.string(), 0, "", "unpaired frame: " + frames[i].low.string());
    }
    if (i > 0 && frames[i].t_ns == frames[i - 1].t_ns) {
      throw InputError(dir.string(), 0, "", "two frames at " + std::to_string(frames[i].t_ns));
    }
    if (i > 0) check_frame_gap(frames[i - 1].t_ns, frames[i].t_ns, frames[i].low, 0);
  }
}

}  // namespace

std::vector<fs::path> sequence_images(const Sequence& sequence, int camera) {
  std::vector<fs::path> images;
  for (const SequenceFrame& frame : sequence.frames) {
    const fs::path& image = camera == 0 ? frame.low : frame.high;
    if (!image.empty()) images.push_back(image);
  }
  return images;
}

void require_stereo_sequence(const Sequence& sequence, const std::string& given,
                             const std::string& flag) {
  if (!sequence.stereo) {
    throw FlagError(flag, "a stereo sequence is needed: " + given + " has no cam1");
  }
}

std::int64_t sequence_time_ns(double seconds) { return std::llround(seconds * 1e9); }

Sequence read_sequence(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, "", "no such sequence folder");
  Sequence seq;
  seq.dir = fs::absolute(dir).lexically_normal();
  if (fs::exists(camera_dir(seq.dir, 0) / "data.csv")) {
    seq.frames = read_euroc_frames(seq.dir);
  } else if (fs::is_directory(seq.dir / "frames")) {
    seq.frames = read_old_render_frames(seq.dir);
  } else {
    throw InputError(dir.string(), 0, "",
                     "not a sequence folder: neither cam0/data.csv (EuRoC layout, io/SEQUENCE.md) "
                     "nor frames/ (older render layout)");
  }
  check_frames(seq.dir, seq.frames);
  seq.stereo = fs::exists(camera_dir(seq.dir, 1) / "data.csv") ||
               (!seq.frames.empty() && !seq.frames.front().high.empty());
  seq.stereo_calib_file = renamed_file_in(seq.dir, "stereo_calib.yaml", "rig.yaml");
  seq.truth_file = beside(seq.dir, "truth.json");
  seq.trajectory_truth_file = beside(seq.dir, "trajectory_truth.tum");
  seq.odometry_file = beside(seq.dir, "odometry.tum");
  seq.capture_file = beside(seq.dir, "capture.json");
  return seq;
}

// ---- SequenceWriter -------------------------------------------------------------------------

SequenceWriter::SequenceWriter(fs::path dir, bool stereo, int png_compression, int threads)
    : dir_(fs::absolute(std::move(dir)).lexically_normal()),
      stereo_(stereo),
      png_compression_(png_compression),
      threads_(threads) {
  if (fs::exists(camera_dir(dir_, 0) / "data.csv")) {
    throw InputError((camera_dir(dir_, 0) / "data.csv").string(), 0, "",
                     "a sequence is already there; choose another folder");
  }
  for (int camera = 0; camera < (stereo_ ? 2 : 1); ++camera) {
    fs::create_directories(camera_dir(dir_, camera) / "data");
    const fs::path csv = camera_dir(dir_, camera) / "data.csv";
    write_file_atomic(csv, kCsvHeader);
    csv_fd_[camera] = ::open(csv.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (csv_fd_[camera] < 0) {
      throw InputError(csv.string(), 0, "", std::string("cannot open: ") + std::strerror(errno));
    }
  }
}

SequenceWriter::~SequenceWriter() {
  for (int fd : csv_fd_) {
    if (fd >= 0) ::close(fd);
  }
}

void SequenceWriter::relocate(fs::path dir) {
  dir_ = fs::absolute(std::move(dir)).lexically_normal();
}

fs::path SequenceWriter::image_name(int camera, std::int64_t t_ns, ImageBits bits) {
  const char* extension = bits == ImageBits::kFloat ? ".exr" : ".png";
  return fs::path("cam" + std::to_string(camera)) / "data" / (std::to_string(t_ns) + extension);
}

void SequenceWriter::append_line(int camera, std::int64_t t_ns, ImageBits bits) {
  const std::string line =
      std::to_string(t_ns) + "," + image_name(camera, t_ns, bits).filename().string() + "\n";
  const int fd = csv_fd_[camera];
  const off_t before = ::lseek(fd, 0, SEEK_END);
  // One write() to the kernel: a kill cannot split it (no fsync: a kill loses no page cache).
  const ssize_t written = ::write(fd, line.data(), line.size());
  if (written != static_cast<ssize_t>(line.size())) {
    const int error = errno;
    if (before >= 0 && ::ftruncate(fd, before) != 0) {
      // The line stays partial; the reader then names it. Nothing more can be done here.
    }
    throw InputError((camera_dir(dir_, camera) / "data.csv").string(), 0, "",
                     std::string("cannot append: ") + std::strerror(error));
  }
}

SequenceFrame SequenceWriter::add(std::int64_t t_ns, const cv::Mat& low, const cv::Mat& high,
                                  ImageBits bits) {
  if (count_ > 0 && t_ns <= last_t_ns_) {
    throw std::invalid_argument("SequenceWriter: time stamps must increase (" +
                                std::to_string(t_ns) + " after " + std::to_string(last_t_ns_) +
                                ")");
  }
  if (high.empty() == stereo_) {
    throw std::invalid_argument(stereo_ ? "SequenceWriter: a stereo sequence needs a high image"
                                        : "SequenceWriter: a mono sequence takes no high image");
  }
  SequenceFrame frame{t_ns, dir_ / image_name(0, t_ns, bits), {}};
  if (stereo_) frame.high = dir_ / image_name(1, t_ns, bits);
  const off_t high_csv_size = stereo_ ? ::lseek(csv_fd_[1], 0, SEEK_END) : 0;
  try {
    // The two images at once on two threads; a failure is low's when both fail, as on one.
    for_each_index_in_parallel(stereo_ ? 2 : 1, threads_, [&](size_t k) {
      write_image(k == 0 ? frame.low : frame.high, k == 0 ? low : high, bits, png_compression_);
    });
    if (stereo_) append_line(1, t_ns, bits);
    append_line(0, t_ns, bits);
  } catch (...) {
    // Unlist and remove this pair's pieces, so the next pair (if any) commits cleanly.
    if (stereo_ && ::ftruncate(csv_fd_[1], high_csv_size) != 0) {
      // The reader ignores one trailing cam1 line; nothing more can be done here.
    }
    std::error_code ignored;
    fs::remove(frame.low, ignored);
    if (stereo_) fs::remove(frame.high, ignored);
    throw;
  }
  last_t_ns_ = t_ns;
  ++count_;
  return frame;
}

}  // namespace omni3d
