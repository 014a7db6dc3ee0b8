#include "gail_vr/demo/bag_reader.h"

#include <fcntl.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include "gail_vr/core/path_note.h"
#include "gail_vr/demo/demo_msgs.h"
#include "gail_vr/demo/episode_assembler.h"
#include "gail_vr/demo/serialized_lengths.h"
#include "reader_checks.h"

namespace gail_vr {

namespace {

// Every message, also one at bag time 0 (View's default range starts at ros::TIME_MIN = 1 ns and
// would silently skip it).
const ros::Time kBeginningOfTime(0, 0);

// rosbag trusts the record lengths inside a chunk: a corrupt one makes it read past its buffer
// and the process dies (SIGSEGV; found by test_bad_input's byte-flip fuzz). So the bag is first
// opened and every message read in a child process: a bag that kills the child is refused by
// name instead of ending the reader. (Any exception there is left to the real read to report.)
void probeInChild(const std::string& path) {
  const pid_t pid = ::fork();
  if (pid < 0)
    throw DemonstrationError(path, "", -1, std::string("cannot fork to probe the bag: ") + std::strerror(errno));
  if (pid == 0) {
    // Its only answer is how it ends: a crash report of rosbag's (or a sanitizer's) is not ours.
    const int devnull = ::open("/dev/null", O_WRONLY);
    if (devnull >= 0) ::dup2(devnull, STDERR_FILENO);
    try {
      rosbag::Bag bag(path, rosbag::bagmode::Read);
      rosbag::View view(bag, kBeginningOfTime, ros::TIME_MAX);
      std::vector<uint8_t> raw;
      for (const rosbag::MessageInstance& m : view) {
        raw.resize(m.size());
        ros::serialization::OStream out(raw.data(), uint32_t(raw.size()));
        m.write(out);
      }
    } catch (...) {
    }
    ::_exit(0);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return;
  if (WIFSIGNALED(status))
    throw DemonstrationError(path, "", -1,
                             "corrupt bag: reading its records crashed rosbag (signal " +
                                 std::to_string(WTERMSIG(status)) + "); the file is damaged");
}

class BagFile {
public:
  explicit BagFile(const std::string& path) : path_(path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
      throw DemonstrationError(path, "", -1,
                               std::string("cannot open the bag: ") + std::strerror(errno) + relativePathNote(path));
    if (S_ISDIR(st.st_mode)) throw DemonstrationError(path, "", -1, "is a directory, expected a bag file");
    probeInChild(path);
    try {
      bag_.open(path, rosbag::bagmode::Read);
    } catch (const rosbag::BagUnindexedException&) {
      throw DemonstrationError(path, "", -1,
                               "truncated or unclosed bag: it has no index (the recording did not close cleanly); "
                               "`rosbag reindex` a copy to recover the complete messages");
    } catch (const std::exception& e) {
      throw DemonstrationError(path, "", -1, std::string("not a readable bag (truncated or corrupt?): ") + e.what());
    }
  }

  const std::string& path() const { return path_; }

  bool hasMessagesOn(const std::string& topic) {
    try {
      return rosbag::View(bag_, rosbag::TopicQuery(topic), kBeginningOfTime, ros::TIME_MAX).size() > 0;
    } catch (const std::exception&) {
      return false;
    }
  }

  // "/a [pkg/A], /b [pkg/B]" or "no messages at all".
  std::string topicList() {
    std::set<std::string> seen;
    std::string s;
    try {
      rosbag::View all(bag_, kBeginningOfTime, ros::TIME_MAX);
      for (const rosbag::ConnectionInfo* c : all.getConnections()) {
        const std::string item = c->topic + " [" + c->datatype + "]";
        if (seen.insert(item).second) s += (s.empty() ? "" : ", ") + item;
      }
    } catch (const std::exception&) {
    }
    return s.empty() ? "no messages at all" : s;
  }

  // Checks every connection on `topic` against the message type M; returns the message count.
  // An empty topic is an error when required.
  template <class M>
  size_t checkTopic(const std::string& topic, bool required, const std::string& hint = "") {
    const std::string type = ros::message_traits::datatype<M>(), md5 = ros::message_traits::md5sum<M>();
    size_t count = 0;
    try {
      rosbag::View view(bag_, rosbag::TopicQuery(topic), kBeginningOfTime, ros::TIME_MAX);
      for (const rosbag::ConnectionInfo* c : view.getConnections()) {
        if (c->datatype != type)
          throw DemonstrationError(path_, topic, -1, "message type is " + c->datatype + ", expected " + type);
        if (c->md5sum != md5 && c->md5sum != "*")
          throw DemonstrationError(path_, topic, -1,
                                   "message type " + type + " has md5sum " + c->md5sum + ", expected " + md5 +
                                       " (recorded with a different definition of " + type + ")");
      }
      count = view.size();
    } catch (const DemonstrationError&) {
      throw;
    } catch (const std::exception& e) {
      throw DemonstrationError(path_, topic, -1, std::string("corrupt bag: ") + e.what());
    }
    if (required && count == 0)
      throw DemonstrationError(
          path_, topic, -1,
          "empty: no message on this topic, expected " + type + " messages (the bag has: " + topicList() + ")" + hint);
    return count;
  }

  // Calls f(message, time, index) for every message on `topic` in bag-time order; rosbag's
  // exceptions (corrupt chunks, bad compression, short reads) become DemonstrationErrors.
  template <class M>
  void forEach(const std::string& topic, const std::function<void(const M&, const ros::Time&, int64_t)>& f) {
    int64_t index = 0;
    static const SerializedLengthCheck lengths(ros::message_traits::definition<M>());
    std::vector<uint8_t> raw;
    M msg;
    try {
      rosbag::View view(bag_, rosbag::TopicQuery(topic), kBeginningOfTime, ros::TIME_MAX);
      for (auto it = view.begin(); it != view.end(); ++it, ++index) {
        if (it->getDataType() != ros::message_traits::datatype<M>())
          throw DemonstrationError(
              path_, topic, index,
              "message type is " + it->getDataType() + ", expected " + ros::message_traits::datatype<M>());
        // The bytes once, their lengths checked before anything is deserialized from them: the
        // deserializer allocates whatever a corrupt length claims.
        raw.resize(it->size());
        ros::serialization::OStream out(raw.data(), uint32_t(raw.size()));
        it->write(out);
        const std::string problem = lengths.check(raw.data(), raw.size());
        if (!problem.empty()) throw DemonstrationError(path_, topic, index, "corrupt message: " + problem);
        ros::serialization::IStream in(raw.data(), uint32_t(raw.size()));
        ros::serialization::deserialize(in, msg);
        f(msg, it->getTime(), index);
      }
    } catch (const DemonstrationError&) {
      throw;
    } catch (const std::exception& e) {
      throw DemonstrationError(path_, topic, index, std::string("corrupt bag: ") + e.what());
    }
  }

private:
  std::string path_;
  rosbag::Bag bag_;
};

struct FileData {
  std::vector<AssembledEpisode> episodes;
  bool has_info = false;
  gail_vr::DemonstrationInfo info;
  int64_t num_messages = 0;
};

void readInfo(BagFile& bag, const std::string& topic, FileData& out) {
  const size_t n = bag.checkTopic<gail_vr::DemonstrationInfo>(topic, false);
  if (n > 1)
    throw DemonstrationError(bag.path(), topic, 1, "expected at most one info message, found " + std::to_string(n));
  bag.forEach<gail_vr::DemonstrationInfo>(topic, [&](const gail_vr::DemonstrationInfo& m, const ros::Time&, int64_t) {
    out.info = m;
    out.has_info = true;
  });
  out.num_messages += int64_t(n);
}

void readNative(BagFile& bag, const BagReadOptions& o, DemoDim& obs_dim, DemoDim& act_dim, FileData& out) {
  const std::string& topic = o.topics.transition;
  const std::string hint = bag.hasMessagesOn(o.topics.joint_states)
                               ? "; " + o.topics.joint_states + " has messages: is it a joint_state bag?"
                               : "";
  out.num_messages += int64_t(bag.checkTopic<gail_vr::Transition>(topic, true, hint));
  TransitionAssembler assembler(bag.path(), topic, obs_dim, act_dim);
  bag.forEach<gail_vr::Transition>(topic, [&](const gail_vr::Transition& m, const ros::Time& t, int64_t index) {
    assembler.add(m.episode, m, t, index);
  });
  out.episodes = assembler.wholeEpisodes();
  obs_dim = assembler.obsDim();
  act_dim = assembler.actDim();
}

void readJointState(BagFile& bag, const BagReadOptions& o, DemoDim& obs_dim, DemoDim& act_dim, FileData& out) {
  const std::string &st_topic = o.topics.joint_states, &act_topic = o.topics.action;
  const std::string hint =
      bag.hasMessagesOn(o.topics.transition) ? "; " + o.topics.transition + " has messages: is it a native bag?" : "";
  out.num_messages += int64_t(bag.checkTopic<sensor_msgs::JointState>(st_topic, true, hint));
  out.num_messages += int64_t(bag.checkTopic<std_msgs::Float64MultiArray>(act_topic, true));
  JointStateAssembler assembler(bag.path(), st_topic, act_topic, obs_dim, act_dim, o.pair_tolerance, o.episode_gap);
  bag.forEach<sensor_msgs::JointState>(st_topic, [&](const sensor_msgs::JointState& m, const ros::Time& t,
                                                     int64_t index) { assembler.addState(m, t, index); });
  bag.forEach<std_msgs::Float64MultiArray>(act_topic, [&](const std_msgs::Float64MultiArray& m, const ros::Time& t,
                                                          int64_t index) { assembler.addAction(m, t, index); });
  out.episodes = assembler.episodes();
  obs_dim = assembler.obsDim();
  act_dim = assembler.actDim();
}

// The info message must agree with the data it describes; zero dims, a zero episode count and empty
// arrays mean "not stated" (an info written at the start of a recording may not know them).
void checkInfo(const std::string& path, const std::string& topic, const FileData& f, BagFormat format, int obs_dim,
               int act_dim) {
  if (!f.has_info) return;
  const gail_vr::DemonstrationInfo& info = f.info;
  auto fail = [&](const std::string& detail) { throw DemonstrationError(path, topic, 0, detail); };
  const std::string data = " on the data topic";
  if (info.obs_dim != 0 && int(info.obs_dim) != obs_dim)
    fail("obs_dim is " + std::to_string(info.obs_dim) + ", expected " + std::to_string(obs_dim) + " as" + data);
  if (info.act_dim != 0 && int(info.act_dim) != act_dim)
    fail("act_dim is " + std::to_string(info.act_dim) + ", expected " + std::to_string(act_dim) + " as" + data);
  const size_t k = f.episodes.size();
  if (info.num_episodes != 0 && info.num_episodes != k)
    fail("num_episodes is " + std::to_string(info.num_episodes) + ", expected " + std::to_string(k) +
         " (the episodes found" + data + ")");
  if (!info.episode_lengths.empty()) {
    if (info.episode_lengths.size() != k)
      fail("episode_lengths has " + std::to_string(info.episode_lengths.size()) + " entries, expected " +
           std::to_string(k));
    for (size_t e = 0; e < k; ++e) {
      const size_t len = f.episodes[e].obs.size() / size_t(obs_dim);
      if (info.episode_lengths[e] != len)
        fail("episode_lengths[" + std::to_string(e) + "] is " + std::to_string(info.episode_lengths[e]) +
             ", expected " + std::to_string(len) + " (the steps of episode " + std::to_string(e) + data + ")");
    }
  }
  if (format == BagFormat::kNative && !info.episode_returns.empty()) {
    if (info.episode_returns.size() != k)
      fail("episode_returns has " + std::to_string(info.episode_returns.size()) + " entries, expected " +
           std::to_string(k));
    for (size_t e = 0; e < k; ++e) {
      const double a = info.episode_returns[e], b = f.episodes[e].ret;
      if (!(std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b))))
        fail("episode_returns[" + std::to_string(e) + "] is " + demoNumber(a) + ", expected " + demoNumber(b) +
             " (the sum of episode " + std::to_string(e) + "'s rewards" + data + ")");
    }
  }
}

}  // namespace

void BagReadOptions::validate() const {
  if (bags.empty()) throw std::invalid_argument("bags: expected at least one bag file");
  for (size_t i = 0; i < bags.size(); ++i)
    if (bags[i].empty()) throw std::invalid_argument("bags[" + std::to_string(i) + "] is empty");
  if (!(pair_tolerance >= 0) || !std::isfinite(pair_tolerance))
    throw std::invalid_argument("pair_tolerance must be >= 0 s, got " + demoNumber(pair_tolerance));
  if (!(episode_gap > 0) || !std::isfinite(episode_gap))
    throw std::invalid_argument("episode_gap must be > 0 s, got " + demoNumber(episode_gap));
  if (obs_dim < 0)
    throw std::invalid_argument("obs_dim must be >= 0 (0: from the data), got " + std::to_string(obs_dim));
  if (act_dim < 0)
    throw std::invalid_argument("act_dim must be >= 0 (0: from the data), got " + std::to_string(act_dim));
  const auto need = [](const std::string& name, const std::string& topic) {
    if (topic.empty()) throw std::invalid_argument("topics." + name + " is empty");
  };
  need("info", topics.info);
  if (format == BagFormat::kNative) {
    need("transition", topics.transition);
  } else {
    need("joint_states", topics.joint_states);
    need("action", topics.action);
    if (topics.joint_states == topics.action)
      throw std::invalid_argument("topics.joint_states and topics.action are both " + topics.action);
  }
}

std::string joinSources(const std::vector<std::string>& sources) {
  std::string s;
  for (const std::string& p : sources) s += (s.empty() ? "" : ", ") + p;
  return s;
}

LoadedDemonstrations readDemonstrations(const BagReadOptions& options) {
  options.validate();
  DemoDim obs_dim{options.obs_dim, "BagReadOptions::obs_dim"}, act_dim{options.act_dim, "BagReadOptions::act_dim"};
  std::vector<FileData> files;
  DemonstrationSummary summary;
  summary.format = options.format;
  std::string task_source;
  for (const std::string& path : options.bags) {
    BagFile bag(path);
    FileData f;
    if (options.format == BagFormat::kNative)
      readNative(bag, options, obs_dim, act_dim, f);
    else
      readJointState(bag, options, obs_dim, act_dim, f);
    readInfo(bag, options.topics.info, f);
    checkInfo(path, options.topics.info, f, options.format, obs_dim.value, act_dim.value);
    if (f.has_info && !f.info.task.empty()) {
      if (summary.task.empty()) {
        summary.task = f.info.task;
        task_source = path;
      } else if (f.info.task != summary.task) {
        throw DemonstrationError(path, options.topics.info, 0,
                                 "task is '" + f.info.task + "', expected '" + summary.task + "' as in " + task_source);
      }
    }
    if (f.has_info && !summary.has_info) {
      summary.has_info = true;
      summary.policy = f.info.policy;
      summary.deterministic = f.info.deterministic;
      summary.seed = f.info.seed;
    }
    // Later files must match the first one's dimensions.
    if (obs_dim.origin.rfind("as in message", 0) == 0) obs_dim.origin = "as in " + path;
    if (act_dim.origin.rfind("as in message", 0) == 0) act_dim.origin = "as in " + path;
    summary.num_messages += f.num_messages;
    summary.sources.push_back(path);
    files.push_back(std::move(f));
  }

  std::vector<AssembledEpisode> episodes;
  for (FileData& f : files)
    for (AssembledEpisode& ep : f.episodes) episodes.push_back(std::move(ep));
  return toDemonstrations(episodes, obs_dim.value, act_dim.value, std::move(summary));
}

Demonstrations selectTrajectories(const LoadedDemonstrations& demos, int num_trajectories, int subsample, Rng& rng) {
  const std::string files = joinSources(demos.summary.sources);
  const int have = int(demos.set.trajectories.size());
  if (num_trajectories > have)
    throw DemonstrationError(files, "", -1,
                             "asked for " + std::to_string(num_trajectories) + " trajectories, expected at most " +
                                 std::to_string(have) + " (the trajectories these bags hold)");
  if (num_trajectories < 1)
    throw DemonstrationError(files, "", -1,
                             "asked for " + std::to_string(num_trajectories) + " trajectories, expected at least 1");
  if (subsample < 1)
    throw DemonstrationError(files, "", -1, "subsample is " + std::to_string(subsample) + ", expected >= 1");
  return demos.set.select(num_trajectories, subsample, rng);
}

}  // namespace gail_vr
