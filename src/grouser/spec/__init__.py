"""Specs: frozen pydantic models, one to one with the YAML files users write. Imports no numba."""
from .driver import Driver, SpeedControl, SprocketSpeed, SprocketTorque, Table
from .io import library_names, load_scenario, load_vehicle, parse_assignment, set_path
from .scenario import Initial, Scenario
from .terrain import Terrain
from .vehicle import Vehicle

__all__ = ["Driver", "Initial", "Scenario", "SpeedControl", "SprocketSpeed", "SprocketTorque", "Table",
           "Terrain", "Vehicle", "library_names", "load_scenario", "load_vehicle", "parse_assignment",
           "set_path"]
