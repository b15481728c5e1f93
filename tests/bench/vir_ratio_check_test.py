#!/usr/bin/env python3
"""tools/bench/scripts/vir_ratio_check.py on rows made up here: a passing run,
and the broken variants it must fail (RMSE over the ratio, holes, a missing
MVR row, an unmeasured RMSE)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools", "bench", "scripts"))
import vir_ratio_check  # noqa: E402


def row(technique, rmse, holes=None, views=8, res=256):
    r = {"scene": "scene_10k", "technique": technique, "views": views, "res": res, "rmse": rmse, "extra": {}}
    if holes is not None:
        r["extra"]["holes"] = holes
    return r


class VirRatioCheckTest(unittest.TestCase):
    def test_within_the_ratio_and_watertight_passes(self):
        _, failures = vir_ratio_check.check([row("mvr", 0.0715), row("vir_hybrid", 0.0750, holes=0)])
        self.assertEqual(failures, [])

    def test_rmse_over_the_ratio_fails(self):
        _, failures = vir_ratio_check.check([row("mvr", 0.0715), row("vir_hybrid", 0.0820, holes=0)])
        self.assertEqual(len(failures), 1)
        self.assertIn("RMSE ratio 1.147", failures[0])

    def test_holes_fail(self):
        _, failures = vir_ratio_check.check([row("mvr", 0.0715), row("vir_hybrid", 0.0700, holes=3)])
        self.assertEqual(failures, ["scene_10k V8 R256: 3 holes"])

    def test_a_missing_reference_or_measurement_fails(self):
        self.assertTrue(vir_ratio_check.check([row("vir_hybrid", 0.07, holes=0)])[1])
        self.assertTrue(vir_ratio_check.check([row("mvr", 0.07), row("vir_hybrid", None, holes=0)])[1])
        self.assertTrue(vir_ratio_check.check([row("mvr", 0.07), row("vir_hybrid", 0.07)])[1])
        self.assertTrue(vir_ratio_check.check([row("mvr", 0.07)])[1])


if __name__ == "__main__":
    unittest.main()
