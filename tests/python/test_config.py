"""uavmarl.make_config: the CLI's keys, aliases, presets and INI files, in the CLI's order,
and the CLI's error messages for bad input."""

import unittest

import uavmarl

import support


class MakeConfig(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = support.ScratchDir()

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_defaults_are_the_schemas(self):
        config = uavmarl.make_config()
        self.assertEqual(config["fleet.size"], 8)
        self.assertEqual(config["tasks.arrival_rate"], 0.2)
        self.assertIs(config["comm.relay"], False)
        self.assertEqual(config["reward.shaping"], "table")
        self.assertEqual(config.origin("fleet.size"), "default")
        self.assertIn("ppo.lr", config)  # the algorithms' keys, as `uavmarl train` has
        self.assertIn("train.env_steps", config.keys())

    def test_overrides_take_python_values_full_names_and_aliases(self):
        config = uavmarl.make_config(overrides={
            "fleet": 12, "tasks.arrival_rate": 0.3, "comm.relay": True,
            "train.env_steps": "2M", "ppo.hidden": [64, 32], "seed": 7})
        self.assertEqual(config["fleet.size"], 12)
        self.assertEqual(config["tasks.arrival_rate"], 0.3)
        self.assertIs(config["comm.relay"], True)
        self.assertEqual(config["train.env_steps"], 2_000_000)
        self.assertEqual(config["ppo.hidden"], "64,32")
        self.assertEqual(config["run.seed"], 7)
        self.assertEqual(config.origin("fleet.size"), "overrides")
        self.assertIn("fleet.size=12", repr(config))
        self.assertEqual(repr(uavmarl.make_config()), "uavmarl.Config(defaults)")

    def test_precedence_is_the_clis(self):
        # defaults < presets < INI files in order < overrides
        first = self.dir.write("first.ini", "[fleet]\nsize = 3\n[tasks]\narrival_rate = 0.25\n")
        second = self.dir.write("second.ini", "[fleet]\nsize = 5\n")
        config = uavmarl.make_config(ini=[first, second], preset="paper-table",
                                     overrides={"tasks.deadline_critical": 7})
        self.assertEqual(config["fleet.size"], 5)
        self.assertEqual(config.origin("fleet.size"), second + ":2")
        self.assertEqual(config["tasks.arrival_rate"], 0.25)
        self.assertEqual(config["tasks.deadline_urgent"], 20)  # paper-table's
        self.assertTrue(config.origin("tasks.deadline_urgent").startswith("preset paper-table"))
        self.assertEqual(config["tasks.deadline_critical"], 7)

    def test_the_same_as_the_cli_resolves(self):
        # `uavmarl eval` stores its resolved configuration in the result file.
        ini = self.dir.write("same.ini", "[fleet]\nsize = 3\n")
        code, _, err = support.run_uavmarl(
            ["eval", "--config", ini, "--preset", "paper-table", "--arrival-rate", "0.3",
             "--episodes", "1", "--quiet", "--out", "same.h5"], self.dir.path)
        self.assertEqual(code, 0, err)
        import h5py
        with h5py.File(self.dir.file("same.h5"), "r") as f:
            stored = f.attrs["config"]
        stored = stored.decode() if isinstance(stored, bytes) else stored
        config = uavmarl.make_config(ini=ini, preset="paper-table",
                                     overrides={"arrival-rate": 0.3, "episodes": 1,
                                                "quiet": True, "out": "same.h5"})
        self.assertEqual(config, uavmarl.make_config(ini=self.dir.write("stored.ini", stored)))
        self.assertNotEqual(config, uavmarl.make_config(ini=ini))

    def test_an_unknown_key_in_an_ini_file_is_the_clis_message(self):
        bad = self.dir.write("bad-key.ini", "[fleet]\nsise = 3\n")
        code, _, err = support.run_uavmarl(["eval", "--config", bad, "--episodes", "1"],
                                           self.dir.path)
        self.assertEqual(code, 2)
        with self.assertRaises(ValueError) as raised:
            uavmarl.make_config(ini=bad)
        self.assertEqual(str(raised.exception), support.cli_error(err))
        self.assertIn("fleet.size", str(raised.exception))  # the close match

    def test_a_bad_value_is_the_clis_message_with_its_origin(self):
        code, _, err = support.run_uavmarl(["eval", "--fleet.size", "0", "--episodes", "1"],
                                           self.dir.path)
        self.assertEqual(code, 2)
        with self.assertRaises(ValueError) as raised:
            uavmarl.make_config(overrides={"fleet.size": 0})
        self.assertEqual(str(raised.exception),
                         support.cli_error(err).replace("command line", "overrides"))

    def test_an_unknown_override_names_the_close_match(self):
        with self.assertRaises(ValueError) as raised:
            uavmarl.make_config(overrides={"fleet.sise": 3})
        message = str(raised.exception)
        self.assertIn("unknown key 'fleet.sise'", message)
        self.assertIn("overrides", message)
        self.assertIn("fleet.size", message)

    def test_rules_across_keys_and_files_are_checked_as_the_cli_does(self):
        with self.assertRaisesRegex(ValueError, "must sum to 1"):
            uavmarl.make_config(overrides={"tasks.p_critical": 0.5})
        with self.assertRaisesRegex(ValueError, "unknown preset 'nope'"):
            uavmarl.make_config(preset="nope")
        missing = self.dir.file("missing.ini")
        with self.assertRaisesRegex(ValueError, "missing.ini"):
            uavmarl.make_config(ini=missing)
        with self.assertRaisesRegex(ValueError, "no-such-scenario.csv"):
            uavmarl.make_config(overrides={"scenario.file": self.dir.file("no-such-scenario.csv")})
        malformed = self.dir.write("malformed.ini", "[fleet\nsize = 3\n")
        with self.assertRaisesRegex(ValueError, "malformed.ini:1"):
            uavmarl.make_config(ini=malformed)

    def test_python_values_of_no_key_type_are_refused(self):
        with self.assertRaisesRegex(TypeError, "overrides\\['fleet.size'\\]"):
            uavmarl.make_config(overrides={"fleet.size": object()})
        with self.assertRaises(TypeError):
            uavmarl.make_config(overrides=[("fleet.size", 3)])
        with self.assertRaises(KeyError):
            uavmarl.make_config()["fleet.sise"]


if __name__ == "__main__":
    unittest.main()
