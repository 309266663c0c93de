import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
SIM = Path(__file__).resolve().parents[2] / "carolo_sim" / "src"
for p in (SRC, SIM):
    if str(p) not in sys.path:
        sys.path.insert(0, str(p))

from road_detection.synthetic import SyntheticCamera  # noqa: E402


@pytest.fixture(scope="session")
def cam_default() -> SyntheticCamera:
    return SyntheticCamera("default", noise=True, seed=3)


@pytest.fixture(scope="session")
def cam_clean() -> SyntheticCamera:
    return SyntheticCamera("default", noise=False)


@pytest.fixture(scope="session")
def cam_obstacles_left() -> SyntheticCamera:
    return SyntheticCamera("obstacles_left", noise=True, seed=5)
