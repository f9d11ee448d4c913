"""c30lab's Python side: C30 number formats, the SCARA mailbox protocol, traces
(candump CAN FD logs + JSON sidecar, docs/traces.md) read into numpy, and, once
built with `pip install .` (docs/python.md), the emulated C30 (`c30lab.Machine`,
from the compiled `c30lab._emu`), the experiment runner (`c30lab.lab`) and the
python-can bridge (`c30lab.bridge`)."""
import pkgutil

# The compiled _emu lives in the installed package; a source checkout on
# sys.path (host/python) still finds it there.
__path__ = pkgutil.extend_path(__path__, __name__)

__all__ = ["c30float", "protocol", "trace", "read_trace", "Trace", "TraceError", "Machine", "run_experiment",
           "have_emulator"]

from .trace import Trace, TraceError, read_trace  # noqa: E402


def have_emulator():
    """True when the compiled c30lab._emu can be imported (pip install . done)."""
    try:
        from . import _emu  # noqa: F401
    except ImportError:
        return False
    return True


def __getattr__(name):
    if name == "Machine":
        from ._emu import Machine
        return Machine
    if name == "run_experiment":
        from .lab import run_experiment
        return run_experiment
    raise AttributeError(f"module 'c30lab' has no attribute {name!r}")
