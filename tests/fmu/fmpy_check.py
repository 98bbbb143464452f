"""An odyn FMU checked by a real FMI importer, FMPy (issue 13).

Exports MODEL with its pedal an input, then:
  1. fmpy.validate_fmu finds no problem (modelDescription.xml against the FMI 2.0 schema,
     the binary's functions);
  2. FMPy steps it with a pedal signal that drops at T/2, and vehicle and engine speed
     match `odyn run --inputs` of the same signal to 1e-6 relative at every output time;
  3. a parameter set through FMPy (--parameter NAME=VALUE, e.g. a mass) changes the run as
     `odyn run --set` does, to the same 1e-6;
  4. (--fixed-step H) the FMU exported with the fixed-step integrator, stepped by FMPy at H,
     continues one run as `odyn run --fixed-step H` does (the warm start), to 1e-10 (a cold
     start at every step is 6e-7 off);
  5. fmi2GetFMUstate / fmi2SetFMUstate and the serialized state reproduce the steps after
     the saved point bitwise; setting an output or a parameter after initialisation fails
     with fmi2Error, not a crash.
Exits non-zero with the reason on any failure.
"""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np
import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

PEDAL = "driver.pedal={input: {name: pedal, initial: 1}}"


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def odyn(args, cwd):
    p = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        fail(" ".join(args) + " exited " + str(p.returncode) + ":\n" + p.stdout + p.stderr)
    return p.stdout


def reference(opt, work, name, signal, extra=()):
    out = os.path.join(work, "ref_" + name)
    odyn([opt.odyn, "run", opt.model, "--set", PEDAL, *extra, "--inputs", signal, "--t-end", str(opt.t_end),
          "--dt", str(opt.dt), "--quiet", "-o", out], work)
    csv = [f for f in os.listdir(out) if f.endswith(".csv")][0]
    path = os.path.join(out, csv)
    names = [h.split(" [")[0] for h in open(path).readline().strip().split(",")]
    return names, np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def compare(label, fmu_result, names, ref, channels, rtol):
    if len(ref) != len(fmu_result):
        fail("%s: %d rows from odyn run, %d from FMPy" % (label, len(ref), len(fmu_result)))
    if np.abs(ref[:, 0] - fmu_result["time"]).max() > 1e-9:
        fail(label + ": the output times differ")
    for c in channels:
        r = ref[:, names.index(c)]
        scale = max(np.abs(r).max(), 1e-12)
        err = np.abs(fmu_result[c] - r).max() / scale
        print("  %s %s: max |FMU - odyn run| / max|odyn run| = %.3g (max %.6g)" % (label, c, err, scale))
        if not err <= rtol:
            fail("%s: %s differs from odyn run by %.3g relative (limit %g)" % (label, c, err, rtol))
        if scale < 1e-6:
            fail("%s: %s stays zero; the comparison would prove nothing" % (label, c))


def check_states(fmu_path, channels, h):
    md = read_model_description(fmu_path)
    unzipped = extract(fmu_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName="states")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    out = [vr[c] for c in channels]
    t = 0.0

    def steps(n, t0):
        rows, t = [], t0
        for k in range(n):
            fmu.setReal([vr["pedal"]], [1.0 if k % 20 < 10 else 0.6])
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            rows.append(fmu.getReal(out))
        return rows, t

    _, t = steps(40, t)
    saved = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(saved)
    first, _ = steps(30, t)
    fmu.setFMUstate(saved)
    again, _ = steps(30, t)
    if first != again:
        fail("fmi2SetFMUstate did not reproduce the steps after the saved state bitwise")
    restored = fmu.deSerializeFMUstate(blob)
    fmu.setFMUstate(restored)
    third, _ = steps(30, t)
    if first != third:
        fail("the deserialized FMU state did not reproduce the steps bitwise")
    print("  get/set and serialized FMU state: 30 steps reproduced bitwise")
    for what, call in (("setting an output", lambda: fmu.setReal([out[0]], [1.0])),
                       ("a parameter after initialisation", lambda: fmu.setReal(
                           [v.valueReference for v in md.modelVariables if v.causality == "parameter"][:1], [1.0])),
                       ("an unknown value reference", lambda: fmu.getReal([len(md.modelVariables) + 5])),
                       ("a step from the wrong time", lambda: fmu.doStep(currentCommunicationPoint=t + 1.0,
                                                                           communicationStepSize=h))):
        try:
            call()
        except FMICallException as e:
            if e.status != 3:
                fail(what + " returned status %d, not fmi2Error" % e.status)
            continue
        fail(what + " was accepted")
    print("  bad calls (output set, parameter after init, unknown reference, wrong time) return fmi2Error")
    fmu.freeFMUstate(saved)
    fmu.freeFMUstate(restored)
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)


def held_signal(t_drop, step, t_end):
    """The pedal for FMPy: 1, then 0.3 from t_drop. FMPy interpolates an input linearly between
    its rows, so the ramp is put inside the last communication step before t_drop, where it
    is never sampled: the FMU sees exactly 1, then 0.3."""
    return np.array([(0.0, 1.0), (t_drop - 0.8 * step, 1.0), (t_drop - 0.2 * step, 0.3), (t_end, 0.3)],
                    dtype=[("time", float), ("pedal", float)])


def check_fixed_step(opt, signal, t_drop, channels):
    h = opt.fixed_step
    fmu_path = os.path.join(opt.work, "fixed.fmu")
    odyn([opt.odyn, "export-fmu", opt.model, "--set", PEDAL, "--fixed-step", str(h), "-o", fmu_path], opt.work)
    fine = argparse.Namespace(**vars(opt))
    fine.dt = h
    names, ref = reference(fine, opt.work, "fixed", signal, ("--fixed-step", str(h)))
    res = fmpy.simulate_fmu(fmu_path, stop_time=opt.t_end, output_interval=h, input=held_signal(t_drop, h, opt.t_end),
                            output=channels)
    compare("fixed step %g s" % h, res, names, ref, channels, 1e-10)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--odyn", required=True)
    ap.add_argument("--model", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--t-end", type=float, required=True)
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--channels", default="vehicle.speed,engine.speed")
    ap.add_argument("--parameter", required=True, help="NAME=VALUE, a parameter to set through FMPy")
    ap.add_argument("--fixed-step", type=float, default=0.0, help="also check the fixed-step FMU at this step")
    opt = ap.parse_args()
    opt.model = os.path.abspath(opt.model)
    channels = opt.channels.split(",")
    shutil.rmtree(opt.work, ignore_errors=True)
    os.makedirs(opt.work)
    fmu_path = os.path.join(opt.work, "model.fmu")
    print(odyn([opt.odyn, "export-fmu", opt.model, "--set", PEDAL, "-o", fmu_path], opt.work).strip())

    problems = validate_fmu(fmu_path)
    if problems:
        fail("fmpy.validate_fmu: " + "; ".join(problems))
    print("  fmpy.validate_fmu: no problems")

    # The pedal drops at T/2, a communication point: both runs hold 1 until then, 0.3 after.
    t_drop = round(opt.t_end / 2 / opt.dt) * opt.dt
    signal = os.path.join(opt.work, "pedal.csv")
    with open(signal, "w") as f:
        f.write("time,pedal\n0,1\n%.17g,0.3\n" % t_drop)
    names, ref = reference(opt, opt.work, "signal", signal)
    fmpy_signal = held_signal(t_drop, opt.dt, opt.t_end)
    res = fmpy.simulate_fmu(fmu_path, stop_time=opt.t_end, output_interval=opt.dt, input=fmpy_signal,
                            output=channels)
    compare("pedal signal", res, names, ref, channels, 1e-6)

    md = read_model_description(fmu_path)
    pname, pvalue = opt.parameter.split("=")
    if not any(v.name == pname and v.causality == "parameter" for v in md.modelVariables):
        fail(pname + " is not a parameter of the FMU")
    names, ref = reference(opt, opt.work, "parameter", signal, ("--set", opt.parameter))
    res = fmpy.simulate_fmu(fmu_path, stop_time=opt.t_end, output_interval=opt.dt, input=fmpy_signal,
                            output=channels, start_values={pname: float(pvalue)})
    compare(opt.parameter, res, names, ref, channels, 1e-6)

    if opt.fixed_step > 0:
        check_fixed_step(opt, signal, t_drop, channels)
    check_states(fmu_path, channels, opt.dt)
    print("PASS")


if __name__ == "__main__":
    main()
