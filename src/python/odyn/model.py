"""Models, runs, results and the stepping interface."""
from __future__ import annotations

import os
from typing import Iterable, Mapping, Optional

import numpy as np

from . import _odyn


def _override_text(key: str, value) -> str:
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, (int, float, np.floating, np.integer)):
        text = repr(float(value)) if isinstance(value, (float, np.floating)) else str(int(value))
    elif isinstance(value, (list, tuple)):
        text = "[" + ", ".join(_override_text("x", v).split("=", 1)[1] for v in value) + "]"
    else:
        text = str(value)
    return f"{key}={text}"


def load(path: str | os.PathLike, overrides: Optional[Mapping[str, object]] = None) -> "Model":
    """Reads a model file (YAML, docs/model-format.md).

    overrides: {"element.key": value} applied before the file is read, as `odyn run --set`
    (numbers, booleans, strings, lists of numbers). Raises odyn.InputError with the file,
    line and column of anything malformed.
    """
    path = os.fspath(path)
    texts = [_override_text(k, v) for k, v in (overrides or {}).items()]
    return Model(_odyn.load(path, texts), path, dict(overrides or {}))


class Result:
    """A run's results: time and every chosen channel as NumPy arrays, and the run summary.

    result["engine.speed_rpm"] is a view into one buffer (no copy); result.values is that
    buffer (rows x channels); result.summary says whether the run completed and why not.
    """

    def __init__(self, raw: dict):
        self.values: np.ndarray = raw["values"]
        self.channels: list[str] = list(raw["channels"])
        self.units: dict[str, str] = dict(zip(raw["channels"], raw["units"]))
        self.summary: dict = raw["summary"]
        self._index = {name: k for k, name in enumerate(self.channels)}

    @property
    def completed(self) -> bool:
        return bool(self.summary["completed"])

    @property
    def time(self) -> np.ndarray:
        if "time" not in self._index:
            raise KeyError("the run did not record 'time'")
        return self[("time")]

    def __getitem__(self, channel: str) -> np.ndarray:
        try:
            return self.values[:, self._index[channel]]
        except KeyError:
            raise KeyError(f"no channel '{channel}' in this result (it has {len(self.channels)})") from None

    def __contains__(self, channel: str) -> bool:
        return channel in self._index

    def to_pandas(self):
        """The result as a pandas DataFrame indexed by time (pandas must be installed)."""
        import pandas as pd

        frame = pd.DataFrame(self.values, columns=self.channels)
        return frame.set_index("time") if "time" in self._index else frame

    def __repr__(self) -> str:
        return (f"<odyn.Result {self.values.shape[0]} rows x {len(self.channels)} channels, "
                f"{'completed' if self.completed else 'FAILED: ' + self.summary['message']}>")


class Simulator:
    """Steps a model: named inputs held over each step, named outputs, snapshots.

    Inputs are the model file's ({input: name}); outputs are the result channels. A model's
    inputs are shared by all its simulators: step one model from one simulator at a time.
    """

    def __init__(self, model: "Model", **options):
        self._sim = _odyn.Simulator(model._raw, options)

    time = property(lambda self: self._sim.time)
    input_names = property(lambda self: list(self._sim.input_names))
    output_names = property(lambda self: list(self._sim.output_names))

    def set_input(self, name: str, value: float) -> None:
        self._sim.set_input(name, value)

    def input(self, name: str) -> float:
        return self._sim.input(name)

    def output(self, name: str) -> float:
        return self._sim.output(name)

    def outputs(self, names: Iterable[str]) -> dict:
        return {n: self._sim.output(n) for n in names}

    def step(self, h: float) -> None:
        """Advances by h seconds; raises odyn.AnalysisError when the step fails."""
        self._sim.step(h)

    def save(self):
        return self._sim.save()

    def restore(self, snapshot) -> None:
        self._sim.restore(snapshot)

    def reset(self) -> None:
        self._sim.reset()

    @property
    def statistics(self) -> dict:
        return self._sim.statistics


class Model:
    """A loaded model. Build one with odyn.load."""

    def __init__(self, raw, path: str, overrides: dict):
        self._raw = raw
        self.path = path
        self.overrides = overrides

    @property
    def name(self) -> str:
        return self._raw.name

    @property
    def inputs(self) -> dict:
        """The model's inputs and their initial values."""
        return dict(self._raw.inputs)

    @property
    def channels(self) -> dict:
        """Every result channel and its unit, in output order."""
        return dict(_odyn.channels(self._raw))

    def parameters(self) -> list:
        """The numeric parameters --set / overrides can change: (element, key, value)."""
        texts = [_override_text(k, v) for k, v in self.overrides.items()]
        return [tuple(p) for p in _odyn.parameters(self.path, texts)]

    def check(self) -> dict:
        """Assembles the model and analyses its degrees of freedom (odyn check as data)."""
        return _odyn.check(self._raw)

    def info(self) -> dict:
        """Elements, states and the file's simulation settings (odyn info as data)."""
        return _odyn.info(self._raw)

    def run(self, integrator: Optional[str] = None, t_end: Optional[float] = None,
            output_interval: Optional[float] = None, rtol: Optional[float] = None,
            atol: Optional[float] = None, channels: Optional[Iterable[str]] = None,
            settle: Optional[bool] = None, initial_speed: Optional[float] = None,
            max_step: Optional[float] = None, max_wall_time: Optional[float] = None,
            fixed_step: Optional[float] = None) -> Result:
        """Runs the model as `odyn run` does; None takes the model file's setting.

        integrator: "pece", "ida", "ida-dense" or "fixed". channels: the channels to record
        (all when None; "time" is always first). A run that fails returns the rows up to the
        failure with result.summary["completed"] False and the reason in ["message"]; bad
        data (a non-finite value an element produced) raises odyn.AnalysisError.
        """
        picked = None
        if channels is not None:
            picked = ["time"] + [c for c in channels if c != "time"]
        options = dict(integrator=integrator, t_end=t_end, output_interval=output_interval, rtol=rtol,
                       atol=atol, channels=picked, settle=settle, initial_speed=initial_speed,
                       max_step=max_step, max_wall_time=max_wall_time, fixed_step=fixed_step)
        return Result(_odyn.run(self._raw, {k: v for k, v in options.items() if v is not None}))

    def simulator(self, **options) -> Simulator:
        """A stepping interface (integrator, rtol, atol, fixed_step, settle, initial_speed,
        inputs={name: value} at the start)."""
        return Simulator(self, **options)

    def linearize(self, at: Optional[Simulator] = None, settle: Optional[bool] = None,
                  initial_speed: Optional[float] = None, inputs: Optional[Iterable[str]] = None,
                  outputs: Optional[Iterable[str]] = None, step: Optional[float] = None) -> dict:
        """A, B, C, D in the independent coordinates and the modes (docs/linear.md), at the
        start (settled, rolling as asked) or at a simulator's current state."""
        options = dict(settle=settle, initial_speed=initial_speed, step=step,
                       inputs=list(inputs) if inputs is not None else None,
                       outputs=list(outputs) if outputs is not None else None)
        return _odyn.linearize(self._raw, at._sim if at is not None else None,
                               {k: v for k, v in options.items() if v is not None})

    def __repr__(self) -> str:
        return f"<odyn.Model '{self.name}' from {self.path}>"
