"""The wheeled model: road wheels on the ground and no track (RobSim section 3.1: good on smooth
ground). The sprocket and idler take no ground contact, there are no irregularities between
wheels and no belt pre-tension; the road wheels are driven at the track speed. One contact plane
per wheel. It runs the massless track's kernel (track/massless/forces.py) with those parts off,
and shares its build except where said here.
"""
from __future__ import annotations

import numpy as np

from ...model.layout import ROLE_ROADWHEEL
from ...model.segmented import CHAIN_NCOL
from ..massless import (body_mass, contact_stiffness, friction, idler_link, lump, parameters,  # noqa: F401
                        prepare, rolling_resistance, settle_mask, soften, soil_bodies, step_limits)

NAME = "wheeled"
CAPABILITIES = {"rigid": True, "soil": False, "planar": True}
FACTITIOUS = False
HAS_SHOES = False


def planes(contact) -> int:
    return 1


def wheel_active(role: int) -> bool:
    return role == ROLE_ROADWHEEL


def bundle(gear, ctx, settle_time_constant) -> dict:
    return {"chain": np.zeros((2, CHAIN_NCOL)), "wheel_pull": {}}
