"""An example of a pythonfmu feedback controller in position mode: path control with a virtual
tunnel around the nominal gait, after the Lokomat path controller of Duschau-Wicke, Caprez,
Riener et al., "Path control: a method for patient-cooperative robot-aided gait
rehabilitation", IEEE TNSRE 18(1), 2010. Exported as an FMI 2.0 Co-Simulation FMU with
pythonfmu (scripts/scenarios.py builds target/fmu/assist_as_needed.fmu).

It was the benchmark's assist_as_needed baseline; that baseline is now the tunnel in the
exoskeleton's own 1 kHz loop (exo.control_mode = 2, bench/standard.toml), since this one's
tunnel is made of the position PD's reference held over the exchange step, so the stiff PD
(kp 400) resists the person inside the tunnel (docs/benchmark.md, "The tunnel"). It is kept
as an example, and as a second pythonfmu FMU for tests/python/test_pythonfmu_turns.py.

Per joint j, with the nominal path q_n(t) (the Winter gait of examples/python-controller/gait.py
at the stride frequency Omega) and the tunnel half-width `width`:
- inside the tunnel (|q_j - q_n| <= width) the reference follows the leg: q_ref = q_j + qd_j h,
  qd_ref = qd_j (the measured motion carried over the next communication step h), so the
  exoskeleton's PD exerts almost no torque and the person moves freely;
- outside it the reference is the tunnel's nearest wall, q_n +- width, moving with the path
  (qd_ref = qd_n): the PD pulls the leg back to the tunnel, not to the path.
Inputs q_<j>, qd_<j> (the exoskeleton's angles and velocities at the step's start); outputs
q_ref_<j>, qd_ref_<j>. The path's phase is time, as on the Lokomat (no cadence adaptation).
"""
import os

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

from gait import GAIT_FILE, JOINTS, read_gait, references


class AssistAsNeeded(Fmi2Slave):
    author = "exo-cosim"
    description = "Assist-as-needed path control: a virtual tunnel around the nominal gait"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.Omega = 1.2566370614359172
        self.width = 0.0873
        for name, what in (("Omega", "stride frequency of the path [rad/s]"),
                           ("width", "half-width of the tunnel around the path [rad]")):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable, description=what))
        for j in JOINTS:
            for name, causality in ((f"q_{j}", Fmi2Causality.input),
                                    (f"qd_{j}", Fmi2Causality.input),
                                    (f"q_ref_{j}", Fmi2Causality.output),
                                    (f"qd_ref_{j}", Fmi2Causality.output)):
                setattr(self, name, 0.0)
                self.register_variable(Real(name, causality=causality))
        self.gait = None

    def exit_initialization_mode(self):
        # Read here: pythonfmu instantiates the class at build time without the resources.
        self.gait = read_gait(os.path.join(self.resources, GAIT_FILE))
        for j, (q, qd) in references(self.gait, 0.0, self.Omega, 1.0).items():
            setattr(self, f"q_ref_{j}", q)
            setattr(self, f"qd_ref_{j}", qd)

    def do_step(self, current_time, step_size):
        t = current_time + step_size
        for j, (qn, qdn) in references(self.gait, t, self.Omega, 1.0).items():
            q, qd = getattr(self, f"q_{j}"), getattr(self, f"qd_{j}")
            e = q - qn
            if abs(e) <= self.width:
                setattr(self, f"q_ref_{j}", q + qd * step_size)
                setattr(self, f"qd_ref_{j}", qd)
            else:
                setattr(self, f"q_ref_{j}", qn + (self.width if e > 0 else -self.width))
                setattr(self, f"qd_ref_{j}", qdn)
        return True
