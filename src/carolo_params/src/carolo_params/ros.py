"""ROS glue of the parameter policy: the private-parameter getter, the start-up exit, a node's
start-up (`run_node`) and the dynamic_reconfigure guard that rejects a bad value and keeps the old
configuration."""
from __future__ import annotations

import sys
from collections.abc import Callable
from typing import Any, NoReturn, TypeVar

import rospy

from carolo_params import Getter, ParameterError

Config = TypeVar("Config")
Startup = TypeVar("Startup")


def private_getter() -> Getter:
    """get(name, default) over the node's private namespace, reporting the full name on error."""
    def get(name: str, default: Any) -> Any:
        return rospy.get_param("~" + name, default)
    return get


def exit_on_error(error: ParameterError) -> NoReturn:
    """Stops the node at start-up: the error names the parameter (with the node's namespace)."""
    rospy.logfatal(f"{rospy.get_name()}: {error}; not starting")
    sys.exit(2)


def run_node(name: str, read: Callable[[Getter], Startup], build: Callable[[Startup], object]) -> None:
    """A Python node's main: init the node `name`, read its parameters from the private namespace
    (stopping with `exit_on_error` on a bad one), build the node from them and spin."""
    rospy.init_node(name)
    try:
        settings = read(private_getter())
    except ParameterError as error:
        exit_on_error(error)
    build(settings)  # rospy's subscribers, timers and servers keep the node's callbacks alive
    rospy.spin()


def checked(validate: Callable[[Any], Any], apply: Callable[[Any], None]) -> Callable[[Any, int], Any]:
    """A dynamic_reconfigure callback: `validate(config)` builds the new settings or raises
    ParameterError; a bad request is rejected (warning naming the parameter, the old values are
    returned to the server and stay in force)."""
    state: dict[str, Any] = {"last": None}

    def callback(config: Any, level: int) -> Any:
        try:
            settings = validate(config)
        except ParameterError as e:
            rospy.logwarn(f"{rospy.get_name()}: reconfigure rejected: {e}; keeping the old values")
            return state["last"] if state["last"] is not None else config
        apply(settings)
        state["last"] = config
        return config

    return callback
