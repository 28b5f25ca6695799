"""The band's channels (track_model band and partial): per side, the tensioner's force along
its push and the band's one tension (track/band/forces.py band_tension; seed 000's tension
adjuster, Kim et al., section 2.3). ``band_channels`` names them in the order ``record_band``
fills them; sim/recorder.py places them after the channels every model has."""
from __future__ import annotations

from ..._jit import njit
from ...chassis.suspension import side_tensioner_force
from ...model.band import BAND_N, WS_BANDSIDE_T


def band_channels(side: str) -> list[tuple[str, str]]:
    """[(name, unit)] of side ``side``'s band."""
    return [(f"{side}.tensioner.force", "N"), (f"{side}.track.tension", "N")]


@njit
def record_band(model, ws, x, row, i):
    """Per side with a band: its tensioner's force and the band's tension."""
    for s in range(2):
        if model.band[s, BAND_N] == 0.0:
            continue
        row[i] = side_tensioner_force(model, ws, x, s)
        row[i + 1] = ws.band_side[s, WS_BANDSIDE_T]
        i += 2
