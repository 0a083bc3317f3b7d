"""Paced ``sensor_msgs/JointState`` publisher for the recorder benchmark, a process of its own.

``python -m dmp_kick.bench.publisher --topic T --rate HZ --duration S`` waits for a subscriber,
prints ``started``, publishes ``rate × duration`` messages of 25 joints (position, velocity and
effort) paced to the rate, waits until the subscribers acknowledged all of them (reliable QoS)
and prints one JSON line: ``sent``, ``elapsed`` (s, first to last publish) and ``cpu`` (s).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Sequence

import rclpy
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

JOINTS = 25
#: Deep enough for seconds of backlog at the highest rate: a slow reader then loses nothing
#: on the writer's side, so every loss counted is the recorder's.
QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST,
    depth=20000,
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.VOLATILE,
)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--topic", required=True)
    parser.add_argument("--rate", type=float, required=True, help="messages per second")
    parser.add_argument("--duration", type=float, required=True, help="seconds of publishing")
    parser.add_argument("--match-timeout", type=float, default=60.0)
    args = parser.parse_args(argv)
    rclpy.init()
    node = rclpy.create_node("bench_publisher")
    try:
        publisher = node.create_publisher(JointState, args.topic, QOS)
        deadline = time.monotonic() + args.match_timeout
        while publisher.get_subscription_count() == 0:
            if time.monotonic() > deadline:
                print(json.dumps({"error": "no subscriber matched"}), flush=True)
                return 1
            time.sleep(0.01)
        # The match is seen here a little before the reader is ready for samples.
        time.sleep(0.5)
        message = JointState(
            name=[f"joint_{i:02d}" for i in range(JOINTS)],
            position=[0.1 * i for i in range(JOINTS)],
            velocity=[0.0] * JOINTS,
            effort=[0.0] * JOINTS,
        )
        count = round(args.rate * args.duration)
        period = 1.0 / args.rate
        print("started", flush=True)
        cpu_start = time.process_time()
        start = time.perf_counter()
        for i in range(count):
            # Sleep only when ahead by more than a millisecond (sleep's granularity); behind
            # schedule, publish back to back until caught up.
            ahead = start + i * period - time.perf_counter()
            if ahead > 1e-3:
                time.sleep(ahead)
            message.header.stamp.sec, message.header.stamp.nanosec = divmod(time.time_ns(), 10**9)
            publisher.publish(message)
        elapsed = time.perf_counter() - start
        acked = publisher.wait_for_all_acked(Duration(seconds=60))
        result = {
            "sent": count,
            "elapsed": elapsed,
            "cpu": time.process_time() - cpu_start,
            "acked": bool(acked),
        }
        print(json.dumps(result), flush=True)
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
