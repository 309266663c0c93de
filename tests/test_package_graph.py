"""The package graph is true: package.xml states every dependency the code has, and has no cycle.

Reads every `src/*/package.xml` and what each package's files use of another workspace or ROS
package: Python imports (ast), C++ includes, and in launch/test files `pkg="..."` and `$(find ...)`.
Run-time files (src/, include/, nodes/, scripts/, launch/, cfg/) need a build or run dependency; test
and benchmark files (test/, bench/) may use a test_depend. The dependency graph, with test_depends
(catkin orders packages by them), must be acyclic.

One kind of use is a resource, not a dependency: a node package's tests may load the deployed
configuration `$(find carolo_bringup)/config/...` (the single source of the stack's configuration).
carolo_bringup depends on every node package, so declaring it would close a cycle.
"""
from __future__ import annotations

import ast
import re
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from ws_testing import WS

SRC = WS / "src"
RUN_DIRS = ("src", "include", "nodes", "scripts", "launch", "cfg")
TEST_DIRS = ("test", "bench")
CONFIG_RESOURCE = re.compile(r"\$\(find carolo_bringup\)/config/")
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([A-Za-z0-9_]+)/', re.M)
LAUNCH_PKG = re.compile(r'\bpkg="([A-Za-z0-9_]+)"')
LAUNCH_FIND = re.compile(r"\$\(find ([A-Za-z0-9_]+)\)")
XML_COMMENT = re.compile(r"<!--.*?-->", re.S)


@dataclass
class Package:
    name: str
    path: Path
    run: set[str] = field(default_factory=set)       # depend, build_depend, exec_depend, build_export_depend
    build: set[str] = field(default_factory=set)     # depend, build_depend
    test: set[str] = field(default_factory=set)      # test_depend


def load_packages() -> dict[str, Package]:
    from catkin_pkg.package import parse_package

    packages = {}
    for xml in sorted(SRC.glob("*/package.xml")):
        p = parse_package(xml)
        pkg = Package(p.name, xml.parent)
        pkg.build = {d.name for d in p.build_depends + p.buildtool_depends}
        pkg.run = pkg.build | {d.name for d in p.exec_depends + p.build_export_depends}
        pkg.test = {d.name for d in p.test_depends}
        packages[p.name] = pkg
    return packages


def ros_packages() -> set[str]:
    import rospkg

    return set(rospkg.RosPack().list())


def is_python(path: Path) -> bool:
    if path.suffix == ".py":
        return True
    if path.suffix or not path.is_file():
        return False
    with path.open("rb") as f:
        first = f.readline()
    return first.startswith(b"#!") and b"python" in first


def python_imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def uses_of(path: Path) -> set[str]:
    """Names of packages a file uses (not yet filtered to known packages)."""
    if path.suffix in (".h", ".hpp", ".cpp", ".cc"):
        return set(INCLUDE.findall(path.read_text()))
    if path.suffix in (".launch", ".test", ".xml") and path.name != "package.xml":
        text = XML_COMMENT.sub("", path.read_text())
        if path.suffix == ".test":
            text = CONFIG_RESOURCE.sub("", text)
        return set(LAUNCH_PKG.findall(text)) | set(LAUNCH_FIND.findall(text))
    if path.suffix == ".cfg" or is_python(path):
        return python_imports(path)
    return set()


def files_of(pkg: Package, dirs: tuple[str, ...]) -> list[Path]:
    return [f for d in dirs for f in sorted((pkg.path / d).rglob("*")) if f.is_file()]


@pytest.fixture(scope="module")
def packages() -> dict[str, Package]:
    return load_packages()


def test_the_workspace_has_packages(packages: dict[str, Package]) -> None:
    assert {"carolo_course", "carolo_testing", "carolo_params", "carolo_bringup", "carolo_sim"} <= set(packages)


def shown(path: Path) -> str:
    return str(path.relative_to(WS)) if path.is_relative_to(WS) else str(path)


def undeclared(packages: dict[str, Package], known: set[str]) -> list[str]:
    problems = []
    for pkg in packages.values():
        for dirs, allowed, kind in ((RUN_DIRS, pkg.run, "depend/exec_depend"),
                                    (TEST_DIRS, pkg.run | pkg.test, "test_depend")):
            for f in files_of(pkg, dirs):
                for used in sorted(uses_of(f) & known - allowed - {pkg.name}):
                    problems.append(f"{shown(f)} uses '{used}': not declared as {kind} "
                                    f"in src/{pkg.path.name}/package.xml")
    return problems


def test_every_use_of_a_package_is_declared(packages: dict[str, Package]) -> None:
    problems = undeclared(packages, set(packages) | ros_packages())
    assert not problems, "\n".join(problems)


def find_cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """A cycle as a list of names (first == last), or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state and (cycle := visit(nxt)):
                return cycle
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(edges):
        if node not in state and (cycle := visit(node)):
            return cycle
    return None


def test_cycle_finder_on_known_graphs() -> None:
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"a"}}) == ["a", "a"]


def test_no_dependency_cycle(packages: dict[str, Package]) -> None:
    edges = {p.name: (p.run | p.test) & set(packages) for p in packages.values()}
    cycle = find_cycle(edges)
    assert cycle is None, "dependency cycle: " + " -> ".join(cycle or [])


def test_an_undeclared_import_is_found(tmp_path: Path) -> None:
    """The checker itself: a node importing a package its package.xml does not name is reported."""
    (tmp_path / "nodes").mkdir()
    (tmp_path / "nodes" / "node").write_text("#!/usr/bin/env python3\nimport carolo_sim.world\nimport os\n")
    (tmp_path / "test").mkdir()
    (tmp_path / "test" / "x.test").write_text('<launch><node pkg="carolo_eval" type="t"/>'
                                             '<rosparam file="$(find carolo_bringup)/config/a.yaml"/></launch>')
    (tmp_path / "launch").mkdir()
    (tmp_path / "launch" / "a.launch").write_text('<launch><!-- e.g. $(find carolo_sim)/x --></launch>')
    fake = {"fake": Package("fake", tmp_path, run={"rospy"}, test={"rostest"})}
    problems = undeclared(fake, {"carolo_sim", "carolo_eval", "carolo_bringup", "rospy", "rostest"})
    assert len(problems) == 2 and "'carolo_sim'" in problems[0] and "'carolo_eval'" in problems[1], problems


ROBOT_SIDE = ("carolo_localization", "carolo_filters", "road_detection", "markfreespace", "posefinder",
              "carolo_costmap", "dynamic_cost_layer", "carolo_nav_core", "carolo_global_planner",
              "carolo_teb_planner", "carolo_navigation", "carolo_slam", "carolo_params", "carolo_msgs",
              "carolo_description")
DESK_SIDE = {"carolo_sim", "carolo_eval", "carolo_testing", "carolo_bringup"}


def run_closure(packages: dict[str, Package], name: str) -> set[str]:
    seen, todo = set(), [name]
    while todo:
        for dep in packages[todo.pop()].run & set(packages):
            if dep not in seen:
                seen.add(dep)
                todo.append(dep)
    return seen


@pytest.mark.parametrize("name", ROBOT_SIDE)
def test_robot_side_packages_run_without_the_simulator_or_the_evaluation(packages: dict[str, Package],
                                                                         name: str) -> None:
    """What runs on the vehicle needs neither the simulator nor the evaluation nor the test support."""
    assert name in packages
    assert not run_closure(packages, name) & DESK_SIDE, f"{name} depends on {run_closure(packages, name) & DESK_SIDE}"
