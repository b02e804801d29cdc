#!/usr/bin/env python3
"""fourws against what a user would pick instead (issue "Performance", part 2).

The paper's 10 s ramp steer (0 until 0.5 s, linear to 2 deg road-wheel angle over 1 s, then
held) at 20 m/s, timed in one invocation, so both sides see the same machine state:

* fourws (Rust, native release build): the full 10-state model, RK4 at 1 ms, through the
  library's ``run()`` and through a bare RK4 loop; the linear bicycle model (v, r) in the same
  loop, the floor for any vehicle model. Measured by the example
  ``crates/fourws-core/examples/bench_ramp.rs``, built here with ``cargo build --release --example``
  and run directly.
* CommonRoad's multi-body model (PyPI ``commonroad-vehicle-models``, ``vehicle_dynamics_mb``,
  29 states, BMW 320i = ``parameters_vehicle2``, the set its unit tests use), integrated with a
  classical RK4 at 1 ms written here, and with scipy's ``solve_ivp`` (RK45, ``max_step`` =
  ``first_step`` = 1 ms). Also the linear bicycle model with fourws' parameters in the same
  Python RK4 loop: the floor for any vehicle model in Python.

The measurements are interleaved: each of --reps rounds runs the Rust example once, then every
Python case, so both sides sample the same (shared) machine over the same minutes.

Writes bench/results/commonroad.json and bench/results/commonroad.md. Run it through
bench/run-commonroad.sh (creates the virtualenv). Options: --reps N, --rust-runs N, --quick.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "bench" / "results"

# The manoeuvre (MODEL.md §6 defaults, as fourws_core::Scenario::new(ScenarioKind::Ramp)).
U0 = 20.0  # m/s
STEER_DEG = 2.0
T0 = 0.5  # s, ramp start
TR = 1.0  # s, ramp time
DURATION = 10.0  # s
DT = 1.0e-3  # s
STEPS = round(DURATION / DT)
STEER_RAD = math.radians(STEER_DEG)
STEER_RATE = STEER_RAD / TR  # rad/s during the ramp

# CommonRoad's inputs are steering *velocity* and longitudinal acceleration. fourws' `hold`
# mode keeps u constant; the nearest CommonRoad equivalent is a stiff proportional speed hold
# on the acceleration input (without it the car loses ~1 m/s over the run to tyre drag).
K_HOLD = 5.0  # 1/s

# fourws' paper parameters (MODEL.md §5, §8): axle stiffnesses, a, b, M, Iz.
CF = 88_800.0  # N/rad, 2·C1f
CR = 87_200.0  # N/rad, 2·C1r
A_M = 0.9
B_M = 1.7
MASS = 1830.0
IZ = 2500.0


def ramp_steer(t: float) -> float:
    """Front road-wheel angle of the ramp, rad (fourws' Scenario::steer_rad)."""
    s = t - T0
    if s <= 0.0:
        return 0.0
    if s < TR:
        return STEER_RAD * s / TR
    return STEER_RAD


def ramp_steer_rate(t: float) -> float:
    """Its derivative, right-continuous at the kinks (a step that starts on a kink sees the
    piece after it; 1e-9 s of slack absorbs the rounding of i·dt)."""
    return STEER_RATE if T0 - 1e-9 <= t < T0 + TR - 1e-9 else 0.0


# --------------------------------------------------------------------------------------------
# One RK4 loop for every Python model (lists, not numpy: faster for 2–29 states).


def rk4_run(f, y0, h: float, n: int):
    y = list(y0)
    h2 = 0.5 * h
    h6 = h / 6.0
    for i in range(n):
        t = i * h
        k1 = f(t, y)
        k2 = f(t + h2, [a + h2 * b for a, b in zip(y, k1)])
        k3 = f(t + h2, [a + h2 * b for a, b in zip(y, k2)])
        k4 = f(t + h, [a + h * b for a, b in zip(y, k3)])
        y = [a + h6 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
    return y


def rk4_trace(f, y0, h: float, n: int, every: int):
    """The same integration, keeping every `every`-th state (untimed sanity run)."""
    y = list(y0)
    out = [(0.0, list(y))]
    h2 = 0.5 * h
    h6 = h / 6.0
    for i in range(n):
        t = i * h
        k1 = f(t, y)
        k2 = f(t + h2, [a + h2 * b for a, b in zip(y, k1)])
        k3 = f(t + h2, [a + h2 * b for a, b in zip(y, k2)])
        k4 = f(t + h, [a + h * b for a, b in zip(y, k3)])
        y = [a + h6 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4)]
        if (i + 1) % every == 0:
            out.append((round((i + 1) * h, 9), list(y)))
    return out


def bicycle_rhs(t, y):
    """Linear bicycle (v, r) at constant u, fourws' parameters: the same equations as
    fourws_core::bicycle::linear_bicycle_derivative (Kl = 0)."""
    v, r = y
    d = ramp_steer(t)
    ff = -CF * ((v + A_M * r) / U0 - d)
    fr = -CR * ((v - B_M * r) / U0)
    return [(ff + fr) / MASS - r * U0, (A_M * ff - B_M * fr) / IZ]


def timed(reps: int, fn):
    """Runs fn once to warm up, then `reps` times; returns (median s, min s, all s, last result)."""
    res = fn()
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        res = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), times, res


# --------------------------------------------------------------------------------------------
# Machine and versions.


def cmd_output(args) -> str:
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unavailable"


def machine_info() -> dict:
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    os_name = platform.platform()
    try:
        for line in Path("/etc/os-release").read_text().splitlines():
            if line.startswith("PRETTY_NAME="):
                pretty = line.split("=", 1)[1].strip().strip('"')
                os_name = f"{pretty} ({platform.system()} {platform.release()})"
    except OSError:
        pass
    return {"cpu": cpu, "logical_cores": os.cpu_count(), "os": os_name, "machine": platform.machine()}


def versions(cargo: str) -> dict:
    def pkg(name):
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return "not installed"

    return {
        "rustc": cmd_output(["rustc", "--version"]),
        "cargo": cmd_output([cargo, "--version"]),
        "python": platform.python_version() + f" ({platform.python_implementation()})",
        "commonroad-vehicle-models": pkg("commonroad-vehicle-models"),
        "scipy": pkg("scipy"),
        "numpy": pkg("numpy"),
    }


def loadavg():
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return None


# --------------------------------------------------------------------------------------------
# The Rust side.


RUST_TARGET = ["--release", "--example", "bench_ramp", "-p", "fourws-core"]


def build_rust(cargo: str) -> str:
    """`cargo build --release --example bench_ramp`; returns the executable's path, which the
    rounds run directly (a `cargo run` per round would wait on the shared target dir's lock
    whenever someone else is compiling)."""
    print("building the Rust example (release) ...", file=sys.stderr, flush=True)
    out = subprocess.run(
        [cargo, "build", "--quiet", "--color", "never", "--message-format", "json", *RUST_TARGET],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    exe = None
    for line in out.splitlines():
        try:
            msg = json.loads(line)
        except ValueError:
            continue
        if msg.get("reason") == "compiler-artifact" and msg.get("target", {}).get("name") == "bench_ramp":
            exe = msg.get("executable") or exe
    if not exe:
        raise RuntimeError("cargo did not report the bench_ramp executable")
    return exe


def run_rust(exe: str, runs: int) -> dict:
    """One invocation of the example: `runs` timed 10 s runs of each Rust row, JSON back."""
    out = subprocess.run([exe, "--json", "--runs", str(runs)], cwd=ROOT, check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def merge_rust(invocations: list[dict]) -> dict:
    """Pools the runs of every invocation: medians over all runs of all rounds."""
    first = invocations[0]
    merged = {k: first[k] for k in ("steps", "dt_s", "speed_m_s", "final")}
    merged["invocations"] = len(invocations)
    merged["runs"] = sum(i["runs"] for i in invocations)
    merged["bicycle_runs"] = sum(i["bicycle_runs"] for i in invocations)
    for key in ("full_harness", "full_library", "bicycle_harness"):
        pooled = [x for i in invocations for x in i[key]["s_all"]]
        med = statistics.median(pooled)
        cpu = [x for i in invocations for x in (i[key].get("cpu_s_all") or [])]
        merged[key] = {"s_median": med, "s_min": min(pooled), "ns_per_step": med / first["steps"] * 1e9,
                       "cpu_s_median": statistics.median(cpu) if cpu else None, "s_all": pooled, "cpu_s_all": cpu}
    for key in ("ns_per_derivative_full", "ns_per_derivative_bicycle", "ns_per_library_step"):
        merged[key] = statistics.median(i[key] for i in invocations)
    return merged


# --------------------------------------------------------------------------------------------
# The CommonRoad side.


def commonroad_setup():
    from vehiclemodels.init_mb import init_mb
    from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
    from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

    p = parameters_vehicle2()
    # init_mb's core state: [sx, sy, steering angle, speed, yaw, yaw rate, slip angle].
    x0 = init_mb([0.0, 0.0, 0.0, U0, 0.0, 0.0, 0.0], p)

    def mb_rhs(t, x):
        # Inputs: steering velocity of the ramp, acceleration that holds U0.
        return vehicle_dynamics_mb(x, [ramp_steer_rate(t), K_HOLD * (U0 - x[3])], p)

    return p, x0, mb_rhs


def commonroad_linear_reference(p) -> dict:
    """CommonRoad's own linear single-track limit for this car (its ST model's axle cornering
    stiffness = p_ky1·Fz, the same per-newton for both axles, hence neutral steer)."""
    g = 9.81
    L = p.a + p.b
    cy = -p.tire.p_ky1  # 1/rad per N of load
    cf = cy * p.m * g * p.b / L
    cr = cy * p.m * g * p.a / L
    k = p.m * (p.b * cr - p.a * cf) / (L * L * cf * cr)
    r = U0 * STEER_RAD / (L * (1.0 + k * U0 * U0))
    return {
        "wheelbase_m": L,
        "mass_kg": p.m,
        "axle_stiffness_front_n_per_rad": cf,
        "axle_stiffness_rear_n_per_rad": cr,
        "stability_factor_s2_per_m2": k,
        "r_linear_steady_rad_s": r,
        "r_kinematic_rad_s": U0 * STEER_RAD / L,
    }


def solve_ivp_runner(mb_rhs, x0, **kw):
    import numpy as np
    from scipy.integrate import solve_ivp

    def fun(t, y):
        # tolist(): the model's scalar math is faster on Python floats than on numpy scalars.
        return mb_rhs(t, y.tolist())

    def go():
        sol = solve_ivp(fun, (0.0, DURATION), np.asarray(x0, dtype=float), method="RK45", **kw)
        if not sol.success:
            raise RuntimeError(f"solve_ivp failed: {sol.message}")
        dts = np.diff(sol.t)
        return {
            "steps": len(sol.t) - 1,
            "nfev": int(sol.nfev),
            "step_s_min": float(dts[:-1].min()) if len(dts) > 1 else DURATION,
            "step_s_max": float(dts.max()),
            "last_step_s": float(dts[-1]),
            "final": sol.y[:, -1].tolist(),
        }

    return go


def once(fn):
    """(wall-clock s, thread CPU s, result) of one call. The CPU time leaves out the time the
    thread was descheduled by other load on a shared machine."""
    c0 = time.thread_time()
    t0 = time.perf_counter()
    res = fn()
    t1 = time.perf_counter()
    return t1 - t0, time.thread_time() - c0, res


# --------------------------------------------------------------------------------------------
# Report.


def fmt(x: float, digits: int = 3) -> str:
    if x == 0 or not math.isfinite(x):
        return str(x)
    mag = math.floor(math.log10(abs(x)))
    dec = max(0, digits - 1 - mag)
    return f"{x:,.{dec}f}"


def build_rows(rust: dict, py: dict) -> list[dict]:
    ref_s = rust["full_library"]["s_median"]
    ref_min = rust["full_library"]["s_min"]
    ref_cpu = rust["full_library"].get("cpu_s_median")

    def row(name, lang, integrator, states, src, steps, nfev, note=""):
        s = src["s_median"]
        return {
            "s_min": src["s_min"],
            "ratio_vs_fourws_best": src["s_min"] / ref_min,
            "cpu_s_median": src.get("cpu_s_median"),
            "ratio_vs_fourws_cpu": (src["cpu_s_median"] / ref_cpu) if ref_cpu and src.get("cpu_s_median") else None,
            "name": name,
            "language": lang,
            "integrator": integrator,
            "states": states,
            "ms_per_run": s * 1e3,
            "us_per_step": s / steps * 1e6,
            "steps": steps,
            "derivative_evaluations": nfev,
            "us_per_derivative": s / nfev * 1e6,
            "ratio_vs_fourws": s / ref_s,
            "realtime_factor": DURATION / s,
            "note": note,
        }

    n = STEPS
    rows = [
        row("fourws full model", "Rust", "RK4 1 ms, library run()", 10, rust["full_library"], n, 4 * n + 1,
            "reference; a 41-channel sample emitted per step"),
        row("fourws full model", "Rust", "RK4 1 ms, bare loop", 10, rust["full_harness"], n, 4 * n,
            "same loop as the bicycle rows"),
        row("linear bicycle (fourws parameters)", "Rust", "RK4 1 ms, bare loop", 2,
            rust["bicycle_harness"], n, 4 * n, "floor for any vehicle model, Rust"),
        row("CommonRoad MB (vehicle 2)", "Python", "RK4 1 ms, Python loop", 29, py["mb_rk4"], n, 4 * n),
        row("CommonRoad MB (vehicle 2)", "Python + scipy", "solve_ivp RK45, max_step = first_step = 1 ms", 29,
            py["mb_ivp"], py["mb_ivp"]["steps"], py["mb_ivp"]["nfev"],
            "µs per step = per accepted step"),
    ]
    if "mb_ivp_adaptive" in py:
        a = py["mb_ivp_adaptive"]
        rows.append(row("CommonRoad MB (vehicle 2)", "Python + scipy", "solve_ivp RK45, default tolerances, no max_step",
                        29, a, a["steps"], a["nfev"],
                        "not the same step: what adaptive stepping alone buys"))
    rows.append(row("linear bicycle (fourws parameters)", "Python", "RK4 1 ms, Python loop", 2,
                    py["bicycle_rk4"], n, 4 * n, "floor for any vehicle model, Python"))
    return rows


def spread(key: str, src: dict) -> str:
    xs = src[key]["s_all"]
    return f"{fmt(min(xs) * 1e3)}–{fmt(max(xs) * 1e3)}"


def markdown(res: dict) -> str:
    m, v, rows, san = res["machine"], res["versions"], res["rows"], res["sanity"]
    rust = res["rust"]
    floor = res["floors"]
    ivp = res["python"]["mb_ivp"]
    ada = res["python"].get("mb_ivp_adaptive")
    lines = [
        "# fourws vs CommonRoad's multi-body model: 10 s ramp",
        "",
        f"Generated by `bench/run-commonroad.sh` on {res['date_utc']} (UTC). One invocation: the Rust",
        "timings and the Python timings were taken interleaved on the same machine.",
        "",
        f"* **Machine:** {m['cpu']}, {m['logical_cores']} logical cores, {m['os']}; load average "
        f"{res['loadavg_before']} before, {res['loadavg_after']} after (a shared machine: others may be compiling).",
        f"* **Versions:** {v['rustc']}; Python {v['python']}; commonroad-vehicle-models {v['commonroad-vehicle-models']}; "
        f"scipy {v['scipy']}; numpy {v['numpy']}.",
        f"* **Manoeuvre:** ramp steer 0 until {T0} s, linear to {STEER_DEG}° front road-wheel angle over {TR} s, then held; "
        f"{U0:g} m/s; {DURATION:g} s; {STEPS} steps of {DT * 1e3:g} ms. fourws in `hold` mode (u̇ = 0, Kl = 0). "
        f"CommonRoad gets the ramp's steering velocity ({STEER_RATE:.5f} rad/s for 0.5 ≤ t < 1.5 s) and an "
        f"acceleration {K_HOLD:g}·({U0:g} − v_x) m/s² that holds the speed.",
        f"* **Statistic:** median wall-clock time over {res['settings']['reps']} interleaved rounds; each round runs the "
        f"Rust example once ({res['settings']['rust_runs_per_round']} timed runs of each Rust row, 10× that for the "
        f"Rust bicycle, after a warm-up) and then every Python case once (the Python bicycle 3×), so both sides "
        f"sample the same machine over the same minutes. In all: {rust['runs']} Rust runs ({rust['bicycle_runs']} "
        f"bicycle), {res['settings']['reps']} Python runs per CommonRoad row, {res['settings']['bicycle_reps']} "
        f"for the Python bicycle; one untimed warm-up of each Python case first.",
        "",
        "| model | language | integrator | states | ms per 10 s run | µs per step | derivative evals | µs per derivative | ratio vs fourws | ratio, CPU time | ratio, best runs | × real time |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['name']} | {r['language']} | {r['integrator']} | {r['states']} | {fmt(r['ms_per_run'])} | "
            f"{fmt(r['us_per_step'])} | {r['derivative_evaluations']:,} | {fmt(r['us_per_derivative'])} | "
            f"{fmt(r['ratio_vs_fourws'])} | {fmt(r['ratio_vs_fourws_cpu']) if r['ratio_vs_fourws_cpu'] else 'n/a'} | "
            f"{fmt(r['ratio_vs_fourws_best'])} | {fmt(r['realtime_factor'])} |"
        )
    lines += [
        "",
        "*ratio vs fourws* = this row's median time / the fourws library `run()` median time (> 1: slower than "
        "fourws); *ratio, CPU time* = the same with the median CPU time of the timing thread (Linux "
        "`clock_gettime(CLOCK_THREAD_CPUTIME_ID)` in Rust, `time.thread_time()` in Python), which leaves out time spent "
        "descheduled by other load; *ratio, best runs* = the same with each row's fastest run. The three agree "
        "when the machine is quiet; when they do not, other load was present and the CPU-time ratio is the "
        "better estimate. *× real time* = 10 s / median run time. Times per step and per derivative are the run time "
        "divided by the counts shown (so they include the loop's own overhead).",
        "",
        "## Against the floor",
        "",
        f"* fourws full model vs the linear bicycle, both Rust, same RK4 loop: **{fmt(floor['rust_full_over_bicycle'])}×** "
        f"per step ({fmt(rust['full_harness']['ns_per_step'])} ns vs {fmt(rust['bicycle_harness']['ns_per_step'])} ns). "
        f"Per isolated derivative evaluation: {fmt(rust['ns_per_derivative_full'])} ns vs "
        f"{fmt(rust['ns_per_derivative_bicycle'])} ns (the loop figure for the bicycle is latency-bound: "
        f"its four stages are serial).",
        f"  The library's single `step()` (RK4, outputs returned): {fmt(rust['ns_per_library_step'])} ns.",
        (f"  On CPU time: {fmt(floor['cpu']['rust_full_over_bicycle'])}×." if "cpu" in floor else ""),
        f"* CommonRoad MB vs the linear bicycle, both Python, same RK4 loop: **{fmt(floor['python_mb_over_bicycle'])}×** "
        f"per step. Per isolated derivative call: {fmt(res['python']['mb_us_per_derivative_isolated'])} µs vs "
        f"{fmt(res['python']['bicycle_us_per_derivative_isolated'])} µs."
        + (f" On CPU time: {fmt(floor['cpu']['python_mb_over_bicycle'])}×." if "cpu" in floor else ""),
        f"* The Python floor (linear bicycle in a Python RK4 loop) against the full fourws model in Rust: "
        f"**{fmt(floor['python_bicycle_over_rust_full'])}×** the fourws time — the Rust full model is "
        + ("faster" if floor["python_bicycle_over_rust_full"] > 1 else "slower")
        + " than the cheapest vehicle model a Python user can step this way."
        + (f" On CPU time: {fmt(floor['cpu']['python_bicycle_over_rust_full'])}×." if "cpu" in floor else ""),
        "",
        "## What is compared (read before quoting a ratio)",
        "",
        "* **Different models, different cars.** CommonRoad MB: 29 states (sprung mass 6 DOF incl. heave, front and "
        "rear unsprung masses with roll/heave/lateral, four wheel spins, compliant joints), Pacejka 2002 tyres with "
        "combined slip, explicit right-hand side, BMW 320i parameters (`parameters_vehicle2`, 1 093 kg). fourws: "
        "10 states (planar 3 DOF + sprung roll and pitch), cubic tyres, algebraic wheel spins, one 5×5 linear solve "
        "per derivative evaluation, the paper's 1 830 kg car. MB's right-hand side is the longer one (combined-slip "
        "Pacejka on four wheels: dozens of atan/sin/cos per call); the point of "
        "the comparison is *what a user would pick instead* for a non-linear multi-DOF vehicle with roll, not the "
        "same equations in two languages.",
        "* **Python vs Rust is a language difference too**, and most of the gap is that: the Python bicycle floor "
        "row shows what CPython costs for even the cheapest model in the same loop. CommonRoad's models are plain "
        "Python functions of Python floats (no numpy vectorisation, no JIT); the harness gives them Python lists, "
        "their fastest input (numpy scalars are slower). Nothing was done to speed either side up beyond what "
        "each package ships (fourws: `--release`, LTO).",
        f"* **solve_ivp** (RK45 = Dormand–Prince 5(4), default rtol 1e-3, atol 1e-6) with `max_step = first_step = "
        f"1 ms` took {ivp['steps']:,} steps and {ivp['nfev']:,} evaluations ({ivp['nfev'] / ivp['steps']:.2f} per step: "
        f"six per step with FSAL, so no step was rejected), steps between {ivp['step_s_min'] * 1e3:.4g} and "
        f"{ivp['step_s_max'] * 1e3:.4g} ms apart from a last one of {ivp['last_step_s'] * 1e3:.2g} ms, plus scipy's "
        f"per-step overhead; µs per step is per accepted step. "
        + (f"The adaptive row (no `max_step`: {ada['steps']:,} steps, {ada['nfev']:,} evaluations) is not at the same "
           "step and is shown only to say what adaptive stepping alone buys." if ada else ""),
        f"* **Noise.** Wall-clock times on a shared 2-core machine (load average above). In this run the fourws "
        f"reference ranged {spread('full_library', rust)} ms over its runs and CommonRoad MB (RK4) "
        f"{spread('mb_rk4', res['python'])} ms. Other load inflates both sides (even CPU time, through shared caches "
        "and cores), but not equally from minute to minute: for headline figures, run on a quiet machine and read "
        "the three ratio columns together.",
        "",
        "## Sanity check of the trajectories",
        "",
        "Both models turn the way their convention says: fourws is SAE-like (y right, δ > 0 steers right, r > 0 a "
        "right turn); CommonRoad is ISO-like in the plane (y left, δ > 0 steers left, r > 0 a left turn). With "
        "δ = +2° each gives r > 0, i.e. a turn towards the steered side. The cars differ, so the yaw rates differ; "
        "each is compared with its own linear single-track limit.",
        "",
        "| | fourws full model | CommonRoad MB (RK4 1 ms) | CommonRoad MB (solve_ivp) |",
        "|---|---:|---:|---:|",
        f"| r at 10 s, rad/s | {san['fourws']['r_10s']:.5f} | {san['commonroad']['r_10s']:.5f} | {san['commonroad']['ivp_r_10s']:.5f} |",
        f"| speed at 10 s, m/s | {san['fourws']['u_10s']:.4f} | {san['commonroad']['speed_10s']:.4f} | {san['commonroad']['ivp_speed_10s']:.4f} |",
        f"| lateral velocity at 10 s, m/s | {san['fourws']['v_10s']:.5f} (y right) | {san['commonroad']['v_10s']:.5f} (y left) | |",
        f"| r of its own linear bicycle, rad/s | {san['fourws']['r_linear']:.5f} | {san['commonroad']['r_linear']:.5f} | |",
        f"| r / linear bicycle r | {san['fourws']['r_10s'] / san['fourws']['r_linear']:.4f} | "
        f"{san['commonroad']['r_10s'] / san['commonroad']['r_linear']:.4f} | |",
        f"| stability factor K, s²/m² | {san['fourws']['k']:.4e} | {san['commonroad']['k']:.1e} (neutral) | |",
        f"| lateral acceleration r·u at 10 s, m/s² | {san['fourws']['r_10s'] * san['fourws']['u_10s']:.3f} | "
        f"{san['commonroad']['r_10s'] * san['commonroad']['speed_10s']:.3f} | |",
        f"| roll angle at 10 s, rad | {san['fourws']['phi_10s']:.5f} | {san['commonroad']['roll_10s']:.5f} | |",
        "",
        f"CommonRoad MB yaw rate over time (RK4 1 ms): "
        + ", ".join(f"{t:g} s: {r:.4f}" for t, r in san["commonroad"]["r_trace"])
        + " rad/s.",
        "",
        f"* fourws' car is strongly understeering (K u² = {san['fourws']['k'] * U0 * U0:.3f} at 20 m/s), so its yaw rate "
        f"is about half the kinematic value u·δ/L = {U0 * STEER_RAD / 2.6:.4f} rad/s. CommonRoad's tyre cornering "
        f"stiffness is proportional to the load with the same coefficient front and rear, so its linear limit is "
        f"neutral steer (K ≈ 0): r ≈ u·δ/L = {san['commonroad']['r_kinematic']:.4f} rad/s.",
        f"* The CommonRoad MB trajectory is physically sensible: yaw rate positive for a positive (left) steer, settling "
        f"within {abs(san['commonroad']['r_10s'] / san['commonroad']['r_linear'] - 1) * 100:.1f} % of its linear "
        f"single-track value, speed held at {san['commonroad']['speed_10s']:.3f} m/s. RK4 at 1 ms and solve_ivp agree "
        f"at 10 s to {san['commonroad']['rk4_vs_ivp_max_abs_dynamic']:.1e} in every state but the pose (steady state "
        f"reached); the pose differs by {san['commonroad']['rk4_vs_ivp_yaw']:.1e} rad in yaw and "
        f"{san['commonroad']['rk4_vs_ivp_position_m'] * 1e3:.1f} mm in position, integrated from the transient "
        "(solve_ivp's steps straddle the ramp's kinks; RK4's land on them). "
        "Its roll angle is reported in the package's own sign convention (not mapped to ours).",
        f"* fourws' bare-loop and library runs agree (r at 10 s: {rust['final']['full']['r_rad_s']:.6f} vs "
        f"{rust['final']['library']['r_rad_s']:.6f}); the Python and Rust bicycle loops agree to "
        f"{san['bicycle_python_vs_rust']:.1e} rad/s in r at 10 s.",
        "",
    ]
    return "\n".join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=5, help="rounds; each times every Python case once (bicycle 3x) "
                    "and runs the Rust example once")
    ap.add_argument("--rust-runs", type=int, default=7, help="timed Rust runs of each row per round (median over all)")
    ap.add_argument("--quick", action="store_true", help="2 reps, no adaptive solve_ivp row (a smoke test)")
    ap.add_argument("--out", type=Path, default=RESULTS, help="output folder (default bench/results)")
    args = ap.parse_args()
    if args.quick:
        args.reps = min(args.reps, 2)
        args.rust_runs = min(args.rust_runs, 3)
    reps = max(1, args.reps)
    bicycle_reps = 3 * reps
    rust_runs_per_round = max(1, args.rust_runs)
    cargo = os.environ.get("CARGO") or shutil.which("cargo") or "cargo"

    load_before = loadavg()
    rust_exe = build_rust(cargo)
    p, x0, mb_rhs = commonroad_setup()
    cases = {
        "mb_rk4": ("CommonRoad MB, Python RK4 1 ms", lambda: rk4_run(mb_rhs, x0, DT, STEPS), 1),
        "mb_ivp": ("CommonRoad MB, solve_ivp max_step 1 ms", solve_ivp_runner(mb_rhs, x0, max_step=DT, first_step=DT), 1),
        "bicycle_rk4": ("linear bicycle, Python RK4 1 ms", lambda: rk4_run(bicycle_rhs, [0.0, 0.0], DT, STEPS), 3),
    }
    if not args.quick:
        cases["mb_ivp_adaptive"] = ("CommonRoad MB, solve_ivp adaptive", solve_ivp_runner(mb_rhs, x0), 1)
    # Warm-up, then `reps` rounds; each round runs the Rust example once and every Python case,
    # so both sides sample the same (shared, possibly busy) machine over the same minutes.
    results = {key: fn() for key, (_, fn, _) in cases.items()}
    times = {key: [] for key in cases}
    cpu_times = {key: [] for key in cases}
    rust_runs = []
    for rnd in range(reps):
        print(f"round {rnd + 1}/{reps}: fourws (Rust) ...", file=sys.stderr, flush=True)
        rust_runs.append(run_rust(rust_exe, rust_runs_per_round))
        for key, (label, fn, k) in cases.items():
            print(f"round {rnd + 1}/{reps}: {label} ...", file=sys.stderr, flush=True)
            for _ in range(k):
                dt, dc, results[key] = once(fn)
                times[key].append(dt)
                cpu_times[key].append(dc)
    rust = merge_rust(rust_runs)
    py = {}
    for key in cases:
        entry = {"s_median": statistics.median(times[key]), "s_min": min(times[key]), "s_all": times[key],
                 "cpu_s_median": statistics.median(cpu_times[key]), "cpu_s_all": cpu_times[key]}
        res_k = results[key]
        entry.update(res_k if isinstance(res_k, dict) else {"final": res_k})
        py[key] = entry
    y_rk4 = py["mb_rk4"]["final"]
    y_bike = py["bicycle_rk4"]["final"]

    # Python cost of one derivative, at the state after 5 s of the manoeuvre (untimed trace).
    trace = rk4_trace(mb_rhs, x0, DT, STEPS, every=500)
    x_mid = dict(trace).get(5.0, trace[len(trace) // 2][1])
    n_eval = 2000 if not args.quick else 500
    med, _, _, _ = timed(reps, lambda: [mb_rhs(5.0, x_mid) for _ in range(n_eval)])
    py["mb_us_per_derivative_isolated"] = med / n_eval * 1e6
    med, _, _, _ = timed(reps, lambda: [bicycle_rhs(5.0, [-0.04, 0.13]) for _ in range(20 * n_eval)])
    py["bicycle_us_per_derivative_isolated"] = med / (20 * n_eval) * 1e6
    load_after = loadavg()

    # Sanity.
    cr_lin = commonroad_linear_reference(p)
    k_fourws = MASS * (B_M * CR - A_M * CF) / ((A_M + B_M) ** 2 * CF * CR)
    ivp_final = py["mb_ivp"]["final"]
    sanity = {
        "fourws": {
            "r_10s": rust["final"]["full"]["r_rad_s"],
            "u_10s": rust["final"]["full"]["u_m_s"],
            "v_10s": rust["final"]["full"]["v_m_s"],
            "phi_10s": rust["final"]["full"]["phi_rad"],
            "r_linear": rust["final"]["r_linear_bicycle_steady_rad_s"],
            "k": k_fourws,
        },
        "commonroad": {
            "r_10s": y_rk4[5],
            "speed_10s": math.hypot(y_rk4[3], y_rk4[10]),
            "v_10s": y_rk4[10],
            "roll_10s": y_rk4[6],
            "steer_10s_rad": y_rk4[2],
            "ivp_r_10s": ivp_final[5],
            "ivp_speed_10s": math.hypot(ivp_final[3], ivp_final[10]),
            "rk4_vs_ivp_max_abs_dynamic": max(abs(a - b) for i, (a, b) in enumerate(zip(y_rk4, ivp_final)) if i not in (0, 1, 4)),
            "rk4_vs_ivp_yaw": abs(y_rk4[4] - ivp_final[4]),
            "rk4_vs_ivp_position_m": math.hypot(y_rk4[0] - ivp_final[0], y_rk4[1] - ivp_final[1]),
            "r_linear": cr_lin["r_linear_steady_rad_s"],
            "r_kinematic": cr_lin["r_kinematic_rad_s"],
            "k": cr_lin["stability_factor_s2_per_m2"],
            "linear_reference": cr_lin,
            "r_trace": [(t, y[5]) for t, y in trace if t in (1.0, 1.5, 2.0, 3.0, 5.0, 10.0)],
        },
        "bicycle_python_vs_rust": abs(y_bike[1] - rust["final"]["bicycle"]["r_rad_s"]),
    }

    rows = build_rows(rust, py)
    floors = {
        "rust_full_over_bicycle": rust["full_harness"]["s_median"] / rust["bicycle_harness"]["s_median"],
        "python_mb_over_bicycle": py["mb_rk4"]["s_median"] / py["bicycle_rk4"]["s_median"],
        "python_bicycle_over_rust_full": py["bicycle_rk4"]["s_median"] / rust["full_library"]["s_median"],
    }
    if rust["full_harness"].get("cpu_s_median") and rust["bicycle_harness"].get("cpu_s_median"):
        floors["cpu"] = {
            "rust_full_over_bicycle": rust["full_harness"]["cpu_s_median"] / rust["bicycle_harness"]["cpu_s_median"],
            "python_mb_over_bicycle": py["mb_rk4"]["cpu_s_median"] / py["bicycle_rk4"]["cpu_s_median"],
            "python_bicycle_over_rust_full": py["bicycle_rk4"]["cpu_s_median"] / rust["full_library"]["cpu_s_median"],
        }
    res = {
        "date_utc": time.strftime("%Y-%m-%d %H:%M", time.gmtime()),
        "machine": machine_info(),
        "versions": versions(cargo),
        "loadavg_before": load_before,
        "loadavg_after": load_after,
        "settings": {
            "speed_m_s": U0, "steer_deg": STEER_DEG, "ramp_start_s": T0, "ramp_time_s": TR,
            "duration_s": DURATION, "dt_s": DT, "steps": STEPS, "speed_hold_gain_per_s": K_HOLD,
            "reps": reps, "bicycle_reps": bicycle_reps, "rust_runs_per_round": rust_runs_per_round, "commonroad_parameters": "parameters_vehicle2 (BMW 320i)",
        },
        "rows": rows,
        "floors": floors,
        "rust": rust,
        "python": py,
        "sanity": sanity,
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "commonroad.json").write_text(json.dumps(res, indent=2) + "\n")
    md = markdown(res)
    (args.out / "commonroad.md").write_text(md)
    print(md)
    print(f"wrote {args.out / 'commonroad.md'} and {args.out / 'commonroad.json'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
