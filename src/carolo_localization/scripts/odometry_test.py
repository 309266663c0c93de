#!/usr/bin/env python3
"""The thesis's odometry tests: drive N laps with the oracle and compare encoder odometry, the EKF
without and with cmd_vel control input against ground truth (final/max position and yaw error,
circle radius). Starts its own simulator (launch/odometry_test.launch) on a private master.

    rosrun carolo_localization odometry_test.py [SCENARIO] [--laps N] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import rospy
from carolo_localization.odometry_recorder import OdometryRecorder, as_dict, format_table


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", nargs="?", default="default")
    ap.add_argument("--laps", type=float, default=4.0)
    ap.add_argument(
        "--rtf", type=float, default=2.0,
        help="real-time factor; 0 = as fast as possible, where on 2 cores the oracle and EKFs starve",
    )
    ap.add_argument("--speed", type=float, default=0.7, help="oracle speed [m/s]")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--timeout", type=float, default=1800.0, help="wall-clock limit [s]")
    ap.add_argument("--json", type=Path, default=None)
    ap.add_argument("--dump", type=Path, default=None, help="also save the raw samples (.npz) here")
    ap.add_argument("--log", type=Path, default=Path("logs/odometry_test.log"))
    a = ap.parse_args(rospy.myargv()[1:])

    from carolo_bringup.session import LaunchSession
    from carolo_sim.track import CourseError, load_scenario

    try:
        track = load_scenario(a.scenario).track
    except CourseError as e:
        print(f"odometry_test: {e}", file=sys.stderr)
        return 2
    a.log.parent.mkdir(parents=True, exist_ok=True)
    args = {
        "scenario": a.scenario,
        "real_time_factor": str(a.rtf),
        "oracle_speed": str(a.speed),
        "seed": str(a.seed),
    }
    with LaunchSession("carolo_localization", "odometry_test.launch", args, a.log) as session:
        session.wait_for_master()
        rospy.init_node("odometry_test", anonymous=True, disable_signals=True)
        recorder = OdometryRecorder(track)
        done = recorder.wait_for_laps(a.laps, a.timeout)
        if not done:
            print(
                f"odometry_test: only {recorder.laps_driven:.2f} of {a.laps} laps in {a.timeout} s "
                f"(log: {a.log})",
                file=sys.stderr,
            )
        missing = recorder.missing_streams()
        if missing:
            print(f"odometry_test: no data on {missing} (log: {a.log})", file=sys.stderr)
            return 1
        results = recorder.evaluate()
        if a.dump:
            import numpy as np

            np.savez(a.dump, **{k: np.asarray(v) for k, v in recorder.samples.items()})
    print(f"scenario {a.scenario}, {recorder.laps_driven:.2f} laps")
    print(format_table(results))
    if a.json:
        a.json.parent.mkdir(parents=True, exist_ok=True)
        a.json.write_text(
            json.dumps(
                {"scenario": a.scenario, "laps": recorder.laps_driven, "results": as_dict(results)}, indent=2
            )
            + "\n"
        )
    return 0 if done else 1


if __name__ == "__main__":
    sys.exit(main())
