"""The C test FMUs of FMI 3.0 (tests/test_fmu3_c, built by `cargo xtask fmus` into
target/fmu3-test) under fmpy, the independent referee: its validation reports nothing, its
simulation gives the values each model's comment promises, and AllTypes3's FMU state
round-trips through get/set and serialize/deserialize (FMI 3.0 section 2.3.6.3)."""

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from conftest import TARGET

FMU3_TEST_DIR = TARGET / "fmu3-test"
IDS = ["AllTypes3", "Discard3", "Terminate3", "Clock3"]


def fmu3(name):
    path = FMU3_TEST_DIR / f"{name}.fmu"
    if not path.exists():
        raise RuntimeError(f"{path} is missing: run `cargo xtask fmus` first")
    return path


@pytest.mark.parametrize("name", IDS)
def test_fmpy_validation_reports_nothing(name):
    assert validate_fmu(str(fmu3(name))) == []


def test_alltypes3_every_type_after_ten_steps():
    r = simulate_fmu(str(fmu3("AllTypes3")), output_interval=0.1)
    assert len(r) == 11
    last = r[-1]
    n = 10
    assert last["y_Float32"] == np.float32(3.3) + np.float32(0.1) * np.float32(n)
    assert last["y_Float64"] == 2.5 + 0.1 * n
    # Integers wrap around in their own width.
    assert last["y_Int8"] == np.int8((100 - 100 * n + 2**7) % 2**8 - 2**7)
    assert last["y_UInt8"] == (100 + 200 * n) % 2**8
    assert last["y_Int16"] == (30000 - 30000 * n + 2**15) % 2**16 - 2**15
    assert last["y_UInt16"] == (1000 + 60000 * n) % 2**16
    assert last["y_Int32"] == (2000000000 - 2000000000 * n + 2**31) % 2**32 - 2**31
    assert last["y_UInt32"] == (300000000 + 4000000000 * n) % 2**32
    assert int(last["y_Int64"]) == (-9223372036854775000 - 9007199254740993 * n + 2**63) % 2**64 - 2**63
    assert int(last["y_UInt64"]) == (18446744073709551000 + 9223372036854775809 * n) % 2**64
    assert bool(last["y_Boolean"]) is (False ^ True ^ (n % 2 == 1))
    assert last["y_Enumeration"] == (3 - 1 + 2 - 1 + n) % 3 + 1
    assert list(last["y_vec"]) == [1.5 + 0.1 * n, -2.25 + 0.1 * n, 1e-7 + 0.1 * n]
    assert last["y_mat"].tolist() == [
        [(-2000000000 * k + n + 2**31) % 2**32 - 2**31 for k in range(3)],
        [(-2000000000 * k + n + 2**31) % 2**32 - 2**31 for k in range(3, 6)],
    ]
    assert list(last["y_dyn"]) == [1.0, 2.0, 3.0, 4.0]


def test_terminate3_ends_the_run_at_terminate_at():
    r = simulate_fmu(str(fmu3("Terminate3")), output_interval=0.1)
    assert r["time"][-1] == pytest.approx(0.5)
    assert len(r) == 6


def test_discard3_fmpy_stops_on_the_discarded_step():
    # fmpy 0.3.32 does not handle fmi3Discard in simulateCS: the step that discards raises.
    seen = []

    def step_finished(time, recorder):
        seen.append(time)
        return True

    with pytest.raises(FMICallException, match="discard"):
        simulate_fmu(str(fmu3("Discard3")), output_interval=0.1, step_finished=step_finished)
    assert seen == pytest.approx([0.1, 0.2, 0.3, 0.4, 0.5])


def test_clock3_runs_without_event_mode():
    # fmpy does not use event mode unless asked, so the input clock never ticks.
    r = simulate_fmu(str(fmu3("Clock3")), output_interval=0.1)
    assert len(r) == 11
    assert (r["ticks"] == 0).all()


def _alltypes3_slave(tmp_path, before_init=None):
    path = fmu3("AllTypes3")
    md = read_model_description(str(path))
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    unzip = extract(str(path), unzipdir=str(tmp_path / "AllTypes3"))
    slave = FMU3Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="AllTypes3", instanceName="a")
    slave.instantiate()
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    if before_init:
        before_init(slave, vrs)
    slave.enterInitializationMode(startTime=0.0)
    slave.exitInitializationMode()
    return slave, vrs


def _outputs(slave, vrs):
    return (
        slave.getFloat64([vrs["y_Float64"], vrs["y_vec"]], nValues=4),
        slave.getInt32([vrs["y_mat"]], nValues=6),
        slave.getString([vrs["y_String"]]),
        slave.getBinary([vrs["y_Binary"]]),
    )


def _configure(slave, vrs, n):
    """FMI 3.0 section 2.3.2: "If the importer needs to change structural parameters, it must move the FMU into
    Configuration Mode"; section 2.3.3: there, and only there, a fixed structural parameter is set."""
    slave.enterConfigurationMode()
    slave.setUInt64([vrs["n_dyn"]], [n])
    slave.exitConfigurationMode()


def test_alltypes3_structural_parameter_sizes_the_array(tmp_path):
    # fmpy's simulate_fmu sizes arrays by the Dimension's start, so the FMU is driven directly: set in
    # Configuration Mode, the array has the new length (2.4.7.1 <Dimension valueReference>).
    slave, vrs = _alltypes3_slave(tmp_path, lambda s, v: _configure(s, v, 2))
    slave.doStep(0.0, 0.5)
    assert slave.getFloat64([vrs["y_dyn"]], nValues=2) == [0.5, 1.0]
    with pytest.raises(FMICallException):
        slave.getFloat64([vrs["y_dyn"]], nValues=4)
    slave.freeInstance()


@pytest.mark.parametrize("state", ["Instantiated", "Initialization Mode"])
def test_alltypes3_refuses_a_structural_parameter_outside_configuration_mode(tmp_path, state):
    # FMI 3.0 section 2.4.7.4: causality structuralParameter changes only in Configuration or Reconfiguration
    # Mode; the test FMU checks the importer's calls, so the master's resized runs prove its Configuration Mode.
    path = fmu3("AllTypes3")
    md = read_model_description(str(path))
    unzip = extract(str(path), unzipdir=str(tmp_path / "AllTypes3"))
    slave = FMU3Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="AllTypes3", instanceName="a")
    slave.instantiate()
    vr = next(v.valueReference for v in md.modelVariables if v.name == "n_dyn")
    if state == "Initialization Mode":
        slave.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException):
        slave.setUInt64([vr], [2])
    slave.freeInstance()


def test_alltypes3_fmu_state_get_set_serialize(tmp_path):
    slave, vrs = _alltypes3_slave(tmp_path)
    h = 0.1
    for k in range(3):
        slave.doStep(k * h, h)
    slave.setString([vrs["u_String"]], ["saved"])
    state = slave.getFMUState()
    blob = slave.serializeFMUState(state)
    at_save = _outputs(slave, vrs)
    for k in range(3, 6):
        slave.doStep(k * h, h)
    slave.setString([vrs["u_String"]], ["later"])
    assert _outputs(slave, vrs) != at_save

    slave.setFMUState(state)
    assert _outputs(slave, vrs) == at_save
    assert slave.getString([vrs["y_String"]]) == ["hello/saved/3"]
    # Steps go on from the restored time.
    slave.doStep(3 * h, h)
    assert slave.getString([vrs["y_String"]]) == ["hello/saved/4"]

    restored = slave.deserializeFMUState(blob)
    slave.setFMUState(restored)
    assert _outputs(slave, vrs) == at_save
    slave.freeFMUState(restored)
    slave.freeFMUState(state)
    slave.terminate()
    slave.freeInstance()


def test_alltypes3_malformed_serialized_state_is_an_error(tmp_path):
    slave, _ = _alltypes3_slave(tmp_path)
    blob = slave.serializeFMUState(slave.getFMUState())
    with pytest.raises(FMICallException):
        slave.deserializeFMUState(blob[: len(blob) // 2])
    slave.freeInstance()
