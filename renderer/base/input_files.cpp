#include "base/input_files.hpp"

#include <sys/stat.h>

#include <map>
#include <mutex>
#include <utility>

namespace orbit::base {
namespace {

std::mutex mutex;
std::map<std::pair<dev_t, ino_t>, std::string>& noted() {
  static std::map<std::pair<dev_t, ino_t>, std::string> files;
  return files;
}

}  // namespace

void noteInputFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;
  const std::lock_guard lock(mutex);
  noted().emplace(std::pair(st.st_dev, st.st_ino), path);
}

std::optional<std::string> inputFileAt(dev_t device, ino_t inode) {
  const std::lock_guard lock(mutex);
  const auto it = noted().find({device, inode});
  if (it == noted().end()) return std::nullopt;
  // Still that file? A removed input's inode number may since belong to a new file.
  struct stat st {};
  if (::stat(it->second.c_str(), &st) != 0 || st.st_dev != device || st.st_ino != inode) {
    noted().erase(it);
    return std::nullopt;
  }
  return it->second;
}

void forgetInputFiles() {
  const std::lock_guard lock(mutex);
  noted().clear();
}

}  // namespace orbit::base
