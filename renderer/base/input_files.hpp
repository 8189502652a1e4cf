#pragma once
// The files this process reads as input, remembered by identity (device and inode), so that no
// output can replace one (docs/design.md: "Inputs are never written"): `orbit render -o scene.json
// scene.json`, a turntable whose frames would land on a texture, a symbolic link whose target is
// the OBJ. Loaders note every file they open; the output writer (output_file.hpp) refuses a
// target that is one of them. Thread-safe: meshes load on a thread of their own.

#include <sys/types.h>
#include <optional>
#include <string>

namespace orbit::base {

/// Remembers `path` as an input of this process (ignored when it cannot be stat'ed: then it was
/// not read either).
void noteInputFile(const std::string& path);

/// The path an input was noted under when the file (st_dev, st_ino) is one, or nothing.
std::optional<std::string> inputFileAt(dev_t device, ino_t inode);

/// For tests: forget every noted input.
void forgetInputFiles();

}  // namespace orbit::base
