"""``run_node``: the one ``main()`` of every SESN node process.

Spins the node until Ctrl-C, SIGTERM or an external shutdown (exit 0). A bad parameter of any
kind (a value our checks refuse, an int given for a float, text for an int, an override rule or
params file that rcl cannot parse) prints one line naming it and exits 2, never a traceback.
SIGUSR1 prints where every thread of the node is (``faulthandler``) and the node goes on: the
bring-up sends it to a node that ignored SIGINT, so its log says where it hung.

Teardown has a deadline. Once the node's exit work (``on_exit``: a summary, closing a bag) is
done, the middleware's teardown (``destroy_node``, shutdown, interpreter exit) gets
``TEARDOWN_DEADLINE_S``; past it the node's stacks are written and it ends itself by SIGALRM
(``exit_status.TEARDOWN_EXPIRED``), which the bring-up counts as stopped, for nothing is lost.
Fast DDS now and then hangs in a node's destruction, inside C++ where the GIL may be held and no
Python timer could run: ``alarm`` and ``faulthandler`` act from C.
"""

from __future__ import annotations

import faulthandler
import os
import re
import signal
import sys
import tempfile
from collections.abc import Callable
from typing import Any

import rclpy
from rclpy.exceptions import InvalidParameterTypeException, ParameterException
from rclpy.executors import ExternalShutdownException

from sesn_bringup.exit_status import BAD_PARAMETER_EXIT

TEARDOWN_DEADLINE_S = 5

_WRONG_TYPE = re.compile(r"Trying to set parameter '(?P<name>[^']*)' to '(?P<value>.*)' of type "
                         r"'(?P<given>\w+)', expecting type '(?:Type\.)?(?P<expected>\w+)'", re.S)
_RCL_DETAIL = re.compile(r", at /\S+:\d+")


def parameter_problem(node_name: str, exc: BaseException) -> str:
    """One line for a parameter error raised while a node was being constructed."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    wrong = _WRONG_TYPE.search(str(exc)) if isinstance(exc, InvalidParameterTypeException) \
        else None
    if wrong is not None:
        name, value, given, expected = wrong.group("name", "value", "given", "expected")
        text = f"'{name}' must be of type {expected}, got {value!r} ({given})"
        if given.startswith("INTEGER") and expected.startswith("DOUBLE"):
            text += ": write floats with a decimal point, e.g. 2.0"
        return f"{node_name}: bad parameter {text}"
    if text.startswith(f"{node_name}:"):
        return text
    return f"{node_name}: bad parameter: {text}"


def _is_startup_problem(exc: BaseException) -> bool:
    """Errors a node raises on purpose while it checks its configuration (ours say what is
    wrong: a bag directory that exists, a scenario that does not); others keep their
    traceback, for they are bugs."""
    if isinstance(exc, ValueError | TypeError | ParameterException):
        return True
    return type(exc).__module__.split(".")[0] in ("sesn", "sesn_bringup", "sesn_sim",
                                                  "sesn_policy", "sesn_curriculum")


def _init_rclpy(name: str, args: list[str] | None) -> None:
    """``rclpy.init``; a command line rcl cannot parse is one line and exit 2.

    rcl prints its own "Failed to parse global arguments" line before it raises: its stderr
    is held back during init and passed on only when init succeeds.
    """
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as held:
        os.dup2(held.fileno(), 2)
        try:
            rclpy.init(args=args)
        except Exception as exc:  # rclpy's RCLError: bad override rule, params file, remap
            os.dup2(saved, 2)
            os.close(saved)
            message = str(exc).removeprefix("failed to initialize rcl: ")
            message = _RCL_DETAIL.sub("", message).split(". Error: ")
            line = message[0] + (f" ({message[1].rstrip('.')})" if len(message) > 1 else "")
            print(f"{name}: bad arguments: {' '.join(line.split())}", file=sys.stderr)
            sys.exit(BAD_PARAMETER_EXIT)
        os.dup2(saved, 2)
        os.close(saved)
        held.seek(0)
        passed_on = held.read()
    if passed_on:
        out = getattr(sys.stderr, "buffer", None)
        if out is not None:
            out.write(passed_on)
        else:
            sys.stderr.write(passed_on.decode(errors="replace"))
        sys.stderr.flush()


def _arm_teardown_deadline() -> None:
    # chain=True: after the dump the default action of SIGALRM (end the process) follows
    faulthandler.register(signal.SIGALRM, all_threads=True, chain=True)
    signal.alarm(TEARDOWN_DEADLINE_S)


def run_node(name: str, factory: Callable[[], Any], args: list[str] | None = None,
             on_exit: Callable[[Any], None] | None = None) -> None:
    """Create the node with ``factory()`` and spin it; ``on_exit(node)`` runs before it is
    destroyed (a summary line, closing a bag). Exits 2 on a bad parameter."""
    _init_rclpy(name, args)
    faulthandler.register(signal.SIGUSR1)  # written from C: works while Python is stuck
    node = None
    status = 0
    try:
        node = factory()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except Exception as exc:
        if node is None and _is_startup_problem(exc):
            print(parameter_problem(name, exc), file=sys.stderr)
            status = BAD_PARAMETER_EXIT
        # a SIGINT that lands inside a message take or a callback surfaces as whatever that
        # call raises (a pybind11 RuntimeError, an InvalidHandle); rclpy's handler has shut the
        # context down by then, so it is the same clean stop: say what, in one line
        elif rclpy.ok():
            raise
        else:
            print(f"{name}: stopped during a callback ({type(exc).__name__}: {exc})",
                  file=sys.stderr)
    finally:
        if node is not None:
            if on_exit is not None:
                on_exit(node)
            _arm_teardown_deadline()
            node.destroy_node()
        rclpy.try_shutdown()
    if status:
        sys.exit(status)
