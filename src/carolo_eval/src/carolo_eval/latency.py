"""Camera-to-command latency of a run, stage by stage, from the times a bag holds (free of ROS but for
`latency_from_bag`).

The chain, per camera frame (a road detection carries its image's stamp, the exposure): the first goal the
PoseFinder sends after the detection arrived, the first global plan published after that goal, the first
velocity command after that plan. Stages: `detection` (exposure to road message), `to_goal` (road message
to goal: the wait for the PoseFinder's timer), `to_plan` (goal to plan), `to_command` (plan to command) and
`total` (exposure to command). Times are the recorder's receipt times in sim time, so a stage shorter than
the clock's step reads as 0.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

STAGES = ("detection", "to_goal", "to_plan", "to_command", "total")
ROAD, GOAL, PLAN, COMMAND = "roadDetection/road", "move_base/goal", "move_base/GlobalPlanner/plan", "cmd_vel"


@dataclass
class EventTimes:
    """Sorted times [s]: road exposure stamps and their receipt times, goals, plans, commands."""
    road_stamps: np.ndarray
    road_received: np.ndarray
    goals: np.ndarray
    plans: np.ndarray
    commands: np.ndarray


def chains(ev: EventTimes) -> np.ndarray:
    """One row per camera frame followed by a goal, a plan and a command: the stages of STAGES."""
    rows = []
    for exposure, received in zip(ev.road_stamps, ev.road_received, strict=True):
        goal = int(np.searchsorted(ev.goals, received, side="left"))
        if goal >= len(ev.goals):
            continue
        plan = int(np.searchsorted(ev.plans, ev.goals[goal], side="left"))
        if plan >= len(ev.plans):
            continue
        cmd = int(np.searchsorted(ev.commands, ev.plans[plan], side="left"))
        if cmd >= len(ev.commands):
            continue
        g, p, c = ev.goals[goal], ev.plans[plan], ev.commands[cmd]
        rows.append((received - exposure, g - received, p - g, c - p, c - exposure))
    return np.asarray(rows, dtype=float).reshape(-1, len(STAGES))


def summary(rows: np.ndarray) -> dict:
    """Median and 95th percentile per stage in milliseconds, and the number of chains."""
    out: dict = {"chains": int(rows.shape[0])}
    for i, name in enumerate(STAGES):
        if rows.shape[0] == 0:
            out[name] = None
            continue
        ms = rows[:, i] * 1000.0
        out[name] = {"median_ms": round(float(np.median(ms)), 1), "p95_ms": round(float(np.percentile(ms, 95)), 1)}
    return out


def latency_from_bag(path: Path, start: float = -np.inf, end: float = np.inf) -> dict:
    """`summary` of the chains of the frames exposed in [start, end] in a run's bag (topics with or without '/')."""
    import rosbag

    times: dict[str, list] = {ROAD: [], "road_stamp": [], GOAL: [], PLAN: [], COMMAND: []}
    topics = [t for name in (ROAD, GOAL, PLAN, COMMAND) for t in (name, "/" + name)]
    with rosbag.Bag(str(path)) as bag:
        for topic, msg, t in bag.read_messages(topics=topics):
            name = topic.lstrip("/")
            times[name].append(t.to_sec())
            if name == ROAD:
                times["road_stamp"].append(msg.header.stamp.to_sec())
    stamps, received = np.asarray(times["road_stamp"]), np.asarray(times[ROAD])
    keep = (stamps >= start) & (stamps <= end)
    ev = EventTimes(stamps[keep], received[keep], np.sort(times[GOAL]), np.sort(times[PLAN]), np.sort(times[COMMAND]))
    return summary(chains(ev))
