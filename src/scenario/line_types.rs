//! Line types by material and nominal diameter: a line's mass, axial
//! stiffness, breaking load, volume-equivalent diameter and hydrodynamic
//! coefficients from the size an engineer orders it by.
//!
//! Each property is a polynomial in the nominal diameter d (m), with the
//! coefficients MoorPy 1.3 publishes in `moorpy/library/MoorProps_default.yaml`
//! (NREL, BSD-3-Clause; its sources: chain stiffness from DNV-OS-E301 (2013),
//! drag from DNV-OS-E301 adjusted to the volume-equivalent diameter, added
//! mass from Bureau Veritas NR 493 (2021), the ropes' breaking loads and
//! stiffness-to-strength ratios from manufacturers' catalogues). A chain's
//! breaking load is DNV-OS-E302's (Table 2), MBL = c·d²(44 − 0.08 d) kN
//! with d in mm and c the grade's factor; MoorPy's R4 cubic rounds it
//! (within 0.6% from 16 to 180 mm). Synthetic ropes take their
//! quasi-static stiffness (EA per MBL) here: a linear line, not yet the
//! load-dependent stiffness of a real fibre rope.
//!
//! A scenario file may name a line's or section's type and size
//! ([`fill_in`]: what it leaves out is the type's, what it gives overrides
//! it); a scenario written back leaves out what the type gives
//! ([`leave_out`]).

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

use super::Line;

/// Chain steel grades (DNV-OS-E302, Table 2): the factor c of the
/// breaking-load formula, in kN/mm².
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Grade {
    R3,
    R3S,
    R4,
    R4S,
    R5,
}

impl Grade {
    fn factor(self) -> f64 {
        match self {
            Grade::R3 => 0.0223,
            Grade::R3S => 0.0249,
            Grade::R4 => 0.0274,
            Grade::R4S => 0.0304,
            Grade::R5 => 0.0320,
        }
    }
}

/// What a line is made of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Material {
    StudlessChain(Grade),
    StudlinkChain(Grade),
    /// Steel wire rope (MoorPy's one wire set).
    WireRope,
    Polyester,
    Nylon,
    Hmpe,
}

/// A line type's properties at one nominal diameter (SI units).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LineProperties {
    /// The diameter it is ordered by (m).
    pub nominal_diameter: f64,
    /// The diameter of a cylinder of the same volume per length (m): the
    /// one its buoyancy, drag and added mass are taken on.
    pub diameter: f64,
    pub mass_per_length: f64,
    /// EA (N).
    pub axial_stiffness: f64,
    /// Minimum breaking load (N).
    pub breaking_load: f64,
    pub cdn: f64,
    pub cdt: f64,
    pub can: f64,
    pub cat: f64,
}

/// Coefficients of one material: property = Σ cᵢ dⁱ, d in m.
struct Coefficients {
    mass_d2: f64,
    /// The ropes' breaking load (chains': [`Material::breaking_load`]).
    mbl: [f64; 4],
    ea: [f64; 4],
    /// EA per MBL (synthetic ropes' quasi-static stiffness).
    ea_per_mbl: f64,
    /// Either the volume-equivalent diameter per nominal diameter…
    dvol_per_dnom: Option<f64>,
    /// …or the material's density (kg/m³), from which it follows.
    density: f64,
    /// Cd, Cd axial, Ca, Ca axial.
    hydro: [f64; 4],
}

const fn set(mass_d2: f64, mbl: [f64; 4], ea: [f64; 4], hydro: [f64; 4]) -> Coefficients {
    Coefficients {
        mass_d2,
        mbl,
        ea,
        ea_per_mbl: 0.0,
        dvol_per_dnom: None,
        density: 0.0,
        hydro,
    }
}

/// Studless chain; its breaking load is [`Grade`]'s.
const STUDLESS: Coefficients = Coefficients {
    dvol_per_dnom: Some(1.80),
    ..set(
        20.0e3,
        [0.0; 4],
        [0.0, 0.0, 85.6e9, -3.93e7],
        [1.333, 0.639, 1.0, 0.5],
    )
};
const STUDLINK: Coefficients = Coefficients {
    dvol_per_dnom: Some(1.89),
    ..set(
        21.9e3,
        [0.0; 4],
        [0.0, 0.0, 88.0e9, 0.0],
        [1.376, 0.741, 1.0, 0.5],
    )
};
/// The set gives wire no added mass and no axial coefficients: axial
/// drag and added mass are taken as 0, as MoorPy takes them, but the
/// normal added mass as a circular cylinder's, 1 (DNV-OS-E301's value for
/// wire rope), not 0.
const WIRE: Coefficients = Coefficients {
    dvol_per_dnom: Some(1.18),
    ..set(
        5293.0,
        [0.0, 0.0, 1022e6, 0.0],
        [0.0, 0.0, 97.1e9, 0.0],
        [1.021, 0.0, 1.0, 0.0],
    )
};
const POLYESTER: Coefficients = Coefficients {
    ea_per_mbl: 14.0,
    density: 1380.0,
    ..set(
        679.0,
        [0.0, 0.0, 308e6, 0.0],
        [0.0; 4],
        [2.021, 0.0, 1.1, 0.15],
    )
};
const NYLON: Coefficients = Coefficients {
    ea_per_mbl: 5.0,
    density: 1140.0,
    ..set(
        585.0,
        [0.0, 0.0, 207e6, 230e6],
        [0.0; 4],
        [1.979, 0.0, 1.1, 0.15],
    )
};
const HMPE: Coefficients = Coefficients {
    ea_per_mbl: 56.0,
    density: 975.0,
    ..set(
        496.0,
        [0.0, 0.0, 580e6, 651e6],
        [0.0; 4],
        [1.988, 0.0, 1.1, 0.15],
    )
};

fn cubic(c: [f64; 4], d: f64) -> f64 {
    c[0] + d * (c[1] + d * (c[2] + d * c[3]))
}

impl Material {
    fn coefficients(self) -> &'static Coefficients {
        match self {
            Material::StudlessChain(_) => &STUDLESS,
            Material::StudlinkChain(_) => &STUDLINK,
            Material::WireRope => &WIRE,
            Material::Polyester => &POLYESTER,
            Material::Nylon => &NYLON,
            Material::Hmpe => &HMPE,
        }
    }

    /// Minimum breaking load at nominal diameter `d` (m), in N.
    fn breaking_load(self, d: f64) -> f64 {
        match self {
            Material::StudlessChain(g) | Material::StudlinkChain(g) => {
                let mm = d * 1e3;
                g.factor() * mm * mm * (44.0 - 0.08 * mm) * 1e3
            }
            _ => cubic(self.coefficients().mbl, d),
        }
    }

    /// The id files and the page name it by (R3S and R4S chain have none).
    pub fn id(self) -> Option<&'static str> {
        MATERIALS.iter().find(|m| m.2 == self).map(|m| m.0)
    }

    /// Properties at nominal diameter `d` (m).
    pub fn properties(self, d: f64) -> LineProperties {
        let c = self.coefficients();
        let mass = c.mass_d2 * d * d;
        let mbl = self.breaking_load(d);
        let ea = cubic(c.ea, d) + c.ea_per_mbl * mbl;
        let ratio = c
            .dvol_per_dnom
            .unwrap_or_else(|| (4.0 * c.mass_d2 / (PI * c.density)).sqrt());
        let [cdn, cdt, can, cat] = c.hydro;
        LineProperties {
            nominal_diameter: d,
            diameter: ratio * d,
            mass_per_length: mass,
            axial_stiffness: ea,
            breaking_load: mbl,
            cdn,
            cdt,
            can,
            cat,
        }
    }
}

/// Every material by the id the page and files name it with, and its label.
pub const MATERIALS: [(&str, &str, Material); 10] = [
    (
        "studless_chain_r3",
        "studless chain, grade R3",
        Material::StudlessChain(Grade::R3),
    ),
    (
        "studless_chain_r4",
        "studless chain, grade R4",
        Material::StudlessChain(Grade::R4),
    ),
    (
        "studless_chain_r5",
        "studless chain, grade R5",
        Material::StudlessChain(Grade::R5),
    ),
    (
        "studlink_chain_r3",
        "studlink chain, grade R3",
        Material::StudlinkChain(Grade::R3),
    ),
    (
        "studlink_chain_r4",
        "studlink chain, grade R4",
        Material::StudlinkChain(Grade::R4),
    ),
    (
        "studlink_chain_r5",
        "studlink chain, grade R5",
        Material::StudlinkChain(Grade::R5),
    ),
    ("wire_rope", "steel wire rope", Material::WireRope),
    ("polyester", "polyester rope", Material::Polyester),
    ("nylon", "nylon rope", Material::Nylon),
    ("hmpe", "HMPE rope", Material::Hmpe),
];

/// The materials' ids and labels: the options of a file's `line_type`.
pub const LINE_TYPE_OPTIONS: [(&str, &str); MATERIALS.len()] = {
    let mut options = [("", ""); MATERIALS.len()];
    let mut i = 0;
    while i < MATERIALS.len() {
        options[i] = (MATERIALS[i].0, MATERIALS[i].1);
        i += 1;
    }
    options
};

/// The nominal diameters (m) the published coefficients were fitted over.
pub const NOMINAL_DIAMETERS: (f64, f64) = (0.016, 0.25);

/// The material of id `id`, or why not.
fn material_of(id: &str) -> Result<Material, String> {
    MATERIALS
        .iter()
        .find(|(m, _, _)| *m == id)
        .map(|m| m.2)
        .ok_or_else(|| format!("{id:?} is not a line type (one of {})", ids()))
}

/// Why a nominal diameter (m) is outside the fitted range, if it is.
fn diameter_problem(d: f64) -> Option<String> {
    let (lo, hi) = NOMINAL_DIAMETERS;
    (!(lo..=hi).contains(&d))
        .then(|| format!("nominal diameter {d} m: the line types hold from {lo} m to {hi} m"))
}

/// The properties of material `id` at nominal diameter `d` (m), or why not.
pub fn properties_of(id: &str, d: f64) -> Result<LineProperties, String> {
    let material = material_of(id)?;
    match diameter_problem(d) {
        Some(problem) => Err(problem),
        None => Ok(material.properties(d)),
    }
}

fn ids() -> String {
    MATERIALS.iter().map(|m| m.0).collect::<Vec<_>>().join(", ")
}

/// The fields of a line or a section that its material sets, as the
/// scenario names them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MaterialFields {
    pub diameter: f64,
    pub mass_per_length: f64,
    pub modulus: f64,
    pub cdn: f64,
    pub cdt: f64,
    pub can: f64,
    pub cat: f64,
}

impl LineProperties {
    /// `line` made of this: its diameter, mass, modulus (EA over the
    /// volume-equivalent area), coefficients and breaking load.
    pub fn apply(&self, line: &mut Line) {
        let f = self.fields();
        line.diameter = f.diameter;
        line.mass_per_length = f.mass_per_length;
        line.modulus = f.modulus;
        line.cdn = f.cdn;
        line.cdt = f.cdt;
        line.can = f.can;
        line.cat = f.cat;
        line.breaking_load = Some(self.breaking_load);
    }

    /// The scenario's fields of a line or section made of this.
    pub fn fields(&self) -> MaterialFields {
        MaterialFields {
            diameter: self.diameter,
            mass_per_length: self.mass_per_length,
            modulus: self.axial_stiffness / (0.25 * PI * self.diameter * self.diameter),
            cdn: self.cdn,
            cdt: self.cdt,
            can: self.can,
            cat: self.cat,
        }
    }
}

/// The fields a line or section of type `p` takes, as JSON, the modulus
/// over the area of `diameter` (a given diameter overrides the type's
/// hydrodynamic one, not its EA); `breaking_load` too for a line of one
/// section (a composite line's one load is left to the file).
fn typed_fields(p: &LineProperties, diameter: Option<f64>, breaking: bool) -> Map<String, Value> {
    let mut f = p.fields();
    if let Some(d) = diameter {
        f.modulus = p.axial_stiffness / (0.25 * PI * d * d);
    }
    let Ok(Value::Object(mut map)) = serde_json::to_value(f) else {
        unreachable!("material fields serialise to an object")
    };
    if breaking {
        map.insert("breaking_load".into(), Value::from(p.breaking_load));
    }
    map
}

/// The line type an object (a line or a section, at `path`) names, or
/// why it cannot be used; None where it names none. A `line_type` or
/// `nominal_diameter` of the wrong JSON type is left to the parse.
fn named_type(obj: &Map<String, Value>, path: &str) -> Result<Option<LineProperties>, String> {
    let given = |key| obj.get(key).filter(|v| !v.is_null());
    let (Some(id), d) = (given("line_type"), given("nominal_diameter")) else {
        return match given("nominal_diameter") {
            Some(_) => Err(format!(
                "{path}.nominal_diameter: given without a line_type"
            )),
            None => Ok(None),
        };
    };
    let Some(id) = id.as_str() else {
        return Ok(None);
    };
    let material = material_of(id).map_err(|e| format!("{path}.line_type: {e}"))?;
    let d = match d {
        None => {
            return Err(format!(
                "{path}.nominal_diameter: line_type {id:?} needs the nominal diameter it is ordered by (m)"
            ))
        }
        Some(d) => match d.as_f64() {
            Some(d) => d,
            None => return Ok(None),
        },
    };
    match diameter_problem(d) {
        Some(problem) => Err(format!("{path}.nominal_diameter: {problem}")),
        None => Ok(Some(material.properties(d))),
    }
}

/// Calls `visit` on every line and section object of a scenario's JSON,
/// with its path and whether it is a line of one section; its first error.
fn each_line_object(
    scenario: &mut Value,
    mut visit: impl FnMut(&str, bool, &mut Map<String, Value>) -> Result<(), String>,
) -> Result<(), String> {
    let Some(lines) = scenario.get_mut("lines").and_then(Value::as_array_mut) else {
        return Ok(());
    };
    for (i, line) in lines.iter_mut().enumerate() {
        let Some(line) = line.as_object_mut() else {
            continue;
        };
        let sections = line.get_mut("sections").and_then(Value::as_array_mut);
        let single = sections.as_ref().is_none_or(|s| s.is_empty());
        for (j, s) in sections.into_iter().flatten().enumerate() {
            if let Some(s) = s.as_object_mut() {
                visit(&format!("lines[{i}].sections[{j}]"), false, s)?;
            }
        }
        visit(&format!("lines[{i}]"), single, line)?;
    }
    Ok(())
}

/// Fills, in a scenario's JSON as read, the fields each line or section
/// naming a `line_type` and `nominal_diameter` leaves out with its type's
/// (the fields it gives override them one by one); or the first problem
/// of a type, named by its field path.
pub fn fill_in(scenario: &mut Value) -> Result<(), String> {
    each_line_object(scenario, |path, single, obj| {
        let Some(p) = named_type(obj, path)? else {
            return Ok(());
        };
        let diameter = obj.get("diameter").and_then(Value::as_f64);
        for (key, value) in typed_fields(&p, diameter.or(Some(p.diameter)), single) {
            obj.entry(key).or_insert(value);
        }
        Ok(())
    })
}

/// Leaves out, from a scenario's JSON as written to a file, the fields of
/// each typed line or section that are its type's, so that the file says
/// what the type sets and what overrides it, and a changed type or
/// diameter takes effect when it is read back ([`fill_in`]'s inverse).
pub fn leave_out(scenario: &mut Value) {
    let _ = each_line_object(scenario, |path, single, obj| {
        let Ok(Some(p)) = named_type(obj, path) else {
            return Ok(());
        };
        let diameter = obj.get("diameter").and_then(Value::as_f64);
        for (key, value) in typed_fields(&p, diameter, single) {
            if obj.get(&key).and_then(Value::as_f64) == value.as_f64() {
                obj.shift_remove(&key);
            }
        }
        Ok(())
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_material_is_found_by_its_id_within_its_diameters() {
        let p = properties_of("polyester", 0.16).unwrap();
        assert_eq!(p, Material::Polyester.properties(0.16));
        assert!(properties_of("hemp", 0.1)
            .unwrap_err()
            .contains("not a line type"));
        assert!(properties_of("nylon", 0.5)
            .unwrap_err()
            .contains("from 0.016 m to 0.25 m"));
    }

    /// A chain's grade is its steel's strength: the same chain, stronger.
    #[test]
    fn a_grade_changes_only_the_breaking_load() {
        let r3 = Material::StudlessChain(Grade::R3).properties(0.076);
        let r5 = Material::StudlessChain(Grade::R5).properties(0.076);
        assert_eq!(
            LineProperties {
                breaking_load: r3.breaking_load,
                ..r5
            },
            r3
        );
        assert!((r5.breaking_load / r3.breaking_load - 0.0320 / 0.0223).abs() < 1e-12);
    }

    #[test]
    fn a_line_made_of_it_has_its_stiffness_and_weight() {
        let p = Material::Polyester.properties(0.16);
        let mut line = Line::default();
        p.apply(&mut line);
        assert!((line.modulus * line.area() / p.axial_stiffness - 1.0).abs() < 1e-12);
        assert_eq!(line.mass_per_length, p.mass_per_length);
        // Polyester (1380 kg/m³) is heavier than water, barely.
        let in_water = line.mass_per_length - 1025.0 * line.area();
        assert!(
            in_water > 0.0 && in_water < 0.3 * line.mass_per_length,
            "{in_water}"
        );
    }
}
