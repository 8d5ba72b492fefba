//! Each line's tension between the outputs too (docs/model.md, "Equations
//! of motion"): at every output, and at the end of every step shorter than
//! the outputs' interval. A snap load lasts tens of milliseconds: outputs a
//! tenth of a second apart sample it wherever they happen to fall, and
//! their largest value is a lottery. The steps resolve it — the explicit
//! method's are a few milliseconds long across a snap (and the implicit
//! one runs only while every segment is taut). Kept per line: the largest
//! axial force of any segment, when and where; the top segment's extremes,
//! and its mean and standard deviation over time (trapezoidal between
//! successive instants).

use serde::Serialize;

/// The largest axial force a line carried.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TensionPeak {
    /// Axial force, spring plus damping (N).
    pub tension: f64,
    /// When (s).
    pub time: f64,
    /// Which segment (1-based, 1 at the buoy).
    pub segment: usize,
}

/// The top segment's tension over the run's steps (N).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StepStats {
    pub max: f64,
    pub min: f64,
    /// Means over time, not over samples.
    pub mean: f64,
    pub std: f64,
}

/// One line's tensions over every instant the run reached from `from`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepTensions {
    /// Instants before this one (s) are left out.
    from: f64,
    peak: Option<TensionPeak>,
    top_max: f64,
    top_min: f64,
    /// The last instant and its top tension.
    last: Option<(f64, f64)>,
    /// The first top tension: the sums below are of differences from it,
    /// which keeps the variance free of cancellation.
    shift: f64,
    /// ∫ (T − shift) dt, ∫ (T − shift)² dt and ∫ dt.
    sum: f64,
    sum_sq: f64,
    duration: f64,
}

impl StepTensions {
    /// An empty record that leaves out the instants before `t0` (s).
    pub fn starting_at(t0: f64) -> Self {
        StepTensions {
            from: t0,
            ..Default::default()
        }
    }

    /// Adds the instant `t` (never before the last one) with every
    /// segment's axial force `tensions`, S1 first.
    pub fn add(&mut self, t: f64, tensions: &[f64]) {
        let Some(&top) = tensions.first().filter(|_| t >= self.from) else {
            return;
        };
        for (k, &tension) in tensions.iter().enumerate() {
            if self.peak.is_none_or(|p| tension > p.tension) {
                self.peak = Some(TensionPeak {
                    tension,
                    time: t,
                    segment: k + 1,
                });
            }
        }
        match self.last {
            None => {
                (self.top_max, self.top_min, self.shift) = (top, top, top);
            }
            Some((t0, top0)) => {
                let h = t - t0;
                let (a, b) = (top0 - self.shift, top - self.shift);
                self.sum += 0.5 * h * (a + b);
                self.sum_sq += 0.5 * h * (a * a + b * b);
                self.duration += h;
                self.top_max = self.top_max.max(top);
                self.top_min = self.top_min.min(top);
            }
        }
        self.last = Some((t, top));
    }

    /// The largest axial force of any segment so far.
    pub fn peak(&self) -> Option<TensionPeak> {
        self.peak
    }

    /// The top segment's figures so far: none before two instants.
    pub fn top(&self) -> Option<StepStats> {
        if self.duration <= 0.0 {
            return None;
        }
        let mean = self.sum / self.duration;
        let variance = (self.sum_sq / self.duration - mean * mean).max(0.0);
        Some(StepStats {
            max: self.top_max,
            min: self.top_min,
            mean: self.shift + mean,
            std: variance.sqrt(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// A sine sampled finely: its time mean, standard deviation (A/√2) and
    /// extremes; the peak on the segment that carries it.
    #[test]
    fn a_sampled_sine_has_its_time_figures() {
        let mut s = StepTensions::default();
        let (mean, amplitude, omega) = (5e4, 2e4, 2.0 * std::f64::consts::PI / 7.0);
        for k in 0..=70_000 {
            let t = k as f64 * 1e-3;
            let top = mean + amplitude * (omega * t).sin();
            s.add(t, &[top, top + 10.0, 0.0]);
        }
        let top = s.top().expect("two instants");
        assert_relative_eq!(top.mean, mean, max_relative = 1e-9);
        assert_relative_eq!(top.std, amplitude / 2f64.sqrt(), max_relative = 1e-6);
        assert_relative_eq!(top.max, mean + amplitude, max_relative = 1e-9);
        assert_relative_eq!(top.min, mean - amplitude, max_relative = 1e-9);
        let peak = s.peak().expect("a peak");
        assert_eq!(peak.segment, 2);
        assert_relative_eq!(peak.time, 1.75, epsilon = 1e-3);
    }

    /// Instants before `from` are left out.
    #[test]
    fn a_window_leaves_out_what_came_before() {
        let mut s = StepTensions::starting_at(1.0);
        for (t, v) in [(0.0, 99.0), (0.5, 99.0), (1.0, 4.0), (2.0, 6.0)] {
            s.add(t, &[v]);
        }
        let top = s.top().expect("two instants");
        assert_eq!((top.max, top.min, top.mean), (6.0, 4.0, 5.0));
        assert_eq!(s.peak().map(|p| p.time), Some(2.0));
    }

    /// Uneven steps weigh by their length: a value held for 9 s and another
    /// for 1 s (each step's ends equal) average 0.9 and 0.1.
    #[test]
    fn steps_weigh_by_their_length() {
        let mut s = StepTensions::default();
        for (t, v) in [(0.0, 10.0), (9.0, 10.0), (9.0, 20.0), (10.0, 20.0)] {
            s.add(t, &[v]);
        }
        let top = s.top().expect("two instants");
        assert_relative_eq!(top.mean, 11.0, max_relative = 1e-12);
        assert_relative_eq!(top.std, 3.0, max_relative = 1e-12);
    }
}
