#!/usr/bin/python3
"""Sums a Chrome trace of one step (train_step --trace FILE) by operator: self time is not in the
legacy trace, so this reports inclusive time of the top-level operators of each thread, and the
total per name, largest first.

  trace_summary.py FILE [--top 25]
"""
import argparse
import collections
import json


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace")
    parser.add_argument("--top", type=int, default=25)
    args = parser.parse_args()
    with open(args.trace) as f:
        events = [e for e in json.load(f) if e.get("ph") == "X"]
    events.sort(key=lambda e: (e.get("tid"), e["ts"], -e["dur"]))
    # Self time: an event's duration less that of the events directly inside it (same thread).
    self_us = collections.Counter()
    calls = collections.Counter()
    stack = []
    for e in events:
        while stack and (stack[-1]["tid"] != e.get("tid") or stack[-1]["ts"] + stack[-1]["dur"] <= e["ts"]):
            stack.pop()
        if stack:
            self_us[stack[-1]["name"]] -= e["dur"]
        self_us[e["name"]] += e["dur"]
        calls[e["name"]] += 1
        stack.append(e)
    total = sum(self_us.values())
    print(f"{total / 1e6:.3f} s of operator time")
    for name, us in self_us.most_common(args.top):
        print(f"{us / 1e3:10.1f} ms {100 * us / total:5.1f}%  {calls[name]:5d}  {name}")


if __name__ == "__main__":
    main()
