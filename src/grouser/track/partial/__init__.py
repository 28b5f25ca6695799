"""The partial track (Kim et al., "Real-time simulation of a high speed multibody tracked
vehicle", section 2.4, the real-time model M4 of Fig. 5): seed 000's model III - hull, idler on
its arm, every road wheel on its arm, the road wheels on the road - plus the tension adjuster and
the track's links where they wrap the sprocket and the idler. The paper adds the track "partially
... when the track passes the sprocket and idler wheel", its links contacting only those two.

Here the links on the two wraps are a polygon of pins a pitch apart that turns with its wheel,
links entering at one tangent and leaving at the other (track/band/forces.py: the support radius
of the pins, the chordal action); the rest of the track is the band's elastic belt, whose tension
couples the wraps to the tensioner and to every wheel it wraps. The road wheels meet the ground
as the wheeled model's do (one contact plane, no irregularities between wheels, the sprocket and
idler clear of it). No soft soil: the wheeled model's contact has none.
"""
from __future__ import annotations

from ..band import bundle, idler_link, lump, step_limits  # noqa: F401
from ..band import build
from ..massless import (body_mass, contact_stiffness, friction, prepare, rolling_resistance,  # noqa: F401
                        settle_mask, soften, soil_bodies)
from ..wheeled import planes, wheel_active  # noqa: F401

NAME = "partial"
CAPABILITIES = {"rigid": True, "soil": False, "planar": True}
FACTITIOUS = False
HAS_SHOES = False
POLYGON = True


def parameters(gear, scenario) -> dict:
    """The band's arrays with the sprocket's and idler's wraps as links (build.arrays)."""
    arrays, parked, names = build.arrays(gear, polygon=POLYGON)
    return {"band": arrays, "band_parked": parked, "band_names": names}
