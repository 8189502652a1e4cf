#pragma once
// The one writer of every output file (PNGs, frame sequences, pose files, screenshots), which
// looks at what it is writing to before it writes (docs/design.md, "The `orbit` command"):
//
//   "-"                        standard output (binary, then flushed)
//   /dev/stdout, /dev/stderr,  that descriptor of this process, written as it is (appending
//   /dev/fd/N, /proc/self/fd/N where it appends), never followed to a file and renamed over
//   a new path                 a temporary file in the target's folder (".<name>.tmp-<pid>-<n>",
//   an existing regular file   created exclusively), renamed over the target once complete:
//                              a reader, a crash or a kill sees the old file or the whole new one
//   a symbolic link            followed (a chain of them too); its target is written as above,
//                              in the target's folder, and the link itself stays; a dangling link
//                              creates its target; a loop is an error
//   a character device, FIFO   written directly, in place, never renamed over (/dev/null,
//   or socket                  /dev/stdout, a named pipe; a Unix socket is connected to)
//   a directory                an error, before anything is created
//   a block device             refused: a PNG written over a disk destroys it
//   a file this process read   refused (base/input_files.hpp): inputs are never written
//
// No fsync: a render can be made again, and a turntable of many frames does not pay a flush per
// frame. A replaced file gets mode 0666 less the umask; its old mode is not kept.
//
// After SIGINT or SIGTERM (base/interrupt.hpp) nothing more is renamed into place: the
// temporary file is removed and orbit::Interrupted thrown.
//
// Errors are one line naming the path: std::runtime_error with the system's reason for what
// the system refuses ("cannot write out/x.png: No such file or directory"), InputError for what
// Orbit refuses by rule (an input, a block device).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace orbit::base {

enum class OutputKind {
  NewFile,      ///< nothing there yet: created through a temporary file and a rename
  RegularFile,  ///< replaced through a temporary file and a rename
  Stream,       ///< a character device, FIFO or socket: written directly
  Descriptor,   ///< "-", /dev/stdout, /dev/fd/N and the like: that descriptor of this process
};

struct OutputTarget {
  OutputKind kind = OutputKind::NewFile;
  /// Where the bytes go: for files the end of any chain of symbolic links (the name that is
  /// renamed over); for streams and descriptors the path as given.
  std::string path;
};

/// Classifies `path` as the table above says and checks, without writing anything, that it
/// can be written: the folder of a new or replaced file exists and is writable. Call it before
/// the work that produces the bytes, so that a bad -o costs nothing. Throws as described above.
OutputTarget resolveOutput(const std::string& path);

/// Resolves `path` again (it may have changed since) and writes `bytes` there.
void writeOutput(const std::string& path, std::span<const std::uint8_t> bytes);
/// The same for text (pose files, objects.json).
void writeTextOutput(const std::string& path, std::string_view text);

}  // namespace orbit::base
