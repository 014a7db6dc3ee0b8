#pragma once
// Reading private node parameters into validated config structs (read once, at construction).
// Every reader returns the default when the parameter is not set and throws ConfigError when it
// is set to a value of the wrong type or out of range; the message names the parameter as the
// user writes it ("~num_envs") and the bad value.
#include <ros/node_handle.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gail_vr {

class ConfigError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// "~name", for messages.
std::string paramLabel(const std::string& name);

std::string readStringParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& def);
// A topic, service or namespace name, checked by ros::names::validate (a malformed one would
// otherwise throw from subscribe/advertise far from the parameter). Empty is allowed.
std::string readNameParam(const ros::NodeHandle& pnh, const std::string& name, const std::string& def);
// Throws ConfigError naming the parameter when `value` is not a valid ROS name.
void checkNameParam(const std::string& name, const std::string& value);
bool readBoolParam(const ros::NodeHandle& pnh, const std::string& name, bool def);
// An integer in [lo, hi] (an integral double is accepted, 4.5 is not).
int readIntParam(const ros::NodeHandle& pnh, const std::string& name, int def, int lo, int hi);
// A non-negative integer; XML-RPC integers are 32-bit, so larger values may be given as a
// decimal string (<param name="seed" type="str" value="12345678901234"/>).
uint64_t readUint64Param(const ros::NodeHandle& pnh, const std::string& name, uint64_t def);

// A finite number in [lo, hi] (an integer is accepted).
double readDoubleParam(const ros::NodeHandle& pnh, const std::string& name, double def, double lo, double hi);
// A list of integers, each in [lo, hi], e.g. hidden layer sizes [64, 64].
std::vector<int> readIntListParam(const ros::NodeHandle& pnh, const std::string& name, const std::vector<int>& def,
                                  int lo, int hi);
// A list of strings, or one string (a one-element list).
std::vector<std::string> readStringListParam(const ros::NodeHandle& pnh, const std::string& name,
                                             const std::vector<std::string>& def);

}  // namespace gail_vr
