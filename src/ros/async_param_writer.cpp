#include "vbi_monitor/ros/async_param_writer.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

#include <ros/master.h>
#include <ros/this_node.h>

namespace vbi_ros {

struct AsyncParamWriter::State {
  ros::NodeHandle pnh;
  std::string key;
  std::mutex m;
  std::condition_variable cv;
  std::optional<XmlRpc::XmlRpcValue> pending;
  bool stop = false, done = false;
  long written = 0, superseded = 0;
  std::size_t last_size = 0;
  double failing_since = 0.0;  ///< wall s of the first failed write since the last success; 0: none
};

AsyncParamWriter::AsyncParamWriter(const ros::NodeHandle& pnh, const std::string& key)
    : s_(std::make_shared<State>()) {
  s_->pnh = pnh;
  s_->key = key;
  thread_ = std::thread([s = s_] { writeLoop(s); });
}

AsyncParamWriter::~AsyncParamWriter() { stop(1.0); }

void AsyncParamWriter::post(XmlRpc::XmlRpcValue value) {
  {
    std::lock_guard<std::mutex> lock(s_->m);
    if (s_->stop) return;
    if (s_->pending) ++s_->superseded;
    s_->pending = std::move(value);
  }
  s_->cv.notify_all();
}

bool AsyncParamWriter::stop(double timeout_s) {
  if (!thread_.joinable()) return true;
  std::unique_lock<std::mutex> lock(s_->m);
  s_->stop = true;
  s_->pending.reset();
  s_->cv.notify_all();
  const bool done = s_->cv.wait_for(lock, std::chrono::duration<double>(timeout_s),
                                    [this] { return s_->done; });
  lock.unlock();
  if (done) {
    thread_.join();
  } else {
    thread_.detach();  // blocked on an absent master; it holds its own State
  }
  return done;
}

long AsyncParamWriter::written() const {
  std::lock_guard<std::mutex> lock(s_->m);
  return s_->written;
}

long AsyncParamWriter::superseded() const {
  std::lock_guard<std::mutex> lock(s_->m);
  return s_->superseded;
}

std::size_t AsyncParamWriter::lastSize() const {
  std::lock_guard<std::mutex> lock(s_->m);
  return s_->last_size;
}

double AsyncParamWriter::failingFor() const {
  std::lock_guard<std::mutex> lock(s_->m);
  return s_->failing_since > 0.0 ? ros::WallTime::now().toSec() - s_->failing_since : 0.0;
}

void AsyncParamWriter::writeLoop(const std::shared_ptr<State>& s) {
  std::unique_lock<std::mutex> lock(s->m);
  for (;;) {
    s->cv.wait(lock, [&] { return s->stop || s->pending.has_value(); });
    if (s->stop) break;
    XmlRpc::XmlRpcValue value = std::move(*s->pending);
    s->pending.reset();
    // Not NodeHandle::setParam: it holds roscpp's parameter lock while it waits for the master,
    // and every parameter read of the process (rosout's, the diagnostics') would wait with it.
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ros::this_node::getName();
    args[1] = s->pnh.resolveName(s->key);
    args[2] = value;
    bool written = false;
    lock.unlock();
    const std::size_t size = value.toXml().size();  // here, not on the caller's real-time path
    lock.lock();
    s->last_size = size;
    lock.unlock();
    while (!(written = ros::master::execute("setParam", args, result, payload, false))) {
      lock.lock();
      if (s->failing_since == 0.0) s->failing_since = ros::WallTime::now().toSec();
      // Retry while the master is away; a newer value or a stop ends this one.
      s->cv.wait_for(lock, std::chrono::milliseconds(200),
                     [&] { return s->stop || s->pending.has_value(); });
      const bool give_up = s->stop || s->pending.has_value() || !ros::ok();
      lock.unlock();
      if (give_up) break;
    }
    lock.lock();
    if (written) {
      ++s->written;
      s->failing_since = 0.0;
    }
  }
  s->done = true;
  s->cv.notify_all();
}

}  // namespace vbi_ros
