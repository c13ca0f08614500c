// A single worker thread with a task queue; it lives until the process exits.
#include "python/sim_thread.h"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace wrft::python {

namespace {

class SimThread {
 public:
  SimThread() : thread_([this] { Loop(); }) { thread_.detach(); }

  std::future<void> Submit(std::function<void()> task) {
    auto job = std::make_shared<std::packaged_task<void()>>(std::move(task));
    std::future<void> done = job->get_future();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back([job] { (*job)(); });
    }
    ready_.notify_one();
    return done;
  }

 private:
  void Loop() {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [this] { return !queue_.empty(); });
        task = std::move(queue_.front());
        queue_.pop_front();
      }
      task();
    }
  }

  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
  std::thread thread_;
};

}  // namespace

std::future<void> RunOnSimThread(std::function<void()> task) {
  static SimThread* thread = new SimThread();  // never destroyed: it may outlive main
  return thread->Submit(std::move(task));
}

}  // namespace wrft::python
