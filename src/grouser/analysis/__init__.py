"""Analysis of Results: time-history plots, the overview dashboard and the side/top animation."""
from .animate import animate
from .plot import plot_channels, plot_overview

__all__ = ["animate", "plot_channels", "plot_overview"]
