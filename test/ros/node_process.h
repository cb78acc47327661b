// What the rostests ask of a node's process: its id (from its own XML-RPC slave API) and its
// resident memory.
#pragma once

#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include <fstream>
#include <sstream>
#include <string>

namespace vbi_test {

// The process id of a node, from its own XML-RPC slave API (getPid); -1 if unknown.
inline int nodePid(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false)) return -1;
  std::string host;
  uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) return -1;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue a, r;
  a[0] = ros::this_node::getName();
  if (!client.execute("getPid", a, r) || r.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      r.size() < 3 || static_cast<int>(r[0]) != 1) {
    return -1;
  }
  return static_cast<int>(r[2]);
}

// Resident memory of a process in MiB (VmRSS of /proc/PID/status); -1 if unreadable.
inline double residentMiB(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("VmRSS:", 0) == 0) {
      std::istringstream is(line.substr(6));
      double kib = -1.0;
      is >> kib;
      return kib / 1024.0;
    }
  }
  return -1.0;
}

}  // namespace vbi_test
