#pragma once
// Runs a program to completion and captures its exit status, stdout and stderr: the CLI tests
// judge the `orbit` process exactly as a user or script sees it.

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace orbit::testing {

struct ProcessResult {
  int exitStatus = -1;      ///< the exit code, or -1 when the process died of a signal
  int signal = 0;           ///< the signal that ended it, if any
  long maxResidentKiB = 0;  ///< its peak resident memory (getrusage's ru_maxrss)
  std::string out, err;
};

/// This process's environment with `env` entries ("NAME=value") added, replacing variables of
/// the same name; of two entries of `env` with one name, the later wins (so a test can append
/// to kOrbitEnvironment to change one of its variables).
inline std::vector<std::string> environmentWith(const std::vector<std::string>& env) {
  std::vector<std::string> environment;
  for (std::size_t i = env.size(); i-- > 0;) {
    const std::string name = env[i].substr(0, env[i].find('='));
    bool later = false;
    for (const std::string& kept : environment) later = later || kept.substr(0, kept.find('=')) == name;
    if (!later) environment.push_back(env[i]);
  }
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const std::string& added : env) replaced = replaced || added.substr(0, added.find('=')) == name;
    if (!replaced) environment.push_back(entry);
  }
  return environment;
}

inline std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> p;
  for (std::string& s : strings) p.push_back(s.data());
  p.push_back(nullptr);
  return p;
}

/// Starts argv[0] in the background with stdout discarded and stderr discarded or sent to the
/// file `stderrPath`, and returns its pid, for tests that interrupt a process (kill, then
/// waitpid).
inline pid_t spawnInBackground(std::vector<std::string> argv, const std::vector<std::string>& env = {},
                               const std::string& stderrPath = "/dev/null") {
  std::vector<std::string> environment = environmentWith(env);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc =
      posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, pointers(argv).data(), pointers(environment).data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0]);
  return pid;
}

/// Runs argv[0] with the given arguments. When `stdoutPath` is set, stdout goes to that file
/// instead of being captured (e.g. /dev/full to make writes fail). `env` entries ("NAME=value")
/// are added to this process's environment, replacing variables of the same name.
inline ProcessResult runProcess(const std::vector<std::string>& argv,
                                const std::optional<std::string>& stdoutPath = std::nullopt,
                                const std::vector<std::string>& env = {}) {
  std::vector<std::string> environment = environmentWith(env);
  std::vector<char*> envp = pointers(environment);
  std::array<int, 2> outPipe{}, errPipe{};
  if (pipe(outPipe.data()) != 0 || pipe(errPipe.data()) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdoutPath) {
    posix_spawn_file_actions_addopen(&actions, 1, stdoutPath->c_str(), O_WRONLY, 0);
  } else {
    posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
  }
  posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
  posix_spawn_file_actions_addclose(&actions, outPipe[0]);
  posix_spawn_file_actions_addclose(&actions, errPipe[0]);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(outPipe[1]);
  close(errPipe[1]);
  if (rc != 0) {
    close(outPipe[0]);
    close(errPipe[0]);
    throw std::runtime_error("cannot start " + argv[0]);
  }
  ProcessResult result;
  std::array<pollfd, 2> fds{{{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}}};
  std::array<std::string*, 2> sinks{&result.out, &result.err};
  int open = 2;
  while (open > 0) {
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || (fds[i].revents & (POLLIN | POLLHUP)) == 0) continue;
      char buf[4096];
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  result.maxResidentKiB = usage.ru_maxrss;
  if (WIFEXITED(status)) result.exitStatus = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

}  // namespace orbit::testing
