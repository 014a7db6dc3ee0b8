#pragma once
// A node's parameter table: every private parameter declared once, with its type, default,
// range, role (learning or plumbing) and one line of help. Declaring a parameter reads it (the
// checked readers of params.h); the table then knows enough to
//   - refuse a key set on the server that it does not declare, at any depth (~ppo/epochz), and a
//     key of a section that belongs to another algorithm (~dagger/updates in a gail session),
//     before anything is trained or written (~allow_unknown: true makes both warnings);
//   - list itself (a node's --help, or ~describe: true);
//   - write the learning parameters set for this session (the checkpoint's record, compared on resume).
// Made without a NodeHandle it reads nothing and only lists (--help, where no master may run).
#include <ros/node_handle.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gail_vr/ros/params.h"

namespace gail_vr {

enum class ParamRole { Learning, Plumbing };

// ~describe: true asks a node for its listing instead of its work.
struct ParamListing {
  std::string text;
};

// When argv holds --help or -h: prints the usage line and the listing (a table made without a
// master) and returns true; the node then exits 0.
bool printNodeHelp(int argc, char** argv, const std::string& usage, const std::function<std::string()>& listing);
// Prints a ~describe listing under the node's name; returns the node's exit code, 0.
int printListing(const ParamListing& listing);
// Every node's exit status (docs/ARCHITECTURE.md §6): body's own status; 0 after a ~describe
// listing; 2 for a ConfigError (a bad parameter) and 1 for another exception, each logged as fatal.
// It first replaces the node's ~get_loggers (get_loggers.h: Debian's crashes the node).
int runNode(const std::function<int()>& body);

class ParamTable {
public:
  explicit ParamTable(const ros::NodeHandle* pnh) : pnh_(pnh) {}

  // Each reads `name` into `field` when it is set (and valid) and declares it, the field's value
  // before the read being its default.
  void add(const std::string& name, bool& field, ParamRole role, const std::string& help);
  void add(const std::string& name, int& field, int lo, int hi, ParamRole role, const std::string& help);
  // An integer beyond 32 bits (env steps): XML-RPC carries it as a double.
  void add(const std::string& name, int64_t& field, int64_t lo, int64_t hi, ParamRole role, const std::string& help);
  void add(const std::string& name, double& field, double lo, double hi, ParamRole role, const std::string& help);
  void add(const std::string& name, uint64_t& field, ParamRole role, const std::string& help);
  void add(const std::string& name, std::string& field, ParamRole role, const std::string& help);
  // A ROS name (topic, service, namespace), checked by ros::names::validate; empty allowed.
  void addName(const std::string& name, std::string& field, ParamRole role, const std::string& help);
  void add(const std::string& name, std::vector<int>& field, int lo, int hi, ParamRole role, const std::string& help);
  void add(const std::string& name, std::vector<std::string>& field, ParamRole role, const std::string& help);
  // One of named choices: parse throws std::invalid_argument on an unknown name.
  template <typename E>
  void addChoice(const std::string& name, E& field, E (*parse)(const std::string&), std::string (*print)(E),
                 const std::string& choices, ParamRole role, const std::string& help) {
    std::string text = print(field);
    declare(name, "choice", "'" + text + "'", choices, role, help);
    if (!pnh_) return;
    text = readStringParam(*pnh_, name, text);
    try {
      field = parse(text);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(paramLabel(name) + ": " + e.what());
    }
  }

  // A dictionary parameter whose reader checks it, its own keys included: the table covers every
  // key under name/. `read` runs when the table reads.
  void addDictionary(const std::string& name, ParamRole role, const std::string& help,
                     const std::function<void()>& read);

  // Keys under `section`/ are refused as unknown keys are, for `reason` ("is dagger's, and this
  // session runs gail"): a section of another algorithm than the session's.
  void reserveSection(const std::string& section, const std::string& reason);

  // Ends the reading: declares and reads ~allow_unknown and ~describe; with ~describe true throws
  // ParamListing (the node prints it and exits 0); otherwise refuses (ConfigError naming the first
  // full key) or, with ~allow_unknown, warns of every key set on the server that no declaration
  // covers, and of every key of a reserved section.
  void finish();
  // "name  type  default  range  role  help", a line per parameter in declaration order.
  std::string describe() const;
  // "name: value" lines (sorted) of the learning parameters set on the server, as XML-RPC writes them.
  std::string learningRecord() const;

private:
  struct Entry {
    std::string name, type, default_text, range, help;
    ParamRole role;
  };
  void declare(const std::string& name, const std::string& type, const std::string& default_text,
               const std::string& range, ParamRole role, const std::string& help);
  const ros::NodeHandle* pnh_;
  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::string>> reserved_;  // (section, reason)
};

}  // namespace gail_vr
