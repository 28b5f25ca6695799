"""Hypothesis profiles of the fuzz suite: ``default`` runs in ``make test`` (spec-level checks in
well under a minute), ``long`` runs with ``make fuzz`` (HYPOTHESIS_PROFILE=long) by hand."""
import os

from hypothesis import HealthCheck, settings

_COMMON = dict(deadline=None, derandomize=False, print_blob=True,
               suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                      HealthCheck.function_scoped_fixture])
settings.register_profile("default", max_examples=60, **_COMMON)
settings.register_profile("long", max_examples=3000, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))
