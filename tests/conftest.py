import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "default", deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True
)
settings.register_profile("quick", parent=settings.get_profile("default"), max_examples=30)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))

ROOT = Path(__file__).resolve().parents[1]
MODELS = ROOT / "models"


@pytest.fixture(autouse=True, scope="session")
def _own_parse_cache(tmp_path_factory):
    """The run's parse cache is a folder of its own, never the user's ~/.cache
    (set in the environment, so the command-line runs share it)."""
    before = os.environ.get("REEB_SCAD_CACHE")
    os.environ["REEB_SCAD_CACHE"] = str(tmp_path_factory.mktemp("parse-cache"))
    yield
    if before is None:
        del os.environ["REEB_SCAD_CACHE"]
    else:
        os.environ["REEB_SCAD_CACHE"] = before


@pytest.fixture
def models_dir() -> Path:
    return MODELS


#: What the CLI says on stderr of a stage that has run two seconds: on a loaded
#: machine any stage may, so tests that read stderr whole leave these lines out.
HEARTBEAT = re.compile(r"^reeb-scad: [^\n]* \(\d+ s\)\n", re.MULTILINE)


def run_cli(*args, stdin=None) -> subprocess.CompletedProcess:
    """``reeb-scad ARGS`` in a fresh interpreter, as a user runs it (its stderr
    without the :data:`HEARTBEAT` lines)."""
    done = subprocess.run(
        [sys.executable, "-m", "reeb_scad", *map(str, args)],
        capture_output=True,
        text=True,
        input=stdin,
        timeout=300,
    )
    done.stderr = HEARTBEAT.sub("", done.stderr)
    return done
