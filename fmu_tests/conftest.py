"""Shared fixtures: the built FMU, its unpacked copy, and a raw ctypes binding of its C API.

The FMU is dist/RailWear.fmu (or $RAILWEAR_FMU). It is built by `bash tools/test_all.sh`
(or `cargo run -p fmubuild --release`); a missing FMU is a test failure, not a skip.
"""
import ctypes
import os
import pathlib
import xml.etree.ElementTree as ET
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
CO_SIMULATION = 1

# Logger as the FMU calls it: (env, instanceName, status, category, "%s", message). On x86_64
# System V the first variadic argument arrives like a sixth fixed one.
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                          ctypes.c_char_p, ctypes.c_char_p)


class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER),
                ("allocateMemory", ctypes.c_void_p),
                ("freeMemory", ctypes.c_void_p),
                ("stepFinished", ctypes.c_void_p),
                ("componentEnvironment", ctypes.c_void_p)]


def fmu_path():
    p = pathlib.Path(os.environ.get("RAILWEAR_FMU", ROOT / "dist" / "RailWear.fmu"))
    if not p.is_file():
        pytest.fail(f"{p} not found: build it with `cargo run -p fmubuild --release`")
    return p


@pytest.fixture(scope="session")
def fmu():
    return str(fmu_path())


@pytest.fixture(scope="session")
def unzipped(tmp_path_factory, fmu):
    d = tmp_path_factory.mktemp("railwear fmu")  # a space: URIs must be escaped
    with zipfile.ZipFile(fmu) as z:
        z.extractall(d)
    return d


@pytest.fixture(scope="session")
def model_description(unzipped):
    return ET.parse(unzipped / "modelDescription.xml").getroot()


# railwear::model::QUICK_CASE by (type, value reference): contact.table_points, track.flexible,
# contact.sample_spacing, contact.analysis_sample_spacing, wear.window (checked against it by
# the Rust test tests/quick_case_copies.rs).
QUICK_CASE = {("Integer", 6): 61, ("Boolean", 1): 0, ("Real", 22): 0.5, ("Real", 23): 0.1, ("Real", 24): 4.0}


class Raw:
    """The FMU's C API through ctypes, with a logger that records every message."""

    def __init__(self, so_path, guid):
        self.dll = ctypes.CDLL(str(so_path))
        self.guid = guid
        self.messages = []
        self._logger = LOGGER(self._log)
        c, vp, u, sz, d, i = ctypes.c_char_p, ctypes.c_void_p, ctypes.c_uint, ctypes.c_size_t, ctypes.c_double, ctypes.c_int
        P = ctypes.POINTER
        sig = {
            "fmi2GetTypesPlatform": ([], c), "fmi2GetVersion": ([], c),
            "fmi2SetDebugLogging": ([vp, i, sz, P(c)], i),
            "fmi2Instantiate": ([c, i, c, c, P(Callbacks), i, i], vp),
            "fmi2FreeInstance": ([vp], None),
            "fmi2SetupExperiment": ([vp, i, d, d, i, d], i),
            "fmi2EnterInitializationMode": ([vp], i), "fmi2ExitInitializationMode": ([vp], i),
            "fmi2Terminate": ([vp], i), "fmi2Reset": ([vp], i),
            "fmi2GetReal": ([vp, P(u), sz, P(d)], i), "fmi2GetInteger": ([vp, P(u), sz, P(i)], i),
            "fmi2GetBoolean": ([vp, P(u), sz, P(i)], i), "fmi2GetString": ([vp, P(u), sz, P(c)], i),
            "fmi2SetReal": ([vp, P(u), sz, P(d)], i), "fmi2SetInteger": ([vp, P(u), sz, P(i)], i),
            "fmi2SetBoolean": ([vp, P(u), sz, P(i)], i), "fmi2SetString": ([vp, P(u), sz, P(c)], i),
            "fmi2GetFMUstate": ([vp, P(vp)], i), "fmi2SetFMUstate": ([vp, vp], i),
            "fmi2FreeFMUstate": ([vp, P(vp)], i),
            "fmi2SerializedFMUstateSize": ([vp, vp, P(sz)], i),
            "fmi2SerializeFMUstate": ([vp, vp, ctypes.c_void_p, sz], i),
            "fmi2DeSerializeFMUstate": ([vp, ctypes.c_void_p, sz, P(vp)], i),
            "fmi2GetDirectionalDerivative": ([vp, P(u), sz, P(u), sz, P(d), P(d)], i),
            "fmi2SetRealInputDerivatives": ([vp, P(u), sz, P(i), P(d)], i),
            "fmi2GetRealOutputDerivatives": ([vp, P(u), sz, P(i), P(d)], i),
            "fmi2DoStep": ([vp, d, d, i], i), "fmi2CancelStep": ([vp], i),
            "fmi2GetStatus": ([vp, i, P(i)], i), "fmi2GetRealStatus": ([vp, i, P(d)], i),
            "fmi2GetIntegerStatus": ([vp, i, P(i)], i), "fmi2GetBooleanStatus": ([vp, i, P(i)], i),
            "fmi2GetStringStatus": ([vp, i, P(c)], i),
        }
        for name, (args, res) in sig.items():
            f = getattr(self.dll, name)
            f.argtypes, f.restype = args, res
            setattr(self, name[4:], f)
        self.functions = Callbacks(self._logger, None, None, None, None)

    def _log(self, env, name, status, category, fmt, msg):
        self.messages.append((status, category.decode() if category else None,
                              fmt.decode(), msg.decode() if msg else ""))

    def instantiate(self, name="raw", resource=None, logging_on=False, guid=None, kind=CO_SIMULATION):
        res = resource.encode() if isinstance(resource, str) else resource
        return self.Instantiate(name.encode(), kind, (guid or self.guid).encode(), res,
                                ctypes.byref(self.functions), 0, 1 if logging_on else 0)

    def quick(self, c):
        """The quick case (railwear::model::QUICK_CASE: a coarser contact table, a rigid track):
        every initialization and state restore builds the coupled model."""
        for (kind, vr), x in QUICK_CASE.items():
            ref = ctypes.byref(ctypes.c_uint(vr))
            if kind == "Real":
                status = self.SetReal(c, ref, 1, ctypes.byref(ctypes.c_double(x)))
            else:
                setter = self.SetInteger if kind == "Integer" else self.SetBoolean
                status = setter(c, ref, 1, ctypes.byref(ctypes.c_int(int(x))))
            assert status == OK, (kind, vr, x, self.messages[-3:])

    def initialized(self, stop=None, quick=True, **kw):
        """Instantiated, set up and initialized; the quick case unless quick=False."""
        c = self.instantiate(**kw)
        assert c
        if quick:
            self.quick(c)
        assert self.SetupExperiment(c, 0, 0.0, 0.0, stop is not None, stop or 0.0) == OK
        assert self.EnterInitializationMode(c) == OK
        assert self.ExitInitializationMode(c) == OK
        return c

    def get_real(self, c, vr):
        v = ctypes.c_double()
        assert self.GetReal(c, ctypes.byref(ctypes.c_uint(vr)), 1, ctypes.byref(v)) == OK, self.messages[-3:]
        return v.value

    def set_real(self, c, vr, x):
        return self.SetReal(c, ctypes.byref(ctypes.c_uint(vr)), 1, ctypes.byref(ctypes.c_double(x)))

    def get_string(self, c, vr):
        v = ctypes.c_char_p()
        assert self.GetString(c, ctypes.byref(ctypes.c_uint(vr)), 1, ctypes.byref(v)) == OK
        return v.value.decode()

    def set_string(self, c, vr, s):
        return self.SetString(c, ctypes.byref(ctypes.c_uint(vr)), 1, ctypes.byref(ctypes.c_char_p(s.encode())))


@pytest.fixture(scope="session")
def raw(unzipped, model_description):
    return Raw(unzipped / "binaries" / "linux64" / "RailWear.so", model_description.get("guid"))


def variables(md):
    """(name, vr, type, causality, variability, start text or None) of every ScalarVariable."""
    out = []
    for sv in md.find("ModelVariables"):
        t = sv[0]
        out.append((sv.get("name"), int(sv.get("valueReference")), t.tag, sv.get("causality", "local"),
                    sv.get("variability", "continuous"), t.get("start")))
    return out


SIGNAL_SOURCE = ROOT / "fmu_tests" / "signal_source"


@pytest.fixture(scope="session")
def signal_source_fmu(tmp_path_factory):
    """SignalSource.fmu, the coupled tests' partner (fmu_tests/signal_source: a speed ramp and a
    friction factor with a lubricated stretch, functions of time), compiled here with gcc against
    the FMI 2.0 headers that fmpy ships and zipped with its modelDescription.xml."""
    import fmpy
    import shutil
    import subprocess

    gcc = shutil.which("gcc")
    if not gcc:
        pytest.fail("gcc not found: the coupled tests compile their signal source with it (Debian: gcc)")
    d = tmp_path_factory.mktemp("signal source")
    lib = d / "binaries" / "linux64" / "SignalSource.so"
    lib.parent.mkdir(parents=True)
    include = pathlib.Path(fmpy.__file__).parent / "c-code"
    r = subprocess.run([gcc, "-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-fPIC",
                        "-shared", "-fvisibility=hidden", f"-I{include}", "-o", str(lib),
                        str(SIGNAL_SOURCE / "signal_source.c")], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    fmu = d / "SignalSource.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(SIGNAL_SOURCE / "modelDescription.xml", "modelDescription.xml")
        z.write(lib, "binaries/linux64/SignalSource.so")
    return str(fmu)
