"""Unit tests of the experiment runner (deploy/experiments): no mesh, no DDS."""

import csv
import json
import os
import sys
import tempfile
import unittest
from pathlib import Path

EXPERIMENTS = Path(os.environ.get("PMESH_EXPERIMENTS_DIR") or
                   Path(__file__).resolve().parents[3] / "deploy" / "experiments")
sys.path.insert(0, str(EXPERIMENTS))

from pmesh_experiments import cyclone, mesh_run, qos_loss, results, sweep  # noqa: E402

LOOPBACK = (EXPERIMENTS.parent / "cyclonedds" / "loopback.xml").read_text()


def fake_result(loss, share, written=100, link="depth", status="ok", qos="(topic defaults)",
                bytes_=200, run_id=None):
    received = int(round(written * share))
    links = {t: {"written": 0, "received": 0, "delivered_share": 0, "lost": 0,
                 "latency_p50_ms": 0, "latency_p99_ms": 0, "mean_bytes": 0,
                 "deadline_missed": 0} for t in qos_loss.LINK_TOPICS}
    for t in qos_loss.LINKS[link][1]:
        links[t] = {"written": written, "received": received, "delivered_share": received / written,
                    "lost": written - received, "latency_p50_ms": 2.0, "latency_p99_ms": 9.0,
                    "mean_bytes": bytes_, "deadline_missed": 0}
    return {"run_id": run_id or f"r{loss}", "status": status, "cause": "",
            "spec": {"params": {"loss_pct": loss, "profile": "published", "link": link,
                                "encoding": "mono8", "world": "corridor", "seed": 1, "qos": qos}},
            "metrics": {"window_open": True, "complete": True, "measured_sim_s": 8.0,
                        "window_start_sim_s": 1.0, "collisions": 0, "min_clearance_m": 0.4,
                        "distance_m": 2.0, "mean_speed_mps": 0.25, "time_degraded_s": 0.0,
                        "time_stopped_s": 0.0, "time_emergency_s": 0.0,
                        "time_command_timeout_s": 0.0, "links": links},
            "wall_s": 20.0, "load_avg_1m": 2.0, "domain": 215}


class CycloneTest(unittest.TestCase):
    def test_loss_goes_into_internal_test(self):
        xml = cyclone.config_xml(LOOPBACK, 200)
        self.assertIn("<Test><XmitLossiness>200</XmitLossiness></Test>", xml)
        self.assertLess(xml.index("XmitLossiness"), xml.index("</Internal>"))
        self.assertIn("<SPDPInterval>1s</SPDPInterval>", xml)
        self.assertIn('<NetworkInterface name="lo"/>', xml)  # still loopback only

    def test_no_loss_no_test_section(self):
        self.assertNotIn("XmitLossiness", cyclone.config_xml(LOOPBACK, 0))

    def test_out_of_range_refused(self):
        with self.assertRaises(ValueError):
            cyclone.config_xml(LOOPBACK, 1001)
        with self.assertRaises(ValueError):
            cyclone.loss_per_mille(1.5)
        self.assertEqual(cyclone.loss_per_mille(0.05), 50)


class ConfigTest(unittest.TestCase):
    def test_presets_are_valid(self):
        for name in ("smoke", "paper", "full"):
            c = qos_loss.load_config(name)
            self.assertEqual(c["name"], name)

    def test_bad_configs_are_named(self):
        base = {"duration_s": 5, "loss_pct": [0]}
        for bad, word in ((dict(base, links=["wifi"]), "wifi"),
                          (dict(base, loss_pct=[120]), "loss_pct"),
                          (dict(base, duration_s=float("nan")), "duration_s"),
                          (dict(base, profiles=["fast"]), "fast"),
                          (dict(base, colour="red"), "colour"),
                          (dict(base, domain_base=225, domain_count=10), "230")):
            with self.assertRaises(ValueError) as e:
                qos_loss.validate_config(bad, "x.json")
            self.assertIn(word, str(e.exception))
            self.assertIn("x.json", str(e.exception))

    def test_specs_are_the_product(self):
        tree = mesh_run.Tree.find()
        c = qos_loss.load_config("paper")
        specs = qos_loss.build_specs(c, tree)
        self.assertEqual(len(specs), 2 * 6 * 3)
        self.assertEqual(len({s.run_id for s in specs}), len(specs))
        reliable = [s for s in specs if s.params["profile"] == "reliable"][0]
        self.assertEqual(reliable.qos, ["StereoFrame:reliability=reliable",
                                        "StereoObstacle:reliability=reliable"])
        lossy = [s for s in specs if s.params["loss_pct"] == 20][0]
        self.assertEqual(lossy.loss, {"pioneer-sim": 0.2, "stereo-depth": 0.2})


class ProfileTest(unittest.TestCase):
    def test_every_service_gets_its_own_cyclone_file(self):
        tree = mesh_run.Tree.find()
        spec = mesh_run.RunSpec(run_id="x", world="corridor.yaml", duration_s=5, qos=["StereoObstacle:depth=2"],
                                flags={"pioneer-sim": ["--sonar-noise", "0.01"]})
        text = mesh_run.make_profile(spec, tree, Path("/tmp/run"), 18215)
        for name in mesh_run.MESH_PROCESSES + (mesh_run.PROBE,):
            self.assertIn(f"--cdds-config /tmp/run/cdds/{name}.xml", text)
        self.assertIn("set port 18215", text)
        self.assertIn("--sonar-noise 0.01", text)
        self.assertEqual(text.count("--qos StereoObstacle:depth=2"), 5)
        lines = [l for l in text.splitlines() if l.startswith("service ")]
        self.assertTrue(lines[0].startswith("service pmesh-probe"))
        self.assertNotIn("--no-stereo", text)

    def test_without_camera_no_stereo(self):
        tree = mesh_run.Tree.find()
        spec = mesh_run.RunSpec(run_id="x", world="corridor.yaml", duration_s=5, camera=False)
        text = mesh_run.make_profile(spec, tree, Path("/tmp/run"), 18215)
        self.assertNotIn("stereo-depth", text)
        self.assertIn("--no-stereo", text)
        self.assertIn("--no-camera", text)

    def test_blanks_refused(self):
        with self.assertRaises(ValueError):
            mesh_run.RunSpec(run_id="x", world="a b.yaml", duration_s=5).validate()
        with self.assertRaises(ValueError):
            mesh_run.RunSpec(run_id="x", world="c.yaml", duration_s=5, loss={"radio": 0.1}).validate()


class JudgeTest(unittest.TestCase):
    def test_share_following_the_rate_passes(self):
        r = fake_result(20, 0.79)
        qos_loss.judge(r)
        self.assertEqual(r["status"], "ok", r.get("cause"))

    def test_no_loss_effect_is_flagged(self):
        r = fake_result(40, 0.99)
        qos_loss.judge(r)
        self.assertEqual(r["status"], "flagged")
        self.assertIn("StereoObstacle", r["cause"])

    def test_fragmented_samples_may_lose_more(self):
        r = fake_result(10, 0.35, link="camera", bytes_=614400)  # ten packets a frame: 0.9^10
        qos_loss.judge(r)
        self.assertEqual(r["status"], "ok", r.get("cause"))

    def test_reliable_links_are_not_bounded(self):
        r = fake_result(40, 1.0, qos="reliability=reliable")
        qos_loss.judge(r)
        self.assertEqual(r["status"], "ok")


class ResultsTest(unittest.TestCase):
    def test_csv_headers_name_units(self):
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "r.csv"
            results.write_csv(path, qos_loss.columns(), [fake_result(0, 1.0), fake_result(20, 0.8)])
            with path.open() as f:
                rows = list(csv.reader(f))
            self.assertIn("loss_pct [%]", rows[0])
            self.assertIn("min_clearance [m]", rows[0])
            self.assertIn("StereoObstacle_latency_p99 [ms]", rows[0])
            self.assertEqual(len(rows), 3)

    def test_smoke_checks(self):
        c = qos_loss.load_config("smoke")
        plan = qos_loss.build_specs(c, mesh_run.Tree.find())
        good = [fake_result(0, 1.0, run_id=plan[0].run_id), fake_result(30, 0.7, run_id=plan[1].run_id),
                fake_result(60, 0.4, run_id=plan[2].run_id)]
        self.assertEqual(qos_loss.smoke_checks(c, plan, good), [])
        rising = [good[0], good[1], fake_result(60, 0.9, run_id=plan[2].run_id)]
        self.assertTrue(any("rose" in x for x in qos_loss.smoke_checks(c, plan, rising)))
        missing = good[:2]
        self.assertTrue(any("accounted" in x for x in qos_loss.smoke_checks(c, plan, missing)))
        lossy_free = [fake_result(0, 0.9, run_id=plan[0].run_id)] + good[1:]
        self.assertTrue(any("loss-free" in x for x in qos_loss.smoke_checks(c, plan, lossy_free)))
        # stereo-depth writes fewer StereoObstacle on a loaded machine (it skips stale frames): a
        # CI run wrote 38 against 80. None written, or more than 1.5 times, is still wrong.
        def at_60(written):
            return good[:2] + [fake_result(60, 0.4, written=written, run_id=plan[2].run_id)]
        self.assertEqual(qos_loss.smoke_checks(c, plan, at_60(38)), [])
        self.assertTrue(any("written against" in x for x in qos_loss.smoke_checks(c, plan, at_60(200))))
        none = at_60(10)
        none[2]["metrics"]["links"]["StereoObstacle"].update(written=0, received=0, lost=0,
                                                             delivered_share=0)
        self.assertTrue(any("written against" in x for x in qos_loss.smoke_checks(c, plan, none)))

    def test_summary_and_firsts(self):
        c = qos_loss.load_config("smoke")
        plan = qos_loss.build_specs(c, mesh_run.Tree.find())
        rs = [fake_result(0, 1.0), fake_result(30, 0.7), fake_result(60, 0.4)]
        rs[2]["metrics"]["collisions"] = 2
        s = qos_loss.summarize(c, plan, rs)
        self.assertEqual(s["first_collision_or_stop"]["published"]["first_collision_loss_pct"], 60)
        self.assertEqual(s["ok"], 3)


class SweepTest(unittest.TestCase):
    def test_results_file_resumes_by_run_id(self):
        with tempfile.TemporaryDirectory() as d:
            (Path(d) / "results.jsonl").write_text(
                json.dumps({"run_id": "a", "status": "failed"}) + "\n" +
                json.dumps({"run_id": "a", "status": "ok"}) + "\n")
            self.assertEqual(sweep.load_results(d)["a"]["status"], "ok")


if __name__ == "__main__":
    unittest.main()
