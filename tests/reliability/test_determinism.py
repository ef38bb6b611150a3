"""The same inputs give bit-identical results on the same machine (fresh objects,
a second run, a saved and reloaded file)."""

import numpy as np

import bogietrack as bt

FREQS = np.linspace(5.0, 100.0, 17)


def _fresh():
    return bt.System(bt.presets.bogie("25ANa"), bt.presets.track("hard"))


def test_frf_bit_identical(tmp_path):
    a = _fresh().frf(FREQS, basis_f_max=100.0)
    b = _fresh().frf(FREQS, basis_f_max=100.0)
    for k in a.receptance:
        assert a.receptance[k].tobytes() == b.receptance[k].tobytes()
    assert a.to_dict() == b.to_dict()
    a.save(tmp_path / "a.npz")
    c = bt.load(tmp_path / "a.npz")
    for k in a.receptance:
        assert c.receptance[k].tobytes() == a.receptance[k].tobytes()


def test_simulation_bit_identical(small_system):
    s2 = _fresh()
    r1 = small_system.simulate(0.01, basis_f_max=100.0)
    r2 = s2.simulate(0.01, basis_f_max=100.0)
    r3 = small_system.simulate(0.01, basis_f_max=100.0)
    for name in ("t", "Q", "Fx", "slip", "torque", "u", "w", "r"):
        assert getattr(r1, name).tobytes() == getattr(r2, name).tobytes(), name
        assert getattr(r1, name).tobytes() == getattr(r3, name).tobytes(), name
    assert r1.to_dict() == r2.to_dict()


def test_modes_bit_identical():
    a = _fresh().wheelset_modes(250.0)
    b = _fresh().wheelset_modes(250.0)
    assert a.to_dict() == b.to_dict()
