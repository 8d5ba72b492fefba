//! A rope's nonlinear tension–strain curve (docs/model.md, "Line forces",
//! force 1; MoorDyn's EA table): the axial tension as a piecewise-linear
//! function of the strain `ε = (|b − a| − l)/l`, as synthetic ropes are
//! characterised.
//!
//! The table starts at `(0, 0)` and rises strictly: a slack rope carries
//! nothing, and every strain has one tension. Past its last point the curve
//! goes on at its last interval's slope. MoorDyn holds the last tension
//! there instead, which would let a rope stretch without end at a constant
//! pull; a run that goes past the table is told so
//! (`Results::past_table`, `Simulation::table_warning`).

/// Strains (–) and tensions (N) at the table's points, both strictly
/// increasing from `(0, 0)`.
#[derive(Clone, Debug, PartialEq)]
pub struct TensionStrain {
    strain: Vec<f64>,
    tension: Vec<f64>,
}

impl TensionStrain {
    /// The curve through `points` (strain, tension). The scenario's
    /// validation has checked them (`scenario::validate`); a table not
    /// rising from `(0, 0)` is refused here too.
    pub fn new(points: &[(f64, f64)]) -> Option<Self> {
        let rises = points
            .windows(2)
            .all(|w| w[1].0 > w[0].0 && w[1].1 > w[0].1);
        if points.len() < 2 || points[0] != (0.0, 0.0) || !rises {
            return None;
        }
        Some(TensionStrain {
            strain: points.iter().map(|p| p.0).collect(),
            tension: points.iter().map(|p| p.1).collect(),
        })
    }

    /// The tension (N) at strain `e ≥ 0` and its slope dT/dε (N).
    #[inline]
    pub fn at(&self, e: f64) -> (f64, f64) {
        let n = self.strain.len();
        // The interval [i − 1, i] holding e; the last one past the table.
        let i = self.strain[1..n - 1].partition_point(|&s| s < e) + 1;
        let (e0, e1) = (self.strain[i - 1], self.strain[i]);
        let (t0, t1) = (self.tension[i - 1], self.tension[i]);
        let slope = (t1 - t0) / (e1 - e0);
        (t0 + slope * (e - e0), slope)
    }

    /// The steepest slope dT/dε of the table (N): the stiffest the rope
    /// gets, which bounds its axial wave speed.
    pub fn stiffest(&self) -> f64 {
        self.strain
            .windows(2)
            .zip(self.tension.windows(2))
            .map(|(e, t)| (t[1] - t[0]) / (e[1] - e[0]))
            .fold(0.0, f64::max)
    }

    /// The table's last point (strain, tension): beyond it the curve is
    /// extrapolated.
    pub fn last(&self) -> (f64, f64) {
        (*self.strain.last().unwrap(), *self.tension.last().unwrap())
    }

    /// The strain energy per unstretched length stored up to strain `e`,
    /// `∫₀^e T dε` (N).
    pub fn energy(&self, e: f64) -> f64 {
        let mut sum = 0.0;
        for i in 1..self.strain.len() {
            let (e0, e1) = (self.strain[i - 1], self.strain[i]);
            let last = i == self.strain.len() - 1;
            let top = if last { e } else { e.min(e1) };
            if top <= e0 {
                break;
            }
            let (t0, _) = self.at(e0);
            let (t1, _) = self.at(top);
            sum += 0.5 * (t0 + t1) * (top - e0);
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rope() -> TensionStrain {
        TensionStrain::new(&[(0.0, 0.0), (0.01, 1.0e6), (0.03, 5.0e6)]).unwrap()
    }

    #[test]
    fn interpolates_between_points_and_extrapolates_the_last_slope() {
        let c = rope();
        let near = |(t, k): (f64, f64), (tw, kw): (f64, f64)| {
            assert!(
                (t - tw).abs() <= 1e-9 * tw.max(1.0) && (k - kw).abs() <= 1e-9 * kw,
                "{t} {k}"
            );
        };
        near(c.at(0.0), (0.0, 1.0e8));
        near(c.at(0.005), (0.5e6, 1.0e8));
        near(c.at(0.02), (3.0e6, 2.0e8));
        near(c.at(0.04), (7.0e6, 2.0e8));
        assert!((c.stiffest() - 2.0e8).abs() < 1e-3);
        assert_eq!(c.last(), (0.03, 5.0e6));
    }

    #[test]
    fn energy_is_the_area_under_the_curve() {
        let c = rope();
        // ½·1e6·0.01 + ½(1e6 + 5e6)·0.02 + ½(5e6 + 7e6)·0.01.
        let want = 5.0e3 + 6.0e4 + 6.0e4;
        assert!((c.energy(0.04) - want).abs() < 1e-6 * want);
        // Its derivative is the tension.
        let h = 1e-7;
        let de = (c.energy(0.02 + h) - c.energy(0.02 - h)) / (2.0 * h);
        assert!((de - c.at(0.02).0).abs() < 1e-3 * c.at(0.02).0);
    }

    #[test]
    fn refuses_a_table_not_rising_from_zero() {
        assert!(TensionStrain::new(&[(0.0, 0.0)]).is_none());
        assert!(TensionStrain::new(&[(0.0, 1.0), (0.1, 2.0)]).is_none());
        assert!(TensionStrain::new(&[(0.0, 0.0), (0.1, 2.0), (0.1, 3.0)]).is_none());
        assert!(TensionStrain::new(&[(0.0, 0.0), (0.1, 2.0), (0.2, 2.0)]).is_none());
    }
}
