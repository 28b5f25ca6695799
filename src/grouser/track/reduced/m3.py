"""Kim et al.'s model M3 ("Real-time simulation of a high speed multibody tracked vehicle",
section 2.3): hull, idler on its arm, every road wheel on its arm, springs and dampers, no
track - the wheeled model on the vehicle as its file gives it (track/reduced/__init__.py)."""
from __future__ import annotations

from . import (CAPABILITIES, FACTITIOUS, HAS_SHOES, body_mass, bundle, contact_stiffness, friction,  # noqa: F401
               idler_link, lump, parameters, planes, rolling_resistance, settle_mask, soften, soil_bodies,
               step_limits, wheel_active)

NAME = "m3"


def overrides(vehicle) -> dict:
    """None: M3 is the vehicle as it is."""
    return {}


def prepare(scenario):
    return scenario
