//! Stokes second-order regular waves (MODEL.md, "Waves and current").
//!
//! Elevation, particle velocity and the analytic derivatives of the velocity
//! field, from which [`crate::physics::fluid`] forms the material
//! acceleration. Heights are measured from the seabed (`z`, so the report's
//! `s = z' + dW` is simply `z`); the phase is `ψ = σ k x − ω t + φ` with
//! `σ = ±1` the direction of travel. The hyperbolic ratios are evaluated in a
//! form that cannot overflow in deep water.

/// Linear dispersion relation `ω² = g k tanh(k d)`: the wavenumber (rad/m)
/// for angular frequency `omega` (rad/s) in depth `depth` (m).
pub fn wavenumber(omega: f64, depth: f64, gravity: f64) -> f64 {
    // Newton on f(k) = g k tanh(k d) − ω², which is increasing and convex in
    // k, from a start above the root (the larger of the deep and shallow
    // water limits), so the iteration decreases monotonically onto it.
    let mut k = (omega * omega / gravity).max(omega / (gravity * depth).sqrt());
    for _ in 0..100 {
        let th = (k * depth).tanh();
        let f = gravity * k * th - omega * omega;
        let df = gravity * (th + k * depth * (1.0 - th * th));
        let step = f / df;
        k -= step;
        if step.abs() <= 1e-15 * k {
            break;
        }
    }
    k
}

/// Angular frequency (rad/s) of a wave of wavenumber `k` (rad/m).
pub fn angular_frequency(k: f64, depth: f64, gravity: f64) -> f64 {
    (gravity * k * (k * depth).tanh()).sqrt()
}

/// `cosh(a) / sinh(b)^p` (a ≥ 0, b > 0), without overflow for large arguments.
fn cosh_over_sinh_pow(a: f64, b: f64, p: i32) -> f64 {
    let a = a.abs();
    (a - f64::from(p) * b).exp() * 0.5 * (1.0 + (-2.0 * a).exp()) * 2f64.powi(p)
        / (-(-2.0 * b).exp_m1()).powi(p)
}

/// `sinh(a) / sinh(b)^p` (b > 0), without overflow for large arguments.
fn sinh_over_sinh_pow(a: f64, b: f64, p: i32) -> f64 {
    let sign = a.signum();
    let a = a.abs();
    sign * (a - f64::from(p) * b).exp() * 0.5 * (-(-2.0 * a).exp_m1()) * 2f64.powi(p)
        / (-(-2.0 * b).exp_m1()).powi(p)
}

/// Velocity of the wave and its partial derivatives at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WaveField {
    /// Horizontal and vertical particle velocity (m/s).
    pub u: f64,
    pub w: f64,
    /// ∂u/∂t, ∂u/∂x, ∂u/∂z (1/s², 1/s, 1/s)
    pub du_dt: f64,
    pub du_dx: f64,
    pub du_dz: f64,
    /// ∂w/∂t, ∂w/∂x, ∂w/∂z
    pub dw_dt: f64,
    pub dw_dx: f64,
    pub dw_dz: f64,
}

/// A regular Stokes second-order wave in water of constant depth.
#[derive(Clone, Debug, PartialEq)]
pub struct StokesWave {
    pub height: f64,
    pub omega: f64,
    pub k: f64,
    pub depth: f64,
    pub phase: f64,
    /// +1 travelling towards +x, −1 towards −x.
    pub direction: f64,
    /// Second-order elevation amplitude `k H²/16 · cosh kd (2 + cosh 2kd)/sinh³ kd`.
    eta2: f64,
}

impl StokesWave {
    /// A wave of height `height` (m) and angular frequency `omega` (rad/s).
    pub fn new(height: f64, omega: f64, depth: f64, gravity: f64, phase: f64, direction: f64) -> Self {
        let k = wavenumber(omega, depth, gravity);
        let kd = k * depth;
        // cosh(kd)(2 + cosh 2kd)/sinh³(kd) = coth(kd)·(2/sinh²kd + cosh 2kd/sinh²kd)
        let coth = cosh_over_sinh_pow(kd, kd, 1);
        let ratio = coth * (2.0 * cosh_over_sinh_pow(0.0, kd, 2) + cosh_over_sinh_pow(2.0 * kd, kd, 2));
        let eta2 = k * height * height / 16.0 * ratio;
        StokesWave { height, omega, k, depth, phase, direction, eta2 }
    }

    /// Wavelength (m).
    pub fn wavelength(&self) -> f64 {
        std::f64::consts::TAU / self.k
    }

    /// Period (s).
    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.omega
    }

    fn psi(&self, x: f64, t: f64) -> f64 {
        self.direction * self.k * x - self.omega * t + self.phase
    }

    /// Free-surface elevation above mean sea level (m).
    pub fn elevation(&self, x: f64, t: f64) -> f64 {
        let psi = self.psi(x, t);
        0.5 * self.height * psi.cos() + self.eta2 * (2.0 * psi).cos()
    }

    /// Velocity and its derivatives at height `z` above the seabed. The
    /// caller decides whether the point is in the water.
    pub fn field(&self, x: f64, z: f64, t: f64) -> WaveField {
        let (k, d, h, om) = (self.k, self.depth, self.height, self.omega);
        let s = z.max(0.0);
        let psi = self.psi(x, t);
        let (s1, c1) = psi.sin_cos();
        let (s2, c2) = (2.0 * psi).sin_cos();
        let a1 = 0.5 * h * om;
        let a2 = 3.0 / 16.0 * om * k * h * h;
        let ch1 = cosh_over_sinh_pow(k * s, k * d, 1);
        let sh1 = sinh_over_sinh_pow(k * s, k * d, 1);
        let ch2 = cosh_over_sinh_pow(2.0 * k * s, k * d, 4);
        let sh2 = sinh_over_sinh_pow(2.0 * k * s, k * d, 4);
        // U(ψ, s) and W(ψ, s) of a wave travelling towards +x.
        let big_u = a1 * ch1 * c1 + a2 * ch2 * c2;
        let big_w = a1 * sh1 * s1 + a2 * sh2 * s2;
        let du_dpsi = -a1 * ch1 * s1 - 2.0 * a2 * ch2 * s2;
        let du_ds = k * (a1 * sh1 * c1 + 2.0 * a2 * sh2 * c2);
        let dw_dpsi = a1 * sh1 * c1 + 2.0 * a2 * sh2 * c2;
        let dw_ds = k * (a1 * ch1 * s1 + 2.0 * a2 * ch2 * s2);
        let sig = self.direction;
        // Mirror for σ = −1: u → σU, ∂ψ/∂x = σk.
        WaveField {
            u: sig * big_u,
            w: big_w,
            du_dt: -sig * om * du_dpsi,
            du_dx: k * du_dpsi,
            du_dz: sig * du_ds,
            dw_dt: -om * dw_dpsi,
            dw_dx: sig * k * dw_dpsi,
            dw_dz: dw_ds,
        }
    }

    /// Steepness limit of Stokes second-order theory, `H/λ > 0.142 tanh(k d)`,
    /// and the Ursell number `H λ² / d³ > 26`: the reasons the wave lies
    /// outside the theory's validity, if any.
    pub fn validity_warnings(&self) -> Vec<String> {
        let lambda = self.wavelength();
        let mut out = Vec::new();
        let limit = 0.142 * (self.k * self.depth).tanh();
        let steep = self.height / lambda;
        if steep > limit {
            out.push(format!(
                "wave steepness H/λ = {steep:.4} exceeds the breaking limit 0.142·tanh(kd) = {limit:.4}: Stokes second-order theory does not hold"
            ));
        }
        let ursell = self.height * lambda * lambda / self.depth.powi(3);
        if ursell > 26.0 {
            out.push(format!(
                "Ursell number Hλ²/d³ = {ursell:.1} exceeds 26: the wave is too long for the depth (cnoidal regime), Stokes second-order theory does not hold"
            ));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hyperbolic_ratios_match_direct_evaluation() {
        for &(a, b) in &[(0.3f64, 0.5f64), (1.2, 2.0), (4.0, 4.0), (0.0, 1.0)] {
            let d1 = a.cosh() / f64::sinh(b);
            let d4 = a.sinh() / f64::sinh(b).powi(4);
            assert!((cosh_over_sinh_pow(a, b, 1) - d1).abs() < 1e-12 * d1.abs().max(1.0));
            assert!((sinh_over_sinh_pow(a, b, 4) - d4).abs() < 1e-12 * d4.abs().max(1.0));
        }
        // Deep water: no overflow, tends to exp(a - b).
        let r = cosh_over_sinh_pow(900.0, 1000.0, 1);
        assert!((r - (-100f64).exp()).abs() < 1e-50);
    }
}
