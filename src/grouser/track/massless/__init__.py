"""Build-time description of the massless track model (RobSim); its kernel is track/massless.py.
Every wheel of the outline takes ground contact, with factitious irregularities between them and
``planes`` track planes per track."""
FACTITIOUS = True
SUPPORTS = {"planar": True, "deformable": True}


def planes(contact) -> int:
    return contact.planes


def wheel_active(role: int) -> bool:
    return True
