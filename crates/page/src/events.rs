//! What a learner should notice in a run — a line going slack, the snap
//! load when it pulls taut again, a chain lifting off the seabed or landing
//! on it, a break — found in the recorded series as they grow, and said in
//! plain words for the page's captions.

use serde::Serialize;

use moorlab::results::Results;

/// A snap is a peak at least this many times the line's mean tension so far.
pub const SNAP_RATIO: f64 = 1.5;
/// The same kind of event on the same line is told at most once this often (s).
pub const QUIET_TIME: f64 = 5.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    Slack,
    Snap,
    LiftOff,
    Touchdown,
    Break,
}

/// One thing that happened, with its caption.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Event {
    /// When (s).
    pub t: f64,
    /// Which line (0-based).
    pub line: usize,
    pub kind: EventKind,
    pub text: String,
}

#[derive(Clone, Debug, Default)]
struct LineWatch {
    slack: bool,
    on_seabed: bool,
    /// Sum of the top tension over the outputs seen, for the mean.
    sum: f64,
    /// Taut again after being slack: the next peak is a snap if it is high.
    armed: bool,
    /// The highest tension since it was armed, and when.
    peak: (f64, f64),
    /// When each kind was last told.
    told: Vec<(EventKind, f64)>,
}

/// Follows a run's results output by output.
#[derive(Clone, Debug, Default)]
pub struct EventWatch {
    next: usize,
    lines: Vec<LineWatch>,
    breaks: usize,
}

impl EventWatch {
    /// The events among the outputs recorded since the last call; `names`
    /// are the lines' names (empty: "line i").
    pub fn update(&mut self, r: &Results, names: &[String]) -> Vec<Event> {
        let mut events = Vec::new();
        if self.lines.len() != r.lines.len() {
            self.lines = vec![LineWatch::default(); r.lines.len()];
        }
        let name = |i: usize| match names.get(i).map(String::as_str) {
            Some("") | None => format!("line {}", i + 1),
            Some(n) => n.to_string(),
        };
        for k in self.next..r.len() {
            let t = r.time[k];
            for (i, (w, l)) in self.lines.iter_mut().zip(&r.lines).enumerate() {
                let tension = l.top_tension[k];
                let slack = l.slack_segments[k] > 0.0;
                let on_seabed = l.seabed_nodes[k] > 0.0;
                w.sum += tension;
                let mean = w.sum / (k + 1) as f64;
                let mut tell = |kind, text: String| {
                    if k > 0
                        && w.told
                            .iter()
                            .all(|&(kk, tt)| kk != kind || t - tt >= QUIET_TIME)
                    {
                        w.told.retain(|&(kk, _)| kk != kind);
                        w.told.push((kind, t));
                        events.push(Event {
                            t,
                            line: i,
                            kind,
                            text,
                        });
                    }
                };
                if slack && !w.slack {
                    tell(EventKind::Slack, format!("{} went slack", name(i)));
                }
                if on_seabed != w.on_seabed && k > 0 {
                    let (kind, what) = if on_seabed {
                        (EventKind::Touchdown, "landed on the seabed")
                    } else {
                        (EventKind::LiftOff, "lifted off the seabed")
                    };
                    tell(kind, format!("{} {what}", name(i)));
                }
                if w.armed {
                    if tension >= w.peak.0 {
                        w.peak = (tension, t);
                    } else {
                        // Past the peak: a snap if it stands out of the mean.
                        w.armed = false;
                        if w.peak.0 >= SNAP_RATIO * mean && mean > 0.0 {
                            let text = format!(
                                "snap load on {}: {:.0} kN, {:.1}× the mean",
                                name(i),
                                w.peak.0 / 1e3,
                                w.peak.0 / mean
                            );
                            tell(EventKind::Snap, text);
                        }
                    }
                }
                if w.slack && !slack {
                    w.armed = true;
                    w.peak = (tension, t);
                }
                w.slack = slack;
                w.on_seabed = on_seabed;
            }
        }
        for b in &r.breaks[self.breaks..] {
            events.push(Event {
                t: b.time,
                line: b.line,
                kind: EventKind::Break,
                text: format!("{} broke at {:.0} kN", name(b.line), b.tension / 1e3),
            });
        }
        self.breaks = r.breaks.len();
        self.next = r.len();
        events
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use moorlab::results::LineSeries;

    /// A line that is taut, goes slack, snaps taut to three times its mean,
    /// lifts off and lands again.
    fn results(tension: &[f64], slack: &[f64], seabed: &[f64]) -> Results {
        Results {
            time: (0..tension.len()).map(|k| k as f64).collect(),
            lines: vec![LineSeries {
                top_tension: tension.to_vec(),
                slack_segments: slack.to_vec(),
                seabed_nodes: seabed.to_vec(),
                ..LineSeries::default()
            }],
            ..Results::default()
        }
    }

    #[test]
    fn slack_then_snap_then_lift_off_are_told_once_each() {
        let tension = [1e5, 1e5, 0.0, 0.0, 2e5, 6e5, 3e5, 1e5, 1e5];
        let slack = [0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let seabed = [3.0, 3.0, 3.0, 3.0, 3.0, 0.0, 0.0, 0.0, 2.0];
        let r = results(&tension, &slack, &seabed);
        let mut w = EventWatch::default();
        let got = w.update(&r, &["west chain".into()]);
        let texts: Vec<(f64, &str)> = got.iter().map(|e| (e.t, e.text.as_str())).collect();
        // The peak 6e5 at t = 5 s, seen to be one at 6 s, where the mean of
        // the seven outputs is 1.3e6 / 7 = 1.857e5: 3.2×.
        assert_eq!(
            texts,
            vec![
                (2.0, "west chain went slack"),
                (5.0, "west chain lifted off the seabed"),
                (6.0, "snap load on west chain: 600 kN, 3.2× the mean"),
                (8.0, "west chain landed on the seabed"),
            ]
        );
        // Nothing new, nothing told again.
        assert!(w.update(&r, &[]).is_empty());
    }

    #[test]
    fn a_gentle_return_to_taut_is_no_snap_and_repeats_wait() {
        let tension = [1e5, 0.0, 1.1e5, 1e5, 0.0, 1e5, 1e5];
        let slack = [0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0];
        let r = results(&tension, &slack, &[0.0; 7]);
        let got = EventWatch::default().update(&r, &[]);
        // Slack at 1 s; again at 4 s is within the quiet time.
        assert_eq!(got.len(), 1, "{got:?}");
        assert_eq!(got[0].text, "line 1 went slack");
    }
}
