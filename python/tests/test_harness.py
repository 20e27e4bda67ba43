"""The test run itself: `make test` must fail, not skip, when the native module is missing."""
import os
import subprocess
import sys

from conftest import ROOT


def test_a_missing_native_module_fails_the_run_under_make_test():
    # The source tree's package without its compiled module, as a build that lost _fdmkit leaves it.
    env = dict(os.environ, FDMKIT_REQUIRE_NATIVE="1", PYTHONPATH=str(ROOT / "python"))
    r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                        str(ROOT / "python/tests/test_bindings.py")],
                       cwd=str(ROOT), env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode != 0, r.stdout[-2000:]
    assert "FDMKIT_REQUIRE_NATIVE=1 but the native module _fdmkit cannot be imported" in r.stdout
    assert "skipped" not in r.stdout.splitlines()[-1]
