"""Issue 2 'Must show' on the reference-model track presets (``<name>_reference``): the
identified cushions against the reference model (into which no cushion parameter is fitted).

Since issue 10 the presets ``soft``, ``hard``, ``very_hard`` are the set identified to the
paper's forced response (tests/test_identify_paper.py); the reference-model identification
of issue 2 ships as ``soft_reference``, ``hard_reference``, ``very_hard_reference``."""

import numpy as np
import pytest

from bogietrack.track import reference
from bogietrack import ParameterError, presets
from bogietrack.analysis import track_result

TRACKS = {"soft": 0.82e8, "hard": 2.03e8, "very_hard": 3.0e8}


@pytest.fixture(scope="module", params=list(TRACKS))
def result(request):
    return track_result(presets.track(request.param + "_reference"))


def test_static_vertical_stiffness_within_1_percent(result):
    k = TRACKS[result.name.removesuffix("_reference")]
    assert result.static_stiffness_vertical_n_per_m == pytest.approx(k, rel=0.01)
    # and the reference itself was tuned to the same value (mean of s and b)
    ref = result.extra["reference_static_stiffness_n_per_m"]["vertical"]
    assert 0.5 * (ref["over_sleeper"] + ref["between_sleepers"]) == pytest.approx(k, rel=0.01)


@pytest.mark.parametrize("direction", ["vertical", "lateral"])
@pytest.mark.parametrize("position", ["over_sleeper", "between_sleepers"])
def test_three_resonances_within_5_percent(result, direction, position):
    c = np.array(result.resonances_hz[direction][position])
    r = np.array(result.reference_resonances_hz[direction][position])
    assert len(c) == len(r) == 3
    np.testing.assert_allclose(c, r, rtol=0.05)


@pytest.mark.parametrize("direction", ["vertical", "lateral"])
def test_pinned_pinned_marked_between_weak_over(result, direction):
    # marked = a local maximum of |alpha| (prominence > 1); weak or absent over a sleeper
    for prom in (result.prominence[direction], result.reference_prominence[direction]):
        assert prom["between_sleepers"][2] > 1.0
        assert prom["over_sleeper"][2] < prom["between_sleepers"][2]
    # the cushion follows the reference: absent over the sleeper where the reference has none
    if result.reference_prominence[direction]["over_sleeper"][2] <= 1.0:
        assert result.prominence[direction]["over_sleeper"][2] <= 1.0


def test_reference_pinned_pinned_of_uic60():
    trk = presets.track("hard_reference")
    f = reference.resonances(trk.rail, trk.support, trk.sleeper_spacing, direction="vertical")
    assert 900.0 < f["between_sleepers"][2] < 1200.0


def test_static_stiffness_ordering():
    ks = [track_result(presets.track(n + "_reference"), with_reference=False).static_stiffness_vertical_n_per_m
          for n in TRACKS]
    assert ks == sorted(ks)


@pytest.mark.slow
def test_identification_reproduces_preset():
    from bogietrack.track import identify_track

    import dataclasses

    events = []
    trk, _, _ = identify_track("hard", progress=events.append)
    assert [e["key"] for e in events] == [f"hard: {w}" for w in ("vertical cushions", "lateral cushions",
                                                                 "vertical coupling", "lateral coupling")]
    assert [e["done"] for e in events] == [1, 2, 3, 4] and all(e["total"] == 4 for e in events)
    shipped = presets.track("hard_reference")

    def flat(o, path=""):
        for f in dataclasses.fields(o):
            v = getattr(o, f.name)
            if dataclasses.is_dataclass(v):
                yield from flat(v, f"{path}.{f.name}")
            elif isinstance(v, float):
                yield f"{path}.{f.name}", v

    new, old = dict(flat(trk)), dict(flat(shipped))
    assert new.keys() == old.keys()
    for k in new:  # the fit is deterministic; allow for BLAS round-off between machines
        assert new[k] == pytest.approx(old[k], rel=1e-4), k


def test_modal_energy_estimator_recovers_sdof():
    from bogietrack.track import peak_modal_energies

    f = np.linspace(2, 1300, 2600)
    w, wr, M, c = 2 * np.pi * f, 2 * np.pi * 300.0, 40.0, 0.3 * 2 * np.pi * 300.0
    alpha = 1.0 / (M * (wr**2 - w**2 + 1j * w * c)) + 2e-10  # one mode + residual flexibility
    e = peak_modal_energies(f, alpha, 300.0)
    assert e["f_hz"] == pytest.approx(300.0, rel=1e-6)
    assert e["kinetic"] == pytest.approx(0.5 * wr**2 * M, rel=1e-6)
    assert e["dissipation"] == pytest.approx(0.5 * wr**2 * c * M, rel=1e-6)
    assert e["zeta"] == pytest.approx(0.15, rel=1e-6)


def test_modal_energy_estimator_refuses_a_band_without_resonance():
    """A receptance with no resonance in the band (a mass line, or an anti-resonance) is no estimate.

    The fit's omega_r^2 or modal constant comes out negative there; the
    estimator must say so (ParameterError, which the track result skips) instead of
    returning a NaN frequency and a negative kinetic energy with a RuntimeWarning.
    """
    import warnings

    from bogietrack.track import peak_modal_energies

    f = np.linspace(2, 1300, 2600)
    w = 2 * np.pi * f
    wa, M = 2 * np.pi * 300.0, 40.0
    for alpha in (-1.0 / (M * w**2) + 0j,                                       # a free mass
                  (wa**2 - w**2 + 1j * w * 50.0) / (M * wa**2 * (2 * np.pi * 2000.0) ** 2)):  # an anti-resonance
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with pytest.raises(ParameterError, match="alpha"):
                peak_modal_energies(f, alpha, 300.0)


def test_modal_energies_reported(result):
    rows = result.extra["modal_energies"]["vertical"]["between_sleepers"]
    assert [r["mode"] for r in rows][:1] == [1]
    for r in rows:
        assert r["kinetic_cushion"] > 0 and r["kinetic_reference"] > 0
