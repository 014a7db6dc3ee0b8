#pragma once
// A training session without ROS: the output directory (locked while the session runs),
// progress.csv (trimmed to the checkpoint on a resume), the loop with its checkpoints and the
// progress line, and the end: the final checkpoint, the evaluation against a random policy and
// the demonstrations, plots through a child process, and result.txt. The trainer node
// (TrainerRos) drives one. It keeps what only it can do: parameters, the environment factory,
// the demonstrations service, publishing and ~save_checkpoint. These reach the session as hooks.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "gail_vr/core/checkpoint.h"
#include "gail_vr/core/demonstrations.h"
#include "gail_vr/core/trainer.h"
#include "gail_vr/core/training_loop.h"
#include "gail_vr/core/vec_env.h"

namespace gail_vr {

// A setting the session cannot work with (its output directory is in use, a resume without a
// checkpoint). what() begins with the setting's name as SessionOptions spells it ("output_dir:
// ...", "resume is true but ..."), so that a node can prefix it with its own parameter syntax.
class SessionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct SessionOptions {
  std::string output_dir = "gail_vr_run";
  uint64_t seed = 0;          // the evaluation's is seed + 1
  int checkpoint_every = 10;  // iterations; 0: only at the end
  bool resume = false;        // continue from <output_dir>/checkpoint.ck
  // A new session (resume false) refuses a directory that holds another run's files, unless this
  // is set: then they are moved aside to output_dir/replaced_<k>/, named in the log.
  bool overwrite = false;
  int eval_episodes = 10;   // final evaluation (mean actions) and random baseline; 0: none
  std::string plot_script;  // run as `bash plot_script output_dir` at the end; empty: no plots
  // The environment can fail in the middle of an iteration (SimulatorLost, SessionInterrupted):
  // keep the state after every completed iteration, and write that one when it does.
  bool keep_completed = false;
  std::string name = "session";  // in messages ("/trainer")
};

struct SessionHooks {
  std::function<bool()> running = [] { return true; };  // false: stop after this iteration
  std::function<void(const IterationStats&)> iterated;  // after each iteration's CSV row
  std::function<bool()> save_requested;                 // true: write a checkpoint after this iteration
  std::function<void(const std::string& path, int64_t iteration)> saved;  // after each checkpoint written
  std::function<void(Checkpoint&)> stamp;                                 // the session's record in every checkpoint
  std::function<void(const Checkpoint&, const std::string& path)> check_resume;  // throws to refuse a resume
  std::function<void(const std::string&)> info, warn, error;                     // log lines
};

class TrainingSession {
public:
  // Creates output_dir and locks it; throws SessionError when it cannot, another session holds
  // it, or (without resume) it holds an earlier run that overwrite does not allow to set aside.
  TrainingSession(SessionOptions options, SessionHooks hooks);
  ~TrainingSession();
  TrainingSession(const TrainingSession&) = delete;
  TrainingSession& operator=(const TrainingSession&) = delete;

  // Resumes (when asked), trains until done or until running() turns false, and finishes a done
  // run. Returns the exit code: 0 done or stopped (resumable), 1 failed (the simulator was lost,
  // the training diverged). Other errors (a disk that fills up) are thrown; the last checkpoint
  // written stays.
  int run(TrainingLoop& trainer, VecEnv& env, const Demonstrations& demos, const std::string& task);

private:
  // Stamps and writes ck; `announce`: tell hooks.saved (a checkpoint asked for or due), not for
  // the state a failure leaves.
  void writeCheckpoint(Checkpoint& ck, int64_t iteration, bool announce = true);
  void finish(TrainingLoop& trainer, VecEnv& env, const Demonstrations& demos, const std::string& task);
  void setAsideEarlierRun();  // SessionError, or moved aside (options_.overwrite)
  void log(const std::function<void(const std::string&)>& hook, const std::string& line) const;

  SessionOptions options_;
  SessionHooks hooks_;
  int lock_ = -1;  // flock on output_dir/.lock
};

// Runs argv (argv[0] looked up in PATH) without a shell, so that no character of an argument
// (a quote in output_dir) can become a command; its stdout goes to /dev/null. Returns the exit
// status, -1 when it could not be started or did not exit normally.
int runWithoutShell(const std::vector<std::string>& argv);

}  // namespace gail_vr
