//! `exo_cosim._native.OsimPaths`: the muscle path geometry of an `.osim` model (the
//! `exo-osim` crate) for Python; `exo_cosim.osim.Model` wraps it with numpy.

use exo_osim::{Kinematics, MuscleOptions, Muscles, OsimModel, PathWorkspace};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// A model's muscles: path lengths, lengthening speeds and moment arms as OpenSim 4.6
/// computes them.
#[pyclass(name = "OsimPaths", module = "exo_cosim._native")]
pub struct OsimPaths {
    model: OsimModel,
    muscles: Muscles,
    ws: PathWorkspace,
}

impl OsimPaths {
    /// Full coordinate and speed vectors (tree order) from name → value mappings: absent
    /// coordinates at their defaults and absent speeds 0, except that an absent coupled
    /// coordinate (and its speed) follows its independent one.
    fn vectors(
        &self,
        q: Option<&Bound<'_, PyDict>>,
        qd: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<(Vec<f64>, Vec<f64>)> {
        let tree = &self.model.tree;
        let mut qv = tree.default_q();
        let mut qdv = vec![0.0; tree.nq()];
        let given_q = self.fill(q, &mut qv, "q")?;
        let given_qd = self.fill(qd, &mut qdv, "qd")?;
        for c in &self.model.couplers {
            let [f, f1, _] = c.eval(qv[c.independent]);
            if !given_q[c.dependent] {
                qv[c.dependent] = f;
            }
            if !given_qd[c.dependent] {
                qdv[c.dependent] = f1 * qdv[c.independent];
            }
        }
        Ok((qv, qdv))
    }

    /// Writes the mapping's values into `out`; returns which coordinates it gave.
    fn fill(
        &self,
        d: Option<&Bound<'_, PyDict>>,
        out: &mut [f64],
        what: &str,
    ) -> PyResult<Vec<bool>> {
        let mut given = vec![false; out.len()];
        let Some(d) = d else { return Ok(given) };
        for (k, v) in d.iter() {
            let name: String = k.extract()?;
            let i = self.model.tree.coordinate_index(&name).ok_or_else(|| {
                PyValueError::new_err(format!("{what}: {name:?} is not a coordinate of the model"))
            })?;
            out[i] = v.extract()?;
            given[i] = true;
        }
        Ok(given)
    }

    fn compute(&mut self, q: &[f64], qd: &[f64]) -> PyResult<()> {
        self.muscles
            .compute(&self.model, q, qd, &mut self.ws)
            .map_err(|e| PyValueError::new_err(e.to_string()))
    }
}

#[pymethods]
impl OsimPaths {
    #[new]
    #[pyo3(signature = (path, skip_unsupported = false))]
    fn new(path: PathBuf, skip_unsupported: bool) -> PyResult<Self> {
        let options = MuscleOptions { skip_unsupported };
        let (model, muscles) = exo_osim::load_with_muscles(&path, Kinematics::OpenSim, options)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok(OsimPaths { model, muscles, ws: PathWorkspace::default() })
    }

    /// The model's coordinates, in the order of the vectors and moment-arm columns.
    fn coordinate_names(&self) -> Vec<String> {
        self.model.tree.coordinates().iter().map(|c| c.name.clone()).collect()
    }

    /// Each coordinate's default value.
    fn default_values(&self) -> Vec<f64> {
        self.model.tree.default_q()
    }

    /// Each coordinate's range (min, max).
    fn coordinate_ranges(&self) -> Vec<(f64, f64)> {
        self.muscles.coordinate_ranges().iter().map(|r| (r[0], r[1])).collect()
    }

    /// The muscles, in the order of the results.
    fn muscle_names(&self) -> Vec<String> {
        self.muscles.paths.iter().map(|p| p.name.clone()).collect()
    }

    /// Muscles left out with `skip_unsupported`, each with the reason.
    fn skipped(&self) -> Vec<String> {
        self.muscles.skipped.clone()
    }

    /// The full coordinate and speed vectors for name → value mappings (see `evaluate`).
    #[pyo3(signature = (q = None, qd = None))]
    fn state(
        &self,
        q: Option<&Bound<'_, PyDict>>,
        qd: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<(Vec<f64>, Vec<f64>)> {
        self.vectors(q, qd)
    }

    /// (lengths, speeds, moment arms flattened muscle by muscle) at full vectors q and qd.
    fn evaluate(&mut self, q: Vec<f64>, qd: Vec<f64>) -> PyResult<(Vec<f64>, Vec<f64>, Vec<f64>)> {
        self.compute(&q, &qd)?;
        Ok((self.ws.length.clone(), self.ws.speed.clone(), self.ws.moment_arm.clone()))
    }
}

/// Adds the class to the native module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<OsimPaths>()
}
