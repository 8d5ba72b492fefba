//! The sine, cosine and exponential of many phases at once, for the sums
//! over an irregular sea's components ([`super::spectrum`]): each
//! component's phase in time at every right-hand side, and its phase along
//! x and depth factors at the centre of each cell the points enter
//! ([`super::sea_cells`]) (docs/model.md, "Waves and current").
//!
//! The library functions are called one value at a time. Here each array is reduced and summed by
//! polynomials without branches, in loops the compiler can vectorise:
//!
//! - `sin x`, `cos x`: `x = q π/2 + r` with `|r| ≤ π/4` (π/2 in three parts,
//!   Cody and Waite, each product exact for `|q| < 2²⁰`), then Taylor series
//!   to `r¹⁵` and `r¹⁶`, whose first omitted terms are below 7e-17 at
//!   `|r| = π/4`; the quadrant picks and signs the pair.
//! - `eˣ`: `x = n ln 2 + r` with `|r| ≤ ln 2 / 2`, the Taylor series to `r¹³`
//!   (first omitted term below 5e-18), scaled by `2ⁿ` through the exponent
//!   bits; 0 below −708 (where eˣ is below the smallest normal number).
//!
//! Arrays with a phase beyond [`REDUCIBLE`] (seas run for weeks) fall back
//! to the library's functions, and so does the page (see [`FAST`]).
//!
//! Natively each loop is also compiled for AVX2 (four values a vector
//! instead of two) and picked at run time where the processor has it
//! (`multiversion`). The operations are the same, in the same order, and
//! without fused multiply–adds, so the results are the same to the bit on
//! any x86-64.

use std::f64::consts::{FRAC_2_PI, LOG2_E};

use multiversion::multiversion;

/// The polynomials natively; the library's functions in the page, whose
/// module has no vector instructions for the polynomials' loops to use.
const FAST: bool = cfg!(not(target_arch = "wasm32"));

/// Largest |phase| (rad) reduced here: `|q| < 2²⁰` keeps `q · PIO2_1` exact.
pub const REDUCIBLE: f64 = 1.6e6;

/// `1.5 · 2⁵²`: adding it rounds a float below 2⁵¹ to an integer, which the
/// sum's low mantissa bits then hold.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

// π/2 = PIO2_1 + PIO2_2 + PIO2_3, the first two with 33 significant bits.
#[allow(clippy::excessive_precision)]
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
#[allow(clippy::excessive_precision)]
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
#[allow(clippy::excessive_precision)]
const PIO2_3: f64 = 2.022_266_248_711_166_455_80e-21;

/// ln 2 = LN2_HI + LN2_LO, the first with 32 significant bits.
#[allow(clippy::excessive_precision)]
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
#[allow(clippy::excessive_precision)]
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;

/// Below this, eˣ is taken as 0.
const EXP_UNDERFLOW: f64 = -708.0;

/// The Taylor coefficients `1/n!` for n = 0 ..= 16.
const INV_FACTORIAL: [f64; 17] = {
    let mut c = [1.0; 17];
    let mut n = 1;
    while n < 17 {
        c[n] = c[n - 1] / n as f64;
        n += 1;
    }
    c
};

/// `x` as the nearest integer `q` (a float) and `q` mod 4 (for |x| < 2⁵¹).
#[inline(always)]
fn nearest(x: f64) -> (f64, u64) {
    let shifted = x + ROUNDER;
    (shifted - ROUNDER, shifted.to_bits() & 3)
}

/// `(sin r, cos r)` for `|r| ≤ π/4`.
#[inline(always)]
fn sin_cos_reduced(r: f64) -> (f64, f64) {
    let z = r * r;
    let c = &INV_FACTORIAL;
    let sign = |j: usize| if j.is_multiple_of(2) { 1.0 } else { -1.0 };
    // sin r = r + r z Σ_{j=1..7} (−1)ʲ z^(j−1)/(2j+1)!,
    // cos r = 1 + z Σ_{j=1..8} (−1)ʲ z^(j−1)/(2j)!, by Horner's rule.
    let mut s = sign(7) * c[15];
    for j in (1..7).rev() {
        s = sign(j) * c[2 * j + 1] + z * s;
    }
    let mut k = sign(8) * c[16];
    for j in (1..8).rev() {
        k = sign(j) * c[2 * j] + z * k;
    }
    (r + r * z * s, 1.0 + z * k)
}

/// `(sin x, cos x)`, for `|x| <` [`REDUCIBLE`].
#[inline(always)]
fn sin_cos(x: f64) -> (f64, f64) {
    let (q, quadrant) = nearest(x * FRAC_2_PI);
    let r = ((x - q * PIO2_1) - q * PIO2_2) - q * PIO2_3;
    let (s, c) = sin_cos_reduced(r);
    let (s, c) = if quadrant & 1 == 1 { (c, s) } else { (s, c) };
    let sin_sign = (quadrant & 2) << 62;
    let cos_sign = ((quadrant + 1) & 2) << 62;
    (
        f64::from_bits(s.to_bits() ^ sin_sign),
        f64::from_bits(c.to_bits() ^ cos_sign),
    )
}

/// Replaces each phase in `sin` by its sine, writing its cosine into `cos`
/// (of the same length).
#[multiversion(targets("x86_64+avx+avx2"))]
pub fn sin_cos_in_place(sin: &mut [f64], cos: &mut [f64]) {
    debug_assert_eq!(sin.len(), cos.len());
    if FAST && sin.iter().all(|x| x.abs() < REDUCIBLE) {
        for (x, c) in sin.iter_mut().zip(cos.iter_mut()) {
            (*x, *c) = sin_cos(*x);
        }
    } else {
        for (x, c) in sin.iter_mut().zip(cos.iter_mut()) {
            (*x, *c) = x.sin_cos();
        }
    }
}

/// `eˣ`, for finite `x ≤ 709`.
#[inline(always)]
fn exp(x: f64) -> f64 {
    let shifted = x * LOG2_E + ROUNDER;
    let n = shifted - ROUNDER;
    let r = (x - n * LN2_HI) - n * LN2_LO;
    let c = &INV_FACTORIAL;
    let mut p = c[13];
    for i in (0..13).rev() {
        p = c[i] + r * p;
    }
    // 2ⁿ from its exponent bits: the low bits of `shifted` hold n, in
    // integer operations only (n ≥ −1021 above the underflow limit).
    let n_bits = shifted.to_bits().wrapping_sub(ROUNDER.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    if x < EXP_UNDERFLOW {
        0.0
    } else {
        p * scale
    }
}

/// Replaces each value in `x` (all finite and at most 709) by its exponential.
#[multiversion(targets("x86_64+avx+avx2"))]
pub fn exp_in_place(x: &mut [f64]) {
    for v in x.iter_mut() {
        *v = if FAST { exp(*v) } else { v.exp() };
    }
}

/// The accuracy the module doc claims, against the library's functions.
#[cfg(test)]
mod tests {
    use super::{exp_in_place, sin_cos_in_place, REDUCIBLE};

    /// Phases across the reducible range and beyond it, near every quadrant
    /// boundary, and tiny ones.
    fn phases() -> Vec<f64> {
        let mut x: Vec<f64> = (-4000..=4000).map(|i| i as f64 * 0.0137).collect();
        x.extend((0..200).map(|i| i as f64 * std::f64::consts::FRAC_PI_4 + 1e-12));
        x.extend((0..200).map(|i| 7000.0 * i as f64 + 0.3));
        x.extend([0.0, -0.0, 1e-300, -1e-20, 1.5e6, -1.59e6]);
        x
    }

    #[test]
    fn sine_and_cosine_agree_with_the_library() {
        let x = phases();
        let (mut s, mut c) = (x.clone(), vec![0.0; x.len()]);
        sin_cos_in_place(&mut s, &mut c);
        for (i, &v) in x.iter().enumerate() {
            // The library's own error grows with |x| through its reduction;
            // ours through r's rounding: both within a few ulps of |x|.
            let tol = 4e-16 * v.abs().max(1.0);
            assert!(
                (s[i] - v.sin()).abs() <= tol,
                "sin {v}: {} vs {}",
                s[i],
                v.sin()
            );
            assert!(
                (c[i] - v.cos()).abs() <= tol,
                "cos {v}: {} vs {}",
                c[i],
                v.cos()
            );
        }
        // Beyond the reducible range the library's functions are used.
        let (mut s, mut c) = (vec![0.5, 4.0 * REDUCIBLE], vec![0.0; 2]);
        sin_cos_in_place(&mut s, &mut c);
        assert_eq!((s[1], c[1]), (4.0 * REDUCIBLE).sin_cos());
    }

    #[test]
    fn exponential_agrees_with_the_library() {
        let mut x: Vec<f64> = (-7100..=7090).map(|i| i as f64 * 0.1).collect();
        x.extend([0.0, -1e-300, 1e-10, -707.9, -708.5, -1e5]);
        let mut e = x.clone();
        exp_in_place(&mut e);
        for (&v, &got) in x.iter().zip(&e) {
            let want = if v < -708.0 { 0.0 } else { v.exp() };
            assert!(
                (got - want).abs() <= 4e-16 * want,
                "exp {v}: {got} vs {want}"
            );
        }
    }
}
