from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def catalog():
    from hinst.objects import load_catalog

    return load_catalog()


@pytest.fixture(scope="session")
def water_cup_run():
    """One calibration-grip pickup of the water-filled cup (slips while lifted), with trace."""
    from hinst.experiments.signals import cup_pickup

    return cup_pickup("paper_cup_water", seed=0)


@pytest.fixture(scope="session")
def empty_cup_run():
    from hinst.experiments.signals import cup_pickup

    return cup_pickup("paper_cup_empty", seed=0)
