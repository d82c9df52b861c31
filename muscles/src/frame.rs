//! Whole-set quantities of one frame: joint torques of given activations (the EMG-driven
//! direction), and the set's metabolic rates.

use crate::metabolics::{
    basal_rate, Bhargava2004, MuscleConstants, MuscleState, Recruitment, Umberger2010,
};
use crate::{InputError, Muscle};

/// Tendon forces (N) of rigid-tendon muscles at activations `a` and the generalized forces
/// they produce, τ_j = Σ_i F_i r_ij with `moment_arms[j * n + i]` (N·m). With `passive` the
/// passive fibre force is included (a person's muscles); without it, only a·F_active, the
/// force static optimization accounts for.
pub fn joint_torques(
    muscles: &[Muscle],
    moment_arms: &[f64],
    lengths: &[f64],
    speeds: &[f64],
    activations: &[f64],
    passive: bool,
) -> Result<(Vec<f64>, Vec<f64>), InputError> {
    let n = muscles.len();
    if lengths.len() != n
        || speeds.len() != n
        || activations.len() != n
        || !moment_arms.len().is_multiple_of(n.max(1))
    {
        return Err(InputError::MuscleArrays {
            muscles: n,
            lengths: lengths.len(),
            speeds: speeds.len(),
            activations: activations.len(),
            moment_arms: moment_arms.len(),
        });
    }
    let forces: Vec<f64> = (0..n)
        .map(|i| {
            let s = muscles[i].rigid_tendon_state(lengths[i], speeds[i], activations[i]);
            if passive {
                s.tendon_force
            } else {
                s.active_force
            }
        })
        .collect();
    let nc = moment_arms.len() / n.max(1);
    let tau = (0..nc).map(|j| (0..n).map(|i| forces[i] * moment_arms[j * n + i]).sum()).collect();
    Ok((forces, tau))
}

/// Total metabolic rates (W) of the set, (Umberger 2010, Bhargava 2004), each with the basal
/// rate of `body_mass`, from the rigid-tendon states at the given excitations and activations.
pub fn metabolic_rates(
    muscles: &[Muscle],
    lengths: &[f64],
    speeds: &[f64],
    excitations: &[f64],
    activations: &[f64],
    body_mass: f64,
) -> (f64, f64) {
    let (umb, bha) = (Umberger2010::default(), Bhargava2004::default());
    let mut total = (basal_rate(body_mass), basal_rate(body_mass));
    for (i, m) in muscles.iter().enumerate() {
        let fiber = m.rigid_tendon_state(lengths[i], speeds[i], activations[i]);
        let s = MuscleState::of(&fiber, excitations[i], m.clamp_activation(activations[i]));
        let c = MuscleConstants::of(m);
        let r = Recruitment::of(s.excitation);
        total.0 += umb.rate_with(&c, &s, r);
        total.1 += bha.rate_with(&c, &s, r);
    }
    total
}
