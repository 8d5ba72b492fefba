//! Every input of a simulation, as serde types (JSON, SI units).
//!
//! A [`Scenario`] is what the command line reads, the page edits and a share
//! link encodes. Every field has a default (so `{}` is a valid scenario: the
//! report's test problem), unknown fields are rejected, and
//! [`Scenario::validate_fields`] reports every problem of its numbers at
//! once with its field path ([`crate::check::validate`] adds what only the
//! model can say).
//! Every field's label, unit, range and relevance is in [`schema`], from
//! which validation, the page's forms and the README's table are made.

pub mod lessons;
pub mod line_types;
pub mod parse;
pub mod path;
mod presets;
pub mod schema;
pub mod share;
mod validate;

pub use presets::{preset, preset_names};
pub use validate::{number_text, Problem, Problems, MAX_WAVE_COMPONENTS};

use crate::physics::tension_strain::TensionStrain;
use serde::{Deserialize, Serialize};

/// The scenario format version this build reads and writes.
pub const FORMAT_VERSION: u32 = 1;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    /// Format version; must be [`FORMAT_VERSION`].
    pub version: u32,
    pub name: String,
    /// Free text: what the scenario shows and which assumptions it makes.
    pub notes: String,
    pub environment: Environment,
    pub waves: Waves,
    pub current: Current,
    pub buoy: Buoy,
    pub lines: Vec<Line>,
    pub solver: Solver,
}

impl Default for Scenario {
    fn default() -> Self {
        presets::report_test()
    }
}

impl Scenario {
    /// Parses JSON strictly (objects where the format has fields, errors
    /// named by field path) and checks its numbers; every problem is
    /// reported. What only the model can say (a wave that breaks, a
    /// current that blocks it) is [`crate::check::from_json`]'s.
    pub fn from_json_fields(text: &str) -> Result<Scenario, ScenarioError> {
        let scenario = parse::parse(text).map_err(ScenarioError::Parse)?;
        scenario.validate_fields().map_err(ScenarioError::Invalid)?;
        Ok(scenario)
    }

    /// The scenario as a file holds it: a typed line's or section's
    /// fields that are its type's left out ([`line_types::leave_out`]).
    pub fn to_json(&self) -> String {
        // Through a JSON value: one serialisation of the scenario's types in
        // the page's module, not one per output format.
        let mut value = serde_json::to_value(self).expect("a scenario always serialises");
        line_types::leave_out(&mut value);
        serde_json::to_string_pretty(&value).expect("a JSON value always serialises")
    }

    /// Every problem of the scenario's numbers (ranges, counts, what a
    /// run would record), or `Ok`; [`crate::check::validate`] adds what
    /// only the model can say.
    pub fn validate_fields(&self) -> Result<(), Problems> {
        validate::fields(self, true)
    }

    /// As [`Scenario::validate_fields`], for what records no run
    /// (statics, their curves, export): the limits on a run's recorded
    /// outputs left out.
    pub fn validate_fields_statics(&self) -> Result<(), Problems> {
        validate::fields(self, false)
    }

    /// Total number of lumped masses over all lines.
    pub fn total_masses(&self) -> usize {
        self.lines.iter().map(|l| l.masses).sum()
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("not a valid scenario file: {0}")]
    Parse(String),
    #[error("{0}")]
    Invalid(Problems),
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Environment {
    /// Acceleration of gravity (m/s²).
    pub gravity: f64,
    /// Water density (kg/m³).
    pub water_density: f64,
    /// Water depth: height of mean sea level above the seabed (m).
    pub depth: f64,
    pub seabed: Seabed,
}

impl Default for Environment {
    fn default() -> Self {
        Environment {
            gravity: 9.81,
            water_density: 1025.0,
            depth: 50.0,
            seabed: Seabed::default(),
        }
    }
}

/// The elastic seabed at z = 0 (docs/model.md, "Line forces", 4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Seabed {
    /// Normal stiffness kE per lumped mass (N/m).
    pub stiffness: f64,
    /// Normal damping while penetrating (N·s/m per mass); beyond the report, 0 = off.
    pub damping: f64,
    /// Coulomb friction coefficient (–); beyond the report, 0 = off.
    pub friction: f64,
    /// Sliding speed over which the friction is smoothed to its full value (m/s).
    pub friction_speed: f64,
}

impl Default for Seabed {
    fn default() -> Self {
        Seabed {
            stiffness: 1.0e5,
            damping: 0.0,
            friction: 0.0,
            friction_speed: 0.01,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum WaveKind {
    /// Still water.
    #[default]
    None,
    /// Regular Stokes second-order wave.
    Stokes2,
    /// Irregular sea from a JONSWAP spectrum (Hs, Tp, γ).
    Jonswap,
    /// Irregular sea from a Pierson–Moskowitz spectrum (Hs, Tp).
    #[serde(rename = "pierson-moskowitz")]
    PiersonMoskowitz,
}

impl WaveKind {
    /// An irregular sea, drawn from a spectrum.
    pub fn is_irregular(self) -> bool {
        matches!(self, WaveKind::Jonswap | WaveKind::PiersonMoskowitz)
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum Direction {
    /// Travelling towards +x.
    #[default]
    #[serde(rename = "+x")]
    PlusX,
    /// Travelling towards −x.
    #[serde(rename = "-x")]
    MinusX,
}

impl Direction {
    pub fn sign(self) -> f64 {
        match self {
            Direction::PlusX => 1.0,
            Direction::MinusX => -1.0,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Waves {
    pub kind: WaveKind,
    /// Crest-to-trough height H (m).
    pub height: f64,
    /// Period T (s); give this or `wavelength`.
    pub period: Option<f64>,
    /// Wavelength λ (m); give this or `period`.
    pub wavelength: Option<f64>,
    /// Phase φ of ψ = kx − ωt + φ (rad).
    pub phase: f64,
    pub direction: Direction,
    /// Time over which the wave grows smoothly from calm (s); 0: at full
    /// height from the start, as in the report.
    pub ramp_time: f64,
    /// Irregular seas: significant wave height Hs (m).
    pub significant_height: f64,
    /// Irregular seas: spectral peak period Tp (s).
    pub peak_period: f64,
    /// JONSWAP peak enhancement factor γ (1 to 10; 3.3 typical).
    pub gamma: f64,
    /// Irregular seas: seed of the random phases and frequencies; the same
    /// seed gives the same sea.
    pub seed: u64,
    /// Irregular seas: number of linear components.
    pub components: usize,
}

impl Default for Waves {
    fn default() -> Self {
        Waves {
            kind: WaveKind::None,
            height: 0.0,
            period: None,
            wavelength: None,
            phase: 0.0,
            direction: Direction::PlusX,
            ramp_time: 0.0,
            significant_height: 0.0,
            peak_period: 0.0,
            gamma: 3.3,
            seed: 1,
            components: 64,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum CurrentKind {
    #[default]
    Uniform,
    Profile,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Current {
    pub kind: CurrentKind,
    /// How the waves ride on it.
    pub interaction: WaveCurrent,
    /// Uniform current speed along +x (m/s), for kind "uniform".
    pub speed: f64,
    /// For kind "profile": points `{z, speed}` with z in m above the seabed,
    /// increasing; linear between points, constant beyond the ends.
    pub profile: Vec<CurrentPoint>,
}

impl Default for Current {
    fn default() -> Self {
        Current {
            kind: CurrentKind::Uniform,
            interaction: WaveCurrent::default(),
            speed: 0.0,
            profile: Vec::new(),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct CurrentPoint {
    /// Height above the seabed (m).
    pub z: f64,
    /// Current speed along +x (m/s).
    pub speed: f64,
}

/// Position and roll of the buoy's centre of mass G.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct Pose {
    /// Horizontal position of G (m).
    pub x: f64,
    /// Height of G above the seabed (m); `null`: where the buoy floats freely.
    pub z: Option<f64>,
    /// Roll θ, counter-clockwise from +x (rad).
    pub theta: f64,
}

/// How waves and current combine (docs/model.md, "Waves and current").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum WaveCurrent {
    /// The wave's period is measured at a fixed point; its wavenumber
    /// follows the Doppler-shifted dispersion relation ω − kU = √(gk tanh kd).
    #[default]
    Doppler,
    /// The report's: the still-water wavenumber, the current added.
    Superposed,
}

/// Which model gives the fluid's loads on the buoy (docs/model.md, "Wave
/// loads on the hull").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Hydrodynamics {
    /// The report's: every fluid force at the centre of the submerged
    /// draft, the buoyancy at the draft below the surface at G, the
    /// Froude–Krylov force as ρ Vs aF; no wave moment.
    Report,
    /// The wave's pressure integrated over the wetted hull (force and roll
    /// moment), [A] aF for diffraction, the sway drag by strips down the
    /// draft with its moment about G.
    #[default]
    Hull,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum MotionKind {
    /// Three degrees of freedom, moved by the forces.
    #[default]
    Free,
    /// G and θ follow `position + amplitude · sin(2π t / period + phase)`.
    Prescribed,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Motion {
    pub kind: MotionKind,
    /// Amplitudes of surge (m), heave (m) and roll (rad).
    pub amplitude: [f64; 3],
    /// Period of the prescribed motion (s).
    pub period: f64,
    /// Phase of the prescribed motion (rad).
    pub phase: f64,
}

impl Default for Motion {
    fn default() -> Self {
        Motion {
            kind: MotionKind::Free,
            amplitude: [0.0; 3],
            period: 10.0,
            phase: 0.0,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Buoy {
    /// Diameter D (m).
    pub diameter: f64,
    /// Height h (m).
    pub height: f64,
    /// Mass M0 (kg).
    pub mass: f64,
    /// Moment of inertia I3 about G, normal to the plane (kg·m²);
    /// `null`: a solid cylinder, M0 (D²/16 + h²/12).
    pub inertia: Option<f64>,
    /// Height GK of G above the base K (m); `null`: h/2.
    pub gk: Option<f64>,
    /// Metacentric height GM (m); `null`: computed from the draft, KB + BM − KG.
    pub metacentric_height: Option<f64>,
    /// Drag coefficients in sway (x) and heave (z) (–).
    pub drag_sway: f64,
    pub drag_heave: f64,
    /// Added mass matrix [A] in the inertial frame (kg), rows `[[Axx, Axz], [Azx, Azz]]`.
    /// Each of these coefficients, `null`: estimated from the hull's radiation
    /// at the sea's frequency ([`crate::physics::coefficients`]).
    pub added_mass: [[Option<f64>; 2]; 2],
    /// Added rotational inertia about G (kg·m²).
    pub added_inertia: Option<f64>,
    /// Linear sway damping (N·s/m).
    pub sway_damping: Option<f64>,
    /// Linear heave damping ch (N·s/m).
    pub heave_damping: Option<f64>,
    /// Linear roll damping cr (N·m·s/rad).
    pub roll_damping: Option<f64>,
    /// The sway–roll added mass: the roll moment about G per unit sway
    /// acceleration, and the sway force per unit roll acceleration (kg·m,
    /// roll positive as θ). `null`: estimated in the hull model, none in
    /// the report's.
    pub sway_roll_added_mass: Option<f64>,
    /// The sway–roll wave damping, both ways (N·s), as the added mass.
    pub sway_roll_damping: Option<f64>,
    /// The model of the fluid's loads on the hull.
    pub hydrodynamics: Hydrodynamics,
    /// Nominal pose: the static solver's first guess, the start with
    /// `solver.start = "position"`, and the centre of a prescribed motion.
    pub position: Pose,
    pub motion: Motion,
}

impl Buoy {
    /// Every hydrodynamic coefficient given as zero: the report's presets.
    pub fn without_added_mass_or_damping(self) -> Buoy {
        Buoy {
            added_mass: [[Some(0.0); 2]; 2],
            added_inertia: Some(0.0),
            sway_damping: Some(0.0),
            heave_damping: Some(0.0),
            roll_damping: Some(0.0),
            sway_roll_added_mass: Some(0.0),
            sway_roll_damping: Some(0.0),
            ..self
        }
    }
}

impl Default for Buoy {
    fn default() -> Self {
        Buoy {
            diameter: 12.0,
            height: 6.0,
            mass: 3.0e5,
            inertia: None,
            gk: None,
            metacentric_height: None,
            drag_sway: 1.5,
            drag_heave: 1.0,
            added_mass: [[None; 2]; 2],
            added_inertia: None,
            sway_damping: None,
            heave_damping: None,
            roll_damping: None,
            sway_roll_added_mass: None,
            sway_roll_damping: None,
            hydrodynamics: Hydrodynamics::default(),
            position: Pose::default(),
            motion: Motion::default(),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum DampingKind {
    /// `value` is the coefficient cs of every segment (N·s/m).
    #[default]
    Coefficient,
    /// `value` is a ratio ζ of the segment's critical damping: cs = ζ √(EA μ)
    /// (the convention of MoorDyn's negative BA).
    Ratio,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct StructuralDamping {
    pub kind: DampingKind,
    pub value: f64,
}

/// A sinusoidal motion of a line's far end: `amplitude · sin(2π t / period + phase)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EndMotion {
    /// Horizontal and vertical amplitude (m); zero: a fixed anchor.
    pub amplitude: [f64; 2],
    pub period: f64,
    pub phase: f64,
}

impl Default for EndMotion {
    fn default() -> Self {
        EndMotion {
            amplitude: [0.0; 2],
            period: 10.0,
            phase: 0.0,
        }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Line {
    pub name: String,
    /// Attachment point P0 in the body frame, (p1, p2) from G (m).
    pub attachment: [f64; 2],
    /// Far end (anchor) position (x, z) (m).
    pub anchor: [f64; 2],
    pub anchor_motion: EndMotion,
    /// Unstretched length (m).
    pub length: f64,
    /// Diameter d (m).
    pub diameter: f64,
    /// Mass per unit length μ (kg/m).
    pub mass_per_length: f64,
    /// Young's modulus E (Pa).
    pub modulus: f64,
    /// Number of lumped masses n (the line has n + 1 segments).
    pub masses: usize,
    /// The first section's line type ([`line_types::MATERIALS`]), which
    /// fills the material fields a file leaves out
    /// ([`line_types::fill_in`]). None: the fields as given.
    pub line_type: Option<String>,
    /// The nominal diameter the line type is ordered by (m).
    pub nominal_diameter: Option<f64>,
    pub damping: StructuralDamping,
    /// Normal and tangential drag coefficients (–).
    pub cdn: f64,
    pub cdt: f64,
    /// Normal and tangential added-mass coefficients (–).
    pub can: f64,
    pub cat: f64,
    /// The first section's tension–strain table, from (0, 0): the rope's
    /// nonlinear elasticity in place of `E π d²/4`. None: linear.
    pub tension_strain: Option<Vec<StrainPoint>>,
    /// Minimum breaking load (N): the line breaks where a segment's axial
    /// force first exceeds it. None: unbreakable.
    pub breaking_load: Option<f64>,
    /// The line breaks at its top segment at this time (s). None: never.
    pub break_time: Option<f64>,
    /// Sections above the first, in order up to the fairlead: a composite
    /// line. The line's own length, diameter, mass, modulus, masses,
    /// damping and coefficients are its first section's, from the anchor.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub sections: Vec<Section>,
    /// Clump weights and floats on the line.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<PointBody>,
}

/// A section of a composite line above its first: its own length,
/// material, discretisation and coefficients (report §3.1: every segment
/// its own properties). The joint below it is a lumped mass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Section {
    /// Unstretched length (m).
    pub length: f64,
    /// Diameter d (m).
    pub diameter: f64,
    /// Mass per unit length μ (kg/m).
    pub mass_per_length: f64,
    /// Young's modulus E (Pa).
    pub modulus: f64,
    /// Lumped masses inside the section (it has masses + 1 segments).
    pub masses: usize,
    /// Line type and nominal diameter (m), as [`Line::line_type`].
    pub line_type: Option<String>,
    pub nominal_diameter: Option<f64>,
    pub damping: StructuralDamping,
    pub cdn: f64,
    pub cdt: f64,
    pub can: f64,
    pub cat: f64,
    /// Tension–strain table, as [`Line::tension_strain`]. None: linear.
    pub tension_strain: Option<Vec<StrainPoint>>,
}

/// A point of a rope's tension–strain table (MoorDyn's EA curve).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrainPoint {
    /// Strain ε = (stretched − unstretched)/unstretched (–).
    pub strain: f64,
    /// Axial tension at that strain (N).
    pub tension: f64,
}

/// The report's line's material, as [`Line::default`].
impl Default for Section {
    fn default() -> Self {
        Line::default().first_section()
    }
}

impl Section {
    /// Cross-section area A0 = π d²/4 (m²).
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }

    /// Axial stiffness EA (N): `E π d²/4`, or the steepest slope of its
    /// tension–strain table.
    pub fn axial_stiffness(&self) -> f64 {
        match self.tension_curve() {
            Some(curve) => curve.stiffest(),
            None => self.area() * self.modulus,
        }
    }

    /// Its tension–strain curve, if its table is given and valid.
    pub fn tension_curve(&self) -> Option<TensionStrain> {
        let points: Vec<(f64, f64)> = self
            .tension_strain
            .as_ref()?
            .iter()
            .map(|p| (p.strain, p.tension))
            .collect();
        TensionStrain::new(&points)
    }

    /// Structural damping coefficient cs of one segment (N·s/m).
    pub fn damping_coefficient(&self) -> f64 {
        match self.damping.kind {
            DampingKind::Coefficient => self.damping.value,
            DampingKind::Ratio => {
                self.damping.value * (self.axial_stiffness() * self.mass_per_length).sqrt()
            }
        }
    }
}

/// A clump weight or a float on a line, at the lumped mass nearest its arc
/// length (MoorDyn's point properties).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct PointBody {
    pub name: String,
    /// Unstretched arc length from the anchor (m).
    pub at: f64,
    /// Mass (kg).
    pub mass: f64,
    /// Displaced volume when wholly submerged (m³).
    pub volume: f64,
    /// Drag coefficient times frontal area (m²).
    pub cda: f64,
    /// Added-mass coefficient on ρV (–).
    pub ca: f64,
}

impl PointBody {
    /// Its buoyancy less its weight wholly submerged (N; negative for a
    /// clump weight), in water of density `rho` under gravity `g`.
    pub fn submerged_lift(&self, rho: f64, g: f64) -> f64 {
        (rho * self.volume - self.mass) * g
    }
}

/// The report's line (§5), with the drag and damping the presets assume.
impl Default for Line {
    fn default() -> Self {
        Line {
            name: String::new(),
            attachment: [0.0, 0.0],
            anchor: [0.0, 0.0],
            anchor_motion: EndMotion::default(),
            length: 60.0,
            diameter: 0.1,
            mass_per_length: 150.0,
            modulus: 1.0e10,
            masses: 10,
            line_type: None,
            nominal_diameter: None,
            damping: StructuralDamping {
                kind: DampingKind::Ratio,
                value: 0.8,
            },
            cdn: 1.2,
            cdt: 0.008,
            can: 1.0,
            cat: 0.0,
            tension_strain: None,
            breaking_load: None,
            break_time: None,
            sections: Vec::new(),
            points: Vec::new(),
        }
    }
}

impl Line {
    /// Cross-section area A0 = π d²/4 (m²).
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.diameter * self.diameter / 4.0
    }

    /// Axial stiffness EA (N) of its first section
    /// ([`Section::axial_stiffness`]).
    pub fn axial_stiffness(&self) -> f64 {
        self.first_section().axial_stiffness()
    }

    /// Structural damping coefficient cs of one segment of its first
    /// section (N·s/m).
    pub fn damping_coefficient(&self) -> f64 {
        self.first_section().damping_coefficient()
    }

    /// The line of `sections` from the anchor up (the first its own
    /// properties, the rest `sections`); everything else is `self`'s.
    pub fn with_sections(self, sections: &[Section]) -> Line {
        let (first, rest) = sections.split_first().expect("a line has a section");
        Line {
            length: first.length,
            diameter: first.diameter,
            mass_per_length: first.mass_per_length,
            modulus: first.modulus,
            masses: first.masses,
            line_type: first.line_type.clone(),
            nominal_diameter: first.nominal_diameter,
            damping: first.damping,
            cdn: first.cdn,
            cdt: first.cdt,
            can: first.can,
            cat: first.cat,
            tension_strain: first.tension_strain.clone(),
            sections: rest.to_vec(),
            ..self
        }
    }

    /// Its first section, from the anchor: the line's own properties.
    pub fn first_section(&self) -> Section {
        Section {
            length: self.length,
            diameter: self.diameter,
            mass_per_length: self.mass_per_length,
            modulus: self.modulus,
            masses: self.masses,
            line_type: self.line_type.clone(),
            nominal_diameter: self.nominal_diameter,
            damping: self.damping,
            cdn: self.cdn,
            cdt: self.cdt,
            can: self.can,
            cat: self.cat,
            tension_strain: self.tension_strain.clone(),
        }
    }

    /// Every section from the anchor up: the first, then `sections`.
    pub fn all_sections(&self) -> impl Iterator<Item = Section> + '_ {
        std::iter::once(self.first_section()).chain(self.sections.iter().cloned())
    }

    /// Unstretched length from anchor to fairlead, every section (m).
    pub fn total_length(&self) -> f64 {
        self.length + self.sections.iter().map(|s| s.length).sum::<f64>()
    }

    /// Lumped masses in all: each section's and one at each joint.
    pub fn total_masses(&self) -> usize {
        self.masses + self.sections.iter().map(|s| s.masses + 1).sum::<usize>()
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum IntegratorKind {
    /// Dormand–Prince, handing over to Rosenbrock–W while every line is
    /// taut and clear of the seabed and its steps come out at least 3×
    /// longer ([`crate::solve::Automatic`]).
    #[default]
    Auto,
    /// Adaptive Dormand–Prince 5(4), as MATLAB's ode45.
    Dopri5,
    /// Linearly implicit Rosenbrock–W ROS34PW2 (order 3(2)) on the
    /// structured Jacobian: the step follows accuracy, not the stiff axial
    /// modes. Experimental: snap loads of slack–taut lines come out low.
    Rosenbrock,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum StartKind {
    /// From the static equilibrium of buoy and lines.
    #[default]
    Equilibrium,
    /// From the equilibrium with the buoy displaced by `offset` (lines in
    /// equilibrium with the displaced buoy), then released.
    Offset,
    /// From `buoy.position`, lines in equilibrium with the buoy held there.
    Position,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Solver {
    /// Simulated time (s).
    pub duration: f64,
    /// Interval between recorded outputs (s).
    pub output_interval: f64,
    pub integrator: IntegratorKind,
    /// Relative and absolute error tolerances of the adaptive step.
    pub rtol: f64,
    pub atol: f64,
    /// Relative error tolerance of every segment's axial force in a
    /// Dormand–Prince step, on |N| plus the line's weight in water
    /// (`solve::rosenbrock::axial_error`).
    pub tension_rtol: f64,
    /// Largest step (s).
    pub max_step: f64,
    pub start: StartKind,
    /// Offset (dx m, dz m, dθ rad) for `start = "offset"`.
    pub offset: [f64; 3],
}

impl Default for Solver {
    fn default() -> Self {
        Solver {
            duration: 300.0,
            output_interval: 0.1,
            integrator: IntegratorKind::Auto,
            rtol: 1e-6,
            atol: 1e-6,
            // At rtol = atol = 1e-6 it changes no preset's steps by more
            // than 0.3% (measured); a loose rtol no longer lets a stiff
            // chain's tension run away.
            tension_rtol: 1e-3,
            max_step: 0.5,
            start: StartKind::Equilibrium,
            offset: [0.0; 3],
        }
    }
}
