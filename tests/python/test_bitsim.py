"""`import bitsim` against the command line it runs through: the same case gives the same numbers
and the same files, errors carry the command line's one-line message, progress and Ctrl-C stop a
run. Run by ctest as: python3 test_bitsim.py BITSIM_EXECUTABLE (the module on PYTHONPATH)."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

try:
    import numpy as np
except ImportError:  # ctest reads 77 as skipped
    print("test_bitsim: skipped, no NumPy")
    sys.exit(77)

import bitsim

BITSIM = sys.argv.pop(1) if __name__ == "__main__" else os.environ["BITSIM"]

# A small case: one cutter, coarse voxels, a twentieth of a revolution after no warm-up.
SMALL = ["bit.template=single-cutter", "voxel.size=0.5", "run.warmup_revolutions=0", "run.revolutions=0.05"]
# The same as a dict in the config file's form.
SMALL_DICT = {"bit": {"template": "single-cutter"}, "voxel": {"size": 0.5},
              "run": {"warmup_revolutions": 0, "revolutions": 0.05}}


def cli(*arguments, check=True):
    return subprocess.run([BITSIM, *arguments], capture_output=True, text=True, check=check)


def set_arguments(overrides):
    return [word for override in overrides for word in ("--set", override)]


def without_timings(summary):
    return {k: v for k, v in summary.items() if k not in ("wall_time_s", "phase_times_s")}


class Scratch(unittest.TestCase):
    def setUp(self):
        self._folder = tempfile.TemporaryDirectory()
        self.folder = self._folder.name

    def tearDown(self):
        self._folder.cleanup()

    def assert_same_columns(self, ours, theirs):
        self.assertEqual(list(ours), list(theirs))
        for name in ours:
            if isinstance(ours[name], np.ndarray):
                self.assertEqual(ours[name].dtype, theirs[name].dtype, name)
                np.testing.assert_array_equal(ours[name], theirs[name], err_msg=name)
            else:
                self.assertEqual(ours[name], theirs[name], name)


class Simulate(Scratch):
    def test_gives_what_the_command_line_writes(self):
        result = bitsim.simulate(overrides=SMALL)
        out = os.path.join(self.folder, "cli")
        cli("simulate", "--quiet", *set_arguments(SMALL), "--out", out)
        written = bitsim.load(out)
        self.assertEqual(without_timings(result.summary), without_timings(written.summary))
        with open(os.path.join(out, "summary.json")) as f:
            self.assertEqual(without_timings(json.load(f)), without_timings(result.summary))
        for table in ("steps", "cutters", "contacts"):
            self.assert_same_columns(getattr(result, table), getattr(written, table))
        self.assertGreater(result.summary["removed_volume_mm3"], 0)

    def test_columns_are_typed_and_one_entry_per_row(self):
        result = bitsim.simulate(overrides=SMALL)
        steps = result.summary["steps"]
        self.assertEqual(result.steps["step"].dtype, np.int64)
        np.testing.assert_array_equal(result.steps["step"], np.arange(steps))
        self.assertEqual(result.steps["wob_N"].dtype, np.float64)
        self.assertEqual(len(result.cutters["volume_mm3"]), steps * len(result.summary["cutters"]))
        # The removed volume of the summary is the sum of the steps' (all measured here).
        self.assertAlmostEqual(float(result.steps["removed_volume_mm3"].sum()),
                               result.summary["removed_volume_mm3"], delta=1e-9 * result.summary["removed_volume_mm3"])
        self.assertAlmostEqual(float(np.mean(result.steps["wob_N"])), result.summary["loads"]["wob_N"]["mean"],
                               delta=1e-9 * abs(result.summary["loads"]["wob_N"]["mean"]))
        # The single cutter's substrate heel rubs the groove's outer wall: contact rows.
        self.assertGreater(len(result.contacts["step"]), 0)
        for name in ("part", "role"):
            self.assertIsInstance(result.contacts[name], list)
            self.assertTrue(all(isinstance(v, str) for v in result.contacts[name]), name)
        # Typed by what the column is, not by its values: a table without rows (the default bit
        # rubs nothing) has them too.
        idle = bitsim.simulate(overrides=["voxel.size=1", "run.warmup_revolutions=0", "run.revolutions=0.01"])
        self.assertEqual(len(idle.contacts["step"]), 0)
        self.assertEqual(idle.contacts["step"].dtype, np.int64)
        self.assertIsInstance(idle.contacts["part"], list)
        self.assertEqual(idle.contacts["area_mm2"].dtype, np.float64)

    def test_a_dict_config_is_its_file(self):
        path = os.path.join(self.folder, "small.json")
        with open(path, "w") as f:
            json.dump(SMALL_DICT, f)
        from_dict = bitsim.simulate(SMALL_DICT)
        from_file = bitsim.simulate(path)
        # Only where relative paths are taken from differs: the working folder, the file's folder.
        self.assertEqual(from_dict.summary.pop("config_folder"), os.getcwd())
        self.assertEqual(from_file.summary.pop("config_folder"), self.folder)
        self.assertEqual(without_timings(from_dict.summary), without_timings(from_file.summary))
        self.assertEqual(bitsim.config(SMALL_DICT), from_dict.summary["config"])

    def test_out_writes_the_results_folder(self):
        out = os.path.join(self.folder, "run")
        result = bitsim.simulate(overrides=SMALL, out=out)
        self.assertEqual(bitsim.load(out).summary, result.summary)
        self.assertTrue(os.path.exists(os.path.join(out, "bit_rubbing.vtp")))

    def test_progress_is_told_every_step(self):
        told = []
        result = bitsim.simulate(overrides=SMALL, progress=lambda done, total: told.append((done, total)))
        steps = result.summary["steps"]
        self.assertEqual(told, [(i, steps) for i in range(1, steps + 1)])
        self.assertTrue(all(isinstance(done, int) for done, _ in told))

    def test_an_exception_in_progress_stops_the_run_and_is_raised(self):
        told = []

        def progress(done, total):
            told.append(done)
            if done >= 3:
                raise ZeroDivisionError("stop here")

        with self.assertRaisesRegex(ZeroDivisionError, "stop here"):
            bitsim.simulate(overrides=SMALL, progress=progress)
        self.assertEqual(told[-1], 3)

    def test_an_exception_at_the_last_step_is_raised(self):
        def progress(done, total):
            if done == total:
                raise ZeroDivisionError("at the end")

        with self.assertRaisesRegex(ZeroDivisionError, "at the end"):
            bitsim.simulate(overrides=SMALL, progress=progress)

    def test_ctrl_c_stops_the_run_and_leaves_python_s_handler(self):
        def progress(done, total):
            if done == 2:
                signal.raise_signal(signal.SIGINT)

        out = os.path.join(self.folder, "cancelled")
        with self.assertRaisesRegex(KeyboardInterrupt, r"cancelled at step 2 of \d+ \(t = [^)]+ s\); nothing written"):
            bitsim.simulate(overrides=SMALL, out=out, progress=progress)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.json")))
        with self.assertRaises(KeyboardInterrupt):  # Python's own handler again
            signal.raise_signal(signal.SIGINT)
            time.sleep(1)

    def test_a_run_on_another_thread_leaves_ctrl_c_to_python(self):
        import threading
        seen = []
        worker = threading.Thread(target=lambda: seen.append(bitsim.simulate(overrides=SMALL).summary["steps"]))
        worker.start()
        worker.join()
        self.assertEqual(len(seen), 1)
        with self.assertRaises(KeyboardInterrupt):
            signal.raise_signal(signal.SIGINT)
            time.sleep(1)

    def test_the_exact_engine_is_the_command_line_s(self):
        result = bitsim.simulate(overrides=SMALL, engine="brep")
        self.assertEqual(result.summary["engine"], "brep")
        out = os.path.join(self.folder, "brep")
        cli("simulate", "--quiet", "--engine", "brep", *set_arguments(SMALL), "--out", out)
        theirs = bitsim.load(out).summary
        self.assertEqual(result.summary["steps"], theirs["steps"])
        # The exact engine on two cores can differ in the last digits from run to run
        # (docs/results.md), so the numbers agree to 1e-12, not bitwise.
        for ours, cli_value in ((result.summary["removed_volume_mm3"], theirs["removed_volume_mm3"]),
                                (result.summary["loads"]["wob_N"]["mean"], theirs["loads"]["wob_N"]["mean"])):
            self.assertAlmostEqual(ours, cli_value, delta=1e-12 * abs(cli_value))


class Errors(Scratch):
    def test_bad_input_is_the_command_line_s_one_line(self):
        path = os.path.join(self.folder, "bad.json")
        with open(path, "w") as f:
            json.dump({"motion": {"rpm": -5}}, f)
        with self.assertRaises(bitsim.InputError) as raised:
            bitsim.simulate(path)
        self.assertIsInstance(raised.exception, ValueError)
        line = cli("simulate", "--quiet", path, check=False)
        self.assertEqual(line.returncode, 2)
        self.assertEqual(line.stderr, "bitsim: " + str(raised.exception) + "\n")

    def test_a_dict_is_named_in_messages(self):
        with self.assertRaisesRegex(bitsim.InputError, r"^<config dict>: motion\.rpmm: .*'motion\.rpm'"):
            bitsim.simulate({"motion": {"rpmm": 60}})
        with self.assertRaisesRegex(bitsim.InputError, r"^<config dict>: not a JSON value"):
            bitsim.simulate({"motion": {"rpm": float("nan")}})
        with self.assertRaisesRegex(bitsim.InputError, "config: expected None, a file path or a dict, got int"):
            bitsim.simulate(3)
        with self.assertRaisesRegex(bitsim.InputError, "engine 'exact': choose voxel or brep"):
            bitsim.simulate(engine="exact")
        with self.assertRaisesRegex(bitsim.InputError, "no summary.json"):
            bitsim.load(self.folder)

    def test_a_failed_run_is_a_run_error(self):
        # A results folder that is a file is refused before the run; one that cannot be made
        # (under /proc, for root too) fails the run at its end.
        path = os.path.join(self.folder, "file")
        open(path, "w").close()
        with self.assertRaisesRegex(bitsim.InputError, "exists and is not a folder"):
            bitsim.simulate(overrides=SMALL, out=path)
        with self.assertRaises(bitsim.RunError) as raised:
            bitsim.simulate(overrides=SMALL, out="/proc/bitsim/run")
        self.assertIsInstance(raised.exception, RuntimeError)
        self.assertIn("/proc/bitsim/run", str(raised.exception))


class Bit(unittest.TestCase):
    def test_the_cutter_table_is_the_summary_s(self):
        table = bitsim.bit()
        summary = bitsim.simulate(overrides=["voxel.size=1", "run.warmup_revolutions=0", "run.revolutions=0.01"]).summary
        self.assertEqual(table["name"], summary["bit"]["name"])
        self.assertEqual(table["blades"], summary["bit"]["blades"])
        self.assertEqual(len(table["cutters"]["id"]), summary["bit"]["cutters"])
        np.testing.assert_array_equal(table["cutters"]["radius_mm"], [c["radius_mm"] for c in summary["cutters"]])
        np.testing.assert_array_equal(table["cutters"]["blade"], [c["blade"] for c in summary["cutters"]])
        self.assertEqual(set(table["cutters"]["table"]), {"cylinder"})
        # `bitsim bit` prints the same radii to two decimals.
        printed = cli("bit").stdout.splitlines()
        rows = [line.split() for line in printed if line.split() and line.split()[0].isdigit()]
        self.assertEqual([float(row[3]) for row in rows], [round(r, 2) for r in table["cutters"]["radius_mm"]])


class Sweep(Scratch):
    GRID = {"motion.rpm": [60, 120], "motion.rop": "10:30:2"}

    def test_is_the_command_line_s_sweep(self):
        told = []
        out = os.path.join(self.folder, "py")
        sweep = bitsim.sweep(overrides=SMALL, grid=self.GRID, out=out, jobs=2,
                             progress=lambda done, total: told.append((done, total)))
        self.assertEqual(len(sweep), 4)
        self.assertEqual(sweep.table["status"], ["ok"] * 4)
        self.assertEqual(told[-1], (4.0, 4))
        self.assertTrue(all(isinstance(done, float) for done, _ in told))
        self.assertTrue(all(0 <= done <= total for done, total in told))
        cli_out = os.path.join(self.folder, "cli")
        cli("sweep", "--quiet", *set_arguments(SMALL), "--grid", "motion.rpm=60,120", "--grid", "motion.rop=10:30:2",
            "--jobs", "1", "--out", cli_out)
        # The command line's folder read back through bitsim.sweep, the same sweep: its sets are
        # complete, so none runs again.
        cli_table = bitsim.sweep(overrides=SMALL, grid={"motion.rpm": "60,120", "motion.rop": "10:30:2"},
                                 out=cli_out, progress=lambda done, total: self.fail("a set ran again")).table
        ours = {k: v for k, v in sweep.table.items() if k != "wall_time_s"}
        self.assert_same_columns(ours, {k: v for k, v in cli_table.items() if k != "wall_time_s"})
        fourth = sweep.result(4)
        self.assertEqual(fourth.summary["config"]["motion"]["rpm"], 120)
        self.assertEqual(fourth.summary["config"]["motion"]["rop"], 30)
        self.assertEqual(fourth.summary["loads"]["wob_N"]["mean"], sweep.table["wob_N_mean"][3])
        with self.assertRaisesRegex(bitsim.InputError, "no set 5"):
            sweep.result(5)
        self.assertTrue(os.path.isabs(sweep.folder))

    def test_numpy_values_make_a_grid(self):
        out = os.path.join(self.folder, "numpy")
        sweep = bitsim.sweep(overrides=SMALL, grid={"motion.rpm": np.array([60, 120])}, out=out)
        np.testing.assert_array_equal(sweep.table["motion.rpm"], [60, 120])

    def test_a_dict_config_is_its_own_sweep(self):
        out = os.path.join(self.folder, "dict")
        bitsim.sweep(SMALL_DICT, grid={"motion.rpm": [60]}, out=out)
        with self.assertRaisesRegex(bitsim.InputError, "another sweep"):
            bitsim.sweep(dict(SMALL_DICT, motion={"rop": 5}), grid={"motion.rpm": [60]}, out=out)

    def test_needs_a_grid_or_cases(self):
        with self.assertRaisesRegex(bitsim.InputError, "either grid or cases"):
            bitsim.sweep(out=self.folder)


class Schema(unittest.TestCase):
    def test_is_the_command_line_s(self):
        self.assertEqual(bitsim.json_schema(), json.loads(cli("config", "--json-schema").stdout))
        self.assertEqual(bitsim.config(overrides=["motion.rpm=150"]),
                         json.loads(cli("config", "--set", "motion.rpm=150").stdout))


if __name__ == "__main__":
    unittest.main(verbosity=2)
