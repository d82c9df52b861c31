//! Signal tools of the benchmark's indicators: RMS, stride events, gait-cycle normalization,
//! circular phase alignment and correlation. Pure functions on sampled series.

/// Bins of one normalized gait cycle.
pub const CYCLE_BINS: usize = 100;

/// Root mean square; NaN for an empty series.
pub fn rms(x: &[f64]) -> f64 {
    if x.is_empty() {
        return f64::NAN;
    }
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Arithmetic mean; NaN for an empty series.
pub fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

/// Largest |x|; 0 for an empty series (NaN values propagate).
pub fn peak_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m: f64, v| if v.is_nan() { f64::NAN } else { m.max(v.abs()) })
}

/// The linear interpolation of `x(t)` at `at` (clamped to the ends). `t` ascending, not empty.
pub fn interp(t: &[f64], x: &[f64], at: f64) -> f64 {
    let i = t.partition_point(|&s| s <= at);
    if i == 0 {
        return x[0];
    }
    if i >= t.len() {
        return x[t.len() - 1];
    }
    let (t0, t1) = (t[i - 1], t[i]);
    let w = if t1 > t0 { (at - t0) / (t1 - t0) } else { 0.0 };
    x[i - 1] + w * (x[i] - x[i - 1])
}

/// Stride events: the times `x` crosses `level` upward after having been below
/// `level - band` (the hysteresis keeps noise near the level from counting twice). The time
/// is interpolated between the samples around the crossing.
pub fn upward_crossings(t: &[f64], x: &[f64], level: f64, band: f64) -> Vec<f64> {
    let mut armed = false;
    let mut out = Vec::new();
    for i in 0..x.len() {
        if x[i] < level - band {
            armed = true;
        }
        if armed && i > 0 && x[i - 1] < level && x[i] >= level {
            let w = (level - x[i - 1]) / (x[i] - x[i - 1]);
            out.push(t[i - 1] + w * (t[i] - t[i - 1]));
            armed = false;
        }
    }
    out
}

/// The mean gait cycle of `x` over the strides between consecutive `events`:
/// [`CYCLE_BINS`] samples at equal fractions of each stride, averaged over the strides.
/// `None` without a whole stride.
pub fn mean_cycle(t: &[f64], x: &[f64], events: &[f64]) -> Option<Vec<f64>> {
    if events.len() < 2 || t.is_empty() {
        return None;
    }
    let mut sum = vec![0.0; CYCLE_BINS];
    for w in events.windows(2) {
        for (b, s) in sum.iter_mut().enumerate() {
            *s += interp(t, x, w[0] + (w[1] - w[0]) * b as f64 / CYCLE_BINS as f64);
        }
    }
    let n = (events.len() - 1) as f64;
    Some(sum.into_iter().map(|s| s / n).collect())
}

/// Per stride between consecutive events, the range (max − min) of `x` over it.
pub fn stride_ranges(t: &[f64], x: &[f64], events: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for w in events.windows(2) {
        let (a, b) = (t.partition_point(|&s| s < w[0]), t.partition_point(|&s| s < w[1]));
        let seg = &x[a..b.max(a)];
        if !seg.is_empty() {
            let (lo, hi) = seg
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
            out.push(hi - lo);
        }
    }
    out
}

/// The circular shift `s` (in bins, fractional) that brings `reference` shifted by `s`
/// ([`rotate`]) closest, in the sum of squares over every pair of curves, to `measured`: the
/// best whole bin, refined by a golden-section search over the bin on either side.
pub fn best_shift(measured: &[&[f64]], reference: &[&[f64]]) -> f64 {
    let n = measured.first().map_or(0, |m| m.len());
    let cost = |s: f64| -> f64 {
        let pairs = measured.iter().zip(reference);
        pairs.map(|(m, r)| (0..n).map(|b| (m[b] - at(r, b as f64 + s)).powi(2)).sum::<f64>()).sum()
    };
    let whole = (0..n).fold((0.0, f64::INFINITY), |(bs, bc), s| {
        let c = cost(s as f64);
        if c < bc {
            (s as f64, c)
        } else {
            (bs, bc)
        }
    });
    let (mut a, mut b) = (whole.0 - 1.0, whole.0 + 1.0);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..40 {
        let (x1, x2) = (b - g * (b - a), a + g * (b - a));
        if cost(x1) <= cost(x2) {
            b = x2;
        } else {
            a = x1;
        }
    }
    let s = 0.5 * (a + b);
    if cost(s) < whole.1 {
        s
    } else {
        whole.0
    }
}

/// A periodic curve of `x.len()` bins at fractional bin `u`: Catmull-Rom interpolation.
pub fn at(x: &[f64], u: f64) -> f64 {
    let n = x.len() as f64;
    let u = u.rem_euclid(n);
    let (i, f) = (u.floor(), u - u.floor());
    let p = |k: f64| x[((i + k).rem_euclid(n)) as usize % x.len()];
    let (p0, p1, p2, p3) = (p(-1.0), p(0.0), p(1.0), p(2.0));
    let (f2, f3) = (f * f, f * f * f);
    0.5 * (2.0 * p1
        + (p2 - p0) * f
        + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * f2
        + (3.0 * p1 - p0 - 3.0 * p2 + p3) * f3)
}

/// `x` shifted by `s` bins: `out[b] = x(b + s)`, interpolated by [`at`].
pub fn rotate(x: &[f64], s: f64) -> Vec<f64> {
    (0..x.len()).map(|b| at(x, b as f64 + s)).collect()
}

/// Pearson's correlation; 0 when either series is constant, to 1e-10 RMS (no shape to
/// correlate).
pub fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let (ma, mb) = (mean(a), mean(b));
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    let flat = 1e-20 * a.len() as f64;
    if va <= flat || vb <= flat {
        return 0.0;
    }
    cov / (va * vb).sqrt()
}

/// The symmetry index of a right and a left value, in %: 100·|r − l| / ((r + l) / 2); 0 is
/// symmetric, NaN when both are 0.
pub fn symmetry_index(r: f64, l: f64) -> f64 {
    100.0 * (r - l).abs() / (0.5 * (r + l))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine(f: f64, n: usize, dt: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
        let x = t.iter().map(|&t| (2.0 * PI * f * t).sin()).collect();
        (t, x)
    }

    #[test]
    fn crossings_find_each_period_once_despite_noise() {
        let (t, mut x) = sine(0.5, 2001, 0.005);
        // Chatter around the level at every crossing must not add events.
        for (i, v) in x.iter_mut().enumerate() {
            *v += 0.01 * if i % 2 == 0 { 1.0 } else { -1.0 };
        }
        let e = upward_crossings(&t, &x, 0.0, 0.1);
        // Upward zero crossings of sin at t = 2, 4, ... 10 (t = 0 is not preceded by a low).
        assert_eq!(e.len(), 5, "{e:?}");
        for (k, &te) in e.iter().enumerate() {
            assert!((te - 2.0 * (k + 1) as f64).abs() < 0.01, "{e:?}");
        }
    }

    #[test]
    fn the_mean_cycle_of_a_periodic_signal_is_its_period() {
        let (t, x) = sine(0.5, 2001, 0.005);
        let c = mean_cycle(&t, &x, &[2.0, 4.0, 6.0]).unwrap();
        for (b, v) in c.iter().enumerate() {
            let want = (2.0 * PI * b as f64 / CYCLE_BINS as f64).sin();
            assert!((v - want).abs() < 1e-3, "bin {b}: {v} vs {want}");
        }
        assert_eq!(mean_cycle(&t, &x, &[2.0]), None);
        let r = stride_ranges(&t, &x, &[2.0, 4.0, 6.0]);
        assert!(r.iter().all(|r| (r - 2.0).abs() < 1e-3), "{r:?}");
    }

    #[test]
    fn alignment_recovers_a_known_shift_and_correlation_its_sign() {
        let curve: Vec<f64> =
            (0..CYCLE_BINS).map(|b| (2.0 * PI * b as f64 / CYCLE_BINS as f64).cos()).collect();
        let shifted = rotate(&curve, 7.0);
        assert_eq!(best_shift(&[&shifted], &[&curve]), 7.0);
        // A shift between bins is found to a small fraction of a bin.
        let exact: Vec<f64> = (0..CYCLE_BINS)
            .map(|b| (2.0 * PI * (b as f64 + 3.3) / CYCLE_BINS as f64).cos())
            .collect();
        let s = best_shift(&[&exact], &[&curve]);
        assert!((s - 3.3).abs() < 1e-3, "{s}");
        assert!((correlation(&curve, &curve) - 1.0).abs() < 1e-12);
        let neg: Vec<f64> = curve.iter().map(|v| -2.0 * v + 3.0).collect();
        assert!((correlation(&curve, &neg) + 1.0).abs() < 1e-12);
        assert_eq!(correlation(&curve, &[1.0; CYCLE_BINS]), 0.0);
    }

    #[test]
    fn basic_statistics() {
        assert_eq!(rms(&[3.0, -4.0]), 12.5f64.sqrt());
        assert!(rms(&[]).is_nan());
        assert_eq!(peak_abs(&[1.0, -5.0, 2.0]), 5.0);
        assert!(peak_abs(&[1.0, f64::NAN]).is_nan());
        assert_eq!(interp(&[0.0, 1.0], &[0.0, 10.0], 0.25), 2.5);
        assert_eq!(interp(&[0.0, 1.0], &[0.0, 10.0], 5.0), 10.0);
        assert!((symmetry_index(1.1, 0.9) - 20.0).abs() < 1e-9);
    }
}
