#!/usr/bin/env python3
"""Subscribes to a sensor_msgs/Imu topic and, after --duration s (wall), prints the number of
samples received, the longest wall-clock gap between two of them, and how many arrived before
their own header stamp (more than --early-tolerance s ahead of the wall clock). Keeps its
connection to the publisher when the master goes away (ROS connections are peer to peer)."""
import argparse
import sys
import time

import rospy
from sensor_msgs.msg import Imu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--topic", required=True)
    ap.add_argument("--duration", type=float, required=True)
    ap.add_argument("--early-tolerance", type=float, default=0.002)
    a = ap.parse_args(rospy.myargv()[1:])
    state = {"n": 0, "last": None, "gap": 0.0, "early": 0}

    def on_sample(m):
        now = time.monotonic()
        if state["last"] is not None:
            state["gap"] = max(state["gap"], now - state["last"])
        state["last"] = now
        state["n"] += 1
        if m.header.stamp.to_sec() > time.time() + a.early_tolerance:
            state["early"] += 1

    rospy.init_node("sample_gap_monitor", anonymous=True, disable_signals=True)
    rospy.Subscriber(a.topic, Imu, on_sample, queue_size=1000)
    end = time.monotonic() + a.duration
    while time.monotonic() < end:
        time.sleep(0.05)
    print("samples %d max_gap_s %.3f early %d" % (state["n"], state["gap"], state["early"]))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
