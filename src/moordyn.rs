//! MoorDyn v2 input files (beyond the report): a scenario's mooring written
//! as one, and one read onto a scenario when its geometry lies in the plane
//! y = 0.
//!
//! Mapping (MoorDyn → Moorlab): z above the surface → z above the seabed
//! (`+ depth`). Section headers in every spelling MoorDyn reads (`POINTS`,
//! `POINT PROPERTIES`, `CONNECTION PROPERTIES`, `NODE PROPERTIES`;
//! `LINE TYPES`, `LINE DICTIONARY`; `LINES`, `LINE PROPERTIES`). A `Fixed`
//! (`Anchor`) point is an anchor; a `Coupled` point an attachment on the
//! buoy in global coordinates (MoorDyn-C: where the coupling puts it, here
//! relative to the base buoy's equilibrium); a `Vessel` (`Fairlead`) point
//! an attachment in coordinates relative to the vessel's reference point
//! (MoorDyn-F and v1), which at rest lies at the global origin on the
//! still-water surface: on the buoy's axis at its waterline, the buoy
//! starting at x = 0. `NumSegs` segments are `NumSegs − 1` lumped masses;
//! `EA` → modulus `EA / (π d²/4)`; `BA/-zeta` negative → a damping ratio,
//! positive → a coefficient `BA / l` per segment; `Cd`, `CdAx`, `Ca`, `CaAx`
//! → `cdn`, `cdt`, `can`, `cat`. Options `WtrDpth`, `WtrDnsty`/`rho`, `g`,
//! `FrictionCoefficient` are read; MoorDyn's seabed stiffness `kBot` and
//! damping `cBot` are per area (Pa/m, Pa·s/m), Moorlab's per lumped mass,
//! so they are scaled by the first line's `d × l`. Everything else out of
//! Moorlab's scope (free points, bodies, rods, failure options, points off
//! the plane) is an error naming its line of the file, and so is every
//! problem the imported scenario's validation finds in a value the file
//! gave.

use std::collections::HashMap;
use std::fmt::Write as _;

use crate::scenario::{DampingKind, Line, Scenario, StructuralDamping};

/// Largest MoorDyn file read (bytes).
pub const MAX_FILE_BYTES: usize = 256 * 1024;

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MoorDynError {
    #[error("line {line}: {message}")]
    At { line: usize, message: String },
    #[error("{0}")]
    File(String),
}

/// What a column holds.
#[derive(Clone, Copy, PartialEq)]
enum Column {
    Number,
    Whole,
}

/// Column `i` of file line `n`, named `what`: a finite number, or a whole
/// one.
fn column(
    words: &[&str],
    n: usize,
    i: usize,
    what: &str,
    kind: Column,
) -> Result<f64, MoorDynError> {
    let w = words
        .get(i)
        .ok_or_else(|| at(n, format!("missing {what}")))?;
    match kind {
        Column::Number => w
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| at(n, format!("{what} {w:?} is not a number"))),
        Column::Whole => w
            .parse::<usize>()
            .map(|v| v as f64)
            .map_err(|_| at(n, format!("{what} {w:?} is not a whole number"))),
    }
}

fn at(line: usize, message: impl Into<String>) -> MoorDynError {
    MoorDynError::At {
        line,
        message: message.into(),
    }
}

/// A line type's name for line `i`.
fn type_name(i: usize) -> String {
    format!("type{}", i + 1)
}

/// The scenario's mooring as a MoorDyn v2 input file. The coupled points
/// are where the attachments lie with the buoy at `pose` (x, z, θ), e.g.
/// its static equilibrium.
pub fn export(s: &Scenario, pose: [f64; 3]) -> String {
    let depth = s.environment.depth;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "--------------------- MoorDyn Input File ------------------------------------"
    );
    let _ = writeln!(
        out,
        "Exported by Moorlab from scenario {:?} (2D: every point in the plane y = 0)",
        s.name
    );
    let _ = writeln!(
        out,
        "----------------------- LINE TYPES ------------------------------------------"
    );
    let _ = writeln!(
        out,
        "TypeName   Diam    Mass/m     EA        BA/-zeta   EI    Cd    Ca    CdAx   CaAx"
    );
    let _ = writeln!(
        out,
        "(name)     (m)     (kg/m)     (N)       (N-s/-)    (-)   (-)   (-)   (-)    (-)"
    );
    for (i, l) in s.lines.iter().enumerate() {
        let seg = l.length / (l.masses as f64 + 1.0);
        let ba = match l.damping.kind {
            DampingKind::Ratio => -l.damping.value,
            DampingKind::Coefficient => l.damping.value * seg,
        };
        let _ = writeln!(
            out,
            "{}  {}  {}  {}  {}  0.0  {}  {}  {}  {}",
            type_name(i),
            l.diameter,
            l.mass_per_length,
            l.axial_stiffness(),
            ba,
            l.cdn,
            l.can,
            l.cdt,
            l.cat
        );
    }
    let _ = writeln!(
        out,
        "---------------------- POINTS --------------------------------"
    );
    let _ = writeln!(out, "ID  Attachment  X  Y  Z  Mass  Volume  CdA  Ca");
    let _ = writeln!(out, "(#)   (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)");
    let (sn, cs) = pose[2].sin_cos();
    for (i, l) in s.lines.iter().enumerate() {
        let (ax, az) = (l.attachment[0], l.attachment[1]);
        let (px, pz) = (pose[0] + ax * cs - az * sn, pose[1] + ax * sn + az * cs);
        let _ = writeln!(
            out,
            "{}  Fixed  {}  0.0  {}  0  0  0  0",
            2 * i + 1,
            l.anchor[0],
            l.anchor[1] - depth
        );
        let _ = writeln!(
            out,
            "{}  Coupled  {}  0.0  {}  0  0  0  0",
            2 * i + 2,
            px,
            pz - depth
        );
    }
    let _ = writeln!(
        out,
        "---------------------- LINES --------------------------------------"
    );
    let _ = writeln!(
        out,
        "ID   LineType  AttachA  AttachB  UnstrLen  NumSegs  Outputs"
    );
    let _ = writeln!(
        out,
        "(#)   (name)    (#)      (#)       (m)       (-)     (-)"
    );
    for (i, l) in s.lines.iter().enumerate() {
        // End A the anchor, end B the fairlead, as MoorDyn's FairTen expects.
        let _ = writeln!(
            out,
            "{}  {}  {}  {}  {}  {}  -",
            i + 1,
            type_name(i),
            2 * i + 1,
            2 * i + 2,
            l.length,
            l.masses + 1
        );
    }
    let first = &s.lines[0];
    let area_per_node = first.diameter * first.length / (first.masses as f64 + 1.0);
    let _ = writeln!(
        out,
        "---------------------- OPTIONS -----------------------------------------"
    );
    let _ = writeln!(out, "0.0005  dtM      - time step (s)");
    let _ = writeln!(
        out,
        "{}  rho      - water density (kg/m^3)",
        s.environment.water_density
    );
    let _ = writeln!(out, "{}  g        - gravity (m/s^2)", s.environment.gravity);
    let _ = writeln!(out, "{depth}  WtrDpth  - water depth (m)");
    let _ = writeln!(
        out,
        "{}  kbot     - seabed stiffness (Pa/m)",
        s.environment.seabed.stiffness / area_per_node
    );
    let _ = writeln!(
        out,
        "{}  cbot     - seabed damping (Pa-s/m)",
        s.environment.seabed.damping / area_per_node
    );
    let _ = writeln!(out, "60  TmaxIC   - initial-condition relaxation time (s)");
    let _ = writeln!(
        out,
        "----------------------- OUTPUTS -----------------------------------------"
    );
    for i in 0..s.lines.len() {
        let _ = writeln!(out, "FairTen{}", i + 1);
    }
    let _ = writeln!(out, "END");
    let _ = writeln!(
        out,
        "------------------------- need this line -------------------------------------"
    );
    out
}

#[derive(Clone, Copy, PartialEq)]
enum Section {
    None,
    Types,
    Points,
    Lines,
    Options,
    Outputs,
}

/// The file's lines that one imported line was read from.
struct LineRows {
    line: usize,
    kind: usize,
    anchor: usize,
    fairlead: usize,
}

/// The file's line behind a validation problem at `path`, if the file
/// gave that value.
fn source_row(
    path: &str,
    rows: &[LineRows],
    options: &HashMap<String, (usize, f64)>,
) -> Option<usize> {
    let option = |names: &[&str]| names.iter().find_map(|k| options.get(*k).map(|o| o.0));
    if let Some(rest) = path.strip_prefix("lines[") {
        let (index, field) = rest.split_once("].")?;
        let r = rows.get(index.parse::<usize>().ok()?)?;
        let field = field.split(['.', '[']).next().unwrap_or(field);
        return Some(match field {
            "anchor" | "anchor_motion" => r.anchor,
            "attachment" => r.fairlead,
            "length" | "masses" | "name" => r.line,
            _ => r.kind,
        });
    }
    match path {
        "lines" => rows.first().map(|r| r.line),
        "environment.depth" => option(&["wtrdpth", "depth", "waterdepth"]),
        "environment.water_density" => option(&["rho", "wtrdnsty"]),
        "environment.gravity" => option(&["g", "gravity"]),
        "environment.seabed.stiffness" => option(&["kbot"]),
        "environment.seabed.damping" => option(&["cbot"]),
        "environment.seabed.friction" => option(&["frictioncoefficient"]),
        _ => None,
    }
}

#[derive(Clone, Copy, PartialEq)]
enum PointKind {
    /// `Fixed`/`Anchor`: global coordinates, a line's anchor.
    Anchor,
    /// `Coupled`: global coordinates, moved by the coupling (MoorDyn-C).
    Coupled,
    /// `Vessel`/`Fairlead`: coordinates relative to the vessel's reference
    /// point (MoorDyn-F, MoorDyn v1), which at rest lies at the global
    /// origin on the still-water surface.
    Vessel,
}

#[derive(Clone, Copy)]
struct Point {
    kind: PointKind,
    x: f64,
    z: f64,
    /// The file's line that defines it.
    row: usize,
}

struct LineType {
    /// The file's line that defines it.
    row: usize,
    d: f64,
    mass: f64,
    ea: f64,
    ba: f64,
    cd: f64,
    ca: f64,
    cd_ax: f64,
    ca_ax: f64,
}

/// The scenario a MoorDyn file is read onto when none is given: the
/// report's test buoy, its hydrodynamics and solver, in still water with
/// no current (a MoorDyn file states neither), named after the file, with
/// notes saying what came from where.
pub fn import_base(file: &str) -> Scenario {
    let mut s = crate::scenario::preset("report-test").expect("the preset exists");
    s.current = crate::scenario::Current::default();
    s.waves = crate::scenario::Waves::default();
    let name = std::path::Path::new(file)
        .file_stem()
        .map_or("MoorDyn file".into(), |n| n.to_string_lossy().into_owned());
    s.notes = format!(
        "Imported from the MoorDyn file {file}: its lines, depth, water density, gravity and seabed. The buoy, its hydrodynamics and the solver are report-test's; still water and no current, which a MoorDyn file does not state."
    );
    s.name = name;
    s
}

/// Reads a MoorDyn v2 file onto `base` (buoy, sea, solver from `base`; the
/// lines, depth, density, gravity and seabed from the file). `base_pose` is
/// where the buoy's G is (x, z) when the coupled points are where the file
/// puts them, so that attachments are relative to it. Returns the scenario
/// (validated) and warnings for what was read but ignored.
pub fn import(
    text: &str,
    base: &Scenario,
    base_pose: [f64; 2],
) -> Result<(Scenario, Vec<String>), MoorDynError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(MoorDynError::File(format!(
            "the file is larger than the limit of {} KiB",
            MAX_FILE_BYTES / 1024
        )));
    }
    let mut section = Section::None;
    let mut types: HashMap<String, LineType> = HashMap::new();
    let mut points: HashMap<usize, Point> = HashMap::new();
    let mut lines: Vec<(usize, String, usize, usize, f64, usize)> = Vec::new();
    let mut options: HashMap<String, (usize, f64)> = HashMap::new();
    let mut warnings = Vec::new();
    // A section's header rows (the column names, the units under them) are
    // those before its first data row that hold no number.
    let mut data_seen = false;
    let mut line_ids: HashMap<usize, usize> = HashMap::new();
    for (k, raw) in text.lines().enumerate() {
        let n = k + 1;
        let row = raw.trim();
        if row.is_empty() {
            continue;
        }
        if row.starts_with("---") {
            let upper = row.to_ascii_uppercase();
            let named = |w: &[&str]| w.iter().any(|w| upper.contains(w));
            // Every spelling MoorDyn reads: POINTS, POINT PROPERTIES,
            // CONNECTION PROPERTIES, NODE PROPERTIES; LINE TYPES, LINE
            // DICTIONARY; LINES, LINE PROPERTIES.
            section = if named(&["LINE TYPES", "LINE DICTIONARY"]) {
                Section::Types
            } else if named(&["POINT", "CONNECTION", "NODE"]) {
                Section::Points
            } else if named(&["LINES", "LINE PROPERTIES"]) {
                Section::Lines
            } else if named(&["OPTIONS", "SOLVER"]) {
                Section::Options
            } else if named(&["OUTPUT"]) {
                Section::Outputs
            } else if named(&["ROD", "BODIES", "BODY", "FAILURE", "EXTERNAL"]) {
                return Err(at(n, format!("section {:?} is out of Moorlab's scope (one buoy, lines between fixed anchors and the buoy)", row.trim_matches('-').trim())));
            } else {
                Section::None
            };
            data_seen = false;
            continue;
        }
        let words: Vec<&str> = row.split_whitespace().collect();
        let tabular = matches!(section, Section::Types | Section::Points | Section::Lines);
        if tabular && words.iter().all(|w| w.parse::<f64>().is_err()) {
            if data_seen {
                return Err(at(n, format!("{row:?} holds no number: a row of column names among the section's data rows")));
            }
            continue;
        }
        data_seen |= tabular;
        let number = |i: usize, what: &str| column(&words, n, i, what, Column::Number);
        let index =
            |i: usize, what: &str| column(&words, n, i, what, Column::Whole).map(|v| v as usize);
        match section {
            Section::Types => {
                if words.len() < 10 {
                    return Err(at(n, format!("a line type needs 10 columns (TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx), found {}", words.len())));
                }
                let t = LineType {
                    row: n,
                    d: number(1, "Diam")?,
                    mass: number(2, "Mass/m")?,
                    ea: number(3, "EA")?,
                    ba: number(4, "BA/-zeta")?,
                    cd: number(6, "Cd")?,
                    ca: number(7, "Ca")?,
                    cd_ax: number(8, "CdAx")?,
                    ca_ax: number(9, "CaAx")?,
                };
                if number(5, "EI")? != 0.0 {
                    warnings.push(format!("line {n}: bending stiffness EI is not modelled (Moorlab's lines have none); ignored"));
                }
                if let Some(first) = types.get(words[0]) {
                    return Err(at(
                        n,
                        format!(
                            "line type {:?} is defined again (first at line {})",
                            words[0], first.row
                        ),
                    ));
                }
                types.insert(words[0].to_string(), t);
            }
            Section::Points => {
                if words.len() < 5 {
                    return Err(at(
                        n,
                        format!(
                            "a point needs at least ID Attachment X Y Z, found {} columns",
                            words.len()
                        ),
                    ));
                }
                let id = index(0, "point ID")?;
                let kind = match words[1].to_ascii_lowercase().as_str() {
                    "fixed" | "fix" | "anchor" => PointKind::Anchor,
                    "coupled" | "cpld" => PointKind::Coupled,
                    "vessel" | "vesfix" | "fairlead" | "ves" => PointKind::Vessel,
                    other => return Err(at(n, format!("point {id} is {other:?}: Moorlab has only fixed points (anchors) and points coupled to its buoy"))),
                };
                let (x, y, z) = (number(2, "X")?, number(3, "Y")?, number(4, "Z")?);
                if y.abs() > 1e-9 {
                    return Err(at(n, format!("point {id} has Y = {y} m: Moorlab is two-dimensional, every point must lie in the plane y = 0")));
                }
                if words.len() >= 6 && number(5, "Mass")? != 0.0 {
                    warnings.push(format!(
                        "line {n}: point {id}'s own mass is not modelled; ignored"
                    ));
                }
                if let Some(first) = points.get(&id) {
                    return Err(at(
                        n,
                        format!("point {id} is defined again (first at line {})", first.row),
                    ));
                }
                points.insert(id, Point { kind, x, z, row: n });
            }
            Section::Lines => {
                if words.len() < 6 {
                    return Err(at(n, format!("a line needs ID LineType AttachA AttachB UnstrLen NumSegs, found {} columns", words.len())));
                }
                let id = index(0, "line ID")?;
                if let Some(first) = line_ids.insert(id, n) {
                    return Err(at(
                        n,
                        format!("line {id} is defined again (first at line {first})"),
                    ));
                }
                let ty = words[1].to_string();
                if !types.contains_key(&ty) {
                    return Err(at(n, format!("line {id} has type {ty:?}, which the LINE TYPES section does not define")));
                }
                let (a, b) = (index(2, "AttachA")?, index(3, "AttachB")?);
                lines.push((n, ty, a, b, number(4, "UnstrLen")?, index(5, "NumSegs")?));
            }
            Section::Options => {
                let value = words[0].parse::<f64>();
                let name = words
                    .get(1)
                    .map(|w| w.to_ascii_lowercase())
                    .unwrap_or_default();
                match value {
                    Ok(v) if v.is_finite() => {
                        options.insert(name, (n, v));
                    }
                    _ => warnings.push(format!(
                        "line {n}: option {:?} = {:?} not read",
                        name, words[0]
                    )),
                }
            }
            Section::Outputs | Section::None => {}
        }
    }
    if lines.is_empty() {
        return Err(MoorDynError::File(
            "the file has no LINES section with a line in it".into(),
        ));
    }
    let option = |names: &[&str]| names.iter().find_map(|k| options.get(*k).copied());
    let mut s = base.clone();
    if let Some((_, depth)) = option(&["wtrdpth", "depth", "waterdepth"]) {
        s.environment.depth = depth;
    }
    if let Some((_, rho)) = option(&["rho", "wtrdnsty"]) {
        s.environment.water_density = rho;
    }
    if let Some((_, g)) = option(&["g", "gravity"]) {
        s.environment.gravity = g;
    }
    let mut unused: Vec<(&String, &usize)> =
        options.iter().map(|(name, (n, _))| (name, n)).collect();
    unused.sort_by_key(|(_, n)| **n);
    for (name, n) in unused {
        if ![
            "wtrdpth",
            "depth",
            "waterdepth",
            "rho",
            "wtrdnsty",
            "g",
            "gravity",
            "kbot",
            "cbot",
            "frictioncoefficient",
        ]
        .contains(&name.as_str())
        {
            warnings.push(format!("line {n}: option {name:?} has no Moorlab equivalent (Moorlab chooses its own steps and start); ignored"));
        }
    }
    // Attachments are relative to G. The buoy floats as in `base`, so its
    // still-water line lies `base depth − base G height` above G whatever
    // the file's depth.
    let waterline_above_g = base.environment.depth - base_pose[1];
    let depth = s.environment.depth;
    let mut vessel: Option<usize> = None;
    let mut coupled: Option<usize> = None;
    let mut out = Vec::new();
    // Where each line's fields came from, for validation messages.
    let mut rows = Vec::new();
    for (n, ty, a, b, length, segs) in lines {
        let t = &types[&ty];
        let point = |id: usize| {
            points
                .get(&id)
                .copied()
                .ok_or_else(|| at(n, format!("point {id} is not in the POINTS section")))
        };
        let (pa, pb) = (point(a)?, point(b)?);
        let (anchor, fairlead) = match (pa.kind == PointKind::Anchor, pb.kind == PointKind::Anchor)
        {
            (true, false) => (pa, pb),
            (false, true) => (pb, pa),
            _ => return Err(at(
                n,
                "a line must join one fixed point (its anchor) to one coupled point (on the buoy)",
            )),
        };
        let attachment = match fairlead.kind {
            PointKind::Vessel => {
                vessel.get_or_insert(fairlead.row);
                [fairlead.x, fairlead.z + waterline_above_g]
            }
            _ => {
                coupled.get_or_insert(fairlead.row);
                [fairlead.x - base_pose[0], fairlead.z + waterline_above_g]
            }
        };
        if let (Some(v), Some(c)) = (vessel, coupled) {
            return Err(at(v.max(c), "the file mixes Vessel points (relative to the vessel) and Coupled points (global): use one kind for all fairleads"));
        }
        if segs < 2 {
            return Err(at(
                n,
                format!("NumSegs = {segs}: Moorlab needs at least 2 segments (1 lumped mass)"),
            ));
        }
        let masses = segs - 1;
        let seg = length / segs as f64;
        let area = std::f64::consts::PI * t.d * t.d / 4.0;
        let damping = if t.ba < 0.0 {
            StructuralDamping {
                kind: DampingKind::Ratio,
                value: -t.ba,
            }
        } else {
            StructuralDamping {
                kind: DampingKind::Coefficient,
                value: t.ba / seg,
            }
        };
        rows.push(LineRows {
            line: n,
            kind: t.row,
            anchor: anchor.row,
            fairlead: fairlead.row,
        });
        out.push(Line {
            name: format!("line {}", out.len() + 1),
            attachment,
            anchor: [anchor.x, anchor.z + depth],
            length,
            diameter: t.d,
            mass_per_length: t.mass,
            modulus: if area > 0.0 { t.ea / area } else { 0.0 },
            masses,
            damping,
            cdn: t.cd,
            cdt: t.cd_ax,
            can: t.ca,
            cat: t.ca_ax,
            ..Line::default()
        });
    }
    if let Some(row) = vessel {
        // The vessel's reference point rests at the origin: so does G.
        s.buoy.position.x = 0.0;
        warnings.push(format!("line {row}: Vessel points are read relative to the vessel's reference point, on the buoy's axis at its still-water line; the buoy starts at x = 0 m"));
    }
    s.lines = out;
    let first = &s.lines[0];
    let area_per_node = first.diameter * first.length / (first.masses as f64 + 1.0);
    if let Some((_, k)) = option(&["kbot"]) {
        s.environment.seabed.stiffness = k * area_per_node;
    }
    if let Some((_, c)) = option(&["cbot"]) {
        s.environment.seabed.damping = c * area_per_node;
    }
    if let Some((_, mu)) = option(&["frictioncoefficient"]) {
        s.environment.seabed.friction = mu;
    }
    s.validate().map_err(|p| {
        let located: Vec<String> =
            p.0.iter()
                .map(|problem| match source_row(&problem.path, &rows, &options) {
                    // The modulus is derived: say from what the file gave.
                    Some(row) if problem.path.ends_with("].modulus") => format!(
                        "line {row}: {problem} (the modulus is the line type's EA / (π Diam²/4))"
                    ),
                    Some(row) => format!("line {row}: {problem}"),
                    None => format!("(the base scenario) {problem}"),
                })
                .collect();
        MoorDynError::File(format!(
            "the imported scenario has problems:\n{}",
            located.join("\n")
        ))
    })?;
    Ok((s, warnings))
}
