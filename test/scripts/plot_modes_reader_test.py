#!/usr/bin/env python3
"""Unit checks of scripts/vbi_plots: the reader of vbi_simulate --modes-output files and the
mode match that copies vbi::matchModes. Run from anywhere with Debian's /usr/bin/python3;
plot_results_test.sh runs it."""

import os
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "scripts"))
from vbi_plots import InputError  # noqa: E402
from vbi_plots.readers import read_modes_file  # noqa: E402
from vbi_plots.signal import match_mode  # noqa: E402

GOOD = ('mode,frequency_hz,description,A1.amplitude,A2.amplitude\n'
        '1,3.5256800000000001,"vertical bending of \'girder_2\', 1 half-wave",0.001,0.02\n'
        '2,3.5289999999999999,"a ""quoted"" word, and a comma",-0.015,-0.004\n'
        '3,4.25,,0,1e-3\n')


class ModesFileReader(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, text):
        path = os.path.join(self.dir.name, "modes.csv")
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_reads_frequencies_quoted_descriptions_and_amplitudes_per_sensor(self):
        m = read_modes_file(self.write(GOOD))
        self.assertEqual(m.frequencies, [3.52568, 3.529, 4.25])
        self.assertEqual(m.descriptions, ["vertical bending of 'girder_2', 1 half-wave",
                                          'a "quoted" word, and a comma', ""])
        self.assertEqual(m.sensor_names, ["A1", "A2"])
        self.assertEqual(m.amplitudes_at("A2"), [0.02, -0.004, 1e-3])
        self.assertEqual(m.amplitudes_at("A1"), [0.001, -0.015, 0.0])
        self.assertIsNone(m.amplitudes_at("A9"))

    def assertRefused(self, text, *words):
        with self.assertRaises(InputError) as e:
            read_modes_file(self.write(text))
        for w in words:
            self.assertIn(w, str(e.exception))

    def test_refuses_bad_files_naming_line_and_column(self):
        self.assertRefused("", "empty")
        self.assertRefused("t,midspan.displacement\n0,0\n", "header starts 't,midspan")
        self.assertRefused("mode,frequency_hz,description,A1\n1,2,x,0\n", "'A1'")
        self.assertRefused("mode,frequency_hz,description,A1.amplitude\n1,2,x\n", "line 2")
        self.assertRefused("mode,frequency_hz,description,A1.amplitude\n1,two,x,0\n",
                           "line 2, column 'frequency_hz': 'two'")
        self.assertRefused("mode,frequency_hz,description,A1.amplitude\n1,2,x,nan\n",
                           "column 'A1.amplitude'")
        self.assertRefused("mode,frequency_hz,description,A1.amplitude\n2,2,x,0\n",
                           "column 'mode'")
        self.assertRefused("mode,frequency_hz,description\n", "no mode rows")
        with self.assertRaises(InputError) as e:
            read_modes_file(os.path.join(self.dir.name, "missing.csv"))
        self.assertIn("missing.csv", str(e.exception))


class MatchMode(unittest.TestCase):
    """The rule of vbi::matchModes (src/core/signal/modal_identification.cpp)."""

    MODEL = [3.52568, 3.52900, 4.25]

    def test_nearest_frequency_without_amplitudes(self):
        m = match_mode(3.5296, self.MODEL, 0.01)
        self.assertEqual(m.model_index, 1)
        self.assertAlmostEqual(m.relative_error, (3.5296 - 3.529) / 3.529)
        self.assertTrue(m.within_tolerance)

    def test_close_modes_told_apart_by_the_amplitude_at_the_sensor(self):
        m = match_mode(3.5296, self.MODEL, 0.01, [0.02, -0.004, 1e-3])
        self.assertEqual(m.model_index, 0)
        self.assertAlmostEqual(m.relative_error, (3.5296 - 3.52568) / 3.52568)
        # The sign of a mode shape is arbitrary: |amplitude| counts.
        self.assertEqual(match_mode(3.5296, self.MODEL, 0.01, [0.001, -0.015, 0.0]).model_index,
                         1)
        # Equal amplitudes: the nearest stays.
        self.assertEqual(match_mode(3.5296, self.MODEL, 0.01, [0.01, 0.01, 0.0]).model_index, 1)

    def test_amplitudes_ignored_when_the_nearest_is_outside_the_tolerance(self):
        m = match_mode(3.9, self.MODEL, 0.01, [0.0, 0.0, 1.0])
        self.assertEqual(m.model_index, 2)  # nearest: 4.25 is 8.2 % away, 3.529 is 10.5 %
        self.assertFalse(m.within_tolerance)
        # A tight tolerance leaves the nearest outside: the amplitudes are not consulted.
        self.assertEqual(match_mode(3.5296, self.MODEL, 0.0001, [1.0, 0.0, 0.0]).model_index, 1)

    def test_no_model_no_match(self):
        self.assertEqual(match_mode(3.5, [], 0.01).model_index, -1)


if __name__ == "__main__":
    unittest.main(verbosity=1)
