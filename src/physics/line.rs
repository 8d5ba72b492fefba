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

use super::fluid::{Kinematics, Sea, SeaMemo};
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
        let length = self.length();
        let ea = self.seg_stiffness * self.seg_length;
        let seg_length = length / (n as f64 + 1.0);
        LineModel {
            n,
            seg_length,
            seg_stiffness: ea / seg_length,
            ..self.clone()
        }
    }

    /// The unstretched length from anchor to fairlead (m).
    pub fn length(&self) -> f64 {
        self.seg_length * (self.n + 1) as f64
    }

    /// Weight in water per unit length, (μ − ρ A) g (N/m; negative for a
    /// buoyant line).
    pub fn weight_in_water(&self, water_density: f64, gravity: f64) -> f64 {
        (self.mass_per_length - water_density * self.area) * gravity
    }

    /// Mass of one lumped mass, ½ μ (l + l) (kg).
    pub fn node_mass(&self) -> f64 {
        self.mass_per_length * self.seg_length
    }

    /// Angular frequency of the line's slowest axial mode, held at both
    /// ends: `ω1 = (π/L) √(EA/(μ + ρ A0 Cat))` (rad/s), `ρ` the water density.
    pub fn lowest_axial_frequency(&self, water_density: f64) -> f64 {
        let length = self.length();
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
    /// positions and velocities of its points `P0..P(n+1)` (length n + 2),
    /// in `sea` evaluated through `memo`.
    pub fn evaluate(
        &self,
        (sea, memo): (&Sea, &mut SeaMemo),
        seabed: &Seabed,
        t: f64,
        pos: &[Vector2<f64>],
        vel: &[Vector2<f64>],
        loads: &mut LineLoads,
    ) {
        let n = self.n;
        debug_assert_eq!(pos.len(), n + 2);
        loads.reset(n);
        // Fluid kinematics at each point (at the surface above it when it is
        // dry) and its depth below the surface; in still water only the
        // depth, as the segments need no point's kinematics there (the
        // current's material acceleration vanishes).
        if sea.wave.is_none() {
            for (p, depth) in pos.iter().zip(&mut loads.submergence) {
                *depth = sea.depth - p.y;
            }
        } else {
            for ((p, fluid), depth) in pos.iter().zip(&mut loads.fluid).zip(&mut loads.submergence)
            {
                let (kin, top) = sea.kinematics_clamped(memo, p.x, p.y, t);
                *fluid = kin;
                *depth = top - p.y;
            }
        }
        let shared = SegmentConstants::new(self, sea);
        // Each point's force and mass block gather the halves of the
        // segments on either side: the later half is carried to the next.
        let (mut force_carry, mut mass_carry) = (Vector2::zeros(), Matrix2::zeros());
        let node_mass = Matrix2::identity() * self.node_mass();
        for j in 1..=n + 1 {
            let end = |k: usize| SegmentEnd {
                pos: pos[k],
                vel: vel[k],
                fluid: loads.fluid[k],
                depth: loads.submergence[k],
            };
            let ends = [end(j - 1), end(j)];
            let seg = self.segment_loads(&shared, (sea, memo), t, self.broken == Some(j), &ends);
            loads.slack_segments += seg.slack as usize;
            loads.tension[j - 1] = seg.axial;
            loads.force[j - 1] = force_carry + seg.on_a;
            force_carry = seg.on_b;
            if j >= 2 {
                loads.mass[j - 2] = mass_carry + seg.added * 0.5 + node_mass;
            }
            mass_carry = seg.added * 0.5;
        }
        loads.force[n + 1] = force_carry;
        loads.top_tension = loads.tension[0];

        // Force 4: seabed contact on the lumped masses.
        for (k, (p, v)) in pos.iter().zip(vel).enumerate().take(n + 1).skip(1) {
            if p.y < 0.0 {
                loads.seabed_nodes += 1;
            }
            if p.y < 0.0 || self.kink_rounding > 0.0 {
                loads.force[k] += seabed.force(-ramp(-p.y, self.kink_rounding), *v);
            }
        }
    }

    /// What the outputs record of the line at time `t`, without the forces
    /// on its masses: every segment's axial force, the slack segments, the
    /// masses on the seabed, and the whole force on each end (P0 and the far
    /// end) as [`LineModel::evaluate`] gives it. The masses' forces, their
    /// mass blocks and the fluid at them are left in `loads` as they were.
    pub fn evaluate_ends(
        &self,
        (sea, memo): (&Sea, &mut SeaMemo),
        t: f64,
        pos: &[Vector2<f64>],
        vel: &[Vector2<f64>],
        loads: &mut LineLoads,
    ) {
        let n = self.n;
        self.evaluate_axial(pos, vel, loads);
        let shared = SegmentConstants::new(self, sea);
        // The top segment's pull on P0, then the bottom one's on the far end
        // (one call site: segment_loads is inlined).
        for (j, top) in [(1, true), (n + 1, false)] {
            let ends = [j - 1, j].map(|k| {
                let (fluid, top) = sea.kinematics_clamped(memo, pos[k].x, pos[k].y, t);
                SegmentEnd {
                    pos: pos[k],
                    vel: vel[k],
                    fluid,
                    depth: top - pos[k].y,
                }
            });
            let seg = self.segment_loads(&shared, (sea, memo), t, self.broken == Some(j), &ends);
            if top {
                loads.force[0] = seg.on_a;
            } else {
                loads.force[n + 1] = seg.on_b;
            }
        }
    }

    /// Every segment's axial force, the slack segments and the masses on the
    /// seabed (what the run checks at every step's end), as
    /// [`LineModel::evaluate`] gives them; the rest of `loads` is left as
    /// it was.
    pub fn evaluate_axial(
        &self,
        pos: &[Vector2<f64>],
        vel: &[Vector2<f64>],
        loads: &mut LineLoads,
    ) {
        let n = self.n;
        debug_assert_eq!(pos.len(), n + 2);
        loads.reset(n);
        for j in 1..=n + 1 {
            let (axial, slack, _, _) = self.axial(
                [pos[j - 1], pos[j]],
                [vel[j - 1], vel[j]],
                self.broken == Some(j),
            );
            loads.tension[j - 1] = axial;
            loads.slack_segments += slack as usize;
        }
        loads.top_tension = loads.tension[0];
        loads.seabed_nodes = pos[1..=n].iter().filter(|p| p.y < 0.0).count();
    }

    /// A segment's axial force (forces 1–2, N) from the positions and
    /// velocities of its ends `a` and `b`, whether it is slack, its unit
    /// tangent from `a` to `b` and its length (m).
    fn axial(
        &self,
        [a, b]: [Vector2<f64>; 2],
        [va, vb]: [Vector2<f64>; 2],
        broken: bool,
    ) -> (f64, bool, Vector2<f64>, f64) {
        let l = self.seg_length;
        let d = b - a;
        let len = d.norm();
        // A zero-length segment has no direction; it is slack unless l = 0,
        // which validation excludes.
        let tangent = if len > 0.0 {
            d / len
        } else {
            Vector2::new(0.0, -1.0)
        };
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
        (axial, len <= l && !broken, tangent, len)
    }

    /// One segment's forces 1–3, 5 and 6 on its ends `a` and `b`, and its
    /// added mass (nothing but its weight when it has `broken`). Inlined:
    /// it is the body of [`LineModel::evaluate`]'s loop.
    #[inline(always)]
    fn segment_loads(
        &self,
        c: &SegmentConstants,
        (sea, memo): (&Sea, &mut SeaMemo),
        t: f64,
        broken: bool,
        [a, b]: &[SegmentEnd; 2],
    ) -> SegmentLoads {
        let (axial, slack, tangent, len) = self.axial([a.pos, b.pos], [a.vel, b.vel], broken);
        // Force 1–2: tension and structural damping pull the ends together.
        let mut on_a = tangent * axial;
        let mut on_b = -tangent * axial;
        let mut added = Matrix2::zeros();

        // The segment's wetted fraction under the instantaneous surface:
        // every fluid load scales with it, so none jumps as a point
        // crosses the surface.
        let wet = wetted_fraction(a.depth, b.depth);
        if wet > 0.0 && !broken {
            // Force 5: Morison drag on the segment, half to each end.
            let mid = (a.pos + b.pos) * 0.5;
            let uf = sea.velocity_clamped(memo, mid.x, mid.y, t);
            let vr = uf - (a.vel + b.vel) * 0.5;
            let vt = tangent * vr.dot(&tangent);
            let vn = vr - vt;
            let drag = vt * (c.tangential_drag * len * self.cdt * vt.norm())
                + vn * (c.normal_drag * len * self.cdn * vn.norm());
            on_a += drag * (0.5 * wet);
            on_b += drag * (0.5 * wet);

            // Force 6: added mass AS = ρA0 Z3 (Can n nᵀ + Cat t tᵀ), and the
            // fluid inertia ES aF with ES = ρ VS I + AS, half to each end
            // (nothing in a steady sea, whose material acceleration is zero).
            let normal = Vector2::new(-tangent.y, tangent.x);
            let ma = wet * c.rho * self.area * len;
            added = normal * normal.transpose() * (ma * self.can)
                + tangent * tangent.transpose() * (ma * self.cat);
            if !c.steady {
                let inertia = Matrix2::identity() * (wet * c.rho * c.seg_volume) + added;
                on_a += inertia * a.fluid.acceleration * 0.5;
                on_b += inertia * b.fluid.acceleration * 0.5;
            }
        }

        // Force 3: half the segment's weight per end, and the buoyancy of
        // its wetted part shared by the lever rule.
        let (share_a, share_b) = buoyancy_shares(a.depth, b.depth, wet);
        on_a.y += c.buoyancy * share_a - c.half_weight;
        on_b.y += c.buoyancy * share_b - c.half_weight;
        SegmentLoads {
            axial,
            slack,
            on_a,
            on_b,
            added,
        }
    }
}

/// What [`LineModel::evaluate`] knows of one end of a segment.
struct SegmentEnd {
    pos: Vector2<f64>,
    vel: Vector2<f64>,
    fluid: Kinematics,
    /// Depth below the instantaneous surface (m; negative above it).
    depth: f64,
}

/// A segment's loads: its axial force (N), whether it is slack, the forces
/// on its ends (N) and its added mass (kg), half to each end.
struct SegmentLoads {
    axial: f64,
    slack: bool,
    on_a: Vector2<f64>,
    on_b: Vector2<f64>,
    added: Matrix2<f64>,
}

/// The constants every segment of a line shares.
struct SegmentConstants {
    rho: f64,
    half_weight: f64,
    buoyancy: f64,
    seg_volume: f64,
    /// ½ ρ π d and ½ ρ d: the drag per length, per drag coefficient and
    /// squared speed, along and across the segment.
    tangential_drag: f64,
    normal_drag: f64,
    steady: bool,
}

impl SegmentConstants {
    fn new(line: &LineModel, sea: &Sea) -> Self {
        let (rho, g, l) = (sea.density, sea.gravity, line.seg_length);
        SegmentConstants {
            rho,
            half_weight: 0.5 * line.mass_per_length * l * g,
            buoyancy: rho * line.area * l * g,
            seg_volume: line.area * l,
            tangential_drag: 0.5 * rho * std::f64::consts::PI * line.diameter,
            normal_drag: 0.5 * rho * line.diameter,
            steady: sea.wave.is_none(),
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

    /// Sizes every vector for `n` masses and zeroes the counts; the
    /// vectors' values are [`LineModel::evaluate`]'s to overwrite.
    fn reset(&mut self, n: usize) {
        self.force.resize(n + 2, Vector2::zeros());
        self.mass.resize(n, Matrix2::zeros());
        self.fluid.resize(n + 2, Kinematics::default());
        self.submergence.resize(n + 2, 0.0);
        self.tension.resize(n + 1, 0.0);
        self.top_tension = 0.0;
        self.slack_segments = 0;
        self.seabed_nodes = 0;
    }
}
