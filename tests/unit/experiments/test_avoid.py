"""Unit tests of the avoidance benchmark's runner (deploy/experiments/pmesh_experiments/avoid*.py):
plans, profiles, summaries and the CI checks on made-up results; no mesh, no DDS."""

import os
import sys
import tempfile
import unittest
from pathlib import Path

EXPERIMENTS = Path(os.environ.get("PMESH_EXPERIMENTS_DIR") or
                   Path(__file__).resolve().parents[3] / "deploy" / "experiments")
sys.path.insert(0, str(EXPERIMENTS))

from pmesh_experiments import avoid, avoid_run  # noqa: E402


def metrics(**kw):
    m = {"duration_s": 60.0, "static_collisions": 0, "moving_collisions": 0,
         "min_clearance_m": 0.3, "mean_speed_mps": 0.25, "p95_speed_mps": 0.35,
         "clear_mean_speed_mps": 0.33, "clear_time_s": 30.0, "distance_m": 15.0, "stuck_s": 0.0,
         "stuck_share": 0.0, "visited_share": 0.2, "doors": 2, "doors_passed": 1,
         "door_crossings": 1, "wide_doors": 1, "wide_doors_passed": 1, "has_goal": True,
         "goal_reached": False, "time_to_goal_s": -1.0, "final_goal_distance_m": 3.0}
    m.update(kw)
    return m


def result(kind="corridor", controller="published", status="ok", **kw):
    return {"run_id": f"{kind}-1-{controller}", "status": status, "cause": "",
            "spec": {"kind": kind, "world_seed": 1, "controller": controller,
                     "world": f"/w/{kind}_1.yaml"},
            "metrics": metrics(**kw) if status == "ok" else None, "wall_s": 30.0}


class AvoidPlan(unittest.TestCase):
    def test_worlds_option(self):
        self.assertEqual(avoid.parse_worlds("corridor:3,room:1"), [("corridor", 3), ("room", 1)])
        for bad in ("maze:2", "corridor", "corridor:x", "room:0"):
            with self.assertRaises(ValueError):
                avoid.parse_worlds(bad)

    def test_world_header(self):
        with tempfile.TemporaryDirectory() as d:
            p = Path(d, "w.yaml")
            p.write_text("name: x\nstart: {x: 0.7, y: 0, theta_deg: 45}\ngoal: {x: 11.3, y: -1}\n")
            self.assertEqual(avoid_run.read_world_header(p), ([0.7, 0.0, 45.0], [11.3, -1.0]))

    def test_kept_worlds_generated_or_drawn_by_hand(self):
        with tempfile.TemporaryDirectory() as d:
            gen = Path(d, "g.yaml")
            gen.write_text("# by the generator\nname: office_7\ngenerated: {kind: office, seed: 7}\n")
            self.assertEqual(avoid.kept_world(gen), ("office", 7))
            hand = Path(d, "h.yaml")
            hand.write_text("# drawn by hand\nname: turn_beside_box\nstart: {x: 0, y: 0}\n")
            self.assertEqual(avoid.kept_world(hand), ("turn_beside_box", 0))
            nameless = Path(d, "n.yaml")
            nameless.write_text("start: {x: 0, y: 0}\n")
            with self.assertRaisesRegex(ValueError, "n.yaml: neither a generated world"):
                avoid.kept_world(nameless)

    def test_a_world_drawn_by_hand_needs_no_goal(self):
        self.assertEqual(avoid.consistency_problems([result("turn_beside_box", has_goal=False)]),
                         [])
        self.assertEqual(len(avoid.consistency_problems([result("room", has_goal=False)])), 1)

    def test_regression_safety_preset(self):
        p = avoid.PRESETS["regression-safety"]
        self.assertTrue(p["world_files"], "no kept scene in presets/avoid-regression/safety/")
        self.assertIn("--turn-clearance", p["controller_flags"])
        self.assertTrue(p["expect_no_static"])
        # The goal controller's regression preset does not pick up the safety scenes.
        self.assertFalse([w for w in avoid.PRESETS["regression"]["world_files"] if "safety" in w])

    def test_profile_published_sonar_only(self):
        spec = avoid_run.AvoidSpec(run_id="r", world="/w/c.yaml", duration_s=30, speed=2).validate()
        text = avoid_run.make_profile(spec, "/run", 19195)
        self.assertIn("set port 19195", text)
        self.assertIn("--no-camera", text)
        self.assertIn("fuzzy-controller --no-stereo", text)
        self.assertIn("--trajectory-csv /run/trajectory.csv", text)
        self.assertNotIn("--goal", text)
        self.assertNotIn("stereo-depth", text)

    def test_profile_goal(self):
        spec = avoid_run.AvoidSpec(run_id="r", world="/w/c.yaml", controller="goal",
                                   goal=[11.3, 0], start=[0.7, 0, 0]).validate()
        text = avoid_run.make_profile(spec, "/run", 19195)
        self.assertIn("--end-at-goal 0.3", text)
        self.assertIn("--goal 11.3,0 --goal-origin 0.7,0,0 --goal-radius 0.15", text)

    def test_profile_with_simulator_flags(self):
        spec = avoid_run.AvoidSpec(run_id="r", world="/w/c.yaml", sim_flags=["--gyro"]).validate()
        sim_line = next(l for l in avoid_run.make_profile(spec, "/run", 19195).splitlines()
                        if l.startswith("service pioneer-sim"))
        self.assertIn(" --gyro", sim_line)
        with self.assertRaises(ValueError):
            avoid_run.AvoidSpec(run_id="r", world="/w/c.yaml", sim_flags=["--gyro #"]).validate()

    def test_goal_controller_needs_a_goal(self):
        with self.assertRaises(ValueError):
            avoid_run.AvoidSpec(run_id="r", world="/w/c.yaml", controller="goal").validate()
        with self.assertRaises(ValueError):
            avoid_run.AvoidSpec(run_id="r", world="/w/c d.yaml").validate()


class AvoidSummary(unittest.TestCase):
    def test_groups_and_totals(self):
        rs = [result(), result(static_collisions=2), result("room", "goal", goal_reached=True,
                                                              time_to_goal_s=40.0),
              result("room", "goal", status="failed")]
        rows = {(r["kind"], r["controller"]): r for r in avoid.summarize(rs)}
        c = rows[("corridor", "published")]
        self.assertEqual((c["runs"], c["ok"], c["static_collisions"],
                          c["runs_with_static_collision"]), (2, 2, 2, 1))
        g = rows[("room", "goal")]
        self.assertEqual((g["runs"], g["ok"], g["failed"], g["goals_reached"], g["goal_runs"]),
                         (2, 1, 1, 1, 1))
        self.assertAlmostEqual(g["time_to_goal_s"], 40.0)
        self.assertIn(("all", "published"), rows)
        self.assertIn("| corridor | published | 2/2 | 2 (1) |", avoid.table_markdown(avoid.summarize(rs)))

    def test_consistency(self):
        self.assertEqual(avoid.consistency_problems([result()]), [])
        bad = [result(distance_m=0.1, mean_speed_mps=0.5 / 60), result(stuck_share=1.5),
               result(doors_passed=3), result(goal_reached=True, time_to_goal_s=-1),
               result(status="failed")]
        problems = avoid.consistency_problems(bad)
        self.assertEqual(len(problems), 5, problems)

    def test_goal_from_the_simulator_when_the_last_sample_missed_it(self):
        r = result("corridor", "goal", final_goal_distance_m=0.301)
        self.assertEqual(avoid.goal_of(r), (False, -1.0))
        r["sim_goal_time_s"] = 45.8
        self.assertEqual(avoid.goal_of(r), (True, 45.8))
        rows = {(x["kind"], x["controller"]): x for x in avoid.summarize([r])}
        self.assertEqual(rows[("corridor", "goal")]["goals_reached"], 1)

    def test_worst_first(self):
        rs = [result(), result(static_collisions=1), result(stuck_share=0.5)]
        worst = sorted(rs, key=avoid.badness, reverse=True)
        self.assertEqual(worst[0]["metrics"]["static_collisions"], 1)

    def test_goals_by_route_width(self):
        rs = []
        for width, reached in ((0.6, False), (0.65, True), (0.8, False), (1.3, True), (1.3, True)):
            r = result("room", "goal", goal_reached=reached,
                       time_to_goal_s=40.0 if reached else -1.0)
            r["route_width_m"] = width
            rs.append(r)
        rs.append(result("room", "published"))  # no goal: not in the table
        by = [(g["from_m"], g["runs"], g["reached"]) for g in avoid.goals_by_route_width(rs)]
        self.assertEqual(by, [(0.0, 2, 1), (0.7, 1, 0), (1.2, 2, 2)])
        self.assertIn("1.2 and wider | 2 | 2 | 100 %", avoid.goals_markdown(
            avoid.goals_by_route_width(rs)))

    def test_goals_paired_world_by_world(self):
        def run(label, seed, reached):
            r = result("room", "goal", goal_reached=reached,
                       time_to_goal_s=40.0 if reached else -1.0)
            r["spec"].update(world_seed=seed, label=label)
            return r
        # a reaches worlds 1-8, b reaches 7-9: both 7-8, only a 1-6, only b 9; world 10 b only ran.
        rs = [run("goal.a", s, s <= 8) for s in range(1, 10)]
        rs += [run("goal.b", s, 7 <= s <= 10) for s in range(1, 11)]
        rs.append(run("goal.c", 1, True))  # run twice under one label: left out of its pairs
        rs.append(run("goal.c", 1, False))
        rs.append(result("room", "published"))
        pairs = avoid.goals_paired(rs)
        self.assertEqual([(p["first"], p["second"]) for p in pairs], [("goal.a", "goal.b")])
        p = pairs[0]
        self.assertEqual((p["worlds"], p["both"], p["only_first"], p["only_second"]),
                         (9, 2, 6, 1))
        self.assertAlmostEqual(p["sign_test_p"], 16 / 128)  # 2 * (1 + 7) / 2^7
        self.assertEqual(avoid.sign_test_p(0, 0), 1.0)
        self.assertEqual(avoid.sign_test_p(3, 3), 1.0)
        self.assertIn("| goal.a | goal.b | 9 | 8, 3 | 6 | 1 | 0.125 |", avoid.paired_markdown(pairs))

    def test_merge_and_pictures_kept_in_out(self):
        import json
        with tempfile.TemporaryDirectory() as d:
            d = Path(d)
            a, b, out = d / "a", d / "b", d / "out"
            for sweep, rid in ((a, "room-1-goal"), (b, "room-2-goal")):
                run = sweep / "runs" / rid
                run.mkdir(parents=True)
                (run / "trajectory.png").write_bytes(b"png")
                r = result("room", "goal")
                r["run_id"], r["run_dir"] = rid, str(run)
                (sweep / "results.jsonl").write_text(json.dumps(r) + "\n")
            out.mkdir()
            merged = avoid.merge_results([a, b], out)
            self.assertEqual(sorted(merged), ["room-1-goal", "room-2-goal"])
            self.assertEqual(len((out / "results.jsonl").read_text().splitlines()), 2)
            rel = avoid.keep_in(out, merged["room-2-goal"])
            self.assertEqual(str(rel), "runs/room-2-goal/trajectory.png")
            self.assertTrue((out / rel).exists())
            with self.assertRaises(ValueError):
                avoid.merge_results([d / "nothing"], out)

    def test_goals_missed_by_where_the_odometry_ended(self):
        with tempfile.TemporaryDirectory() as d:
            rs = []
            for i, (odom_x, moving, reached) in enumerate(
                    [(5.0, 0, False), (5.5, 0, False), (6.5, 2, False), (5.0, 0, True)]):
                run = Path(d, f"r{i}")
                run.mkdir()
                (run / "trajectory.csv").write_text(
                    "t_s,x_m,y_m,theta_rad,odom_x_m,odom_y_m,odom_theta_rad,speed_mps,"
                    "clearance_m,static_collisions,moving_collisions,front_distance_m\n"
                    f"0,0.7,0,0,0.7,0,0,0,0.4,0,0,-1\n60,5.0,0,0,{odom_x},0,0,0.2,0.4,0,{moving},-1\n")
                r = result("office", "goal", moving_collisions=moving, goal_reached=reached,
                           time_to_goal_s=40.0 if reached else -1.0)
                r["spec"]["goal"] = [5.5, 0.1]
                r["run_id"], r["run_dir"] = f"office-{i}-goal", str(run)
                rs.append(r)
            avoid.add_trajectory_figures(rs)
            self.assertEqual([r["odometry_error_end_m"] for r in rs], [0.0, 0.5, 1.5, 0.0])
            # Run 1's odometry ended 0.1 m from the goal: it had stopped there by its reckoning.
            self.assertEqual(rs[1]["odometry_goal_distance_end_m"], 0.1)
            self.assertEqual(avoid.goals_missed_by_odometry(rs), [
                {"controller": "goal", "missed": 3, "stopped_at_odometry_goal": 1,
                 "under_0_3": 1, "from_0_3_to_1": 1, "from_1": 1, "off_with_walker": 1}])
            self.assertIn("| goal | 3 | 1 | 1 | 1 | 1 | 1 |",
                          avoid.odometry_markdown(avoid.goals_missed_by_odometry(rs)))

    def test_moving_contacts_while_driving(self):
        with tempfile.TemporaryDirectory() as d:
            run = Path(d)
            h = "t_s,theta_rad,speed_mps,static_collisions,moving_collisions"
            turning = [h, "0.0,0.0,0.01,0,0", "0.05,0.05,0.01,0,0", "0.10,0.10,0.01,1,0"]
            pushed = [h, "0.0,0,0.30,0,0", "0.05,0,0.30,0,1",  # driving
                      "0.10,0,0.00,0,1", "0.15,0,0.01,0,2",  # standing: the walker's doing
                      "0.20,0,0.25,1,2"]  # static after a moving contact
            rs = []
            for name, rows in (("a", turning), ("b", pushed)):
                (run / name).mkdir()
                (run / name / "trajectory.csv").write_text("\n".join(rows) + "\n")
                r = result("office", "published", static_collisions=1)
                r["run_dir"] = str(run / name)
                rs.append(r)
            avoid.add_trajectory_figures(rs)
            self.assertEqual((rs[0]["static_collisions_turning"],
                              rs[0]["static_collisions_after_push"]), (1, 0))
            self.assertEqual((rs[1]["moving_collisions_driving"],
                              rs[1]["static_collisions_after_push"],
                              rs[1]["static_collisions_turning"]), (1, 1, 0))
            rows = {(x["kind"], x["controller"]): x for x in avoid.summarize(rs)}
            self.assertEqual(rows[("office", "published")]["moving_collisions_driving"], 1)
            self.assertIn("| 2 | 1 | 1 | 0 |", avoid.contacts_markdown(avoid.summarize(rs)))

    def test_outputs(self):
        with tempfile.TemporaryDirectory() as d:
            out = Path(d)
            rs = [result(), result("office", "goal", goal_reached=True, time_to_goal_s=50.0)]
            rs[1]["route_width_m"] = 0.9
            avoid.write_outputs(out, rs, log=lambda s: None)
            self.assertIn("widest route", (out / "report.md").read_text())
            rows = (out / "results.csv").read_text().splitlines()
            self.assertEqual(len(rows), 3)
            self.assertIn("time_to_goal [s]", rows[0])
            self.assertIn("<table>", (out / "report.html").read_text())
            self.assertTrue((out / "summary.json").exists())


if __name__ == "__main__":
    unittest.main()
