#pragma once
// A small command-line parser for the tools: --name value options with defaults and --help.
// Unknown options, missing values and malformed numbers are errors that name the option.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace gail_vr {

// The shipped models (the build defines GAIL_VR_SOURCE_DIR for the tools).
inline std::string defaultModelDir() { return std::string(GAIL_VR_SOURCE_DIR) + "/models"; }

class Cli {
public:
  Cli(std::string program, std::string summary) : program_(std::move(program)), summary_(std::move(summary)) {}

  // Declare options before parse(); the returned references are filled by parse(), so bind them
  // as references (`const std::string& task = cli.option(...)`): a copy keeps the default.
  const std::string& option(const std::string& name, const std::string& def, const std::string& help) {
    specs_.push_back({name, def, help, false});
    return values_[name] = def;
  }
  const int64_t& integer(const std::string& name, int64_t def, const std::string& help) {
    specs_.push_back({name, std::to_string(def), help, true});
    values_[name] = std::to_string(def);
    return integers_[name] = def;
  }

  const double& real(const std::string& name, double def, const std::string& help) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", def);
    specs_.push_back({name, buf, help, false});
    values_[name] = buf;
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
      if (integers_.count(name)) {
        char* end = nullptr;
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (value.empty() || *end) return fail("option " + arg + " needs an integer, got '" + value + "'");
        integers_[name] = v;
      }
      if (reals_.count(name)) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end) return fail("option " + arg + " needs a number, got '" + value + "'");
        reals_[name] = v;
      }
    }
    return true;
  }
  int exitCode() const { return exit_code_; }

private:
  struct Spec {
    std::string name, def, help;
    bool is_integer;
  };
  bool fail(const std::string& msg) {
    std::fprintf(stderr, "%s: %s\n", program_.c_str(), msg.c_str());
    usage(stderr);
    exit_code_ = 2;
    return false;
  }
  void usage(std::FILE* out) const {
    std::fprintf(out, "usage: %s [options]\n%s\n\noptions:\n", program_.c_str(), summary_.c_str());
    for (const Spec& s : specs_)
      std::fprintf(out, "  --%-14s %s (default: %s)\n", s.name.c_str(), s.help.c_str(), s.def.c_str());
  }
  std::string program_, summary_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
  std::map<std::string, int64_t> integers_;
  std::map<std::string, double> reals_;
  int exit_code_ = 0;
};

}  // namespace gail_vr
