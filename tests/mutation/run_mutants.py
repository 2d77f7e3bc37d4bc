#!/usr/bin/env python3
"""Mutation testing of hosm's headers: apply each mutant of tests/mutation/mutants.tsv to a
scratch copy of the source tree, rebuild only the test executables it names, run their ctests,
revert, and record killed / survived / compile-error / timeout.

    tests/mutation/run_mutants.py                 # every mutant (the full run)
    tests/mutation/run_mutants.py --ci            # the mutants marked "ci" (the .ci/run subset)
    tests/mutation/run_mutants.py --only M01,M07  # chosen mutants
    tests/mutation/run_mutants.py --list          # print the list and check the patterns only

The scratch tree is build/mutation/src (a copy of the tracked and untracked-but-not-ignored
files, refreshed file by file so that unchanged files keep their time stamps), built in
build/mutation/build (Ninja, Release with -O1 and assertions on). The checkout is never
modified. Reports: build/mutation/report.tsv and build/mutation/report.md.

A mutant is
  killed         a ctest of its targets failed (or a static_assert test named in its
                 targets, test_static_*, failed to compile);
  timeout        its tests did not finish in --timeout seconds (counted as killed: detected);
  survived       it built and every ctest of its targets passed;
  compile-error  it does not build (not counted in the score: not a plausible bug);
  invalid        its pattern does not occur exactly once in its file: an error in the list.

Score = (killed + timeout) / (killed + timeout + survived). Exit status 0 only if the list is
valid, the unmutated tree builds and passes the selected tests, and every survivor is on the
reviewed allow-list tests/mutation/allowlist.tsv (id <TAB> reason).

Python 3 standard library only.
"""

from __future__ import annotations

import argparse
import filecmp
import os
import resource
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
COLUMNS = ["id", "ci", "file", "pattern", "replacement", "targets", "reason"]


@dataclass
class Mutant:
    id: str
    ci: bool
    file: str
    pattern: str
    replacement: str
    targets: list[str]
    reason: str
    line: int
    status: str = ""
    detail: str = ""
    seconds: float = 0.0
    cpu: float = 0.0
    failed_tests: list[str] = field(default_factory=list)


def unescape(text: str) -> str:
    """The list's cells are one line each: \\t, \\n and \\\\ stand for tab, newline, backslash."""
    out, i = [], 0
    while i < len(text):
        if text[i] == "\\" and i + 1 < len(text) and text[i + 1] in "tn\\":
            out.append({"t": "\t", "n": "\n", "\\": "\\"}[text[i + 1]])
            i += 2
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def load_mutants(path: Path) -> list[Mutant]:
    mutants, seen = [], set()
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not raw.strip() or raw.startswith("#"):
            continue
        cells = raw.split("\t")
        if cells[0] == "id":
            if cells != COLUMNS:
                sys.exit(f"{path}:{number}: header must be {'<TAB>'.join(COLUMNS)}")
            continue
        if len(cells) != len(COLUMNS):
            sys.exit(f"{path}:{number}: {len(cells)} tab-separated cells, expected "
                     f"{len(COLUMNS)} ({', '.join(COLUMNS)})")
        mid, ci, file, pattern, replacement, targets, reason = cells
        if mid in seen:
            sys.exit(f"{path}:{number}: duplicate mutant id {mid}")
        seen.add(mid)
        if ci not in ("ci", "-"):
            sys.exit(f"{path}:{number}: column ci must be 'ci' or '-', got {ci!r}")
        if not reason.strip() or not targets.strip():
            sys.exit(f"{path}:{number}: mutant {mid} needs targets and a reason")
        mutants.append(Mutant(mid, ci == "ci", file, unescape(pattern), unescape(replacement),
                              targets.split(), reason, number))
    return mutants


def load_allowlist(path: Path) -> dict[str, str]:
    allowed = {}
    if not path.exists():
        return allowed
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not raw.strip() or raw.startswith("#"):
            continue
        mid, _, reason = raw.partition("\t")
        if not reason.strip():
            sys.exit(f"{path}:{number}: allow-list entry {mid!r} has no reason (id<TAB>reason)")
        allowed[mid.strip()] = reason.strip()
    return allowed


def source_files() -> list[str]:
    """Tracked files plus untracked ones that are not ignored (so uncommitted work counts)."""
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others",
                          "--exclude-standard"], check=True, capture_output=True).stdout
    return sorted({f for f in out.decode().split("\0") if f and (ROOT / f).is_file()})


def sync_scratch(src: Path) -> None:
    """Make src a copy of the checkout, touching only files whose contents differ."""
    wanted = set(source_files())
    for rel in wanted:
        a, b = ROOT / rel, src / rel
        if b.exists() and filecmp.cmp(a, b, shallow=False):
            continue
        b.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(a, b)
        os.utime(b)  # newer than anything built from the old contents
    for b in sorted(src.rglob("*"), reverse=True):
        rel = b.relative_to(src).as_posix()
        if b.is_file() and rel not in wanted:
            b.unlink()
        elif b.is_dir() and not any(b.iterdir()):
            b.rmdir()


def run(cmd: list[str], timeout: float, log: Path) -> tuple[int | None, str]:
    """(return code or None on timeout, output); the output is also written to log."""
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, text=True, errors="replace")
        code, text = p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout or b""
        code, text = None, out.decode(errors="replace") if isinstance(out, bytes) else out
    log.write_text(text, encoding="utf-8")
    return code, text


def configure(src: Path, build: Path, jobs: int) -> None:
    if (build / "build.ninja").exists():
        return
    cmd = ["cmake", "-S", str(src), "-B", str(build), "-G", "Ninja",
           "-DCMAKE_BUILD_TYPE=Release", "-DCMAKE_CXX_FLAGS_RELEASE=-O1",
           "-DCMAKE_CXX_EXTENSIONS=OFF", "-DHOSM_BUILD_TESTS=ON", "-DHOSM_BUILD_EXAMPLES=OFF",
           "-DHOSM_BUILD_BENCH=OFF"]
    print("configure:", " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def ctest_regex(targets: list[str]) -> str:
    return "^(" + "|".join(targets) + "):"


def split_targets(targets: list[str]) -> tuple[list[str], list[str]]:
    static = [t for t in targets if t.startswith("test_static_")]
    return static, [t for t in targets if t not in static]


def failed_tests(ctest_output: str) -> list[str]:
    """The names ctest lists after "The following tests FAILED:" ("  12 - name (Failed)")."""
    names, listing = [], False
    for line in ctest_output.splitlines():
        if line.startswith("The following tests FAILED:"):
            listing = True
        elif listing and " - " in line:
            names.append(line.split(" - ", 1)[1].rsplit(" (", 1)[0].strip())
        elif listing and line.strip():
            break
    return names


def test_mutant(m: Mutant, src: Path, build: Path, logs: Path, args) -> None:
    path = src / m.file
    original = path.read_text(encoding="utf-8")
    start = time.monotonic()
    path.write_text(original.replace(m.pattern, m.replacement, 1), encoding="utf-8")
    try:
        static, dynamic = split_targets(m.targets)
        if static:
            code, _ = run(["ninja", "-C", str(build), f"-j{args.jobs}", *static],
                          args.build_timeout, logs / f"{m.id}.static.log")
            if code != 0:
                m.status, m.detail = "killed", "static_assert test: " + " ".join(static)
                return
        if dynamic:
            code, text = run(["ninja", "-C", str(build), f"-j{args.jobs}", *dynamic],
                             args.build_timeout, logs / f"{m.id}.build.log")
            if code is None:
                m.status, m.detail = "timeout", f"build > {args.build_timeout:.0f} s"
                return
            if code != 0:
                m.status, m.detail = "compile-error", f"see {logs / (m.id + '.build.log')}"
                return
            code, text = run(["ctest", "--test-dir", str(build), "-R", ctest_regex(dynamic),
                              "-j", str(args.jobs), "--stop-on-failure", "--no-tests=error",
                              "--timeout", str(args.timeout)],
                             args.timeout + 60, logs / f"{m.id}.ctest.log")
            if code is None or "***Timeout" in text:
                m.status, m.detail = "timeout", f"tests > {args.timeout:.0f} s"
            elif code != 0:
                m.status = "killed"
                m.failed_tests = failed_tests(text)
                m.detail = "; ".join(m.failed_tests[:3]) or "ctest failed"
            else:
                m.status = "survived"
        elif not static:
            m.status, m.detail = "invalid", "no targets"
        else:
            m.status = "survived"
    finally:
        path.write_text(original, encoding="utf-8")
        m.seconds = time.monotonic() - start


def write_reports(mutants: list[Mutant], out: Path, score: float | None, summary: str) -> None:
    with (out / "report.tsv").open("w", encoding="utf-8") as f:
        f.write("id\tci\tstatus\tseconds\tcpu_seconds\tfile\tdetail\treason\n")
        for m in mutants:
            f.write(f"{m.id}\t{'ci' if m.ci else '-'}\t{m.status or 'not run'}\t{m.seconds:.1f}\t"
                    f"{m.cpu:.1f}\t{m.file}\t{m.detail}\t{m.reason}\n")
    with (out / "report.md").open("w", encoding="utf-8") as f:
        f.write("# hosm mutation report\n\n" + summary + "\n\n")
        f.write("| id | status | s | file | reason | detail |\n|---|---|---|---|---|---|\n")
        for m in mutants:
            detail = m.detail.replace("|", "\\|")
            f.write(f"| {m.id} | {m.status or 'not run'} | {m.seconds:.0f} | {m.file} | {m.reason} | "
                    f"{detail} |\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mutants", type=Path, default=HERE / "mutants.tsv")
    ap.add_argument("--allowlist", type=Path, default=HERE / "allowlist.tsv")
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "mutation")
    ap.add_argument("--ci", action="store_true", help="only the mutants marked 'ci'")
    ap.add_argument("--only", default="", help="comma-separated mutant ids")
    ap.add_argument("--list", action="store_true", help="check the patterns and stop")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=300.0, help="ctest seconds per mutant")
    ap.add_argument("--build-timeout", type=float, default=900.0)
    ap.add_argument("--no-baseline", action="store_true",
                    help="skip the build and test of the unmutated tree (not for CI)")
    args = ap.parse_args()

    mutants = load_mutants(args.mutants)
    allowed = load_allowlist(args.allowlist)
    if args.only:
        ids = set(args.only.split(","))
        unknown = ids - {m.id for m in mutants}
        if unknown:
            sys.exit(f"unknown mutant id(s): {', '.join(sorted(unknown))}")
        mutants = [m for m in mutants if m.id in ids]
    elif args.ci:
        mutants = [m for m in mutants if m.ci]

    # 1. Every pattern must occur exactly once in its file (in the checkout as it is now).
    invalid = 0
    for m in mutants:
        path = ROOT / m.file
        count = path.read_text(encoding="utf-8").count(m.pattern) if path.is_file() else -1
        if count != 1:
            invalid += 1
            m.status = "invalid"
            if count < 0:
                where, fix = "file not found", "the header was moved or removed: update the path"
            elif count == 0:
                where = "pattern not found"
                fix = ("the code changed under the list (a merge, a refactoring): update this "
                       "mutant's pattern and replacement to the current code, or drop it")
            else:
                where = f"pattern found {count} times, not once"
                fix = "lengthen the pattern until it is unique in the file"
            m.detail = where
            print(f"INVALID {m.id} ({args.mutants.name}:{m.line}): {m.file}: {where}:\n"
                  f"    {m.pattern!r}\n  Fix: {fix}.", file=sys.stderr)
    if args.list:
        for m in mutants:
            print(f"{m.id}\t{'ci' if m.ci else '-'}\t{m.status or 'ok'}\t{m.file}\t{m.reason}")
        print(f"{len(mutants)} mutants, {invalid} invalid")
        return 1 if invalid else 0

    work = args.work.resolve()
    src, build, logs = work / "src", work / "build", work / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("terminated"))  # revert via finally
    sync_scratch(src)
    configure(src, build, args.jobs)

    # CI-subset mutants first, so that a long full run has the CI subset's results early.
    runnable = sorted((m for m in mutants if m.status != "invalid"), key=lambda m: not m.ci)
    baselined: set[str] = set()

    def baseline(targets: list[str]) -> None:
        """The unmutated tree must build and pass the tests a mutant runs: checked once per
        target, just before the first mutant that needs it."""
        todo = [t for t in targets if t not in baselined]
        if not todo or args.no_baseline:
            return
        b0 = time.monotonic()
        code, _ = run(["ninja", "-C", str(build), f"-j{args.jobs}", *todo],
                      args.build_timeout, logs / "baseline.build.log")
        if code != 0:
            sys.exit(f"baseline build of {' '.join(todo)} failed without any mutant, see "
                     f"{logs / 'baseline.build.log'}")
        _, dynamic = split_targets(todo)
        if dynamic:
            code, _ = run(["ctest", "--test-dir", str(build), "-R", ctest_regex(dynamic),
                           "-j", str(args.jobs), "--timeout", str(args.timeout)],
                          args.timeout * 4, logs / "baseline.ctest.log")
            if code != 0:
                sys.exit(f"baseline tests of {' '.join(dynamic)} fail without any mutant, see "
                         f"{logs / 'baseline.ctest.log'}")
        baselined.update(todo)
        print(f"baseline: {' '.join(todo)} green ({time.monotonic() - b0:.0f} s)", flush=True)

    # The CI subset's targets are baselined together, so that ninja builds them side by side
    # (-j jobs; one at a time before each mutant, they left a core idle: 123 s of the CI
    # subset's 249 s were baselines, one TU each). The rest are baselined as they come.
    baseline(sorted({t for m in runnable if m.ci for t in m.targets}))

    # 2. The mutants, one at a time.
    for n, m in enumerate(runnable, start=1):
        baseline(m.targets)
        cpu0 = children_cpu()
        test_mutant(m, src, build, logs, args)
        m.cpu = children_cpu() - cpu0
        print(f"[{n}/{len(runnable)}] {m.id:<6} {m.status:<13} {m.seconds:6.1f} s "
              f"({m.cpu:5.1f} s CPU)  {m.file}  {m.detail}", flush=True)
        write_reports(mutants, work, None, f"Partial: {n} of {len(runnable)} mutants run.")

    counts = {s: sum(m.status == s for m in mutants)
              for s in ("killed", "timeout", "survived", "compile-error", "invalid")}
    detected = counts["killed"] + counts["timeout"]
    scored = detected + counts["survived"]
    score = detected / scored if scored else None
    unreviewed = [m for m in mutants if m.status == "survived" and m.id not in allowed]
    stale = [m.id for m in mutants if m.id in allowed and m.status in ("killed", "timeout")]
    elapsed = time.monotonic() - t0
    cpu = children_cpu()  # builds and tests: what they cost on an idle machine
    summary = (f"{len(mutants)} mutants: {counts['killed']} killed, {counts['timeout']} timeout, "
               f"{counts['survived']} survived ({len(unreviewed)} not on the allow-list), "
               f"{counts['compile-error']} compile-error, {counts['invalid']} invalid. "
               f"Score {detected}/{scored} = "
               + (f"{100 * score:.1f} %" if score is not None else "n/a")
               + f". {elapsed:.0f} s wall, {cpu:.0f} s CPU in builds and tests (so on an "
               f"idle machine between {cpu / args.jobs:.0f} s, every one of --jobs "
               f"{args.jobs} cores busy, and {cpu:.0f} s, one).")
    write_reports(mutants, work, score, summary)
    print("\n" + summary)
    for m in unreviewed:
        print(f"SURVIVED {m.id}: {m.file}: {m.reason}\n    {m.pattern!r} -> {m.replacement!r}"
              f"\n    ran {ctest_regex(m.targets)}; kill it with a test, or add it to "
              f"{args.allowlist.name} with a reason", file=sys.stderr)
    for mid in stale:
        print(f"note: {mid} is on the allow-list but was killed: remove the entry",
              file=sys.stderr)
    print(f"report: {work / 'report.md'}")
    return 1 if (unreviewed or counts["invalid"]) else 0


if __name__ == "__main__":
    sys.exit(main())
