"""Issue 10's benchmark: 5e6 points from Python (tire.eval on numpy arrays) against the Rust
batch API (MagicFormula::evaluate_batch on the same points, all threads). Target: Python at most
2x the Rust time. Run from the repository root after installing the package:

    python crates/kingpin-py/bench.py
"""

import pathlib
import time

import numpy as np

import kingpin
from kingpin import _kingpin

ROOT = pathlib.Path(__file__).resolve().parents[2]
N = 5_000_000


def main() -> None:
    t = kingpin.Tire.from_tir(ROOT / "tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir")
    i = np.arange(N)
    fz = 2000.0 + 8000.0 * i / N
    kappa = -0.2 + 0.4 * ((i * 7) % 101) / 100.0
    alpha = -0.2 + 0.4 * ((i * 13) % 97) / 96.0
    rust = min(_kingpin.bench_batch(t._t, fz, kappa, alpha) for _ in range(3))
    py = []
    for _ in range(3):
        t0 = time.perf_counter()
        out = t.eval(fz, kappa, alpha)
        py.append(time.perf_counter() - t0)
    assert out["Fy"].shape == (N,)
    best = min(py)
    print(f"{N} points: Rust batch API {rust:.3f} s ({1e9 * rust / N:.0f} ns/point), "
          f"Python tire.eval {best:.3f} s ({1e9 * best / N:.0f} ns/point); ratio {best / rust:.2f} (target <= 2)")


if __name__ == "__main__":
    main()
