// Running programs from tests (process.h).
#include "process.h"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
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

ProcessRun run_process(const std::vector<std::string>& argv_words, double deadline_seconds,
                       const std::filesystem::path& stdin_path, const std::filesystem::path& scratch) {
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
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) FAIL("cannot start " << words[0]);
  int status = 0;
  while (true) {
    pid_t done = ::waitpid(pid, &status, WNOHANG);
    r.seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (r.seconds_ > deadline_seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out_ = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.code_ = (!r.timed_out_ && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out_ = read_file(out);
  r.err_ = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

ProcessRun run_vecsym(const std::vector<std::string>& args, double deadline_seconds,
                      const std::filesystem::path& stdin_path, const std::filesystem::path& scratch) {
  std::vector<std::string> words{VECSYM_EXE};
  words.insert(words.end(), args.begin(), args.end());
  return run_process(words, deadline_seconds, stdin_path, scratch);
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
