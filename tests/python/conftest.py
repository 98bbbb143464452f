import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("ODYN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
MODELS = SOURCE / "models"


@pytest.fixture
def models():
    return MODELS


@pytest.fixture
def cli():
    path = os.environ.get("ODYN_CLI")
    if not path:
        pytest.skip("ODYN_CLI (the odyn command line) is not given")
    return path
