//! The step's linear system solved leg by leg when the pelvis is fixed.
//!
//! With the slider pinned (its row and column zero but for a 1 on the diagonal, its right-hand
//! side 0) nothing couples the two legs: the mass matrix, the human's mass matrix, the contacts
//! and the limits each act within one leg, so the 7×7 matrix is the slider's 1 and two 3×3
//! blocks. [`solve`] then factors and solves the blocks with exactly the operations nalgebra's
//! `Cholesky::new` and `solve` apply to their entries in the 7×7 (the same left-looking column
//! updates `y = a·x + y`, the same divisions, the backward dot products summed in the same
//! order), including the terms that only add signed zeros across the legs, so the solution is
//! the same bit for bit at about a fifth of the work. Any other matrix (the slider free, an
//! entry coupling the legs, a value that is not finite) goes to nalgebra's 7×7 factorization.

use crate::dynamics::{Mat, Vec7};

/// `a⁻¹ rhs` for the symmetric positive definite step matrix `a`; `None` when `a` is not
/// positive definite.
#[inline(always)]
pub fn solve(a: &Mat, rhs: &Vec7) -> Option<Vec7> {
    if pinned_legs(a, rhs) {
        return by_leg(a, rhs);
    }
    a.cholesky().map(|c| c.solve(rhs))
}

/// The leg `l` (0 right, 1 left): its three rows in the 7×7.
const fn rows(l: usize) -> [usize; 3] {
    [1 + 3 * l, 2 + 3 * l, 3 + 3 * l]
}

/// The slider pinned, no entry of the lower triangle coupling the legs or the slider, and
/// every value finite (their sum is: a sum that overflows only sends the matrix to the 7×7).
#[inline(always)]
fn pinned_legs(a: &Mat, rhs: &Vec7) -> bool {
    if a[(0, 0)] != 1.0 || rhs[0] != 0.0 {
        return false;
    }
    let (right, left) = (rows(0), rows(1));
    let mut sum = rhs.sum();
    for i in 1..7 {
        sum += a[(i, 0)];
        if a[(i, 0)] != 0.0 {
            return false;
        }
    }
    for &i in &left {
        for &j in &right {
            if a[(i, j)] != 0.0 {
                return false;
            }
        }
    }
    for r in [right, left] {
        for (k, &i) in r.iter().enumerate() {
            for &j in &r[..=k] {
                sum += a[(i, j)];
            }
        }
    }
    sum.is_finite()
}

/// The lower-triangular Cholesky factor of one leg's block, as nalgebra computes it in place.
#[inline(always)]
fn factor(a: &Mat, leg: usize) -> Option<[[f64; 3]; 3]> {
    let r = rows(leg);
    let mut m = [[0.0; 3]; 3];
    for (i, &ri) in r.iter().enumerate() {
        for (j, &rj) in r.iter().enumerate().take(i + 1) {
            m[i][j] = a[(ri, rj)];
        }
    }
    for j in 0..3 {
        for k in 0..j {
            let f = -m[j][k];
            for i in j..3 {
                m[i][j] += f * m[i][k];
            }
        }
        let d = m[j][j];
        // nalgebra: a zero diagonal, or one whose square root is not real (negative, NaN).
        if d == 0.0 || !(d >= 0.0) {
            return None;
        }
        let d = d.sqrt();
        m[j][j] = d;
        for row in m.iter_mut().skip(j + 1) {
            row[j] /= d;
        }
    }
    Some(m)
}

#[inline(always)]
fn by_leg(a: &Mat, rhs: &Vec7) -> Option<Vec7> {
    let l = [factor(a, 0)?, factor(a, 1)?];
    legs_apart(&l, rhs).or_else(|| in_order(&l, rhs))
}

/// [`in_order`]'s solution with the legs solved apart (two chains of divisions side by side,
/// not one after the other), when the terms that tie them in nalgebra's order, products with
/// the zeros between the legs, only add signed zeros that change nothing: every right-hand
/// side entry of the legs non-zero, every y and x finite, and the right leg's backward dot
/// products of rows 1 and 0 non-zero. `None` otherwise (then [`in_order`] solves it).
#[inline(always)]
fn legs_apart(l: &[[[f64; 3]; 3]; 2], rhs: &Vec7) -> Option<Vec7> {
    if (1..7).any(|k| rhs[k] == 0.0) {
        return None;
    }
    let mut b = *rhs;
    b[0] /= 1.0;
    let mut ok = true;
    for i in 0..3 {
        for (leg, l) in l.iter().enumerate() {
            let r = rows(leg);
            let y = b[r[i]] / l[i][i];
            b[r[i]] = y;
            ok &= y.is_finite();
            for k in i + 1..3 {
                b[r[k]] += -y * l[k][i];
            }
        }
    }
    for i in (0..3).rev() {
        for leg in [1, 0] {
            let (r, l) = (rows(leg), &l[leg]);
            let mut dot = 0.0;
            for k in i + 1..3 {
                dot += l[k][i] * b[r[k]];
            }
            ok &= leg == 1 || i == 2 || dot != 0.0;
            b[r[i]] = (b[r[i]] - dot) / l[i][i];
            ok &= b[r[i]].is_finite();
        }
    }
    ok.then_some(b)
}

/// The solution in nalgebra's order over the 7×7, from the legs' factors `l`.
fn in_order(l: &[[[f64; 3]; 3]; 2], rhs: &Vec7) -> Option<Vec7> {
    let mut b = *rhs;
    // Forward: L y = b. The slider's y is 0 / 1; its column and the right leg's columns add
    // (−y)·0 to the rows below them.
    b[0] /= 1.0;
    for k in 1..7 {
        b[k] += -b[0] * 0.0;
    }
    for leg in 0..2 {
        let r = rows(leg);
        for i in 0..3 {
            let y = b[r[i]] / l[leg][i][i];
            b[r[i]] = y;
            for k in i + 1..3 {
                b[r[k]] += -y * l[leg][k][i];
            }
            if leg == 0 {
                for k in rows(1) {
                    b[k] += -y * 0.0;
                }
            }
        }
    }
    // Backward: Lᵀ x = y, the dot products from the row below the diagonal down.
    for leg in (0..2).rev() {
        let r = rows(leg);
        for i in (0..3).rev() {
            let mut dot = 0.0;
            for k in i + 1..3 {
                dot += l[leg][k][i] * b[r[k]];
            }
            if leg == 0 {
                for k in rows(1) {
                    dot += 0.0 * b[k];
                }
            }
            b[r[i]] = (b[r[i]] - dot) / l[leg][i][i];
        }
    }
    let mut dot = 0.0;
    for k in 1..7 {
        dot += 0.0 * b[k];
    }
    b[0] = (b[0] - dot) / 1.0;
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pinned step matrix with two random positive definite leg blocks, from a seed.
    fn pinned(seed: u64) -> (Mat, Vec7) {
        let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut a = Mat::zeros();
        a[(0, 0)] = 1.0;
        for leg in 0..2 {
            let r = rows(leg);
            let g: Vec<f64> = (0..9).map(|_| next()).collect();
            for i in 0..3 {
                for j in 0..3 {
                    let mut x: f64 = (0..3).map(|k| g[3 * i + k] * g[3 * j + k]).sum();
                    if i == j {
                        x += 0.05 + next().abs();
                    }
                    a[(r[i], r[j])] = x;
                }
            }
        }
        let mut rhs = Vec7::from_fn(|_, _| 100.0 * next());
        rhs[0] = 0.0;
        (a, rhs)
    }

    #[test]
    fn leg_by_leg_is_nalgebras_solution_bit_for_bit() {
        for seed in 0..20_000 {
            let (a, rhs) = pinned(seed);
            assert!(pinned_legs(&a, &rhs));
            let full = a.cholesky().map(|c| c.solve(&rhs)).unwrap();
            let legs = by_leg(&a, &rhs).unwrap();
            for k in 0..7 {
                assert_eq!(full[k].to_bits(), legs[k].to_bits(), "seed {seed}, row {k}");
            }
        }
    }

    #[test]
    fn signed_zeros_come_out_as_nalgebra_gives_them() {
        let (a, _) = pinned(7);
        for pattern in 0..(1u32 << 6) {
            let mut rhs = Vec7::zeros();
            for k in 0..6 {
                rhs[1 + k] = if pattern & (1 << k) != 0 { -0.0 } else { 0.0 };
            }
            let full = a.cholesky().map(|c| c.solve(&rhs)).unwrap();
            let legs = solve(&a, &rhs).unwrap();
            for k in 0..7 {
                assert_eq!(full[k].to_bits(), legs[k].to_bits(), "pattern {pattern}, row {k}");
            }
        }
    }

    /// Right-hand sides and blocks where the legs cannot be solved apart (a zero entry, a
    /// block whose dot products vanish, a solution that overflows) and where they can: every
    /// case nalgebra's solution bit for bit.
    #[test]
    fn the_legs_apart_or_in_order_are_nalgebras_solution_bit_for_bit() {
        for seed in 0..4_000 {
            let (mut a, mut rhs) = pinned(seed);
            match seed % 4 {
                0 => rhs[1 + (seed as usize / 4) % 6] = [0.0, -0.0][(seed as usize / 24) % 2],
                1 => {
                    for (i, j) in [(2, 1), (3, 1), (3, 2), (5, 4), (6, 4), (6, 5)] {
                        (a[(i, j)], a[(j, i)]) = (0.0, 0.0);
                    }
                }
                2 => {
                    rhs *= 1e305;
                    let r = rows((seed as usize / 4) % 2);
                    for &i in &r {
                        for &j in &r {
                            a[(i, j)] *= 1e-9;
                        }
                    }
                }
                _ => {}
            }
            let l = [factor(&a, 0).unwrap(), factor(&a, 1).unwrap()];
            assert_eq!(legs_apart(&l, &rhs).is_some(), seed % 4 == 3, "seed {seed}");
            let full = a.cholesky().map(|c| c.solve(&rhs));
            let legs = solve(&a, &rhs);
            // A NaN's sign and payload depend on the operand order the compiler picks, in
            // nalgebra's code as in this one: every NaN counts as the same.
            let bits =
                |x: Option<Vec7>| x.map(|x| x.map(|v| if v.is_nan() { 1 } else { v.to_bits() }));
            assert_eq!(bits(full), bits(legs), "seed {seed}");
        }
    }

    #[test]
    fn coupled_free_or_singular_matrices_are_nalgebras_cases() {
        let (mut a, rhs) = pinned(3);
        a[(5, 2)] = 1e-3;
        a[(2, 5)] = 1e-3;
        assert!(!pinned_legs(&a, &rhs), "a coupling entry: the 7x7 path");
        assert_eq!(solve(&a, &rhs), a.cholesky().map(|c| c.solve(&rhs)));
        let (mut a, rhs) = pinned(4);
        a[(0, 0)] = 2.0;
        assert!(!pinned_legs(&a, &rhs), "the slider free");
        let (mut a, rhs) = pinned(5);
        a[(6, 6)] = -1.0;
        assert!(pinned_legs(&a, &rhs));
        assert!(solve(&a, &rhs).is_none() && a.cholesky().is_none(), "not positive definite");
        let (mut a, rhs) = pinned(6);
        a[(3, 3)] = f64::NAN;
        assert!(!pinned_legs(&a, &rhs), "not finite: the 7x7 path");
    }
}
