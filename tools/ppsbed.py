"""ppsbed's Python side: run folders and campaign catalogues as pandas DataFrames.

    import sys; sys.path.insert(0, "tools")      # the repository's tools/ folder
    import ppsbed
    run = ppsbed.load_run("runs/sr")             # .timeseries .events .timing (DataFrames),
                                                 # .summary .config (dicts)
    runs = ppsbed.load_catalog("results/campaigns/static_reach")   # the `runs` view
    eps = ppsbed.load_episodes("results/campaigns/static_reach")
    lo, hi = ppsbed.wilson_interval(k=3, n=20)
    bad = ppsbed.perception_failures("runs/sr")  # camera runs: why a passed keypoint was off

This is a single-file module, tools/ppsbed.py. tools/ppsbed/ beside it is the C++ command
line's folder; it has no __init__.py, so for Python it is only a namespace-package
candidate, and a module file of the same name in the same sys.path entry takes precedence
(PEP 420: regular packages and modules are found first). Debian's python3-pandas,
python3-numpy and python3-yaml (tools/apt-packages.txt), run with /usr/bin/python3.
"""
import json
import math
import os
import sqlite3

import pandas as pd
import yaml

__all__ = ["Run", "load_run", "load_catalog", "load_episodes", "wilson_interval", "catalog_path",
           "perception_failures"]


class Run:
    """One run folder: timeseries, events and timing as DataFrames, summary and config as dicts."""

    def __init__(self, folder):
        self.folder = os.fspath(folder)
        for name in ("config.yaml", "summary.json"):
            if not os.path.exists(os.path.join(self.folder, name)):
                raise ValueError(f"{self.folder}: not a run folder (no {name}; make one with ppsbed run)")
        with open(os.path.join(self.folder, "summary.json")) as f:
            self.summary = json.load(f)
        with open(os.path.join(self.folder, "config.yaml")) as f:
            self.config = yaml.safe_load(f)
        self.timeseries = self._csv("timeseries.csv")
        self.events = self._csv("events.csv")
        self.timing = self._csv("timing.csv")
        self.perception = self._csv("perception.csv")  # camera runs only (else empty)

    def _csv(self, name):
        path = os.path.join(self.folder, name)
        return pd.read_csv(path) if os.path.exists(path) else pd.DataFrame()

    def min_clearance(self):
        """Minimum clearance per robot part × human part as a DataFrame (rows robot, columns human)."""
        pairs = self.summary.get("min_clearance_m", {})
        rows = {}
        for key, d in pairs.items():
            robot, human = key.split("/")
            rows.setdefault(robot, {})[human] = d
        return pd.DataFrame(rows).T


def load_run(folder):
    return Run(folder)


def catalog_path(path):
    """The catalogue file of a campaign folder (or the file itself)."""
    path = os.fspath(path)
    if os.path.isdir(path):
        path = os.path.join(path, "catalog.sqlite")
    if not os.path.exists(path):
        raise ValueError(f"{path}: no campaign catalogue (make one with ppsbed campaign)")
    return path


def _query(path, sql):
    con = sqlite3.connect(f"file:{catalog_path(path)}?mode=ro", uri=True)
    try:
        return pd.read_sql_query(sql, con)
    finally:
        con.close()


def _types(path):
    """Column → SQLite declared type of the campaign_runs table."""
    info = _query(path, "SELECT name, type FROM pragma_table_info('campaign_runs')")
    return dict(zip(info["name"], info["type"]))


def load_catalog(path, status=None):
    """The catalogue's `runs` view as a DataFrame: numbers as floats, true/false parameters as
    bool (where declared INTEGER and holding only 0/1), text as str; one row per run."""
    sql = "SELECT * FROM runs" + (" WHERE status = ?" if status else "") + " ORDER BY idx"
    if status:
        con = sqlite3.connect(f"file:{catalog_path(path)}?mode=ro", uri=True)
        try:
            df = pd.read_sql_query(sql, con, params=(status,))
        finally:
            con.close()
    else:
        df = _query(path, sql)
    meta = _query(path, "SELECT key, value FROM meta")
    params = dict(zip(meta["key"], meta["value"])).get("parameter_columns", "[]")
    for name, kind in json.loads(params):
        if name in df and kind == 2:  # Value::Type::kBool
            df[name] = df[name].map(lambda v: None if v is None or pd.isna(v) else bool(v))
    for name, kind in _types(path).items():
        if name in df and kind == "REAL":
            df[name] = pd.to_numeric(df[name], errors="coerce")
    return df


def load_episodes(path):
    """The catalogue's episodes table (one row per human part × robot part episode)."""
    return _query(path, "SELECT * FROM episodes ORDER BY run_id, k")


def wilson_interval(k, n, z=1.959963984540054):
    """The Wilson score interval of k successes in n trials (95 % for the default z)."""
    if n <= 0:
        return (float("nan"), float("nan"))
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


# perception_failures' defaults. 25 px is about a limb's own width at 0.5–0.8 m in the iCub's
# 320 × 240 eyes (fy 257 px: a 9 cm hand is 46 px at 0.5 m, an 8 cm elbow 26 px at 0.8 m):
# a keypoint farther than that from its true pixel is off the part. 0.15 m of range is
# several times stereo's depth noise at 1 m.
FAILURE_BOUND_M = 0.25  # the perception targets' bound on what the PPS gets
FAILURE_NETWORK_PX = 25.0
FAILURE_DEPTH_M = 0.15


def perception_failures(run, bound_m=FAILURE_BOUND_M, network_px=FAILURE_NETWORK_PX,
                        depth_m=FAILURE_DEPTH_M):
    """Every keypoint-frame a camera run passed to the PPS at least bound_m off its truth
    (perception.csv: status measured or held), with the cause of its error:

      network_2d     the network's 2D keypoint was more than network_px from the true pixel;
      depth_nearer   the 2D keypoint was on the part, but the depth measured was more than
                     depth_m nearer than the part (the window took a surface in front: an
                     occluder's edge, the other arm, the robot's arm);
      depth_farther  the same, farther (the window took the body or the room behind);
      other          neither (the position lagging a moving part, a limb rule's repair).

    A held keypoint-frame takes the cause of the measurement it holds (`held` True): its 2D
    and depth are those of that measurement. `visible` says whether the part was seen
    (False: the network's guess for a hidden part, scored against where it was). Columns:
    t, keypoint, visible, held, error_m, error_2d_px, range_error_m, range_m, cause.
    `run` is a run folder or a Run; a run without perception.csv (oracle) gives no rows."""
    if not isinstance(run, Run):
        run = Run(run)
    d = run.perception
    cols = ["t", "keypoint", "visible", "held", "error_m", "error_2d_px", "range_error_m",
            "range_m", "cause"]
    if d.empty:
        return pd.DataFrame(columns=cols)
    # perception.csv's own error_m is left empty where the truth is hidden: recomputed for all.
    d = d.sort_values(["keypoint", "t"], kind="stable")
    d["error_m"] = ((d.out_x - d.true_x) ** 2 + (d.out_y - d.true_y) ** 2 +
                    (d.out_z - d.true_z) ** 2) ** 0.5
    d["error_2d_px"] = ((d.u - d.true_u) ** 2 + (d.v - d.true_v) ** 2) ** 0.5
    d["range_error_m"] = d.meas_range_m - d.range_m
    measured = d.status == "measured"
    d["cause"] = "other"
    d.loc[measured & (d.range_error_m < -depth_m), "cause"] = "depth_nearer"
    d.loc[measured & (d.range_error_m > depth_m), "cause"] = "depth_farther"
    d.loc[measured & (d.error_2d_px > network_px), "cause"] = "network_2d"
    # A held frame shows this frame's 2D and depth; what it passes on is the last measurement
    # (a hold always follows one: a lost keypoint is measured again before it is held).
    d["held"] = d.status == "held"
    for c in ("cause", "error_2d_px", "range_error_m"):
        last = d[c].where(measured).groupby(d.keypoint).ffill()
        d[c] = d[c].where(~d.held, last)
    d["visible"] = d.visible.astype(bool)
    bad = d[d.status.isin(["measured", "held"]) & (d.error_m >= bound_m)]
    return bad[cols].sort_values(["t", "keypoint"], kind="stable").reset_index(drop=True)
