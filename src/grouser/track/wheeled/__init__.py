"""Wheeled track model: road wheels on the ground and no track (RobSim section 3.1: good on smooth
ground). The sprocket and idler take no ground contact and there are no irregularities between
wheels; the road wheels are driven at the track speed. One contact plane per wheel."""
from ...model.layout import ROLE_ROADWHEEL

FACTITIOUS = False
SUPPORTS = {"planar": True, "deformable": False}


def planes(contact) -> int:
    return 1


def wheel_active(role: int) -> bool:
    return role == ROLE_ROADWHEEL
