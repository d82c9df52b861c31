"""Python's params= and at= arrive typed (issue 21): a float reaches its Real bit for bit, a
number meets an Integer, Real or Boolean variable where the conversion is lossless, and any
other value is refused before the run, naming params["component.variable"] (at[i]["..."] for
the i-th change of at=), the value and the variable's type."""
import numpy as np
import pytest

from conftest import ROOT

exo_cosim = pytest.importorskip("exo_cosim", reason="exo_cosim is installed by scripts/build")

SSP = ROOT / "target" / "ssp" / "paper_gait.ssp"
STOP = 0.2  # s: two communication steps; the parameters are constant columns


@pytest.fixture(scope="module")
def session():
    if not SSP.exists():
        pytest.fail(f"{SSP} missing: run scripts/build first")
    return exo_cosim.Session(SSP)


def test_typed_values_reach_the_fmus_as_given(session):
    mass = 75.0 + 1.0 / 3.0  # no short decimal: any text round trip but the shortest one loses it
    params = {
        "human.model_file": "",
        "human.body_mass": mass,
        "human.body_height": np.float32(1.8),  # a numpy scalar: its float64 value
        "exo.disturbance_joint": np.int64(2),  # an Integer from a numpy integer
        "exo.disturbance_torque": 3,  # an int for a Real
        "exo.ground_enabled": 1,  # 0 and 1 for a Boolean
    }
    df = session.run(params, stop_time=STOP, record=list(params)[1:])
    assert df["human.body_mass"].to_numpy()[0].tobytes() == np.float64(mass).tobytes()
    assert df["human.body_height"].iloc[0] == float(np.float32(1.8))
    assert df["exo.disturbance_joint"].iloc[0] == 2
    assert df["exo.disturbance_torque"].iloc[0] == 3.0
    assert df["exo.ground_enabled"].iloc[0] == True  # noqa: E712 (a Boolean column)


@pytest.mark.parametrize("name, value, message", [
    ("exo.gravity", True, r'params\["exo.gravity"\]: true is not a valid Real'),
    ("exo.disturbance_joint", 1.5,
     r'params\["exo.disturbance_joint"\]: 1.5 is not a valid Integer'),
    ("exo.disturbance_joint", 2**40,
     r'params\["exo.disturbance_joint"\]: 1099511627776 is not a valid Integer'),
    ("exo.ground_enabled", 2, r'params\["exo.ground_enabled"\]: 2 is not a valid Boolean'),
    ("human.model_file", 3, r'params\["human.model_file"\]: 3 is not a valid String'),
    ("exo.control_mode", "fast", r'"fast" is not a valid Enumeration'),
    # An int a float cannot hold exactly is not rounded, nor one too large for a float.
    ("exo.disturbance_torque", 2**53 + 1,
     r'params\["exo.disturbance_torque"\]: the int 9007199254740993 is not exactly a float'),
    ("exo.disturbance_torque", 10**400,
     r'params\["exo.disturbance_torque"\]: the int 1000.* is too large for a float'),
])
def test_a_value_of_another_type_is_refused_naming_it(session, name, value, message):
    with pytest.raises(exo_cosim.UsageError, match=message) as e:
        session.check({name: value}, stop_time=STOP)
    assert e.value.exit_code == 2


def test_an_int_beyond_32_bits_that_a_float_holds_exactly_is_a_real(session):
    session.check({"exo.disturbance_torque": 2**60}, stop_time=STOP)
    session.check({"exo.disturbance_torque": -(2**53)}, stop_time=STOP)


def test_a_value_outside_the_declared_range_is_refused_by_the_fmu(session):
    """The typed value reaches the FMU, whose declared range refuses it (fmi2Error)."""
    with pytest.raises(exo_cosim.CosimError, match="dt_internal"):
        session.run({"exo.dt_internal": 0.5}, stop_time=STOP)


def test_changes_in_the_run_reach_the_fmus_as_given(session):
    gain = 400.0 + 1.0 / 3.0
    damping = 0.1 + 0.2  # 0.30000000000000004: one bit off the decimal 0.3
    record = ["exo.kp_r_hip", "exo.kd_r_hip", "exo.gravity_compensation"]
    at = [(0.1, {"exo.kp_r_hip": gain, "exo.kd_r_hip": damping}),
          (0.1, {"exo.gravity_compensation": 1})]  # 1 for a Boolean, as in params=
    df = session.run(stop_time=STOP, record=record, at=at)
    assert df["exo.kp_r_hip"].iloc[0] == 400.0, "before the change, the declared start"
    assert df["exo.kp_r_hip"].to_numpy()[-1].tobytes() == np.float64(gain).tobytes()
    assert df["exo.kd_r_hip"].to_numpy()[-1].tobytes() == np.float64(damping).tobytes()
    assert df["exo.kd_r_hip"].iloc[-1] != 0.3
    assert df["exo.gravity_compensation"].iloc[0] == False  # noqa: E712 (its start)
    assert df["exo.gravity_compensation"].iloc[-1] == True  # noqa: E712


@pytest.mark.parametrize("change, message", [
    ({"exo.kp_r_hip": True}, r'at\[1\]\["exo.kp_r_hip"\]: true is not a valid Real for exo.kp_r_hip'),
    ({"exo.kp_r_hip": "fast"}, r'at\[1\]\["exo.kp_r_hip"\]: "fast" is not a valid Real'),
    ({"exo.gravity_compensation": 2},
     r'at\[1\]\["exo.gravity_compensation"\]: 2 is not a valid Boolean'),
    ({"exo.gravity_compensation": 0.5},
     r'at\[1\]\["exo.gravity_compensation"\]: 0.5 is not a valid Boolean'),
    ({"exo.kp_r_hip": None}, r'at\[1\]\["exo.kp_r_hip"\]: None is not a bool, int, float or str'),
])
def test_a_change_of_another_type_is_refused_naming_its_entry(session, change, message):
    at = [(0.1, {"exo.kd_r_hip": 40.0}), (0.1, change)]
    with pytest.raises(exo_cosim.UsageError, match=message) as e:
        session.check(stop_time=STOP, at=at)
    assert e.value.exit_code == 2
