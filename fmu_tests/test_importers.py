"""Real importers drive the FMU: fmpy's simulate_fmu and FMU2Slave, libcosim (libcosimpy)."""
import shutil

import pytest
from fmpy import read_model_description, simulate_fmu, extract
from fmpy.fmi2 import FMU2Slave

ROUTE = 2 * 50.0 + 2 * 120.0 + 200.0  # default tangents, transitions and circle, m


# The reduced case (the full default case is the main job, tools/run_main.sh): the coupled run's
# short route, rigid track, the wear loop over 4 m around the middle of the circle (53-57 m).
REDUCED = {"curve.tangent_length": 5.0, "curve.transition_length": 30.0, "curve.circle_length": 40.0,
           "track.flexible": False, "track.modes": 20, "contact.sample_spacing": 0.5,
           "contact.analysis_sample_spacing": 0.1, "wear.window": 4.0}


def test_simulate_fmu_default_case(fmu):
    # No logger= here (fmpy keeps one global logger pointer; see docs/fmi.md).
    md = read_model_description(fmu)
    # The default experiment: one pass of the whole route (540 m) plus the half wheelbase.
    assert float(md.defaultExperiment.stopTime) == pytest.approx((ROUTE + 1.25) / (100 / 3.6), rel=1e-12)
    v = 100 / 3.6
    stop = (57.0 + 1.25) / v  # the trailing wheelset leaves the wear window: the pass ends
    r = simulate_fmu(fmu, start_values=REDUCED, stop_time=stop, step_size=0.05,
                     output=["position", "wear.pass_count", "wheel[1].analysis.max_pressure",
                             "rail[1].worn_area", "wheel[1].wear_volume"])
    assert r["time"][-1] == pytest.approx(stop, abs=1e-9)
    # Bogie centre s = v t from s = 0 (rel. 1e-9: rounding of the internal sub-steps).
    assert r["position"][-1] == pytest.approx(v * r["time"][-1], rel=1e-9)
    assert r["position"][0] == 0.0
    assert r["wear.pass_count"][-1] == 1 and r["wear.pass_count"][0] == 0
    assert r["wheel[1].analysis.max_pressure"][-1] > 0.0
    assert r["rail[1].worn_area"][-1] > 0.0 and r["wheel[1].wear_volume"][-1] > 0.0


def test_worker_thread_off_gives_the_same_bits(fmu):
    """contact.worker_thread moves the contact samples to a second thread: every output of a
    reduced pass (wear loop on) is bit-identical with it off."""
    md = read_model_description(fmu)
    names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    stop = (57.0 + 1.25) / (100 / 3.6)
    runs = [simulate_fmu(fmu, start_values={**REDUCED, "contact.worker_thread": on}, stop_time=stop,
                         step_size=0.05, output=names) for on in (True, False)]
    assert runs[0]["wheel[1].analysis.max_pressure"][-1] > 0.0
    for n in names:
        assert runs[0][n].tobytes() == runs[1][n].tobytes(), n


def test_simulate_fmu_with_start_values_and_variable_steps(fmu):
    r = simulate_fmu(fmu, start_values={"speed": 20.0, "curve.radius": 500.0}, stop_time=2.0,
                     step_size=0.0123, output=["position"])
    assert r["position"][-1] == pytest.approx(20.0 * r["time"][-1], rel=1e-10)


def test_fmu2slave_two_instances_and_serialized_state(fmu, tmp_path):
    md = read_model_description(fmu)
    d = extract(fmu, unzipdir=str(tmp_path / "x"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slaves = []
    for name in ("one", "two"):
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        slaves.append(s)
    a, b = slaves
    b.setReal([vr["speed"]], [5.0])
    for k in range(4):
        a.doStep(0.5 * k, 0.5)
        b.doStep(0.5 * k, 0.5)
    # s = v t within the rounding of the coupled run's sub-steps (rel. 1e-10).
    assert a.getReal([vr["position"]])[0] == pytest.approx(100 / 3.6 * 2.0, rel=1e-10)
    assert b.getReal([vr["position"]])[0] == pytest.approx(10.0, rel=1e-10)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    a.doStep(2.0, 0.5)
    want = a.getReal([vr["position"]])[0]
    b.setFMUstate(b.deSerializeFMUstate(blob))
    b.doStep(2.0, 0.5)
    assert b.getReal([vr["position"]])[0].hex() == want.hex()
    a.freeFMUstate(state)
    a.reset()
    for s in slaves:
        s.freeInstance()
    shutil.rmtree(d, ignore_errors=True)


def test_libcosim_runs_two_instances(fmu):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ex = CosimExecution.from_step_size(step_size=int(0.01e9))  # nanoseconds
    slaves = [CosimLocalSlave(fmu_path=fmu, instance_name=n) for n in ("leading", "trailing")]
    for s in slaves:
        assert s.ptr(), "libcosim could not create the slave (it crashes if used)"
    idx = [ex.add_local_slave(local_slave=s) for s in slaves]
    assert all(i >= 0 for i in idx), idx
    assert ex.real_initial_value(slave_index=idx[1], variable_reference=vr["speed"], value=10.0)
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    assert ex.simulate_until(target_time=int(1e9))
    p0 = obs.last_real_values(slave_index=idx[0], variable_references=[vr["position"]])[0]
    p1 = obs.last_real_values(slave_index=idx[1], variable_references=[vr["position"]])[0]
    assert p0 == pytest.approx(100 / 3.6 * 1.0, rel=1e-9)
    assert p1 == pytest.approx(10.0, rel=1e-9)
