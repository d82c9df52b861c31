//! `exo_cosim._native.Muscles`: the exo-muscles crate for tests and scripts: the muscles of an
//! `.osim` file, their curves, rigid-tendon state, static optimization and activation dynamics.

use exo_muscles::activation::ActivationDynamics;
use exo_muscles::metabolics::{self, Bhargava2004, MuscleConstants, MuscleState, Umberger2010};
use exo_muscles::static_opt::StaticOptimization;
use exo_muscles::{Curves, Muscle, MuscleSet};
use pyo3::exceptions::{PyKeyError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::HashMap;
use std::path::PathBuf;

/// The muscles of an `.osim` file (Millard2012EquilibriumMuscle, Thelen2003Muscle).
#[pyclass(module = "exo_cosim._native")]
pub struct Muscles {
    set: MuscleSet,
    so: Option<StaticOptimization>,
}

impl Muscles {
    fn muscle(&self, name: &str) -> PyResult<&Muscle> {
        self.set.get(name).ok_or_else(|| PyKeyError::new_err(format!("no muscle named {name}")))
    }
}

fn curve_value(m: &Muscle, curve: &str, x: f64, activation: f64) -> PyResult<f64> {
    match (&m.curves, curve) {
        (Curves::Millard(c), "active_force_length") => Ok(c.fal.value(x)),
        (Curves::Millard(c), "force_velocity") => Ok(c.fv.value(x)),
        (Curves::Millard(c), "force_velocity_inverse") => Ok(c.fv_inverse.value(x)),
        (Curves::Millard(c), "fiber_force_length") => Ok(c.fpe.value(x)),
        (Curves::Millard(c), "tendon_force_length") => Ok(c.fse.value(x)),
        (Curves::Thelen(t), "active_force_length") => Ok(t.active_force_length(x)),
        (Curves::Thelen(t), "force_velocity") => {
            Ok(t.force_velocity(x, m.clamp_activation(activation), 1.0))
        }
        (Curves::Thelen(t), "fiber_force_length") => Ok(t.passive_force_length(x)),
        (Curves::Thelen(t), "tendon_force_length") => Ok(t.tendon_force_length(x)),
        _ => Err(PyValueError::new_err(format!(
            "muscle {} ({}) has no curve {curve}",
            m.name, m.class
        ))),
    }
}

#[pymethods]
impl Muscles {
    #[new]
    #[pyo3(signature = (osim_path, skip_unsupported = false))]
    fn new(osim_path: PathBuf, skip_unsupported: bool) -> PyResult<Self> {
        let set = MuscleSet::from_file(&osim_path, skip_unsupported)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(Muscles { set, so: None })
    }

    /// Muscle names in file order.
    #[getter]
    fn names(&self) -> Vec<String> {
        self.set.muscles.iter().map(|m| m.name.clone()).collect()
    }

    /// Muscles left out as (name, class) with `skip_unsupported`.
    #[getter]
    fn skipped(&self) -> Vec<(String, String)> {
        self.set.skipped.clone()
    }

    /// The properties in use of muscle `name`, as a dict.
    fn properties<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
        let m = self.muscle(name)?;
        let d = float_dict(
            py,
            &[
                ("max_isometric_force", m.max_isometric_force),
                ("optimal_fiber_length", m.optimal_fiber_length),
                ("tendon_slack_length", m.tendon_slack_length),
                ("pennation_angle_at_optimal", m.pennation_angle_at_optimal),
                ("max_contraction_velocity", m.max_contraction_velocity),
                ("activation_time_constant", m.activation_time_constant),
                ("deactivation_time_constant", m.deactivation_time_constant),
                ("minimum_activation", m.minimum_activation),
                ("min_control", m.min_control),
                ("max_control", m.max_control),
                ("min_fiber_length", m.min_fiber_length),
            ],
        )?;
        d.set_item("class", &m.class)?;
        d.set_item("ignore_tendon_compliance", m.ignore_tendon_compliance)?;
        Ok(d)
    }

    /// Values of one curve of muscle `name` at each x (Thelen's force-velocity at `activation`
    /// and a unit active force-length multiplier).
    #[pyo3(signature = (name, curve, x, activation = 1.0))]
    fn curve(&self, name: &str, curve: &str, x: Vec<f64>, activation: f64) -> PyResult<Vec<f64>> {
        let m = self.muscle(name)?;
        x.iter().map(|&v| curve_value(m, curve, v, activation)).collect()
    }

    /// The rigid-tendon fibre state of muscle `name` at an MTU length, speed and activation.
    fn rigid_tendon<'py>(
        &self,
        py: Python<'py>,
        name: &str,
        length: f64,
        speed: f64,
        activation: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let s = self.muscle(name)?.rigid_tendon_state(length, speed, activation);
        float_dict(
            py,
            &[
                ("fiber_length", s.fiber_length),
                ("fiber_velocity", s.fiber_velocity),
                ("norm_fiber_length", s.norm_fiber_length),
                ("norm_fiber_velocity", s.norm_fiber_velocity),
                ("pennation_angle", s.pennation_angle),
                ("active_force_length", s.active_force_length),
                ("force_velocity", s.force_velocity),
                ("passive_force_length", s.passive_force_length),
                ("active_fiber_force", s.active_fiber_force),
                ("passive_fiber_force", s.passive_fiber_force),
                ("active_force", s.active_force),
                ("passive_force", s.passive_force),
                ("tendon_force", s.tendon_force),
            ],
        )
    }

    /// The force per unit activation OpenSim's StaticOptimization uses for muscle `name`.
    fn so_force(&self, name: &str, length: f64, speed: f64) -> PyResult<f64> {
        Ok(self.muscle(name)?.so_force_per_activation(length, speed))
    }

    /// Static optimization of one frame, warm-started from the previous call with the same
    /// number of coordinates. `moment_arms[j][i]`: muscle i about coordinate j (m).
    #[pyo3(signature = (moment_arms, tau, lengths, speeds, reserve_optimal_force = None))]
    fn static_optimization<'py>(
        &mut self,
        py: Python<'py>,
        moment_arms: Vec<Vec<f64>>,
        tau: Vec<f64>,
        lengths: Vec<f64>,
        speeds: Vec<f64>,
        reserve_optimal_force: Option<Vec<f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let nc = tau.len();
        if self.so.as_ref().map(|s| s.reserve_optimal_force.len()) != Some(nc) {
            self.so = Some(StaticOptimization::new(&self.set.muscles, nc));
        }
        let so = self.so.as_mut().expect("set above");
        if let Some(f) = reserve_optimal_force {
            if f.len() != nc {
                return Err(PyValueError::new_err("one reserve optimal force per coordinate"));
            }
            so.reserve_optimal_force = f;
        }
        let flat: Vec<f64> = moment_arms.concat();
        let frame = so
            .solve(&self.set.muscles, &flat, &tau, &lengths, &speeds)
            .map_err(PyValueError::new_err)?;
        let d = float_dict(py, &[("effort", frame.effort), ("residual", frame.residual)])?;
        for (key, v) in [
            ("activations", frame.activations),
            ("forces", frame.forces),
            ("reserves", frame.reserves),
        ] {
            d.set_item(key, v)?;
        }
        d.set_item("iterations", frame.iterations)?;
        Ok(d)
    }

    /// The activation of muscle `name` after `dt` at constant excitation (RK4 substeps).
    #[pyo3(signature = (name, activation, excitation, dt, substeps = 10))]
    fn activation_step(
        &self,
        name: &str,
        activation: f64,
        excitation: f64,
        dt: f64,
        substeps: usize,
    ) -> PyResult<f64> {
        let dynamics = ActivationDynamics::of(self.muscle(name)?);
        dynamics
            .step(activation, excitation, dt, substeps)
            .map_err(|e| PyValueError::new_err(format!("muscle {name}: {e}")))
    }

    /// Metabolic rates (W) of muscle `name`, (Umberger 2010, Bhargava 2004) with OpenSim's
    /// probes' defaults. `state` holds excitation, activation, norm_fiber_length,
    /// fiber_velocity (m/s), active_fiber_force and passive_fiber_force (N, along the fibre)
    /// and active_force_length.
    #[pyo3(signature = (name, state, ratio_slow_twitch_fibers = 0.5))]
    fn metabolic_rates(
        &self,
        name: &str,
        state: HashMap<String, f64>,
        ratio_slow_twitch_fibers: f64,
    ) -> PyResult<(f64, f64)> {
        let m = self.muscle(name)?;
        let get = |k: &str| {
            state.get(k).copied().ok_or_else(|| PyKeyError::new_err(format!("state has no {k}")))
        };
        let s = MuscleState {
            excitation: get("excitation")?,
            activation: get("activation")?,
            norm_fiber_length: get("norm_fiber_length")?,
            fiber_velocity: get("fiber_velocity")?,
            active_fiber_force: get("active_fiber_force")?,
            passive_fiber_force: get("passive_fiber_force")?,
            active_force_length: get("active_force_length")?,
        };
        let c = MuscleConstants { ratio_slow_twitch_fibers, ..MuscleConstants::of(m) };
        Ok((Umberger2010::default().rate(&c, &s), Bhargava2004::default().rate(&c, &s)))
    }

    /// The probes' default basal rate (W) for a body mass (kg).
    #[staticmethod]
    fn basal_rate(body_mass: f64) -> f64 {
        metabolics::basal_rate(body_mass)
    }

    /// da/dt of muscle `name` (OpenSim's first-order activation dynamics).
    fn activation_derivative(&self, name: &str, activation: f64, excitation: f64) -> PyResult<f64> {
        Ok(ActivationDynamics::of(self.muscle(name)?).derivative(activation, excitation))
    }
}

/// A dict of named floats.
fn float_dict<'py>(py: Python<'py>, items: &[(&str, f64)]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in items {
        d.set_item(k, v)?;
    }
    Ok(d)
}

/// Adds the class to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Muscles>()
}
