"""Benchmarks behind ``make bench`` (not tests: timings depend on the machine).

1. A 10⁶-sample Monte Carlo reconstruction (the OneBox-child case with ranges), samples/s,
   against a plain Python loop that solves the same samples one at a time (scipy's brentq
   on the scalar model), in the same run.
2. The vectorised forward model (:func:`pedthrow.throw.throw` on 10⁶ cases), evaluations/s,
   against a Python loop over the same cases.
3. ``make all`` against papermill executing as many empty notebooks with the same kernel:
   how close the build is to its floor.

Targets on the project's 2-core machine: the reconstruction in under 2 s; the vectorised
forward model at least 100 times faster than the loop. The script prints a table, writes it
to ``--out`` (``make bench``: ``build/bench.md``), rewrites the README's benchmark block only
with ``--readme`` (``make bench-readme``), and exits 1 if a target is missed.

Usage: ``python benchmarks/bench.py [--skip-build] [--out FILE] [--readme]``
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import nbformat
import numpy as np
from scipy.optimize import brentq

from pedthrow.paths import NOTEBOOKS, ROOT
from pedthrow.reconstruct import reconstruct, uniform
from pedthrow.throw import throw

BEGIN = "<!-- bench:begin (written by make bench-readme: python benchmarks/bench.py --readme) -->"
END = "<!-- bench:end -->"
CASE = dict(
    vehicle_mass=2350.0,
    pedestrian_mass=23.0,
    impact_angle=uniform(0.0, np.radians(10.0)),
    restitution=uniform(0.0, 0.3),
    impulse_ratio=uniform(0.0, 0.1),
    ground_drag=uniform(0.45, 0.75),
    launch_height=uniform(0.6, 0.7),
    vehicle_decel=0.7,
)


def best_of(fn, repeat=3):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return min(times), out


def bench_reconstruction(n=1_000_000, loop_n=300):
    t_vec, res = best_of(lambda: reconstruct(18.76, **CASE, samples=n, seed=0, progress=False))
    d = res.draws
    fixed = res.fixed_inputs

    def loop():
        out = []
        for i in range(loop_n):

            def gap(v, i=i):
                return (
                    float(
                        throw(
                            v,
                            fixed["vehicle_mass"],
                            fixed["pedestrian_mass"],
                            d["impact_angle"][i],
                            d["restitution"][i],
                            d["impulse_ratio"][i],
                            d["ground_drag"][i],
                            d["launch_height"][i],
                            fixed["vehicle_decel"],
                        ).throw_distance
                    )
                    - 18.76
                )

            out.append(brentq(gap, 0.5, 70.0, xtol=1e-5))
        return np.array(out)

    t_loop, v_loop = best_of(loop, repeat=1)
    assert np.allclose(v_loop * 3.6, res.speed_kmh[:loop_n], atol=1e-3)  # same answers
    return {
        "seconds": t_vec,
        "samples_per_s": n / t_vec,
        "loop_samples_per_s": loop_n / t_loop,
        "ratio": (n / t_vec) / (loop_n / t_loop),
        "p50": res.percentiles[50],
    }


def bench_forward(n=1_000_000, loop_n=3000):
    rng = np.random.default_rng(0)
    e, f_p = rng.uniform(0, 0.3, n), rng.uniform(0.45, 0.75, n)
    v = rng.uniform(5.0, 20.0, n)

    def vec():
        return throw(v, 2350.0, 23.0, 0.1, e, 0.05, f_p, 0.666, 0.7, 0.2).throw_distance

    def loop():
        return np.array(
            [
                float(
                    throw(
                        v[i], 2350.0, 23.0, 0.1, e[i], 0.05, f_p[i], 0.666, 0.7, 0.2
                    ).throw_distance
                )
                for i in range(loop_n)
            ]
        )

    t_vec, s_vec = best_of(vec)
    t_loop, s_loop = best_of(loop, repeat=1)
    assert np.allclose(s_loop, s_vec[:loop_n])
    return {
        "seconds": t_vec,
        "evals_per_s": n / t_vec,
        "loop_evals_per_s": loop_n / t_loop,
        "ratio": (n / t_vec) / (loop_n / t_loop),
    }


def bench_build():
    stems = sorted(NOTEBOOKS.glob("[0-9][0-9]_*.py"))
    env = dict(os.environ)
    t = time.perf_counter()
    subprocess.run(
        ["make", "-s", "all"],
        cwd=ROOT,
        check=True,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    t_all = time.perf_counter() - t
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for i in range(len(stems)):
            nb = nbformat.v4.new_notebook()
            nb.cells.append(nbformat.v4.new_code_cell("pass"))
            p = Path(tmp) / f"empty{i}.ipynb"
            nbformat.write(nb, p)
            paths.append(p)
        t = time.perf_counter()
        for p in paths:
            subprocess.run(
                [
                    sys.executable,
                    "-m",
                    "papermill",
                    str(p),
                    str(p),
                    "-k",
                    "pedthrow",
                    "--no-progress-bar",
                ],
                check=True,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
        t_empty = time.perf_counter() - t
    return {"notebooks": len(stems), "make_all_s": t_all, "empty_s": t_empty}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip-build", action="store_true", help="skip timing make all")
    ap.add_argument("--out", type=Path, help="also write the table to this file (e.g. build/)")
    ap.add_argument("--readme", action="store_true", help="rewrite the README's benchmark block")
    a = ap.parse_args(argv)
    rec, fwd = bench_reconstruction(), bench_forward()
    build = None if a.skip_build else bench_build()
    ok_rec, ok_fwd = rec["seconds"] < 2.0, fwd["ratio"] >= 100.0
    lines = [
        f"Measured by `make bench` on {platform.machine()}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}.",
        "",
        "| benchmark | vectorised | plain Python loop | ratio | target | met |",
        "|---|---:|---:|---:|---|---|",
        f"| 10⁶-sample reconstruction | {rec['seconds']:.2f} s "
        f"({rec['samples_per_s']:,.0f} samples/s) | {rec['loop_samples_per_s']:,.0f} samples/s | "
        f"{rec['ratio']:,.0f}× | under 2 s | {'yes' if ok_rec else 'NO'} |",
        f"| forward model, 10⁶ cases | {fwd['evals_per_s']:,.0f} evaluations/s | "
        f"{fwd['loop_evals_per_s']:,.0f} evaluations/s | {fwd['ratio']:,.0f}× | ≥ 100× | "
        f"{'yes' if ok_fwd else 'NO'} |",
    ]
    if build:
        lines += [
            "",
            f"`make all` ({build['notebooks']} notebooks, run {os.cpu_count()} at a time): "
            f"{build['make_all_s']:.1f} s; papermill on {build['notebooks']} empty notebooks "
            f"with the same kernel, one after another: {build['empty_s']:.1f} s (the floor); "
            f"ratio {build['make_all_s'] / build['empty_s']:.2f}× (target ≤ 1.5×: "
            f"{'met' if build['make_all_s'] <= 1.5 * build['empty_s'] else 'NOT met'}).",
        ]
    text = "\n".join(lines)
    print(text)
    if a.out:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(text + "\n", encoding="utf-8")
    readme = ROOT / "README.md"
    body = readme.read_text(encoding="utf-8")
    if a.readme and BEGIN in body and build is not None:
        head, rest = body.split(BEGIN, 1)
        readme.write_text(f"{head}{BEGIN}\n{text}\n{END}{rest.split(END, 1)[1]}", encoding="utf-8")
    return 0 if ok_rec and ok_fwd else 1


if __name__ == "__main__":
    sys.exit(main())
