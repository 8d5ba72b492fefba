//! The page's sweep: the cases of a [`Sweep`] run one after another within
//! a time budget per frame (the page stays responsive and can cancel by
//! dropping it), their figures plotted and offered as the command line's CSV.

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use super::plots;
use super::{now_ms, scenario_of, Translator};
use moorlab::physics::coefficients::EstimateCache;
use moorlab::scenario::Scenario;
use moorlab::sweep::{to_csv, CaseResult, Sweep};
use moorlab::{Simulation, Status};
use moorlab_page::plots::{excursion_plot, restoring_plot, sweep_plots};

#[wasm_bindgen]
pub struct SweepRun {
    base: Scenario,
    spec: Sweep,
    values: Vec<f64>,
    cases: Vec<CaseResult>,
    /// The case under way, if it started.
    current: Option<Simulation>,
    /// The buoy's coefficient estimates, kept from case to case.
    estimates: EstimateCache,
}

#[wasm_bindgen]
impl SweepRun {
    /// A sweep of `path` from `from` to `to` in `steps` cases on the
    /// scenario `base`, figures over t ≥ `after`; the error is a message.
    #[wasm_bindgen(constructor)]
    pub fn new(
        base: JsValue,
        path: &str,
        from: f64,
        to: f64,
        steps: usize,
        after: f64,
    ) -> Result<SweepRun, String> {
        let base = scenario_of(base)?;
        let spec = Sweep {
            path: path.to_string(),
            from,
            to,
            steps,
            after,
        };
        spec.validate(&base).map_err(|e| e.to_string())?;
        Ok(SweepRun {
            values: spec.values(),
            base,
            spec,
            cases: Vec::new(),
            current: None,
            estimates: EstimateCache::default(),
        })
    }

    /// Runs for at most `budget_ms` of wall time; returns the fraction done.
    pub fn advance(&mut self, budget_ms: f64) -> f64 {
        let start = now_ms();
        while self.cases.len() < self.values.len() && now_ms() - start < budget_ms {
            let value = self.values[self.cases.len()];
            let Some(sim) = self.current.as_mut() else {
                // Start the next case (its static solve), or record why it cannot.
                match self
                    .spec
                    .case(&self.base, value)
                    .map_err(|e| e.to_string())
                    .and_then(|s| {
                        Simulation::with_estimates(&s, &mut self.estimates)
                            .map_err(|e| e.to_string())
                    }) {
                    Ok(mut sim) => {
                        sim.track_tensions_from(self.spec.after);
                        self.current = Some(sim);
                    }
                    Err(e) => self
                        .cases
                        .push(CaseResult::failed(value, self.base.lines.len(), e)),
                }
                continue;
            };
            for _ in 0..16 {
                if *sim.status() != Status::Running {
                    break;
                }
                sim.step();
            }
            let error = match sim.status() {
                Status::Running => continue,
                Status::Finished => String::new(),
                Status::Failed(e) => e.to_string(),
            };
            self.cases
                .push(CaseResult::of(value, sim.results(), error, self.spec.after));
            self.current = None;
        }
        self.progress()
    }

    /// Fraction of the cases done, counting the one under way by its time.
    pub fn progress(&self) -> f64 {
        let partial = self
            .current
            .as_ref()
            .map_or(0.0, |s| s.time() / self.base.solver.duration);
        (self.cases.len() as f64 + partial) / self.values.len() as f64
    }

    pub fn done(&self) -> bool {
        self.cases.len() == self.values.len()
    }

    pub fn cases_done(&self) -> usize {
        self.cases.len()
    }

    pub fn cases(&self) -> usize {
        self.values.len()
    }

    /// The table as the command line's CSV.
    pub fn csv(&self) -> String {
        let names: Vec<String> = self.base.lines.iter().map(|l| l.name.clone()).collect();
        to_csv(&self.spec, &names, &self.cases)
    }

    /// The cases so far ([`CaseResult`]; non-finite figures as null).
    pub fn table(&self) -> JsValue {
        super::to_js(&self.cases)
    }

    /// Plots max and mean top tension of every line (kN) against the swept value.
    pub fn draw(&self, canvas: HtmlCanvasElement, language: &Translator) -> Result<(), String> {
        let [tension, _] = sweep_plots(&self.base, &self.spec, &self.cases);
        plots::draw_value(canvas, &tension.translated(language.catalogue.as_ref())).map(|_| ())
    }

    /// Plots the largest offset and the heave range (m) against the swept value.
    pub fn draw_motion(
        &self,
        canvas: HtmlCanvasElement,
        language: &Translator,
    ) -> Result<(), String> {
        let [_, motion] = sweep_plots(&self.base, &self.spec, &self.cases);
        plots::draw_value(canvas, &motion.translated(language.catalogue.as_ref())).map(|_| ())
    }
}

/// Computes the mooring's restoring-force curve of `scenario` over
/// offsets `from`..`to` m in `steps` points and draws it (kN against m) on
/// `canvas`; returns the points, or a message.
#[wasm_bindgen]
pub fn draw_restoring(
    canvas: HtmlCanvasElement,
    scenario: JsValue,
    from: f64,
    to: f64,
    steps: usize,
    language: &Translator,
) -> Result<JsValue, String> {
    let s = scenario_of(scenario)?;
    let curve = moorlab::quasistatic::restoring_curve(&s, from, to, steps)?;
    let plot = restoring_plot(&curve, &s, from, to).translated(language.catalogue.as_ref());
    plots::draw_value(canvas, &plot)?;
    Ok(super::to_js(&curve))
}

/// Computes line `line`'s (0-based) load–excursion curve in `steps` points
/// and draws the closed form and the lumped line's statics (kN against m);
/// returns the points, or a message.
#[wasm_bindgen]
pub fn draw_excursion(
    canvas: HtmlCanvasElement,
    scenario: JsValue,
    line: usize,
    steps: usize,
    language: &Translator,
) -> Result<JsValue, String> {
    let s = scenario_of(scenario)?;
    let curve = moorlab::quasistatic::load_excursion(&s, line, steps)?;
    let plot = excursion_plot(&curve, &s, line).translated(language.catalogue.as_ref());
    plots::draw_value(canvas, &plot)?;
    Ok(super::to_js(&curve))
}
