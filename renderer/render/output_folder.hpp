#pragma once
// A sequence's output folder (sequence_runner.hpp): whether it can be made, making it, which of
// its frames are already whole, and the clean-up of a killed run's temporary files. File names
// and kinds come from frame_files.hpp.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/sequence_plan.hpp"

namespace orbit::render {

/// Checks, before any GPU work, that `dir` exists or can be made: the nearest folder that exists
/// on its path must be a writable folder. Nothing is created yet. Throws runtime errors naming
/// the folder (InternalError for an empty name: the front end asks for one).
void checkOutputFolder(const std::string& dir);

/// Makes `dir` (and its parents) when missing.
void makeOutputFolder(const std::string& dir);

/// True when every one of `paths` (a frame's files) is a complete file of its kind (by its name,
/// frame_files.hpp) of the given size.
bool isWholeFrame(const std::vector<std::string>& paths, std::uint32_t width, std::uint32_t height);

/// The frame a file of a sequence belongs to: "frame_0007.png" or any of its surface files
/// ("frame_0007.depth.exr", ...), whatever the options of the run that wrote it; nothing for
/// other names.
std::optional<std::size_t> frameOfFile(const std::string& name);

/// Removes temporary files that a killed run left for frames in [range.begin, range.end):
/// ".frame_0007.png.tmp-<pid>-<n>", ".frame_0007.depth.exr.tmp-..." (base/output_file.hpp).
/// Nobody else writes those frames. (The pose files and objects.json, which every slice writes,
/// are left alone: another slice may be writing them now.)
void removeStaleTemporaries(const std::filesystem::path& dir, const FrameRange& range);

}  // namespace orbit::render
