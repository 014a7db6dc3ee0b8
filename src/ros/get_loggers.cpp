#include "gail_vr/ros/get_loggers.h"

#include <log4cxx/level.h>
#include <log4cxx/logger.h>
#include <log4cxx/logmanager.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ros/service_manager.h>
#include <roscpp/GetLoggers.h>

namespace gail_vr {
namespace {

std::string levelName(const log4cxx::LevelPtr& level) {
  const int l = level ? level->toInt() : log4cxx::Level::INFO_INT;
  if (l <= log4cxx::Level::DEBUG_INT) return "debug";
  if (l <= log4cxx::Level::INFO_INT) return "info";
  if (l <= log4cxx::Level::WARN_INT) return "warn";
  if (l <= log4cxx::Level::ERROR_INT) return "error";
  return "fatal";
}

// LogManager's own list, read through the repository's single owner: nothing is freed.
bool getLoggers(roscpp::GetLoggers::Request&, roscpp::GetLoggers::Response& res) {
  for (const log4cxx::LoggerPtr& logger : log4cxx::LogManager::getCurrentLoggers()) {
    roscpp::Logger entry;
    entry.name = logger->getName();
    entry.level = levelName(logger->getEffectiveLevel());
    res.loggers.push_back(entry);
  }
  return true;
}

// Its own queue and thread, as roscpp's: answered whether or not the node spins the global queue
// (policy_node in lock-step does not).
struct LoggerService {
  ros::CallbackQueue queue;
  ros::AsyncSpinner spinner{1, &queue};
};

}  // namespace

void replaceGetLoggersService() {
  static LoggerService* const service = new LoggerService;  // never freed: its thread runs to ros::shutdown()
  const std::string name = ros::names::resolve("~get_loggers");
  ros::ServiceManager::instance()->unadvertiseService(name);
  ros::AdvertiseServiceOptions ops;
  ops.init<roscpp::GetLoggers::Request, roscpp::GetLoggers::Response>(name, getLoggers);
  ops.callback_queue = &service->queue;
  ros::ServiceManager::instance()->advertiseService(ops);
  service->spinner.start();
}

}  // namespace gail_vr
