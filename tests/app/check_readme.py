#!/usr/bin/env python3
"""The README documents every command of `vfd` and every flag of each (issue 18).

Reads the subcommands from `vfd --help` and each one's options from `vfd <cmd> --help`, and
fails, naming what is missing, unless README.md has a usage line `vfd <cmd>` for every
command and mentions every long flag (`--name`) and every short-only flag of it in
backquotes or a usage block. A command that lands adds its section, or this fails.

usage: check_readme.py --vfd BUILD/app/vfd --readme README.md
"""
import argparse
import re
import subprocess
import sys


def help_text(vfd, *args):
    run = subprocess.run([vfd, *args, "--help"], capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        sys.exit(f"error: {vfd} {' '.join(args)} --help exited {run.returncode}: {run.stderr}")
    return run.stdout


def section(text, title):
    """Lines of the help's section `title` (up to the next blank-line-separated section)."""
    lines, inside = [], False
    for line in text.splitlines():
        if line.rstrip() == title + ":":
            inside = True
            continue
        if inside and line and not line.startswith(" "):
            break
        if inside:
            lines.append(line)
    return lines


def flags(text):
    """Every flag an option line names: -o,--output TEXT -> ['-o', '--output']."""
    found = []
    for line in section(text, "Options"):
        m = re.match(r"\s+((?:-{1,2}[A-Za-z0-9][\w-]*,?)+)", line)
        if m:
            found.extend(f for f in m.group(1).split(",") if f)
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--vfd", required=True)
    parser.add_argument("--readme", required=True)
    args = parser.parse_args()
    readme = open(args.readme, encoding="utf-8").read()
    top = help_text(args.vfd)
    commands = [l.split()[0] for l in section(top, "Subcommands") if l.strip()]
    if not commands:
        sys.exit("error: vfd --help lists no subcommands")
    missing = []
    for flag in flags(top):
        if flag not in readme:
            missing.append(f"vfd {flag}")
    for cmd in commands:
        if not re.search(rf"^\s+(\$ )?(build/app/)?vfd {cmd}\b", readme, re.M):
            missing.append(f"vfd {cmd}: no usage line ('    vfd {cmd} ...')")
        for flag in flags(help_text(args.vfd, cmd)):
            long_form = flag.startswith("--")
            # a long flag anywhere as itself; a short one in backquotes or a usage line
            pattern = (rf"{re.escape(flag)}(?![\w-])" if long_form else
                       rf"`{re.escape(flag)}[ ,`]|^\s+vfd .*{re.escape(flag)}[ \]]")
            if not re.search(pattern, readme, re.M):
                missing.append(f"vfd {cmd} {flag}")
    if missing:
        print("README.md does not document:", *missing, sep="\n  ")
        return 1
    print(f"README.md documents {len(commands)} commands: {', '.join(commands)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
