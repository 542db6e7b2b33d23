#!/usr/bin/env python3
"""Counts the test cases in every JUnit XML file under a folder (catkin's
test_results), lists the failures and prints "N passed, N failed" as the last
line. Exits 1 if any test failed or if no test ran at all."""
import pathlib
import sys
import xml.etree.ElementTree as ET


def main(folder):
    passed, failed = 0, []
    for path in sorted(pathlib.Path(folder).rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as error:
            failed.append(f"{path}: unreadable result file ({error})")
            continue
        cases = list(root.iter("testcase"))
        if not cases and root.get("errors", "0") != "0":
            failed.append(f"{path}: the test did not run (a crash or time-out)")
        for case in cases:
            if case.find("failure") is not None or case.find("error") is not None:
                failed.append(f"{path.name}: {case.get('classname', '')}.{case.get('name')}")
            elif case.find("skipped") is None:
                passed += 1
    for failure in failed:
        print("FAILED:", failure)
    if passed + len(failed) == 0:
        failed.append("no test ran")
    print(f"{passed} passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build/test_results"))
