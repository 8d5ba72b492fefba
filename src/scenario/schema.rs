//! The one description of every scenario field: its path, label, meaning,
//! unit, range, options and when it matters. Validation reads its ranges
//! from here, the page builds its forms from it (through the bindings),
//! the README's scenario table is generated from it (a test compares), and
//! a sweep may vary exactly its numeric fields. Defaults are not repeated
//! here: they are the scenario types' own `Default`s.

use serde::Serialize;
use serde_json::Value;

use super::line_types::{LINE_TYPE_OPTIONS, NOMINAL_DIAMETERS};
use super::path::{FieldPath, Key};
use super::validate::{
    MAX_BUOY_MASS, MAX_DURATION, MAX_SEED, MAX_WAVE_COMPONENTS, MIN_BODY_INERTIA, MIN_TENSION_RTOL,
};
use super::validate::{MAX_LINES, MAX_MASSES_PER_LINE, MAX_TOTAL_MASSES};
use super::FORMAT_VERSION;

/// What a blank hydrodynamic coefficient means.
const ESTIMATED: &str = "estimated: the upright hull's radiation in potential flow at the sea's frequency (docs/model.md)";

/// What a blank sway–roll coefficient means: the report's model has none.
const COUPLING: &str = "estimated in the hull model (the upright hull's radiation, docs/model.md); 0 in the report's model";

/// Where a blank coefficient comes from, for the README's table.
const BLANK: &str = "null: estimated from the hull's radiation (docs/model.md); the report's presets (and so `{}`) give 0; a buoy object without this field leaves it null";

/// Where a field sits in the forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Group {
    Scenario,
    Environment,
    Waves,
    Current,
    Buoy,
    /// The buoy's fluid loads: the model and its coefficients.
    Hydrodynamics,
    /// A column of the lines' table (paths `lines[*]…`).
    Line,
    /// A column of a line's table of sections (`lines[*].sections[*]…`).
    Section,
    /// A column of a line's table of clump weights and floats
    /// (`lines[*].points[*]…`).
    Point,
    Solver,
}

/// A lower or upper limit of a number.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Limit {
    /// No limit but finiteness.
    None,
    /// The value may equal it (≥ or ≤).
    At(f64),
    /// The value must be strictly beyond it (> or <).
    Beyond(f64),
    /// Up to the value of another field (≤ it).
    Field(&'static str),
}

/// What a field holds.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    Number {
        min: Limit,
        max: Limit,
    },
    /// A whole number from `min` to `max`.
    Integer {
        min: u64,
        max: u64,
    },
    /// One of the options: (value, what it means).
    Choice {
        options: &'static [(&'static str, &'static str)],
    },
    Text,
    /// The current profile's points.
    Profile,
    /// A rope's tension–strain table: points `{"strain", "tension"}`.
    #[serde(rename = "tension_strain")]
    TensionStrain,
}

/// When a field matters (and is validated, and shown in the form).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum When {
    Always,
    /// When the choice field `field` is one of `values`.
    Choice {
        field: &'static str,
        values: &'static [&'static str],
    },
    /// For a line whose far end moves (a non-zero amplitude).
    AnchorMoves,
}

/// One field of the scenario format.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Field {
    /// Path in the scenario JSON; `lines[*]` for a field of every line.
    pub path: &'static str,
    pub group: Group,
    /// Short label for a form, without the unit.
    pub label: &'static str,
    /// What it is, for the README and the form's tooltip.
    pub meaning: &'static str,
    /// SI unit; "" for a pure number.
    pub unit: &'static str,
    pub kind: Kind,
    /// For a field that may be null: what null means.
    pub null: Option<&'static str>,
    pub when: When,
    /// A limit beyond the range, checked by validation's own code.
    pub note: Option<&'static str>,
    /// Read from files but not in the page's forms (which fill it their
    /// own way).
    #[serde(skip)]
    pub file_only: bool,
}

const fn num(min: Limit, max: Limit) -> Kind {
    Kind::Number { min, max }
}
const fn closed(min: f64, max: f64) -> Kind {
    num(Limit::At(min), Limit::At(max))
}
const fn positive(max: f64) -> Kind {
    num(Limit::Beyond(0.0), Limit::At(max))
}
const FINITE: Kind = num(Limit::None, Limit::None);
const TENSION_STRAIN: &str = "a synthetic rope's nonlinear elasticity: points {\"strain\", \"tension\"}, linear between, the last interval's slope beyond (a run past the table is warned); EA is then its steepest slope, for the damping ratio and the step bounds, and E is unused";
const LINE_TYPE: &str = "the first section's material by name (src/scenario/line_types.rs): the fields a file leaves out are the type's at nominal_diameter";
const LINEAR: &str = "linear, EA = E π d²/4";
const TABLE_LIMITS: &str =
    "2 to 100 points from 0:0, strain (at most 1) and tension (at most 1e10 N) both rising";

const fn field(
    path: &'static str,
    group: Group,
    label: &'static str,
    unit: &'static str,
    kind: Kind,
    meaning: &'static str,
) -> Field {
    Field {
        path,
        group,
        label,
        meaning,
        unit,
        kind,
        null: None,
        when: When::Always,
        note: None,
        file_only: false,
    }
}

impl Field {
    const fn null(mut self, means: &'static str) -> Field {
        self.null = Some(means);
        self
    }
    const fn when(mut self, when: When) -> Field {
        self.when = when;
        self
    }
    const fn note(mut self, note: &'static str) -> Field {
        self.note = Some(note);
        self
    }
    const fn file_only(mut self) -> Field {
        self.file_only = true;
        self
    }
}

const REGULAR: When = When::Choice {
    field: "waves.kind",
    values: &["stokes2"],
};
const IRREGULAR: When = When::Choice {
    field: "waves.kind",
    values: &["jonswap", "pierson-moskowitz"],
};
const ANY_WAVES: When = When::Choice {
    field: "waves.kind",
    values: &["stokes2", "jonswap", "pierson-moskowitz"],
};
const PRESCRIBED: When = When::Choice {
    field: "buoy.motion.kind",
    values: &["prescribed"],
};
const OFFSET: When = When::Choice {
    field: "solver.start",
    values: &["offset"],
};

use Group::*;

/// Every field of the scenario format, in the order of the forms.
#[rustfmt::skip]
pub const FIELDS: &[Field] = &[
    field("version", Scenario, "Format version", "", Kind::Integer { min: FORMAT_VERSION as u64, max: FORMAT_VERSION as u64 }, "format version this build reads and writes"),
    field("name", Scenario, "Name", "", Kind::Text, "label of the scenario"),
    field("notes", Scenario, "Notes", "", Kind::Text, "what the scenario shows and which assumptions it makes"),
    field("environment.gravity", Environment, "Gravity", "m/s²", closed(0.1, 100.0), "acceleration of gravity g"),
    field("environment.water_density", Environment, "Water density", "kg/m³", closed(1.0, 2000.0), "water density ρ"),
    field("environment.depth", Environment, "Water depth", "m", closed(0.5, 10_000.0), "water depth dW: mean sea level above the seabed"),
    field("environment.seabed.stiffness", Environment, "Seabed stiffness per mass", "N/m", positive(1e12), "seabed stiffness kE per lumped mass"),
    field("environment.seabed.damping", Environment, "Seabed damping", "N·s/m", closed(0.0, 1e9), "seabed normal damping per mass while penetrating (beyond the report; 0: off)"),
    field("environment.seabed.friction", Environment, "Seabed friction coefficient", "", closed(0.0, 10.0), "Coulomb friction coefficient (beyond the report; 0: off)"),
    field("environment.seabed.friction_speed", Environment, "Friction smoothing speed", "m/s", closed(1e-6, 10.0), "sliding speed v_s over which friction is smoothed, tanh(v/v_s)"),
    field("waves.kind", Waves, "Waves", "", Kind::Choice { options: &[("none", "none (still water)"), ("stokes2", "regular Stokes 2nd order"), ("jonswap", "irregular: JONSWAP spectrum"), ("pierson-moskowitz", "irregular: Pierson–Moskowitz spectrum")] }, "the sea state"),
    field("waves.height", Waves, "Wave height H", "m", positive(100.0), "crest-to-trough height H").when(REGULAR).note("at most the breaking height 0.142·tanh(kd)·λ (Miche)"),
    field("waves.period", Waves, "Period T", "s", closed(0.5, 100.0), "period T").null("given by the wavelength").when(REGULAR).note("give the period or the wavelength, not both"),
    field("waves.wavelength", Waves, "Wavelength λ", "m", closed(0.5, 10_000.0), "wavelength λ").null("given by the period").when(REGULAR),
    field("waves.phase", Waves, "Phase φ", "rad", FINITE, "phase φ of ψ = kx − ωt + φ").when(REGULAR),
    field("waves.direction", Waves, "Direction", "", Kind::Choice { options: &[("+x", "towards +x"), ("-x", "towards −x")] }, "direction of travel").when(ANY_WAVES),
    field("waves.ramp_time", Waves, "Ramp-in time", "s", closed(0.0, MAX_DURATION), "the waves grow smoothly from calm over this time (beyond the report; 0: full height at once)").when(ANY_WAVES),
    field("waves.significant_height", Waves, "Significant height Hs", "m", positive(50.0), "irregular: significant wave height Hs").when(IRREGULAR),
    field("waves.peak_period", Waves, "Peak period Tp", "s", closed(1.0, 40.0), "irregular: spectral peak period Tp").when(IRREGULAR),
    field("waves.gamma", Waves, "Peak factor γ", "", closed(1.0, 10.0), "JONSWAP peak enhancement γ (1: Pierson–Moskowitz)").when(When::Choice { field: "waves.kind", values: &["jonswap"] }),
    field("waves.seed", Waves, "Random seed", "", Kind::Integer { min: 0, max: MAX_SEED }, "irregular: seed of the random frequencies and phases (same seed, same sea; at most 2^53 − 1, exact in a web page)").when(IRREGULAR),
    field("waves.components", Waves, "Components", "", Kind::Integer { min: 1, max: MAX_WAVE_COMPONENTS as u64 }, "irregular: number of linear components").when(IRREGULAR),
    field("current.kind", Current, "Current", "", Kind::Choice { options: &[("uniform", "uniform"), ("profile", "profile over depth")] }, "the current"),
    field("current.interaction", Current, "Waves on the current", "", Kind::Choice { options: &[("doppler", "Doppler-shifted"), ("superposed", "superposed (the report's)")] }, "how waves and current combine: the wave's period measured at a fixed point and its wavenumber Doppler-shifted by the current, or the report's superposition with the still-water wavenumber").when(ANY_WAVES).note("the report's presets use \"superposed\"; a current object without this field gets \"doppler\""),
    field("current.speed", Current, "Current speed (+x)", "m/s", closed(-10.0, 10.0), "uniform current along +x").when(When::Choice { field: "current.kind", values: &["uniform"] }),
    field("current.profile", Current, "Profile z:speed; …", "m, m/s", Kind::Profile, "points {\"z\", \"speed\"}, z above the seabed increasing; linear between, constant beyond").when(When::Choice { field: "current.kind", values: &["profile"] }).note("at least one point, heights increasing, speeds −10 – 10 m/s"),
    field("buoy.diameter", Buoy, "Diameter D", "m", closed(0.01, 1000.0), "diameter D"),
    field("buoy.height", Buoy, "Height h", "m", closed(0.01, 1000.0), "height h"),
    field("buoy.mass", Buoy, "Mass M0", "kg", closed(MIN_BODY_INERTIA, MAX_BUOY_MASS), "mass M0").note("a free buoy under solver.integrator auto or dopri5 heaves no faster than a 1 ms period, 2π√((M0 + Azz)/ρgA)"),
    field("buoy.inertia", Buoy, "Inertia I3", "kg·m²", closed(MIN_BODY_INERTIA, 1e15), "moment of inertia I3 about G").null("solid cylinder, M0(D²/16 + h²/12)"),
    field("buoy.gk", Buoy, "GK, G above the base", "m", num(Limit::At(0.0), Limit::Field("buoy.height")), "height GK of G above the base").null("h/2"),
    field("buoy.metacentric_height", Buoy, "Metacentric height GM", "m", closed(-1000.0, 1000.0), "metacentric height GM").null("from the draft, KB + BM − KG"),
    field("buoy.hydrodynamics", Hydrodynamics, "Hydrodynamics", "", Kind::Choice { options: &[("hull", "wave pressure on the hull"), ("report", "the report's (all at the centre)")] }, "fluid loads on the buoy: the wave's pressure over the wetted hull and its diffraction, with their roll moment, or the report's model with every force at the centre of the draft").note("the report's presets (and so `{}`) use \"report\"; a buoy object without this field gets \"hull\""),
    field("buoy.drag_sway", Hydrodynamics, "Drag coefficient, sway", "", closed(0.0, 100.0), "drag coefficient in sway"),
    field("buoy.drag_heave", Hydrodynamics, "Drag coefficient, heave", "", closed(0.0, 100.0), "drag coefficient in heave"),
    field("buoy.added_mass[0][0]", Hydrodynamics, "Added mass Axx", "kg", closed(-1e10, 1e10), "added mass [A], inertial frame: xx (sway)").null(ESTIMATED).note(BLANK),
    field("buoy.added_mass[0][1]", Hydrodynamics, "Added mass Axz", "kg", closed(-1e10, 1e10), "added mass [A]: xz").null("0, by the hull's symmetry").note("[A] symmetric; M0·I + [A] positive definite"),
    field("buoy.added_mass[1][0]", Hydrodynamics, "Added mass Azx", "kg", closed(-1e10, 1e10), "added mass [A]: zx (= xz)").null("0, by the hull's symmetry"),
    field("buoy.added_mass[1][1]", Hydrodynamics, "Added mass Azz", "kg", closed(-1e10, 1e10), "added mass [A]: zz (heave)").null(ESTIMATED).note(BLANK),
    field("buoy.added_inertia", Hydrodynamics, "Added rotational inertia", "kg·m²", closed(0.0, 1e15), "added rotational inertia about G (roll)").null(ESTIMATED).note(BLANK),
    field("buoy.sway_damping", Hydrodynamics, "Sway damping", "N·s/m", closed(0.0, 1e10), "linear sway damping (beyond the report)").null(ESTIMATED).note(BLANK),
    field("buoy.heave_damping", Hydrodynamics, "Heave damping ch", "N·s/m", closed(0.0, 1e10), "linear heave damping ch").null(ESTIMATED).note(BLANK),
    field("buoy.roll_damping", Hydrodynamics, "Roll damping cr", "N·m·s/rad", closed(0.0, 1e12), "linear roll damping cr").null(ESTIMATED).note(BLANK),
    field("buoy.sway_roll_added_mass", Hydrodynamics, "Sway–roll added mass", "kg·m", closed(-1e12, 1e12), "sway–roll added mass: the roll moment about G per unit sway acceleration, and the sway force per unit roll acceleration").null(COUPLING).note("null: estimated in the hull model, 0 in the report's model; (M0 + Axx)(I3 + added inertia) must exceed its square"),
    field("buoy.sway_roll_damping", Hydrodynamics, "Sway–roll damping", "N·s", closed(-1e12, 1e12), "sway–roll wave damping, both ways").null(COUPLING).note("null: estimated in the hull model, 0 in the report's model"),
    field("buoy.position.x", Buoy, "Position x", "m", closed(-1e5, 1e5), "x of G: the static solver's first guess, the start for solver.start = \"position\", the centre of a prescribed motion"),
    field("buoy.position.z", Buoy, "Position z", "m", closed(-1e5, 1e5), "height of G above the seabed, as position.x").null("where the buoy floats freely"),
    field("buoy.position.theta", Buoy, "Roll θ", "rad", closed(-std::f64::consts::PI, std::f64::consts::PI), "roll θ, as position.x"),
    field("buoy.motion.kind", Buoy, "Motion", "", Kind::Choice { options: &[("free", "free (3 DOF)"), ("prescribed", "prescribed")] }, "free, or G = position + amplitude·sin(2πt/T + phase)"),
    field("buoy.motion.amplitude[0]", Buoy, "Prescribed surge amplitude", "m", closed(-1000.0, 1000.0), "prescribed surge amplitude").when(PRESCRIBED),
    field("buoy.motion.amplitude[1]", Buoy, "Prescribed heave amplitude", "m", closed(-1000.0, 1000.0), "prescribed heave amplitude").when(PRESCRIBED),
    field("buoy.motion.amplitude[2]", Buoy, "Prescribed roll amplitude", "rad", closed(-1.5, 1.5), "prescribed roll amplitude").when(PRESCRIBED),
    field("buoy.motion.period", Buoy, "Prescribed period", "s", closed(0.1, 1e5), "period T of the prescribed motion").when(PRESCRIBED),
    field("buoy.motion.phase", Buoy, "Prescribed phase", "rad", FINITE, "phase of the prescribed motion").when(PRESCRIBED),
    field("lines[*].name", Line, "Name", "", Kind::Text, "label"),
    field("lines[*].attachment[0]", Line, "Attach p1", "m", closed(-1000.0, 1000.0), "fairlead P0 in the body frame, along the buoy's axis p1 from G"),
    field("lines[*].attachment[1]", Line, "Attach p2", "m", closed(-1000.0, 1000.0), "fairlead P0 in the body frame, p2 from G").note("the fairlead at most the hull's largest dimension outside the hull"),
    field("lines[*].anchor[0]", Line, "Anchor x", "m", closed(-1e5, 1e5), "far end x"),
    field("lines[*].anchor[1]", Line, "Anchor z", "m", closed(0.0, 1e5), "far end height above the seabed").note("its motion stays on or above the seabed"),
    field("lines[*].anchor_motion.amplitude[0]", Line, "Anchor motion ax", "m", closed(-1000.0, 1000.0), "far end = anchor + amplitude·sin(2πt/T + phase): horizontal amplitude"),
    field("lines[*].anchor_motion.amplitude[1]", Line, "Anchor motion az", "m", closed(-1000.0, 1000.0), "vertical amplitude of the far end's motion"),
    field("lines[*].anchor_motion.period", Line, "Anchor period", "s", closed(0.1, 1e5), "period T of the far end's motion").when(When::AnchorMoves),
    field("lines[*].anchor_motion.phase", Line, "Anchor phase", "rad", FINITE, "phase of the far end's motion").when(When::AnchorMoves),
    field("lines[*].length", Line, "Length", "m", closed(1e-3, 1e5), "unstretched length"),
    field("lines[*].line_type", Line, "Line type", "", Kind::Choice { options: &LINE_TYPE_OPTIONS }, LINE_TYPE).null("the fields as given").note("with nominal_diameter").file_only(),
    field("lines[*].nominal_diameter", Line, "Nominal diameter", "m", closed(NOMINAL_DIAMETERS.0, NOMINAL_DIAMETERS.1), "the diameter the line type is ordered by").null("no line type").note("with line_type, and only with it").file_only(),
    field("lines[*].diameter", Line, "Diameter", "m", closed(1e-6, 10.0), "diameter d"),
    field("lines[*].mass_per_length", Line, "Mass/length", "kg/m", closed(1e-6, 1e6), "mass per length μ"),
    field("lines[*].modulus", Line, "Modulus E", "Pa", closed(1e3, 1e13), "Young's modulus E"),
    field("lines[*].masses", Line, "Masses", "", Kind::Integer { min: 1, max: MAX_MASSES_PER_LINE as u64 }, "number of lumped masses n (n + 1 equal segments)").note("at most 8000 over all lines"),
    field("lines[*].damping.kind", Line, "Damping", "", Kind::Choice { options: &[("ratio", "ratio ζ"), ("coefficient", "coefficient cs")] }, "structural damping: a coefficient cs, or a ratio ζ with cs = ζ√(EA μ) (MoorDyn's negative BA)"),
    field("lines[*].damping.value", Line, "Damping cs or ζ", "N·s/m or –", closed(0.0, 1e12), "cs (N·s/m) or ζ (–), as damping.kind says"),
    field("lines[*].cdn", Line, "Cdn", "", closed(0.0, 100.0), "normal drag coefficient"),
    field("lines[*].cdt", Line, "Cdt", "", closed(0.0, 100.0), "tangential drag coefficient"),
    field("lines[*].can", Line, "Can", "", closed(0.0, 100.0), "normal added-mass coefficient"),
    field("lines[*].cat", Line, "Cat", "", closed(0.0, 100.0), "tangential added-mass coefficient"),
    field("lines[*].tension_strain", Line, "Tension–strain ε:T; …", "–, N", Kind::TensionStrain, TENSION_STRAIN).null(LINEAR).note(TABLE_LIMITS),
    field("lines[*].breaking_load", Line, "Breaking load", "N", positive(1e10), "minimum breaking load: the line breaks where a segment's axial force first exceeds it (beyond the report)").null("unbreakable"),
    field("lines[*].break_time", Line, "Break at", "s", closed(0.0, MAX_DURATION), "the line breaks at its top segment at this time").null("never"),
    field("lines[*].sections[*].length", Section, "Length", "m", closed(1e-3, 1e5), "unstretched length of a section above the line's first (a composite line, listed from the anchor up)"),
    field("lines[*].sections[*].line_type", Section, "Line type", "", Kind::Choice { options: &LINE_TYPE_OPTIONS }, "the section's material by name, as lines[i].line_type").null("the fields as given").note("with nominal_diameter").file_only(),
    field("lines[*].sections[*].nominal_diameter", Section, "Nominal diameter", "m", closed(NOMINAL_DIAMETERS.0, NOMINAL_DIAMETERS.1), "the diameter the section's line type is ordered by").null("no line type").note("with line_type, and only with it").file_only(),
    field("lines[*].sections[*].diameter", Section, "Diameter", "m", closed(1e-6, 10.0), "the section's diameter d"),
    field("lines[*].sections[*].mass_per_length", Section, "Mass/length", "kg/m", closed(1e-6, 1e6), "the section's mass per length μ"),
    field("lines[*].sections[*].modulus", Section, "Modulus E", "Pa", closed(1e3, 1e13), "the section's Young's modulus E"),
    field("lines[*].sections[*].masses", Section, "Masses", "", Kind::Integer { min: 0, max: MAX_MASSES_PER_LINE as u64 }, "lumped masses inside the section (masses + 1 equal segments); the joint below it is one more").note("at most 4000 on a line, every section's and joint's together"),
    field("lines[*].sections[*].damping.kind", Section, "Damping", "", Kind::Choice { options: &[("ratio", "ratio ζ"), ("coefficient", "coefficient cs")] }, "the section's structural damping, as lines[i].damping.kind"),
    field("lines[*].sections[*].damping.value", Section, "Damping cs or ζ", "N·s/m or –", closed(0.0, 1e12), "cs (N·s/m) or ζ (–), as the section's damping.kind says"),
    field("lines[*].sections[*].cdn", Section, "Cdn", "", closed(0.0, 100.0), "the section's normal drag coefficient"),
    field("lines[*].sections[*].cdt", Section, "Cdt", "", closed(0.0, 100.0), "the section's tangential drag coefficient"),
    field("lines[*].sections[*].can", Section, "Can", "", closed(0.0, 100.0), "the section's normal added-mass coefficient"),
    field("lines[*].sections[*].cat", Section, "Cat", "", closed(0.0, 100.0), "the section's tangential added-mass coefficient"),
    field("lines[*].sections[*].tension_strain", Section, "Tension–strain ε:T; …", "–, N", Kind::TensionStrain, "the section's tension–strain table, as lines[i].tension_strain").null(LINEAR).note(TABLE_LIMITS),
    field("lines[*].points[*].name", Point, "Name", "", Kind::Text, "label of a clump weight or float on the line"),
    field("lines[*].points[*].at", Point, "At", "m", closed(0.0, 1e5), "its unstretched arc length from the anchor: it rides on the lumped mass nearest there").note("strictly between the anchor and the fairlead"),
    field("lines[*].points[*].mass", Point, "Mass", "kg", closed(0.0, 1e8), "its mass"),
    field("lines[*].points[*].volume", Point, "Volume", "m³", closed(0.0, 1e5), "its displaced volume wholly submerged: its buoyancy fades linearly over the height of a sphere of that volume as it crosses the surface"),
    field("lines[*].points[*].cda", Point, "Drag area CdA", "m²", closed(0.0, 1e4), "drag coefficient times frontal area, the same in every direction"),
    field("lines[*].points[*].ca", Point, "Ca", "", closed(0.0, 100.0), "added-mass coefficient on ρV"),
    field("solver.duration", Solver, "Duration", "s", positive(MAX_DURATION), "simulated time"),
    field("solver.output_interval", Solver, "Output interval", "s", closed(1e-4, 3600.0), "interval between recorded outputs").note("at most 1e6 outputs and 2.5e7 recorded numbers"),
    field("solver.integrator", Solver, "Integrator", "", Kind::Choice { options: &[("auto", "automatic: Dormand–Prince, or Rosenbrock–W where it steps 3× longer"), ("dopri5", "Dormand–Prince 5(4), adaptive (the report's ode45)"), ("rosenbrock", "Rosenbrock–W, linearly implicit (experimental)")] }, "time integrator; auto: Dormand–Prince, handing over to Rosenbrock–W (at 1000 × rtol, atol, at most 1e-3) while every line is taut and clear of the seabed and its steps come out at least 3× longer; Rosenbrock–W ROS34PW2 is order 3(2) on the structured Jacobian, outputs interpolated: experimental (docs/performance.md), use rtol = atol ≤ 1e-3"),
    field("solver.rtol", Solver, "Relative tolerance", "", closed(1e-13, 0.1), "relative error tolerance per state component"),
    field("solver.atol", Solver, "Absolute tolerance", "", closed(1e-13, 1.0), "absolute error tolerance per state component"),
    field("solver.tension_rtol", Solver, "Tension tolerance", "", closed(MIN_TENSION_RTOL, 0.1), "relative error tolerance of every segment's axial force in one Dormand–Prince step, on its magnitude plus the line's weight in water: the step shrinks to hold it whatever rtol and atol allow, so that a snap's peak is not averaged away (Rosenbrock–W holds its forces to its own tolerance)"),
    field("solver.max_step", Solver, "Largest step", "s", closed(1e-6, 100.0), "largest step"),
    field("solver.start", Solver, "Start from", "", Kind::Choice { options: &[("equilibrium", "static equilibrium"), ("offset", "equilibrium + offset, released"), ("position", "the buoy held at its position while the lines settle")] }, "initial state"),
    field("solver.offset[0]", Solver, "Offset x", "m", closed(-1e4, 1e4), "offset dx of G from equilibrium, its lines re-solved around it").when(OFFSET),
    field("solver.offset[1]", Solver, "Offset z", "m", closed(-1e4, 1e4), "offset dz").when(OFFSET),
    field("solver.offset[2]", Solver, "Offset θ", "rad", closed(-1e4, 1e4), "offset dθ").when(OFFSET),
];

/// A field as the page's forms take it: the schema entry with its path
/// split into keys (a line's field relative to its line), so that the page
/// walks the scenario without a path grammar of its own.
#[derive(Clone, Debug, Serialize)]
pub struct FormField {
    #[serde(flatten)]
    pub field: Field,
    /// Object keys (strings) and array indices (numbers).
    pub keys: Vec<Value>,
}

/// Every field, for the page.
pub fn form_fields() -> Vec<FormField> {
    FIELDS
        .iter()
        .filter(|f| !f.file_only)
        .map(|f| {
            let keys = FieldPath::parse(f.path).expect("schema paths parse").0;
            // Relative to the innermost list's element (a line, a section).
            let after_line = keys
                .iter()
                .rposition(|k| *k == Key::Every)
                .map_or(0, |i| i + 1);
            let keys = keys[after_line..]
                .iter()
                .map(|k| match k {
                    Key::Name(n) => Value::String(n.clone()),
                    Key::Index(i) => Value::from(*i),
                    Key::Every => Value::String("*".into()),
                })
                .collect();
            FormField { field: *f, keys }
        })
        .collect()
}

/// The schema entry of a path (concrete, `lines[2].length`, or `lines[*].length`).
pub fn field_of(path: &str) -> Option<&'static Field> {
    let path = FieldPath::parse(path).ok()?;
    FIELDS
        .iter()
        .find(|f| path.falls_under(&FieldPath::parse(f.path).expect("schema paths parse")))
}

impl When {
    /// Whether the field matters in `root` (a scenario's JSON), for line
    /// `line` where it is a line's field.
    pub fn holds(&self, root: &Value, line: Option<usize>) -> bool {
        match self {
            When::Always => true,
            When::Choice { field, values } => FieldPath::parse(field)
                .expect("schema paths parse")
                .values(root)
                .first()
                .and_then(|(_, _, v)| v.as_str())
                .is_some_and(|v| values.contains(&v)),
            When::AnchorMoves => line
                .and_then(|i| root["lines"][i]["anchor_motion"]["amplitude"].as_array())
                .is_some_and(|a| a.iter().any(|v| v.as_f64() != Some(0.0))),
        }
    }
}

/// The concrete paths of the fields that do not matter in `root` (a
/// scenario's JSON, valid or not), which the form hides.
pub fn irrelevant(root: &Value) -> Vec<String> {
    let mut hidden = Vec::new();
    for f in FIELDS {
        let path = FieldPath::parse(f.path).expect("schema paths parse");
        for (concrete, line, _) in path.values(root) {
            if !f.when.holds(root, line) {
                hidden.push(concrete);
            }
        }
    }
    hidden
}

/// The path of the first value in `root` (a scenario's JSON, in the order
/// serde reads it) that the schema does not describe or whose type is not
/// the field's: an unknown field, a string for a number, an unknown option,
/// a fixed array of the wrong length. The parse uses it to name the field
/// of serde's first error without tracking every path as it reads.
pub fn mismatch(root: &Value) -> Option<String> {
    let patterns: Vec<(FieldPath, &Field)> = FIELDS
        .iter()
        .map(|f| (FieldPath::parse(f.path).expect("schema paths parse"), f))
        .collect();
    first_mismatch(root, &mut Vec::new(), &patterns)
}

fn first_mismatch(
    v: &Value,
    at: &mut Vec<Key>,
    patterns: &[(FieldPath, &Field)],
) -> Option<String> {
    let here = FieldPath(at.clone());
    if let Some((_, f)) = patterns.iter().find(|(p, _)| here.falls_under(p)) {
        return (!f.fits(v)).then(|| here.to_string());
    }
    // An inner node: the fields under it.
    let under: Vec<&FieldPath> = patterns
        .iter()
        .map(|(p, _)| p)
        .filter(|p| p.0.len() > at.len() && FieldPath(p.0[..at.len()].to_vec()) == here.generic(p))
        .collect();
    if under.is_empty() {
        return Some(here.to_string());
    }
    match v {
        Value::Object(map) => map.iter().find_map(|(k, child)| {
            at.push(Key::Name(k.clone()));
            let found = first_mismatch(child, at, patterns);
            at.pop();
            found
        }),
        Value::Array(items) => {
            // A fixed array ([f64; 2]) has as many elements as the schema has indices.
            let fixed = under
                .iter()
                .filter_map(|p| match p.0[at.len()] {
                    Key::Index(i) => Some(i + 1),
                    _ => None,
                })
                .max();
            if fixed.is_some_and(|n| n != items.len()) {
                return Some(here.to_string());
            }
            items.iter().enumerate().find_map(|(i, child)| {
                at.push(Key::Index(i));
                let found = first_mismatch(child, at, patterns);
                at.pop();
                found
            })
        }
        _ => Some(here.to_string()),
    }
}

impl Field {
    /// Whether a JSON value has this field's type (its range aside).
    fn fits(&self, v: &Value) -> bool {
        if v.is_null() {
            return self.null.is_some();
        }
        match self.kind {
            Kind::Number { .. } => v.is_number(),
            Kind::Integer { .. } => v
                .as_u64()
                .is_some_and(|n| n <= u64::from(u32::MAX) || self.path == "waves.seed"),
            Kind::Choice { options } => v
                .as_str()
                .is_some_and(|t| options.iter().any(|(o, _)| *o == t)),
            Kind::Text => v.is_string(),
            Kind::Profile => points_of(v, ["z", "speed"]),
            Kind::TensionStrain => points_of(v, ["strain", "tension"]),
        }
    }
}

/// Whether `v` is a list of objects whose keys are among `keys`, each a number.
fn points_of(v: &Value, keys: [&str; 2]) -> bool {
    v.as_array().is_some_and(|points| {
        points.iter().all(|p| {
            p.as_object().is_some_and(|m| {
                m.iter()
                    .all(|(k, v)| keys.contains(&k.as_str()) && v.is_number())
            })
        })
    })
}

/// A number for the README: plain near 1, in exponent form far from it.
fn number(v: f64) -> String {
    if v == 0.0 || (1e-3..1e6).contains(&v.abs()) {
        let t = format!("{v:.6}");
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:e}")
    }
}

impl Field {
    /// The README's limits cell.
    fn limits(&self) -> String {
        let range = match self.kind {
            Kind::Number { min, max } => {
                let end = |l: Limit| match l {
                    Limit::None => None,
                    Limit::At(v) | Limit::Beyond(v) => Some(number(v)),
                    Limit::Field(f) => Some(format!("`{f}`")),
                };
                match (min, max) {
                    (Limit::None, Limit::None) => "finite".to_string(),
                    (Limit::Beyond(_), _) => {
                        format!(
                            "> {}, ≤ {}",
                            end(min).unwrap_or_default(),
                            end(max).unwrap_or_default()
                        )
                    }
                    _ => format!(
                        "{} – {}",
                        end(min).unwrap_or_default(),
                        end(max).unwrap_or_default()
                    ),
                }
            }
            Kind::Integer { min, max } if min == max => min.to_string(),
            Kind::Integer { min, max } => format!("{min} – {max}"),
            Kind::Choice { options } => options
                .iter()
                .map(|(v, _)| format!("`\"{v}\"`"))
                .collect::<Vec<_>>()
                .join(", "),
            Kind::Text | Kind::Profile | Kind::TensionStrain => "–".to_string(),
        };
        match self.note {
            Some(note) if range == "–" => note.to_string(),
            Some(note) => format!("{range}; {note}"),
            None => range,
        }
    }

    /// The README's meaning cell: what it is, its options, when it matters.
    fn description(&self) -> String {
        let mut text = self.meaning.to_string();
        if let Kind::Choice { options } = self.kind {
            let list: Vec<_> = options
                .iter()
                .map(|(v, m)| format!("`\"{v}\"`: {m}"))
                .collect();
            text = format!("{text} — {}", list.join("; "));
        }
        match self.when {
            When::Always => {}
            When::Choice { field, values } => {
                let list: Vec<_> = values.iter().map(|v| format!("`\"{v}\"`")).collect();
                text = format!("{text} (for `{field}` = {})", list.join(" or "));
            }
            When::AnchorMoves => text = format!("{text} (when the far end moves)"),
        }
        text
    }
}

/// The README's default cell, from the scenario types' own defaults.
fn default_of(f: &Field, scenario: &Value, line: &Value) -> String {
    let section = serde_json::to_value(super::Section::default()).expect("serialises");
    let point = serde_json::to_value(super::PointBody::default()).expect("serialises");
    let (root, path) = if let Some(rest) = f.path.strip_prefix("lines[*].sections[*].") {
        (&section, rest)
    } else if let Some(rest) = f.path.strip_prefix("lines[*].points[*].") {
        (&point, rest)
    } else if let Some(rest) = f.path.strip_prefix("lines[*].") {
        (line, rest)
    } else {
        (scenario, f.path)
    };
    let v = FieldPath::parse(path)
        .ok()
        .and_then(|p| p.values(root).first().map(|(_, _, v)| (*v).clone()))
        .unwrap_or(Value::Null);
    match v {
        Value::Null => format!("null: {}", f.null.unwrap_or("none")),
        Value::Number(n) => number(n.as_f64().unwrap_or(f64::NAN)),
        Value::String(t) => format!("`\"{t}\"`"),
        other => format!("`{other}`"),
    }
}

/// The README's scenario table, generated from [`FIELDS`] and the
/// defaults (`tests/readme.rs` checks that the README holds it).
pub fn markdown_table() -> String {
    let scenario = serde_json::to_value(super::Scenario::default()).expect("serialises");
    let line = serde_json::to_value(super::Line::default()).expect("serialises");
    let mut out = String::from(
        "| field | meaning | unit | default | limits |\n| --- | --- | --- | --- | --- |\n",
    );
    for f in FIELDS {
        let unit = if f.unit.is_empty() { "–" } else { f.unit };
        let default = match f.path {
            "name" | "notes" => "preset's".to_string(),
            _ => default_of(f, &scenario, &line),
        };
        let path = f.path.replacen("[*]", "[i]", 1).replacen("[*]", "[j]", 1);
        out += &format!(
            "| `{path}` | {} | {unit} | {default} | {} |\n",
            f.description(),
            f.limits()
        );
    }
    out += &format!(
        "| `lines` | the mooring lines, a list of objects as above | – | one line | 1 – {MAX_LINES} lines, at most {MAX_TOTAL_MASSES} lumped masses over all |\n"
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{preset, preset_names, Scenario};

    /// The default scenario, its line given a section above its first and
    /// a point body, so that every path of the schema reaches a value.
    fn composite_default() -> Scenario {
        let mut s = Scenario::default();
        s.lines[0].sections = vec![crate::scenario::Section::default()];
        s.lines[0].points = vec![crate::scenario::PointBody {
            at: 30.0,
            ..Default::default()
        }];
        s
    }

    #[test]
    fn every_schema_path_reaches_one_value_of_the_default() {
        let mut s = composite_default();
        s.lines.push(s.lines[0].clone());
        let v = serde_json::to_value(&s).unwrap();
        for f in FIELDS {
            let n = FieldPath::parse(f.path).unwrap().values(&v).len();
            let expected = if matches!(f.group, Group::Line | Group::Section | Group::Point) {
                2
            } else {
                1
            };
            assert_eq!(n, expected, "{}", f.path);
        }
    }

    /// Every leaf of every preset is described once: no field is missing
    /// from the schema, none is there twice.
    #[test]
    fn the_schema_covers_every_field_of_every_preset_once() {
        fn leaves(v: &Value, path: String, out: &mut Vec<String>) {
            match v {
                Value::Object(m) => m.iter().for_each(|(k, v)| {
                    let sub = if path.is_empty() {
                        k.clone()
                    } else {
                        format!("{path}.{k}")
                    };
                    leaves(v, sub, out)
                }),
                Value::Array(a) if !path.ends_with("profile") => a
                    .iter()
                    .enumerate()
                    .for_each(|(i, v)| leaves(v, format!("{path}[{i}]"), out)),
                _ => out.push(path),
            }
        }
        for name in preset_names() {
            let v = serde_json::to_value(preset(name).unwrap()).unwrap();
            let mut paths = Vec::new();
            leaves(&v, String::new(), &mut paths);
            for p in paths {
                let n = FIELDS
                    .iter()
                    .filter(|f| {
                        FieldPath::parse(&p)
                            .unwrap()
                            .falls_under(&FieldPath::parse(f.path).unwrap())
                    })
                    .count();
                assert_eq!(n, 1, "{name}: {p} is described {n} times");
            }
        }
    }

    #[test]
    fn relevance_follows_the_choices() {
        let mut s = Scenario::default();
        s.waves.kind = crate::scenario::WaveKind::Jonswap;
        let v = serde_json::to_value(&s).unwrap();
        let hidden = irrelevant(&v);
        assert!(hidden.contains(&"waves.height".to_string()));
        assert!(!hidden.contains(&"waves.gamma".to_string()));
        assert!(hidden.contains(&"lines[0].anchor_motion.period".to_string()));
        assert!(hidden.contains(&"solver.offset[0]".to_string()));
        s.waves.kind = crate::scenario::WaveKind::PiersonMoskowitz;
        s.lines[0].anchor_motion.amplitude[1] = 1.0;
        let hidden = irrelevant(&serde_json::to_value(&s).unwrap());
        assert!(hidden.contains(&"waves.gamma".to_string()));
        assert!(!hidden.contains(&"lines[0].anchor_motion.period".to_string()));
        assert_eq!(field_of("lines[3].length").unwrap().path, "lines[*].length");
        assert!(field_of("lines[3].lenght").is_none());
    }

    /// Validation applies the schema's ranges: for every numeric field,
    /// made relevant, a value at each finite limit passes and one beyond
    /// it is refused at that field's path.
    #[test]
    fn validation_reads_every_range_from_the_schema() {
        let problems_at = |f: &Field, value: f64| -> Vec<String> {
            let mut v = serde_json::to_value(composite_default()).unwrap();
            match f.when {
                When::Choice { field, values } => {
                    let pointer = format!("/{}", field.replace('.', "/"));
                    *v.pointer_mut(&pointer).unwrap() = values[0].into();
                }
                When::AnchorMoves => v["lines"][0]["anchor_motion"]["amplitude"][0] = 1.0.into(),
                When::Always => {}
            }
            if f.path == "waves.period" || f.path == "waves.height" || f.path == "waves.phase" {
                v["waves"]["period"] = 8.0.into();
            }
            if f.path == "waves.wavelength" {
                v["waves"]["period"] = Value::Null;
            }
            let path = f.path.replace("[*]", "[0]");
            if let Some(owner) = path.strip_suffix(".nominal_diameter") {
                let pointer = format!("/{owner}/line_type")
                    .replace(['.', '['], "/")
                    .replace(']', "");
                *v.pointer_mut(&pointer).unwrap() = "polyester".into();
            }
            FieldPath::parse(&path)
                .unwrap()
                .set_number(&mut v, value, &path)
                .unwrap();
            // A number the type cannot hold (a negative count) is refused by the parse.
            let s = match crate::scenario::parse::from_value(v) {
                Ok(s) => s,
                Err(e) => return vec![e],
            };
            match s.validate_fields() {
                Ok(()) => vec![],
                // Range messages only: the symmetry of [A] is another check.
                Err(p) => {
                    p.0.into_iter()
                        .filter(|p| p.path == path && p.message.starts_with("must be"))
                        .map(|p| p.message)
                        .collect()
                }
            }
        };
        let mut checked = 0;
        for f in FIELDS {
            let (min, max) = match f.kind {
                Kind::Number { min, max } => (min, max),
                Kind::Integer { min, max } => (Limit::At(min as f64), Limit::At(max as f64)),
                _ => continue,
            };
            for (limit, outward) in [(min, -1.0), (max, 1.0)] {
                let (Limit::At(v) | Limit::Beyond(v)) = limit else {
                    continue;
                };
                let step = if matches!(f.kind, Kind::Integer { .. }) {
                    1.0
                } else {
                    v.abs().max(1e-3) * 1e-3
                };
                if v.abs() >= 9e15 {
                    continue; // beyond exact integers
                }
                let beyond = problems_at(f, v + outward * step);
                assert!(
                    !beyond.is_empty(),
                    "{}: {} is let through",
                    f.path,
                    v + outward * step
                );
                if let Limit::At(_) = limit {
                    assert!(
                        problems_at(f, v).is_empty(),
                        "{} = {v}: {:?}",
                        f.path,
                        problems_at(f, v)
                    );
                }
                checked += 1;
            }
        }
        assert!(checked > 120, "{checked} limits");
    }

    #[test]
    fn form_fields_walk_to_their_values() {
        let v = serde_json::to_value(composite_default()).unwrap();
        for f in form_fields() {
            let root = match f.field.group {
                Group::Line => &v["lines"][0],
                Group::Section => &v["lines"][0]["sections"][0],
                Group::Point => &v["lines"][0]["points"][0],
                _ => &v,
            };
            let reached = f.keys.iter().try_fold(root, |node, k| match k {
                Value::String(name) => node.get(name.as_str()),
                Value::Number(i) => node.get(i.as_u64().unwrap() as usize),
                _ => None,
            });
            assert!(reached.is_some(), "{}", f.field.path);
        }
        let f = form_fields()
            .into_iter()
            .find(|f| f.field.path == "lines[*].anchor[1]")
            .unwrap();
        assert_eq!(f.keys, vec![Value::from("anchor"), Value::from(1)]);
    }

    #[test]
    fn limits_name_only_fields_of_the_schema() {
        for f in FIELDS {
            if let Kind::Number {
                max: Limit::Field(p),
                ..
            } = f.kind
            {
                assert!(field_of(p).is_some(), "{}", f.path);
            }
        }
    }
}
