#pragma once
// Every output path is checked before any work. A problem is an InputError (exit status 2) whose
// message is one sentence naming the path and what to do:
//
//   check_output_file(args.out, "--out");           // a file omni3d writes (write_file_atomic)
//   check_output_folder(flags.out, "--out");        // a folder omni3d replaces (StagingDir)
//   // "command line: --out: '.' is the working directory or a folder above it; ..."
//
// An existing folder is replaced only when omni3d wrote it: it holds the marker file
// kOutputMarker. Never replaced: the working directory or a folder above it, the home folder, a
// symbolic link, a file, a folder that holds anything but omni3d's output. A missing output
// folder is created with its parents; a missing parent of an output file is an error (a typo
// should not silently create folders for one file). Nor is a mount point replaced (a rename
// cannot move one), and no output may be, hold or lie inside an input:
//
//   check_outputs_against_inputs({{"--out", args.out}}, {{"SEQUENCE", args.sequence},
//                                                        {"--rig", args.rig}});
//   // "command line: --out: 'seq' is the input 'seq' (SEQUENCE); ..."
//
// Paths are compared as the kernel resolves them: links followed, `..` taken after the link
// before it (`link/../x` is the folder above the link's target, as `ls link/../x` shows).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace omni3d {

class ConfigNode;

// Paths with the flag (or argument, e.g. "SEQUENCE") that named each.
using FlagPaths = std::vector<std::pair<std::string, std::filesystem::path>>;

// The file in every output folder that says omni3d wrote it (and may replace it as a whole).
inline constexpr const char* kOutputMarker = ".omni3d-output";

// Throws InputError when `file` cannot be written as a file: an empty or over-long path, a
// folder, a device or other non-regular file, a missing, read-only or full parent folder.
void check_output_file(const std::filesystem::path& file, const std::string& flag);

// Throws InputError when two of the outputs (flag, path) of one command are the same file.
void check_distinct_outputs(const FlagPaths& outputs);

// Throws InputError when an output (file or folder) is one of the inputs, lies inside an input
// folder or holds an input; the message names both paths and their flags. Empty paths are
// skipped. Nothing on disk is touched.
void check_outputs_against_inputs(const FlagPaths& outputs, const FlagPaths& inputs);

// Appends to `inputs`, under `flag`, the existing files that string values of `node` name
// (relative to `base_dir` unless absolute): the textures and meshes of a scene, the scene and rig
// of a scenario's stages.
void add_files_named_in(const ConfigNode& node, const std::filesystem::path& base_dir,
                        const std::string& flag, FlagPaths* inputs);
// The same for a YAML file, relative to its own folder; a file that cannot be parsed names none
// (its loader reports it).
void add_files_named_in(const std::filesystem::path& yaml, const std::string& flag,
                        FlagPaths* inputs);

// Throws InputError when `folder` cannot be written, or may not be replaced, as an output folder
// (a StagingDir's).
void check_output_folder(const std::filesystem::path& folder, const std::string& flag);
// The same for a folder that omni3d writes outputs into one by one (prepare_output_root, `run
// --out`), which is never renamed: it may be a mount point.
void check_output_root(const std::filesystem::path& folder, const std::string& flag);

// The folder a user means, without a trailing separator ("out/" -> "out") or `.` parts, and
// lexically normal unless a link before a `..` makes that another folder (then resolved).
std::filesystem::path output_folder_path(const std::filesystem::path& folder);

// True when `path` is the root of a mount (its device differs from its parent's, or the kernel
// says so): a rename can neither replace nor move it.
bool is_mount_point(const std::filesystem::path& path);

// True when `folder` is an existing folder holding the marker (it is omni3d's output).
bool is_omni3d_output_folder(const std::filesystem::path& folder);

// The error for a failed write of `path` with errno `error_number`: what happened in words (a
// full disk, a read-only folder, ...) and what to do. `action` is e.g. "cannot write".
[[noreturn]] void throw_write_error(const std::filesystem::path& path, int error_number,
                                    const std::string& action);

}  // namespace omni3d
