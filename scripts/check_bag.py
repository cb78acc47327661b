#!/usr/bin/env python3
"""Audits a bag recorded from vbi_monitor: is every sample there, and did every passage get
its analysis result?

    /usr/bin/python3 scripts/check_bag.py BAG --rate HZ [--namespace NS] [--json OUT]

Checks, per sensor stream (each publisher of each sensors/*/imu and sensors/*/velocity topic):
  - header sequence numbers without gaps (a gap is a message lost between publisher and bag);
  - count = duration x rate + 1 between the first and last stamp, when --rate is given
    (stamp gaps longer than 1.5 sample periods are listed: e.g. a simulator restart);
  - no missing tail: a stream must not end before the other streams of its publisher or
    before the last sample stamp the publisher's diagnostics reported (what a ROS 1
    publisher still queued for a slow subscriber when it exited is lost without a sequence
    gap to show it);
per passage (passage_events): every passage that LEFT the bridge or was INTERRUPTED has a
ModalComparison (analysed, or discarded with its reason), except one whose window had not yet
ended when the recording stopped; and reports the last diagnostics of each node (lag, counts).
Exit status: 0 all complete, 1 something is missing, 2 bad input (no such bag, no topics).
Needs Debian's python3-rosbag: run with /usr/bin/python3.
"""
import argparse
import json
import re
import sys
from collections import defaultdict

SENSOR_TOPIC = re.compile(r"^(?P<ns>.*)/sensors/(?P<sensor>[^/]+)/(?P<kind>imu|velocity)$")
ENTERED, LEFT, INTERRUPTED, REFUSED = 1, 2, 5, 4
DIAGNOSTIC_KEYS = (
    "lag behind wall clock (s)", "max lag (s)", "real-time factor achieved", "samples published",
    "messages written", "messages missing (sequence gaps)", "samples missing (sequence gaps)",
    "windows analysed", "windows discarded", "passages published", "passages accepted",
    "passages refused", "simulated time (s)", "last sample stamp (s)",
)


def fail(msg, code=2):
    print("check_bag: " + msg, file=sys.stderr)
    sys.exit(code)


class Stream:
    def __init__(self):
        self.count = 0
        self.first = None
        self.last = None
        self.last_seq = None
        self.missing = 0
        self.gaps = 0
        self.restarts = 0
        self.stamp_gaps = []  # (from, to) s
        self.publisher = "?"

    def push(self, seq, stamp, period):
        self.count += 1
        if self.last_seq is not None:
            if seq > self.last_seq + 1:
                self.missing += seq - self.last_seq - 1
                self.gaps += 1
            elif seq <= self.last_seq:
                self.restarts += 1
        if self.last is not None and period and stamp - self.last > 1.5 * period:
            self.stamp_gaps.append((self.last, stamp))
        self.last_seq = seq
        self.first = stamp if self.first is None else self.first
        self.last = stamp


def audit(path, rate, namespace):
    try:
        import rosbag  # Debian: python3-rosbag
    except ImportError:
        fail("needs the rosbag python module (Debian: python3-rosbag); run with /usr/bin/python3")
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # ROSBagException, ROSBagFormatException, OSError
        fail("cannot open bag '%s': %s" % (path, e))
    period = 1.0 / rate if rate else None
    streams = defaultdict(Stream)
    events = defaultdict(dict)  # passage id -> event type -> stamp
    results = defaultdict(list)  # passage id -> [(discarded, verdict, window_end)]
    diagnostics = {}  # status name -> {key: value}
    lag_series = defaultdict(list)  # simulator status name -> [(stamp, lag)]
    diag_stamp = {}  # status name -> the last sample stamp it reported
    last_stamp = 0.0
    ns = namespace.rstrip("/")
    with bag:
        for topic, msg, t, header in bag.read_messages(return_connection_header=True):
            if ns and not (topic.startswith(ns + "/") or topic == "/diagnostics"):
                continue
            m = SENSOR_TOPIC.match(topic)
            if m:
                stamp = msg.header.stamp.to_sec()
                last_stamp = max(last_stamp, stamp)
                caller = header.get("callerid", b"?")
                if isinstance(caller, bytes):
                    caller = caller.decode("utf-8", "replace")
                key = "%s from %s" % (topic, caller)
                streams[key].publisher = caller
                streams[key].push(msg.header.seq, stamp, period)
            elif topic.endswith("/passage_events"):
                events[(topic[:-len("/passage_events")], msg.passage_id)][msg.event] = \
                    msg.header.stamp.to_sec()
            elif topic.endswith("/analysis/modal_comparison"):
                results[(topic[:-len("/analysis/modal_comparison")], msg.passage_id)].append(
                    (bool(getattr(msg, "discarded", False)), msg.verdict))
            elif topic == "/diagnostics":
                for s in msg.status:
                    values = {kv.key: kv.value for kv in s.values}
                    if "last sample stamp (s)" in values:
                        diag_stamp[s.name] = max(diag_stamp.get(s.name, 0.0),
                                                 float(values["last sample stamp (s)"]))
                    diagnostics[s.name] = {k: values[k] for k in DIAGNOSTIC_KEYS if k in values}
                    diagnostics[s.name]["level"] = int(ord(s.level) if isinstance(s.level, bytes)
                                                       else s.level)
                    diagnostics[s.name]["message"] = s.message
                    if "lag behind wall clock (s)" in values:
                        lag_series[s.name].append(
                            (msg.header.stamp.to_sec(), float(values["lag behind wall clock (s)"])))
    if not streams:
        fail("bag '%s' has no sensors/*/imu or sensors/*/velocity topic%s" %
             (path, " under " + ns if ns else ""))
    return streams, events, results, diagnostics, lag_series, last_stamp, diag_stamp


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("bag")
    ap.add_argument("--rate", type=float, default=0.0, help="Hz: sensor rate, to check counts")
    ap.add_argument("--namespace", default="", help="only topics under this namespace")
    ap.add_argument("--window-end", type=float, default=10.5,
                    help="s after LEFT when a window ends (decay_delay + window)")
    ap.add_argument("--json", help="also write the summary to this file")
    ap.add_argument("--no-results", action="store_true",
                    help="do not require analysis results (no analysis node was running)")
    args = ap.parse_args()
    if args.rate < 0:
        fail("--rate must be >= 0 Hz, got %g" % args.rate)
    streams, events, results, diagnostics, lag_series, last_stamp, diag_stamp = audit(
        args.bag, args.rate, args.namespace)
    # Where each publisher's streams should end: its latest sample on any topic, or the last
    # sample stamp its diagnostics reported (status "<node>: ..."), whichever is later.
    publisher_end = defaultdict(float)
    for s in streams.values():
        publisher_end[s.publisher] = max(publisher_end[s.publisher], s.last)
    for name, t in diag_stamp.items():
        node = "/" + name.split(":")[0]
        if node in publisher_end:
            publisher_end[node] = max(publisher_end[node], t)

    problems = []
    summary = {"bag": args.bag, "streams": {}, "passages": {}, "diagnostics": diagnostics}
    total = 0
    for key in sorted(streams):
        s = streams[key]
        total += s.count
        row = {"count": s.count, "first": s.first, "last": s.last, "missing": s.missing,
               "restarts": s.restarts, "stamp_gaps": len(s.stamp_gaps)}
        if args.rate:
            lost_time = sum(b - a - 1.0 / args.rate for a, b in s.stamp_gaps)
            row["expected"] = int(round((s.last - s.first - lost_time) * args.rate)) + 1
            if row["expected"] != s.count:
                problems.append("%s: %d samples, expected %d" % (key, s.count, row["expected"]))
        if s.missing:
            problems.append("%s: %d missing in %d sequence gap(s)" % (key, s.missing, s.gaps))
        if args.rate:
            tail = int(round((publisher_end[s.publisher] - s.last) * args.rate))
            row["tail_missing"] = max(tail, 0)
            if tail >= 1:
                problems.append("%s: its last %d sample(s) are missing (it ends %.3f s before the "
                                "last sample its publisher reported)"
                                % (key, tail, publisher_end[s.publisher] - s.last))
        summary["streams"][key] = row
        print("%-60s %9d samples  %.3f..%.3f s  missing %d  restarts %d  stamp gaps %d%s" % (
            key, s.count, s.first, s.last, s.missing, s.restarts, len(s.stamp_gaps),
            ("  expected %d  tail missing %d" % (row["expected"], row["tail_missing"]))
            if args.rate else ""))

    counts = defaultdict(int)
    for (ns, pid), ev in sorted(events.items()):
        if REFUSED in ev and len(ev) == 1:
            counts["refused"] += 1
            continue
        res = results.get((ns, pid), [])
        ended = LEFT in ev or INTERRUPTED in ev
        if not ended:
            counts["still on the bridge at the end"] += 1
            continue
        if not res:
            pending = LEFT in ev and INTERRUPTED not in ev and \
                ev[LEFT] + args.window_end > last_stamp
            if pending:
                counts["window open at the end"] += 1
            else:
                counts["without a result"] += 1
                if not args.no_results:
                    problems.append("%s passage %d has no analysis result" % (ns or "/", pid))
            continue
        discarded = all(d for d, _ in res)
        counts["discarded" if discarded else "analysed"] += 1
        if any(not d and v.startswith("FAIL") for d, v in res):
            counts["analysed, out of tolerance"] += 1
        summary["passages"]["%s/%d" % (ns, pid)] = [v for _, v in res]
    summary["passage_counts"] = dict(counts)
    print("passages: " + (", ".join("%d %s" % (n, k) for k, n in sorted(counts.items())) or "none"))

    for name, series in sorted(lag_series.items()):
        n = len(series)
        tenth = max(1, n // 10)
        head = sum(v for _, v in series[:tenth]) / tenth
        tail = sum(v for _, v in series[-tenth:]) / tenth
        peak = max(v for _, v in series)
        summary.setdefault("lag", {})[name] = {"first_tenth_mean": head, "last_tenth_mean": tail,
                                               "max": peak, "reports": n}
        print("%s: lag behind the wall clock: mean %.4f s over the first tenth, %.4f s over the "
              "last, max %.4f s (%d reports)" % (name, head, tail, peak, n))
    for name in sorted(diagnostics):
        d = diagnostics[name]
        shown = ", ".join("%s %s" % (k, d[k]) for k in DIAGNOSTIC_KEYS if k in d)
        if shown:
            print("%s: %s" % (name, shown))

    summary["samples"] = total
    summary["problems"] = problems
    if args.json:
        with open(args.json, "w") as f:
            json.dump(summary, f, indent=1, sort_keys=True)
    if problems:
        print("INCOMPLETE: " + "; ".join(problems[:20]) +
              (" (and %d more)" % (len(problems) - 20) if len(problems) > 20 else ""))
        return 1
    print("COMPLETE: %d samples in %d streams, no sequence gap%s" % (
        total, len(streams), ", counts as expected" if args.rate else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
