#include "gpu/memory_file.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

// How /proc/self/fd shows Mesa's file: "/memfd:allocation fd (deleted)".
constexpr std::string_view kMesaMemoryFile = "/memfd:allocation fd";

std::uint64_t pageSize() {
  const long page = ::sysconf(_SC_PAGESIZE);
  return page > 0 ? static_cast<std::uint64_t>(page) : 4096u;
}

std::uint64_t roundUp(std::uint64_t n, std::uint64_t to) { return (n + to - 1) / to * to; }

}  // namespace

std::vector<int> driverMemoryFiles() {
  std::vector<int> found;
  std::error_code ec;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator("/proc/self/fd", ec)) {
    std::error_code linkError;
    const std::string target = std::filesystem::read_symlink(e.path(), linkError).string();
    if (linkError || target.rfind(kMesaMemoryFile, 0) != 0) continue;
    try {
      found.push_back(std::stoi(e.path().filename().string()));
    } catch (const std::exception&) {  // not a descriptor number: not ours to judge
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::vector<int> newMemoryFiles(const std::vector<int>& before, const std::vector<int>& after) {
  std::vector<int> added;
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(added));
  return added;
}

std::uint64_t memoryFileGrowth(const std::vector<int>& files, std::uint64_t bytes) {
  std::uint64_t largest = 0;
  bool any = false;
  for (int fd : files) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) continue;
    any = true;
    largest = std::max(largest, static_cast<std::uint64_t>(st.st_size));
  }
  return any ? roundUp(largest, pageSize()) + bytes : 0;
}

std::optional<std::uint64_t> fileSizeLimit() {
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  return static_cast<std::uint64_t>(limit.rlim_cur);
}

void checkMemoryFileRoom(const std::vector<int>& files, std::uint64_t bytes, const char* what) {
  if (files.empty()) return;
  const std::optional<std::uint64_t> limit = fileSizeLimit();
  if (!limit) return;
  const std::uint64_t needed = memoryFileGrowth(files, bytes);
  if (needed <= *limit) return;
  throw GpuError("no room for " + std::string(what) + " of " + std::to_string(bytes) +
                 " bytes under the file size limit (ulimit -f) of " + std::to_string(*limit) +
                 " bytes: this driver keeps GPU memory in one file, which would grow to " + std::to_string(needed) +
                 " bytes; raise the limit");
}

}  // namespace orbit::gpu
