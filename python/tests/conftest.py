import os
import shutil
import subprocess

import pytest


@pytest.fixture(scope="session")
def reproduce_csv(tmp_path_factory):
    """The C++ program's CSV of a paper scenario (ictl_reproduce, given by CMake as
    $ICTL_REPRODUCE), run once per set of options into a temporary directory."""
    exe = os.environ.get("ICTL_REPRODUCE") or shutil.which("ictl_reproduce")
    if not exe:
        pytest.skip("ictl_reproduce not built")
    cache = {}

    def get(name, *options):
        key = (name,) + options
        if key not in cache:
            out = tmp_path_factory.mktemp("cpp")
            subprocess.run([exe, "--out", str(out), *options, name], check=True,
                           stdout=subprocess.DEVNULL)
            (csv,) = [p for p in out.glob(f"{name}*.csv") if "singularity" not in p.name]
            cache[key] = csv
        return cache[key]

    return get
