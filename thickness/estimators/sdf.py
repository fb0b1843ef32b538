"""delta_SDF, the paper's baseline: SPEC section 4 (:func:`thickness.sdf`)."""

from thickness.sdf import sdf as estimate

LABEL = r"$\delta_{SDF}$"
DETERMINISTIC = False

__all__ = ["estimate"]
