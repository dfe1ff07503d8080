// Running programs from tests (process.h).
#include "process.h"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "files.h"

extern char** environ;

namespace vecsym::testing {

namespace {

/// fork + exec with `limits` set in the child (posix_spawn cannot set resource limits). The child
/// calls only what is safe after fork in a threaded parent, then execs or exits 127.
pid_t spawn_limited(char* const argv[], const std::filesystem::path& stdin_path, const std::filesystem::path& out,
                    const std::filesystem::path& err, const ProcessLimits& limits) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  if (limits.address_space_bytes_ > 0) {
    const rlimit limit{limits.address_space_bytes_, limits.address_space_bytes_};
    if (::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(127);
  }
  const int in_fd = ::open(stdin_path.c_str(), O_RDONLY);
  const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (in_fd < 0 || out_fd < 0 || err_fd < 0) ::_exit(127);
  ::dup2(in_fd, 0);
  ::dup2(out_fd, 1);
  ::dup2(err_fd, 2);
  ::execvp(argv[0], argv);
  ::_exit(127);
}

}  // namespace

ProcessRun run_process(const std::vector<std::string>& argv_words, double deadline_seconds,
                       const std::filesystem::path& stdin_path, const std::filesystem::path& scratch,
                       const ProcessLimits& limits) {
  static int counter = 0;
  const std::string tag = std::to_string(++counter);
  const std::filesystem::path out = scratch / ("out" + tag), err = scratch / ("err" + tag);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, stdin_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> words = argv_words;
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  ProcessRun r;
  int spawned = 0;
  if (limits.address_space_bytes_ > 0) {
    pid = spawn_limited(argv.data(), stdin_path, out, err, limits);
    spawned = pid > 0 ? 0 : -1;
  } else {
    spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  }
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) FAIL("cannot start " << words[0]);
  int status = 0;
  rusage usage{};
  while (true) {
    pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    r.seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (r.seconds_ > deadline_seconds) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      r.timed_out_ = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.code_ = (!r.timed_out_ && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.signal_ = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  r.peak_rss_kb_ = usage.ru_maxrss;
  r.out_ = read_file(out);
  r.err_ = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

ProcessRun run_vecsym(const std::vector<std::string>& args, double deadline_seconds,
                      const std::filesystem::path& stdin_path, const std::filesystem::path& scratch,
                      const ProcessLimits& limits) {
  std::vector<std::string> words{VECSYM_EXE};
  words.insert(words.end(), args.begin(), args.end());
  return run_process(words, deadline_seconds, stdin_path, scratch, limits);
}

ProcessRun run_vecsym_shell(const std::string& shell_args, double deadline_seconds,
                            const std::filesystem::path& stdin_path, const std::filesystem::path& scratch) {
  return run_process({"/bin/sh", "-c", std::string("exec '") + VECSYM_EXE + "' " + shell_args}, deadline_seconds,
                     stdin_path, scratch);
}

std::string capture(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buffer[4096];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
    pclose(p);
  }
  return out;
}

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

void require_clear_error(const ProcessRun& r, const std::string& prefix) {
  INFO("stderr: " << r.err_ << " (" << r.seconds_ << " s)");
  REQUIRE_FALSE(r.timed_out_);
  CHECK(r.code_ == 2);
  CHECK(r.out_.empty());
  CHECK(count_lines(r.err_) == 1);
  CHECK(r.err_.rfind(prefix, 0) == 0);
}

}  // namespace vecsym::testing
