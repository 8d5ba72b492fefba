//! One lumped-mass mooring line (docs/model.md, "Line forces", 1–7; report §3.1.2–3.4.2).
//!
//! Points `P0..P(n+1)`: P0 on the body, P1..Pn the lumped masses, P(n+1) the
//! far end. Segment `Sj` joins `P(j−1)` to `Pj`. [`LineModel::evaluate`] adds
//! every segment's and node's force into [`LineLoads`]: the forces on the
//! lumped masses, the force the line exerts on the body at P0 (including the
//! half of S1 that belongs to P0) and on the far end, and each mass block
//! `mk I + ½(AS_k + AS_(k+1))`.
//!
//! Beyond the report (docs/model.md, "Line forces"; issue #10, as MoorDyn does): a segment that crosses the
//! instantaneous surface carries its fluid loads (forces 3, 5, 6) in
//! proportion to its wetted fraction, its buoyancy shared between its ends
//! by the lever rule ([`buoyancy_shares`]); and a segment's axial force
//! (forces 1–2 together) is never compressive.

use nalgebra::{Matrix2, Vector2};

use super::fluid::{Kinematics, Sea};
use super::seabed::Seabed;
use crate::scenario;

/// A line's constant properties, derived once from the scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct LineModel {
    /// Number of lumped masses n.
    pub n: usize,
    /// Unstretched segment length l = L/(n+1) (m).
    pub seg_length: f64,
    /// Segment stiffness EA/l (N/m).
    pub seg_stiffness: f64,
    /// Structural damping coefficient cs (N·s/m).
    pub damping: f64,
    pub diameter: f64,
    /// Cross-section A0 (m²).
    pub area: f64,
    /// Mass per length μ (kg/m).
    pub mass_per_length: f64,
    pub cdn: f64,
    pub cdt: f64,
    pub can: f64,
    pub cat: f64,
    /// P0 in the body frame (m).
    pub attachment: Vector2<f64>,
    /// Far end: centre, amplitude, angular frequency, phase.
    pub anchor: Vector2<f64>,
    pub anchor_amplitude: Vector2<f64>,
    pub anchor_omega: f64,
    pub anchor_phase: f64,
    /// The segment Sj (1-based j) that has broken, if any: it carries no
    /// force, drag or added mass; its weight stays with its two ends.
    pub broken: Option<usize>,
    /// Width (m) over which the slack–taut and seabed-contact kinks are
    /// rounded (softplus). Always 0 — the model — except inside the static
    /// solver, whose homotopy starts rounded and ends at 0.
    pub kink_rounding: f64,
}

/// `max(x, 0)`, or its softplus rounding `ε ln(1 + e^(x/ε))` of width `ε > 0`.
#[inline]
pub fn ramp(x: f64, width: f64) -> f64 {
    if width > 0.0 {
        x.max(0.0) + width * (-(x.abs() / width)).exp().ln_1p()
    } else {
        x.max(0.0)
    }
}

/// The derivative of [`ramp`]: a step, or the logistic function of `x / width`.
#[inline]
pub fn ramp_slope(x: f64, width: f64) -> f64 {
    if width <= 0.0 {
        return if x > 0.0 { 1.0 } else { 0.0 };
    }
    let e = (-(x.abs() / width)).exp();
    if x >= 0.0 {
        1.0 / (1.0 + e)
    } else {
        e / (1.0 + e)
    }
}

impl LineModel {
    pub fn new(line: &scenario::Line) -> Self {
        let n = line.masses;
        let seg_length = line.length / (n as f64 + 1.0);
        LineModel {
            n,
            seg_length,
            seg_stiffness: line.axial_stiffness() / seg_length,
            damping: line.damping_coefficient(),
            diameter: line.diameter,
            area: line.area(),
            mass_per_length: line.mass_per_length,
            cdn: line.cdn,
            cdt: line.cdt,
            can: line.can,
            cat: line.cat,
            attachment: Vector2::new(line.attachment[0], line.attachment[1]),
            anchor: Vector2::new(line.anchor[0], line.anchor[1]),
            anchor_amplitude: Vector2::new(
                line.anchor_motion.amplitude[0],
                line.anchor_motion.amplitude[1],
            ),
            anchor_omega: std::f64::consts::TAU / line.anchor_motion.period,
            anchor_phase: line.anchor_motion.phase,
            broken: None,
            kink_rounding: 0.0,
        }
    }

    /// The same line discretised into `n` lumped masses: its length, EA,
    /// damping coefficient and everything else kept.
    pub fn with_masses(&self, n: usize) -> LineModel {
        let length = self.seg_length * (self.n as f64 + 1.0);
        let ea = self.seg_stiffness * self.seg_length;
        let seg_length = length / (n as f64 + 1.0);
        LineModel {
            n,
            seg_length,
            seg_stiffness: ea / seg_length,
            ..self.clone()
        }
    }

    /// Mass of one lumped mass, ½ μ (l + l) (kg).
    pub fn node_mass(&self) -> f64 {
        self.mass_per_length * self.seg_length
    }

    /// Angular frequency of the line's slowest axial mode, held at both
    /// ends: `ω1 = (π/L) √(EA/(μ + ρ A0 Cat))` (rad/s), `ρ` the water density.
    pub fn lowest_axial_frequency(&self, water_density: f64) -> f64 {
        let length = self.seg_length * (self.n + 1) as f64;
        let mass = self.mass_per_length + water_density * self.area * self.cat;
        std::f64::consts::PI / length * (self.seg_stiffness * self.seg_length / mass).sqrt()
    }

    /// Far-end position, velocity and acceleration at time `t`.
    pub fn far_end(&self, t: f64) -> (Vector2<f64>, Vector2<f64>, Vector2<f64>) {
        if self.anchor_amplitude == Vector2::zeros() {
            return (self.anchor, Vector2::zeros(), Vector2::zeros());
        }
        let ph = self.anchor_omega * t + self.anchor_phase;
        let (s, c) = ph.sin_cos();
        let a = self.anchor_amplitude;
        (
            self.anchor + a * s,
            a * (self.anchor_omega * c),
            a * (-self.anchor_omega * self.anchor_omega * s),
        )
    }

    /// The axial spring and structural damper of a segment from `a` to `b`
    /// (forces 1–2), linearised: `(S, D)` with `S = ∂F_a/∂b` and
    /// `D = ∂F_a/∂v_b`, where `F_a = N e` is the force on `a`, `e` the unit
    /// vector from `a` to `b` and `N = k (|b − a| − l) + c (v_b − v_a)·e`.
    /// By symmetry `∂F_a/∂a = −S` and `F_b = −F_a`. Zero when slack; the
    /// caller skips a broken segment.
    pub fn segment_jacobian(
        &self,
        a: Vector2<f64>,
        b: Vector2<f64>,
        va: Vector2<f64>,
        vb: Vector2<f64>,
    ) -> (Matrix2<f64>, Matrix2<f64>, Vector2<f64>) {
        let d = b - a;
        let len = d.norm();
        let excess = len - self.seg_length;
        let rounded = self.kink_rounding > 0.0;
        if len == 0.0 || (excess <= 0.0 && !rounded) {
            return (Matrix2::zeros(), Matrix2::zeros(), Vector2::zeros());
        }
        let e = d / len;
        let dv = vb - va;
        // The rounded kink of the static solver's homotopy: its slope is
        // the logistic function of excess / width.
        let slope = if rounded {
            ramp_slope(excess, self.kink_rounding)
        } else {
            1.0
        };
        let damping = if excess > 0.0 { self.damping } else { 0.0 };
        let axial = self.seg_stiffness * ramp(excess, self.kink_rounding) + damping * dv.dot(&e);
        // ∂e/∂b = (I − e eᵀ)/|b − a|.
        let transverse = (Matrix2::identity() - e * e.transpose()) / len;
        let along = e * e.transpose();
        let stiffness = along * (self.seg_stiffness * slope)
            + e * (transverse * dv).transpose() * damping
            + transverse * axial;
        (stiffness, along * damping, e * axial)
    }

    /// Adds every force of the line at time `t` into `loads`, from the
    /// positions and velocities of its points `P0..P(n+1)` (length n + 2).
    pub fn evaluate(
        &self,
        sea: &Sea,
        seabed: &Seabed,
        t: f64,
        pos: &[Vector2<f64>],
        vel: &[Vector2<f64>],
        loads: &mut LineLoads,
    ) {
        let n = self.n;
        debug_assert_eq!(pos.len(), n + 2);
        loads.reset(n);
        let rho = sea.density;
        let g = sea.gravity;
        let l = self.seg_length;
        let half_weight = 0.5 * self.mass_per_length * l * g;
        let buoyancy = rho * self.area * l * g;
        let seg_volume = self.area * l;

        // Fluid kinematics at each point (at the surface above it when it is
        // dry) and its depth below the surface.
        for (k, p) in pos.iter().enumerate() {
            let (kin, top) = sea.kinematics_clamped(p.x, p.y, t);
            loads.fluid[k] = kin;
            loads.submergence[k] = top - p.y;
        }

        for j in 1..=n + 1 {
            let (a, b) = (pos[j - 1], pos[j]);
            let (va, vb) = (vel[j - 1], vel[j]);
            let d = b - a;
            let len = d.norm();
            // A zero-length segment has no direction; it is slack unless l = 0,
            // which validation excludes.
            let tangent = if len > 0.0 {
                d / len
            } else {
                Vector2::new(0.0, -1.0)
            };
            let broken = self.broken == Some(j);
            let stretch = if broken {
                0.0
            } else {
                ramp(len - l, self.kink_rounding)
            };
            let tension = self.seg_stiffness * stretch;
            let damping = if len > l && !broken {
                self.damping * (vb - va).dot(&tangent)
            } else {
                0.0
            };
            // A line cannot be pushed: the damper only slows the spring's
            // release, it never turns the segment's force compressive.
            let axial = (tension + damping).max(0.0);
            if len <= l && !broken {
                loads.slack_segments += 1;
            }
            loads.tension[j - 1] = axial;
            if j == 1 {
                loads.top_tension = axial;
            }
            // Force 1–2: tension and structural damping pull the ends together.
            let mut on_a = tangent * axial;
            let mut on_b = -tangent * axial;

            // The segment's wetted fraction under the instantaneous surface:
            // every fluid load scales with it, so none jumps as a point
            // crosses the surface.
            let wet = wetted_fraction(loads.submergence[j - 1], loads.submergence[j]);

            // Force 5: Morison drag on the segment, half to each end.
            if wet > 0.0 && !broken {
                let mid = (a + b) * 0.5;
                let uf = sea.velocity_clamped(mid.x, mid.y, t);
                let vr = uf - (va + vb) * 0.5;
                let vt = tangent * vr.dot(&tangent);
                let vn = vr - vt;
                let drag = vt
                    * (0.5
                        * rho
                        * std::f64::consts::PI
                        * self.diameter
                        * len
                        * self.cdt
                        * vt.norm())
                    + vn * (0.5 * rho * self.diameter * len * self.cdn * vn.norm());
                on_a += drag * (0.5 * wet);
                on_b += drag * (0.5 * wet);

                // Force 6: added mass AS = ρA0 Z3 (Can n nᵀ + Cat t tᵀ), and the
                // fluid inertia ES aF with ES = ρ VS I + AS, half to each end.
                let normal = Vector2::new(-tangent.y, tangent.x);
                let ma = wet * rho * self.area * len;
                let added = normal * normal.transpose() * (ma * self.can)
                    + tangent * tangent.transpose() * (ma * self.cat);
                let inertia = Matrix2::identity() * (wet * rho * seg_volume) + added;
                on_a += inertia * loads.fluid[j - 1].acceleration * 0.5;
                on_b += inertia * loads.fluid[j].acceleration * 0.5;
                if j >= 2 {
                    loads.mass[j - 2] += added * 0.5;
                }
                if j <= n {
                    loads.mass[j - 1] += added * 0.5;
                }
            }

            // Force 3: half the segment's weight per end, and the buoyancy of
            // its wetted part shared by the lever rule.
            let (share_a, share_b) =
                buoyancy_shares(loads.submergence[j - 1], loads.submergence[j], wet);
            on_a.y += buoyancy * share_a - half_weight;
            on_b.y += buoyancy * share_b - half_weight;
            loads.force[j - 1] += on_a;
            loads.force[j] += on_b;
        }

        // Force 4: seabed contact on the lumped masses.
        let node_mass = self.node_mass();
        for k in 1..=n {
            if pos[k].y < 0.0 {
                loads.seabed_nodes += 1;
            }
            if pos[k].y < 0.0 || self.kink_rounding > 0.0 {
                loads.force[k] += seabed.force(-ramp(-pos[k].y, self.kink_rounding), vel[k]);
            }
            loads.mass[k - 1] += Matrix2::identity() * node_mass;
        }
    }
}

/// The fraction of a straight segment below the surface, from the depths
/// of its ends below it (negative above): linear between them, so that it
/// varies continuously with the ends' positions (as MoorDyn's).
pub fn wetted_fraction(depth_a: f64, depth_b: f64) -> f64 {
    match (depth_a >= 0.0, depth_b >= 0.0) {
        (true, true) => 1.0,
        (false, false) => 0.0,
        (true, false) => depth_a / (depth_a - depth_b),
        (false, true) => depth_b / (depth_b - depth_a),
    }
}

/// The shares of a segment's full buoyancy carried by its two ends: the
/// buoyancy of its wetted part, acting at that part's middle, split by the
/// lever rule (½ and ½ when it is wholly wet). Exactly the gradient of the
/// potential `−ρ g A l ∫ max(depth, 0) ds` along the segment, so buoyancy
/// stays conservative as the segment crosses the surface. `wet` is the
/// segment's [`wetted_fraction`].
pub fn buoyancy_shares(depth_a: f64, depth_b: f64, wet: f64) -> (f64, f64) {
    match (depth_a >= 0.0, depth_b >= 0.0) {
        (true, true) => (0.5, 0.5),
        (false, false) => (0.0, 0.0),
        (true, false) => (wet * (1.0 - wet / 2.0), wet * wet / 2.0),
        (false, true) => (wet * wet / 2.0, wet * (1.0 - wet / 2.0)),
    }
}

/// Everything a line evaluation produces, preallocated once per line.
#[derive(Clone, Debug, Default)]
pub struct LineLoads {
    /// Force on each point P0..P(n+1) (N). `force[0]` is the force the line
    /// exerts on the body at P0; `force[n+1]` the force it exerts on the far end.
    pub force: Vec<Vector2<f64>>,
    /// Mass block of each lumped mass P1..Pn (kg).
    pub mass: Vec<Matrix2<f64>>,
    /// Fluid kinematics at each point (at the surface above it when it is dry).
    pub fluid: Vec<Kinematics>,
    /// Depth of each point below the instantaneous surface (m; negative above it).
    pub submergence: Vec<f64>,
    /// Axial force in each segment S1..S(n+1), spring plus structural damping (N).
    pub tension: Vec<f64>,
    /// Axial force in S1 (N).
    pub top_tension: f64,
    pub slack_segments: usize,
    pub seabed_nodes: usize,
}

impl LineLoads {
    pub fn new(n: usize) -> Self {
        let mut l = LineLoads::default();
        l.reset(n);
        l
    }

    fn reset(&mut self, n: usize) {
        self.force.clear();
        self.force.resize(n + 2, Vector2::zeros());
        self.mass.clear();
        self.mass.resize(n, Matrix2::zeros());
        self.fluid.clear();
        self.fluid.resize(n + 2, Kinematics::default());
        self.submergence.clear();
        self.submergence.resize(n + 2, 0.0);
        self.tension.clear();
        self.tension.resize(n + 1, 0.0);
        self.top_tension = 0.0;
        self.slack_segments = 0;
        self.seabed_nodes = 0;
    }
}
