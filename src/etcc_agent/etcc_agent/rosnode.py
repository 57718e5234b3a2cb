"""`run_node`: the one `main` of every etcc node (init, build, spin, clean exit codes).

Exit codes: 0 on a normal stop (Ctrl-C, shutdown, the node's own end), 2 with ONE line on stderr
when ROS cannot start (malformed --params-file or --ros-args) or the node refuses its parameters
or files (the `errors` given, plus rclpy's ParameterException). `cleanup(node)` runs before the
node is destroyed whatever happened (the agent sends zero velocity there); its own failure is
ignored so that shutdown always completes.
"""
from __future__ import annotations

import sys
from typing import Callable

import rclpy
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException


def one_line(e: BaseException) -> str:
    return " ".join(str(e).split())


def run_node(prog: str, make: Callable[[], object], errors: tuple = (ValueError,),
             spin: Callable[[object], int | None] | None = None,
             cleanup: Callable[[object], None] | None = None, argv=None) -> int:
    try:
        rclpy.init(args=argv if argv is not None else sys.argv)
    except Exception as e:  # an unreadable or malformed --params-file, bad --ros-args
        print(f"{prog}: cannot start ROS: {one_line(e)}", file=sys.stderr)
        return 2
    node = None
    try:
        node = make()
        if spin is None:
            rclpy.spin(node)
            return 0
        return int(spin(node) or 0)
    except (KeyboardInterrupt, ExternalShutdownException):
        return 0
    except (*errors, ParameterException) as e:
        print(f"{prog}: {one_line(e)}", file=sys.stderr)
        return 2
    finally:
        if node is not None:
            if cleanup is not None:
                try:
                    cleanup(node)
                except Exception:
                    pass
            node.destroy_node()
        rclpy.try_shutdown()
