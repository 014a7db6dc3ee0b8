#pragma once

namespace gail_vr {

// Replaces roscpp's ~get_loggers service of this node with one that lists the same loggers and
// levels. Once Debian 12's (rosconsole 1.14.3 on log4cxx 1.0) has answered, log4cxx's logger
// repository is freed (it seems to take a second owner of it), and the node crashes (SIGSEGV) at
// its next new log statement, which roscpp's own connection handling reaches as soon as a
// `rostopic echo` disconnects: rqt_logger_level or `rosservice call /NODE/get_loggers` would kill
// a training session. Call after ros::start() (the first NodeHandle); runNode() does.
void replaceGetLoggersService();

}  // namespace gail_vr
