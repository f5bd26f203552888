"""Runs one test file with pytest; exit 77 (a ctest skip) when pytest, or a reference the file
needs, is missing, or when pytest skipped any test (a skip must never pass silently)."""

import sys

try:
    import pytest
except ImportError:
    print("python3-pytest is not installed (bash scripts/setup.sh --test)")
    sys.exit(77)


class SkipCounter:
    skipped = 0

    def pytest_runtest_logreport(self, report):
        if report.skipped:
            self.skipped += 1

    def pytest_collectreport(self, report):  # a whole file skipped (pytest.importorskip at its top)
        if report.skipped:
            self.skipped += 1


counter = SkipCounter()
code = pytest.main(["-q", "-p", "no:cacheprovider", sys.argv[1]], plugins=[counter])
if code in (0, pytest.ExitCode.NO_TESTS_COLLECTED) and counter.skipped:
    print(f"{counter.skipped} test(s) skipped")
    sys.exit(77)
sys.exit(int(code))
