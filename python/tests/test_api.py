"""The Python API: parameters, errors, figures, pandas."""

import pickle

import numpy as np
import pytest

import ambler


def test_parameters_have_units_and_ranges():
    w = ambler.Walker("compass")
    p = w.params
    assert set(p) >= {"slope", "a", "b", "m", "mh"}
    assert p["slope"].unit == "rad" and p["m"].unit == "kg"
    w2 = w.with_param("slope", "4deg")
    assert w2.params["slope"].value == 4.0 * np.pi / 180.0  # the parser's `deg` is pi/180
    assert w.params["slope"].value != w2.params["slope"].value  # the original is unchanged
    assert ambler.Walker("compass", slope=0.05).params["slope"].value == 0.05


def test_bad_parameter_is_a_value_error_with_the_command_lines_message():
    with pytest.raises(ambler.ParameterError, match=r"parameter 'slope' = 2 is outside its valid range") as e:
        ambler.Walker("compass", slope=2.0)
    assert isinstance(e.value, ValueError) and isinstance(e.value, ambler.AmblerError)
    with pytest.raises(ValueError, match="has no parameter 'slop'.*did you mean 'slope'"):
        ambler.Walker("compass").with_param("slop", 0.1)
    with pytest.raises(ambler.ParameterError, match="unknown model 'compas'"):
        ambler.Walker("compas")
    with pytest.raises(ambler.WalkerFileError, match="cannot read the walker file"):
        ambler.Walker.from_file("/nonexistent/walker.toml")
    with pytest.raises(ambler.ParameterError, match="has no state variable 'psi'"):
        ambler.Walker("simplest").simulate(2, perturb={"psi": 0.1})
    with pytest.raises(ambler.ParameterError, match="steps 0 is outside its valid range"):
        ambler.Walker("simplest").simulate(0)


def test_no_gait_is_a_computation_error():
    w = ambler.Walker("simplest", slope=-0.01)
    assert w.cycle(figures=False) == []
    with pytest.raises(ambler.ComputationError, match="no gait found for simplest"):
        w.simulate(3)


def test_walker_from_a_file(tmp_path):
    import pathlib

    text = (pathlib.Path(__file__).resolve().parents[2] / "models" / "compass-file.toml").read_text()
    path = tmp_path / "mine.toml"
    path.write_text(text)
    g = ambler.Walker.from_file(str(path)).cycle(figures=False)
    assert len(g) >= 1 and all(np.isfinite(x.period) for x in g)


def test_gait_arrays_and_invariants():
    (g,) = [g for g in ambler.Walker("simplest").cycle(figures=False) if g.stable]
    assert g.state.shape == (4,) and g.eigenvectors.shape == (len(g.multipliers), 4)
    assert g.multipliers.dtype == np.complex128
    # the multipliers are the eigenvalues of the stride Jacobian
    assert np.allclose(np.sort_complex(np.linalg.eigvals(g.jacobian)), np.sort_complex(g.multipliers), atol=1e-8)
    # a passive gait's cost of transport is sin(slope) (energy lost = potential energy gained)
    assert abs(g.cost_of_transport - np.sin(0.009)) < 1e-6
    assert g.speed == g.step_length / g.period


def test_walk_arrays_and_energy():
    walk = ambler.Walker("simplest").simulate(5, sample_dt=0.05)
    assert walk.completed and len(walk.steps["step"]) == 5
    # passive: energy is conserved within a step (within the integrator's tolerance)
    e = walk.samples["energy"][walk.samples["step"] == 2]
    assert np.ptp(e) < 1e-8
    # on the gait, each step starts where the last began
    assert np.allclose(walk.steps["theta"], walk.steps["theta"][0], atol=1e-9)


def test_figures_are_svg_and_the_walk_animates():
    w = ambler.Walker("simplest")
    g = w.cycle()[0]
    assert g._repr_svg_().lstrip().startswith("<svg")
    walk = w.simulate(2)
    assert walk._repr_svg_().lstrip().startswith("<svg")
    assert "<iframe" in walk._repr_html_()
    b = w.basin(("theta", 0.18, 0.2), ("theta_dot", -0.22, -0.18), (4, 3), steps=10)
    assert "<svg" in b._repr_svg_()
    s = w.sweep("slope", 0.008, 0.0085)
    assert len(s.figures) >= 2 and s._repr_svg_().lstrip().startswith("<svg")


def test_walkers_pickle_to_the_same_walker():
    w = ambler.Walker("compass", slope=0.04).with_param("m", 4.5)
    w2 = pickle.loads(pickle.dumps(w))
    assert w2.params == w.params and w2.cli_args == w.cli_args


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    steps, samples = ambler.Walker("simplest").simulate(3).to_pandas()
    assert isinstance(steps, pd.DataFrame) and len(steps) == 3
    assert {"time", "theta", "energy"} <= set(samples.columns)


def test_models_are_listed():
    names = [m[0] for m in ambler.models()]
    assert {"simplest", "compass", "rimless", "mcgeer-kneed"} <= set(names)


def test_bad_footholds_are_refused_as_a_footholds_file_is():
    w = ambler.Walker("compass", slope="3deg")
    with pytest.raises(ambler.ParameterError, match=r"line 2: '0.4' must be a finite position ahead of the previous"):
        w.control("hip_torque", footholds=[0.5, 0.4])
    with pytest.raises(ambler.ParameterError, match="has no parameter 'torque' to use as an input"):
        w.control("torque")
