"""Presets: sourced numbers, validation on load, TOML round trip."""

import math
import re

import pytest

from bogietrack import ParameterError, presets
from bogietrack.params import Bogie, Track

TAG = re.compile(r"^\[(PAPER|SRC|DER|EST|ID)\] \S")


def test_builtin_names():
    n = presets.names()
    assert n["bogie"] == ["25ANa"]
    assert sorted(n["track"]) == ["hard", "hard_reference", "soft", "soft_reference", "very_hard",
                                  "very_hard_reference"]


@pytest.mark.parametrize("kind,name", [("bogie", "25ANa"), ("track", "soft"), ("track", "hard"),
                                       ("track", "very_hard")])
def test_every_number_has_unit_and_tagged_source(kind, name):
    src = presets.sources(kind, name)
    assert len(src) > 30
    for path, (value, unit, source) in src.items():
        assert unit, f"{path} has no unit"
        assert TAG.match(source), f"{path} has no tagged source: {source!r}"


def test_paper_values_fixed():
    b = presets.bogie("25ANa")
    assert b.wheel.radius == 0.46
    assert sum(r.kind == "disk" for r in b.wheelset.rings) == 2
    for name, k in (("soft", 0.82e8), ("hard", 2.03e8), ("very_hard", 3.0e8)):
        t = presets.track(name)
        assert t.sleeper_spacing == 0.6
        assert t.nominal_static_stiffness == k


@pytest.mark.parametrize("kind,name", [("bogie", "25ANa"), ("track", "hard")])
def test_round_trip(kind, name, tmp_path):
    obj = presets.load(kind, name)
    srcs = {k: v[2] for k, v in presets.sources(kind, name).items()}
    p = tmp_path / "copy.toml"
    p.write_text(presets.dumps(obj, srcs))
    assert presets.load(kind, p) == obj
    assert presets.load(kind, str(p)) == obj


def _edit(tmp_path, kind, name, old, new, count=1):
    text = presets.text(kind, name)
    assert old in text, old
    p = tmp_path / "edited.toml"
    p.write_text(text.replace(old, new, count))
    return p


def test_negative_stiffness_names_key(tmp_path):
    t = presets.track("hard")
    old = f"k2 = {{ value = {t.cushion.vertical_over_sleeper.k2!r}"
    p = _edit(tmp_path, "track", "hard", old, "k2 = { value = -1.0")
    with pytest.raises(ParameterError) as e:
        presets.track(p)
    assert "track.cushion.vertical_over_sleeper.k2" in str(e.value)
    assert "-1.0" in str(e.value) and "positive" in str(e.value)


def test_negative_damping(tmp_path):
    t = presets.track("hard")
    old = f"d1 = {{ value = {t.cushion.vertical_over_sleeper.d1!r}"
    p = _edit(tmp_path, "track", "hard", old, "d1 = { value = -5.0")
    with pytest.raises(ParameterError, match=r"vertical_over_sleeper\.d1.*non-negative"):
        presets.track(p)


def _frame_value(name):
    return f"{name} = {{ value = {getattr(presets.bogie('25ANa').frame, name)!r}"


def test_non_positive_mass(tmp_path):
    p = _edit(tmp_path, "bogie", "25ANa", _frame_value("mass"), "mass = { value = 0.0")
    with pytest.raises(ParameterError, match=r"bogie\.frame\.mass = 0\.0"):
        presets.bogie(p)


def test_unknown_key(tmp_path):
    p = _edit(tmp_path, "bogie", "25ANa", "[frame]\n", "[frame]\nmasss = 3.0\n")
    with pytest.raises(ParameterError, match=r"bogie\.frame\.masss.*unknown key"):
        presets.bogie(p)


def test_missing_key(tmp_path):
    text = presets.text("bogie", "25ANa")
    lines = [ln for ln in text.splitlines() if not ln.startswith("Iz = ")]
    p = tmp_path / "m.toml"
    p.write_text("\n".join(lines))
    with pytest.raises(ParameterError, match=r"bogie\.frame\.Iz.*missing key"):
        presets.bogie(p)


def test_wrong_type_and_nan(tmp_path):
    p = _edit(tmp_path, "bogie", "25ANa", _frame_value("Ix"), 'Ix = { value = "heavy"')
    with pytest.raises(ParameterError, match=r"bogie\.frame\.Ix.*number"):
        presets.bogie(p)
    p = _edit(tmp_path, "bogie", "25ANa", _frame_value("Ix"), "Ix = { value = nan")
    with pytest.raises(ParameterError, match=r"bogie\.frame\.Ix.*finite"):
        presets.bogie(p)
    p = _edit(tmp_path, "bogie", "25ANa", _frame_value("Ix"), "Ix = { value = inf")
    with pytest.raises(ParameterError, match=r"bogie\.frame\.Ix.*finite"):
        presets.bogie(p)


def test_wrong_unit(tmp_path):
    old = _frame_value("Ix") + ', unit = "kg*m^2"'
    p = _edit(tmp_path, "bogie", "25ANa", old, old.replace('"kg*m^2"', '"kg"'))
    with pytest.raises(ParameterError, match=r"bogie\.frame\.Ix\.unit"):
        presets.bogie(p)


def test_rigid_fit_inf_allowed():
    b = presets.bogie("25ANa")
    assert any(math.isinf(r.membrane_stiffness) for r in b.wheelset.rings)


def test_ring_outside_axle(tmp_path):
    p = _edit(tmp_path, "bogie", "25ANa", "position = { value = 1.75", "position = { value = 2.5")
    with pytest.raises(ParameterError, match=r"rings\[3\]\.position = 2\.5.*outside the axle"):
        presets.bogie(p)


def test_segments_do_not_add_up(tmp_path):
    p = _edit(tmp_path, "bogie", "25ANa", "length = { value = 0.8", "length = { value = 0.9")
    with pytest.raises(ParameterError, match=r"segments.*add up.*axle_length"):
        presets.bogie(p)


def test_unknown_preset():
    with pytest.raises(ParameterError, match="unknown"):
        presets.track("granite")


def test_types():
    assert isinstance(presets.bogie("25ANa"), Bogie)
    assert isinstance(presets.track(), Track)
