"""docs/performance.md's sections on whole renders, for bench/plot_report.py.

whole_renders.csv (bench/whole_renders.sh): one row per CLI run; a configuration's figure is the
median of its repeats, and every ratio compares medians from the same run of the script, whose
configurations alternate. minweight.csv (aa_study minweight): render time and error against the
exact image for each RenderSettings::minWeight.
"""
import csv
import os
import statistics


def _median_runs(rows):
    groups = {}
    for r in rows:
        key = (r["scene"], int(r["threads"]), r["integrator"], r["accel"])
        groups.setdefault(key, []).append(r)
    result = {}
    for key, runs in groups.items():
        rays = [sum(int(r[k]) for k in ("primary", "shadow", "reflection", "refraction"))
                for r in runs]
        result[key] = {
            "seconds": statistics.median(float(r["render_seconds"]) for r in runs),
            "rss_mb": statistics.median(int(r["max_rss_kb"]) for r in runs) / 1024.0,
            "rays": rays[0],
            "kinds": "/".join(runs[0][k] for k in ("primary", "shadow", "reflection", "refraction")),
            "skipped": sum(int(runs[0][k]) for k in
                           ("skipped_shadow", "skipped_reflection", "skipped_refraction")),
            "repeats": len(runs),
        }
    return result


def whole_renders_section(data_dir, stamp):
    path = os.path.join(data_dir, "whole_renders.csv")
    if not os.path.exists(path):
        return "### Whole renders\n\nNot measured in this report (no whole_renders.csv).\n"
    with open(path) as f:
        med = _median_runs(list(csv.DictReader(f)))
    scenes = list(dict.fromkeys(k[0] for k in med))
    lines = ["### Whole renders\n",
             f"*{stamp}; `bench/whole_renders.sh`: the CLI's own render time (loading and building "
             "excluded), median of the repeats, configurations alternated; peak memory of the whole "
             "process (GNU time). The ratio is against the first configuration of the same scene and "
             "thread count.*\n",
             "| scene | threads | integrator | accelerator | time [s] | ratio | Mrays/s | peak MB | "
             "rays primary/shadow/reflection/refraction | skipped |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for scene in scenes:
        for threads in (1, 2):
            keys = [k for k in med if k[0] == scene and k[1] == threads]
            if not keys:
                continue
            base = med[keys[0]]["seconds"]
            for k in keys:
                m = med[k]
                lines.append(f"| {scene} | {threads} | {k[2]} | {k[3]} | {m['seconds']:.3f} | "
                             f"{m['seconds'] / base:.2f} | {m['rays'] / m['seconds'] / 1e6:.2f} | "
                             f"{m['rss_mb']:.0f} | {m['kinds']} | {m['skipped']} |")
    scaling = []
    for scene in scenes:
        for k1 in [k for k in med if k[0] == scene and k[1] == 1]:
            k2 = (k1[0], 2, k1[2], k1[3])
            if k2 in med:
                scaling.append(f"{scene} {k1[2]} + {k1[3]}: "
                               f"{med[k1]['seconds'] / med[k2]['seconds']:.2f}×")
    if scaling:
        lines.append("\nTwo threads against one: " + "; ".join(scaling) + ".")
    return "\n".join(lines) + "\n"


def min_weight_section(data_dir, stamp):
    path = os.path.join(data_dir, "minweight.csv")
    if not os.path.exists(path):
        return "### Minimum path weight\n\nNot measured in this report (no minweight.csv).\n"
    with open(path) as f:
        rows = list(csv.DictReader(f))
    scene = open(os.path.join(data_dir, "minweight.scene")).read().strip() \
        if os.path.exists(os.path.join(data_dir, "minweight.scene")) else "the scene"
    exact = float(rows[0]["seconds"])
    lines = ["### Minimum path weight: speed against error\n",
             f"*{stamp}; `aa_study minweight` on {scene}: fastest of the repeats. `--min-weight W` "
             "leaves untraced the reflection and refraction rays whose path weight (the product of "
             "the k_r and k_t along the path) is below W in every channel; the error is against "
             "the exact image (W = 0), as RMSE of the linear values and as the largest difference "
             "of one 8-bit channel of the PNG.*\n",
             "| W | time [s] | time ratio | rays | secondary rays | RMSE | max 8-bit difference |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['min_weight']} | {float(r['seconds']):.3f} | "
                     f"{float(r['seconds']) / exact:.2f} | {r['rays']} | {r['secondary_rays']} | "
                     f"{float(r['rmse']):.5f} | {r['max_8bit_difference']} |")
    return "\n".join(lines) + "\n"
