"""carolo_testing.sockets against rows of `ss -ltunpH` as iproute2 prints them."""
from __future__ import annotations

from carolo_testing.sockets import is_loopback, parse_ss

SS = """\
tcp   LISTEN 0      128        127.0.0.1:23456      0.0.0.0:*    users:(("rosmaster",pid=5569,fd=4))
tcp   LISTEN 0      5            0.0.0.0:37527      0.0.0.0:*    users:(("rosout",pid=5583,fd=9))
tcp   LISTEN 0      5               [::]:40001         [::]:*    users:(("move_base",pid=77,fd=3))
tcp   LISTEN 0      5              [::1]:40002         [::]:*    users:(("a",pid=78,fd=3),("b",pid=79,fd=3))
udp   UNCONN 0      0                  *:5353             *:*    users:(("avahi",pid=80,fd=12))
tcp   LISTEN 0      5       192.168.1.20:40003      0.0.0.0:*    users:(("x",pid=81,fd=3))
"""


def test_rows_are_parsed_one_per_owner() -> None:
    rows = parse_ss(SS)
    assert [(s.host, s.port, s.pid) for s in rows] == [
        ("127.0.0.1", 23456, 5569), ("0.0.0.0", 37527, 5583), ("::", 40001, 77), ("::1", 40002, 78),
        ("::1", 40002, 79), ("*", 5353, 80), ("192.168.1.20", 40003, 81)]
    assert rows[0].process == "rosmaster" and rows[5].protocol == "udp"


def test_only_loopback_addresses_are_loopback() -> None:
    assert [s.loopback for s in parse_ss(SS)] == [True, False, False, True, True, False, False]
    assert is_loopback("127.0.1.1") and is_loopback("::ffff:127.0.0.1")
    assert not is_loopback("localhost")   # ss prints addresses; a name is not proof of loopback
    assert not is_loopback("fe80::1%eth0")
