"""run_cpp_bench against a stand-in benchmark binary (a shell script printing known JSON lines)."""
from __future__ import annotations

import json
import stat
from pathlib import Path

import pytest

from carolo_testing import bench_util


def fake_binary(tmp_path: Path, lines: list[dict], monkeypatch: pytest.MonkeyPatch) -> Path:
    """A stand-in for the libexec binary that logs its arguments and prints `lines`; results go to tmp_path."""
    script = tmp_path / "bench_fake"
    body = "".join(f"echo '{json.dumps(line)}'\n" for line in lines)
    script.write_text(f'#!/bin/sh\necho "$@" > {tmp_path}/args\n{body}')
    script.chmod(script.stat().st_mode | stat.S_IXUSR)
    monkeypatch.setattr(bench_util, "find_bench_binary", lambda project, name: str(script))
    monkeypatch.setattr(bench_util, "RESULTS", tmp_path / "results")
    return script


def test_one_object_puts_its_figures_at_the_top_level(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    figures = {"repeats": 10, "mean_ms": 0.3, "median_ms": 0.25, "p95_ms": 0.4}
    fake_binary(tmp_path, [figures], monkeypatch)
    result = bench_util.run_cpp_bench("pkg", "bench_fake", "fake", "what it measures", 0.2, args=["7"])
    assert (tmp_path / "args").read_text().split() == ["7"]
    assert list(result) == ["benchmark", "what", "goal_ms", "meets_goal", *figures, "machine"]
    assert result["benchmark"] == "fake" and result["what"] == "what it measures" and result["goal_ms"] == 0.2
    assert result["meets_goal"] is False  # 0.25 > 0.2
    assert {k: result[k] for k in figures} == figures
    assert set(result["machine"]) == {"nproc", "cpu", "loadavg_1min"}
    assert json.loads((tmp_path / "results" / "fake.json").read_text()) == result
    assert bench_util.run_cpp_bench("pkg", "bench_fake", "fake", "w", 0.25)["meets_goal"] is True


def test_configurations_each_get_their_goal(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    configs = [{"config": "a", "total_ms": {"median": 1.5}}, {"config": "b", "total_ms": {"median": 2.5}}]
    fake_binary(tmp_path, configs, monkeypatch)
    result = bench_util.run_cpp_bench("pkg", "bench_fake", "fake", "w", 2.0,
                                      median_ms=lambda c: c["total_ms"]["median"], configurations=True)
    assert [c["config"] for c in result["configs"]] == ["a", "b"]
    assert [c["meets_goal"] for c in result["configs"]] == [True, False]
    assert result["meets_goal"] is False
    assert json.loads((tmp_path / "results" / "fake.json").read_text()) == result


def test_several_objects_without_configurations_is_an_error(tmp_path: Path,
                                                            monkeypatch: pytest.MonkeyPatch) -> None:
    fake_binary(tmp_path, [{"median_ms": 1.0}, {"median_ms": 2.0}], monkeypatch)
    with pytest.raises(SystemExit, match="printed 2 JSON objects, expected 1"):
        bench_util.run_cpp_bench("pkg", "bench_fake", "fake", "w", 2.0)
    assert not (tmp_path / "results" / "fake.json").exists()


def test_process_cpu_seconds_matches_the_kernel_count_of_this_process() -> None:
    import os
    import time

    deadline = time.process_time() + 0.2
    while time.process_time() < deadline:   # burn some CPU so the figure is not ~0
        pass
    t = os.times()
    measured = bench_util.process_cpu_seconds(os.getpid())
    assert abs(measured - (t.user + t.system)) < 0.05
    assert bench_util.process_cpu_seconds(2**22 + 12345) == 0.0   # no such process
