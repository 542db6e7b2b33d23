#!/usr/bin/env python3
"""Checks that what the README tells a user to run exists (a package check
of `make test`): every `make` target, tool, script, launch and test file it
names, every flag and launch argument it passes them, every topic of its
topic tables, and every repository path it mentions; it fails on a command,
flag, argument, topic or file that the README documents and the package
lacks. With --run it also runs the study and plotting lines in a short
form (SHORT_FORMS) on the built tree; NOT_RUN lists the others and why
(the rostests run the stack itself, the rviz check its rviz line).

    /usr/bin/python3 scripts/check_readme.py [--run] [FILE.md ...]

Without files it checks README.md, docs/*.md and docs/notebook/*.md.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PATH_PREFIXES = ("config/", "docs/", "scripts/", "models/", "launch/", "test/", "src/", "include/", "msg/",
                 "srv/", "action/")


def read(path):
    with open(os.path.join(ROOT, path)) as f:
        return f.read()


def commands(readme):
    """Inline code spans and indented code lines, whitespace joined."""
    spans = [" ".join(m.split()) for m in re.findall(r"`([^`]+)`", readme)]
    block, lines = [], []
    for line in readme.splitlines():
        if line.startswith("    ") and line.strip():
            block.append(line.strip().rstrip("\\").strip())
            if not line.rstrip().endswith("\\"):
                lines.append(" ".join(block))
                block = []
        else:
            block = []
    return spans + lines


def tool_source(name):
    for folder in ("src/tools", "scripts"):
        for candidate in (name + ".cpp", name):
            path = os.path.join(folder, candidate)
            if os.path.exists(os.path.join(ROOT, path)):
                return path
    return None


def check_flags(words, source, problems, what):
    text = read(source)
    for w in words:
        flag = w.split("=")[0]
        if flag.startswith("--") and flag not in text:
            problems.append("%s: flag %s is not in %s" % (what, flag, source))


def check_command(cmd, makefile, problems):
    words = [w for w in cmd.split() if w not in ("...", "\\")]
    if not words:
        return
    if words[0] == "make" and len(words) > 1 and not words[1].startswith("-"):
        target = words[1]
        if not re.search(r"^%s:" % re.escape(target), makefile, re.M):
            problems.append("`%s`: no make target %s" % (cmd, target))
        for w in words[2:]:
            var = w.split("=")[0]
            if "=" in w and var not in makefile:
                problems.append("`%s`: make variable %s is not in the Makefile" % (cmd, var))
        return
    if words[0].startswith("build/devel/lib/grasp_in_clutter/"):
        name = words[0].rsplit("/", 1)[1]
        source = tool_source(name)
        if not source:
            problems.append("`%s`: no tool %s" % (cmd, name))
        elif source.endswith(".cpp"):
            check_flags(words[1:], source, problems, "`%s`" % cmd)
        return
    if words[0] in ("/usr/bin/python3", "bash") and len(words) > 1 and words[1].startswith("scripts/"):
        if not os.path.exists(os.path.join(ROOT, words[1])):
            problems.append("`%s`: no script %s" % (cmd, words[1]))
        else:
            check_flags(words[2:], words[1], problems, "`%s`" % cmd)
        return
    if words[0] in ("rosrun", "roslaunch", "rostest") and len(words) > 2 and words[1] == "grasp_in_clutter":
        name = words[2]
        if words[0] == "rosrun":
            source = tool_source(name)
            if not source:
                problems.append("`%s`: no tool or script %s" % (cmd, name))
            elif source.endswith((".cpp", ".py")):
                check_flags(words[3:], source, problems, "`%s`" % cmd)
            return
        path = ("launch/" if words[0] == "roslaunch" else "test/ros/") + name
        if not os.path.exists(os.path.join(ROOT, path)):
            problems.append("`%s`: no file %s" % (cmd, path))
            return
        text = read(path)
        for w in words[3:]:
            if ":=" in w:
                arg = w.split(":=")[0].lstrip("[")
                if 'name="%s"' % arg not in text:
                    problems.append("`%s`: %s has no arg %s" % (cmd, path, arg))


# The README's command lines that are run, each in a short form (one scene,
# no uncertainty), in a scratch folder on the built tree; the rest are
# checked only, for the reason given.
SHORT_FORMS = [
    ("build/devel/lib/grasp_in_clutter/experiment --scenes 1 --seed 2 --levels high",
     "{build}/devel/lib/grasp_in_clutter/experiment --scenes 1 --seed 3 --levels none --planners OR "
     "--out {tmp}/two.csv --trace {tmp}/traces --time-limit 30"),
    ("/usr/bin/python3 scripts/plot_run.py",
     "/usr/bin/python3 scripts/plot_run.py {tmp}/traces/3_none_OR.json {tmp}/run.png --frames 2"),
    ("/usr/bin/python3 scripts/explain_run.py", "/usr/bin/python3 scripts/explain_run.py {tmp}/traces/3_none_OR.json"),
    ("/usr/bin/python3 scripts/back_off_reasons.py", "/usr/bin/python3 scripts/back_off_reasons.py {tmp}/traces"),
    ("/usr/bin/python3 scripts/plot_results.py",
     "/usr/bin/python3 scripts/plot_results.py {tmp}/two.csv {tmp}/fig4.png"),
    ("build/devel/lib/grasp_in_clutter/experiment --scenes 100",
     "{build}/devel/lib/grasp_in_clutter/experiment --summary-only --out docs/results/results.csv"),
    ("/usr/bin/python3 scripts/mocap_optitrack_config.py",
     "/usr/bin/python3 scripts/mocap_optitrack_config.py models/scenes/two_objects.yaml "
     "--ids ridgeback=1,table=2,target=3,object_1=4"),
    ("/usr/bin/python3 scripts/run_ablation.py docs/results/ablation --table",
     "/usr/bin/python3 scripts/run_ablation.py docs/results/ablation --table"),
    ("/usr/bin/python3 scripts/analysis/compare_levers.py",
     "/usr/bin/python3 scripts/analysis/compare_levers.py docs/results/results.csv "
     "backoff_clear=docs/results/levers/backoff_clear_OR.csv"),
]
NOT_RUN = {
    "roslaunch grasp_in_clutter robot.launch": "the real robot; the robot_*.test rostests start it against the emulator",
    "roslaunch grasp_in_clutter emulated_drivers.launch": "the robot_*.test rostests start it",
    "make demo": "the rostests run the same stack and goal (stack.test)",
    "make test": "this is make test",
    "build/devel/lib/grasp_in_clutter/bench_planner": "a benchmark: minutes, and only alone on the machine",
    "rostest grasp_in_clutter soak.test": "make test runs it",
    "rosrun grasp_in_clutter send_goal.py": "needs a running stack; make demo runs it",
    "/usr/bin/python3 scripts/run_ablation.py docs/results/ablation (no --table)": "the ablation itself: about two hours; its --table line is run",
}


def run_short_forms(readme, problems):
    import subprocess
    import tempfile
    lines = commands(readme)
    with tempfile.TemporaryDirectory() as tmp:
        for documented, short in SHORT_FORMS:
            if not any(line.startswith(documented) for line in lines):
                problems.append("the README no longer has a command starting %r (update SHORT_FORMS)" % documented)
                continue
            cmd = short.format(tmp=tmp, build=os.environ.get("BUILD", "build"))
            done = subprocess.run(cmd, shell=True, cwd=ROOT, capture_output=True, text=True)
            print("ran: %s -> %d" % (cmd, done.returncode))
            if done.returncode != 0:
                problems.append("`%s` failed (%d): %s" % (cmd, done.returncode, (done.stderr or done.stdout)[-300:]))
    for prefix, why in NOT_RUN.items():
        print("not run: %s (%s)" % (prefix, why))


def main():
    run = "--run" in sys.argv
    args = [a for a in sys.argv[1:] if a != "--run"]
    # The README and the docs it points to (docs/*.md, docs/notebook/*.md)
    # are checked as one text: a command may be documented in any of them.
    paths = args or ["README.md"] + sorted(
        os.path.join(folder, f) for folder in ("docs", "docs/notebook")
        for f in os.listdir(os.path.join(ROOT, folder)) if f.endswith(".md"))
    readme = "\n".join(read(p) for p in paths)
    makefile = read("Makefile")
    problems = []
    for cmd in commands(readme):
        check_command(cmd, makefile, problems)
    # Paths in the repository the README names.
    for span in re.findall(r"`([^`\s]+)`", readme):
        path = span.rstrip(".,:;)")
        if path.startswith(PATH_PREFIXES) and not any(c in path for c in "*<>{}"):
            if not os.path.exists(os.path.join(ROOT, path)):
                problems.append("path %s does not exist" % path)
    # Topics of the ROS tables: each must appear in the nodelets or the launch files.
    sources = "".join(read(os.path.join(d, f)) for d in ("src/ros", "launch")
                      for f in os.listdir(os.path.join(ROOT, d)))
    for row in re.findall(r"^\| `(/[^|]+)` \|", readme, re.M):
        for topic in re.findall(r"`(/[a-z_/<>]+)`", "`" + row):
            parts = [p for p in topic.strip("/").split("/") if p and "<" not in p]
            if parts and parts[-1] not in sources:
                problems.append("topic %s: '%s' appears in no nodelet or launch file" % (topic, parts[-1]))
    if run:
        run_short_forms(readme, problems)
    for p in problems:
        print(p)
    print("%d code spans and lines checked, %d problems" % (len(commands(readme)), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
