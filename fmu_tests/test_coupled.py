"""Coupled runs: RailWear driven through its inputs by a second FMU in real masters.

The partner is SignalSource (fmu_tests/signal_source, built by the `signal_source_fmu` fixture):
its `speed` output, a ramp from 80 to 120 km/h, drives `speed_input` (with the parameter
`speed_from_input` true), its `friction` output, 1 but 0.3 on a lubricated stretch in time,
drives `rail[1].friction_factor` (the high rail). The connections are the masters' own:
libcosimpy's `connect_real_variables`, ecospy's `make_real_connection`, and the same system
written as an SSP archive (`make_ssp`) that each of them loads.

Both masters run the fixed-step Jacobi scheme: at each communication point they read the
source's outputs (those of the step just done) and set them on RailWear's inputs before the
next step, and before the first step they pass the source's initial outputs during
initialization. The reference replicates this with fmpy's FMU2Slave on both FMUs: outputs read
after each step, set as inputs before the next, the initial ones set before
fmi2ExitInitializationMode, on the master's own clock (`clock`). Tolerance 1e-12 relative on
outputs that do not cross zero; measured 18 Dec 2026, the runs were bit-identical.

The route is reduced (tangent 5 m, transitions 30 m, circle 400 m of R = 800 m) on the quick
case (rigid track, coarse contact table, contact samples every 0.5 m) with the wear loop over
the 100 m around the middle of the circle: 12 s of simulated time, a few seconds of wall time.
Time line (bogie centre on the route): 80 km/h to 4.5 s (the circle from 36 m on; the loads
settle), a ramp to 120 km/h from 4.5 to 6.5 s, the wear window (185-285 m) from 7.4 to 10.4 s,
rail 1 lubricated from 8.005 to 9.005 s (both wheelsets inside the window), and the loads
settled at 120 km/h at 11-12 s, still in the circle.
"""
import math
import os

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

H = 0.01                 # communication step, s
N = 1200                 # steps: 12 s
REL = 1e-12

SOURCE = {"speed_start": 80 / 3.6, "speed_end": 120 / 3.6, "ramp_start": 4.505, "ramp_end": 6.505,
          "friction_dry": 1.0, "friction_lubricated": 0.3, "lubricated_start": 8.005,
          "lubricated_end": 9.005, "friction_ramp": 0.0}
# Breakpoints between communication points: which side of a breakpoint a point lies on does not
# depend on the last bits of the masters' clocks.

# The quick case (conftest.QUICK_CASE) on the reduced route, the wear loop over 100 m.
RAILWEAR = {"contact.table_points": 61, "track.flexible": False, "contact.sample_spacing": 0.5,
            "contact.analysis_sample_spacing": 0.1, "wear.window": 100.0,
            "curve.tangent_length": 5.0, "curve.transition_length": 30.0, "curve.circle_length": 400.0,
            "speed_from_input": True}
CONNECTIONS = [("speed", "speed_input"), ("friction", "rail[1].friction_factor")]
OUTPUTS = (["position", "carbody.lateral", "carbody.roll", "bogie.lateral", "bogie.roll",
            "wheelset[1].lateral_displacement", "wheelset[2].lateral_displacement",
            "rail[1].cumulative_wear_volume", "rail[2].cumulative_wear_volume"]
           + [f"wheel[{k}].vertical_load" for k in range(1, 5)])


def variables(fmu):
    return {v.name: v for v in read_model_description(fmu).modelVariables}


def source_value(name, t, p=SOURCE):
    """The source's outputs as its description says, written out again here."""
    if name == "speed":
        if t < p["ramp_start"]:
            return p["speed_start"]
        if t >= p["ramp_end"]:
            return p["speed_end"]
        return p["speed_start"] + (p["speed_end"] - p["speed_start"]) * (t - p["ramp_start"]) / (p["ramp_end"] - p["ramp_start"])
    dry, lub, tr = p["friction_dry"], p["friction_lubricated"], p["friction_ramp"]
    t1, t2 = p["lubricated_start"], p["lubricated_end"]
    if t < t1:
        return dry
    if t < t2:
        return lub if t >= t1 + tr else dry + (lub - dry) * (t - t1) / tr
    return dry if t >= t2 + tr else lub + (dry - lub) * (t - t2) / tr


def set_by_type(fmu_slave, var, value):
    if var.type == "Real":
        fmu_slave.setReal([var.valueReference], [float(value)])
    elif var.type == "Integer":
        fmu_slave.setInteger([var.valueReference], [int(value)])
    else:
        fmu_slave.setBoolean([var.valueReference], [bool(value)])


def slave(fmu, tmp, name):
    md = read_model_description(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, unzipdir=str(tmp / name)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    return s


def clock(master):
    """[(communication point, step size)] of the N steps as the master forms them: libcosim counts
    integer nanoseconds and passes t_k = k h_ns / 1e9 s with the step t_(k+1) - t_k; ecospy adds
    its step size h to a double clock (both found by comparing bit for bit, 18 Dec 2026)."""
    if master == "libcosim":
        ns = round(H * 1e9)
        return [(k * ns / 10**9, (k + 1) * ns / 10**9 - k * ns / 10**9) for k in range(N)]
    out, t = [], 0.0
    for _ in range(N):
        out.append((t, H))
        t += H
    return out


def fmpy_coupled(fmu, source, tmp, master):
    """The masters' scheme with fmpy on the clock of `master`: {name: [value after each step]}
    of OUTPUTS and of the source's outputs (as "source.NAME")."""
    cv, sv = variables(fmu), variables(source)
    car, src = slave(fmu, tmp, "car"), slave(source, tmp, "source")
    for name, value in RAILWEAR.items():
        set_by_type(car, cv[name], value)
    for name, value in SOURCE.items():
        src.setReal([sv[name].valueReference], [value])
    src_vr = [sv[o].valueReference for o, _ in CONNECTIONS]
    car_in = [cv[i].valueReference for _, i in CONNECTIONS]
    out_vr = [cv[o].valueReference for o in OUTPUTS]
    car.enterInitializationMode()
    src.enterInitializationMode()
    car.setReal(car_in, src.getReal(src_vr))   # the initial outputs, before the start equilibrium
    car.exitInitializationMode()
    src.exitInitializationMode()
    got = {n: [] for n in OUTPUTS + [f"source.{o}" for o, _ in CONNECTIONS]}
    for t, h in clock(master):
        src.doStep(t, h)
        car.doStep(t, h)
        for n, x in zip(OUTPUTS, car.getReal(out_vr)):
            got[n].append(x)
        u = src.getReal(src_vr)                 # the source's outputs at t + h ...
        for (o, _), x in zip(CONNECTIONS, u):
            got[f"source.{o}"].append(x)
        car.setReal(car_in, u)                  # ... held over RailWear's next step
    for s in (car, src):
        s.terminate()
        s.freeInstance()
    return got


@pytest.fixture(scope="module")
def reference(fmu, signal_source_fmu, tmp_path_factory):
    """fmpy's runs on each master's clock."""
    runs = {}

    def run(master):
        if master not in runs:
            runs[master] = fmpy_coupled(fmu, signal_source_fmu, tmp_path_factory.mktemp(f"fmpy {master}"), master)
        return runs[master]
    return run


def libcosim_steps(ex, fmu, source):
    """The N steps of a libcosim execution holding the slaves "car" and "source"."""
    from libcosimpy.CosimObserver import CosimObserver

    cv, sv = variables(fmu), variables(source)
    idx = {n: ex.slave_index_from_instance_name(instance_name=n) for n in ("car", "source")}
    obs = CosimObserver.create_last_value()
    ex.add_observer(observer=obs)
    out_vr = [cv[o].valueReference for o in OUTPUTS]
    src_vr = [sv[o].valueReference for o, _ in CONNECTIONS]
    got = {n: [] for n in OUTPUTS + [f"source.{o}" for o, _ in CONNECTIONS]}
    for _ in range(N):
        assert ex.step()
        for n, x in zip(OUTPUTS, obs.last_real_values(slave_index=idx["car"], variable_references=out_vr)):
            got[n].append(x)
        for (o, _), x in zip(CONNECTIONS, obs.last_real_values(slave_index=idx["source"], variable_references=src_vr)):
            got[f"source.{o}"].append(x)
    return got


def libcosim_quiet():
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)   # libcosim logs every step at its default level


def run_libcosim(fmu, source):
    """The coupled system set up through libcosimpy's calls."""
    from libcosimpy.CosimConstants import success
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    libcosim_quiet()
    cv, sv = variables(fmu), variables(source)
    ex = CosimExecution.from_step_size(step_size=round(H * 1e9))   # nanoseconds
    slaves = {"car": CosimLocalSlave(fmu_path=fmu, instance_name="car"),
              "source": CosimLocalSlave(fmu_path=source, instance_name="source")}
    for n, s in slaves.items():
        assert s.ptr(), f"libcosim could not create slave {n} (using it would crash)"
    idx = {n: ex.add_local_slave(local_slave=s) for n, s in slaves.items()}
    assert all(i >= 0 for i in idx.values()), idx
    for name, value in RAILWEAR.items():
        v = cv[name]
        setter = {"Real": ex.real_initial_value, "Integer": ex.integer_initial_value,
                  "Boolean": ex.boolean_initial_value}[v.type]
        assert setter(slave_index=idx["car"], variable_reference=v.valueReference, value=value), name
    for name, value in SOURCE.items():
        assert ex.real_initial_value(slave_index=idx["source"], variable_reference=sv[name].valueReference,
                                     value=value), name
    for o, i in CONNECTIONS:
        assert ex.connect_real_variables(idx["source"], sv[o].valueReference, idx["car"],
                                         cv[i].valueReference) == success, (o, i)
    return libcosim_steps(ex, fmu, source)


@pytest.fixture(scope="module")
def libcosim(fmu, signal_source_fmu):
    return run_libcosim(fmu, signal_source_fmu)


def ecospy_steps(sim):
    got = {n: [] for n in OUTPUTS + [f"source.{o}" for o, _ in CONNECTIONS]}
    sim.init(parameter_set="coupled")
    for _ in range(N):
        sim.step(1)
        for n in OUTPUTS:
            got[n].append(sim.get_real(f"car::{n}"))
        for o, _ in CONNECTIONS:
            got[f"source.{o}"].append(sim.get_real(f"source::{o}"))
    assert sim.get_time() == pytest.approx(N * H, rel=1e-12)
    sim.terminate()
    return got


def run_ecospy(fmu, source):
    """The coupled system set up through ecospy's calls."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    with EcosSimulationStructure() as ss:
        ss.add_model("car", fmu)
        ss.add_model("source", source)
        for o, i in CONNECTIONS:
            ss.make_real_connection(f"source::{o}", f"car::{i}")
        params = {f"car::{n}": v for n, v in RAILWEAR.items()}
        params.update({f"source::{n}": v for n, v in SOURCE.items()})
        ss.add_parameter_set("coupled", params)
        with EcosSimulation(structure=ss, step_size=H) as sim:
            return ecospy_steps(sim)


def need_ecospy():
    if os.environ.get("RAILWEAR_SKIP_ECOSPY"):  # set by tools/test_all.sh only when not root
        pytest.skip(f"ecospy: {os.environ['RAILWEAR_SKIP_ECOSPY']}")
    try:
        import ecospy  # noqa: F401
    except OSError as e:  # the native library needs libtbb12 (tools/test_all.sh installs it)
        pytest.fail(f"ecospy cannot load its library: {e}; apt-get install -y libtbb12")


def ssv_value(v):
    if isinstance(v, bool):
        return f'<ssv:Boolean value="{str(v).lower()}"/>'
    if isinstance(v, int):
        return f'<ssv:Integer value="{v}"/>'
    return f'<ssv:Real value="{float(v)!r}"/>'   # shortest round-trip digits


def ssp_component(name, source, params, connectors):
    """An ssd:Component with its Real connectors and its parameters bound inline."""
    from xml.sax.saxutils import quoteattr

    cs = "".join(f'\n        <ssd:Connector name={quoteattr(n)} kind="{k}"><ssc:Real/></ssd:Connector>'
                 for n, k in connectors)
    ps = "".join(f"\n          <ssv:Parameter name={quoteattr(n)}>{ssv_value(v)}</ssv:Parameter>"
                 for n, v in params.items())
    return f"""
    <ssd:Component name="{name}" source="{source}">
      <ssd:Connectors>{cs}
      </ssd:Connectors>
      <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
        <ssv:ParameterSet version="1.0" name="coupled"><ssv:Parameters>{ps}
        </ssv:Parameters></ssv:ParameterSet>
      </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
    </ssd:Component>"""


def make_ssp(fmu, source, path):
    """The coupled system as an SSP 1.0 archive: SystemStructure.ssd (the two components, their
    parameters, the two connections) and the FMUs under resources/."""
    import zipfile
    from xml.sax.saxutils import quoteattr

    conns = "".join(f'\n      <ssd:Connection startElement="source" startConnector="{o}" endElement="car"'
                    f" endConnector={quoteattr(i)}/>" for o, i in CONNECTIONS)
    ssd = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="RailWearCoupled"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="coupled">
    <ssd:Elements>{ssp_component("car", "resources/RailWear.fmu", RAILWEAR, [(i, "input") for _, i in CONNECTIONS])}{
        ssp_component("source", "resources/SignalSource.fmu", SOURCE, [(o, "output") for o, _ in CONNECTIONS])}
    </ssd:Elements>
    <ssd:Connections>{conns}
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"""
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        z.write(fmu, "resources/RailWear.fmu")
        z.write(source, "resources/SignalSource.fmu")
    return str(path)


# Outputs compared with the reference: none crosses zero in the run, so a relative tolerance is
# meaningful for each.
COMPARED = ["position", "rail[1].cumulative_wear_volume", "rail[2].cumulative_wear_volume",
            "wheelset[1].lateral_displacement"] + [f"wheel[{k}].vertical_load" for k in range(1, 5)]


def assert_equal_to_reference(got, ref):
    for n in COMPARED + [f"source.{o}" for o, _ in CONNECTIONS]:
        assert len(got[n]) == N, n
        assert got[n] == pytest.approx(ref[n], rel=REL, abs=0), n


def test_signal_source_is_valid_and_follows_its_description(signal_source_fmu, reference):
    from fmpy.validation import validate_fmu

    assert validate_fmu(signal_source_fmu) == []
    ref = reference("libcosim")
    for o, _ in CONNECTIONS:
        want = [source_value(o, t + h) for t, h in clock("libcosim")]
        assert ref[f"source.{o}"] == pytest.approx(want, rel=1e-14, abs=0), o
    assert min(ref["source.friction"]) == SOURCE["friction_lubricated"]


def test_signal_source_parameters_are_tunable_and_checked(signal_source_fmu, tmp_path):
    from fmpy.fmi1 import FMICallException

    sv = variables(signal_source_fmu)
    s = slave(signal_source_fmu, tmp_path, "source")
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.doStep(0.0, 1.0)
    assert s.getReal([sv["speed"].valueReference]) == [SOURCE["speed_start"]]
    s.setReal([sv["speed_start"].valueReference], [10.0])        # tunable: acts at once
    assert s.getReal([sv["speed"].valueReference]) == [10.0]
    with pytest.raises(FMICallException):                         # a ramp backwards is refused
        s.setReal([sv["ramp_end"].valueReference], [1.0])
    assert s.getReal([sv["ramp_end"].valueReference]) == [6.5]   # and leaves the parameter
    s.terminate()
    s.freeInstance()


def test_libcosim_coupled_run_equals_fmpy(libcosim, reference):
    assert_equal_to_reference(libcosim, reference("libcosim"))


def test_libcosim_holds_the_source_speed_over_the_next_step(libcosim):
    """RailWear's bogie advances by the speed input times the step (docs/physics.md, Inputs):
    over step k by the source's speed after step k - 1 (its initial output for the first step),
    the masters' one-step delay of a connection."""
    pos, v = libcosim["position"], libcosim["source.speed"]
    steps = [b - a for a, b in zip([0.0] + pos[:-1], pos)]
    held = [SOURCE["speed_start"] * H] + [x * H for x in v[:-1]]
    # 1e-9: the positions' round-off (up to 340 m summed in steps of 0.2-0.3 m) in a difference.
    assert steps == pytest.approx(held, rel=1e-9)
    assert v[-1] == SOURCE["speed_end"]


def window(a, b):
    """Indices of the steps ending in (a, b] s."""
    return range(round(a / H), round(b / H))


def test_coupled_load_difference_follows_unbalanced_acceleration(libcosim, fmu, unzipped):
    """The high rail's wheels (1, 3) minus the low rail's (2, 4), vertical loads, in the circle
    at 80 km/h (3.5-4.5 s) and at 120 km/h (11-12 s). Hand calculation: the half car's roll
    moment balance about the track centre at the rail tops, quasi-static, in the track plane
    tilted by phi (sin phi = h / s): the loads' difference times s / 2 carries the unbalanced
    lateral acceleration a = V^2 / R cos phi - g sin phi at the bodies' centres of gravity and
    the weight g_n = g cos phi + V^2 / R sin phi of the bodies shifted outwards on the
    suspension: dQ = 2 / s (a sum m_i H_i + g_n sum m_i y_i), masses and heights from the FMU's
    parameter set, the shifts y_i from its body outputs. The change of dQ from 80 to 120 km/h
    must agree with it within 5 %: what it leaves out (the contacts' lateral positions away
    from +-s/2, which give the ~3.7 kN dQ at 80 km/h, the lateral creep forces acting below
    the rail tops, the bodies' residual oscillation) moves little with the speed; measured 18
    Dec 2026: 41.2 kN against 40.8 kN. Without the shifts the rigid-body part alone (30.3 kN)
    is 26 % short: the carbody leans 52 mm outwards on the soft secondary springs."""
    import json

    r = libcosim
    cv = variables(fmu)
    params = {p["name"]: p["value"] for p in
              json.loads((unzipped / "resources" / "parameters" / "default.json").read_text())["parameters"]}
    g, s = params["gravity"], params["route.contact_distance"]
    radius, h = float(cv["curve.radius"].start), float(cv["superelevation"].start)
    bodies = {"carbody.lateral": (params["vehicle.carbody_mass"], params["vehicle.carbody_cg_height"]),
              "bogie.lateral": (params["vehicle.bogie_mass"], params["vehicle.bogie_cg_height"])}
    for i in (1, 2):
        bodies[f"wheelset[{i}].lateral_displacement"] = (params["vehicle.wheelset_mass"],
                                                         params["vehicle.wheel_radius"])
    sin_phi = h / s
    cos_phi = math.sqrt(1 - sin_phi ** 2)

    def measured(k):
        q = [r[f"wheel[{j}].vertical_load"][k] for j in range(1, 5)]
        return q[0] + q[2] - q[1] - q[3]

    def hand(k, shifts=True):
        v = r["source.speed"][k - 1]                  # the speed held over step k
        a = v * v / radius * cos_phi - g * sin_phi
        g_n = g * cos_phi + v * v / radius * sin_phi
        moment = a * sum(m * height for m, height in bodies.values())
        if shifts:  # outwards = towards the high rail, -Y
            moment += g_n * sum(m * -r[n][k] for n, (m, _) in bodies.items())
        return 2 * moment / s

    slow, fast = window(3.5, 4.5), window(11.0, 12.0)
    assert {r["source.speed"][k - 1] for k in slow} == {SOURCE["speed_start"]}
    assert {r["source.speed"][k - 1] for k in fast} == {SOURCE["speed_end"]}
    circle_end = sum(RAILWEAR[f"curve.{p}_length"] for p in ("tangent", "transition", "circle"))
    half_wheelbase = params["vehicle.half_wheelbase"]
    assert max(r["position"][k] for k in fast) < circle_end - half_wheelbase, "the leading wheelset left the circle"

    def change(f):
        return sum(f(k) for k in fast) / len(fast) - sum(f(k) for k in slow) / len(slow)

    measured_change, predicted, rigid = change(measured), change(hand), change(lambda k: hand(k, False))
    print(f"load difference change 80 -> 120 km/h: {measured_change:.0f} N; hand {predicted:.0f} N,"
          f" rigid bodies alone {rigid:.0f} N")
    assert measured_change > 0, "the high rail must gain load with the speed"
    assert measured_change == pytest.approx(predicted, rel=0.05)
    assert measured_change > 1.1 * rigid, "the suspension's outward lean adds to the rigid-body transfer"


def test_coupled_lubricated_stretch_lowers_rail1_wear(libcosim):
    """Rail 1 (high) is lubricated, friction factor 0.3, from 8.005 to 9.005 s, while both
    wheelsets are in the wear window (7.45-10.4 s) at 120 km/h. Its wear per metre of travel
    (the mapped rail's volume, m3 per m) on the stretch against the dry stretches before
    (7.45-8.0 s) and after (9.1-10.3 s): a contact in full slip does frictional work f N times
    its creepage, so factor 0.3 scales it by 0.3 at the same creepage, and the creepages grow
    as the lubricated rail steers the wheelset less (halving f halved the leading wheel's wear
    in the sensitivity study, docs/findings.md); contacts partly in stick lose less. So the
    ratio lies above 0.3 and, as the leading wheel on the high rail runs in full slip on the
    gauge corner and does most of the rail's wear, well below 1: below 0.6 (measured 18 Dec
    2026: 0.49). The dry rates before and after agree within 5 % (measured 1 %): the effect
    ends with the lubrication."""
    r = libcosim

    def rate(rail, a, b):
        w, pos = r[f"rail[{rail}].cumulative_wear_volume"], r["position"]
        i, j = round(a / H) - 1, round(b / H) - 1
        return (w[j] - w[i]) / (pos[j] - pos[i])

    lub = [r["source.friction"][k] for k in window(8.01, 9.0)]
    assert set(lub) == {SOURCE["friction_lubricated"]}
    dry_before, wet, dry_after = rate(1, 7.45, 8.0), rate(1, 8.1, 9.0), rate(1, 9.1, 10.3)
    low_dry, low_wet = rate(2, 7.45, 8.0), rate(2, 8.1, 9.0)
    print(f"rail 1 wear per metre: dry {dry_before:.4g}, lubricated {wet:.4g}, dry {dry_after:.4g} m2;"
          f" rail 2: {low_dry:.4g}, {low_wet:.4g} m2")
    assert dry_before > 0 and dry_after > 0
    assert dry_after == pytest.approx(dry_before, rel=0.05)
    assert 0.3 < wet / dry_before < 0.6
    assert wet / dry_before < low_wet / low_dry, "the lubricated rail's wear drops most"


def test_ecospy_coupled_run_equals_fmpy(fmu, signal_source_fmu, reference):
    need_ecospy()
    assert_equal_to_reference(run_ecospy(fmu, signal_source_fmu), reference("ecospy"))


@pytest.fixture(scope="module")
def ssp(fmu, signal_source_fmu, tmp_path_factory):
    return make_ssp(fmu, signal_source_fmu, tmp_path_factory.mktemp("ssp") / "coupled.ssp")


def test_ssp_in_libcosim_equals_fmpy(ssp, fmu, signal_source_fmu, reference):
    """The same system as an SSP archive (parameters bound in the .ssd, the connections
    declared there), loaded by libcosim."""
    from libcosimpy.CosimExecution import CosimExecution

    libcosim_quiet()
    ex = CosimExecution.from_ssp_file(ssp_path=ssp, step_size=round(H * 1e9))
    assert ex.num_slaves() == 2
    assert_equal_to_reference(libcosim_steps(ex, fmu, signal_source_fmu), reference("libcosim"))


def test_ssp_in_ecospy_equals_fmpy(ssp, reference):
    """The same SSP archive in ecospy (its parameter set named "coupled" in both components)."""
    need_ecospy()
    from ecospy import EcosSimulation

    with EcosSimulation(ssp_path=ssp, step_size=H) as sim:
        got = ecospy_steps(sim)
    assert_equal_to_reference(got, reference("ecospy"))
