#!/usr/bin/env python3
"""Skipped tests in a ctest run, against the allow-list tests/allowed_skips.txt.

    check_skips.py JUNIT.xml ALLOWED_SKIPS.txt [--fail]

JUNIT.xml is what `ctest --output-junit` wrote. A test counts as skipped when ctest did not run it
to a verdict: exit code 77 (SKIP_RETURN_CODE, "***Skipped"), "Not Run" (an executable missing) or
disabled. Prints one line per skipped test: allowed (with the allow-list's reason) or not. With
--fail (CI), exits 1 when any skipped test is not on the allow-list; 2 when a file is unreadable or
an allow-list line is malformed (file:line named).
"""
import sys
import xml.etree.ElementTree as ElementTree


def read_allowed(path):
    """{test name: reason} from lines `NAME | REASON`; # starts a comment line."""
    allowed = {}
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, bar, reason = (part.strip() for part in line.partition(" | "))
            if not bar or not name or not reason:
                raise ValueError(f"{path}:{number}: expected `TEST NAME | REASON`, got {line!r}")
            allowed[name] = reason
    return allowed


def skipped_tests(junit_path):
    """[(name, why)] of the test cases ctest did not run to a verdict, in the report's order."""
    skipped = []
    for case in ElementTree.parse(junit_path).getroot().iter("testcase"):
        status = case.get("status")
        if status in ("notrun", "disabled"):
            element = case.find("skipped")
            why = element.get("message", "") if element is not None else status
            skipped.append((case.get("name"), why))
    return skipped


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and argv[2] != "--fail"):
        print("usage: check_skips.py JUNIT.xml ALLOWED_SKIPS.txt [--fail]", file=sys.stderr)
        return 2
    junit_path, allowed_path = argv[0], argv[1]
    try:
        allowed = read_allowed(allowed_path)
        skipped = skipped_tests(junit_path)
    except (OSError, ValueError, ElementTree.ParseError) as error:
        print(f"check_skips: {error}", file=sys.stderr)
        return 2
    refused = [(name, why) for name, why in skipped if name not in allowed]
    for name, why in skipped:
        if name in allowed:
            print(f"skipped, allowed: {name} ({why}): {allowed[name]}")
        else:
            print(f"skipped, NOT on {allowed_path}: {name} ({why})")
    if refused and len(argv) == 3:
        print(f"check_skips: {len(refused)} test(s) skipped that {allowed_path} does not allow: a skip in CI is a "
              "failure (install what they need: scripts/setup.sh --test)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
