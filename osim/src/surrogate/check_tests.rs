//! [`PathSurrogate::check`] on surrogates as a damaged or hostile serialized form could give.

use super::*;

fn surrogate(n: usize, coef: usize) -> PathSurrogate {
    let axis = Axis { lo: -1.0, h: 0.1, n };
    PathSurrogate {
        coords: vec![3, 4, 5],
        axes: vec![axis; 3],
        fits: vec![Fit { dims: vec![0, 1, 2], coef: vec![0.0; coef] }],
        evaluations: 0,
    }
}

#[test]
fn a_whole_surrogate_passes() {
    assert_eq!(surrogate(4, 6 * 6 * 6).check(1, &[3, 4, 5]), Ok(()));
}

#[test]
fn grids_whose_size_overflows_are_refused_not_wrapped() {
    // (n + 2)³ wraps to 0 in usize arithmetic for n + 2 = 2^22 on 64 bits: an empty
    // coefficient list must not pass for it.
    let n = (1usize << (usize::BITS / 3 + 1)) - 2;
    let e = surrogate(n, 0).check(1, &[3, 4, 5]).unwrap_err();
    assert!(e.contains("path 0"), "{e}");
    let e = surrogate(usize::MAX, 0).check(1, &[3, 4, 5]).unwrap_err();
    assert!(e.contains("path 0"), "{e}");
}

#[test]
fn a_fit_of_the_wrong_size_or_other_coordinates_is_refused() {
    assert!(surrogate(4, 215).check(1, &[3, 4, 5]).is_err());
    assert!(surrogate(4, 216).check(1, &[3, 4, 6]).is_err());
    assert!(surrogate(4, 216).check(2, &[3, 4, 5]).is_err());
}
