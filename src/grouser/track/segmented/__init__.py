"""Build-time description of the segmented track model; its kernels are track/segmented.py and
its build build/segmented.py. Every wheel of the side (sprocket, road wheels, idler, support
rollers) meets the shoes; the shoes alone meet the ground."""
FACTITIOUS = False
SEGMENTED = True
SUPPORTS = {"planar": True, "deformable": True}


def planes(contact) -> int:
    return 1


def wheel_active(role: int) -> bool:
    return True
