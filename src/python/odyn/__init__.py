"""odyn: full-vehicle multibody and powertrain dynamics from Python.

    import odyn
    model = odyn.load("models/cvt_powertrain.yaml", overrides={"clutch.mu": 0.08})
    result = model.run(t_end=10, output_interval=0.01, channels=["vehicle.speed_kmh"])
    result.time, result["vehicle.speed_kmh"], result.summary, result.to_pandas()

Parameter studies over many runs, on Dask: odyn.study (see odyn.studies and
docs/python.md).
"""
from . import _odyn
from ._odyn import AnalysisError, Error, InputError, ModelError, OutputError
from .model import Model, Result, Simulator, load
from .studies import grid, latin_hypercube, maximum, minimum, final, study, time_to_reach, value_at

__version__ = _odyn.__version__
__all__ = [
    "AnalysisError", "Error", "InputError", "ModelError", "OutputError",
    "Model", "Result", "Simulator", "load",
    "study", "grid", "latin_hypercube", "value_at", "maximum", "minimum", "final", "time_to_reach",
]
