"""run_scenario: one scenario headless on its own master, the metrics online and a bag of what
they were computed from.

    rosrun carolo_eval run_scenario SCENARIO --laps N --out DIR [--rtf X] [--seed S]
        [--launch PKG/FILE] [--timeout S] [--arg NAME:=VALUE ...] [--no-bag] [--no-report]

Beside metrics.json it writes the run's report (report.html and its PNG plots, see
carolo_eval.report) from the bag, unless --no-report or --no-bag.

Exit codes: 0 the laps were completed; 2 the run could not start (bad scenario, no launch file,
roscore or the launch died, no ground truth); 3 it started but stopped early (time limit, launch ended):
metrics.json is written in both 0 and 3 cases, with `status` saying which."""
from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from dataclasses import asdict
from pathlib import Path

import rosgraph
import rospkg
import rospy
from carolo_course.track import CourseError, load_scenario
from carolo_testing.bench_util import node_pid, process_cpu_seconds
from carolo_testing.session import free_port, ros_ip, use_ros_ip
from std_msgs.msg import String

from carolo_eval.feed import RUN_INFO, TRUTH, WINDOW
from carolo_eval.latency import latency_from_bag
from carolo_eval.metrics import EvalParams, ScenarioEvaluator, robot_width
from carolo_eval.offline import truth_samples
from carolo_eval.online import OnlineEvaluator

DEFAULT_LAUNCH = "carolo_bringup/sim_nav.launch"
MIN_SPEED = 0.25         # m/s; the sim-time limit assumes at least this mean speed
START_TIMEOUT = 90.0     # s of wall time for the first ground-truth sample
DRAIN = 1.0              # s of wall time for late messages stamped inside the window
SUMMARY_KEYS = ["status", "laps_completed", "distance_m", "duration_s", "mean_speed_mps", "lane_departures",
                "offroad_events", "collisions", "obstacles_total", "obstacles_passed", "merges_within_2m",
                "max_merge_distance_m", "rms_lane_offset_m", "max_lane_offset_m", "detection_rate",
                "real_time_factor", "controller_rate_misses", "slam_ate_rms_m", "ekf_ate_rms_m",
                "map_goal_fraction", "slam_cpu_share", "free_drive_score_m", "obstacle_score", "obstacle_score_max"]


SLAM_NODE = "/carolo_slam"


class StartError(RuntimeError):
    """The run could not start; the message says why."""


class CpuProbe:
    """CPU seconds of one node against wall time, sampled at the start and at every lap's end."""

    def __init__(self, node: str | None, wait: float = 15.0) -> None:
        """`node` None: no probe (every share is None); else its pid, waiting up to `wait` s of wall
        time for the node to register (it starts with the launch, beside the simulator)."""
        self.pid: int | None = None
        deadline = time.monotonic() + wait
        while node is not None and self.pid is None:
            try:
                self.pid = node_pid(node, "/run_scenario")
            except Exception as e:  # noqa: BLE001 - not registered yet (the master's lookup fails)
                if time.monotonic() > deadline:
                    print(f"run_scenario: no pid of {node} ({e}): no slam_cpu_share", file=sys.stderr)
                    break
                time.sleep(0.2)
        self.samples: list[tuple[float, float]] = []
        self.sample()

    def sample(self) -> None:
        if self.pid is not None:
            self.samples.append((time.monotonic(), process_cpu_seconds(self.pid)))

    def share(self, first: int = 0, last: int = -1) -> float | None:
        """CPU seconds per wall second (1.0 = one core) between two samples."""
        if self.pid is None or len(self.samples) < 2:
            return None
        (w0, c0), (w1, c1) = self.samples[first], self.samples[last]
        return round((c1 - c0) / (w1 - w0), 4) if w1 > w0 else None


def parse(argv: list[str]) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="run_scenario", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario", help="a shipped scenario name or a scenario file path")
    ap.add_argument("--laps", type=int, default=1)
    ap.add_argument("--out", type=Path, required=True, help="output directory (bag, metrics.json, launch.log)")
    ap.add_argument("--rtf", type=float, default=None, help="real-time factor passed to the launch, 0 = max")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--launch", default=DEFAULT_LAUNCH, help=f"PKG/FILE (default {DEFAULT_LAUNCH})")
    ap.add_argument("--timeout", type=float, default=0.0,
                    help="wall-clock limit [s]; 0: from the course length at the minimum mean speed")
    ap.add_argument("--sim-timeout", type=float, default=0.0,
                    help=f"sim-time limit [s]; 0: laps × length / {MIN_SPEED} m/s + 30 s")
    ap.add_argument("--arg", action="append", default=[], metavar="NAME:=VALUE", help="extra launch argument")
    ap.add_argument("--robot-config", type=Path, default=None, help="robot config (robot width); default arlobot")
    ap.add_argument("--no-bag", action="store_true", help="do not record a bag (and so no report)")
    ap.add_argument("--no-report", action="store_true", help="no report.html and plots beside metrics.json")
    a = ap.parse_args(argv)
    if a.laps < 1:
        ap.error("--laps must be at least 1")
    return a


def launch_args(a: argparse.Namespace, scenario_source: str) -> dict[str, str]:
    args = {"scenario": scenario_source}
    if a.rtf is not None:
        args["real_time_factor"] = str(a.rtf)
    if a.seed is not None:
        args["seed"] = str(a.seed)
    for item in a.arg:
        if ":=" not in item:
            raise StartError(f"--arg {item!r}: expected NAME:=VALUE")
        k, v = item.split(":=", 1)
        args[k] = v
    return args


def resolve_launch(spec: str) -> tuple[str, str]:
    if "/" not in spec:
        raise StartError(f"--launch {spec!r}: expected PKG/FILE")
    pkg, name = spec.split("/", 1)
    try:
        path = Path(rospkg.RosPack().get_path(pkg)) / "launch" / name
    except rospkg.ResourceNotFound as e:
        raise StartError(f"--launch {spec}: package '{pkg}' not found") from e
    if not path.exists():
        raise StartError(f"--launch {spec}: {path} does not exist")
    return pkg, name


class Process:
    """A child in its own process group (stopped with SIGINT, then SIGKILL), output to a log."""

    def __init__(self, cmd: list[str], log: Path) -> None:
        self.log_path = log
        self.log = open(log, "w")  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen(cmd, env=dict(os.environ), stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)

    def alive(self) -> bool:
        return self.proc.poll() is None

    def stop(self, timeout: float = 20.0) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        self.log.close()


def start_core(out: Path, timeout: float = 30.0) -> Process:
    """roscore on a free port, /use_sim_time set: the evaluation (and its bag) subscribes before the
    launch starts the simulator, so it misses nothing of the run's beginning."""
    use_ros_ip(os.environ)  # the core, the launch (its env is ours) and this node listen on loopback
    uri = f"http://{ros_ip()}:{free_port()}"
    os.environ["ROS_MASTER_URI"] = uri
    core = Process(["roscore", "-p", uri.rsplit(":", 1)[1]], out / "roscore.log")
    deadline = time.monotonic() + timeout
    while not rosgraph.is_master_online(uri):
        if not core.alive() or time.monotonic() > deadline:
            core.stop()
            raise StartError(f"roscore did not come up at {uri} (see {out / 'roscore.log'})")
        time.sleep(0.1)
    rosgraph.Master("/run_scenario").setParam("/use_sim_time", True)
    return core


def wait_first_sample(ev: ScenarioEvaluator, launch: Process, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while not ev.started:
        if not launch.alive():
            raise StartError(f"the launch ended before publishing {TRUTH} (see {launch.log_path})")
        if time.monotonic() > deadline:
            raise StartError(f"no {TRUTH} within {timeout:.0f} s of wall time: did the simulator start? "
                             f"(see {launch.log_path})")
        time.sleep(0.05)


def drive(a: argparse.Namespace, ev: ScenarioEvaluator, online: OnlineEvaluator, launch: Process,
          sim_limit: float, wall_limit: float, slam_cpu: CpuProbe) -> str:
    """Until the laps are done or a limit is hit; returns the status."""
    wall0 = time.monotonic()
    last_print = 0.0
    status = "completed"
    laps_sampled = 0
    while ev.laps < a.laps:
        if ev.laps > laps_sampled:
            laps_sampled = ev.laps
            slam_cpu.sample()
        if not launch.alive():
            status = "launch ended"
            break
        if time.monotonic() - wall0 > wall_limit or ev.t_last - ev.t_first > sim_limit:
            status = "time limit"
            break
        if time.monotonic() - last_print > 10.0:
            last_print = time.monotonic()
            print(f"run_scenario: t={ev.t_last - ev.t_first:6.1f} s, {ev.progress:6.1f} m, "
                  f"laps {ev.laps}/{a.laps}", flush=True)
        time.sleep(0.05)
    online.stop()
    slam_cpu.sample()
    time.sleep(DRAIN)  # messages stamped inside the window may still be on their way
    online.write(WINDOW, String(json.dumps({"start": ev.window.start, "stop": ev.window.stop})))
    return status


def run(a: argparse.Namespace) -> tuple[int, dict]:
    try:
        sc = load_scenario(a.scenario)
    except CourseError as e:
        raise StartError(str(e)) from e
    pkg, launch_file = resolve_launch(a.launch)
    args = launch_args(a, sc.source)
    params = EvalParams(robot_width=robot_width(a.robot_config))
    a.out.mkdir(parents=True, exist_ok=True)
    bag = None if a.no_bag else a.out / "run.bag"
    sim_limit = a.sim_timeout or a.laps * sc.track.length / MIN_SPEED + 30.0
    wall_limit = a.timeout or START_TIMEOUT + 3.0 * sim_limit
    ev = ScenarioEvaluator(sc, params, laps_target=a.laps)
    core = start_core(a.out)
    launch = online = None
    closed = False
    try:
        rospy.init_node("run_scenario", anonymous=True, disable_signals=True)
        online = OnlineEvaluator(ev, bag)  # subscribed before the simulator exists: nothing is missed
        online.write(RUN_INFO, String(json.dumps({"scenario": sc.source, "laps": a.laps, "launch": a.launch,
                                                  "launch_args": args, "params": asdict(params)})))
        launch = Process(["roslaunch", pkg, launch_file] + [f"{k}:={v}" for k, v in args.items()],
                         a.out / "launch.log")
        wait_first_sample(ev, launch, START_TIMEOUT)
        wall_start = time.monotonic()
        slam_cpu = CpuProbe(SLAM_NODE if args.get("slam", "false").lower() == "true" else None)
        status = drive(a, ev, online, launch, sim_limit, wall_limit, slam_cpu)
        wall_run = time.monotonic() - wall_start
    finally:
        try:
            if online is not None:
                closed = online.close()
        finally:
            if launch is not None:
                launch.stop()
            rospy.signal_shutdown("run_scenario done")
            core.stop()
    result = online.result()
    add_slam_cpu(result, slam_cpu)
    result.update({"status": status, "laps_requested": a.laps, "launch": a.launch, "launch_args": args,
                   "wall_duration_s": round(wall_run, 2), "bag": str(bag) if bag else None, "bag_closed": closed})
    if bag is not None and closed:
        in_bag = truth_samples(bag, ev.window)
        result.update({"bag_truth_samples": in_bag, "bag_complete": in_bag == result["samples"],
                       "command_latency": latency_from_bag(bag, ev.window.start, ev.window.stop)})
    (a.out / "metrics.json").write_text(json.dumps(result, indent=2) + "\n")
    if bag is not None and closed and not a.no_report:
        write_report(bag, a.out, result)
    return (0 if status == "completed" else 3), result


def write_report(bag: Path, out: Path, result: dict) -> None:
    """The report beside metrics.json. Any failure to draw it (a bag without truth, matplotlib missing, a
    bug in a plot) is printed and leaves the run's exit code alone: the metrics are what the run is judged by."""
    try:
        from carolo_eval.report_bag import report_from_bag

        print(f"run_scenario: report -> {report_from_bag(bag, out, result)}", flush=True)
    except Exception as e:  # noqa: BLE001 - see above
        print(f"run_scenario: no report: {type(e).__name__}: {e}", file=sys.stderr)


def add_slam_cpu(result: dict, probe: CpuProbe) -> None:
    """`slam_cpu_share` over the run and per lap (wall-clock laps: the probe samples at lap ends)."""
    result["slam_cpu_share"] = probe.share()
    if probe.pid is None:
        return
    for i, lap in enumerate(result["laps"]):
        lap["slam_cpu_share"] = probe.share(i, i + 1) if i + 1 < len(probe.samples) else None


def print_summary(result: dict, out: Path) -> None:
    print(f"\nScenario {result['scenario']} ({result['track_length_m']} m course): {result['status']}")
    for k in SUMMARY_KEYS:
        print(f"  {k:<24} {result.get(k)}")
    print(f"  -> {out / 'metrics.json'}")


def main(argv: list[str] | None = None) -> int:
    # not rospy.myargv: it would take the NAME:=VALUE of --arg for remappings
    a = parse([x for x in sys.argv[1:] if not x.startswith("__")] if argv is None else argv)
    try:
        code, result = run(a)
    except StartError as e:
        print(f"run_scenario: could not start: {e}", file=sys.stderr)
        return 2
    print_summary(result, a.out)
    if code:
        print(f"run_scenario: the run stopped early ({result['status']}) after {result['laps_completed']} "
              f"of {a.laps} laps", file=sys.stderr)
    return code
