// run_process(): posix_spawn + wait4, with a watchdog thread for the timeout.
#include "process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

extern char** environ;

namespace vecsym::bench {
namespace {

/// The parent's environment with `extra` added or replaced, as KEY=VALUE strings.
std::vector<std::string> child_environment(const std::map<std::string, std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    std::string kv(*e);
    std::string key = kv.substr(0, kv.find('='));
    if (!extra.count(key)) env.push_back(kv);
  }
  for (const auto& [k, v] : extra) env.push_back(k + "=" + v);
  return env;
}

std::vector<char*> c_strings(std::vector<std::string>& v) {
  std::vector<char*> out;
  for (auto& s : v) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

/// Kills `pid` unless `disarm()` is called before the timeout.
class Watchdog {
 public:
  Watchdog(pid_t pid, std::chrono::milliseconds timeout)
      : thread_([this, pid, timeout] {
          std::unique_lock lock(mutex_);
          if (!cv_.wait_for(lock, timeout, [this] { return done_; })) {
            fired_ = true;
            kill(pid, SIGKILL);
          }
        }) {}
  bool disarm() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_one();
    thread_.join();
    return fired_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false, fired_ = false;
  std::thread thread_;
};

}  // namespace

ProcessResult run_process(const ProcessSpec& spec) {
  ProcessResult r;
  char stderr_template[] = "/tmp/vecsym-bench-stderr-XXXXXX";
  const int stderr_fd = mkstemp(stderr_template);
  if (stderr_fd < 0) return r;
  unlink(stderr_template);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, spec.stdout_path_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd, STDERR_FILENO);

  std::vector<std::string> args = spec.argv_;
  std::vector<std::string> env = child_environment(spec.env_);
  std::vector<char*> argv = c_strings(args), envp = c_strings(env);

  pid_t pid = 0;
  const auto start = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.stderr_ = std::string("posix_spawn: ") + std::strerror(rc);
    close(stderr_fd);
    return r;
  }
  r.started_ = true;
  Watchdog watchdog(pid, spec.timeout_);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  const auto end = std::chrono::steady_clock::now();
  r.timed_out_ = watchdog.disarm();
  r.wall_ms_ = std::chrono::duration<double, std::milli>(end - start).count();
  auto ms_of = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) / 1e3;
  };
  r.cpu_ms_ = ms_of(usage.ru_utime) + ms_of(usage.ru_stime);
  r.max_rss_mb_ = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
  r.exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);

  constexpr std::size_t kStderrKept = 4096;
  lseek(stderr_fd, 0, SEEK_SET);
  char buf[kStderrKept];
  const ssize_t n = read(stderr_fd, buf, sizeof buf);
  if (n > 0) r.stderr_.assign(buf, static_cast<std::size_t>(n));
  close(stderr_fd);
  return r;
}

std::string command_line(const ProcessSpec& spec) {
  std::string out;
  for (const auto& [k, v] : spec.env_) out += k + "=" + v + " ";
  for (std::size_t i = 0; i < spec.argv_.size(); ++i) {
    const std::string& a = spec.argv_[i];
    const bool quote = a.find_first_of(" \t'\"$") != std::string::npos;
    out += (i ? " " : "") + (quote ? "'" + a + "'" : a);
  }
  if (spec.stdout_path_ != "/dev/null") out += " > " + spec.stdout_path_;
  else out += " > /dev/null";
  return out;
}

}  // namespace vecsym::bench
