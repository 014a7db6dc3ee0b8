#pragma once
// The tools' one command-line reader: --name value options with defaults, ranges and --help.
// Unknown options, missing values, malformed, non-finite or out-of-range numbers and missing
// required options are errors that name the option (exit code 2).
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace gail_vr {

// The package's shipped files (models/, data/): beside an installed program (<prefix>/lib/gail_vr/
// → <prefix>/share/gail_vr/), otherwise the source tree the build came from (GAIL_VR_SOURCE_DIR,
// defined by the build): a devel space has no copy of them.
inline std::string packageDir() {
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    const std::string path(exe, size_t(n));
    const std::string share = path.substr(0, path.rfind('/')) + "/../../share/gail_vr";
    if (::access((share + "/models").c_str(), R_OK) == 0) return share;
  }
  return GAIL_VR_SOURCE_DIR;
}
inline std::string defaultModelDir() { return packageDir() + "/models"; }

class Cli {
public:
  // synopsis: what follows the program's name on the usage line.
  Cli(std::string program, std::string summary, std::string synopsis = "[options]")
      : program_(std::move(program)), summary_(std::move(summary)), synopsis_(std::move(synopsis)) {}

  // Declare options before parse(); the returned references are filled by parse(), so bind them
  // as references (`const std::string& task = cli.option(...)`): a copy keeps the default.
  // `shown`: what the help calls the default, when it is found at run time (a path of this machine).
  const std::string& option(const std::string& name, const std::string& def, const std::string& help,
                            const std::string& shown = "") {
    specs_.push_back({name, shown.empty() ? def : shown, help});
    return values_[name] = def;
  }
  // A required option: with it missing the tool prints its usage and exits 2 (so a tool run
  // without arguments explains itself instead of starting with guesses).
  const std::string& required(const std::string& name, const std::string& help) {
    specs_.push_back({name, "required", help});
    required_.push_back(name);
    return values_[name] = "";
  }
  // An integer in [lo, hi]; anything else (4.5, 1e3, out of range, overflowing) is refused naming the option.
  const int64_t& integer(const std::string& name, int64_t def, int64_t lo, int64_t hi, const std::string& help) {
    range_text_[name] = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    specs_.push_back({name, std::to_string(def), help + " " + range_text_[name]});
    values_[name] = std::to_string(def);
    ranges_[name] = {double(lo), double(hi)};
    return integers_[name] = def;
  }
  // A number in [lo, hi]: NaN is always refused, an infinity only where the bound is one.
  const double& real(const std::string& name, double def, double lo, double hi, const std::string& help) {
    range_text_[name] = "[" + text(lo) + ", " + text(hi) + "]";
    specs_.push_back({name, text(def), help + " " + range_text_[name]});
    values_[name] = text(def);
    ranges_[name] = {lo, hi};
    return reals_[name] = def;
  }

  // False when the program should stop (after --help: exit code 0; on an error: 2).
  bool parse(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h") {
        usage(stdout);
        exit_code_ = 0;
        return false;
      }
      if (arg.rfind("--", 0) != 0 || !values_.count(arg.substr(2))) return fail("unknown argument '" + arg + "'");
      if (i + 1 >= argc) return fail("option " + arg + " needs a value");
      const std::string name = arg.substr(2), value = argv[++i];
      values_[name] = value;
      const auto range = ranges_.find(name);
      const std::string expected = range == ranges_.end() ? "" : " in " + range_text_[name];
      if (integers_.count(name)) {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (value.empty() || *end || errno == ERANGE || double(v) < range->second.first ||
            double(v) > range->second.second)
          return fail("option " + arg + " needs an integer" + expected + ", got '" + value + "'");
        integers_[name] = v;
      }
      if (reals_.count(name)) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end || !(v >= range->second.first && v <= range->second.second))
          return fail("option " + arg + " needs a number" + expected + ", got '" + value + "'");
        reals_[name] = v;
      }
    }
    for (const std::string& name : required_)
      if (values_[name].empty()) return fail(argc == 1 ? "" : "option --" + name + " is required");
    return true;
  }
  int exitCode() const { return exit_code_; }

private:
  struct Spec {
    std::string name, def, help;
  };
  static std::string text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  bool fail(const std::string& msg) {  // an empty message: only the usage (no arguments at all)
    if (!msg.empty()) std::fprintf(stderr, "%s: %s\n", program_.c_str(), msg.c_str());
    usage(stderr);
    exit_code_ = 2;
    return false;
  }
  void usage(std::FILE* out) const {
    std::fprintf(out, "usage: %s %s\n%s\n\noptions:\n", program_.c_str(), synopsis_.c_str(), summary_.c_str());
    for (const Spec& s : specs_)
      std::fprintf(out, "  --%-14s %s (default: %s)\n", s.name.c_str(), s.help.c_str(), s.def.c_str());
  }
  std::string program_, summary_, synopsis_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
  std::map<std::string, int64_t> integers_;
  std::map<std::string, double> reals_;
  std::map<std::string, std::pair<double, double>> ranges_;
  std::map<std::string, std::string> range_text_;
  std::vector<std::string> required_;
  int exit_code_ = 0;
};

}  // namespace gail_vr
