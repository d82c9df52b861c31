//! A fitted path surrogate (OpenSim's `FunctionBasedPath` idea): each muscle's path length as
//! a smooth function of the few driven coordinates it spans, every other coordinate at its
//! default (coupled ones on their couplers). Fitted once from the exact path
//! ([`Muscles::compute`]) on a uniform grid over each coordinate's `range` and [`MARGIN`]
//! beyond: a tensor-product cubic B-spline through the exact lengths at the nodes (not-a-knot
//! ends), linear beyond the grid. Moment arms are −∂L/∂q of that function and the lengthening
//! speed Σ ∂L/∂q·q̇, so the three are consistent by construction.
//!
//! Which coordinates a muscle spans is read from the exact paths at a few poses spread over the
//! ranges: a non-zero moment arm about the coordinate that moving it confirms (the length
//! changes); at most three.

mod spline;

use serde::{Deserialize, Serialize};

use crate::{Muscles, OsimModel, PathWorkspace};
use spline::Axis;

/// The grid spacing the human FMU fits with (rad; 5°), chosen by the accuracy it gives
/// (fmu-human/README.md, "Fitted paths").
pub const DEFAULT_SPACING: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// The grid extends this far beyond each end of a coordinate's range (rad; 10°): motions
/// reach a little past the ranges (the shipped gait's knee to −1°).
pub const MARGIN: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// A moment arm, or a change of length, larger than this (m) at one of the sample poses makes
/// a muscle depend on the coordinate.
const SPANS: f64 = 1e-12;

/// At most this many grid nodes per coordinate.
const MAX_NODES: f64 = 1000.0;

/// At most this many exact path evaluations for one fit (Rajagopal2016 at 5° takes 19,416).
pub const MAX_EVALUATIONS: usize = 200_000;

/// The sample poses the spanned coordinates are read at.
const SAMPLES: usize = 9;

/// Why a surrogate cannot be fitted.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SurrogateError {
    /// A driven coordinate is out of the model, listed twice, or has an empty range.
    #[error("path surrogate: coordinate {index}: {why}")]
    Coordinate {
        /// Its tree index.
        index: usize,
        /// What is wrong with it.
        why: String,
    },
    /// A muscle spans more driven coordinates than the surrogate fits over.
    #[error("path surrogate: {muscle} spans {count} driven coordinates; at most 3 are fitted")]
    TooManyCoordinates {
        /// The muscle.
        muscle: String,
        /// How many it spans.
        count: usize,
    },
    /// The grids would take more exact path evaluations than [`MAX_EVALUATIONS`].
    #[error(
        "path surrogate: the grids would take {evaluations} exact path evaluations (at most \
         {MAX_EVALUATIONS}); choose a coarser spacing"
    )]
    TooLarge {
        /// How many they would take.
        evaluations: usize,
    },
    /// The exact path failed at a node.
    #[error("path surrogate: the exact path at a node: {0}")]
    Path(#[from] multibody::MultibodyError),
}

/// One muscle's fitted length: the driven coordinates it spans (indices into the surrogate's
/// list, ascending) and its spline coefficients over their grids (a constant length when it
/// spans none).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Fit {
    dims: Vec<usize>,
    coef: Vec<f64>,
}

/// The fitted paths of every muscle of a [`Muscles`] set, over driven coordinates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PathSurrogate {
    /// The driven coordinates (tree indices).
    coords: Vec<usize>,
    /// Each driven coordinate's grid.
    axes: Vec<Axis>,
    /// Per muscle path, in the set's order.
    fits: Vec<Fit>,
    /// How many exact path evaluations the fit took (one per muscle and node).
    pub evaluations: usize,
}

/// The surrogate's lengths, speeds and moment arms (see [`PathSurrogate::evaluate`]).
#[derive(Clone, Debug, Default)]
pub struct SurrogateValues {
    /// Path length per muscle (m).
    pub length: Vec<f64>,
    /// Lengthening speed per muscle (m/s).
    pub speed: Vec<f64>,
    /// Moment arm of muscle m about driven coordinate j at `moment_arm[m * nd + j]` (m).
    pub moment_arm: Vec<f64>,
}

impl PathSurrogate {
    /// Fits every path of `muscles` over the driven coordinates `coords` (tree indices), on
    /// grids with nodes at most `spacing` apart over each coordinate's `range` and [`MARGIN`]
    /// beyond.
    pub fn fit(
        model: &OsimModel,
        muscles: &Muscles,
        coords: &[usize],
        spacing: f64,
    ) -> Result<PathSurrogate, SurrogateError> {
        let axes = axes(muscles, coords, model.tree.nq(), spacing)?;
        let mut base = Base::new(model, coords);
        let dims = spanned(muscles, &mut base, &axes)?;
        let mut fits: Vec<Fit> =
            dims.iter().map(|d| Fit { dims: d.clone(), coef: Vec::new() }).collect();
        let batches = batches(&dims, &axes);
        let evaluations = planned(&batches, &axes);
        if evaluations > MAX_EVALUATIONS {
            return Err(SurrogateError::TooLarge { evaluations });
        }
        for batch in batches {
            fit_batch(muscles, &mut base, &axes, &batch, &mut fits)?;
        }
        Ok(PathSurrogate { coords: coords.to_vec(), axes, fits, evaluations })
    }

    /// The driven coordinates (tree indices), in the order [`Self::evaluate`] takes them.
    pub fn coordinates(&self) -> &[usize] {
        &self.coords
    }

    /// The driven coordinates each muscle spans (indices into [`Self::coordinates`]).
    pub fn spanned(&self, muscle: usize) -> &[usize] {
        &self.fits[muscle].dims
    }

    /// Whether this is a whole surrogate of `muscles` paths over `coords` (a surrogate read
    /// back from its serialized form): the same coordinates, one fit per path, each over at most
    /// three distinct driven coordinates in ascending order with as many coefficients as its
    /// grids take, every grid finite with at least four nodes; else what is wrong.
    /// [`Self::evaluate`] does not panic on a surrogate that passes.
    pub fn check(&self, muscles: usize, coords: &[usize]) -> Result<(), String> {
        let nd = self.coords.len();
        if self.coords != coords || self.axes.len() != nd || self.fits.len() != muscles {
            return Err(format!(
                "{} fits over coordinates {:?}, where {muscles} paths over {coords:?} are fitted",
                self.fits.len(),
                self.coords
            ));
        }
        let grid_ok = |a: &Axis| a.n >= 4 && a.lo.is_finite() && a.h.is_finite() && a.h > 0.0;
        if !self.axes.iter().all(grid_ok) {
            return Err("a grid with fewer than four nodes or a spacing that is not finite".into());
        }
        for (m, fit) in self.fits.iter().enumerate() {
            let ascending = fit.dims.windows(2).all(|w| w[0] < w[1]);
            let inside = fit.dims.iter().all(|&j| j < nd);
            // Grids read back may be of any size: a product that overflows matches nothing.
            let size = fit
                .dims
                .iter()
                .try_fold(1usize, |acc, &j| acc.checked_mul(self.axes.get(j)?.n.checked_add(2)?));
            if fit.dims.len() > 3 || !ascending || !inside || size != Some(fit.coef.len()) {
                return Err(format!("the fit of path {m} does not match its grids"));
            }
        }
        Ok(())
    }

    /// Lengths, speeds (Σ ∂L/∂q·q̇) and moment arms (−∂L/∂q) of every muscle at the driven
    /// coordinates' values `x` and speeds `xd` (in [`Self::coordinates`]' order).
    ///
    /// # Panics
    /// If `x` or `xd` has fewer entries than there are driven coordinates.
    pub fn evaluate(&self, x: &[f64], xd: &[f64], out: &mut SurrogateValues) {
        let nd = self.coords.len();
        assert!(x.len() >= nd && xd.len() >= nd, "PathSurrogate::evaluate: {nd} coordinates");
        out.length.clear();
        out.speed.clear();
        out.moment_arm.clear();
        out.moment_arm.resize(self.fits.len() * nd, 0.0);
        // Each coordinate's basis once, for every path over it.
        let bases: Vec<spline::Basis> =
            self.axes.iter().zip(x).map(|(a, &xj)| a.basis(xj)).collect();
        let (mut at, mut grad) = ([spline::NO_BASIS; 3], [0.0; 3]);
        let mut axes = [Axis { lo: 0.0, h: 1.0, n: 4 }; 3];
        for (m, fit) in self.fits.iter().enumerate() {
            let d = fit.dims.len();
            for (k, &j) in fit.dims.iter().enumerate() {
                (at[k], axes[k]) = (bases[j], self.axes[j]);
            }
            let length = spline::evaluate_at(&axes[..d], &at, &fit.coef, &mut grad);
            let mut speed = 0.0;
            for (k, &j) in fit.dims.iter().enumerate() {
                out.moment_arm[m * nd + j] = -grad[k];
                speed += grad[k] * xd[j];
            }
            out.length.push(length);
            out.speed.push(speed);
        }
    }
}

/// Each driven coordinate's grid, over its range; a coordinate out of the model, listed twice
/// or with an empty range is refused.
fn axes(
    muscles: &Muscles,
    coords: &[usize],
    nq: usize,
    spacing: f64,
) -> Result<Vec<Axis>, SurrogateError> {
    let refuse = |index: usize, why: &str| SurrogateError::Coordinate { index, why: why.into() };
    let mut out = Vec::new();
    for (k, &c) in coords.iter().enumerate() {
        if c >= nq {
            return Err(refuse(c, "not a coordinate of the model"));
        }
        if coords[..k].contains(&c) {
            return Err(refuse(c, "listed twice"));
        }
        let [lo, hi] = muscles.coordinate_ranges()[c];
        let nodes = (hi - lo + 2.0 * MARGIN) / spacing;
        let ok = lo < hi && spacing > 0.0 && nodes <= MAX_NODES;
        if !ok {
            return Err(refuse(c, &format!("range [{lo}, {hi}] at spacing {spacing}")));
        }
        out.push(Axis::over(lo - MARGIN, hi + MARGIN, spacing));
    }
    Ok(out)
}

/// The model at its default pose with the driven coordinates set (couplers applied).
struct Base<'a> {
    model: &'a OsimModel,
    coords: &'a [usize],
    q0: Vec<f64>,
    q: Vec<f64>,
    zero: Vec<f64>,
    ws: PathWorkspace,
}

impl<'a> Base<'a> {
    fn new(model: &'a OsimModel, coords: &'a [usize]) -> Base<'a> {
        let q0 = model.tree.default_q();
        let zero = vec![0.0; q0.len()];
        Base { model, coords, q: q0.clone(), q0, zero, ws: PathWorkspace::default() }
    }

    /// Sets driven coordinate `j` (index into `coords`) to `x` for the next evaluation.
    fn set(&mut self, j: usize, x: f64) {
        self.q[self.coords[j]] = x;
    }

    /// The pose with the values set since the last reset, couplers applied; then back to the
    /// defaults.
    fn pose(&mut self) -> Vec<f64> {
        let mut q = std::mem::replace(&mut self.q, self.q0.clone());
        let (mut qd, mut qdd) = (self.zero.clone(), self.zero.clone());
        self.model.apply_couplers(&mut q, &mut qd, &mut qdd);
        q
    }
}

/// The driven coordinates each muscle spans: a non-zero exact moment arm about it at one of
/// [`SAMPLES`] poses spread over the ranges (the default pose first) that moving the
/// coordinate alone confirms: the muscle's length changes (by more than [`SPANS`]) when the
/// coordinate moves by a third of its grid from that pose. (OpenSim's moment arms of the doubly
/// wrapped gastrocnemii about the hip are not zero, from their lagging tangent points, while
/// their length does not depend on the hip.)
fn spanned(
    muscles: &Muscles,
    base: &mut Base,
    axes: &[Axis],
) -> Result<Vec<Vec<usize>>, SurrogateError> {
    let nd = axes.len();
    let mut spans = vec![vec![false; nd]; muscles.paths.len()];
    for s in 0..SAMPLES {
        let x: Vec<f64> = (0..nd).map(|j| sample(base, axes, s, j)).collect();
        let arms = arms_at(muscles, base, &x)?;
        for j in 0..nd {
            let candidates: Vec<usize> = (0..muscles.paths.len())
                .filter(|&m| !spans[m][j] && arms[m * nd + j].abs() > SPANS)
                .collect();
            if candidates.is_empty() {
                continue;
            }
            let mut moved = x.clone();
            moved[j] += axes[j].h * (axes[j].n - 1) as f64 / 3.0;
            let before = lengths_at(muscles, base, &x, &candidates)?;
            let after = lengths_at(muscles, base, &moved, &candidates)?;
            for (k, &m) in candidates.iter().enumerate() {
                spans[m][j] = (after[k] - before[k]).abs() > SPANS;
            }
        }
    }
    let dims: Vec<Vec<usize>> =
        spans.iter().map(|row| (0..nd).filter(|&j| row[j]).collect()).collect();
    if let Some((m, d)) = dims.iter().enumerate().find(|(_, d)| d.len() > 3) {
        let muscle = muscles.paths[m].name.clone();
        return Err(SurrogateError::TooManyCoordinates { muscle, count: d.len() });
    }
    Ok(dims)
}

/// Sample pose `s`'s value of driven coordinate `j`: its default for `s = 0`, else a fraction
/// of its grid from a golden-ratio sequence shifted per coordinate.
fn sample(base: &Base, axes: &[Axis], s: usize, j: usize) -> f64 {
    if s == 0 {
        return base.q0[base.coords[j]];
    }
    let a = axes[j];
    let f = (s as f64 * 0.618_034 + j as f64 * 0.414_214) % 1.0;
    a.lo + f * a.h * (a.n - 1) as f64
}

/// Sets the driven coordinates to `x` and returns the pose.
fn pose_at(base: &mut Base, x: &[f64]) -> Vec<f64> {
    for (j, &v) in x.iter().enumerate() {
        base.set(j, v);
    }
    base.pose()
}

/// The exact moment arms of every muscle about the driven coordinates at `x`, muscle-major.
fn arms_at(muscles: &Muscles, base: &mut Base, x: &[f64]) -> Result<Vec<f64>, SurrogateError> {
    let q = pose_at(base, x);
    let (model, coords, nq) = (base.model, base.coords, base.q0.len());
    muscles.compute_for(model, &q, &base.zero, coords, &mut base.ws)?;
    let arm = |m: usize, c: usize| base.ws.moment_arm[m * nq + c];
    Ok((0..muscles.paths.len()).flat_map(|m| coords.iter().map(move |&c| arm(m, c))).collect())
}

/// The exact lengths of muscles `which` at `x`.
fn lengths_at(
    muscles: &Muscles,
    base: &mut Base,
    x: &[f64],
    which: &[usize],
) -> Result<Vec<f64>, SurrogateError> {
    let q = pose_at(base, x);
    let mut out = Vec::new();
    muscles.lengths_of(base.model, &q, which, &mut base.ws, &mut out)?;
    Ok(out)
}

/// Groups of muscles fitted on the same grid evaluations: muscles spanning the same
/// coordinates form a group, and groups whose coordinates are disjoint and whose grids have
/// the same shape share the poses (each moves only its own coordinates, so a muscle of one
/// sees none of the others' moves): Rajagopal's two legs are fitted together. Each batch is a
/// list of groups, each group its coordinates and its muscles.
fn batches(dims: &[Vec<usize>], axes: &[Axis]) -> Vec<Vec<(Vec<usize>, Vec<usize>)>> {
    let mut groups: Vec<(Vec<usize>, Vec<usize>)> = Vec::new();
    for (m, d) in dims.iter().enumerate() {
        match groups.iter_mut().find(|(g, _)| g == d) {
            Some((_, members)) => members.push(m),
            None => groups.push((d.clone(), vec![m])),
        }
    }
    let shape = |d: &[usize]| d.iter().map(|&j| axes[j].n).collect::<Vec<_>>();
    let mut out: Vec<Vec<(Vec<usize>, Vec<usize>)>> = Vec::new();
    for g in groups {
        let fits = |b: &Vec<(Vec<usize>, Vec<usize>)>| {
            shape(&b[0].0) == shape(&g.0)
                && b.iter().all(|(d, _)| d.iter().all(|j| !g.0.contains(j)))
        };
        match out.iter_mut().find(|b| fits(b)) {
            Some(b) => b.push(g),
            None => out.push(vec![g]),
        }
    }
    out
}

/// How many exact path evaluations the batches take: per batch, its grid's nodes times its
/// muscles.
fn planned(batches: &[Vec<(Vec<usize>, Vec<usize>)>], axes: &[Axis]) -> usize {
    let nodes = |d: &[usize]| d.iter().map(|&j| axes[j].n).product::<usize>();
    let muscles = |b: &[(Vec<usize>, Vec<usize>)]| b.iter().map(|(_, m)| m.len()).sum::<usize>();
    batches.iter().map(|b| nodes(&b[0].0) * muscles(b)).sum()
}

/// Evaluates the exact lengths of a batch's muscles on its grid and fits each.
fn fit_batch(
    muscles: &Muscles,
    base: &mut Base,
    axes: &[Axis],
    batch: &[(Vec<usize>, Vec<usize>)],
    fits: &mut [Fit],
) -> Result<(), SurrogateError> {
    let shape: Vec<usize> = batch[0].0.iter().map(|&j| axes[j].n).collect();
    let nodes: usize = shape.iter().product();
    let which: Vec<usize> = batch.iter().flat_map(|(_, m)| m.iter().copied()).collect();
    let mut values = vec![Vec::with_capacity(nodes); which.len()];
    let mut lengths = Vec::new();
    for node in 0..nodes {
        let mut rest = node;
        for k in (0..shape.len()).rev() {
            let i = rest % shape[k];
            rest /= shape[k];
            for (dims, _) in batch {
                base.set(dims[k], axes[dims[k]].node(i));
            }
        }
        let q = base.pose();
        muscles.lengths_of(base.model, &q, &which, &mut base.ws, &mut lengths)?;
        for (v, l) in values.iter_mut().zip(&lengths) {
            v.push(*l);
        }
    }
    for (&m, v) in which.iter().zip(&values) {
        let grid: Vec<Axis> = fits[m].dims.iter().map(|&j| axes[j]).collect();
        fits[m].coef = spline::interpolate(&grid, v);
    }
    Ok(())
}

#[cfg(test)]
mod check_tests;
