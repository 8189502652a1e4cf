#pragma once
// Writing output files so that nobody ever sees half of one. The bytes go to a new temporary
// file in the target's own directory (".<name>.tmp-<pid>-<counter>", created exclusively),
// which is then renamed over the target: rename() within one file system is atomic, so a reader
// (or a crash or kill of this process) sees either the old file or the complete new one, and an
// existing target is untouched unless the whole write succeeded. No fsync: the data is as safe
// against power loss as any ordinary write, which suits renders that can be made again, and a
// turntable of many frames does not pay a disk flush per frame.
//
// Errors: any failure removes the temporary file and throws std::runtime_error with one line
// naming the path and the system's reason, e.g. "cannot write out/x.png: No such file or
// directory".

#include <cstdint>
#include <span>
#include <string>

namespace orbit::image {

/// Writes `bytes` to `path` atomically as described above. The path "-" writes the bytes to
/// standard output instead (binary, then flushed; an error is "cannot write to standard output:
/// <reason>"). A new file gets mode 0666 less the umask, as any file the program creates; an
/// existing one is replaced by a new file (its old mode is not kept). A target that is a
/// directory fails with "cannot write <path>: Is a directory" before anything is created.
void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes);

}  // namespace orbit::image
