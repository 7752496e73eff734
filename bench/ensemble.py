"""Ensembles of runs per resolution (bench/diameter_sweep.sh, bench/pullout_accuracy.sh): each
resolution's mean key numbers with their standard errors, and the means' relative difference from
the finest resolution's with the standard error of that difference."""
import math


def mean_and_error(values):
    """The mean and its standard error (0 for a single run)."""
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, 0.0
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1) / len(values))


def write_ensembles(runs, size_key, keys, csv_path, size_cells, describe):
    """Groups `runs` (dicts of numbers) by `size_key`, coarsest (largest) first, and writes one CSV
    row per size: `size_cells(row)` (a dict of leading columns), then per key its mean, standard
    error, difference from the finest mean and that difference's standard error; prints a line per
    size beginning with `describe(row)`."""
    rows = []
    for size in sorted({r[size_key] for r in runs}, reverse=True):
        group = [r for r in runs if r[size_key] == size]
        row = {size_key: size, "runs": len(group), "grains": sum(r["grains"] for r in group) / len(group),
               "dt_s": group[0]["dt_s"], "wall_s": sum(r["wall_s"] for r in group) / len(group)}
        for k in keys:
            row[k], row[k + "_se"] = mean_and_error([r[k] for r in group])
        rows.append(row)
    if not rows:
        return
    fine = rows[-1]
    with open(csv_path, "w") as f:
        lead = size_cells(fine)
        f.write(",".join(lead) + "," + ",".join(f"{k},{k}_se,{k}_difference,{k}_difference_se" for k in keys) + "\n")
        for r in rows:
            cells = list(size_cells(r).values())
            text = describe(r)
            for k in keys:
                diff = r[k] / fine[k] - 1
                # both means' errors; the finest's alone on its own row
                se = (abs(r[k] / fine[k]) * math.hypot(r[k + "_se"] / r[k], fine[k + "_se"] / fine[k])
                      if r is not fine else r[k + "_se"] / abs(r[k]))
                cells += [f"{r[k]:.6g}", f"{r[k + '_se']:.3g}", f"{diff:.4g}", f"{se:.3g}"]
                text += f"  {k} {r[k]:.4g} +- {r[k + '_se']:.2g} ({100 * diff:+.1f} +- {100 * se:.1f} %)"
            f.write(",".join(cells) + "\n")
            print(text)
