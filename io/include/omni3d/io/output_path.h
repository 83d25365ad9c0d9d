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
// should not silently create folders for one file).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace omni3d {

// The file in every output folder that says omni3d wrote it (and may replace it as a whole).
inline constexpr const char* kOutputMarker = ".omni3d-output";

// Throws InputError when `file` cannot be written as a file: an empty or over-long path, a
// folder, a device or other non-regular file, a missing, read-only or full parent folder.
void check_output_file(const std::filesystem::path& file, const std::string& flag);

// Throws InputError when two of the outputs (flag, path) of one command are the same file.
void check_distinct_outputs(
    const std::vector<std::pair<std::string, std::filesystem::path>>& outputs);

// Throws InputError when `folder` cannot be written, or may not be replaced, as an output folder.
void check_output_folder(const std::filesystem::path& folder, const std::string& flag);

// The folder a user means: lexically normal, without a trailing separator ("out/" -> "out").
std::filesystem::path output_folder_path(const std::filesystem::path& folder);

// True when `folder` is an existing folder holding the marker (it is omni3d's output).
bool is_omni3d_output_folder(const std::filesystem::path& folder);

// The error for a failed write of `path` with errno `error_number`: what happened in words (a
// full disk, a read-only folder, ...) and what to do. `action` is e.g. "cannot write".
[[noreturn]] void throw_write_error(const std::filesystem::path& path, int error_number,
                                    const std::string& action);

}  // namespace omni3d
