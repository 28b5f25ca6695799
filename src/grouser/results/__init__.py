"""Results of a run: the Result container, channel naming, and HDF5/CSV/JSON read and write."""
from .channels import expand, label, unit_of
from .io import save, write_run_dir
from .result import Result, load_result

__all__ = ["Result", "expand", "label", "load_result", "save", "unit_of", "write_run_dir"]
