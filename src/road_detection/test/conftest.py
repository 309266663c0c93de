"""Synthetic camera frames of the shipped courses (the simulator's Python renderer at known poses)."""
import pytest
from carolo_sim.synthetic import SyntheticCamera


@pytest.fixture(scope="session")
def cam_default() -> SyntheticCamera:
    return SyntheticCamera("default", noise=True, seed=3)


@pytest.fixture(scope="session")
def cam_clean() -> SyntheticCamera:
    return SyntheticCamera("default", noise=False)


@pytest.fixture(scope="session")
def cam_obstacles_left() -> SyntheticCamera:
    return SyntheticCamera("obstacles_left", noise=True, seed=5)
