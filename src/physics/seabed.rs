//! The elastic seabed at z = 0 (docs/model.md, "Line forces", 4; report eq. 21).
//!
//! A lumped mass below the seabed is pushed up with `kE·|z|`. Beyond the
//! report, and off by default: normal damping while penetrating, and Coulomb
//! friction smoothed by `tanh(v / v_s)` so the equations stay continuous.

use nalgebra::Vector2;

use crate::scenario;

/// How deep a lumped mass may sink into the seabed, as a fraction of the
/// water depth, before the seabed is taken as too soft to hold the line:
/// the run stops there and statics refuse an equilibrium beyond it.
pub const MAX_SINK_FRACTION: f64 = 0.1;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Seabed {
    /// N/m per lumped mass.
    pub stiffness: f64,
    /// N·s/m per lumped mass.
    pub damping: f64,
    /// Coulomb coefficient (–).
    pub friction: f64,
    /// Smoothing speed (m/s).
    pub friction_speed: f64,
}

impl From<&scenario::Seabed> for Seabed {
    fn from(s: &scenario::Seabed) -> Self {
        Seabed {
            stiffness: s.stiffness,
            damping: s.damping,
            friction: s.friction,
            friction_speed: s.friction_speed,
        }
    }
}

impl Seabed {
    /// Contact force on a lumped mass at height `z` (m) moving at `v` (m/s);
    /// zero when it is above the seabed.
    #[inline]
    pub fn force(&self, z: f64, v: Vector2<f64>) -> Vector2<f64> {
        if z >= 0.0 {
            return Vector2::zeros();
        }
        let mut normal = self.stiffness * (-z);
        if self.damping > 0.0 {
            // Damping only resists, it never pulls the node into the bed.
            normal = (normal - self.damping * v.y).max(0.0);
        }
        let tangential = if self.friction > 0.0 {
            -self.friction * normal * (v.x / self.friction_speed).tanh()
        } else {
            0.0
        };
        Vector2::new(tangential, normal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pushes_only_below_the_seabed_and_linearly() {
        let s = Seabed {
            stiffness: 2.0e5,
            damping: 0.0,
            friction: 0.0,
            friction_speed: 0.01,
        };
        assert_eq!(s.force(0.3, Vector2::zeros()), Vector2::zeros());
        assert_eq!(s.force(0.0, Vector2::zeros()), Vector2::zeros());
        let f = s.force(-0.01, Vector2::new(1.0, -1.0));
        assert!((f.y - 2.0e5 * 0.01).abs() < 1e-9);
        assert_eq!(f.x, 0.0);
    }

    #[test]
    fn friction_opposes_sliding_and_is_bounded_by_coulomb() {
        let s = Seabed {
            stiffness: 1.0e5,
            damping: 0.0,
            friction: 0.5,
            friction_speed: 0.01,
        };
        let f = s.force(-0.02, Vector2::new(2.0, 0.0));
        let normal = 1.0e5 * 0.02;
        assert!(f.x < 0.0 && f.x.abs() <= 0.5 * normal + 1e-9);
        assert!((f.x + 0.5 * normal).abs() < 1e-6 * normal);
    }
}
