// Writes a parameter from a thread of its own: a parameter-server call waits for the master, and
// a real-time loop must not wait with it (with the master away it would wait for ever).
#pragma once

#include <ros/ros.h>

#include <memory>
#include <string>
#include <thread>

namespace vbi_ros {

class AsyncParamWriter {
 public:
  /// Writes `key` under `pnh` (resolved there) whenever post() hands over a value.
  AsyncParamWriter(const ros::NodeHandle& pnh, const std::string& key);
  /// stop(1.0).
  ~AsyncParamWriter();
  AsyncParamWriter(const AsyncParamWriter&) = delete;
  AsyncParamWriter& operator=(const AsyncParamWriter&) = delete;

  /// Hands over the newest value and returns at once. A value still waiting is replaced (only
  /// the newest matters; counted as superseded).
  void post(XmlRpc::XmlRpcValue value);
  /// Discards a waiting value and waits up to `timeout_s` (wall) for the write in progress.
  /// Returns false if it is still in progress (the master is away): the thread is left to end
  /// with the process, and nothing else is written. Idempotent.
  bool stop(double timeout_s);

  long written() const;
  long superseded() const;
  /// Bytes of the last value taken for writing, as XML-RPC (what travels to the master).
  std::size_t lastSize() const;
  /// s (wall) since the first write that failed (the master is away; a write is retried every
  /// 0.2 s, or replaced by a newer value); 0 after a success.
  double failingFor() const;

 private:
  struct State;
  static void writeLoop(const std::shared_ptr<State>& s);
  std::shared_ptr<State> s_;  ///< shared with the thread, which may outlive this object
  std::thread thread_;
};

}  // namespace vbi_ros
