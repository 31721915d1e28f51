"""What the module's tests are given by their driver (tests/cli/check_python.py): the command-line
binary to compare with, the source tree's scenes, and a work folder."""
import os

import pytest


@pytest.fixture(scope="session")
def cli():
    return os.environ["CHUTESIM_TEST_BINARY"]


@pytest.fixture(scope="session")
def scenes():
    return os.path.join(os.environ["CHUTESIM_TEST_SOURCE"], "scenes")
