#!/usr/bin/env python3
"""Issue #15's question on the 3-seed result of a paper-size study (docs/platform-study.md).

    python3 criterion.py STUDY_DIR PAPER_CSV...   (STUDY_DIR: the study's work or output folder, with study.csv)

For every sample of the paper files (reference/paper/table1-psd*.csv or table2-sample-*.csv) and both fits:
the mean +- sd [min, max] of alpha and n over the seeds of each reading (and over seeds x numberings, and seeds x
MaxMe 4-16 and auto, of the emulation), the deviation of the mean from the paper (alpha in %, n absolute), and whether it meets the
criterion "n within 0.3 of the paper and alpha within 20 %"; then Sr and the bridges at the first suction
and, for the emulation, the bridge count against wetdem's network. Reads only; prints Markdown.
"""
import csv
import math
import statistics
import sys

READINGS = ["platform", "platform-numbering", "platform-m4", "platform-m6", "platform-m8", "platform-m12", "platform-m16",
            "platform-maxme", "platform-toroidal", "physical", "physical-m8", "physical-toroidal-m8"]
NUMBERING = ["platform", "platform-generation", "platform-shuffled"]
MAXME = ["platform", "platform-m4", "platform-m6", "platform-m8", "platform-m12", "platform-m16"]  # auto, 4-16


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def band(values):
    mean = statistics.fmean(values)
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return mean, sd, min(values), max(values)


def fmt(b, digits=3):
    mean, sd, lo, hi = b
    return f"{mean:.{digits}g} ± {sd:.2g} [{lo:.{digits}g}, {hi:.{digits}g}]"


def main():
    study = rows_of(sys.argv[1] + "/study.csv")
    key = list(study[0].keys())[1]
    paper = {}
    for p in sys.argv[2:]:
        for r in rows_of(p):
            paper[r[list(r.keys())[0]]] = (float(r["alpha_per_cm"]), float(r["n"]))

    def members(sample, reading, fit):
        names = {"platform-numbering": NUMBERING, "platform-maxme": MAXME}.get(reading, [reading])
        return [r for r in study if r[key] == sample and r["reading"] in names and r["fit"] == fit]

    # The paper's layout: one row per reading and fit, one column per sample, "alpha / n" as mean +- sd.
    samples = list(paper)
    print("| reading, fit | " + " | ".join(samples) + " |")
    print("|---|" + "---|" * len(samples))
    print("| **paper** | " + " | ".join(f"{a:g} / {n:g}" for a, n in paper.values()) + " |")
    for reading in READINGS:
        for fit in ("free", "sr"):
            cells = []
            for sample in samples:
                m = members(sample, reading, fit)
                if not m:
                    cells.append("-")
                    continue
                a = band([float(r["alpha_per_cm"]) for r in m])
                n = band([float(r["n"]) for r in m])
                cells.append(f"{a[0]:.3g} ± {a[1]:.1g} / {n[0]:.3g} ± {n[1]:.1g} ({len(m)})")
            label = "Theta = Sr" if fit == "sr" else "free"
            print(f"| {reading}, {label} | " + " | ".join(cells) + " |")
    print()
    print("| sample | fit | reading | runs | alpha (1/cm) | alpha - paper | n | n - paper | criterion |")
    print("|---|---|---|---|---|---|---|---|---|")
    for sample, (pa, pn) in paper.items():
        for fit in ("free", "sr"):
            for reading in READINGS:
                m = members(sample, reading, fit)
                if not m:
                    continue
                a = band([float(r["alpha_per_cm"]) for r in m])
                n = band([float(r["n"]) for r in m])
                da, dn = (a[0] - pa) / pa, n[0] - pn
                ok = abs(da) <= 0.2 and abs(dn) <= 0.3
                print(f"| {sample} | {fit} | {reading} | {len(m)} | {fmt(a)} | {100 * da:+.0f} % | {fmt(n)} | "
                      f"{dn:+.2f} | {'inside' if ok else 'outside'} |")
    print()
    print("| sample | reading | Sr at the first suction | bridges at the first suction | bridges / physical |")
    print("|---|---|---|---|---|")
    for sample in paper:
        phys = statistics.fmean(float(r["bridges_first"]) for r in members(sample, "physical", "free"))
        for reading in ("platform", "platform-m8", "physical"):
            m = members(sample, reading, "free")
            if not m:
                continue
            sr = band([float(r["saturation_first"]) for r in m])
            br = band([float(r["bridges_first"]) for r in m])
            ratio = br[0] / phys if phys > 0 and not math.isnan(phys) else float("nan")
            print(f"| {sample} | {reading} | {fmt(sr, 4)} | {fmt(br, 5)} | {ratio:.3f} |")


if __name__ == "__main__":
    main()
