//! Water particles for the page: a few marked bits of water carried by the
//! flow (waves and current, [`Sea::velocity_clamped`]), so that the waves
//! read as moving water — each traces its orbit, drifts with the current,
//! and comes back in at the other side of the view when it leaves it.

use nalgebra::Vector2;

use moorlab::physics::fluid::{Sea, SeaMemo};

/// The longest step of the particles' integration (s).
pub const MAX_STEP: f64 = 0.05;

/// Particles between `x_min` and `x_max`, followed in time.
#[derive(Clone, Debug, PartialEq)]
pub struct Tracers {
    pub points: Vec<[f64; 2]>,
    pub t: f64,
    x_min: f64,
    x_max: f64,
}

impl Tracers {
    /// `across` × `down` particles spread over `x_min..x_max` and from just
    /// below the still surface to half the depth, at time `t`.
    pub fn seed(sea: &Sea, x_min: f64, x_max: f64, across: usize, down: usize, t: f64) -> Tracers {
        let mut points = Vec::with_capacity(across * down);
        for j in 0..down {
            let z = sea.depth * (1.0 - 0.5 * (j as f64 + 0.5) / down as f64);
            for i in 0..across {
                let x = x_min + (x_max - x_min) * (i as f64 + 0.5) / across as f64;
                points.push([x, z]);
            }
        }
        Tracers {
            points,
            t,
            x_min,
            x_max,
        }
    }

    /// Carries the particles on to time `t` (midpoint steps of at most
    /// [`MAX_STEP`]); a particle that leaves the span comes back at its
    /// other end. A jump back in time (a new run) leaves them where they are.
    pub fn advance(&mut self, sea: &Sea, memo: &mut SeaMemo, t: f64) {
        if t <= self.t {
            self.t = t;
            return;
        }
        let steps = ((t - self.t) / MAX_STEP).ceil().min(10_000.0) as usize;
        let h = (t - self.t) / steps as f64;
        let span = self.x_max - self.x_min;
        for k in 0..steps {
            let t0 = self.t + k as f64 * h;
            for p in &mut self.points {
                let mut v = |q: Vector2<f64>, t| {
                    let z = q.y.min(sea.surface(memo, q.x, t));
                    sea.velocity_clamped(memo, q.x, z, t)
                };
                let q = Vector2::new(p[0], p[1]);
                let mid = q + v(q, t0) * (h / 2.0);
                let next = q + v(mid, t0 + h / 2.0) * h;
                p[0] = self.x_min + (next.x - self.x_min).rem_euclid(span);
                p[1] = next.y.clamp(0.0, sea.surface(memo, p[0], t0 + h));
            }
        }
        self.t = t;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use moorlab::physics::system::sea_of;
    use moorlab::physics::waves::wavenumber;
    use moorlab::scenario::{preset, WaveKind};

    #[test]
    fn still_water_holds_them_and_a_current_carries_them() {
        let mut s = preset("report-test").unwrap();
        s.current.speed = 0.0;
        let sea = sea_of(&s);
        let mut tr = Tracers::seed(&sea, -50.0, 50.0, 4, 2, 0.0);
        let mut memo = SeaMemo::default();
        let start = tr.points.clone();
        tr.advance(&sea, &mut memo, 10.0);
        assert_eq!(tr.points, start);
        s.current.speed = 1.0;
        let sea = sea_of(&s);
        tr.advance(&sea, &mut memo, 20.0);
        // 10 s at 1 m/s: 10 m along, wrapped within the 100 m span.
        let moved = tr.points[0][0] - start[0][0];
        assert!((moved - 10.0).abs() < 1e-9, "{moved}");
    }

    /// In a regular wave with no current, a particle at depth traces an
    /// orbit whose horizontal half-width is linear theory's
    /// a·cosh(k z)/sinh(k d) (z above the seabed), within the few percent
    /// of the second-order terms and of the drift.
    #[test]
    fn a_particle_traces_its_orbit() {
        let mut s = preset("report-appendix-b").unwrap();
        s.current.speed = 0.0;
        s.waves.kind = WaveKind::Stokes2;
        s.waves.height = 1.0;
        s.waves.ramp_time = 0.0;
        let sea = sea_of(&s);
        let z0 = 40.0;
        let mut tr = Tracers::seed(&sea, -200.0, 200.0, 1, 1, 0.0);
        let mut memo = SeaMemo::default();
        tr.points[0] = [0.0, z0];
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let period = 7.0;
        for k in 1..=700 {
            tr.advance(&sea, &mut memo, k as f64 * period / 350.0);
            lo = lo.min(tr.points[0][0]);
            hi = hi.max(tr.points[0][0]);
        }
        let d = s.environment.depth;
        let kw = wavenumber(2.0 * std::f64::consts::PI / period, d, 9.81);
        let expect = 0.5 * (kw * z0).cosh() / (kw * d).sinh();
        let half = (hi - lo) / 2.0;
        assert!(
            (half - expect).abs() < 0.05 * expect,
            "half-width {half} m against {expect} m"
        );
    }
}
