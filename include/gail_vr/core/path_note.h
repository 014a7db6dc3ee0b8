#pragma once
// For the errors of files that cannot be opened: a node started by roslaunch runs in ~/.ros, so a
// relative path is not read where its user typed it, and the message must say where it looked.
#include <unistd.h>

#include <string>

namespace gail_vr {

// "" for an absolute path; otherwise " (a relative path: tried <cwd>/<path>)".
inline std::string relativePathNote(const std::string& path) {
  if (path.empty() || path[0] == '/') return "";
  char buf[4096];
  const char* cwd = ::getcwd(buf, sizeof buf);
  return " (a relative path: tried " + std::string(cwd ? cwd : "the working directory") + "/" + path + ")";
}

}  // namespace gail_vr
