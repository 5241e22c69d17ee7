#!/usr/bin/env python3
"""The table of bench/performance.sh: issue #20's five figures from the parts' outputs in one folder.

    performance_summary.py --dir OUT --commit C --repeats R

Reads OUT/yade/relaxed.csv, OUT/lammps/summary.csv, OUT/spatial-order.json (Google Benchmark), OUT/memory.log
and the 1-minute loads logged in OUT/*.log; writes OUT/summary.csv (one row per figure) and OUT/summary.md,
and prints the table. Each ratio is given over the repetitions (min-max), next to its target."""
import argparse
import csv
import json
import os
import re
import sys


def span(values, fmt="{:.2f}"):
    values = [v for v in values if v is not None]
    if not values:
        return "not measured"
    lo, hi = min(values), max(values)
    return fmt.format(lo) if fmt.format(lo) == fmt.format(hi) else fmt.format(lo) + "-" + fmt.format(hi)


def loads(path):
    if not os.path.exists(path):
        return []
    return [float(x) for x in re.findall(r"load (?:average: )?([0-9]+\.[0-9]+)", open(path).read())]


def yade_rows(d):
    path = os.path.join(d, "yade", "relaxed.csv")
    if not os.path.exists(path):
        return []
    rows = list(csv.DictReader(open(path)))
    ratio = [float(r["cpu_ratio"]) for r in rows]
    return [{
        "figure": "Yade 2023.02a / wetdem, relaxed DEM step, CPU",
        "workload": "10,000 spheres, radius ratio 2, 2 kPa, fusion reduce, table law both sides; bridges "
                    + "/".join(sorted({r["bridges_wetdem"] for r in rows})) + " (wetdem)",
        "values": "Yade " + span([float(r["yade_cpu_ms"]) for r in rows]) + " ms, wetdem "
                  + span([float(r["wetdem_cpu_ms"]) for r in rows]) + " ms (capillary hook "
                  + span([float(r["wetdem_capillary_ms"]) for r in rows]) + " ms)",
        "ratio": span(ratio, "{:.1f}") + "x",
        "target": ">= 25x",
        "met": "yes" if min(ratio) >= 25 else "no",
        "load": span(loads(os.path.join(d, "yade.log")), "{:.1f}"),
        "reps": str(len(rows)),
    }]


def lammps_rows(d):
    path = os.path.join(d, "lammps", "summary.csv")
    if not os.path.exists(path):
        return []
    rows = list(csv.DictReader(open(path)))
    by = {}
    for r in rows:
        by[(r["packing"], r["repetition"], r["code"], r["parallel"])] = r
    out = []
    for pk in sorted({r["packing"] for r in rows}, key=lambda p: int(re.sub(r"\D", "", p))):
        reps = sorted({r["repetition"] for r in rows if r["packing"] == pk})
        get = lambda rep, code, par, key: float(by[(pk, rep, code, par)][key]) if (pk, rep, code, par) in by else None
        n = int(re.sub(r"\D", "", pk))
        cpu = [get(x, "wetdem", "1", "cpu_ms_per_step") / get(x, "lammps", "1", "cpu_ms_per_step") for x in reps]
        ld = [float(r["load1"]) for r in rows if r["packing"] == pk]
        out.append({
            "figure": "wetdem / LAMMPS 20220106 gran/hooke/history, dry step, 1 thread / rank, CPU",
            "workload": f"{n:,} spheres, " + by[(pk, reps[0], "wetdem", "1")]["list_pairs"] + " pairs both",
            "values": "wetdem " + span([get(x, "wetdem", "1", "cpu_ms_per_step") for x in reps], "{:.3f}")
                      + " ms, LAMMPS " + span([get(x, "lammps", "1", "cpu_ms_per_step") for x in reps], "{:.3f}")
                      + " ms",
            "ratio": span(cpu) + "x", "target": "<= 1.0x", "met": "yes" if max(cpu) <= 1.0 else "no",
            "load": span(ld, "{:.1f}"), "reps": str(len(reps))})
        sw = [get(x, "wetdem", "1", "ms_per_step") / get(x, "wetdem", "2", "ms_per_step") for x in reps]
        sl = [get(x, "lammps", "1", "ms_per_step") / get(x, "lammps", "2", "ms_per_step") for x in reps]
        # The machine's ceiling for 2 workers (bench/lammps/run.sh): two 1-thread runs at once.
        ceiling = [2 * get(x, "wetdem", "1", "ms_per_step") / get(x, "wetdem-2x1", "2", "ms_per_step")
                   if get(x, "wetdem-2x1", "2", "ms_per_step") else None for x in reps]
        out.append({
            "figure": "wetdem 2 threads / 1 thread, dry step, wall",
            "workload": f"{n:,} spheres",
            "values": "wetdem " + span([get(x, "wetdem", "2", "ms_per_step") for x in reps], "{:.3f}")
                      + " ms on 2 threads; the machine's ceiling (two 1-thread runs at once) " + span(ceiling)
                      + "x; LAMMPS 2 ranks / 1: " + span(sl) + "x; per repetition "
                      + ", ".join(f"{v:.2f}" for v in sw) + "x, which is "
                      + ", ".join(f"{v / c:.2f}" if c else "?" for v, c in zip(sw, ceiling))
                      + " of that repetition's ceiling",
            "ratio": span(sw) + "x", "target": ">= 1.8x", "met": "yes" if min(sw) >= 1.8 else "no",
            "load": span(ld, "{:.1f}"), "reps": str(len(reps))})
    return out


def spatial_rows(d):
    path = os.path.join(d, "spatial-order.json")
    if not os.path.exists(path):
        return []
    bench = json.load(open(path))["benchmarks"]
    unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}
    ms = {}
    for b in bench:
        m = re.match(r"(Dry|Bridge)Order/N:1000000/input:([01])/order:([01])/", b["name"])
        if m:
            ms[(m.group(1), m.group(2), m.group(3))] = b["cpu_time"] * unit[b["time_unit"]] / b.get("batch", 1)
    out = []
    for family, what in (("Dry", "dry"), ("Bridge", "with bridges (table law, 2 kPa)")):
        keys = [(family, "0", "0"), (family, "0", "1"), (family, "1", "0"), (family, "1", "1")]
        if not all(k in ms for k in keys):
            continue
        coherent, coherent_sorted, shuffled, shuffled_sorted = (ms[k] for k in keys)
        r = shuffled_sorted / coherent_sorted  # the "random order within 10 % of sorted"
        out.append({
            "figure": "spatial order: random (shuffled) input / sorted input, both with the Morton sort, CPU per step",
            "workload": "1,000,000 spheres, " + what,
            "values": f"sorted {coherent_sorted:.0f} ms, random {shuffled_sorted:.0f} ms; without the sort: "
                      f"the tiles' coherent order {coherent:.0f} ms, random {shuffled:.0f} ms "
                      f"({shuffled / coherent:.2f}x); random with the sort / coherent without "
                      f"{shuffled_sorted / coherent:.2f}x",
            "ratio": f"{r:.2f}x", "target": "<= 1.10x", "met": "yes" if r <= 1.10 else "no",
            "load": span(loads(os.path.join(d, "spatial-order.log")) + loads(os.path.join(d, "run.log"))[-2:],
                         "{:.1f}"),
            "reps": "1"})
    return out


def memory_rows(d):
    path = os.path.join(d, "memory.log")
    if not os.path.exists(path):
        return []
    m = re.search(r"maximum resident set of the process: ([0-9.]+) MB", open(path).read())
    if not m:
        return []
    kb = float(m.group(1)) * 1e6 / 1e6 / 1e3  # MB over 1e6 particles, in KB per particle
    return [{
        "figure": "memory, peak resident set per particle",
        "workload": "1,000,000 spheres (sc 100^3), 3,000,000 bridges, relaxed skeleton with the DEM hook",
        "values": f"peak RSS {float(m.group(1)) / 1e3:.3f} GB",
        "ratio": f"{kb:.2f} KB", "target": "<= 1.5 KB", "met": "yes" if kb <= 1.5 else "no",
        "load": span(loads(path), "{:.1f}"), "reps": "1"}]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--commit", required=True)
    ap.add_argument("--repeats", required=True)
    a = ap.parse_args()
    rows = yade_rows(a.dir) + lammps_rows(a.dir) + spatial_rows(a.dir) + memory_rows(a.dir)
    if not rows:
        sys.exit("performance_summary.py: no part's output in " + a.dir)
    fields = ["figure", "workload", "values", "ratio", "target", "met", "load", "reps"]
    tmp = os.path.join(a.dir, "summary.csv.new")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, os.path.join(a.dir, "summary.csv"))
    lines = [f"wetdem {a.commit}, one run of bench/performance.sh, {a.repeats} repetitions where stated",
             "", "| figure | workload | measured | ratio | target | met | load | reps |",
             "|---|---|---|---|---|---|---|---|"]
    lines += ["| " + " | ".join(r[k] for k in fields) + " |" for r in rows]
    text = "\n".join(lines) + "\n"
    tmp = os.path.join(a.dir, "summary.md.new")
    open(tmp, "w").write(text)
    os.replace(tmp, os.path.join(a.dir, "summary.md"))
    print(text, end="")


if __name__ == "__main__":
    main()
