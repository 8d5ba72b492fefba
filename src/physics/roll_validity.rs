//! Where the buoy's model stops holding as it rolls. Its loads are those
//! of the upright hull (the buoyancy at the draft, the wave's pressure over
//! the upright wetted hull) and the small-angle restoring couple
//! `−GM ρ g V sin θ`; a run that rolls further than these hold is told so
//! (docs/model.md, "Large roll").
//!
//! - The couple: a wall-sided hull's righting arm is
//!   `GZ = sin θ (GM + ½ BM tan²θ)` until the deck or base edge reaches
//!   the water; the small-angle couple is 10% short of it where
//!   `½ BM tan²θ = 0.1 GM`.
//! - The deck edge reaches the still-water line at `tan θ = freeboard / R`,
//!   the base's edge leaves it at `tan θ = draft / R`: beyond either, the
//!   wetted hull is no longer the upright one.

use super::body::BodyModel;

/// The share of the wall-sided arm the small-angle couple may miss.
pub const COUPLE_ERROR: f64 = 0.1;

/// The roll angles (rad) at which each part of the model stops holding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RollLimits {
    /// The small-angle couple [`COUPLE_ERROR`] short of the wall-sided
    /// one; None when the buoy has no positive metacentric height.
    pub couple: Option<f64>,
    /// The deck edge at the still-water line; None for a submerged buoy.
    pub deck: Option<f64>,
    /// The base's edge out of the water.
    pub base: f64,
}

impl RollLimits {
    /// The limits of `body` floating at `draft` (m).
    pub fn of(body: &BodyModel, draft: f64) -> RollLimits {
        let r = 0.5 * body.diameter;
        let gm = body.metacentric_height(draft);
        let bm = r * r / (4.0 * draft.max(1e-9));
        let freeboard = body.height - draft;
        RollLimits {
            couple: (gm > 0.0).then(|| (2.0 * COUPLE_ERROR * gm / bm).sqrt().atan()),
            deck: (freeboard > 0.0).then(|| (freeboard / r).atan()),
            base: (draft / r).atan(),
        }
    }

    /// What a roll of `theta` (rad) at time `t` (s) passes, in a sentence;
    /// None within every limit.
    pub fn warning(&self, theta: f64, t: f64) -> Option<String> {
        let deg = |a: f64| format!("{:.1}", a.to_degrees());
        let mut passed: Vec<(f64, String)> = [
            self.couple.map(|a| (a, format!("from {}° the small-angle restoring couple is 10% short of a wall-sided hull's", deg(a)))),
            self.deck.map(|a| (a, format!("at {}° the deck's edge reaches the still-water line", deg(a)))),
            Some((self.base, format!("at {}° the base's edge leaves the water", deg(self.base)))),
        ]
        .into_iter()
        .flatten()
        .filter(|(a, _)| theta.abs() > *a)
        .collect();
        passed.sort_by(|a, b| a.0.total_cmp(&b.0));
        let passed: Vec<String> = passed.into_iter().map(|(_, text)| text).collect();
        (!passed.is_empty()).then(|| {
            format!(
                "the buoy rolled to {}° at t = {t:.1} s, beyond where its model holds: {}",
                deg(theta.abs()),
                passed.join("; ")
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::preset;

    /// The slack-chain buoy (6 m × 4 m, G 2 m up, 4e4 kg: draft 1.381 m in
    /// 1025 kg/m³): BM = 9/(4·1.381) = 1.629 m, GM = 0.690 + 1.629 − 2 =
    /// 0.320 m; tan θ = √(0.2 · 0.320/1.629) = 0.198 (11.2°); deck at
    /// atan(2.619/3) = 41.1°, base at atan(1.381/3) = 24.7°.
    #[test]
    fn the_slack_chain_buoy_s_limits() {
        let s = preset("slack-chain").unwrap();
        let sim = crate::Simulation::new(&s).unwrap();
        let body = &sim.model().body;
        let draft = s.buoy.mass / (1025.0 * std::f64::consts::PI * 9.0);
        let l = RollLimits::of(body, draft);
        let gm = draft / 2.0 + 36.0 / (16.0 * draft) - 2.0;
        let bm = 9.0 / (4.0 * draft);
        assert!((l.couple.unwrap() - (0.2 * gm / bm).sqrt().atan()).abs() < 1e-12);
        assert!((l.deck.unwrap() - ((4.0 - draft) / 3.0).atan()).abs() < 1e-12);
        assert!((l.base - (draft / 3.0).atan()).abs() < 1e-12);
        assert!(l.warning(0.1, 5.0).is_none());
        let w = l.warning(-0.5, 12.34).unwrap();
        assert!(
            w.starts_with("the buoy rolled to 28.6° at t = 12.3 s"),
            "{w}"
        );
        assert!(
            w.contains("from 11.2° the small-angle") && w.contains("at 24.7° the base's edge"),
            "{w}"
        );
        assert!(!w.contains("deck"), "{w}");
    }

    /// The wall-sided arm against the small-angle one at the couple's
    /// limit: 10% apart, as the limit says.
    #[test]
    fn at_the_couple_s_limit_the_arms_differ_by_its_share() {
        let s = preset("slack-chain").unwrap();
        let sim = crate::Simulation::new(&s).unwrap();
        let body = &sim.model().body;
        let draft = 1.4;
        let a = RollLimits::of(body, draft).couple.unwrap();
        let gm = body.metacentric_height(draft);
        let bm = 9.0 / (4.0 * draft);
        let wall = a.sin() * (gm + 0.5 * bm * a.tan().powi(2));
        assert!((wall / (gm * a.sin()) - 1.0 - COUPLE_ERROR).abs() < 1e-12);
    }
}
