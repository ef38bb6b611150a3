"""Natural vibrations of a single wheelset on its own (free-free or on a rig's springs)."""

from __future__ import annotations

from dataclasses import dataclass, field

from ._io import Result, legend_beside

__all__ = ["WheelsetModesResult"]


@dataclass
class WheelsetModesResult(Result):
    """Natural frequencies of one wheelset without the bogie and the track (hammer test, rig).

    Attributes
    ----------
    bogie : str
        Name of the bogie whose wheelset it is.
    modes : dict
        :func:`bogietrack.bogie.single_wheelset_modes`: ``support``, ``Omega_rad_per_s``,
        ``bending_hz``, ``torsion_hz``, rigid-body counts and ``modes`` (``f_hz``,
        ``kind``, ``description``).
    meta : dict
        Version, parameters and settings.
    """

    bogie: str
    modes: dict
    meta: dict = field(default_factory=dict)

    kind = "wheelset_modes"
    panels = (1, 1, (7.0, 4.0))

    def _summary(self):
        return {"bogie": self.bogie, **self.modes}

    def __getitem__(self, key):
        return self.to_dict()[key]

    def _draw(self, fig, axes):
        """Natural frequencies as a stem plot, bending and torsion."""
        ax = axes[0, 0]
        for k, (kind, c) in enumerate((("bending", "C0"), ("torsion", "C3"))):
            f = [m["f_hz"] for m in self.modes["modes"] if m["kind"] == kind]
            if f:
                ax.vlines(f, 0, 1 + k * 0.1, color=c, label=kind)
        ax.set_xlabel("natural frequency (Hz)")
        ax.set_yticks([])
        ax.set_title(f"single wheelset of {self.bogie}, {self.modes['support']}", fontsize=9)
        legend_beside(fig, [(ax, None, None, ())])
