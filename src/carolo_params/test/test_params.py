"""The Python parameter policy: defaults when unset, errors naming parameter, value and range."""
import dataclasses
import math

import pytest

import carolo_params as cp


def getter(values: dict):
    return lambda name, default: values.get(name, default)


def test_unset_takes_the_default():
    assert cp.number(getter({}), "rate", 10.0, 0.0, 100.0) == 10.0
    assert cp.boolean(getter({}), "flag", True) is True
    assert cp.string(getter({}), "frame", "odom") == "odom"


@pytest.mark.parametrize("value, fragment", [
    (-1.0, "'rate' = -1.0 is outside [0, 100]"),
    (1e9, "is outside [0, 100]"),
    (math.nan, "must be finite"),
    ("fast", "must be a number"),
    (True, "must be a number"),
])
def test_bad_numbers_name_parameter_value_and_range(value, fragment):
    with pytest.raises(cp.ParameterError, match=fragment.replace("[", r"\[").replace("]", r"\]")):
        cp.number(getter({"rate": value}), "rate", 10.0, 0.0, 100.0)


def test_strict_lower_bound_and_infinity():
    with pytest.raises(cp.ParameterError, match="> 0"):
        cp.number(getter({"dt": 0.0}), "dt", 0.1, 0.0, strict_low=True)
    assert cp.number(getter({"limit": math.inf}), "limit", 1.0, 0.0) == math.inf
    with pytest.raises(cp.ParameterError, match="finite"):
        cp.number(getter({"limit": math.inf}), "limit", 1.0, 0.0, 10.0)


def test_integers_lists_and_choices():
    assert cp.integer(getter({"n": 4.0}), "n", 1, 1, 10) == 4
    with pytest.raises(cp.ParameterError, match="integer"):
        cp.integer(getter({"n": 2.5}), "n", 1, 1, 10)
    assert cp.number_list(getter({"g": [0.1, 2]}), "g", [], length=2, low=0.0) == [0.1, 2.0]
    with pytest.raises(cp.ParameterError, match=r"'g\[1\]' = -2"):
        cp.number_list(getter({"g": [0.1, -2]}), "g", [], length=2, low=0.0)
    with pytest.raises(cp.ParameterError, match="2 entries"):
        cp.number_list(getter({"g": [0.1]}), "g", [], length=2)
    with pytest.raises(cp.ParameterError, match="not one of"):
        cp.string(getter({"mode": "x"}), "mode", "a", choices=["a", "b"])
    with pytest.raises(cp.ParameterError, match="true or false"):
        cp.boolean(getter({"flag": 1}), "flag", False)


def test_reconfigure_rejects_a_bad_request_and_keeps_the_old_values():
    from carolo_params.ros import checked

    applied = []

    def validate(config: dict) -> float:
        return cp.number(lambda n, d: config.get(n, d), "gain", 1.0, 0.0, 5.0)

    callback = checked(validate, applied.append)
    good, bad = {"gain": 2.0}, {"gain": 9.0}
    assert callback(good, 0) is good and applied == [2.0]
    assert callback(bad, 0) is good and applied == [2.0]   # rejected: the server gets the old values
    assert callback({"gain": 3.0}, 0) == {"gain": 3.0} and applied == [2.0, 3.0]


def test_reconfigure_values_take_type_default_and_range_from_the_cfg_module():
    from types import SimpleNamespace

    cfg = SimpleNamespace(type={"gain": "double", "n": "int", "on": "bool", "frame": "str"},
                          defaults={"gain": 1.0, "n": 3, "on": True, "frame": "odom"},
                          min={"gain": 0.0, "n": 1, "on": False, "frame": ""},
                          max={"gain": 5.0, "n": 9, "on": True, "frame": ""})
    assert cp.reconfigure_values(getter({}), cfg) == {"gain": 1.0, "n": 3, "on": True, "frame": "odom"}
    assert cp.reconfigure_values(getter({"n": 7}), cfg)["n"] == 7
    with pytest.raises(cp.ParameterError, match=r"'gain' = 6.0 is outside \[0, 5\]"):
        cp.reconfigure_values(getter({"gain": 6.0}), cfg)
    with pytest.raises(cp.ParameterError, match="'n' must be an integer"):
        cp.reconfigure_values(getter({"n": 2.5}), cfg)


@dataclasses.dataclass(frozen=True)
class _Settings:
    frame: str = "odom"
    rate: float = dataclasses.field(default=10.0, metadata=cp.limits(0.0, 100.0, strict_low=True))
    count: int = dataclasses.field(default=3, metadata=cp.limits(1, 9))
    verbose: bool = False
    gain: float = 1.0  # no limits: any finite number


def test_settings_dataclass_reads_each_field_with_its_default_and_limits():
    assert cp.read_settings(getter({}), _Settings) == _Settings()
    read = cp.read_settings(getter({"frame": "map", "rate": 5, "count": 4.0, "verbose": True, "gain": -7.0}),
                            _Settings)
    assert read == _Settings("map", 5.0, 4, True, -7.0)
    with pytest.raises(cp.ParameterError, match=r"'rate' = 0 is outside \(0, 100\]"):
        cp.read_settings(getter({"rate": 0}), _Settings)
    with pytest.raises(cp.ParameterError, match="'count' = 10 is outside"):
        cp.read_settings(getter({"count": 10}), _Settings)
    with pytest.raises(cp.ParameterError, match="'frame' must be a string"):  # declaration order: frame first
        cp.read_settings(getter({"frame": 1, "count": 10}), _Settings)
