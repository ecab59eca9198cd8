#!/usr/bin/python3
"""The report of a campaign folder: DIR/report.html with PNG figures in DIR/report/.

    campaign_report.py DIR --thresholds DIR/report/thresholds.json

Called by `ppsbed report DIR`, which first merges finished runs into the catalogue and
writes the PPS threshold distances (the activation threshold's crossing of each run's
valences, core/pps's crossingDistance — the code of `ppsbed pps curve`). Figures
(matplotlib, Agg): contact rate with 95 % Wilson intervals per condition; CDF of the
minimum clearance per approaching human part, avoidance on vs off; onset distances against
the threshold distances; contact rate over approach direction and over direction × speed;
and the 10 worst runs with the command that replays each with video. No network: the page
holds only relative links to its PNGs.
"""
import argparse
import html
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import ppsbed  # noqa: E402


def condition_columns(runs):
    return [c for c in ("human_part", "robot_part", "perception", "avoidance", "mocap_clip")
            if c in runs and runs[c].nunique(dropna=True) > 1]


def label_of(row, cols):
    parts = []
    for c in cols:
        v = row[c]
        parts.append(("avoid on" if v else "avoid off") if c == "avoidance" else str(v))
    return " / ".join(parts) if parts else "all runs"


def fig_contact_rate(runs, out):
    cols = condition_columns(runs)
    groups = runs.groupby(cols, dropna=False) if cols else [((), runs)]
    labels, rates, lo, hi, ns = [], [], [], [], []
    for _, g in groups:
        k, n = int((g["contacts"] > 0).sum()), len(g)
        a, b = ppsbed.wilson_interval(k, n)
        labels.append(label_of(g.iloc[0], cols))
        rates.append(k / n)
        # Clamped: at k = 0 or k = n a bound equals the rate up to rounding (-1e-17).
        lo.append(max(0.0, k / n - a))
        hi.append(max(0.0, b - k / n))
        ns.append(n)
    fig, ax = plt.subplots(figsize=(max(5, 1.1 * len(labels) + 2), 4))
    x = np.arange(len(labels))
    ax.bar(x, rates, color="#d62728", alpha=0.75)
    ax.errorbar(x, rates, yerr=[lo, hi], fmt="none", ecolor="black", capsize=4)
    for i, n in enumerate(ns):
        ax.text(i, 1.02, f"n={n}", ha="center", fontsize=8)
    ax.set_xticks(x, labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylim(0, 1.1)
    ax.set_ylabel("contact rate (95 % Wilson)")
    ax.set_title("Runs with a contact, per condition")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return list(zip(labels, ns, rates, [r - l for r, l in zip(rates, lo)], [r + h for r, h in zip(rates, hi)]))


# The capsules of each approaching part (an elbow is where upper arm and forearm meet).
CAPSULES = {"l_elbow": ("l_upper_arm", "l_forearm"), "r_elbow": ("r_upper_arm", "r_forearm")}


def part_clearance(row, part):
    caps = CAPSULES.get(part, (part,))
    cols = [c for c in row.index if c.startswith("dmin__") and c.split("__")[-1] in caps]
    vals = [row[c] for c in cols if row[c] is not None and not np.isnan(row[c])]
    return min(vals) if vals else np.nan


def human_parts_of(runs):
    if "human_part" in runs:
        return sorted(runs["human_part"].dropna().unique())
    return ["l_hand", "r_hand", "head"]


def fig_clearance_cdf(runs, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    for i, part in enumerate(human_parts_of(runs)):
        sub = runs[runs["human_part"] == part] if "human_part" in runs else runs
        for avoid, style in ((True, "-"), (False, "--")):
            s = sub[sub["avoidance"] == avoid] if "avoidance" in sub else (sub if avoid else sub.iloc[0:0])
            d = np.sort([part_clearance(r, part) for _, r in s.iterrows()])
            d = d[~np.isnan(d)]
            if len(d) == 0:
                continue
            ax.step(d, np.arange(1, len(d) + 1) / len(d), style, where="post", color=f"C{i}",
                    label=f"{part}, avoidance {'on' if avoid else 'off'} (n={len(d)})")
    ax.axvline(0, color="grey", lw=0.8)
    ax.set_xlabel("minimum clearance to the robot (m; < 0: penetration)")
    ax.set_ylabel("fraction of runs ≤ x")
    ax.set_title("Minimum clearance per approaching human part")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def onset_distances(runs):
    """Per run, the onset's PPS distance (episodes) or else the true clearance at onset."""
    if "first_onset_pps_d_m" in runs and runs["first_onset_pps_d_m"].notna().any():
        return runs["first_onset_pps_d_m"].astype(float), "PPS distance at onset (m)"
    vals = []
    for _, r in runs.iterrows():
        part = r.get("human_part", "l_hand")
        key = "avoidance_onset_m__" + ("l_hand" if part == "l_elbow" else "r_hand" if part == "r_elbow" else part)
        vals.append(r.get(key, np.nan))
    return np.array(vals, dtype=float), "true clearance at the onset (m; summary.json avoidance_onset_m)"


def fig_onset(runs, thresholds, out):
    d, xlabel = onset_distances(runs)
    fig, ax = plt.subplots(figsize=(6, 4))
    d = np.asarray(d, dtype=float)
    ok = d[~np.isnan(d)]
    if len(ok):
        ax.hist(ok, bins=min(30, max(5, len(ok) // 3)), color="#1f77b4", alpha=0.8, label=f"onsets (n={len(ok)})")
    for i, (valence, dist) in enumerate(sorted(thresholds.items(), key=lambda kv: float(kv[0]))):
        if dist is not None:
            ax.axvline(dist, color=f"C{i + 1}", ls="--", label=f"PPS threshold distance, valence {float(valence):+g}: {dist:.2f} m")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("runs")
    ax.set_title(f"Avoidance onsets ({int(np.isnan(d).sum())} runs without one)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def rate_map(ax, runs, xcol, ycol, title):
    x, y = runs[xcol].astype(float), runs[ycol].astype(float)
    xb = np.linspace(x.min(), x.max() + 1e-9, 7)
    yb = np.linspace(y.min(), y.max() + 1e-9, 6)
    hit = np.histogram2d(x, y, bins=[xb, yb], weights=(runs["contacts"] > 0).astype(float))[0]
    n = np.histogram2d(x, y, bins=[xb, yb])[0]
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = np.where(n > 0, hit / n, np.nan)
    im = ax.pcolormesh(xb, yb, rate.T, cmap="Reds", vmin=0, vmax=1, shading="flat")
    for i in range(len(xb) - 1):
        for j in range(len(yb) - 1):
            if n[i, j]:
                ax.text(0.5 * (xb[i] + xb[i + 1]), 0.5 * (yb[j] + yb[j + 1]), f"{int(hit[i, j])}/{int(n[i, j])}",
                        ha="center", va="center", fontsize=7)
    ax.set_xlabel(xcol)
    ax.set_ylabel(ycol)
    ax.set_title(title, fontsize=9)
    return im


def fig_direction_map(runs, out):
    panels = [(a, b) for a, b in (("azimuth_deg", "elevation_deg"), ("azimuth_deg", "speed"))
              if a in runs and b in runs and runs[a].nunique() > 1 and runs[b].nunique() > 1]
    fig, axes = plt.subplots(1, max(1, len(panels)), figsize=(5.5 * max(1, len(panels)), 4), squeeze=False)
    im = None
    for ax, (a, b) in zip(axes[0], panels):
        im = rate_map(ax, runs, a, b, f"contacts/runs over {a} × {b}")
    if not panels:
        axes[0][0].text(0.5, 0.5, "no sampled approach direction in this campaign", ha="center")
        axes[0][0].set_axis_off()
    if im is not None:
        fig.colorbar(im, ax=axes[0].tolist(), label="contact rate")
    fig.savefig(out, dpi=100)
    plt.close(fig)


def worst_runs(runs, folder, k=10):
    done = runs[runs["min_clearance_m"].notna()].sort_values(["min_clearance_m", "idx"]).head(k)
    rows = []
    params = [c for c in ("human_part", "robot_part", "azimuth_deg", "elevation_deg", "speed", "avoidance",
                          "perception", "mocap_clip") if c in runs]
    for _, r in done.iterrows():
        cmd = (f"ppsbed run {os.path.join(folder, 'runs', r['id'], 'config.yaml')} --video "
               f"--out {os.path.join(folder, 'replay', r['id'])}")
        rows.append((r["id"], ", ".join(f"{c}={r[c]}" for c in params), r["min_clearance_m"],
                     r.get("min_clearance_pair", ""), int(r["contacts"]), cmd))
    return rows


PAGE = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>{title}</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:1100px}} img{{max-width:100%;border:1px solid #ddd}}
table{{border-collapse:collapse;font-size:13px}} td,th{{border:1px solid #ccc;padding:3px 6px}} code{{font-size:12px}}</style>
</head><body>
<h1>{title}</h1>
<p>{summary}</p>
<p id="status">figures: checking</p>
<h2>Contact rate per condition</h2><img src="report/contact_rate.png" alt="contact rate">
{rate_table}
<h2>Minimum clearance, avoidance on vs off</h2><img src="report/clearance_cdf.png" alt="clearance CDF">
<h2>Onset distances and the PPS threshold distances</h2><img src="report/onset.png" alt="onsets">
<h2>Where the avoidance fails: contact rate over direction and speed</h2><img src="report/direction_map.png" alt="map">
<h2>The 10 worst runs</h2>
{where}<table><tr><th>run</th><th>parameters</th><th>min clearance (m)</th><th>pair</th><th>contacts</th><th>replay with video</th></tr>
{worst}
</table>
<script>
// Says whether every figure loaded (the headless-browser test reads it).
window.addEventListener("load", function () {{
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; ++i) if (imgs[i].complete && imgs[i].naturalWidth > 0) ++ok;
  document.getElementById("status").textContent = "figures loaded: " + ok + "/" + imgs.length;
}});
</script>
</body></html>
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--thresholds", required=True)
    a = ap.parse_args()
    runs = ppsbed.load_catalog(a.folder)
    done = runs[runs["status"] == "done"].copy()
    if done.empty:
        print(f"{a.folder}: no finished run to report on", file=sys.stderr)
        return 2
    figs = os.path.join(a.folder, "report")
    os.makedirs(figs, exist_ok=True)
    with open(a.thresholds) as f:
        thresholds = json.load(f)
    rates = fig_contact_rate(done, os.path.join(figs, "contact_rate.png"))
    fig_clearance_cdf(done, os.path.join(figs, "clearance_cdf.png"))
    fig_onset(done, thresholds["valence_to_distance_m"], os.path.join(figs, "onset.png"))
    fig_direction_map(done, os.path.join(figs, "direction_map.png"))
    rate_table = "<table><tr><th>condition</th><th>runs</th><th>contact rate</th><th>95 % Wilson</th><th>median min clearance (m)</th></tr>"
    cols = condition_columns(done)
    medians = [g["min_clearance_m"].median() for _, g in (done.groupby(cols, dropna=False) if cols else [((), done)])]
    for (label, n, rate, lo, hi), med in zip(rates, medians):
        rate_table += f"<tr><td>{html.escape(label)}</td><td>{n}</td><td>{rate:.2f}</td><td>{lo:.2f}–{hi:.2f}</td><td>{med:.4f}</td></tr>"
    rate_table += "</table>"
    worst = "\n".join(
        f"<tr><td>{i}</td><td>{html.escape(p)}</td><td>{d:.4f}</td><td>{html.escape(str(pair))}</td><td>{c}</td><td><code>{html.escape(cmd)}</code></td></tr>"
        # The folder as it was given: tools/campaigns gives it relative to the repository root,
        # so the committed reports' commands work from any clone's root.
        for i, p, d, pair, c, cmd in worst_runs(done, os.path.normpath(a.folder)))
    n_fail = int((runs["status"] == "failed").sum())
    summary = (f"{len(done)} runs done, {n_fail} failed, {len(runs) - len(done) - n_fail} not run; "
               f"{int((done['contacts'] > 0).sum())} with a contact. Catalogue: catalog.sqlite (view <code>runs</code>).")
    with open(os.path.join(a.folder, "report.html"), "w") as f:
        f.write(PAGE.format(title=html.escape("Campaign " + os.path.basename(os.path.abspath(a.folder))),
                            summary=summary, rate_table=rate_table, worst=worst,
                            where="" if os.path.isabs(a.folder) else
                            "<p>The replay commands run from the folder that <code>ppsbed report</code> ran in "
                            "(for tools/campaigns' reports, the repository's root).</p>\n"))
    with open(os.path.join(figs, "summary.csv"), "w") as f:
        f.write("condition,runs,contact_rate,wilson_lo,wilson_hi,median_min_clearance_m\n")
        for (label, n, rate, lo, hi), med in zip(rates, medians):
            f.write(f"\"{label}\",{n},{rate:.4f},{lo:.4f},{hi:.4f},{med:.5f}\n")
    print(os.path.join(a.folder, "report.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
