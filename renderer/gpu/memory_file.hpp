#pragma once
// Device memory that lives in a file, and the file size limit (RLIMIT_FSIZE, `ulimit -f`).
//
// Mesa's lavapipe from 24.x on keeps all of a device's memory in one anonymous file (a memfd
// named "allocation fd"): every vkAllocateMemory places the allocation in that file, lowest hole
// first, and grows the file with ftruncate when it ends past the file's end. Lavapipe does not
// check that ftruncate: past the process's file size limit the growth fails (EFBIG) and the
// first touch of the new memory kills the process with SIGBUS. Lavapipe 22.3 (Debian 12's own)
// allocates with malloc and has no such file.
//
// So Orbit finds the file that the driver opened while the device was made (by name, in
// /proc/self/fd) and, before each allocation, checks that the file can grow by the allocation
// without passing the limit. The file's end is at most the current file size rounded up to a
// page, plus the allocation: refusing past that bound never lets the file pass the limit.

#include <cstdint>
#include <optional>
#include <vector>

namespace orbit::gpu {

/// This process's open descriptors that are a Mesa device-memory file (name "allocation fd").
std::vector<int> driverMemoryFiles();

/// The descriptors in `after` that are not in `before` (both from driverMemoryFiles()).
std::vector<int> newMemoryFiles(const std::vector<int>& before, const std::vector<int>& after);

/// The largest size that allocating `bytes` more could grow the largest of `files` to
/// (0 when `files` is empty).
std::uint64_t memoryFileGrowth(const std::vector<int>& files, std::uint64_t bytes);

/// The soft file size limit in bytes, or nothing when there is none (RLIM_INFINITY).
std::optional<std::uint64_t> fileSizeLimit();

/// Throws GpuError, one line naming `what`, its size, the limit and what the file would need,
/// when allocating `bytes` for `what` could grow one of `files` past the file size limit.
void checkMemoryFileRoom(const std::vector<int>& files, std::uint64_t bytes, const char* what);

}  // namespace orbit::gpu
