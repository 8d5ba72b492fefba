//! The buoy's hydrodynamic coefficients: those the scenario gives, and an
//! estimate of each it leaves blank (docs/model.md, "Hydrodynamic
//! coefficients of the hull").
//!
//! A blank is the upright hull's radiation coefficient ([`super::radiation`])
//! at the sea's frequency: the regular wave's, the spectrum's peak, or in
//! still water the buoy's own heave frequency. The draft is the one the
//! buoy's weight gives on its own. The sway–heave added mass is zero by the
//! hull's symmetry; the sway–roll coupling has no place in the model and is
//! left out.

use nalgebra::Matrix2;

use super::fluid::{Sea, WaveTrain};
use super::radiation::{Cylinder, Radiation};
use crate::scenario::{Buoy, Scenario};

/// The coefficients the body model uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// `[A]`, inertial frame (kg).
    pub added_mass: Matrix2<f64>,
    /// About G (kg·m²).
    pub added_inertia: f64,
    /// Linear damping: sway (N·s/m), heave (N·s/m), roll (N·m·s/rad).
    pub sway_damping: f64,
    pub heave_damping: f64,
    pub roll_damping: f64,
}

/// The frequency the estimates are taken at, and why that one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frequency {
    /// rad/s.
    pub omega: f64,
    pub basis: &'static str,
}

/// The estimate of every coefficient, and how it was made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    pub frequency: Frequency,
    /// The draft the buoy's weight gives (m).
    pub draft: f64,
    pub radiation: Radiation,
    /// The series was cut short: the buoy is small for the depth.
    pub truncated: bool,
}

/// Still water: iterations of the heave frequency `√(ρ g A_w / (M + A₃₃(ω)))`.
const HEAVE_ITERATIONS: usize = 3;

/// The last estimate and what it was made for. An estimate takes tens of
/// milliseconds; whoever asks again for the same buoy in the same sea (the
/// page at every edit, a sweep at every case) keeps one of these and is
/// answered at once.
#[derive(Clone, Debug, Default)]
pub struct EstimateCache {
    last: Option<(Cylinder, f64, Frequency, Estimate)>,
}

impl EstimateCache {
    /// The estimate for a (validated) scenario's buoy in its sea, from the
    /// cache when it was made for this buoy at this frequency.
    pub fn estimate(&mut self, s: &Scenario, sea: &Sea) -> Estimate {
        let cylinder = cylinder(&s.buoy, sea);
        let frequency = match &sea.wave {
            Some(WaveTrain::Stokes(w)) => Frequency {
                omega: w.omega,
                basis: "the wave's frequency",
            },
            Some(WaveTrain::Irregular(_)) => Frequency {
                omega: std::f64::consts::TAU / s.waves.peak_period,
                basis: "the spectrum's peak frequency",
            },
            None => Frequency {
                omega: f64::NAN,
                basis: "the buoy's heave frequency in still water",
            },
        };
        let cached = self
            .last
            .as_ref()
            // By the bits: still water's frequency is NaN until solved.
            .filter(|(c, m, f, _)| {
                *c == cylinder
                    && *m == s.buoy.mass
                    && f.basis == frequency.basis
                    && f.omega.to_bits() == frequency.omega.to_bits()
            })
            .map(|(_, _, _, e)| *e);
        cached.unwrap_or_else(|| {
            let e = estimate(&s.buoy, cylinder, frequency);
            self.last = Some((cylinder, s.buoy.mass, frequency, e));
            e
        })
    }
}

fn cylinder(b: &Buoy, sea: &Sea) -> Cylinder {
    let radius = 0.5 * b.diameter;
    let area = std::f64::consts::PI * radius * radius;
    // The hull as it floats on its own, kept off the seabed.
    let draft = (b.mass / (sea.density * area))
        .min(b.height)
        .min(0.9 * sea.depth);
    Cylinder {
        radius,
        draft,
        gk: b.gk.unwrap_or(0.5 * b.height),
        depth: sea.depth,
        density: sea.density,
        gravity: sea.gravity,
    }
}

fn estimate(b: &Buoy, c: Cylinder, frequency: Frequency) -> Estimate {
    let omega = if frequency.omega.is_nan() {
        let stiffness = c.density * c.gravity * std::f64::consts::PI * c.radius * c.radius;
        let mut omega = (stiffness / b.mass).sqrt().min(c.highest_frequency());
        for _ in 0..HEAVE_ITERATIONS {
            omega = (stiffness / (b.mass + c.radiation(omega).added_mass_heave.max(0.0))).sqrt();
        }
        omega
    } else {
        frequency.omega
    };
    let omega = omega.min(c.highest_frequency());
    Estimate {
        frequency: Frequency { omega, ..frequency },
        draft: c.draft,
        radiation: c.radiation(omega),
        truncated: c.series(omega).2,
    }
}

/// The coefficients' field paths, in the order of [`Coefficients::values`].
pub const PATHS: [&str; 8] = [
    "buoy.added_mass[0][0]",
    "buoy.added_mass[0][1]",
    "buoy.added_mass[1][0]",
    "buoy.added_mass[1][1]",
    "buoy.added_inertia",
    "buoy.sway_damping",
    "buoy.heave_damping",
    "buoy.roll_damping",
];

/// The coefficients a buoy gives (`None`: blank), in the order of [`PATHS`].
fn given(b: &Buoy) -> [Option<f64>; 8] {
    let a = b.added_mass;
    [
        a[0][0],
        a[0][1],
        a[1][0],
        a[1][1],
        b.added_inertia,
        b.sway_damping,
        b.heave_damping,
        b.roll_damping,
    ]
}

impl Coefficients {
    /// The scenario's coefficients, blanks estimated (only if there are any).
    pub fn of(s: &Scenario, sea: &Sea, cache: &mut EstimateCache) -> Coefficients {
        let given = given(&s.buoy);
        let estimated = if given.iter().any(Option::is_none) {
            Coefficients::estimated(&cache.estimate(s, sea)).values()
        } else {
            [0.0; 8]
        };
        Coefficients::from_values(std::array::from_fn(|i| given[i].unwrap_or(estimated[i])))
    }

    /// The coefficients buoy `b` gives, if it gives every one.
    pub fn given(b: &Buoy) -> Option<Coefficients> {
        let given = given(b);
        given
            .iter()
            .all(Option::is_some)
            .then(|| Coefficients::from_values(given.map(|v| v.unwrap_or(0.0))))
    }

    /// The fields a scenario leaves blank and their estimates, by path.
    pub fn blanks(s: &Scenario, sea: &Sea, cache: &mut EstimateCache) -> Vec<(&'static str, f64)> {
        let given = given(&s.buoy);
        if given.iter().all(Option::is_some) {
            return Vec::new();
        }
        let estimated = Coefficients::estimated(&cache.estimate(s, sea)).values();
        (0..PATHS.len())
            .filter(|&i| given[i].is_none())
            .map(|i| (PATHS[i], estimated[i]))
            .collect()
    }

    /// The estimate's coefficients (none negative, as a series' error could
    /// make a small damping; none but finite).
    pub fn estimated(e: &Estimate) -> Coefficients {
        let r = &e.radiation;
        let v = |x: f64| if x.is_finite() { x.max(0.0) } else { 0.0 };
        Coefficients {
            added_mass: Matrix2::new(v(r.added_mass_sway), 0.0, 0.0, v(r.added_mass_heave)),
            added_inertia: v(r.added_inertia_roll),
            sway_damping: v(r.damping_sway),
            heave_damping: v(r.damping_heave),
            roll_damping: v(r.damping_roll),
        }
    }

    /// Every coefficient zero: the report's presets.
    pub fn zero() -> Coefficients {
        Coefficients::from_values([0.0; 8])
    }

    /// In the order of [`PATHS`].
    pub fn values(&self) -> [f64; 8] {
        let a = self.added_mass;
        [
            a[(0, 0)],
            a[(0, 1)],
            a[(1, 0)],
            a[(1, 1)],
            self.added_inertia,
            self.sway_damping,
            self.heave_damping,
            self.roll_damping,
        ]
    }

    fn from_values(v: [f64; 8]) -> Coefficients {
        Coefficients {
            added_mass: Matrix2::new(v[0], v[1], v[2], v[3]),
            added_inertia: v[4],
            sway_damping: v[5],
            heave_damping: v[6],
            roll_damping: v[7],
        }
    }
}

/// A warning when blank coefficients are estimated from a series cut short.
pub fn estimate_warning(s: &Scenario, sea: &Sea, cache: &mut EstimateCache) -> Option<String> {
    if Coefficients::blanks(s, sea, cache).is_empty() {
        return None;
    }
    let e = cache.estimate(s, sea);
    e.truncated.then(|| {
        format!(
            "the buoy's radius or draft is small for the depth (radius {} m, draft {:.3e} m, {} m of water): its blank hydrodynamic coefficients come from a series too short to resolve it and may be inaccurate; give them if you know them",
            0.5 * s.buoy.diameter, e.draft, s.environment.depth
        )
    })
}
