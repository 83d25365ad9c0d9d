#include "omni3d/sim/povray_runner.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "omni3d/io/error.h"
#include "omni3d/io/image_io.h"
#include "omni3d/io/limits.h"

extern char** environ;

namespace omni3d::sim {
namespace {

bool is_executable(const std::filesystem::path& file) {
  return std::filesystem::is_regular_file(file) && ::access(file.c_str(), X_OK) == 0;
}

std::string tail_of_file(const std::filesystem::path& file, size_t max_chars) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  return all.size() <= max_chars ? all : all.substr(all.size() - max_chars);
}

// Runs `argv` in `dir` with stdout and stderr to `log` and $HOME set to `home`; returns the exit
// status (127: not run).
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                const std::filesystem::path& log, const std::filesystem::path& home) {
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> environment = {"HOME=" + home.string()};
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (std::string(*entry).rfind("HOME=", 0) != 0) environment.emplace_back(*entry);
  }
  std::vector<char*> env;
  for (const std::string& entry : environment) env.push_back(const_cast<char*>(entry.c_str()));
  env.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    ::execve(args[0], args.data(), env.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

// The seconds of a "<label>: 0 hours 0 minutes 15 seconds (15.705 seconds)" line of the log.
double logged_seconds(const std::string& log, const std::string& label) {
  const std::regex pattern(label + R"(:[^(\n]*\(([0-9.]+) seconds\))");
  std::smatch match;
  return std::regex_search(log, match, pattern) ? std::stod(match[1].str()) : 0.0;
}

// The .pov files we export use two directives, #version and #declare; any other (#fopen, #write,
// #include, #macro, ...) did not come from the exporter and is refused before POV-Ray parses it.
void check_only_exported_directives(const std::filesystem::path& pov_file) {
  const std::string text = read_input_file(pov_file, limits::kMaxTextFileBytes);
  for (size_t at = text.find('#'); at != std::string::npos; at = text.find('#', at + 1)) {
    if (text.compare(at, 9, "#version ") != 0 && text.compare(at, 9, "#declare ") != 0) {
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
      throw InputError(pov_file.string(), line, "",
                       "a POV-Ray directive other than #version and #declare: not an omni3d "
                       "export, not run");
    }
  }
}

// A $HOME for POV-Ray whose user povray.conf permits reading and writing in `dir` only (and no
// shell-outs). Removed on destruction. POV-Ray 3.7.0.10 (Debian 12) never applies the
// [File I/O Security] level of a povray.conf (its parser compares with != and stops at the
// first entry, so the level stays unset and restrictions are off): this is a second line of
// defence for fixed builds; check_only_exported_directives() is the first.
class RestrictedPovrayHome {
 public:
  explicit RestrictedPovrayHome(const std::filesystem::path& dir) {
    static std::atomic<int> counter{0};
    home_ = std::filesystem::temp_directory_path() /
            ("omni3d-povray-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(home_ / ".povray" / "3.7");
    std::ofstream conf(home_ / ".povray" / "3.7" / "povray.conf");
    conf << "; written by omni3d for one POV-Ray run\n"
         << "[File I/O Security]\nrestricted\n"
         << "[Shellout Security]\nforbidden\n"
         << "[Permitted Paths]\nread+write = \"" << dir.string() << "\"\n";
  }
  ~RestrictedPovrayHome() {
    std::error_code ignored;
    std::filesystem::remove_all(home_, ignored);
  }
  RestrictedPovrayHome(const RestrictedPovrayHome&) = delete;
  RestrictedPovrayHome& operator=(const RestrictedPovrayHome&) = delete;
  const std::filesystem::path& path() const { return home_; }

 private:
  std::filesystem::path home_;
};

}  // namespace

std::filesystem::path find_povray(const std::string& executable) {
  std::string name = executable;
  if (name.empty()) {
    const char* from_env = std::getenv("OMNI3D_POVRAY");
    name = from_env != nullptr && *from_env != '\0' ? from_env : "povray";
  }
  if (name.find('/') != std::string::npos) {
    if (is_executable(name)) return std::filesystem::absolute(name);
  } else if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
      if (is_executable(candidate)) return std::filesystem::absolute(candidate);
    }
  }
  throw InputError(name, 0, "",
                   "POV-Ray not found (install povray 3.7: scripts/setup.sh; or set OMNI3D_POVRAY "
                   "to its executable)");
}

PovrayResult render_with_povray(const std::filesystem::path& pov_file, int width, int height,
                                const PovrayOptions& options) {
  if (options.samples_per_axis < 1 || options.samples_per_axis > 9) {
    throw InputError(pov_file.string(), 0, "samples_per_axis", "must be in 1..9");
  }
  if (!std::filesystem::is_regular_file(pov_file)) {
    throw InputError(pov_file.string(), 0, "", "no such POV-Ray scene file");
  }
  check_only_exported_directives(pov_file);
  const std::filesystem::path povray = find_povray(options.executable);
  const std::filesystem::path dir = std::filesystem::absolute(pov_file).parent_path();
  const std::string stem = pov_file.stem().string();
  const std::string image_name = stem + ".povray.exr";
  PovrayResult result;
  result.log = dir / (stem + ".povray.log");

  const int n = options.samples_per_axis;
  const bool native = options.native_antialiasing;
  const int render_width = native ? width : width * n, render_height = native ? height : height * n;
  std::vector<std::string> argv = {povray.string(),
                                   "+I" + pov_file.filename().string(),
                                   "+O" + image_name,
                                   "+FE",  // OpenEXR: linear, floating point
                                   "+W" + std::to_string(render_width),
                                   "+H" + std::to_string(render_height),
                                   "+WT" + std::to_string(std::max(1, options.threads)),
                                   "-D",  // no display window
                                   "-V",
                                   "Output_Alpha=off",
                                   "File_Gamma=1.0",
                                   "Pause_When_Done=off"};
  if (native) {
    for (const std::string& arg :
         std::vector<std::string>{"+A0.0", "+AM1", "+R" + std::to_string(n), "-J"}) {
      argv.push_back(arg);
    }
  } else {
    argv.push_back("-A");
  }
  std::error_code ignored;
  std::filesystem::remove(dir / image_name, ignored);

  const auto start = std::chrono::steady_clock::now();
  const RestrictedPovrayHome home(dir);
  const int status = run_process(argv, dir, result.log, home.path());
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (status != 0 || !std::filesystem::is_regular_file(dir / image_name)) {
    throw InputError(pov_file.string(), 0, "",
                     "POV-Ray failed (exit " + std::to_string(status) + "); end of " +
                         result.log.string() + ":\n" + tail_of_file(result.log, 1500));
  }

  const std::string log = tail_of_file(result.log, 1 << 20);
  result.parse_seconds = logged_seconds(log, "Parse Time");
  result.trace_seconds = logged_seconds(log, "Trace Time");
  cv::Mat image = read_image(dir / image_name);
  image.convertTo(image, CV_32F);
  if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_RGBA2RGB);
  if (image.channels() == 3) {
    cv::Mat grey;
    cv::transform(image, grey, cv::Matx<float, 1, 3>(1.0f / 3, 1.0f / 3, 1.0f / 3));
    image = grey;
  }
  if (image.cols != render_width || image.rows != render_height) {
    throw InputError((dir / image_name).string(), 0, "",
                     "POV-Ray wrote an image of the wrong size");
  }
  if (!native && n > 1) {
    cv::resize(image, result.radiance, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  } else {
    result.radiance = image;
  }
  return result;
}

}  // namespace omni3d::sim
