//! The closed-form catenaries (report §5 and Appendix A) against the
//! equations they solve.

mod common;

use moorlab::catenary::{ElasticCatenary, TouchdownCatenary};

const W: f64 = 1392.5; // submerged weight of the report's line (N/m)
const EA: f64 = 7.853_981_633_974_483e7; // E A0 of the report's line (N)

/// The shape satisfies the equilibrium of a hanging elastic line: with
/// T(s) = √(H² + V(s)²), V(s) = V − w (L − s), the strained tangent is
/// dx/ds = H/EA + H/T and dz/ds = V(s)/EA + V(s)/T.
#[test]
fn irvine_shape_satisfies_hanging_line_equilibrium() {
    let c = ElasticCatenary {
        length: 60.0,
        weight: W,
        ea: EA,
    };
    for &(h, v) in &[(2.29e4, 9.14e4), (5.0e4, 3.0e4), (1.0e4, 9.0e4)] {
        let (x0, z0) = c.position(h, v, 0.0);
        assert!(x0.abs() < 1e-12 && z0.abs() < 1e-12, "starts at the anchor");
        for i in 1..60 {
            let s = i as f64;
            let ds = 1e-4;
            let (xp, zp) = c.position(h, v, s + ds);
            let (xm, zm) = c.position(h, v, s - ds);
            let vs = v - W * (60.0 - s);
            let t = (h * h + vs * vs).sqrt();
            let dx = (xp - xm) / (2.0 * ds);
            let dz = (zp - zm) / (2.0 * ds);
            assert!((dx - (h / EA + h / t)).abs() < 1e-7, "dx/ds at s = {s}");
            assert!((dz - (vs / EA + vs / t)).abs() < 1e-7, "dz/ds at s = {s}");
            assert!((c.tension(h, v, s) - t).abs() < 1e-9 * t);
        }
    }
}

#[test]
fn irvine_end_matches_the_reports_equations_and_the_inverse_round_trips() {
    let c = ElasticCatenary {
        length: 60.0,
        weight: W,
        ea: EA,
    };
    for &(h, v) in &[
        (2.2908e4, 9.1435e4),
        (6.0e4, 5.0e4),
        (3.0e3, 8.4e4),
        (1.5e5, 2.0e5),
    ] {
        let (a, b) = c.end(h, v);
        let (ra, rb) = common::irvine_end(h, v, 60.0, W, EA);
        assert!((a - ra).abs() < 1e-9 && (b - rb).abs() < 1e-9);
        let (hs, vs) = c.solve_end_forces(a, b).unwrap();
        assert!(
            (hs - h).abs() < 1e-6 * h && (vs - v).abs() < 1e-6 * v,
            "({h}, {v}) came back as ({hs}, {vs})"
        );
    }
}

#[test]
fn irvine_inverse_reproduces_the_reports_h_and_v() {
    // §5: a = 28.8873, b = 50.3312 give H = 2.2908e4 N, V = 9.1435e4 N
    // (the report's w uses g = 9.81 and ρ = 1025 kg/m³).
    let w = common::submerged_weight(150.0, 0.1, 1025.0, 9.81);
    let c = ElasticCatenary {
        length: 60.0,
        weight: w,
        ea: EA,
    };
    let (h, v) = c.solve_end_forces(28.8873, 50.3312).unwrap();
    assert!((h - 2.2908e4).abs() < 0.001 * 2.2908e4, "H = {h}");
    assert!((v - 9.1435e4).abs() < 0.001 * 9.1435e4, "V = {v}");
}

#[test]
fn an_impossible_end_is_an_error() {
    let c = ElasticCatenary {
        length: 60.0,
        weight: W,
        ea: EA,
    };
    assert!(
        c.solve_end_forces(-1.0, 10.0).is_err(),
        "the top must be beyond the anchor"
    );
    assert!(c.solve_end_forces(f64::NAN, 10.0).is_err());
}

/// Appendix A against its own defining equations 79, 80 and 89: the
/// suspended length from eq. 80, the span from eq. 79, the scope from eq. 89.
#[test]
fn touchdown_scope_matches_eqs_79_80_89() {
    let cat = TouchdownCatenary {
        length: 150.0,
        weight: 918.75,
        height: 50.0,
    };
    for i in 1..40 {
        let h = cat.max_horizontal_force() * i as f64 / 40.0;
        let w = 918.75;
        // eq. 80 solved for Lo: (z0 w/H + 1)² = 1 + (w Lo/H)²
        let lo = (((50.0 * w / h + 1.0).powi(2) - 1.0).sqrt()) * h / w;
        let xo = h / w * (w * lo / h).asinh();
        let d = 150.0 - lo + xo;
        assert!((cat.scope(h) - d).abs() < 1e-9 * d, "H = {h}");
        assert!((cat.suspended_length(h) - lo).abs() < 1e-9 * lo);
        let back = cat.horizontal_force(d).unwrap();
        assert!((back - h).abs() < 1e-8 * h);
    }
    let (min, max) = cat.scope_range();
    assert!((min - 100.0).abs() < 1e-12);
    assert!(cat.horizontal_force(min - 1.0).is_err() && cat.horizontal_force(max + 1.0).is_err());
    let curve = cat.load_excursion_curve(20);
    assert!(
        curve.windows(2).all(|p| p[1].0 > p[0].0 && p[1].1 > p[0].1),
        "H rises with scope"
    );
}

#[test]
fn touchdown_profile_is_tangent_to_the_seabed_and_reaches_the_fairlead() {
    let cat = TouchdownCatenary {
        length: 150.0,
        weight: 918.75,
        height: 50.0,
    };
    let h = 6.0e4;
    let p = cat.profile(h, 200);
    let last = p.last().unwrap();
    assert!((last.0 - cat.scope(h)).abs() < 1e-9 && (last.1 - 50.0).abs() < 1e-9);
    let slope = (p[2].1 - p[1].1) / (p[2].0 - p[1].0);
    assert!(
        p[1].1 == 0.0 && slope < 0.01,
        "leaves the seabed tangentially (slope {slope})"
    );
}
