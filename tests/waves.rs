//! Stokes second-order kinematics against the textbook formulas (docs/model.md,
//! "Waves and current"), the dispersion relation, the material derivative
//! against finite differences along a particle path, and no fluid above the
//! instantaneous surface.

use moorlab::physics::fluid::WaveTrain;
use moorlab::physics::fluid::{CurrentProfile, Sea, SeaMemo};
use moorlab::physics::spectrum::{IrregularSea, Spectrum};
use moorlab::physics::waves::{wavenumber, StokesWave};

const G: f64 = 9.81;

/// The docs/model.md formulas, written out directly with cosh/sinh.
fn stokes_reference(h: f64, k: f64, omega: f64, d: f64, x: f64, z: f64, t: f64) -> (f64, f64, f64) {
    let psi = k * x - omega * t;
    let s = z;
    let kd = k * d;
    let eta = h / 2.0 * psi.cos()
        + k * h * h / 16.0 * kd.cosh() * (2.0 + (2.0 * kd).cosh()) / kd.sinh().powi(3)
            * (2.0 * psi).cos();
    let u = h / 2.0 * omega * (k * s).cosh() / kd.sinh() * psi.cos()
        + 3.0 / 16.0 * omega * k * h * h * (2.0 * k * s).cosh() / kd.sinh().powi(4)
            * (2.0 * psi).cos();
    let w = h / 2.0 * omega * (k * s).sinh() / kd.sinh() * psi.sin()
        + 3.0 / 16.0 * omega * k * h * h * (2.0 * k * s).sinh() / kd.sinh().powi(4)
            * (2.0 * psi).sin();
    (eta, u, w)
}

fn stokes(sea: &Sea) -> &StokesWave {
    match &sea.wave {
        Some(WaveTrain::Stokes(w)) => w,
        _ => panic!("a Stokes sea"),
    }
}

fn appendix_b_sea() -> Sea {
    Sea {
        depth: 50.0,
        density: 1025.0,
        gravity: G,
        wave: Some(WaveTrain::Stokes(StokesWave::new(
            3.0,
            std::f64::consts::TAU / 7.0,
            50.0,
            G,
            0.0,
            1.0,
        ))),
        current: CurrentProfile::default(),
    }
}

#[test]
fn dispersion_relation_holds_from_shallow_to_deep_water() {
    for &(period, depth) in &[(7.0, 50.0), (12.0, 10.0), (4.0, 2000.0), (20.0, 5.0)] {
        let omega = std::f64::consts::TAU / period;
        let k = wavenumber(omega, depth, G);
        let lhs = omega * omega;
        let rhs = G * k * (k * depth).tanh();
        assert!(
            (lhs - rhs).abs() < 1e-12 * lhs,
            "T = {period} s, d = {depth} m"
        );
    }
    // Appendix B: T = 7 s in 50 m of water is the report's 76 m wave.
    let lambda = std::f64::consts::TAU / wavenumber(std::f64::consts::TAU / 7.0, 50.0, G);
    assert!((lambda - 76.0).abs() < 0.6, "λ = {lambda}");
}

#[test]
fn elevation_and_velocity_match_the_stokes_formulas() {
    let sea = appendix_b_sea();
    let w = stokes(&sea);
    for &(x, z, t) in &[
        (0.0, 45.0, 0.0),
        (13.0, 30.0, 1.7),
        (-40.0, 5.0, 3.3),
        (61.0, 49.0, 6.1),
    ] {
        let (eta, u, wz) = stokes_reference(3.0, w.k, w.omega, 50.0, x, z, t);
        assert!((w.elevation(x, t) - eta).abs() < 1e-12, "η at ({x}, {t})");
        let f = w.field(x, z, t);
        assert!(
            (f.u - u).abs() < 1e-12 && (f.w - wz).abs() < 1e-12,
            "velocity at ({x}, {z}, {t})"
        );
    }
}

#[test]
fn a_wave_towards_minus_x_is_the_mirror_image() {
    let plus = StokesWave::new(2.0, 0.9, 30.0, G, 0.3, 1.0);
    let minus = StokesWave::new(2.0, 0.9, 30.0, G, 0.3, -1.0);
    for &(x, z, t) in &[(5.0, 20.0, 1.0), (-12.0, 28.0, 4.0)] {
        let (a, b) = (plus.field(x, z, t), minus.field(-x, z, t));
        assert!((a.u + b.u).abs() < 1e-12 && (a.w - b.w).abs() < 1e-12);
        assert!((plus.elevation(x, t) - minus.elevation(-x, t)).abs() < 1e-12);
    }
}

#[test]
fn material_acceleration_matches_finite_difference_along_a_particle_path() {
    let memo = &mut SeaMemo::default();
    let mut sea = appendix_b_sea();
    sea.current = CurrentProfile::piecewise(vec![(0.0, 0.2), (50.0, 1.0)]);
    let h = 1e-5;
    // The last point lies inside a ramp-up of the wave, where ∂U/∂t gains ṙ U.
    let mut ramped = sea.clone();
    if let Some(WaveTrain::Stokes(w)) = ramped.wave.as_mut() {
        w.ramp_time = 14.0;
    }
    for (sea, &(x, z, t)) in [
        (&sea, &(3.0, 40.0, 0.5)),
        (&sea, &(20.0, 25.0, 2.0)),
        (&sea, &(-7.0, 46.0, 5.0)),
        (&ramped, &(4.0, 44.0, 6.0)),
    ] {
        let k = sea.kinematics(memo, x, z, t).unwrap();
        let v = k.velocity;
        // DU/Dt ≈ [U(x + U h, z + W h, t + h) − U(x − U h, z − W h, t − h)] / 2h
        let fwd = sea
            .kinematics(memo, x + v.x * h, z + v.y * h, t + h)
            .unwrap()
            .velocity;
        let bwd = sea
            .kinematics(memo, x - v.x * h, z - v.y * h, t - h)
            .unwrap()
            .velocity;
        let fd = (fwd - bwd) / (2.0 * h);
        assert!(
            (k.acceleration - fd).norm() < 1e-6 * (1.0 + fd.norm()),
            "at ({x}, {z}, {t}): {:?} vs {fd:?}",
            k.acceleration
        );
    }
}

#[test]
fn there_is_no_fluid_above_the_instantaneous_surface() {
    let memo = &mut SeaMemo::default();
    let sea = appendix_b_sea();
    let w = stokes(&sea);
    for i in 0..50 {
        let x = i as f64 * 1.7;
        let t = i as f64 * 0.31;
        let surface = 50.0 + w.elevation(x, t);
        assert!(sea.kinematics(memo, x, surface + 1e-6, t).is_none());
        assert!(sea.kinematics(memo, x, surface - 1e-6, t).is_some());
    }
    // Trough: MSL itself is dry under a trough.
    let trough_t = 3.5; // half a period after the crest at x = 0
    assert!(50.0 + w.elevation(0.0, trough_t) < 50.0);
    assert!(sea.kinematics(memo, 0.0, 49.9, trough_t).is_none());
}

#[test]
fn current_profile_interpolates_and_holds_beyond_its_ends() {
    let c = CurrentProfile::piecewise(vec![(10.0, 0.5), (40.0, 1.1)]);
    assert_eq!(c.speed_and_shear(0.0), (0.5, 0.0));
    let (u, s) = c.speed_and_shear(25.0);
    assert!((u - 0.8).abs() < 1e-12 && (s - 0.02).abs() < 1e-12);
    assert_eq!(c.speed_and_shear(60.0), (1.1, 0.0));
}

/// Miche's limit: a 6 s wave in 50 m of water (λ from the dispersion
/// relation, computed here) breaks above 0.142·tanh(kd)·λ; the scenario
/// is refused at its height beyond it, and runs just below it.
#[test]
fn a_regular_wave_past_its_breaking_height_is_refused() {
    let k = wavenumber(std::f64::consts::TAU / 6.0, 50.0, G);
    let limit = 0.142 * (k * 50.0).tanh() * std::f64::consts::TAU / k;
    let wave = |h: f64| StokesWave::new(h, std::f64::consts::TAU / 6.0, 50.0, G, 0.0, 1.0);
    assert!((wave(1.0).breaking_height() - limit).abs() < 1e-9 * limit);
    assert!(!wave(0.99 * limit).breaks() && wave(1.01 * limit).breaks());
    let scenario = |h: f64| {
        moorlab::check::from_json(&format!(
            r#"{{"waves":{{"kind":"stokes2","height":{h},"period":6}}}}"#
        ))
    };
    assert!(scenario(0.99 * limit).is_ok());
    let err = scenario(5.0 * limit).expect_err("breaks").to_string();
    assert!(err.starts_with("waves.height = "), "{err}");
    assert!(err.contains(&format!("breaks above {limit:.3} m")), "{err}");
}

#[test]
fn validity_warnings_flag_long_waves() {
    let ok = StokesWave::new(3.0, std::f64::consts::TAU / 7.0, 50.0, G, 0.0, 1.0);
    assert!(ok.validity_warnings().is_empty());
    let long = StokesWave::new(1.0, std::f64::consts::TAU / 20.0, 8.0, G, 0.0, 1.0);
    assert!(long
        .validity_warnings()
        .iter()
        .any(|w| w.contains("Ursell")));
}

// ---- Irregular seas -------------------------------------------------------

fn jonswap_sea(seed: u64) -> Sea {
    let mut irregular = IrregularSea::new(
        Spectrum::Jonswap { gamma: 3.3 },
        4.0,
        9.0,
        50.0,
        G,
        1.0,
        seed,
        128,
    );
    irregular.ramp_time = 0.0;
    Sea {
        depth: 50.0,
        density: 1025.0,
        gravity: G,
        wave: Some(WaveTrain::Irregular(irregular)),
        current: CurrentProfile::default(),
    }
}

fn irregular(sea: &Sea) -> &IrregularSea {
    match &sea.wave {
        Some(WaveTrain::Irregular(w)) => w,
        _ => panic!("an irregular sea"),
    }
}

/// ∫ S(ω) dω by the trapezoid rule on a fine grid.
fn spectral_moment(spectrum: Spectrum, hs: f64, wp: f64, lo: f64, hi: f64) -> f64 {
    let n = 200_000;
    let dw = (hi - lo) / n as f64;
    (0..=n)
        .map(|i| {
            let w = lo + i as f64 * dw;
            let weight = if i == 0 || i == n { 0.5 } else { 1.0 };
            weight * spectrum.density(w, hs, wp) * dw
        })
        .sum()
}

#[test]
fn both_spectra_carry_the_energy_of_their_significant_height() {
    // m0 = Hs²/16 exactly for Pierson–Moskowitz; the JONSWAP normalisation
    // 1 − 0.287 ln γ holds it to within about 1% (DNV-RP-C205).
    let (hs, wp) = (4.0, std::f64::consts::TAU / 9.0);
    for (spectrum, tol) in [
        (Spectrum::PiersonMoskowitz, 1e-4),
        (Spectrum::Jonswap { gamma: 3.3 }, 0.02),
        (Spectrum::Jonswap { gamma: 1.0 }, 1e-4),
    ] {
        let m0 = spectral_moment(spectrum, hs, wp, 1e-3, 40.0 * wp);
        let want = hs * hs / 16.0;
        assert!(
            (m0 / want - 1.0).abs() < tol,
            "{spectrum:?}: m0 = {m0}, Hs²/16 = {want}"
        );
    }
    // γ = 1 is Pierson–Moskowitz.
    let (a, b) = (
        Spectrum::PiersonMoskowitz.density(0.8, hs, wp),
        Spectrum::Jonswap { gamma: 1.0 }.density(0.8, hs, wp),
    );
    assert!((a - b).abs() < 1e-12 * a);
}

#[test]
fn a_realised_sea_has_the_spectrum_variance_and_its_seed_fixes_it() {
    let memo = &mut SeaMemo::default();
    let sea = jonswap_sea(7);
    let w = irregular(&sea);
    let wp = std::f64::consts::TAU / 9.0;
    // The components carry the spectrum's energy between 0.5 ωp and 3 ωp.
    let band = spectral_moment(
        Spectrum::Jonswap { gamma: 3.3 },
        4.0,
        wp,
        0.5 * wp,
        3.0 * wp,
    );
    assert!(
        (w.variance() / band - 1.0).abs() < 0.03,
        "Σa²/2 = {} vs ∫S = {band}",
        w.variance()
    );
    assert!(
        band > 0.97 * 4.0 * 4.0 / 16.0,
        "the band holds nearly all of Hs²/16 = 1 m²: {band}"
    );
    // Three hours at one point: the sample variance of the elevation.
    let samples: Vec<f64> = (0..43_200)
        .map(|i| w.elevation(memo, 0.0, i as f64 * 0.25))
        .collect();
    let mean = samples.iter().sum::<f64>() / samples.len() as f64;
    let var = samples.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / samples.len() as f64;
    assert!(
        mean.abs() < 0.05 && (var / w.variance() - 1.0).abs() < 0.05,
        "mean {mean}, variance {var} vs {}",
        w.variance()
    );
    println!(
        "Hs from 4σ of 3 h of elevation: {:.3} m (asked 4 m)",
        4.0 * var.sqrt()
    );
    // Same seed, same sea; another seed, another sea.
    assert_eq!(jonswap_sea(7), sea);
    assert!(
        (irregular(&jonswap_sea(8)).elevation(memo, 3.0, 10.0) - w.elevation(memo, 3.0, 10.0))
            .abs()
            > 1e-6
    );
}

#[test]
fn irregular_kinematics_are_airy_at_depth_and_their_derivatives_hold_along_a_path() {
    let memo = &mut SeaMemo::default();
    let sea = jonswap_sea(3);
    let w = irregular(&sea);
    // Deep below the surface the stretching hardly matters: compare with
    // linear theory summed by hand, at the stretched height.
    let (x, z, t) = (5.0, 10.0, 40.0);
    let surface = w.surface(memo, x, t);
    let s = z * 50.0 / (50.0 + surface.0);
    let u: f64 = w
        .components()
        .iter()
        .map(|c| {
            c.amplitude * c.omega * (c.k * s).cosh() / (c.k * 50.0).sinh()
                * (c.k * x - c.omega * t + c.phase).cos()
        })
        .sum();
    let f = sea.kinematics(memo, x, z, t).unwrap();
    assert!((f.velocity.x - u).abs() < 1e-10, "{} vs {u}", f.velocity.x);
    // Material derivative against central differences along the particle's
    // path, near the surface where the stretching acts.
    let h = 1e-5;
    for &(x, t) in &[(0.0, 12.0), (17.0, 33.3), (-25.0, 71.0)] {
        let z = 50.0 + w.elevation(memo, x, t) - 0.8;
        let k = sea.kinematics(memo, x, z, t).unwrap();
        let v = k.velocity;
        let fwd = sea
            .kinematics(memo, x + v.x * h, z + v.y * h, t + h)
            .unwrap()
            .velocity;
        let bwd = sea
            .kinematics(memo, x - v.x * h, z - v.y * h, t - h)
            .unwrap()
            .velocity;
        let fd = (fwd - bwd) / (2.0 * h);
        assert!(
            (k.acceleration - fd).norm() < 1e-5 * (1.0 + fd.norm()),
            "at ({x}, {z}, {t}): {:?} vs {fd:?}",
            k.acceleration
        );
        let surface = 50.0 + w.elevation(memo, x, t);
        assert!(
            sea.kinematics(memo, x, surface + 1e-6, t).is_none(),
            "no fluid above the surface"
        );
    }
}

#[test]
fn steep_or_depth_limited_irregular_seas_are_flagged() {
    let steep = IrregularSea::new(Spectrum::PiersonMoskowitz, 8.0, 6.0, 50.0, G, 1.0, 1, 32);
    assert!(
        steep
            .validity_warnings(G)
            .iter()
            .any(|w| w.contains("exceeds 1/15")),
        "{:?}",
        steep.validity_warnings(G)
    );
    let shallow = IrregularSea::new(Spectrum::PiersonMoskowitz, 3.0, 15.0, 3.5, G, 1.0, 1, 32);
    let warnings = shallow.validity_warnings(G);
    assert!(
        warnings.iter().any(|w| w.contains("0.78 × depth"))
            && warnings.iter().any(|w| w.contains("shallow water")),
        "{warnings:?}"
    );
    assert!(IrregularSea::new(
        Spectrum::Jonswap { gamma: 3.3 },
        4.0,
        9.0,
        50.0,
        G,
        1.0,
        1,
        32
    )
    .validity_warnings(G)
    .is_empty());
}

/// A Stokes sea on a uniform current `u` (m/s), Doppler-shifted or
/// superposed as the report does.
fn on_current(height: f64, period: f64, depth: f64, direction: f64, u: f64, doppler: bool) -> Sea {
    let current = CurrentProfile::uniform(u);
    let still = StokesWave::new(
        height,
        std::f64::consts::TAU / period,
        depth,
        G,
        0.4,
        direction,
    );
    let wave = if doppler {
        let (k, intrinsic) = current
            .doppler(still.omega, direction, depth, G)
            .expect("not blocked");
        still.on_current(k, intrinsic, G)
    } else {
        still
    };
    Sea {
        depth,
        density: 1025.0,
        gravity: G,
        wave: Some(WaveTrain::Stokes(wave)),
        current,
    }
}

/// The kinematic free-surface condition of the combined field,
/// `∂η/∂t + (U + u) ∂η/∂x = w` on `z = d + η`, by central differences of the
/// elevation: the largest residue over a wavelength (m/s).
fn kinematic_residue(sea: &Sea) -> f64 {
    let memo = &mut SeaMemo::default();
    let w = stokes(sea);
    let (dx, dt) = (1e-4, 1e-5);
    (0..48)
        .map(|i| {
            let (x, t) = (i as f64 * w.wavelength() / 48.0, 1.3);
            let eta = |x: f64, t: f64| w.elevation(x, t);
            let eta_t = (eta(x, t + dt) - eta(x, t - dt)) / (2.0 * dt);
            let eta_x = (eta(x + dx, t) - eta(x - dx, t)) / (2.0 * dx);
            let k = sea
                .kinematics(memo, x, sea.depth + eta(x, t) - 1e-12, t)
                .expect("wet at the surface");
            (eta_t + k.velocity.x * eta_x - k.velocity.y).abs()
        })
        .fold(0.0, f64::max)
}

/// Waves on a current (docs/model.md, "Waves and current"): the Doppler
/// shift makes the combined field satisfy the free-surface condition to the
/// order of Stokes' theory (halving H divides the residue by about eight);
/// superposing the still-water wave on the current breaks it at first order.
#[test]
fn waves_on_a_current_satisfy_the_free_surface_condition() {
    for (u, direction) in [(1.0, 1.0), (1.0, -1.0), (-0.6, 1.0)] {
        let big = kinematic_residue(&on_current(1.0, 7.0, 50.0, direction, u, true));
        let small = kinematic_residue(&on_current(0.5, 7.0, 50.0, direction, u, true));
        let report = kinematic_residue(&on_current(1.0, 7.0, 50.0, direction, u, false));
        let w = on_current(1.0, 7.0, 50.0, direction, u, true);
        let wave = stokes(&w);
        // ω − σ k U = √(g k tanh kd).
        let lhs = wave.omega - direction * wave.k * u;
        assert!((lhs - (G * wave.k * (wave.k * 50.0).tanh()).sqrt()).abs() < 1e-12 * lhs);
        assert!((wave.intrinsic - lhs).abs() < 1e-12 * lhs);
        println!("U = {u} m/s, σ = {direction}: residue {big:.2e} m/s (H = 1 m), {small:.2e} (H = 0.5 m), ratio {:.2}; superposed {report:.2e}", big / small);
        assert!(big / small > 6.5, "ratio {}", big / small);
        assert!(big < 0.1 * report, "Doppler {big} vs superposed {report}");
    }
}

/// The current weighted by the wave: uniform, the speed itself; a linear
/// shear `U0 + S z'` (z' below the surface) in deep water, `U0 − S/(2k)`
/// (Stewart and Joy 1974).
#[test]
fn the_current_a_wave_feels_is_its_profile_weighted_by_its_decay() {
    let depth = 200.0;
    let uniform = CurrentProfile::piecewise(vec![(0.0, 0.7), (depth, 0.7)]);
    assert!((uniform.felt_by(0.08, depth) - 0.7).abs() < 1e-12);
    let (u0, shear) = (1.0, 0.02);
    let sheared = CurrentProfile::piecewise(vec![(0.0, u0 - shear * depth), (depth, u0)]);
    for k in [0.05, 0.2, 1.0] {
        let felt = sheared.felt_by(k, depth);
        assert!(
            (felt - (u0 - shear / (2.0 * k))).abs() < 1e-9,
            "k = {k}: {felt}"
        );
    }
}

/// An opposing current faster than a wave's group velocity blocks it: the
/// scenario is refused at the current's field, with the limit; just below
/// the limit the wave exists, much shortened.
#[test]
fn a_current_that_blocks_the_waves_is_refused_by_name() {
    let mut s = moorlab::scenario::preset("report-appendix-b").unwrap();
    s.current.interaction = moorlab::scenario::WaveCurrent::Doppler;
    s.current.speed = -3.0;
    let err =
        moorlab::check::validate(&s).expect_err("a 3 m/s current against 7 s waves blocks them");
    let text = err.to_string();
    println!("{text}");
    assert!(text.starts_with("current.speed = -3: a current of 3.000 m/s against waves of period 7.000 s blocks them"), "{text}");
    let limit: f64 = text
        .split("at most ")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    // The limit is a quarter of the still-water phase speed in deep water
    // (kd ≈ 4 here: within 1%).
    let c0 = G * 7.0 / std::f64::consts::TAU;
    assert!(
        (limit - c0 / 4.0).abs() < 0.01 * c0,
        "{limit} vs {}",
        c0 / 4.0
    );
    s.current.speed = -0.98 * limit;
    assert!(moorlab::check::validate(&s).is_ok());
}

/// A wave given by its wavelength keeps that wavelength on the current: it
/// is blocked where the current opposes it faster than its energy travels
/// through the water, its group velocity at that wavenumber (here in 50 m of
/// water, computed in the test from the dispersion relation), and refused at
/// the current's field; just slower, it runs.
#[test]
fn a_current_that_blocks_waves_given_by_their_wavelength_is_refused() {
    let (depth, lambda) = (50.0, 76.4);
    let k = std::f64::consts::TAU / lambda;
    let th = (k * depth).tanh();
    let sigma = (G * k * th).sqrt();
    let group = G * (th + k * depth * (1.0 - th * th)) / (2.0 * sigma);
    let scenario = |speed: f64| {
        moorlab::check::from_json(&format!(
            r#"{{"waves":{{"kind":"stokes2","height":3,"wavelength":{lambda}}},"current":{{"speed":{speed},"interaction":"doppler"}}}}"#
        ))
    };
    assert!(scenario(-0.99 * group).is_ok(), "just below the limit");
    let err = scenario(-1.01 * group).expect_err("blocked").to_string();
    assert!(err.contains("current.speed ="), "{err}");
    assert!(
        err.contains("waves of wavelength 76.400 m blocks them"),
        "{err}"
    );
    assert!(
        err.contains(&format!("{group:.3} m/s relative to the water")),
        "{err}"
    );
    // A current along the waves never blocks them.
    assert!(scenario(1.01 * group).is_ok());
}

/// In an irregular sea an opposing current blocks the shortest components
/// only: they are left out with a warning that says how much of the sea
/// they held (the storm lesson at Tp = 5 s against 1 m/s still runs); a
/// current that blocks them all is refused.
#[test]
fn an_opposing_current_leaves_out_the_components_it_blocks() {
    let mut s = moorlab::scenario::preset("jonswap-sea").unwrap();
    s.waves.peak_period = 5.0;
    s.current.speed = -1.0;
    assert!(moorlab::check::validate(&s).is_ok());
    let sea = moorlab::physics::system::sea_of(&s);
    let warnings = sea.wave.as_ref().unwrap().validity_warnings(G);
    let sea = irregular(&sea);
    // Deep water: blocked where g/(4ω) < 1 m/s, ω > g/4 = 2.45 rad/s.
    let limit = G / 4.0;
    assert!(sea.blocked.count > 0 && sea.components().iter().all(|c| c.omega < limit * 1.01));
    assert!(sea.blocked.longest_period < std::f64::consts::TAU / limit * 1.01);
    println!("{}", warnings.join("\n"));
    assert!(warnings.iter().any(|w| w.starts_with(&format!(
        "the current blocks {} of the 64 components",
        sea.blocked.count
    ))));
    s.current.speed = -8.0;
    let err = moorlab::check::validate(&s).expect_err("8 m/s against the whole sea");
    assert!(
        err.to_string()
            .starts_with("current.speed = -8: a current of 8.000 m/s against waves of period"),
        "{err}"
    );
}
