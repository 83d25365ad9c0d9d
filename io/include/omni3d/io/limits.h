#pragma once
// The stated limits of omni3d's inputs, in one place (the table in docs/LIMITS.md lists them).
// Each is checked before anything is allocated, staged or written, and a value beyond it is an
// InputError that names the value and the limit:
//
//   check_limit(spec.width, limits::kMaxImageSide, file, line, "camera.width");
//   const int threads = resolved_thread_count(options.threads, "--threads");  // 0: all cores
#include <cstdint>
#include <filesystem>
#include <string>

namespace omni3d {
namespace limits {

// Files read as input: regular files only (not a device, a FIFO or a folder), at most this big.
inline constexpr std::uintmax_t kMaxTextFileBytes = 256ull << 20;    // YAML, JSON, OBJ
inline constexpr std::uintmax_t kMaxImageFileBytes = 2048ull << 20;  // PNG, EXR, ...
// YAML: nesting of maps and sequences, and the nodes that aliases may add when expanded
// (a "billion laughs" file is refused, not expanded).
inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::int64_t kMaxYamlAliasNodes = 100000;
// JSON read back (baselines, variant caches): nesting of objects and arrays.
inline constexpr int kMaxJsonDepth = 64;
// Images read or rendered: each side and the pixel count.
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::int64_t kMaxImagePixels = 8192ll * 8192;
// Images searched for a board (calibrate, stereo-calibrate): the detector's peak memory on the
// worst content (uniform noise, measured with /usr/bin/time -v, one thread) is 3.8 GB at 4096^2
// and past 8.8 GB at 8192^2, so a board is searched for in images of at most 4096^2 pixels.
inline constexpr std::int64_t kMaxBoardSearchPixels = 4096ll * 4096;
// Rendering: n x n samples per pixel; the sigma of the Gaussian blur of a render, pixels.
inline constexpr int kMaxSamplesPerAxis = 64;
inline constexpr double kMaxBlurSigmaPx = 50;
// Worker threads of any command (0 means all cores, capped at this).
inline constexpr int kMaxThreads = 256;
// Checkerboards: inner corners per side; each square needs at least this many pixels.
inline constexpr int kMaxBoardCornersPerSide = 200;
inline constexpr int kMinPixelsPerSquare = 4;
// Images (views) in one calibration, and frames in one trajectory.
inline constexpr int kMaxViews = 10000;
inline constexpr int kMaxFrames = 100000;
// Coordinates, metres: every component of a position in a scene, rig or trajectory file (pose
// translations, look_from / look_at, path points and radii) and of an object's extent from its
// origin. Embree works in single precision, whose spacing at 100 km is 8 mm.
inline constexpr double kMaxCoordinateMetres = 1e5;
// Objects in one scene (checked before any is built).
inline constexpr std::int64_t kMaxSceneObjects = 10000;
// POV-Ray export: the resolution of the image maps of procedural textures, and their texels
// together (each is sampled and written as a 16-bit PNG, about 4 M texels per second of one core:
// 128 Mi texels are half a minute and at most 256 MiB; a 4096 x 4096 map is 16 Mi).
inline constexpr double kMaxTexelsPerMetre = 1e5;
inline constexpr std::int64_t kMaxPovTextureTexels = 128ll << 20;
// Time between two consecutive frames of a sequence (what a realtime replay may sleep), and so
// the lowest frame rate of a trajectory: 10^6 s (11.6 days).
inline constexpr std::int64_t kMaxFrameGapNs = 1'000'000'000'000'000;

// Plausibility of calibrations (CALIB.yaml, RIG.yaml: camera_files' named fields) and sensor
// designs (sim rig files): finite values that no real sensor has are refused when the file is
// read, naming file, line and key. Each bound is far beyond any real sensor yet small enough
// that the projections stay well inside double precision.
// Focal lengths (gamma_u, |gamma_v|, fx, fy), pixels: a 1e7 px focal length sees 0.1 degree
// across the largest image.
inline constexpr double kMaxFocalPx = 1e7;
// Principal point (u0, v0; a sim camera's principal_point), pixels: within 4 image sides of the
// largest image's origin either way.
inline constexpr double kMaxPrincipalPointPx = 4.0 * kMaxImageSide;
// Distortion coefficients (k1 ... k5; a sim camera's k1, k2): real lenses stay below 10.
inline constexpr double kMaxDistortion = 100.0;
// The unified model's xi (0 pinhole, 1 parabolic; hyperbolic mirrors lie between) and skew.
inline constexpr double kMaxXi = 100.0;
inline constexpr double kMaxSkew = 1.0;  // 45 degrees of pixel skew
// A sim camera's placement offset from the mirror's focus, metres (the mirror itself is at most
// 10 m: sim rig files' mirror a, b and rim_radius).
inline constexpr double kMaxCameraOffsetM = 10.0;
// A sim wide-angle lens's field of view (lens.fov_deg, full angle), degrees: 200, the widest
// fisheye lenses made; the unified model needs xi >= 0.18 to reach it.
inline constexpr double kMaxLensFovDeg = 200.0;
// Each component of a stereo rig's translation (RIG.yaml's translation_m), metres.
inline constexpr double kMaxRigTranslationM = 1000.0;

}  // namespace limits

// An InputError "<what> is V, above the limit of L" when value > limit.
void check_limit(std::int64_t value, std::int64_t limit, const std::string& file, int line,
                 const std::string& what);
// The thread count to use for `requested` (0: all cores, at most limits::kMaxThreads); a
// negative value or one above the limit is an InputError naming `flag`.
int resolved_thread_count(std::int64_t requested, const std::string& flag = "--threads");
// An image size within kMaxImageSide and kMaxImagePixels, else an InputError naming `file`.
void check_image_size(std::int64_t width, std::int64_t height, const std::string& file, int line,
                      const std::string& what);
// `file` is a regular file (following links) of at most `max_bytes`, else an InputError.
void check_input_file(const std::filesystem::path& file, std::uintmax_t max_bytes);
// Refuses (an InputError naming `folder` and both sizes) when the file system that will hold
// `folder` (its nearest existing parent) has fewer than `bytes` available.
void check_disk_space(const std::filesystem::path& folder, std::uintmax_t bytes);
// The whole of `file` after check_input_file.
std::string read_input_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

}  // namespace omni3d
