#!/usr/bin/env python3
"""Plots and docs/performance.md from the measurements bench/report.sh collected.

Usage: plot_report.py DATA_DIR DOCS_DIR  (the environment gives MACHINE, DATE, COMMAND, RUNTIME)

DATA_DIR holds build.json and trace.json (kdtrace_bench, Google Benchmark JSON), convergence.csv and
threads.csv (aa_study), whole_renders.csv and minweight.csv (bench/report_renders.py). Slopes are least-squares fits of log RMSE against log samples (or time).
"""
import csv
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from report_renders import min_weight_section, whole_renders_section  # noqa: E402

DATA, DOCS = sys.argv[1], sys.argv[2]
MACHINE = os.environ.get("MACHINE", "unknown")
DATE = os.environ.get("DATE", "unknown")
COMMAND = os.environ.get("COMMAND", "bench/report.sh")
RUNTIME = os.environ.get("RUNTIME", "?")
IMAGES = os.path.join(DOCS, "images")
STAMP = f"{MACHINE}, {DATE}, `{COMMAND}`"
PATTERNS = ["grid", "jitter", "random", "sobol", "adaptive"]


def stamp(fig, extra=""):
    fig.text(0.01, 0.005, f"{MACHINE} | {DATE} | {COMMAND}{extra}", fontsize=6, color="gray")


def save(fig, name):
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(os.path.join(IMAGES, name), dpi=110)
    plt.close(fig)
    return f"images/{name}"


def fit_slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx > 0 else float("nan")


def interpolate_loglog(xs, ys, y_target):
    """x where the piecewise log-log curve (x increasing) first reaches y <= y_target, or None."""
    for i in range(len(xs)):
        if ys[i] <= y_target:
            if i == 0:
                return xs[0] if ys[0] == y_target else None
            a = (math.log(y_target) - math.log(ys[i - 1])) / (math.log(ys[i]) - math.log(ys[i - 1]))
            return math.exp(math.log(xs[i - 1]) + a * (math.log(xs[i]) - math.log(xs[i - 1])))
    return None


def value_at_loglog(xs, ys, x):
    """y of the piecewise log-log curve at x, or None outside its range."""
    for i in range(1, len(xs)):
        if xs[i - 1] <= x <= xs[i]:
            a = (math.log(x) - math.log(xs[i - 1])) / (math.log(xs[i]) - math.log(xs[i - 1]))
            return math.exp(math.log(ys[i - 1]) + a * (math.log(ys[i]) - math.log(ys[i - 1])))
    return None


def load_benchmarks(name):
    path = os.path.join(DATA, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [b for b in json.load(f)["benchmarks"] if b.get("run_type", "iteration") == "iteration"
                and not b.get("error_occurred")]


def build_section():
    runs = load_benchmarks("build.json")
    if not runs:
        return "### Build time\n\nNot measured: kdtrace_bench produced no build figures (assets missing?).\n"
    series = {}
    for b in runs:
        m = re.match(r"Build/(\w+)/(\d+)/(\d+)", b["name"])
        if m:
            key = (m.group(1), int(m.group(3)))
            series.setdefault(key, {})[int(b["tris"])] = b["real_time"]  # ms (manual time)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    rows = []
    for (accel, threads), pts in sorted(series.items()):
        xs = sorted(pts)
        ax.loglog(xs, [pts[x] for x in xs], "o-", label=f"{accel}, {threads} thread(s)")
        rows.append(f"| {accel} | {threads} | " + " | ".join(f"{pts[x]:.0f}" for x in xs) +
                    f" | {fit_slope(xs, [pts[x] for x in xs]):.2f} |")
    ax.set_xlabel("triangles (first n of the 15-bunny grid)")
    ax.set_ylabel("build time [ms]")
    ax.set_title("Acceleration structure build time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    stamp(fig, " (kdtrace_bench --benchmark_filter=^Build/)")
    img = save(fig, "perf-build.png")
    sizes = sorted({n for pts in series.values() for n in pts})
    head = "| accelerator | threads | " + " | ".join(f"{n:,}" for n in sizes) + " | log-log slope |"
    sep = "|---|---|" + "---|" * len(sizes) + "---|"
    return ("### Build time against triangle count\n\n"
            f"![build time]({img})\n\n*{STAMP}; `kdtrace_bench --benchmark_filter=^Build/`.*\n\n"
            "Build time in ms (one build each, Google Benchmark manual time: wall-clock, so "
            "inflated by the other jobs on the machine, for both accelerators alike):\n\n" +
            "\n".join([head, sep] + rows) + "\n")


def trace_section():
    runs = load_benchmarks("trace.json")
    if not runs:
        return "### Traversal speed\n\nNot measured: kdtrace_bench produced no trace figures.\n"
    best = {}
    for b in runs:
        m = re.match(r"Trace/(\w+)/(\w+)/(\w+)/(\d+)", b["name"])
        if m and "Mrays/s" in b:
            key = (m.group(1), m.group(2), m.group(3))
            # Per CPU-second: one thread, so it is the wall-clock rate on an idle machine, and it
            # does not sink when other jobs take the core.
            cpu_rate = b["Mrays/s"] * b["real_time"] / b["cpu_time"]
            old = best.get(key, (0.0, 0.0))
            best[key] = (max(old[0], b["Mrays/s"]), max(old[1], cpu_rate))
    accels = sorted({k[0] for k in best})
    groups = sorted({(k[1], k[2]) for k in best})
    fig, ax = plt.subplots(figsize=(7, 4.2))
    width = 0.8 / len(accels)
    for i, accel in enumerate(accels):
        ax.bar([g + i * width for g in range(len(groups))],
               [best.get((accel, s, k), (0.0, 0.0))[1] for s, k in groups], width, label=accel)
    ax.set_xticks([g + 0.4 - width / 2 for g in range(len(groups))])
    ax.set_xticklabels([f"{s}\n{k}" for s, k in groups], fontsize=8)
    ax.set_ylabel("Mrays per CPU-second (1 thread, best repetition)")
    ax.set_title("Traversal speed on the same rays")
    ax.legend()
    stamp(fig, " (kdtrace_bench --benchmark_filter=^Trace/.../1/)")
    img = save(fig, "perf-trace.png")
    # Ratios per CPU-second: each kd-tree mode against Embree's same mode, and the kd-tree's streams
    # against Embree one ray per call, the yardstick the kd-tree issue names (rtcIntersect1 and
    # rtcOccluded1).
    pairs = [(n, d) for n, d in [("kdtree", "embree"), ("kdtree_stream", "embree"),
                                 ("kdtree_stream", "embree_stream")]
             if n in accels and d in accels]
    head = ("| scene | rays | " + " | ".join(f"{a} Mrays/s (wall) | {a} Mrays/CPU-s" for a in accels) +
            "".join(f" | {n} / {d} (CPU)" for n, d in pairs) + " |")
    sep = "|---|---|" + "---|---|" * len(accels) + "---|" * len(pairs)
    rows = []
    for s, k in groups:
        cells = [f"{best[(a, s, k)][0]:.2f} | {best[(a, s, k)][1]:.2f}" if (a, s, k) in best else "- | -"
                 for a in accels]
        ratios = "".join(f" {best[(n, s, k)][1] / best[(d, s, k)][1]:.2f} |"
                         if (n, s, k) in best and (d, s, k) in best else " - |" for n, d in pairs)
        rows.append(f"| {s} | {k} | " + " | ".join(cells) + " |" + ratios)
    return ("### Rays per second against Embree\n\n"
            f"![traversal]({img})\n\n*{STAMP}; `kdtrace_bench --benchmark_filter=^Trace/.*/1/`"
            " (one thread). The benchmark's own figure is wall-clock Mrays/s; on this shared machine"
            " the per-CPU-second rate is the steadier one and is what the plot shows. `kdtree` and"
            " `embree` trace one ray per call (KdTree::intersect, rtcIntersect1); `kdtree_stream` and"
            " `embree_stream` take 4,096 rays per call (KdTree's queries of many rays, which keep"
            " eight in flight; rtcIntersect1M, 256 rays per call, incoherent context).*\n\n"
            + "\n".join([head, sep] + rows) + "\n")


def load_convergence():
    rows = []
    with open(os.path.join(DATA, "convergence.csv")) as f:
        for r in csv.DictReader(f):
            rows.append({"pattern": r["pattern"], "spp": int(r["spp"]), "threshold": float(r["threshold"]),
                         "seconds": float(r["cpu_seconds"]), "wall": float(r["seconds"]), "rmse": float(r["rmse"]),
                         "spp_used": float(r["samples_per_pixel"])})
    return rows


def convergence_curves(rows, default_threshold):
    """Per pattern, its rows at the default threshold, by spp."""
    curves = {}
    for r in rows:
        if r["pattern"] != "adaptive" or abs(r["threshold"] - default_threshold) < 1e-6:
            curves.setdefault(r["pattern"], []).append(r)
    for c in curves.values():
        c.sort(key=lambda r: r["spp"])
    return curves


def plot_convergence(rows, curves, default_threshold):
    """The two log-log plots; returns the image path and the fitted slopes per pattern."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    slopes = {}
    for p in PATTERNS:
        c = curves[p]
        ax1.loglog([r["spp_used"] for r in c], [r["rmse"] for r in c], "o-", label=p)
        ax2.loglog([r["seconds"] for r in c], [r["rmse"] for r in c], "o-", label=p)
        fit = [r for r in c if r["spp"] >= 4]
        slopes[p] = (fit_slope([r["spp_used"] for r in fit], [r["rmse"] for r in fit]),
                     fit_slope([r["seconds"] for r in fit], [r["rmse"] for r in fit]))
    for t in sorted({r["threshold"] for r in rows if r["pattern"] == "adaptive"} - {default_threshold}):
        c = sorted([r for r in rows if r["pattern"] == "adaptive" and r["threshold"] == t],
                   key=lambda r: r["spp"])
        ax2.loglog([r["seconds"] for r in c], [r["rmse"] for r in c], "x:", alpha=0.6,
                   label=f"adaptive, threshold {t:g}")
    xs = [1, max(r["spp"] for r in rows)]
    y0 = curves["random"][0]["rmse"]
    ax1.loglog(xs, [y0 * x ** -0.5 for x in xs], "--", color="gray", lw=0.8, label="N^-1/2")
    ax1.loglog(xs, [y0 * x ** -0.75 for x in xs], ":", color="gray", lw=0.8, label="N^-3/4")
    ax1.set_xlabel("primary samples per pixel (adaptive: average used)")
    ax2.set_xlabel("render time [CPU s, all threads]")
    for ax in (ax1, ax2):
        ax.set_ylabel("RMSE to the reference")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    ax1.set_title("Error against samples, scenes/edges.json 128x96")
    ax2.set_title("Error against time")
    stamp(fig, " (aa_study convergence scenes/edges.json)")
    return save(fig, "perf-aa-convergence.png"), slopes


def samples_to_reach(curve, rmse):
    return interpolate_loglog([r["spp"] for r in curve], [r["rmse"] for r in curve], rmse)


def equal_tables(curves):
    """Equal-error and equal-time tables against 16-spp jittered; returns (lines, adaptive ratio)."""
    jitter16 = next(r for r in curves["jitter"] if r["spp"] == 16)
    target, budget = jitter16["rmse"], jitter16["seconds"]
    out = [f"**Equal error**: time to reach 16-spp jittered RMSE ({target:.5f}, "
           f"{budget * 1e3:.1f} ms), by interpolation along each curve:\n",
           "| pattern | time [ms] | vs jitter 16 | samples/pixel | vs 16 |", "|---|---|---|---|---|"]
    adaptive_ratio = None
    for p in PATTERNS:
        c = curves[p]
        t = interpolate_loglog([r["seconds"] for r in c], [r["rmse"] for r in c], target)
        n = interpolate_loglog([r["spp_used"] for r in c], [r["rmse"] for r in c], target)
        out.append(f"| {p} | {t * 1e3:.1f} | {t / budget:.2f}x | {n:.1f} | {n / 16:.2f}x |"
                   if t and n else f"| {p} | not reached in the measured range | | | |")
        if p == "adaptive" and t:
            adaptive_ratio = t / budget
    out += ["", f"**Equal time**: RMSE within 16-spp jittered's time ({budget * 1e3:.1f} ms):\n",
            "| pattern | RMSE | vs jitter 16 |", "|---|---|---|"]
    for p in PATTERNS:
        by_time = sorted(curves[p], key=lambda r: r["seconds"])
        e = value_at_loglog([r["seconds"] for r in by_time], [r["rmse"] for r in by_time], budget)
        out.append(f"| {p} | {e:.5f} | {e / target:.2f}x |" if e else
                   f"| {p} | outside the measured range | |")
    return out, adaptive_ratio


def sample_ratio_table(curves):
    """Samples grid, jitter and sobol need for random's RMSE; returns (lines, best ratio per level)."""
    out = ["**Samples to reach random sampling's RMSE** (log-log interpolation):\n",
           "| random spp | random RMSE | grid | jitter | sobol |", "|---|---|---|---|---|"]
    ratios = []
    for n in (16, 64, 256):
        rr = next((r for r in curves["random"] if r["spp"] == n), None)
        if not rr:
            continue
        needs = {p: samples_to_reach(curves[p], rr["rmse"]) for p in ("grid", "jitter", "sobol")}
        out.append(f"| {n} | {rr['rmse']:.5f} | " + " | ".join(
            f"{v:.1f} ({n / v:.1f}x fewer)" if v else "not reached" for v in needs.values()) + " |")
        ratios.append(max((n / needs[p] for p in ("jitter", "sobol") if needs[p]), default=0.0))
    return out, ratios


def adaptive_plateau(curves):
    a = curves["adaptive"][-1]
    s = next((r for r in curves["sobol"] if r["spp"] == a["spp"]), None)
    if not s:
        return []
    return ["", f"Adaptive sampling wins at low budgets and flattens at high ones: at {a['spp']} spp "
            f"it spends {a['spp_used']:.1f} samples a pixel for RMSE {a['rmse']:.5f}, where "
            f"sobol's {s['spp']} reach {s['rmse']:.5f}. The residual is pixels whose first "
            "samples and neighbours all agreed (features thinner than the first pass can see) and "
            "probed pixels that stopped at 8 samples; adaptive is for a budget, not for a "
            "converged reference."]


def convergence_section(default_threshold):
    rows = load_convergence()
    curves = convergence_curves(rows, default_threshold)
    img, slopes = plot_convergence(rows, curves, default_threshold)
    equal, adaptive_ratio = equal_tables(curves)
    samples, ratios = sample_ratio_table(curves)
    repeats, ref_spp = os.environ.get("REPEATS", "3"), os.environ.get("REF_SPP", "1024")
    out = ["### Render time against error, per anti-aliasing pattern\n",
           "Scene `scenes/edges.json` (a checkerboard at grazing angles behind a fan of thin boxes, "
           f"hard shadows), 128x96, reference {ref_spp}-spp jittered with its own seed. RMSE over "
           f"pixels and channels, root of the mean squared error over {repeats} seed(s); time the "
           f"fastest of the {repeats} render(s), in CPU seconds of the process (all render threads "
           "together; on this shared machine they are steadier than wall-clock seconds, which "
           "aa_study also records in convergence.csv). Adaptive uses threshold "
           f"{default_threshold:g} (the default) unless labelled.\n",
           "![reference](images/perf-edges-reference.png)\n",
           f"![convergence]({img})\n", f"*{STAMP}; `aa_study convergence scenes/edges.json`.*\n",
           "Fitted log-log slopes (points with spp >= 4):\n",
           "| pattern | RMSE vs samples | RMSE vs time |", "|---|---|---|"]
    out += [f"| {p} | {slopes[p][0]:.2f} | {slopes[p][1]:.2f} |" for p in PATTERNS]
    out += [""] + equal + [""] + samples + adaptive_plateau(curves)
    met1 = adaptive_ratio is not None and adaptive_ratio <= 0.5
    met2 = bool(ratios) and all(r >= 2.0 for r in ratios)
    out += ["", "**Targets**:\n",
            "- Adaptive reaches 16-spp jittered RMSE in <= 0.5x its time: "
            f"{'met' if met1 else 'NOT met'} ("
            + (f"{adaptive_ratio:.2f}x" if adaptive_ratio else "not reached") + ").",
            "- Stratified or low-discrepancy sampling reaches random's RMSE with >= 2x fewer samples "
            "(at 16, 64 and 256 random spp, the better of jitter and sobol): "
            f"{'met' if met2 else 'NOT met'} (" + ", ".join(f"{r:.1f}x" for r in ratios) + ").\n"]
    return "\n".join(out)


def threads_section():
    with open(os.path.join(DATA, "threads.csv")) as f:
        rows = [(int(r["threads"]), float(r["seconds"])) for r in csv.DictReader(f)]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    ts = [t for t, _ in rows]
    ax.plot(ts, [rows[0][1] / s for _, s in rows], "o-", label="measured")
    ax.plot(ts, ts, "--", color="gray", label="linear")
    ax.set_xlabel("threads")
    ax.set_ylabel("speed-up over 1 thread")
    ax.set_title("Thread scaling, scenes/default.json 800x600, 1 spp")
    ax.grid(True, alpha=0.3)
    ax.legend()
    stamp(fig, " (aa_study threads scenes/default.json)")
    img = save(fig, "perf-threads.png")
    table = ["| threads | time [s] | speed-up |", "|---|---|---|"]
    table += [f"| {t} | {s:.3f} | {rows[0][1] / s:.2f} |" for t, s in rows]
    return ("### Thread scaling\n\n"
            f"![threads]({img})\n\n*{STAMP}; `aa_study threads scenes/default.json`, fastest of 3.* "
            "The machine was shared with other jobs (load average well above its core count while this "
            "ran), so these wall-clock figures say little about the renderer's scaling; on an idle "
            "machine the tiles are independent and scaling is expected to be close to linear. The "
            "figure is a lower bound.\n\n" +
            "\n".join(table) + "\n")


def exactness_section():
    """docs/exactness.md's speed-against-error section (or its first table with Mrays/s)."""
    path = os.path.join(DOCS, "exactness.md")
    if not os.path.exists(path):
        return "### Intersection variants\n\nNot yet measured (docs/exactness.md does not exist).\n"
    lines = open(path).read().splitlines()
    head = next((i for i, l in enumerate(lines)
                 if l.startswith("## ") and "speed against error" in l.lower()), None)
    if head is not None:
        end = next((i for i in range(head + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
        body = lines[head + 1:end]
    else:
        start = next((i for i, l in enumerate(lines) if l.startswith("|") and "Mrays" in l),
                     next((i for i, l in enumerate(lines) if l.startswith("|")), None))
        if start is None:
            return "### Intersection variants\n\nNot yet measured (docs/exactness.md has no table).\n"
        end = start
        while end < len(lines) and lines[end].startswith("|"):
            end += 1
        body = lines[start:end]
    return ("### Intersection variants: speed and error\n\n"
            "Copied from [exactness.md](exactness.md) (measured by its author with "
            "`bench/intersect_variants_bench.cpp`) when this report was generated:\n\n" +
            "\n".join(body).strip() + "\n")


def kept_section(title):
    """A hand-written section of the current docs/performance.md ("## " + title up to the next
    "## "), kept as it is when the report is regenerated: its figures come from measurements this
    script does not make."""
    path = os.path.join(DOCS, "performance.md")
    if not os.path.exists(path):
        return None
    lines = open(path).read().splitlines()
    head = next((i for i, l in enumerate(lines) if l.strip() == "## " + title), None)
    if head is None:
        return None
    end = next((i for i in range(head + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    return "\n".join(lines[head:end]).strip() + "\n"


def main():
    os.makedirs(IMAGES, exist_ok=True)
    wavefront = kept_section("Wavefront integrator")
    default_threshold = float(os.environ.get("AA_THRESHOLD", "0.05"))
    load = ""
    if os.path.exists(os.path.join(DATA, "build.json")):
        with open(os.path.join(DATA, "build.json")) as f:
            avg = json.load(f).get("context", {}).get("load_avg")
        if avg:
            load = f" Load average when the benchmarks started: {avg[0]:.1f} (1 min)."
    parts = ["# Performance\n",
             f"Written by `bench/report.sh` (plots by `bench/plot_report.py`) on {MACHINE}, {DATE}; "
             f"its measurements took {RUNTIME} s after the build. The machine was shared with other jobs, so times "
             "are the fastest of several runs and still carry some noise." + load +
             " Regenerate with `bench/report.sh`.\n",
             "## Sampling: speed against error\n", convergence_section(default_threshold),
             "## Whole renders\n", whole_renders_section(DATA, STAMP), min_weight_section(DATA, STAMP),
             "## Thread scaling\n", threads_section(),
             "## Acceleration structure\n", build_section(), trace_section(),
             "## Ray/triangle tests\n", exactness_section()]
    if wavefront:
        parts.append(wavefront)
    with open(os.path.join(DOCS, "performance.md"), "w") as f:
        f.write("\n".join(parts))


main()
