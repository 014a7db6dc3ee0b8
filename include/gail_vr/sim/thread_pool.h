#pragma once
// A fixed set of worker threads running one parallel-for at a time; the calling thread takes
// part. Work is split into contiguous chunks by index, so which env runs where never changes
// a result.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gail_vr {

class ThreadPool {
public:
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }
  // Calls fn(begin, end) on disjoint chunks covering [0, n); returns when all are done. The
  // first exception thrown by a chunk is rethrown here.
  void parallelFor(int n, const std::function<void(int, int)>& fn);

private:
  void workerLoop(int index);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(int, int)>* job_ = nullptr;
  int job_n_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace gail_vr
