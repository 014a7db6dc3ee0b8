#pragma once
// A child process of a test or benchmark (a node, roslaunch, rosbag, a tool), started with
// posix_spawn (no shell), stdin from /dev/null, stdout and stderr appended to a log file (no
// log: stdout to /dev/null, stderr shown). Its exit status and time are kept. Destroyed while
// running, it gets SIGINT, then SIGKILL after `grace` seconds.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace gail_vr {
namespace test {

class ChildProcess {
public:
  using Clock = std::chrono::steady_clock;

  // args[0] is the executable (absolute path).
  explicit ChildProcess(std::vector<std::string> args, const std::string& log = "", double grace = 10)
      : args_(args), log_(log), grace_(grace) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (log.empty()) {
      posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    } else {
      posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    }
    const int rc = posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
    start_ = Clock::now();
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  // Whether it still runs (reaps it once it has exited).
  bool running() {
    if (exited_) return false;
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) record(st);
    return !exited_;
  }

  // Waits up to timeout_s (< 0: forever) for the process to end; true if it did.
  bool wait(double timeout_s) {
    if (timeout_s < 0 && !exited_) {
      int st = 0;
      if (waitpid(pid_, &st, 0) == pid_) record(st);
    }
    const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      if (Clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  // Exit code, or 128 + signal number; -1 while running.
  int status() {
    running();
    return exit_code_;
  }

  // SIGINT, then SIGKILL after the grace period; returns the status.
  int stop() {
    if (running()) {
      kill(pid_, SIGINT);
      if (!wait(grace_)) {
        kill(pid_, SIGKILL);
        wait(-1);
      }
    }
    return status();
  }

  void signal(int sig) {
    if (running()) kill(pid_, sig);
  }

  // Seconds from the start to the exit (once it has exited), and the exit time.
  double secondsToExit() const { return std::chrono::duration<double>(end_ - start_).count(); }
  Clock::time_point exitTime() const { return end_; }

  const std::string& logPath() const { return log_; }
  std::string log() const {
    std::ifstream f(log_);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }

  // The command line and the end of the log, for failure messages.
  std::string describe() const {
    std::string s = "command:";
    for (const std::string& a : args_) s += " " + a;
    if (!log_.empty()) {
      std::string text = log();
      if (text.size() > 6000) text = "...\n" + text.substr(text.size() - 6000);
      s += "\n--- " + log_ + " ---\n" + text;
    }
    return s;
  }

private:
  void record(int st) {
    exited_ = true;
    end_ = Clock::now();
    exit_code_ = WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 128 + WTERMSIG(st) : -1;
  }

  std::vector<std::string> args_;
  std::string log_;
  double grace_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  Clock::time_point start_, end_;
};

}  // namespace test
}  // namespace gail_vr
