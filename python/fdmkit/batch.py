"""Batch runs: N aircraft of one scenario on the C++ thread pool, results shaped (N, T, C)."""
from dataclasses import dataclass

import numpy as np


@dataclass
class BatchResult:
    """The arrays of fdmkit.simulate_batch.

    data: (N, T, C) channel values, NaN after a run stopped; time_s: (T,); channels: C names;
    final_states: (N, Aircraft.state_size); status: (N,) StepStatus codes (0 ok, 1 non-finite, 2 below the stop
    altitude); steps: (N,) steps taken; dt_s: the step.
    """
    data: np.ndarray
    time_s: np.ndarray
    channels: list
    final_states: np.ndarray
    status: np.ndarray
    steps: np.ndarray
    dt_s: float

    def index(self, name):
        """The column of a channel in data[..., c]."""
        try:
            return self.channels.index(name)
        except ValueError:
            raise KeyError(f"channel '{name}' not recorded; recorded: {', '.join(self.channels)}") from None

    def channel(self, name):
        """(N, T) history of one channel."""
        return self.data[:, :, self.index(name)]

    @property
    def stopped(self):
        """(N,) True where a run ended before its last step."""
        return self.status != 0

    def __len__(self):
        return self.data.shape[0]


def simulate_batch(scenario, initial_states=None, controls=None, **options):
    from . import native
    from . import _keywords
    # A misspelt keyword is named, with the nearest one, instead of pybind11's signature dump.
    known = [k for k in _keywords.signature_keywords(native().simulate_batch)
             if k not in ("scenario", "initial_states", "controls")]
    _keywords.check_known("simulate_batch", options, known, {})
    return BatchResult(**native().simulate_batch(scenario, initial_states, controls, **options))


def _document():
    # The docstring is written once, in the binding code.
    try:
        from . import native
        doc = native().simulate_batch.__doc__ or ""
    except ImportError:
        return
    simulate_batch.__doc__ = (doc.replace("Returns a dict:", "Returns a BatchResult with the fields:")
                              + "\n\nKeyword options as listed in the signature above.")


_document()
