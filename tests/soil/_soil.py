"""Shared by the soil tests: seed 002's dry sand, as its spec and as the kernels' parameter row."""
from __future__ import annotations

from grouser.soil.params import soil_params
from grouser.spec.soil import load_soil

SAND_SPEC = load_soil("dry_sand")
SAND = soil_params(SAND_SPEC)
