"""tools/ppsbed.py: a run folder and a campaign catalogue as DataFrames, checked against
independent references (the run's own timeseries, published Wilson intervals)."""
import os
import subprocess
import sys
import tempfile
import unittest

import ppsbed

EXE = os.environ.get("PPSBED_EXE", "build/tools/ppsbed")
SOURCE = os.environ.get("PPSBED_SOURCE_DIR", os.getcwd())


class PpsbedModule(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        campaign = os.path.join(cls.tmp.name, "c.yaml")
        with open(campaign, "w") as f:
            f.write(f"""name: py
scenario: {SOURCE}/scenarios/static_reach.yaml
seed: 2
n: 3
set: [perception.keypoints=oracle, duration_s=1.0]
sample:
  human_part: l_hand
  robot_part: l_palm
  azimuth_deg: {{uniform: [-30, 30]}}
  t_arrive: 0.8
  avoidance: {{choice: [true, false]}}
""")
        cls.out = os.path.join(cls.tmp.name, "out")
        subprocess.run([EXE, "campaign", campaign, "--out", cls.out, "--quiet"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_catalog_is_typed(self):
        runs = ppsbed.load_catalog(self.out)
        self.assertEqual(len(runs), 3)
        self.assertEqual(list(runs["id"]), ["00000", "00001", "00002"])
        self.assertTrue(all(isinstance(v, bool) for v in runs["avoidance"]))
        self.assertEqual(runs["azimuth_deg"].dtype.kind, "f")
        self.assertTrue(((runs["azimuth_deg"] >= -30) & (runs["azimuth_deg"] <= 30)).all())
        self.assertEqual(set(runs["status"]), {"done"})
        self.assertEqual(len(ppsbed.load_catalog(self.out, status="failed")), 0)

    def test_catalog_figures_match_the_run_timeseries(self):
        runs = ppsbed.load_catalog(self.out)
        for _, row in runs.iterrows():
            run = ppsbed.load_run(row["out_dir"])
            d = run.timeseries[[c for c in run.timeseries.columns if c.startswith("d_") and "__" in c]]
            self.assertAlmostEqual(row["min_clearance_m"], d.min().min(), places=6)
            self.assertAlmostEqual(row["dmin__l_hand__l_hand"], d["d_l_hand__l_hand"].min(), places=6)
            self.assertEqual(run.config["seed"], row["seed"])
            self.assertEqual(run.min_clearance().loc["l_hand", "l_hand"], row["dmin__l_hand__l_hand"])

    def test_episodes_table_loads(self):
        eps = ppsbed.load_episodes(self.out)
        self.assertEqual(list(eps.columns)[:4], ["run_id", "k", "human_part", "robot_part"])

    def test_wilson_interval_against_published_values(self):
        # Newcombe (1998), Table I: 0/10 → 0–0.2775, 5/10 → 0.2366–0.7634, 81/263 → 0.2553–0.3662.
        for (k, n), (lo, hi) in {(0, 10): (0.0, 0.2775), (5, 10): (0.2366, 0.7634),
                                 (81, 263): (0.2553, 0.3662)}.items():
            a, b = ppsbed.wilson_interval(k, n)
            self.assertAlmostEqual(a, lo, places=4)
            self.assertAlmostEqual(b, hi, places=4)

    def test_perception_failures_name_each_cause(self):
        # A perception.csv written by hand: each keypoint's error set by construction.
        folder = os.path.join(self.tmp.name, "camera_run")
        os.makedirs(folder, exist_ok=True)
        for name, text in (("config.yaml", "name: x\n"), ("summary.json", "{}")):
            with open(os.path.join(folder, name), "w") as f:
                f.write(text)
        head = ("t,keypoint,visible,in_view,range_m,true_x,true_y,true_z,true_u,true_v,conf,u,v,"
                "samples,meas_x,meas_y,meas_z,meas_range_m,decision,status,out_x,out_y,out_z,"
                "error_m,self_m")

        def row(t, kp, vis, rng, du, mrng, status, off):
            # truth at (1, 0, 0), pixel (100, 100); the output `off` m away along y.
            out = (1.0, off, 0.0) if status in ("measured", "held") else ("", "", "")
            return ",".join(str(x) for x in (
                t, kp, vis, 1, rng, 1.0, 0.0, 0.0, 100.0, 100.0, 0.9, 100.0 + du, 100.0, 16,
                "", "", "", mrng, "passed", status, *out, "", 1.0))

        rows = [row(0.0, "l_hand", 1, 0.8, 40.0, 0.8, "measured", 0.3),   # 40 px off
                row(0.033, "l_hand", 1, 0.8, 2.0, "", "held", 0.3),       # holds the above
                row(0.0, "r_hand", 0, 0.8, 5.0, 0.5, "measured", 0.3),    # depth 0.3 m nearer
                row(0.0, "l_elbow", 1, 0.8, 5.0, 1.1, "measured", 0.3),   # 0.3 m farther
                row(0.0, "r_elbow", 1, 0.8, 5.0, 0.81, "measured", 0.26),  # neither
                row(0.0, "head", 1, 0.8, 40.0, 0.5, "measured", 0.2),     # under the bound
                row(0.0, "l_knee", 1, 0.8, 40.0, 0.5, "lost", 0.0)]       # not passed on
        with open(os.path.join(folder, "perception.csv"), "w") as f:
            f.write(head + "\n" + "\n".join(rows) + "\n")
        bad = ppsbed.perception_failures(folder)
        got = {(r.t, r.keypoint): r for r in bad.itertuples()}
        self.assertEqual(sorted(got), [(0.0, "l_elbow"), (0.0, "l_hand"), (0.0, "r_elbow"),
                                       (0.0, "r_hand"), (0.033, "l_hand")])
        self.assertEqual(got[(0.0, "l_hand")].cause, "network_2d")
        held = got[(0.033, "l_hand")]
        self.assertTrue(held.held)
        self.assertEqual(held.cause, "network_2d")  # the held measurement's, not this frame's 2 px
        self.assertAlmostEqual(held.error_2d_px, 40.0)
        self.assertEqual(got[(0.0, "r_hand")].cause, "depth_nearer")
        self.assertFalse(got[(0.0, "r_hand")].visible)
        self.assertAlmostEqual(got[(0.0, "r_hand")].range_error_m, -0.3)
        self.assertEqual(got[(0.0, "l_elbow")].cause, "depth_farther")
        self.assertEqual(got[(0.0, "r_elbow")].cause, "other")
        self.assertAlmostEqual(got[(0.0, "r_elbow")].error_m, 0.26)
        # An oracle run has no perception.csv: no rows, the same columns.
        oracle = ppsbed.load_catalog(self.out).out_dir.iloc[0]
        none = ppsbed.perception_failures(oracle)
        self.assertTrue(none.empty)
        self.assertEqual(list(none.columns), list(bad.columns))

    def test_bad_folders_say_what_they_are_not(self):
        with self.assertRaisesRegex(ValueError, "not a run folder"):
            ppsbed.load_run(self.tmp.name)
        with self.assertRaisesRegex(ValueError, "no campaign catalogue"):
            ppsbed.load_catalog(os.path.join(self.tmp.name, "nothing"))

    def test_module_is_the_file_not_the_cli_folder(self):
        self.assertTrue(ppsbed.__file__.endswith(os.path.join("tools", "ppsbed.py")))


if __name__ == "__main__":
    sys.exit(unittest.main())
