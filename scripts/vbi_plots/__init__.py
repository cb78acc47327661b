"""Figures of vbi_monitor results, after Dong et al. (2023), Figures 3, 5 and 13-15.

The package behind scripts/plot_results.py (the entry point and its command line):
  readers    the inputs: vbi_simulate's CSV, scenario files, the model's modes
             (vbi_simulate --modes-output, --modes F1,F2, or the bag's modal_frequencies)
             recorded bags and the 3D bridge's .vtu
  reference  the independent modal (RK4) solution the verification figures compare against
  signal     filters, amplitude spectrum, peak interpolation and the analysis node's mode match
  figures    one function per figure
  cli        argument parser and sub-commands
"""

PROG = "plot_results.py"


class InputError(Exception):
    """Bad input: reported as 'plot_results.py: error: ...', exit status 2."""
