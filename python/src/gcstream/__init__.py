"""gcstream from Python: snapshots, runs and suites, the stream analysis, population
fits and classify, the host galaxy (docs/python.md).

The numbers are those of the gcstream CLI: the same C++ libraries, linked into the
extension gcstream._gcstream. Errors of the engine arrive as Python exceptions
(ValueError for bad arguments, RuntimeError otherwise) with the C++ message.
"""
from ._snapshot import FAMILIES, Family, Snapshot, read_snapshot
from ._analysis import analyze
from ._population import classify, population
from ._run import Run, Suite
from ._host import HostGalaxy
from ._frames import galactocentric_frame, stream_frame
from ._config import Config, run

__version__ = "0.1.0"

__all__ = ["Config", "FAMILIES", "Family", "HostGalaxy", "Run", "Snapshot", "Suite", "analyze", "classify",
           "galactocentric_frame", "population", "read_snapshot", "run", "stream_frame"]
