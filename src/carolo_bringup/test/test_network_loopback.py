"""The network (issue 15): with the workspace's defaults, nothing of the closed loop (sim_nav.launch:
the master, roslaunch, the simulator and the navigation stack) listens on anything but loopback.

roscpp's XML-RPC server is the one exception: xmlrpcpp's XmlRpcSocket::bind binds INADDR_ANY
whatever ROS_IP/ROS_HOSTNAME say (its TCPROS server does honour them). The closed-loop test allows
exactly those sockets and nothing else.
"""
from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

# the nodes of sim_nav.launch at its defaults (no SLAM, recorder or rviz), rosout included
NODES = {"/rosout", "/simulator", "/robot_state_publisher", "/ekf_se", "/scan_shadow_filter", "/road_detection",
         "/road_record_evaluation", "/markfreespace", "/move_base", "/posefinder", "/camera_renderer"}


def require_ros() -> None:
    if "ROS_PACKAGE_PATH" not in os.environ:
        pytest.skip("ROS environment not sourced: run through `make test` or tools/run.sh")


def node_uris(master_uri: str) -> dict[str, str]:
    """Every node the master knows (from the system state) -> its XML-RPC URI."""
    import rosgraph

    master = rosgraph.Master("/network_test", master_uri=master_uri)
    try:
        state = master.getSystemState()
    except OSError:
        return {}
    names = {n for kind in state for _, nodes in kind for n in nodes}
    uris = {}
    for name in names:
        try:
            uris[name] = master.lookupNode(name)
        except (OSError, rosgraph.MasterError):
            continue  # gone meanwhile
    return uris


def wait_for_nodes(session: object, timeout: float) -> dict[str, str]:
    deadline = time.monotonic() + timeout
    while True:
        uris = node_uris(session.uri)
        if NODES <= uris.keys():
            return uris
        assert session.alive(), "sim_nav.launch exited"
        assert time.monotonic() < deadline, f"not registered after {timeout} s: {sorted(NODES - uris.keys())}"
        time.sleep(0.2)


def port_of(uri: str) -> int:
    return int(uri.rstrip("/").rsplit(":", 1)[1])


def is_roscpp(pid: int) -> bool:
    """A compiled node (roscpp), not a Python one (rospy binds where ROS_IP says)."""
    import psutil

    return "python" not in Path(psutil.Process(pid).exe()).name


def roscpp_xmlrpc_sockets(sockets: list, uris: dict[str, str]) -> set:
    """The sockets that are a roscpp node's XML-RPC server (port of its URI, compiled process)."""
    ports = {port_of(u) for u in uris.values()}
    return {s for s in sockets if s.port in ports and s.protocol == "tcp" and is_roscpp(s.pid)}


def test_sim_nav_listens_on_loopback_but_for_roscpp_xmlrpc(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    require_ros()
    from carolo_testing.session import LaunchSession
    from carolo_testing.sockets import listening_sockets, process_tree

    monkeypatch.delenv("CAROLO_ROS_IP", raising=False)   # the defaults, whatever the caller's shell says
    monkeypatch.delenv("ROS_IP", raising=False)
    monkeypatch.delenv("ROS_HOSTNAME", raising=False)
    with LaunchSession("carolo_bringup", "sim_nav.launch", {"real_time_factor": "1.0"},
                       tmp_path / "sim_nav.log") as session:
        session.wait_for_master(timeout=60.0)
        uris = wait_for_nodes(session, timeout=180.0)
        sockets = listening_sockets(process_tree(session.proc.pid))
        allowed = roscpp_xmlrpc_sockets(sockets, uris)   # while the processes run (their executables)
    listed = "\n".join(str(s) for s in sockets)
    assert any(s.port == session.port for s in sockets), f"the master's port {session.port} is not listed:\n{listed}"
    tcp_ports = {s.port for s in sockets if s.protocol == "tcp"}
    unlisted = {n: u for n, u in uris.items() if port_of(u) not in tcp_ports}
    assert not unlisted, f"nodes whose XML-RPC port is not among the sockets (not covered): {unlisted}\n{listed}"
    exposed = [s for s in sockets if not s.loopback and s not in allowed]
    print(f"{len(sockets)} listening sockets; roscpp XML-RPC on any address: {sorted(map(str, allowed))}")
    assert not exposed, "listening beyond loopback:\n" + "\n".join(map(str, exposed)) + f"\nall:\n{listed}"
