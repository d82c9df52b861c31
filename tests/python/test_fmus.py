"""Every packed FMU passes FMPy's validation and runs its default experiment in FMPy."""
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import expected_fmus, fmu_path

NAMES = expected_fmus()


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_validate_reports_no_problem(name):
    problems = validate_fmu(str(fmu_path(name)))
    assert problems == [], problems


@pytest.mark.parametrize("name", NAMES)
def test_fmu_layout(name):
    path = fmu_path(name)
    md = read_model_description(str(path))
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
    assert "modelDescription.xml" in names
    assert f"binaries/linux64/{md.coSimulation.modelIdentifier}.so" in names
    assert "documentation/index.html" in names
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate


@pytest.mark.parametrize("name", NAMES)
def test_simulate_fmu_runs_the_default_experiment(name):
    result = simulate_fmu(str(fmu_path(name)))
    assert len(result) > 1
    for col in result.dtype.names:
        values = result[col]
        if values.dtype.kind == "f":
            assert np.all(np.isfinite(values)), f"{name}.{col} is not finite"


def test_fixture_integrates_its_input_in_fmpy():
    # u = 1 held: x(t) = t, y = k·u = 2, n_steps counts the communication steps.
    signals = np.array([(0.0, 1.0), (1.0, 1.0)], dtype=[("time", np.float64), ("u", np.float64)])
    result = simulate_fmu(str(fmu_path("fixture")), input=signals, output_interval=0.1,
                          output=["x", "y", "n_steps"])
    assert result["x"][-1] == pytest.approx(1.0, abs=1e-12)
    assert result["y"][-1] == 2.0
    assert result["n_steps"][-1] == 10


def test_fixture_error_in_do_step_is_reported_by_fmpy():
    with pytest.raises(Exception, match="fmi2DoStep"):
        simulate_fmu(str(fmu_path("fixture")), start_values={"fail_at": 0.5})
