#!/usr/bin/python3
"""Figure panels of one ppsbed run folder, after the paper's Fig. 4-6 (exp_all_normal,
exp_all_dif, exp_all_circle).

    /usr/bin/python3 tools/plot/plot_run.py RUN_DIR [--out DIR] [--only NAME ...] [--dpi N]

Reads RUN_DIR/timeseries.csv (one row per control period), events.csv and config.yaml and
writes, in DIR (default RUN_DIR/figures):

  distance_activation.png  per robot part of the controlled arm (hand = end-effector,
                           forearm = elbow): per human hand and head the paper's distance
                           (PPS field input, solid), the true clearance (dotted) and the
                           threshold distance of the run's own valence (dashed), left axis;
                           a_pps shaded on the right axis with its threshold; not clipped
  joint_velocities.png     one panel per arm joint: commanded velocity inside the adapted
                           bounds (shaded), nominal bounds dashed (deg/s)
  ee_error.png             end-effector error (to the filtered and to the raw reference)
  clearance.png            minimum clearance per human body part over the robot's parts,
                           ISO/TS 15066 protective separation distance S_p and margin
  overview.png             the paper's layout: two distance-activation panels, the two
                           joints whose bounds shrank most, the end-effector error
  perception.png           (runs with camera perception: perception.csv) per hand and the
                           head: the 3D error of what the PPS got (measured or held) while
                           the part was visible, the frames it was in view but nothing was
                           passed (missed), those it was only partly in the image, those its
                           truth was hidden and a guess was passed (counted, with how many
                           were 0.25 m or more off), and the true range from the eye

Exit status 2 on bad input (not a run folder, no rows), 3 if matplotlib is missing.
"""
import argparse
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
except ImportError as e:  # pragma: no cover - depends on the machine
    sys.stderr.write("plot_run.py: %s: install the Debian package python3-matplotlib\n" % e)
    sys.exit(3)

FIGURES = ["distance_activation", "joint_velocities", "ee_error", "clearance", "overview"]
THRESHOLD = 0.2
HUMAN_COLOURS = {"l_hand": "tab:blue", "r_hand": "tab:cyan", "head": "tab:orange"}
PPS_GREEN = "#7fcf7f"
RAD2DEG = 180.0 / math.pi
# Clearance figure: the parts the paper talks about drawn strong, the others thin (right side dashed).
STRONG_PARTS = {"head", "l_hand", "r_hand", "torso"}
PART_COLOURS = {"head": "tab:orange", "neck": "#e8a25c", "torso": "tab:brown", "l_upper_arm": "tab:green",
                "r_upper_arm": "tab:green", "l_forearm": "tab:purple", "r_forearm": "tab:purple",
                "l_hand": "tab:blue", "r_hand": "tab:cyan", "l_thigh": "tab:gray", "r_thigh": "tab:gray",
                "l_shank": "tab:olive", "r_shank": "tab:olive"}


class BadInput(Exception):
    pass


def read_csv(path):
    """Columns of a CSV file as {name: list of strings}."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise BadInput("%s: cannot read: %s" % (path, e.strerror))
    if not rows:
        raise BadInput("%s: empty file" % path)
    header, body = rows[0], rows[1:]
    cols = {h: [] for h in header}
    for r in body:
        for h, v in zip(header, r):
            cols[h].append(v)
    return cols


def numeric(cols, name):
    def conv(v):
        try:
            return float(v)
        except ValueError:
            return float("nan")
    return np.array([conv(v) for v in cols[name]], dtype=float)


class Run:
    def __init__(self, run_dir):
        self.dir = run_dir
        ts = os.path.join(run_dir, "timeseries.csv")
        if not os.path.exists(ts):
            raise BadInput("%s: not a run folder (no timeseries.csv)" % run_dir)
        self.cols = read_csv(ts)
        if "t" not in self.cols:
            raise BadInput("%s: no column 't'" % ts)
        self.t = numeric(self.cols, "t")
        if self.t.size < 2:
            raise BadInput("%s: fewer than two rows: nothing to plot" % ts)
        self.joints = [c[len("q_"):] for c in self.cols if c.startswith("q_")]
        arm = [j for j in self.joints if not j.startswith("torso")]
        self.side = "r" if arm and all(j.startswith("r_") for j in arm) else "l"
        self.arm_joints = [j for j in arm if j.startswith(self.side + "_")]
        self.name = os.path.basename(os.path.normpath(run_dir))
        self.valence = {}
        self.config = {}
        self.threshold = THRESHOLD
        self.scenario = self.name
        cfg = os.path.join(run_dir, "config.yaml")
        try:
            import yaml
            with open(cfg) as f:
                doc = yaml.safe_load(f) or {}
            self.config = doc
            self.scenario = doc.get("name", self.name)
            self.valence = ((doc.get("perception") or {}).get("valence")) or {}
            self.threshold = float((doc.get("pps") or {}).get("threshold", THRESHOLD))
        except Exception:  # config is only used for labels and thresholds
            pass
        self.thresholds = run_thresholds(self)
        self.events = []
        ev = os.path.join(run_dir, "events.csv")
        if os.path.exists(ev):
            e = read_csv(ev)
            for t, k, d in zip(e.get("t", []), e.get("kind", []), e.get("detail", [])):
                try:
                    self.events.append((float(t), k, d))
                except ValueError:
                    pass

    def has(self, name):
        return name in self.cols

    def col(self, name):
        return numeric(self.cols, name)

    def title(self, what):
        return "%s — %s" % (self.scenario, what)


def shade_active(ax, t, active, colour="#cde8cd", label=None):
    """Shades the intervals where `active` (0/1) is 1."""
    on = np.nan_to_num(active) > 0.5
    start = None
    for i, v in enumerate(on):
        if v and start is None:
            start = t[i]
        if (not v or i == len(on) - 1) and start is not None:
            ax.axvspan(start, t[i], color=colour, alpha=0.5, lw=0, label=label)
            label = None
            start = None


def parzen_profile(path):
    """The activation curve a(d) of a profile file (models/pps/profiles/*.yaml), by the formula
    of core/pps/profile.hpp: f(d) = sum_i v_i exp(-(d - c_i)^2 / 2 sigma^2), normalised to a
    maximum of 1 over `normalisation_points` points of the extent; 0 outside the extent."""
    import yaml
    with open(path) as f:
        doc = yaml.safe_load(f)
    lo, hi = doc["receptive_field"]["extent_m"]
    bins = np.array(doc["bins"], dtype=float)
    sigma = float(doc.get("parzen_sigma_m", (hi - lo) / len(bins)))
    centres = lo + np.arange(len(bins)) * (hi - lo) / len(bins)

    def f(d):
        d = np.atleast_1d(np.asarray(d, dtype=float))
        return (bins[None, :] * np.exp(-(d[:, None] - centres[None, :]) ** 2 / (2 * sigma ** 2))).sum(axis=1)
    scale = 1.0 / f(np.linspace(lo, hi, int(doc.get("normalisation_points", 200)))).max()
    return lambda d: np.where((np.asarray(d) >= lo) & (np.asarray(d) <= hi), f(d) * scale, 0.0), hi


def threshold_distance(path, valence, threshold=THRESHOLD):
    """The smallest d >= 0 where a(d) (1 + valence) falls below the threshold (0.1 mm scan,
    then bisection), or None."""
    a, hi = parzen_profile(path)
    d = np.arange(0.0, hi, 1e-4)
    below = np.nonzero(a(d) * (1 + valence) < threshold)[0]
    if below.size == 0 or below[0] == 0:
        return None
    x0, x1 = d[below[0] - 1], d[below[0]]
    for _ in range(40):
        m = 0.5 * (x0 + x1)
        if a(m)[0] * (1 + valence) < threshold:
            x1 = m
        else:
            x0 = m
    return 0.5 * (x0 + x1)


def profile_path(run):
    """The run's activation profile file: config.yaml pps.profile (a file stem) in pps.models_dir
    (empty: the repository's models/pps)."""
    pps = run.config.get("pps") or {}
    name = str(pps.get("profile", "hri2018"))
    models = str(pps.get("models_dir") or "")
    if not models:
        src = os.environ.get("PPSBED_SOURCE_DIR") or os.path.join(os.path.dirname(__file__), "..", "..")
        models = os.path.join(src, "models", "pps")
    return os.path.join(models, "profiles", name + ".yaml")


def run_thresholds(run):
    """{keypoint: (valence, threshold distance)} for the hands and the head, from the run's
    own valences (config.yaml perception.valence; 0 where not given)."""
    out = {}
    path = profile_path(run)
    for kp in ("l_hand", "r_hand", "head"):
        v = float(run.valence.get(kp, 0.0)) if isinstance(run.valence, dict) else 0.0
        try:
            out[kp] = (v, threshold_distance(path, v, run.threshold))
        except (OSError, KeyError, ValueError, TypeError):
            out[kp] = (v, None)
    return out


def distance_activation_panel(ax, run, part, legend=True):
    """Per human keypoint (hands, head) near one robot skin part: the paper's distance (the
    PPS field input of the taxels that see it; solid), the true surface clearance (dotted)
    and the threshold distance of the run's own valence for that keypoint (dashed), all on
    the left axis; a_pps shaded on the right axis with its threshold. Nothing is clipped."""
    ax2 = ax.twinx()
    skin = "a_pps_" + part
    amax = 1.0
    if run.has(skin):
        a = np.nan_to_num(run.col(skin))
        amax = max(amax, float(a.max()) if a.size else 1.0)
        ax2.fill_between(run.t, 0, a, color=PPS_GREEN, alpha=0.45, lw=0, label="a_PPS (%s, right axis)" % part,
                         step="post")
    ax2.axhline(run.threshold, color="darkgreen", ls=":", lw=1.4,
                label="a_PPS threshold %.2g (right axis)" % run.threshold)
    ax2.set_ylim(0, amax * 1.05)
    ax2.set_ylabel("PPS activation", color="green")
    ax2.tick_params(axis="y", colors="green")
    ax.set_zorder(ax2.get_zorder() + 1)
    ax.patch.set_visible(False)
    values = []
    for hp in ("l_hand", "r_hand", "head"):
        colour = HUMAN_COLOURS[hp]
        pps = "pps_d_%s__%s" % (part, hp)
        if run.has(pps):
            d = run.col(pps)
            if np.isfinite(d).any():
                values.append(d[np.isfinite(d)])
                ax.plot(run.t, d, color=colour, lw=1.7, label="paper distance d, %s" % hp.replace("_", " "))
        true = "d_%s__%s" % (part, hp)
        if run.has(true):
            d = run.col(true)
            if np.isfinite(d).any():
                values.append(d[np.isfinite(d)])
                ax.plot(run.t, d, color=colour, lw=1.1, ls=":", label="true clearance, %s" % hp.replace("_", " "))
    drawn = set()
    for hp, (valence, dist) in run.thresholds.items():
        if dist is None or (valence, hp == "head") in drawn:
            continue
        drawn.add((valence, hp == "head"))
        who = "head" if hp == "head" else "hands"
        ax.axhline(dist, color=HUMAN_COLOURS[hp], ls="--", lw=1.0, alpha=0.8,
                   label="threshold d %.3f m (%s, θ=%+.1f)" % (dist, who, valence))
        values.append(np.array([dist]))
    allv = np.concatenate(values) if values else np.array([0.0, 0.6])
    lo, hi = min(0.0, float(allv.min())), max(0.1, float(allv.max()))
    pad = 0.05 * (hi - lo)
    ax.set_ylim(lo - pad, hi + pad)
    if lo < 0:
        ax.axhline(0, color="red", lw=0.8)
    ax.set_ylabel("distance (m, left axis)")
    kind = "end-effector" if part.endswith("hand") else "elbow / forearm"
    ax.set_title("%s (%s): distance and activation" % (part, kind), fontsize=10, loc="left")
    ax.grid(alpha=0.3)
    if legend:
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, loc="upper left", fontsize=6.5, ncol=4, framealpha=0.85)
    return ax2


def joint_panel(ax, run, j, legend=False):
    t = run.t
    v = run.col("qdot_cmd_" + j) * RAD2DEG
    lo_a, hi_a = run.col("vel_adapted_lo_" + j) * RAD2DEG, run.col("vel_adapted_hi_" + j) * RAD2DEG
    lo_n, hi_n = run.col("vel_nominal_lo_" + j) * RAD2DEG, run.col("vel_nominal_hi_" + j) * RAD2DEG
    ax.fill_between(t, lo_a, hi_a, color="lightsteelblue", alpha=0.7, lw=0, label="adapted bounds")
    ax.plot(t, lo_n, color="navy", ls="--", lw=0.8, label="nominal bounds")
    ax.plot(t, hi_n, color="navy", ls="--", lw=0.8)
    ax.plot(t, v, color="tab:blue", lw=1.3, label="commanded q̇")
    lim = np.nanmax(np.abs(np.concatenate([lo_n, hi_n, v])))
    lim = 30.0 if not np.isfinite(lim) or lim == 0 else lim * 1.15
    ax.set_ylim(-lim, lim)
    ax.set_title(j, fontsize=9, loc="left")
    ax.set_ylabel("deg/s", fontsize=8)
    ax.grid(alpha=0.3)
    ax.tick_params(labelsize=8)
    if legend:
        ax.legend(loc="lower left", fontsize=7, ncol=3, framealpha=0.85)


def ee_panel(ax, run):
    if run.has("active_%s_hand" % run.side):
        shade_active(ax, run.t, run.col("active_%s_hand" % run.side), label="hand PPS above threshold")
    if run.has("active_%s_forearm" % run.side):
        shade_active(ax, run.t, run.col("active_%s_forearm" % run.side), colour="#f3dcb5",
                     label="forearm PPS above threshold")
    ax.plot(run.t, run.col("ee_error"), color="tab:red", lw=1.5, label="‖x_t − x_n‖: to the filtered reference")
    if run.has("ee_error_ref"):
        ax.plot(run.t, run.col("ee_error_ref"), color="tab:purple", lw=1.0, ls="--", label="‖x_d − x_n‖: to the raw reference")
    ax.set_ylabel("error (m)")
    ax.set_ylim(bottom=0)
    ax.set_title("end-effector error", fontsize=10, loc="left")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=7, framealpha=0.85)


def bound_shrink(run, j):
    """Smallest adapted/nominal width ratio of a joint's velocity bounds over the run."""
    w_a = run.col("vel_adapted_hi_" + j) - run.col("vel_adapted_lo_" + j)
    w_n = run.col("vel_nominal_hi_" + j) - run.col("vel_nominal_lo_" + j)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = w_a / w_n
    r = r[np.isfinite(r)]
    return float(r.min()) if r.size else 1.0


def mark_events(ax, run):
    for t, kind, _ in run.events:
        if "contact" in kind:
            ax.axvline(t, color="red", lw=0.8, alpha=0.6)


def fig_distance_activation(run):
    fig, axes = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True)
    for ax, part in zip(axes, [run.side + "_hand", run.side + "_forearm"]):
        distance_activation_panel(ax, run, part)
        mark_events(ax, run)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(run.title("distance – activation"), fontsize=11)
    fig.tight_layout()
    return fig


def fig_joint_velocities(run):
    js = run.arm_joints or run.joints
    n = len(js)
    ncol = 2
    nrow = int(math.ceil(n / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(11, 1.9 * nrow + 1), sharex=True, squeeze=False)
    for i, j in enumerate(js):
        joint_panel(axes[i // ncol][i % ncol], run, j, legend=(i == 0 and n % ncol == 0))
    for i in range(n, nrow * ncol):
        spare = axes[i // ncol][i % ncol]
        spare.axis("off")
        if i == n:
            h, l = axes[0][0].get_legend_handles_labels()
            spare.legend(h, l, loc="center", fontsize=9, title="velocity (deg/s)")
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    if n % ncol:
        axes[-2][ncol - 1].tick_params(labelbottom=True)
        axes[-2][ncol - 1].set_xlabel("time (s)")
    fig.suptitle(run.title("joint velocities and their adaptive bounds"), fontsize=11)
    fig.tight_layout()
    return fig


def fig_ee_error(run):
    fig, ax = plt.subplots(figsize=(11, 3.6))
    ee_panel(ax, run)
    ax.set_xlabel("time (s)")
    fig.suptitle(run.title("end-effector error"), fontsize=11)
    fig.tight_layout()
    return fig


def fig_clearance(run):
    humans = []
    robots = set()
    for c in run.cols:
        if c.startswith("d_") and "__" in c:
            rp, hp = c[2:].split("__", 1)
            robots.add(rp)
            if hp not in humans:
                humans.append(hp)
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(12.5, 7.5), sharex=True)
    overall, overall_pair = None, None
    robots = sorted(robots)
    for i, hp in enumerate(humans):
        d = np.vstack([run.col("d_%s__%s" % (rp, hp)) for rp in robots])
        d = np.where(np.isfinite(d), d, np.inf)
        m = d.min(axis=0)
        which = d.argmin(axis=0)
        m[~np.isfinite(m)] = np.nan
        if overall is None:
            overall = m.copy()
            overall_pair = np.array(["%s/%s" % (robots[w], hp) for w in which], dtype=object)
        else:
            better = np.nan_to_num(m, nan=np.inf) < np.nan_to_num(overall, nan=np.inf)
            overall[better] = m[better]
            overall_pair[better] = ["%s/%s" % (robots[w], hp) for w in which[better]]
        strong = hp in STRONG_PARTS
        style = dict(lw=1.8 if strong else 0.9, alpha=1.0 if strong else 0.75,
                     color=PART_COLOURS.get(hp, "gray"), ls="-" if strong or hp.startswith("l_") else "--")
        ax.plot(run.t, m, label=hp.replace("_", " "), **style)
        margin = "iso_margin_" + hp
        if run.has(margin):
            ax2.plot(run.t, run.col(margin), **style)
    if run.has("iso_sp"):
        ax.plot(run.t, run.col("iso_sp"), color="black", ls="--", lw=1.3, label="ISO/TS 15066 S_p")
    if overall is not None and np.isfinite(overall).any():
        k = int(np.nanargmin(overall))
        ax.plot(run.t[k], overall[k], "kv", ms=7)
        ax.annotate("min %.3f m (%s) at %.2f s" % (overall[k], overall_pair[k], run.t[k]), (run.t[k], overall[k]),
                    xytext=(8, 14), textcoords="offset points", fontsize=8,
                    bbox=dict(facecolor="white", edgecolor="gray", alpha=0.85, pad=2))
    ax.axhline(0, color="red", lw=0.8)
    top = np.nanmax(overall) if overall is not None and np.isfinite(overall).any() else 1.0
    sp = np.nanmax(run.col("iso_sp")) if run.has("iso_sp") else 0.0
    ax.set_ylim(bottom=min(0, np.nanmin(overall) if overall is not None else 0) - 0.01,
                top=max(top, sp if np.isfinite(sp) else 0) * 1.08)
    ax.set_ylabel("min clearance over robot parts (m)")
    ax.set_title("clearance per human body part (true geometry)", fontsize=10, loc="left")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, title="human part", title_fontsize=8)
    ax.grid(alpha=0.3)
    mark_events(ax, run)
    ax2.axhline(0, color="red", lw=1.0)
    lo, _ = ax2.get_ylim()
    if lo < 0:
        ax2.axhspan(lo, 0, color="red", alpha=0.08, lw=0)
        ax2.set_ylim(bottom=lo)
    ax2.set_ylabel("clearance − S_p (m)")
    ax2.set_xlabel("time (s)")
    ax2.set_title("ISO/TS 15066 speed-and-separation margin (below 0: closer than the protective distance)",
                  fontsize=10, loc="left")
    ax2.grid(alpha=0.3)
    fig.suptitle(run.title("clearance"), fontsize=11)
    fig.tight_layout()
    return fig


def fig_overview(run):
    js = sorted(run.arm_joints or run.joints, key=lambda j: bound_shrink(run, j))[:2]
    fig, axes = plt.subplots(3 + len(js), 1, figsize=(10, 2.3 * (3 + len(js)) + 0.5), sharex=True)
    distance_activation_panel(axes[0], run, run.side + "_hand")
    distance_activation_panel(axes[1], run, run.side + "_forearm", legend=False)
    for i, j in enumerate(js):
        joint_panel(axes[2 + i], run, j, legend=(i == 0))
    ee_panel(axes[-1], run)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(run.title("overview (paper's Fig. 4 layout)"), fontsize=11)
    fig.tight_layout()
    return fig


PERCEPTION_KEYPOINTS = ["l_hand", "r_hand", "head"]


def read_perception(run):
    """perception.csv's rows of the plotted keypoints: {keypoint: {column: array}}."""
    path = os.path.join(run.dir, "perception.csv")
    if not os.path.exists(path):
        raise BadInput("%s: no perception.csv (only runs with camera perception write it)" % run.dir)
    cols = read_csv(path)
    for need in ("t", "keypoint", "visible", "in_view", "range_m", "status", "error_m"):
        if need not in cols:
            raise BadInput("%s: no column '%s'" % (path, need))
    kp = np.array(cols["keypoint"], dtype=object)
    # Each column converted once, then split by keypoint.
    col = {c: numeric(cols, c) for c in ("t", "visible", "in_view", "range_m", "error_m")}
    col["status"] = np.array(cols["status"], dtype=object)
    # error_m is empty where the truth is hidden; what the PPS got there is scored from the
    # output and the truth (the same as summary.json's `hidden`), where the file has them.
    xyz = ["%s_%s" % (w, c) for w in ("out", "true") for c in "xyz"]
    if all(c in cols for c in xyz):
        v = {c: numeric(cols, c) for c in xyz}
        col["hidden_error_m"] = np.sqrt(sum((v["out_" + c] - v["true_" + c]) ** 2 for c in "xyz"))
    return {k: {c: v[kp == k] for c, v in col.items()} for k in PERCEPTION_KEYPOINTS}


def perception_panel(ax, k, p):
    t = p["t"]
    dt = np.median(np.diff(t)) if t.size > 1 else 1.0 / 30
    visible, in_view = p["visible"] == 1, p["in_view"] == 1
    passed = np.isfinite(p["error_m"])
    guessed = ~visible & np.isin(p["status"], ["measured", "held"])  # passed, the truth hidden
    edges = np.append(t, t[-1] + dt) if t.size else t
    # The frame classes as full-height bands (one frame wide each).
    for mask, colour, label in ((visible & in_view & ~passed, "#f4b6b6", "in view, nothing passed (missed)"),
                                (visible & ~in_view, "#dddddd", "partly outside the image"),
                                (guessed, "#cfe2f3", "truth hidden, a guess passed (not plotted)")):
        if mask.any():
            ax.fill_between(edges, 0, 1, where=np.append(mask, False), step="post", color=colour, lw=0,
                            transform=ax.get_xaxis_transform(), label=label)
    for status, colour in (("measured", "black"), ("held", "tab:orange")):
        sel = passed & (p["status"] == status)
        ax.plot(t[sel], p["error_m"][sel], ".", ms=3, color=colour, label="3D error, %s" % status)
    ax.set_ylabel("%s error (m)" % k.replace("_", " "))
    err = p["error_m"][passed]
    # The bands span the axes' height whatever the limits; the errors set the scale.
    ax.set_ylim(0, max(0.1, 1.15 * float(np.max(err))) if err.size else 0.1)
    ax.grid(alpha=0.3)
    n_vis, n_in = int(visible.sum()), int((visible & in_view).sum())
    e = p["error_m"][passed & visible]
    text = "visible %d frames: median %s, dropout %s; wholly in view %d: dropout %s" % (
        n_vis, "%.3f m" % np.median(e) if e.size else "–",
        "%.0f %%" % (100.0 * (1 - (passed & visible).sum() / n_vis)) if n_vis else "–", n_in,
        "%.0f %%" % (100.0 * (1 - (passed & visible & in_view).sum() / n_in)) if n_in else "–")
    if guessed.any():
        text += "; truth hidden, passed %d" % int(guessed.sum())
        if "hidden_error_m" in p:
            text += " (%d ≥ 0.25 m off)" % int((p["hidden_error_m"][guessed] >= 0.25).sum())
    ax.set_title(text, fontsize=8, loc="left")
    ax2 = ax.twinx()
    r = np.where(visible, p["range_m"], np.nan)
    ax2.plot(t, r, color="tab:gray", lw=0.9, label="true range from the left eye (when visible)")
    ax2.set_ylabel("range (m)", color="tab:gray")
    ax2.set_ylim(bottom=0)
    return ax2


def fig_perception(run):
    data = run.perception
    fig, axes = plt.subplots(len(PERCEPTION_KEYPOINTS), 1, figsize=(12, 2.6 * len(PERCEPTION_KEYPOINTS) + 0.6),
                             sharex=True)
    # One legend of every panel's artists: a band (a miss) may appear in a lower panel only.
    legend = {}
    for i, k in enumerate(PERCEPTION_KEYPOINTS):
        ax2 = perception_panel(axes[i], k, data[k])
        for ax in (axes[i], ax2):
            for h, label in zip(*ax.get_legend_handles_labels()):
                legend.setdefault(label, h)
    axes[0].legend(list(legend.values()), list(legend.keys()), loc="upper left", bbox_to_anchor=(1.07, 1.0),
                   fontsize=8)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(run.title("perception: the error of what the PPS got while the part was visible, "
                           "against the rig's anatomy"), fontsize=11)
    fig.tight_layout()
    return fig


MAKERS = {"distance_activation": fig_distance_activation, "joint_velocities": fig_joint_velocities,
          "ee_error": fig_ee_error, "clearance": fig_clearance, "overview": fig_overview,
          "perception": fig_perception}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run_dir")
    ap.add_argument("--out", default=None)
    # `--only a b` and `--only a --only b` alike: every name counts (not only the last group).
    ap.add_argument("--only", nargs="+", action="extend", default=None)
    ap.add_argument("--dpi", type=int, default=110)
    a = ap.parse_args(argv)
    try:
        names = a.only or FIGURES
        for n in names:
            if n not in MAKERS:
                raise BadInput("unknown figure '%s' (one of: %s)" % (n, ", ".join(MAKERS)))
        run = Run(a.run_dir)
        # Every figure by default, the perception figure where the run has perception.csv.
        if not a.only and os.path.exists(os.path.join(a.run_dir, "perception.csv")):
            names = FIGURES + ["perception"]
        if "perception" in names:
            run.perception = read_perception(run)  # bad input is found before any figure
        for need in ("ee_error", "q_" + (run.arm_joints[0] if run.arm_joints else "")):
            if not run.has(need):
                raise BadInput("%s/timeseries.csv: no column '%s'" % (a.run_dir, need))
    except BadInput as e:
        sys.stderr.write("plot_run.py: %s\n" % e)
        return 2
    out = a.out or os.path.join(a.run_dir, "figures")
    os.makedirs(out, exist_ok=True)
    for n in names:
        fig = MAKERS[n](run)
        path = os.path.join(out, n + ".png")
        tmp = path + ".partial.png"
        fig.savefig(tmp, dpi=a.dpi)
        plt.close(fig)
        os.replace(tmp, path)
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
