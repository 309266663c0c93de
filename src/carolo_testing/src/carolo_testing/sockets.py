"""The listening sockets of a set of processes (`ss -ltunpH`) and whether they are reachable from
another machine (anything but a loopback address: 0.0.0.0, ::, *, or an interface's address)."""
from __future__ import annotations

import ipaddress
import re
import subprocess
from dataclasses import dataclass

import psutil

_NAME = re.compile(r'\("([^"]+)",pid=(\d+)')


@dataclass(frozen=True)
class ListeningSocket:
    protocol: str   # tcp or udp
    host: str       # as ss prints it, without brackets: 127.0.0.1, 0.0.0.0, ::, *
    port: int
    pid: int
    process: str

    @property
    def loopback(self) -> bool:
        return is_loopback(self.host)

    def __str__(self) -> str:
        return f"{self.protocol} {self.host}:{self.port} ({self.process}, pid {self.pid})"


def is_loopback(host: str) -> bool:
    """127.0.0.0/8, ::1 and IPv4-mapped 127.x; `*` (any) and names are not."""
    host = host.split("%", 1)[0]  # an interface scope (fe80::1%eth0)
    try:
        addr = ipaddress.ip_address(host)
    except ValueError:
        return False
    mapped = getattr(addr, "ipv4_mapped", None)
    return addr.is_loopback or (mapped is not None and mapped.is_loopback)


def parse_ss(text: str) -> list[ListeningSocket]:
    """Rows of `ss -ltunpH` (Netid State Recv-Q Send-Q Local Peer Process), one per owning pid."""
    sockets = []
    for line in text.splitlines():
        cols = line.split()
        if len(cols) < 7:
            continue
        host, _, port = cols[4].rpartition(":")
        host = host.strip("[]")
        for name, pid in _NAME.findall(" ".join(cols[6:])):
            sockets.append(ListeningSocket(cols[0], host, int(port), int(pid), name))
    return sockets


def process_tree(root: int) -> set[int]:
    """`root` and all its descendants still alive."""
    try:
        proc = psutil.Process(root)
        return {root} | {child.pid for child in proc.children(recursive=True)}
    except psutil.NoSuchProcess:
        return set()


def listening_sockets(pids: set[int]) -> list[ListeningSocket]:
    out = subprocess.run(["ss", "-ltunpH"], capture_output=True, text=True, check=True).stdout
    return [s for s in parse_ss(out) if s.pid in pids]
