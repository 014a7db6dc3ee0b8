#pragma once
// CPU seconds for the node benchmarks: this process (all threads) and a child process.
#include <sys/types.h>
#include <unistd.h>

#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

namespace gail_vr {
namespace bench {

inline double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// utime + stime of another process from /proc/<pid>/stat (fields 14 and 15 of proc(5); clock-tick
// resolution, 10 ms); 0 if it cannot be read.
inline double childCpuSeconds(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(f, line);
  const size_t close = line.rfind(')');  // the command name may contain spaces
  if (close == std::string::npos) return 0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  double ticks = 0;
  for (int k = 3; k <= 15 && rest >> field; ++k)
    if (k == 14 || k == 15) ticks += std::stod(field);
  return ticks / double(sysconf(_SC_CLK_TCK));
}

}  // namespace bench
}  // namespace gail_vr
