//! Nested iteration: a mooring solved first with fewer masses a line, its
//! shape interpolated as the start on the finer level; and the full start
//! from the catenaries, through the homotopy when Newton stalls
//! (docs/model.md, "Statics").

use nalgebra::{Vector2, Vector3};

use super::checks::check_grounded_sink;
use super::continuation::{attempt, continuation, soft_floors, Condensed, Homotopy};
use super::lumped::{scales, tolerances, Solver};
use super::settle::{line_shape, place_lines, settle_body};
use super::{StaticError, StaticOptions};
use crate::physics::body::BodyModel;
use crate::physics::Model;

/// Lines with more masses than this are first solved on a coarser level.
const COARSEST: usize = 24;
/// Newton iterations allowed from an interpolated coarse solution: it is
/// close, but a slack chain's kinks are crossed a few masses at a time.
pub(super) const REFINE_ITERATIONS: usize = 400;
/// Each coarser level has about this many times fewer masses a line.
const COARSENING: usize = 4;

/// The coordinates `q` of an equilibrium and the Newton iterations it took
/// (over every level and stage).
///
/// Nested iteration: when a line has more than [`COARSEST`] masses the same
/// mooring is solved with [`COARSENING`] times fewer, and its shape,
/// interpolated along the lines, is the start of Newton's method here. The
/// coarse solution already knows which parts of each line are taut, slack
/// or on the seabed, and what the current does to them, which no closed
/// form does; what is left is a correction of a segment's size. When that
/// fails, or on the coarsest level, the full start from the catenaries.
pub(super) fn equilibrium(
    sys: &Model,
    pose: Vector3<f64>,
    hold_body: bool,
    opts: StaticOptions,
) -> Result<(Vec<f64>, usize), StaticError> {
    let mut iterations = 0;
    if sys.lines.iter().any(|l| l.n > COARSEST) {
        let counts: Vec<usize> = sys
            .lines
            .iter()
            .map(|l| {
                if l.n > COARSEST {
                    l.n.div_ceil(COARSENING).max(COARSEST / 2)
                } else {
                    l.n
                }
            })
            .collect();
        let coarse = sys.with_line_masses(&counts);
        if let Ok((qc, it)) = equilibrium(&coarse, pose, hold_body, opts) {
            iterations += it;
            let (q, it) = refine_to(&coarse, &qc, sys, hold_body, opts);
            iterations += it;
            if let Some(q) = q {
                return Ok((q, iterations));
            }
        }
    }
    let (q, it) = from_catenaries(sys, pose, hold_body, opts)?;
    Ok((q, iterations + it))
}

/// The equilibrium of `fine` by Newton's method from the solution `qc` of
/// its coarser level, interpolated; when that fails, through a level
/// halfway (twice the coarse masses) first. `None` when no route works.
fn refine_to(
    coarse: &Model,
    qc: &[f64],
    fine: &Model,
    hold_body: bool,
    opts: StaticOptions,
) -> (Option<Vec<f64>>, usize) {
    let mut q = refine(coarse, qc, fine);
    let mut sys = fine.clone();
    let (scale, max_move) = scales(&sys);
    let mut solver = Solver::new(&mut sys, hold_body, scale);
    let tol = tolerances(&solver, &q, opts.tolerance);
    let result = solver.newton(&mut q, REFINE_ITERATIONS, &tol, &max_move);
    let mut iterations = match result {
        Ok(it) => return (Some(q), it),
        Err(it) => it,
    };
    let halfway: Vec<usize> = coarse
        .lines
        .iter()
        .zip(&fine.lines)
        .map(|(c, f)| (2 * c.n).min(f.n))
        .collect();
    let middle = coarse.with_line_masses(&halfway);
    // A composite line's sections round their shares of the masses: the
    // level asked for halfway may come out as the fine or the coarse one,
    // and going through it again would never end.
    let same = |a: &Model, b: &Model| a.lines.iter().zip(&b.lines).all(|(x, y)| x.n == y.n);
    if same(&middle, fine) || same(&middle, coarse) {
        return (None, iterations);
    }
    let (qm, it) = refine_to(coarse, qc, &middle, hold_body, opts);
    iterations += it;
    let Some(qm) = qm else {
        return (None, iterations);
    };
    let (q, it) = refine_to(&middle, &qm, fine, hold_body, opts);
    (q, iterations + it)
}

/// The coordinates of `fine` interpolated from the solution `qc` of its
/// coarse level: the same pose, each mass placed at its arc length along
/// the coarse line's polygon.
fn refine(coarse: &Model, qc: &[f64], fine: &Model) -> Vec<f64> {
    let mut q = vec![0.0; fine.dof()];
    q[..3].copy_from_slice(&qc[..3]);
    let pose = Vector3::new(qc[0], qc[1], qc[2]);
    let pose = if coarse.body_is_prescribed() {
        coarse.body_pose(0.0, &vec![0.0; 2 * coarse.dof()])
    } else {
        pose
    };
    for (i, (cl, fl)) in coarse.lines.iter().zip(&fine.lines).enumerate() {
        let point = |j: usize| -> Vector2<f64> {
            match j {
                0 => BodyModel::point(&pose, &cl.attachment).0,
                j if j > cl.n => cl.far_end(0.0).0,
                j => coarse.layout().node(qc, i, j - 1),
            }
        };
        // Catmull–Rom through the coarse points (mirrored past the ends):
        // a polygon would cut each corner short by more than a taut
        // segment's stretch near touchdown, leaving those segments slack.
        let ghost = |j: isize| -> Vector2<f64> {
            let last = cl.n as isize + 1;
            match j {
                j if j < 0 => point(0) * 2.0 - point(1),
                j if j > last => point(cl.n + 1) * 2.0 - point(cl.n),
                j => point(j as usize),
            }
        };
        // Fine and coarse points matched by unstretched arc length.
        let coarse_arc: Vec<f64> = (0..=cl.n + 1)
            .map(|j| cl.arc_length(j) / cl.length())
            .collect();
        let (mean_fine, mean_coarse) = (
            fl.length() / (fl.n + 1) as f64,
            cl.length() / (cl.n + 1) as f64,
        );
        for k in 0..fl.n {
            let s = fl.arc_length(k + 1) / fl.length();
            let j = coarse_arc[1..=cl.n].partition_point(|&a| a <= s);
            let t = (s - coarse_arc[j]) / (coarse_arc[j + 1] - coarse_arc[j]);
            let j = j as isize;
            let [p0, p1, p2, p3] = [ghost(j - 1), ghost(j), ghost(j + 1), ghost(j + 2)];
            let p = (p1 * 2.0
                + (p2 - p0) * t
                + (p0 * 2.0 - p1 * 5.0 + p2 * 4.0 - p3) * (t * t)
                + (p1 * 3.0 - p0 - p2 * 3.0 + p3) * (t * t * t))
                * 0.5;
            // A mass resting on the seabed sinks in by its weight over the
            // per-mass stiffness: a finer mass sinks in proportionally less.
            let z = if p.y < 0.0 {
                p.y * mean_fine / mean_coarse
            } else {
                p.y
            };
            fine.layout().set_node(&mut q, i, k, Vector2::new(p.x, z));
        }
    }
    q
}

/// The full start: the buoy settled on the lines' catenaries, the masses
/// placed on them, Newton, and the homotopy when Newton stalls.
fn from_catenaries(
    sys: &Model,
    mut pose: Vector3<f64>,
    hold_body: bool,
    opts: StaticOptions,
) -> Result<(Vec<f64>, usize), StaticError> {
    let mut sys = sys.clone();
    let m = sys.dof();
    let mut iterations = 0;
    if !hold_body {
        let (settled, it) = settle_body(&sys, pose)?;
        pose = settled;
        iterations += it;
    }
    check_grounded_sink(&sys, &pose)?;
    let (scale, max_move) = scales(&sys);
    let soft = soft_floors(&sys);
    let mut solver = Solver::new(&mut sys, hold_body, scale);
    let mut q = vec![0.0; m];
    q[..3].copy_from_slice(pose.as_slice());
    // Straight to the real stiffness from the catenaries; the homotopy when
    // that stalls.
    let path = Homotopy {
        soft: &soft,
        floor: soft.iter().copied().fold(1.0f64, f64::min),
    };
    let direct = attempt(&mut solver, &mut q, &path, 1.0, true, &max_move, opts);
    iterations += match direct {
        Ok(it) | Err(it) => it,
    };
    let converged = direct.is_ok() || {
        let (ok, it) = continuation(&mut solver, &mut q, pose, &path, &max_move, opts);
        iterations += it;
        ok
    };
    path.apply(&mut solver, 1.0);

    if converged {
        return Ok((q, iterations));
    }
    if !hold_body {
        let (found, it) = Condensed::new(solver.sys, opts).solve(pose);
        iterations += it;
        if let Some(found) = found {
            return Ok((found, iterations));
        }
    }
    // Report the out-of-balance force of the closed-form start.
    place_lines(solver.sys, &pose, &mut q);
    let mut r = Vec::new();
    solver.residual(&q, &mut r);
    let (worst, wi) = solver.worst(&r);
    Err(StaticError::NotConverged {
        iterations,
        residual: worst * solver.scale[wi],
        worst: solver.sys.layout().coordinate(wi).to_string(),
        why: diagnosis(solver.sys, &q, hold_body),
    })
}

/// Why a mooring may have no balance the solver can reach, in words, from
/// its closed-form start `q`, and what to change.
fn diagnosis(sys: &Model, q: &[f64], hold_body: bool) -> String {
    let rho = sys.sea.density;
    let advice = if hold_body {
        ""
    } else {
        " To start a run anyway, set solver.start = \"position\": the buoy is held at buoy.position while its lines settle, and the run finds the rest."
    };
    if let Some((i, l)) = sys.lines.iter().enumerate().find_map(|(i, l)| {
        l.segments
            .iter()
            .find(|s| s.mass_per_length < rho * s.area)
            .map(|s| (i, s))
    }) {
        return format!(
            "Line {} is lighter than the water it displaces ({:.4} kg/m against {:.4} kg/m): it floats up towards the surface, and a segment lying along the surface has, in this model, all its buoyancy just below it and none just above (its wetted fraction is taken from its ends' depths, not its cross-section), so the masses there find no balance, the buoy free or held. Give lines[{}].mass_per_length above {:.4} kg/m, or a smaller lines[{}].diameter",
            i + 1,
            l.mass_per_length,
            rho * l.area,
            i,
            rho * l.area,
            i
        );
    }
    let current = sys.sea.current.speed_and_shear(0.0).0;
    let layout = sys.layout();
    let grounded =
        (0..layout.lines()).find(|&i| (0..layout.masses(i)).any(|k| layout.node(q, i, k).y <= 0.0));
    if let (Some(i), true) = (grounded, current != 0.0) {
        let length = sys.lines[i].length();
        return format!(
            "The current ({current} m/s at the seabed) drags line {}'s part on the seabed, where nothing but its anchor holds it (statics have no friction): the buoy would drift until the line streams from its anchor, up to {length:.0} m away, and no balance was reached on the way.{advice}",
            i + 1
        );
    }
    if let Some(why) = slack_on_the_seabed(sys, q, hold_body) {
        return why;
    }
    format!(
        "Newton's method, its homotopy and the search of the buoy's pose all stalled: a line may be near-inextensible and just taut, or sit on a kink of the seabed.{advice}"
    )
}

/// A line whose closed-form start at `q` lies partly on the seabed with
/// no horizontal tension: nothing pulls its grounded part taut (statics
/// have no friction), so its masses there have no one place to rest; and
/// a free buoy held sideways by no line could rest anywhere above it.
fn slack_on_the_seabed(sys: &Model, q: &[f64], hold_body: bool) -> Option<String> {
    let pose = Vector3::new(q[0], q[1], q[2]);
    let (rho, g) = (sys.sea.density, sys.sea.gravity);
    let layout = sys.layout();
    let slack: Vec<usize> = (0..layout.lines())
        .filter(|&i| {
            let line = &sys.lines[i];
            let weight = line.mean_weight_in_water(rho, g) * line.length();
            let grounded = (0..layout.masses(i)).any(|k| layout.node(q, i, k).y <= 0.0);
            grounded && line_shape(sys, i, &pose).0.horizontal <= 1e-6 * weight
        })
        .collect();
    let &first = slack.first()?;
    let advice = if !hold_body && slack.len() == layout.lines() {
        "Nor does any line hold the buoy sideways: at rest it could float anywhere above the grounded part. Add a line pulling the other way, or hold the buoy (solver.start = \"position\") at a buoy.position that pulls the line taut".to_string()
    } else {
        format!("Pull the line taut: move lines[{first}].anchor farther from the buoy, or shorten the line")
    };
    Some(format!(
        "Line {} lies slack on the seabed: at rest its closed-form shape has no horizontal tension, so nothing pulls its grounded part taut (statics have no seabed friction) and its masses there have no one place to rest. {advice}",
        first + 1,
    ))
}
