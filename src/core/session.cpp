#include "gail_vr/core/session.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numeric>

#include "gail_vr/core/stats_log.h"

extern char** environ;

namespace gail_vr {

namespace {

void makeDirs(const std::string& path) {
  std::string partial;
  for (size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && ::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST)
        throw std::runtime_error("cannot create directory " + partial + ": " + std::strerror(errno));
    }
    if (i < path.size()) partial += path[i];
  }
}

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / double(v.size()));
}

}  // namespace

int runWithoutShell(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  const int err = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void TrainingSession::log(const std::function<void(const std::string&)>& hook, const std::string& line) const {
  if (hook)
    hook(line);
  else
    std::fprintf(stderr, "%s: %s\n", options_.name.c_str(), line.c_str());
}

TrainingSession::TrainingSession(SessionOptions options, SessionHooks hooks)
    : options_(std::move(options)), hooks_(std::move(hooks)) {
  const std::string& dir = options_.output_dir;
  if (dir.empty()) throw SessionError("output_dir must not be empty");
  makeDirs(dir);
  // An exclusive lock on dir/.lock (released by the kernel however the process ends), holding
  // the owner's pid: a second session on the directory would truncate the first one's CSV.
  const std::string path = dir + "/.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) throw SessionError("output_dir: cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char owner[32] = {0};
    const ssize_t n = ::pread(fd, owner, sizeof owner - 1, 0);
    ::close(fd);
    throw SessionError("output_dir: " + dir + " is in use by another trainer (pid " +
                       (n > 0 ? std::string(owner, size_t(n)) : std::string("?")) + ", " + path + ")");
  }
  const std::string pid = std::to_string(::getpid());
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != ssize_t(pid.size()))
    log(hooks_.warn, path + ": cannot write the pid into the lock");
  lock_ = fd;
  if (options_.resume) return;
  try {
    setAsideEarlierRun();
  } catch (...) {  // a constructor that throws runs no destructor: release the lock here
    ::close(lock_);
    lock_ = -1;
    throw;
  }
}

// The files a session leaves in its directory. A new session there would mix its record with the
// earlier one's (a truncated progress.csv beside the old result.txt, which a study takes as done).
void TrainingSession::setAsideEarlierRun() {
  static const char* const kRunFiles[] = {
      "checkpoint.ck", "progress.csv",           "result.txt",           "return.png",
      "d_loss.png",    "advantage_variance.png", "policy_grad_norm.png", "reward_distribution.png"};
  const std::string& dir = options_.output_dir;
  std::vector<std::string> found;
  for (const char* f : kRunFiles)
    if (fileExists(dir + "/" + f)) found.push_back(f);
  if (found.empty()) return;
  std::string list;
  for (const std::string& f : found) list += (list.empty() ? "" : ", ") + f;
  if (!options_.overwrite)
    throw SessionError("output_dir: " + dir + " holds another run (" + list +
                       "): resume it (resume: true), choose another output_dir, or set overwrite: true to move its "
                       "files aside");
  std::string aside;
  for (int k = 1; aside.empty() || fileExists(aside); ++k) aside = dir + "/replaced_" + std::to_string(k);
  makeDirs(aside);
  for (const std::string& f : found)
    if (std::rename((dir + "/" + f).c_str(), (aside + "/" + f).c_str()) != 0)
      throw SessionError("output_dir: cannot move " + dir + "/" + f + " to " + aside + ": " + std::strerror(errno));
  log(hooks_.warn, "overwrite: the earlier run's " + list + " moved to " + aside);
}

TrainingSession::~TrainingSession() {
  if (lock_ >= 0) ::close(lock_);
}

void TrainingSession::writeCheckpoint(Checkpoint& ck, int64_t iteration, bool announce) {
  if (hooks_.stamp) hooks_.stamp(ck);
  const std::string path = options_.output_dir + "/checkpoint.ck";
  ck.write(path);
  if (announce && hooks_.saved) hooks_.saved(path, iteration);
}

namespace {

// Keeps the header and the first `rows` rows of a progress.csv (one row per iteration, in order):
// rows written after the checkpoint a run resumes from belong to iterations it runs again.
void keepCsvRows(const std::string& path, int64_t rows, const std::function<void(const std::string&)>& info,
                 const std::function<void(const std::string&)>& warn) {
  std::ifstream in(path);
  std::string kept, line;
  int64_t n = -1;  // the header is row -1
  while (n < rows && std::getline(in, line)) {
    kept += line + '\n';
    ++n;
  }
  if (n < rows)
    warn(path + " has " + std::to_string(std::max<int64_t>(n, 0)) + " rows, the checkpoint is at iteration " +
         std::to_string(rows) + ": the missing rows stay missing");
  if (!std::getline(in, line)) return;  // nothing past the checkpoint
  in.close();
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp, std::ios::trunc);
  out << kept;
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rewrite " + path + " to the checkpoint's " + std::to_string(rows) + " rows");
  info(path + ": rows after iteration " + std::to_string(rows) + " dropped (they are run again)");
}

}  // namespace

int TrainingSession::run(TrainingLoop& trainer, VecEnv& env, const Demonstrations& demos, const std::string& task) {
  const std::string& dir = options_.output_dir;
  const std::string ck_path = dir + "/checkpoint.ck";
  auto info = [&](const std::string& l) { log(hooks_.info, l); };
  auto warn = [&](const std::string& l) { log(hooks_.warn, l); };
  if (options_.resume) {
    if (!fileExists(ck_path)) throw SessionError("resume is true but " + ck_path + " does not exist");
    const Checkpoint ck = Checkpoint::read(ck_path);
    if (hooks_.check_resume) hooks_.check_resume(ck, ck_path);
    trainer.load(ck);
    info("resumed from " + ck_path + " at iteration " + std::to_string(trainer.iteration()) + " (" +
         std::to_string(trainer.envSteps()) + " env steps)");
  }
  if (!trainer.resumeCaveat().empty()) warn(trainer.resumeCaveat());
  if (trainer.config().absorbing && !env.canTerminate())
    warn("absorbing: the episodes of task " + task +
         " never terminate (they end only at the time limit), so no absorbing state is ever entered: absorbing "
         "changes nothing here but the networks' input size");
  const std::string csv_path = dir + "/progress.csv";
  const bool append = options_.resume && fileExists(csv_path);
  if (append) keepCsvRows(csv_path, trainer.iteration(), info, warn);
  std::ofstream csv(csv_path, append ? std::ios::app : std::ios::trunc);
  if (!csv) throw std::runtime_error("cannot write " + csv_path);
  if (!append) csv << csvHeader(trainer.config().reward_histogram_bins) << '\n';

  const auto start = std::chrono::steady_clock::now();
  const int64_t start_steps = trainer.envSteps();
  // An environment lost mid-iteration leaves the trainer half-way through a rollout (iteration
  // counter, RNG, observations advanced): the failure path saves the state after the last
  // completed iteration instead, which is also what progress.csv ends with.
  Checkpoint completed;
  if (options_.keep_completed) trainer.save(completed);
  auto checkpointNow = [&] {
    Checkpoint ck;
    trainer.save(ck);
    writeCheckpoint(ck, trainer.iteration());
  };
  auto warnShutdown = [&](int64_t iteration) {
    // Straight to stderr: after a SIGINT the node's logging may already be shut down.
    std::fprintf(stderr, "[ WARN] %s: shutdown at iteration %lld: wrote %s (resume with resume:=true)\n",
                 options_.name.c_str(), (long long)iteration, ck_path.c_str());
  };
  try {
    while (!trainer.done() && hooks_.running()) {
      const IterationStats s = trainer.iterate();
      if (options_.keep_completed) trainer.save(completed);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = double(s.env_steps - start_steps) / std::max(secs, 1e-9);
      std::printf("%s\n", progressLine(s, trainer.config().total_env_steps, rate, trainer.config().algorithm).c_str());
      std::fflush(stdout);
      csv << csvRow(s) << '\n';
      csv.flush();
      if (!csv)
        throw std::runtime_error("cannot write iteration " + std::to_string(s.iteration) + " to " + csv_path +
                                 " (disk full?); the last checkpoint in " + dir + " is kept");
      if (hooks_.iterated) hooks_.iterated(s);
      const bool requested = hooks_.save_requested && hooks_.save_requested();
      if (requested || (options_.checkpoint_every > 0 && s.iteration % options_.checkpoint_every == 0)) checkpointNow();
    }
  } catch (const SimulatorLost& e) {
    log(hooks_.error, e.what());
    writeCheckpoint(completed, completed.getInt("iteration"), false);
    log(hooks_.error, "training stopped: wrote " + ck_path + " at iteration " +
                          std::to_string(completed.getInt("iteration")) +
                          "; fix the simulator and restart with resume:=true");
    return 1;
  } catch (const SessionInterrupted&) {
    // Ctrl-C mid-rollout: the state after the last completed iteration is the one to resume.
    writeCheckpoint(completed, completed.getInt("iteration"), false);
    warnShutdown(completed.getInt("iteration"));
    return 0;
  } catch (const TrainingDiverged& e) {
    // Nothing of the diverged iteration is saved: what is on disk is the last finite state.
    const std::string kept = fileExists(ck_path) ? ck_path + " (iteration " +
                                                       std::to_string(Checkpoint::read(ck_path).getInt("iteration")) +
                                                       ") is the last finite state"
                                                 : "no checkpoint had been written";
    log(hooks_.error, options_.name + ": " + e.what() + "; " + kept);
    return 1;
  }
  checkpointNow();
  if (!trainer.done()) {
    warnShutdown(trainer.iteration());
    return 0;
  }
  finish(trainer, env, demos, task);
  return 0;
}

void TrainingSession::finish(TrainingLoop& trainer, VecEnv& env, const Demonstrations& demos, const std::string& task) {
  const std::string& dir = options_.output_dir;
  std::string result;
  char line[512];
  std::snprintf(line, sizeof line, "task %s, algorithm %s, seed %llu, %lld env steps, %lld iterations\n", task.c_str(),
                trainer.config().algorithm.c_str(), (unsigned long long)options_.seed, (long long)trainer.envSteps(),
                (long long)trainer.iteration());
  result += line;
  if (options_.eval_episodes > 0) {
    const int n = options_.eval_episodes;
    Rng rng(options_.seed + 1);
    const std::vector<double> ret = evaluatePolicy(trainer.policy(), trainer.obsNormalizer(), env, n, true, rng);
    const std::vector<double> rnd = evaluateRandom(env, n, rng);
    std::snprintf(line, sizeof line, "policy return %.2f +- %.2f over %d episodes (mean actions)\n", mean(ret),
                  stddev(ret), n);
    result += line;
    std::snprintf(line, sizeof line, "random policy return %.2f +- %.2f\n", mean(rnd), stddev(rnd));
    result += line;
    const double expert = demos.size() > 0 ? demos.meanReturn() : std::nan("");
    if (std::isfinite(expert) && expert != mean(rnd)) {
      std::snprintf(line, sizeof line, "expert (demonstrations) return %.2f\nnormalized score %.3f\n", expert,
                    (mean(ret) - mean(rnd)) / (expert - mean(rnd)));
      result += line;
    }
  }
  if (!options_.plot_script.empty()) {
    if (runWithoutShell({"bash", options_.plot_script, dir}) == 0)
      result += "plots: " + dir + "/*.png\n";
    else
      log(hooks_.warn, "plotting failed: bash " + options_.plot_script + " " + dir);
  }
  result += "checkpoint: " + dir + "/checkpoint.ck\ncsv: " + dir + "/progress.csv\n";
  // Written whole, then renamed: result.txt is the session's last file, and whoever waits for it
  // (a test, the study runner) must never read it half-written.
  const std::string path = dir + "/result.txt", tmp = path + ".tmp." + std::to_string(::getpid());
  std::ofstream out(tmp);
  out << result;
  out.close();
  if (!out || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot write " + path + " (disk full?)");
  std::printf("\n=== result ===\n%s", result.c_str());
  std::fflush(stdout);
}

}  // namespace gail_vr
