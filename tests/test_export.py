"""The embedded export (``glider export c``): its generation, the library it writes, the library
against the package (golden vectors, in the loop), on a Cortex-M4 where the tools exist."""

from __future__ import annotations

import json
import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import glider
from derive import catalog, embedded  # noqa: F401  (catalog declares the functions)
from derive import export as derive_export
from derive.registry import REGISTRY, Spec, laws
from glider._manifest import vector
from glider._native import function
from glider.cli import main
from glider.errors import ArgumentError
from glider.export import HostLibrary, export_c, export_laws, export_manifest, run_in_loop, source_dir
from glider.scenario import load_scenario
from tests.conftest import relative_error
from tests.samplers import sample_inputs

ROOT = Path(__file__).resolve().parents[1]
HAVE_CC = shutil.which("cc") is not None and shutil.which("make") is not None
ARM_TOOLS = ("arm-none-eabi-gcc", "arm-none-eabi-nm", "arm-none-eabi-size", "qemu-system-arm")


def _missing_arm() -> list[str]:
    """What the Cortex-M4 part needs and this machine lacks (tools, then newlib's semihosting)."""
    missing = [t for t in ARM_TOOLS if shutil.which(t) is None]
    if not missing:
        found = subprocess.run(["arm-none-eabi-gcc", "-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard",
                                "-mfpu=fpv4-sp-d16", "-print-file-name=librdimon.a"],
                               capture_output=True, text=True).stdout.strip()
        if not Path(found).is_absolute():
            missing.append("newlib's librdimon.a")
    return missing


MISSING_ARM = _missing_arm()
needs_cc = pytest.mark.skipif(not HAVE_CC, reason="no host C compiler or make")
needs_arm = pytest.mark.skipif(bool(MISSING_ARM), reason="Cortex-M4 part skipped: "
                               f"{', '.join(MISSING_ARM)} not found (Debian: gcc-arm-none-eabi, "
                               "libnewlib-arm-none-eabi, qemu-system-arm)")
LIBM = {"acos", "asin", "atan", "atan2", "cos", "sin", "tan", "acosh", "asinh", "atanh", "cosh",
        "sinh", "tanh", "exp", "exp2", "expm1", "log", "log10", "log1p", "log2", "cbrt", "fabs",
        "hypot", "pow", "sqrt", "erf", "erfc", "ceil", "floor", "fmod", "round", "trunc",
        "copysign", "fmax", "fmin", "remainder", "sincos"}


# ---- the rewrites of derive/embedded.py -----------------------------------------------------

def test_single_precision_rewrites_calls_and_literals_only_in_code():
    text = ('#define casadi_real float\n/* sin(x) 1.5 */\n  a1=sin(a0);\n  a2=atan2(a1,1.);\n'
            '  a3=casadi_fmax(a2,5.0000000000000000e-01);\n  a4=(2.*a3);\n  if (res[0]!=0) '
            'res[0][3]=a4;\n  return "sqrt(2.5)";')
    out = embedded.single_precision(text)
    assert "a1=sinf(a0);" in out and "a2=atan2f(a1,1.f);" in out
    assert "casadi_fmax(a2,5.0000000000000000e-01f)" in out and "a4=(2.f*a3);" in out
    assert "res[0][3]=a4" in out                      # integers untouched
    assert "/* sin(x) 1.5 */" in out and '"sqrt(2.5)"' in out   # comments and strings untouched
    embedded.check_single_precision(out)
    with pytest.raises(ValueError, match="line 3"):
        embedded.check_single_precision(text)


def test_constant_reads_become_macros_and_nothing_else_reads_them():
    text = "  a0=arg[5]? arg[5][3] : 0;\n  a1=arg[0]? arg[0][2] : 0;\n  a2=arg[4]? arg[4][10] : 0;"
    out = embedded.constant_reads(text, {5: "P", 4: "GAINS"})
    assert out.splitlines() == ["  a0=GLIDER_CONST(arg[5], P, 3);", "  a1=arg[0]? arg[0][2] : 0;",
                                "  a2=GLIDER_CONST(arg[4], GAINS, 10);"]
    embedded.check_no_reads(out, {5: "P", 4: "GAINS"})
    with pytest.raises(ValueError, match="input 0"):
        embedded.check_no_reads(out, {0: "X"})


def test_unused_parameters_get_a_void_cast_and_minmax_a_ternary():
    text = ("static int f(const double** arg, double** res, int* iw, double* w, int mem) {\n"
            "  res[0][0] = arg[0][0];\n  return 0;\n}\n"
            "static double casadi_fmax(double x, double y) {\n  return fmax(x, y);\n}")
    out = embedded.ternary_minmax(embedded.void_unused_parameters(text))
    assert "  (void)iw; (void)w; (void)mem;" in out.splitlines()
    assert "return x>y ? x : y;" in out and "fmax(x" not in out


# ---- the generated export sources --------------------------------------------------------------

def test_the_export_offers_every_registered_law():
    """Data-driven: the laws of the export are the registry's (Spec.law), each with the stateless
    signature or, for a law with memory (Spec.update), the memory signature and its update."""
    meta = export_manifest()
    assert meta["laws"] == laws() and sorted(meta["laws"]) == export_laws()
    assert set(laws()) >= {"simplified", "exact", "robust"}
    assert meta["updates"] == derive_export.updates() == {"robust": "glider_robust_update_local"}
    for law, name in laws().items():
        spec = REGISTRY[name]
        want = derive_export.MEMORY_LAW_INPUTS if spec.update else derive_export.LAW_INPUTS
        assert tuple(a.name for a in spec.inputs) == want, law
        for generated in (name, spec.update) if spec.update else (name,):
            assert (source_dir() / "f32" / f"{generated}.c").is_file()
    update = REGISTRY["glider_robust_update_local"]
    assert tuple(a.name for a in update.inputs) == derive_export.UPDATE_INPUTS


def test_a_new_law_is_exported_by_its_registration_alone(tmp_path, monkeypatch):
    """A Spec registered with a new law (here a stand-in with the simplified law's expressions)
    appears in the export's sources and manifest, nothing else; a law with memory whose update
    does not have the wrapper's signature is refused."""
    base = REGISTRY["glider_controller"]
    other = Spec("glider_controller_other", base.unit, base.inputs, base.outputs, base.build,
                 doc="stand-in", law="other")
    monkeypatch.setitem(REGISTRY, other.name, other)
    functions = {n: REGISTRY[n].function() for n in derive_export.exported_functions()}
    text = derive_export.generate_export(tmp_path, functions)
    meta = json.loads(text)
    assert meta["laws"]["other"] == "glider_controller_other" and "other" not in meta["updates"]
    for precision in ("f64", "f32"):
        source = (tmp_path / "export" / precision / "glider_controller_other.c").read_text()
        assert "int glider_controller_other(const casadi_real** arg" in source
    robust = REGISTRY["glider_controller_robust_local"]
    broken = Spec(robust.name, robust.unit, robust.inputs, robust.outputs, robust.build,
                  law="robust", update="glider_robust_update")   # the absolute form's update
    monkeypatch.setitem(REGISTRY, robust.name, broken)
    with pytest.raises(ValueError, match="its update glider_robust_update has the signature"):
        derive_export.generate_export(tmp_path, functions)


def test_edited_or_foreign_sources_are_refused(tmp_path, monkeypatch):
    import glider.export as export

    copy = tmp_path / "export"
    shutil.copytree(source_dir(), copy)
    monkeypatch.setattr(export, "SOURCE_DIRS", (copy,))
    try:
        export.export_manifest.cache_clear()
        assert export.export_manifest()["laws"] == laws()
        law = copy / "f32" / "glider_controller_exact.c"
        law.write_text(law.read_text().replace("a000=", "a000 =", 1))
        export.export_manifest.cache_clear()
        with pytest.raises(glider.StaleLibraryError, match="glider_controller_exact.c"):
            export.export_manifest()
        (copy / "manifest.json").write_text((copy / "manifest.json").read_text() + " ")
        export.export_manifest.cache_clear()
        with pytest.raises(glider.StaleLibraryError, match="not the export"):
            export.export_manifest()
    finally:
        export.export_manifest.cache_clear()


def test_single_precision_sources_have_no_double_operation():
    for name in derive_export.exported_functions():
        text = (source_dir() / "f32" / f"{name}.c").read_text()
        embedded.check_single_precision(text)
        assert "#if GLIDER_SINGLE != 1" in text
        assert re.search(r"(?<![\w.])(sin|cos|atan2|sqrt|tanh|asin|floor)\(", text) is None


def test_constant_inputs_are_read_through_the_macro():
    meta = export_manifest()
    for name in derive_export.exported_functions():
        text = (source_dir() / "f64" / f"{name}.c").read_text()
        for i, arg in enumerate(REGISTRY[name].inputs):
            reads = re.findall(rf"arg\[{i}\]\? arg\[{i}\]\[\d+\] : 0", text)
            if arg.name in meta["functions"][name]["constants"]:
                assert not reads and f"GLIDER_CONST(arg[{i}]," in text, (name, arg.name)


@pytest.mark.parametrize("name", derive_export.OBSERVER_FUNCTIONS)
def test_local_observer_matches_the_observer(name, lib, params, p_vec, rng):
    """The measurement-centred observer is the observer, translated (compiled, double, 1e-12)."""
    absolute = lib.function(name.removesuffix("_local"))
    local = lib.function(name)
    worst = 0.0
    for _ in range(200):
        inputs = sample_inputs("glider_observer_step", absolute.signature, rng, params, p_vec)
        z_hat = inputs.pop("z_hat")
        anchor = z_hat[0:3] + rng.uniform(-0.05, 0.05, 3)
        local_inputs = {k: v for k, v in inputs.items() if k in local.inputs}
        got = local(r_hat=np.r_[z_hat[0:3] - anchor, z_hat[3:6]], anchor=anchor, **local_inputs)
        want = absolute(z_hat=z_hat, **{k: v for k, v in inputs.items() if k in absolute.inputs})
        if name.endswith("step_local"):
            y_pos = inputs["y"][0:3]
            got_abs = np.r_[got["r_hat_next"][0:3] + y_pos, got["r_hat_next"][3:6]]
            scale = np.abs(want["z_hat_next"]).max()
            worst = max(worst, np.abs(got_abs - want["z_hat_next"]).max() / scale)
        else:
            worst = max(worst, relative_error(got["x_hat"], want["x_hat"]))
    assert worst <= 1e-12, worst


_PRED = vector("robust_state").index("x_pred")          # the absolute prediction's first entry
_LAST = vector("robust_local").index("x_last")           # the last state given, in the local form


def _local_memory(absolute: np.ndarray, last: np.ndarray) -> np.ndarray:
    """The measurement-centred memory of the package's robust memory, relative to ``last``."""
    return np.r_[absolute[:_PRED], absolute[_PRED:_PRED + 12] - last, last, absolute[_PRED + 12:]]


def test_the_golden_memory_blocks_cover_the_memory():
    """The golden test's blocks of the robust law's memory are the vector robust_local, in order."""
    from glider.export import MEMORY_BLOCKS
    names = vector("robust_local")
    assert sum(size for _, size in MEMORY_BLOCKS) == len(names)
    assert names.index("x_last") == sum(size for block, size in MEMORY_BLOCKS[:4])
    assert names.index("m0_shed") == sum(size for block, size in MEMORY_BLOCKS[:5])
    assert names.index("m0_ratio") == sum(size for block, size in MEMORY_BLOCKS[:6])
    assert names.index("m0_ref_last") == sum(size for block, size in MEMORY_BLOCKS[:7])
    bias = [n for n in names if n.endswith("_bias")]
    assert names[-len(bias):] == tuple(bias) == vector("robust_state")[-len(bias):]
    assert MEMORY_BLOCKS[-1] == ("bias", len(bias))


def test_local_robust_law_is_the_robust_law(lib, params, p_vec, rng):
    """The export's robust law (measurement-centred memory) is the package's (absolute memory):
    the command, the state it sees, and the memory after the period (prediction = last + offset),
    compiled, double, 1e-12 relative."""
    law, law_local = lib.function("glider_controller_robust"), lib.function("glider_controller_robust_local")
    update, update_local = lib.function("glider_robust_update"), lib.function("glider_robust_update_local")
    worst = {"law": 0.0, "memory": 0.0}
    for _ in range(200):
        inputs = sample_inputs("glider_controller_robust", law.signature, rng, params, p_vec)
        absolute = inputs.pop("robust_state")
        last = inputs["x"] + rng.uniform(-0.02, 0.02, 12)
        want = law(robust_state=absolute, **inputs)
        got = law_local(robust_state=_local_memory(absolute, last), **inputs)
        for key, value in want.items():
            worst["law"] = max(worst["law"], relative_error(got[key], value))
        u = rng.uniform(params.limits.lower, params.limits.upper)
        common = dict(zeta=want["zeta"], F=want["F"], u=u, u_ref=inputs["u_ref"],
                      robust_gains=inputs["robust_gains"], p=inputs["p"], dt=inputs["dt"])
        nxt = update(robust_state=absolute, x_seen=want["x_seen"], **common)["robust_state_next"]
        nxt_local = update_local(robust_state=_local_memory(absolute, last), x=inputs["x"],
                                 **common)["robust_state_next"]
        assert np.array_equal(nxt_local[_LAST:_LAST + 12], inputs["x"] if nxt[0] else np.zeros(12))
        rebuilt = np.r_[nxt_local[:_PRED], nxt_local[_PRED:_PRED + 12] + nxt_local[_LAST:_LAST + 12],
                        nxt_local[_LAST + 12:]]
        worst["memory"] = max(worst["memory"], relative_error(rebuilt, nxt))
    assert max(worst.values()) <= 1e-12, worst


def test_local_robust_law_takes_a_heading_that_wraps(params):
    """The measurement-centred memory keeps psi relative to the last one given: fed the heading
    wrapped to (-pi, pi] (a compass) instead of continuous, along a spiral that turns several
    times, the robust law commands the same inputs (1e-9) and keeps the same memory (up to whole
    turns in psi)."""
    run = glider.simulate("spiral", "bc-robust", params=params, duration=200.0)
    assert np.ptp(run.x[:, 5]) > 4 * np.pi           # several turns: the wrap is exercised
    constants = dict(p=params, gains=glider.BacksteppingGains.default(),
                     robust_gains=glider.RobustGains.default(), dt=np.array([0.02]))
    law = function("glider_controller_robust_local", **constants)
    update = function("glider_robust_update_local", **{k: v for k, v in constants.items()
                                                       if k != "gains"})
    size = len(vector("robust_local"))
    memory = {"continuous": np.zeros(size), "wrapped": np.zeros(size)}
    u_copy = load_scenario("spiral").inputs_at(run.t)     # the band and its trim on
    for k in range(run.x.shape[0]):
        outs = {}
        for form in memory:
            x = run.x[k].copy()
            if form == "wrapped":
                x[5] = math.atan2(math.sin(x[5]), math.cos(x[5]))
            out = law(x=x, pd=run.blocks["pose"][k], dpd=run.blocks["pose_dot"][k],
                      ddpd=run.blocks["pose_ddot"][k], u_ref=u_copy[k], robust_state=memory[form])
            memory[form] = update(robust_state=memory[form], x=x, zeta=out["zeta"], F=out["F"],
                                  u=run.u[k], u_ref=u_copy[k])["robust_state_next"]
            outs[form] = out
        assert np.abs(outs["wrapped"]["u"] - outs["continuous"]["u"]).max() <= 1e-9, k
        turns = (memory["continuous"] - memory["wrapped"]) / (2 * np.pi)
        psi_last = vector("robust_local").index("psi_last")
        assert np.abs(np.delete(turns, psi_last)).max() * 2 * np.pi <= 1e-9, k
        assert abs(turns[psi_last] - round(turns[psi_last])) <= 1e-9, k


def test_the_measurement_centred_form_rests_on_translation_invariance():
    from derive import observer

    observer._check_translation_invariant()  # the model does not depend on the position
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 3), ca.SX.sym("p", 34)
    from derive.model import dynamics
    assert not ca.depends_on(dynamics(x, u, p), x[0:3])
    assert ca.depends_on(dynamics(x, u, p), x[3:6])   # the check can fail


# ---- the exported library ---------------------------------------------------------------------

EXPORTS = [("exact", False), ("exact", True), ("simplified", False), ("simplified", True),
           ("robust", False), ("robust", True)]


@pytest.fixture(scope="module")
def exports(tmp_path_factory):
    root = tmp_path_factory.mktemp("exports")
    out = {}
    for law, single in EXPORTS:
        out[law, single] = export_c(root / f"{law}_{'f32' if single else 'f64'}", law=law,
                                    float32=single).path
    return out


def _make(folder: Path, *targets: str) -> subprocess.CompletedProcess:
    return subprocess.run(["make", "-C", str(folder), *targets], capture_output=True, text=True,
                          timeout=600)


@needs_cc
@pytest.mark.parametrize("law, single", EXPORTS, ids=[f"{law}-{'f32' if s else 'f64'}"
                                                      for law, s in EXPORTS])
def test_exported_library_passes_its_own_tests(exports, law, single):
    """`make test` in the export: strict C99 build, golden vectors from the package's functions
    (struct and baked parameters), symbol table, example."""
    folder = exports[law, single]
    done = _make(folder, "test")
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "-std=c99 -Wall -Wextra -Werror -pedantic" in done.stdout
    assert done.stdout.count("\nPASS\n") == 2          # struct and baked
    bound = "rtol 0.0001 atol 1e-05" if single else "rtol 1e-12 atol 0"
    assert done.stdout.count(bound) == 2
    assert f"glider_robot {law} {'float' if single else 'double'} struct" in done.stdout
    assert "import only libm" in done.stdout and "no writable data" in done.stdout
    assert "period  9 status 0" in done.stdout        # the example ran
    assert done.stdout.count("two-phase  pass") == 2  # glider_control_step + glider_control_applied
    if law == "robust":                                # its memory is compared, block by block
        assert done.stdout.count("d_hat") >= 8 and "GROUPS calibration=1 law=31 advance=31" in done.stdout


@needs_cc
def test_symbol_table_is_libm_only(exports):
    """Independently of the export's script: the objects together import only libm functions."""
    folder = exports["exact", True]
    assert _make(folder, "lib").returncode == 0
    objects = sorted((folder / "build" / "host").glob("*.o"))
    assert {o.stem for o in objects} >= {"glider_robot", "glider_controller_exact"}
    nm = lambda *a: subprocess.run(["nm", *a], capture_output=True, text=True, check=True).stdout  # noqa: E731
    defined = {line.split()[-1] for line in nm("--defined-only", *map(str, objects)).splitlines()
               if len(line.split()) == 3}
    undefined = {line.split()[-1] for line in nm("-u", *map(str, objects)).splitlines()
                 if line.strip() and not line.endswith(":")} - defined
    assert undefined and all(s.removesuffix("f") in LIBM for s in undefined), undefined
    assert not any(s in LIBM for s in undefined), f"double math in a float build: {undefined}"
    writable = [line for line in nm(*map(str, objects)).splitlines()
                if len(line.split()) == 3 and line.split()[1] in "BbDdCGgSs"]
    assert writable == []


@needs_cc
def test_a_broken_library_fails_its_tests(exports, tmp_path):
    """The harness can fail: a law whose command is off by one ulp-scale amount is caught."""
    folder = tmp_path / "broken"
    shutil.copytree(exports["exact", False], folder)
    source = folder / "glider_robot.c"
    text = source.read_text()
    source.write_text(text.replace("return guard(out);", "out->u[1] *= 1.000001; return guard(out);"))
    done = _make(folder, "test-struct")
    assert done.returncode != 0 and "FAIL" in done.stdout


def test_export_is_deterministic(tmp_path):
    a = export_c(tmp_path / "a", law="exact", float32=True).path
    b = export_c(tmp_path / "b", law="exact", float32=True).path
    files = sorted(p.relative_to(a).as_posix() for p in a.rglob("*") if p.is_file())
    assert "test/golden_vectors.h" in files and "glider_controller_exact.c" in files
    for name in files:
        if name != "glider-run.json":
            assert (a / name).read_bytes() == (b / name).read_bytes(), name
    generated = (a / "glider_controller_exact.c").read_bytes()
    assert generated == (source_dir() / "f32" / "glider_controller_exact.c").read_bytes()
    record = json.loads((a / "glider-run.json").read_text())
    assert "glider_vehicle.c" in record["files"]


def test_export_errors_are_one_line(tmp_path, capsys):
    cases = [
        (["--law", "nope"], "--law 'nope'"),
        (["--law", "exact", "--vehicle", "rogue"], "--vehicle rogue: a glide vehicle"),
        (["--law", "exact", "--vehicle", "seawing"], "--vehicle seawing: a roll vehicle"),
        (["--law", "exact", "--vehicle", str(tmp_path / "none.toml")], "none.toml: [file]"),
        (["--law", "exact", "--pid-gains", "nope"], "argument --pid-gains: invalid choice: 'nope'"),
    ]
    for args, message in cases:
        try:
            status = main(["export", "c", "--out", str(tmp_path / "out"), *args])
        except SystemExit as exc:       # argparse's own exit path (a choice it checks)
            status = exc.code
        err = capsys.readouterr().err
        assert status == 2 and err.count("\n") == 1 and message in err, (args, err)
        assert "Traceback" not in err
    (tmp_path / "file").write_text("")
    assert main(["export", "c", "--law", "exact", "--out", str(tmp_path / "file")]) == 2
    assert "is not a folder" in capsys.readouterr().err
    with pytest.raises(ArgumentError, match="dt"):
        export_c(tmp_path / "x", law="exact", dt=0.0)
    with pytest.raises(ArgumentError, match="robust_gains: the exact law has no such settings"):
        export_c(tmp_path / "x", law="exact", robust_gains=glider.RobustGains.default())
    with pytest.raises(glider.GainError, match="smooth"):
        export_c(tmp_path / "x", law="robust", robust_gains={"smooth": 0.5})
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").glob("*.c"))


def test_cli_writes_the_library(tmp_path, capsys):
    status = main(["export", "c", "--vehicle", "default", "--law", "simplified", "--out",
                   str(tmp_path / "lib"), "--float32"])
    assert status == 0
    out = capsys.readouterr().out
    assert "simplified law" in out and "float" in out
    config = (tmp_path / "lib" / "glider_robot_config.h").read_text()
    assert "#define GLIDER_SINGLE 1" in config and "GLIDER_LAW_FN glider_controller\n" in config
    glider.outputs.verify(tmp_path / "lib")


# ---- in the loop ------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def libraries(exports):
    if not HAVE_CC:
        pytest.skip("no host C compiler or make")
    return {key: HostLibrary(folder) for key, folder in exports.items()}


@pytest.mark.parametrize("law", ["exact", "simplified", "robust"])
def test_double_library_in_the_loop_is_the_package(libraries, law):
    """The double export in the package's closed loop gives the package's own run."""
    run = run_in_loop(libraries[law, False], "spiral", duration=60.0)
    package = glider.simulate("spiral", f"bc-{law}+obs", duration=60.0)
    assert np.abs(run["x"] - package.x).max() <= 1e-9
    assert np.array_equal(run["flags"], package.blocks["flags"])


def test_two_phase_step_in_the_loop_is_the_package_with_actuators(libraries, monkeypatch):
    """The vehicle's actuators (rate limits) and a current: the double robust export run with
    glider_control_step, then glider_control_applied with the actuators' positions, gives the
    package's bc-robust+obs run in the field (whose observer and estimator take the applied input).
    Reporting the command instead (the applied input ignored) does not."""
    kwargs = dict(duration=60.0, actuators="vehicle", current=(0.05, -0.02, 0.0))
    lib = libraries["robust", False]
    run = run_in_loop(lib, "sawtooth", **kwargs)
    package = glider.simulate("sawtooth", "bc-robust+obs", **kwargs)
    assert np.abs(run["u"] - run["u_cmd"]).max() > 0.1       # the actuators do lag the command
    assert np.abs(run["x"] - package.x).max() <= 1e-9
    assert np.abs(run["u_cmd"] - package.blocks["u_cmd"]).max() <= 1e-9
    assert np.array_equal(run["flags"], package.blocks["flags"])
    real = lib.applied
    monkeypatch.setattr(lib, "applied", lambda g, u: real(g, g.u_pending[:]))
    wrong = run_in_loop(lib, "sawtooth", **kwargs)
    assert np.abs(wrong["x"] - package.x).max() > 1e-3


@pytest.mark.parametrize("scenario", ["sawtooth", "spiral", "arbitrary"])
@pytest.mark.parametrize("law", ["exact", "simplified", "robust"])
def test_float32_in_the_loop(libraries, scenario, law):
    """float32 controller and observer against float64, the same plant, noise and reference:
    planar RMS difference <= 1 mm, and no flag raised that float64 does not raise."""
    r64 = run_in_loop(libraries[law, False], scenario)
    r32 = run_in_loop(libraries[law, True], scenario)
    planar = np.hypot(*(r32["x"][:, 0:2] - r64["x"][:, 0:2]).T)
    assert np.sqrt(np.mean(planar**2)) <= 1e-3
    raised64, raised32 = r64["flags"].any(axis=0), r32["flags"].any(axis=0)
    assert not (raised32 & ~raised64).any()
    assert not (r32["status"] != 0).any()               # never the safe input, never held
    assert np.abs(r32["x"][:, 2] - r64["x"][:, 2]).max() <= 1e-3


@pytest.mark.parametrize("turns", [100, 1000])
def test_float32_robust_law_with_a_wound_up_heading(libraries, turns):
    """A heading wound up over a long spiral mission (100 or 1000 turns added to psi: the same
    run in exact arithmetic): the float32 robust law stays within 1 mm planar RMS of float64 on
    the sawtooth, as the exact law does. The robust law's memory in the package's absolute form
    loses there (0.6 mm at 100 turns, 5.5 mm at 1000, measured): its filter keeps the predicted
    heading, rounded to the float spacing of psi at every period, and amplifies that rounding by
    (tau + dt) / dt; the export's measurement-centred memory does not (make bench-embedded)."""
    r64 = run_in_loop(libraries["robust", False], "sawtooth", heading_turns=turns)
    r32 = run_in_loop(libraries["robust", True], "sawtooth", heading_turns=turns)
    planar = np.hypot(*(r32["x"][:, 0:2] - r64["x"][:, 0:2]).T)
    assert np.sqrt(np.mean(planar**2)) <= 1e-3
    assert not (r32["status"] != 0).any()


def test_float32_robust_law_moved_1_km(libraries):
    """The sawtooth moved 1 km from the origin (float32 position spacing 6e-5 m): the float32
    robust law stays within 1 mm planar RMS of float64 and tracks as float64 does. With the paper's
    planar term ``rho_e cos psi_e`` it did not (207 mm apart, 0.30 m planar after 150 s): the
    sawtooth's target is on its track, and x, y rounded to the same grid put the planar error at
    exactly zero, where that term has a cone (the along-track term is smooth there;
    tests/test_robust.py, docs/robust.md section 3)."""
    r64 = run_in_loop(libraries["robust", False], "sawtooth", position_offset=1000.0)
    r32 = run_in_loop(libraries["robust", True], "sawtooth", position_offset=1000.0)
    planar = np.hypot(*(r32["x"][:, 0:2] - r64["x"][:, 0:2]).T)
    assert np.sqrt(np.mean(planar**2)) <= 1e-3
    assert not (r32["status"] != 0).any()


@pytest.mark.parametrize("law", ["exact", "simplified", "robust"])
def test_float32_law_on_random_states(libraries, params, law):
    """Over the envelope (seeded random states and references, a third within eps of the
    target; for the robust law random memories too), the float32 law raises exactly the float64
    law's flags and commands the same input to 1e-3 of each actuator's range (measured: 5e-5),
    the exact law's quadratic root and its no-real-root branch included.

    One exception, for the robust law only (its disturbance estimate shifts the quadratic of row 2
    further): the no-real-root branch with the vertex far outside the tail's range (|delta_raw| >
    10 delta_max, 0.5 % of the draws). There the tail angle is the vertex -b / 2a of a quadratic
    whose curvature a nearly cancels (a 1e-8 change in the f_ij moves it by 1e-2 rad), rp1 is
    solved at that meaningless unsaturated angle, and float32 commands rp1 within 1e-2 of its
    range (measured: one draw at 1.6e-3, the rest below 3.2e-5); the flags, and so the saturated
    m0 and delta, are the same. A property of the exact law's vertex branch, not of the export."""
    from tests.conftest import random_state
    from tests.samplers import random_reference, random_robust_local

    rng = np.random.default_rng(7)
    span = params.limits.upper - params.limits.lower
    lib32, lib64 = libraries[law, True], libraries[law, False]
    worst, worst_vertex, raised = 0.0, 0.0, np.zeros(8, dtype=bool)
    for _ in range(20000):
        x = random_state(rng)
        ref = random_reference(rng, x, near=rng.uniform() < 0.3)
        x, ref = np.float32(x).astype(float), [np.float32(r).astype(float) for r in ref]
        memory = np.float32(random_robust_local(rng, x)).astype(float) if law == "robust" else None
        o32, o64 = lib32.evaluate_law(x, *ref, memory=memory), lib64.evaluate_law(x, *ref, memory=memory)
        assert list(o32.flags) == list(o64.flags), (x, ref)
        raised |= np.array(o64.flags[:], dtype=bool)
        error = float(np.max(np.abs(np.array(o32.u[:]) - np.array(o64.u[:])) / span))
        far_vertex = o64.flags[5] and abs(o64.u_raw[2]) > 10 * params.limits.upper[2]
        if law == "robust" and far_vertex:
            worst_vertex = max(worst_vertex, error)
        else:
            worst = max(worst, error)
    assert worst <= 1e-3, worst
    assert worst_vertex <= 1e-2, worst_vertex
    assert raised[:3].all() and raised[6]          # saturation and near_target were exercised
    assert raised[5] == (law != "simplified")      # and the exact law's no-real-root branch


def test_safe_input_and_held_memory_in_the_loop(libraries):
    lib = libraries["exact", True]
    y0 = np.r_[0, 0, 1.0, 0, -0.45, 0, 0, 0, 0]
    g = lib.start(y0, [0.25, 0, 0.01])
    ref = (np.r_[0.5, 0, 1.0, -0.45], np.r_[0.25, 0, 0.1, 0], np.zeros(4))
    good = lib.step(g, y0, *ref)
    before = list(g.r_hat)
    bad = lib.step(g, np.r_[y0[:5], np.nan, y0[6:]], *ref)
    assert bad.status == 3 and list(bad.u) == [0.0, 0.0, 0.0] and bad.flags[7] == 1
    assert list(g.r_hat) == before                      # the memory was held
    again = lib.step(g, y0, *ref)
    assert again.status == good.status == 0 and np.isfinite(list(again.u)).all()


def test_robust_memory_restarts_and_the_two_phase_step_in_c(libraries):
    """The robust export: a NaN measurement gives the safe input, holds the observer and restarts
    the law's memory (status 1 | 2 | 4); the next period starts it again. The two-phase step:
    glider_control_applied needs an open period (-5), refuses a non-finite input (-1, the period
    stays open), and an unreported period is closed with its command by the next control step
    (the same memory as glider_step)."""
    lib = libraries["robust", True]
    y0 = np.r_[0, 0, 1.0, 0, -0.45, 0, 0, 0, 0]
    ref = (np.r_[0.5, 0, 1.0, -0.45], np.r_[0.25, 0, 0.1, 0], np.zeros(4))
    g = lib.start(y0, [0.25, 0, 0.01])
    assert lib.step(g, y0, *ref).status == 0 and g.robust_state[0] == 1
    before = list(g.r_hat)
    bad = lib.step(g, np.r_[y0[:5], np.nan, y0[6:]], *ref)
    assert bad.status == 7 and list(bad.u) == [0.0, 0.0, 0.0] and bad.flags[7] == 1
    assert list(g.r_hat) == before and not any(g.robust_state)
    again = lib.step(g, y0, *ref)
    assert again.status == 0 and g.robust_state[0] == 1 and np.isfinite(list(again.u)).all()

    a, b = lib.start(y0, [0.25, 0, 0.01]), lib.start(y0, [0.25, 0, 0.01])
    assert lib.applied(a, [0, 0, 0]) == -5
    for k in range(5):
        y = y0 + 0.01 * k
        out_a = lib.control_step(a, y, *ref)
        if k == 2:
            assert lib.applied(a, [np.nan, 0, 0]) == -1 and a.pending == 1
        elif k != 3:
            assert lib.applied(a, out_a.u[:]) == 0 and a.pending == 0
        out_b = lib.step(b, y, *ref)
        assert list(out_a.u) == list(out_b.u)
    assert lib.applied(a, out_a.u[:]) == -5          # closed once only
    assert list(a.robust_state) == list(b.robust_state) and list(a.r_hat) == list(b.r_hat)


@pytest.mark.parametrize("law", ["exact", "robust"])
def test_a_gyro_spike_is_held_and_an_impossible_applied_input_refused(libraries, params, law):
    """One w2 sample of 300 rad/s (|w| dt = 6): its observer step was finite but wild, every later
    one overflowed, and the observer held that state for good (v_hat 1e54 m/s, MEMORY_HELD every
    period). It is held as a bad reading; the next clean periods step on. An applied input 30x
    beyond a limit was taken (the observer then diverged): it is refused as the package refuses
    it, and one within the slack is not."""
    lib = libraries[law, False]
    y0 = np.r_[0, 0, 1.0, 0, -0.45, 0, 0, 0, 0]
    ref = (np.r_[0.5, 0, 1.0, -0.45], np.r_[0.25, 0, 0.1, 0], np.zeros(4))
    g = lib.start(y0, [0.25, 0, 0.01])
    statuses, speeds = [], []
    for k in range(300):
        y = y0.copy()
        y[0] += 0.25 * 0.02 * k
        if k == 50:
            y[7] = 300.0
        before = list(g.r_hat)
        statuses.append(lib.step(g, y, *ref).status)
        if k == 50:
            assert list(g.r_hat) == before              # held, not stepped
        speeds.append(np.abs(list(g.r_hat)[3:6]).max())
    assert statuses[50] & 2 and not any(s & 2 for i, s in enumerate(statuses) if i != 50), statuses
    assert max(speeds) < 1.0, max(speeds)
    upper, lower = params.limits.upper, params.limits.lower
    out = lib.control_step(g, y0, *ref)
    wild = np.array(out.u[:])
    wild[2] = 30 * upper[2]
    assert lib.applied(g, wild) == -1 and g.pending == 1          # refused, the period still open
    near = np.array(out.u[:])
    near[0] = upper[0] + 0.005 * (upper[0] - lower[0])             # within the 1 % slack
    assert lib.applied(g, near) >= 0 and g.pending == 0


def test_in_the_loop_refuses_another_vehicle(libraries, params):
    with pytest.raises(ArgumentError, match="exported for another vehicle"):
        run_in_loop(libraries["exact", False], "spiral", params=params.replace(m1=5.3), duration=1.0)


def test_the_binding_checks_every_array_before_the_call(libraries):
    """Every array the C side reads is checked for its length first: a short one was read past
    its end (a different command on each call)."""
    pose = np.zeros(4)
    for key in (("exact", False), ("robust", True)):
        lib = libraries[key]
        with pytest.raises(ArgumentError, match=r"x must have shape \(12,\), got \(1,\)"):
            lib.evaluate_law(np.zeros(1), pose, pose, pose)
        with pytest.raises(ArgumentError, match=r"pose_dot must have shape \(4,\)"):
            lib.evaluate_law(np.zeros(12), pose, np.zeros(3), pose)
        with pytest.raises(ArgumentError, match="y0 must have shape"):
            lib.start(np.zeros((9, 1)), np.zeros(3))
        with pytest.raises(ArgumentError, match="controller must be 'bc' or 'pid'"):
            lib.start(np.zeros(9), np.zeros(3), controller="zz")
        g = lib.start(np.zeros(9), np.r_[0.2, 0.0, 0.02])
        with pytest.raises(ArgumentError, match="y must be 9 real numbers"):
            lib.step(g, ["a"] * 9, pose, pose, pose)
        with pytest.raises(ArgumentError, match="g must be an instance"):
            lib.applied(object(), np.zeros(3))
    with pytest.raises(ArgumentError, match=r"memory must have shape"):
        libraries["robust", True].evaluate_law(np.zeros(12), pose, pose, pose, memory=np.zeros(2))


# ---- on a Cortex-M4 ---------------------------------------------------------------------------

@needs_cc
@needs_arm
@pytest.mark.parametrize("law", ["exact", "robust"])
@pytest.mark.parametrize("single", [True, False], ids=["f32", "f64"])
def test_cortex_m4(exports, single, law):
    """Cross-compiled for a Cortex-M4F (hard float), the golden vectors pass on the emulated
    mps2-an386; sizes per function and instruction counts are reported."""
    folder = exports[law, single]
    sizes = _make(folder, "m4")
    assert sizes.returncode == 0, sizes.stdout[-2000:] + sizes.stderr[-2000:]
    flash = dict(re.findall(r"SIZE (\w+) flash (\d+)", sizes.stdout))
    assert int(flash[derive_export.laws()[law]]) > 1000 and int(flash["wrapper"]) > 100
    if law == "robust":
        assert int(flash["glider_robust_update_local"]) > 1000
    assert "no writable data" in sizes.stdout
    if single:
        assert "(single precision)" in sizes.stdout
    run = _make(folder, "m4-test")
    assert run.returncode == 0 and "\nPASS\n" in run.stdout, run.stdout[-2000:] + run.stderr[-2000:]
    count = _make(folder, "m4-count")
    assert count.returncode == 0, count.stdout[-2000:] + count.stderr[-2000:]
    means = {g: float(m) for g, m in re.findall(r"COUNT (\w+) calls \d+ mean ([\d.]+)", count.stdout)}
    assert set(means) == {"law", "bc", "pid"} | ({"advance"} if law == "robust" else set())
    assert means["bc"] > means["law"] > 0
    assert (means["bc"] < 20_000) if single else (means["bc"] > 50_000)   # FPU vs soft double


def test_the_runtime_exports_without_casadi_or_derive(tmp_path):
    """`glider export c` assembles from committed sources: neither CasADi nor derive/ is loaded."""
    code = ("import sys, glider.cli; status = glider.cli.main(['export', 'c', '--law', 'exact', "
            f"'--out', {str(tmp_path / 'lib')!r}]); "
            "bad = [m for m in sys.modules if m.split('.')[0] in ('casadi', 'derive')]; "
            "print(bad); sys.exit(status or bool(bad))")
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    assert (tmp_path / "lib" / "glider_controller_exact.c").is_file()


def test_a_reexport_is_loaded_as_it_is_now_and_flown_at_its_dt(tmp_path):
    """The same folder exported again (another dt) and loaded again in this process is the new
    library (dlopen would hand back the first); software in the loop flies the export's own dt,
    and then gives the package's run at that dt."""
    if not HAVE_CC:
        pytest.skip("no host C compiler or make")
    folder = tmp_path / "lib"
    export_c(folder, law="exact")
    assert float(HostLibrary(folder).vehicle.dt) == 0.02
    export_c(folder, law="exact", dt=0.05)
    again = HostLibrary(folder)
    assert float(again.vehicle.dt) == 0.05
    run = run_in_loop(again, "spiral", duration=10.0)
    package = glider.simulate("spiral", "bc-exact+obs", duration=10.0, dt=0.05)
    assert run["x"].shape == package.x.shape and np.abs(run["x"] - package.x).max() <= 1e-9


def test_names_and_values_that_c_cannot_hold_are_kept_out(tmp_path):
    """A vehicle file whose path has non-ASCII letters, a quote and a comment's end exports with
    those shown as '?' (the C texts stay ASCII, the strings and comments closed); a value beyond
    a float's range is refused for a float32 export by its key; dt below 1 ms is refused."""
    folder = tmp_path / "vé*"
    folder.mkdir()
    vehicle = folder / 'q"x.toml'
    vehicle.write_text(glider._data.packaged_path("vehicles/default.toml").read_text())
    result = export_c(tmp_path / "out", vehicle=str(vehicle), law="exact")
    text = (result.path / "glider_vehicle.c").read_text(encoding="ascii")
    assert "v?*?q?x.toml" in text and text.count("/*") == text.count("*/")
    config = (result.path / "glider_robot_config.h").read_text(encoding="ascii")
    assert '#define GLIDER_VEHICLE_NAME "q?x"' in config
    with pytest.raises(ArgumentError, match=r"robust_gains.depth_scale = 1e\+39 does not fit in a float"):
        export_c(tmp_path / "f", law="robust", float32=True, robust_gains={"depth_scale": 1e39})
    with pytest.raises(ArgumentError, match="dt must be at least 0.001 s"):
        export_c(tmp_path / "d", law="exact", dt=1e-4)
    assert not (tmp_path / "f").exists() and not (tmp_path / "d").exists()


def test_the_loop_flies_an_export_of_a_users_vehicle_without_being_told(tmp_path):
    """run_in_loop of a library exported for a user's vehicle file takes that vehicle from the
    export folder's manifest (it refused with 'exported for another vehicle than default'); given
    another vehicle it says which one the export was made for."""
    text = Path(glider.load_params().source).read_text()
    assert "m3     = { value = 8.5," in text
    vehicle = tmp_path / "myfish.toml"
    vehicle.write_text(text.replace("m3     = { value = 8.5,", "m3     = { value = 8.7,"))
    export_c(tmp_path / "robot", vehicle=str(vehicle), law="exact")
    library = HostLibrary(tmp_path / "robot")
    run = run_in_loop(library, "spiral", duration=10.0)
    assert np.all(run["status"] == 0) and np.all(np.isfinite(run["x"]))
    with pytest.raises(ArgumentError, match=r"exported for another vehicle than default \(its manifest "
                                            r"names .*myfish.toml: pass params=load_params"):
        run_in_loop(library, "spiral", params=glider.load_params(), duration=5.0)
