#pragma once
// A child process of a rostest client (a node, roslaunch, rosbag, a tool), started with
// posix_spawn (no shell), its stdout and stderr appended to a log file, and its exit status
// kept. Destroyed while running, it gets SIGINT, then SIGKILL after `grace` seconds.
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
  // args[0] is the executable (absolute path). log: where stdout and stderr go ("" : /dev/null).
  explicit ChildProcess(std::vector<std::string> args, const std::string& log = "", double grace = 10)
      : args_(args), log_(log), grace_(grace) {
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string out = log.empty() ? "/dev/null" : log;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    const int rc = posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) throw std::runtime_error("cannot start " + args[0] + ": " + std::strerror(rc));
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool running() {
    poll();
    return !exited_;
  }

  // Waits up to timeout_s for the process to end; true if it did.
  bool wait(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (running()) {
      if (std::chrono::steady_clock::now() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return true;
  }

  // Exit code, or 128 + signal number; -1 while running.
  int status() {
    poll();
    if (!exited_) return -1;
    if (WIFEXITED(raw_status_)) return WEXITSTATUS(raw_status_);
    if (WIFSIGNALED(raw_status_)) return 128 + WTERMSIG(raw_status_);
    return -1;
  }

  // SIGINT, then SIGKILL after the grace period; returns the status.
  int stop() {
    if (running()) {
      kill(pid_, SIGINT);
      if (!wait(grace_)) {
        kill(pid_, SIGKILL);
        wait(5);
      }
    }
    return status();
  }

  void signal(int sig) {
    if (running()) kill(pid_, sig);
  }

  pid_t pid() const { return pid_; }

  // The command line and the log, for failure messages.
  std::string describe() const {
    std::string s = "command:";
    for (const std::string& a : args_) s += " " + a;
    if (!log_.empty()) {
      std::ifstream f(log_);
      std::stringstream ss;
      ss << f.rdbuf();
      std::string text = ss.str();
      if (text.size() > 6000) text = "...\n" + text.substr(text.size() - 6000);
      s += "\n--- " + log_ + " ---\n" + text;
    }
    return s;
  }

private:
  void poll() {
    if (exited_) return;
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) {
      exited_ = true;
      raw_status_ = st;
    }
  }

  std::vector<std::string> args_;
  std::string log_;
  double grace_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int raw_status_ = 0;
};

}  // namespace test
}  // namespace gail_vr
