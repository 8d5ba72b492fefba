//! The page's bindings (wasm32 only): thin wasm-bindgen wrappers around the
//! core — [`Lab`] runs a simulation within a per-frame time budget and
//! exports its results, [`Scene`] draws it with wgpu, the plot functions draw
//! the time series with plotters. The page's script (`web/app.js`) owns the
//! forms and the controls; it sees the solver only through these. What
//! crosses is typed native values (built and tested natively) passed as
//! JavaScript values by serde-wasm-bindgen, and typed arrays for bulk series.
//!
//! Its own crate, so that the page's build (the `wasm-release` profile)
//! makes these bindings, the renderer and the plots small and the solver
//! fast.
#![cfg(target_arch = "wasm32")]
// A function fits on a screen: clippy.toml sets the limit.
#![cfg_attr(not(test), warn(clippy::too_many_lines))]

mod plots;
mod render;
mod sweep;

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use moorlab::check::Checked;
use moorlab::physics::coefficients::EstimateCache;
use moorlab::physics::fluid::SeaMemo;
use moorlab::scenario::{self, share, Scenario};
use moorlab::simulation::{Frame, Simulation, Status};
use moorlab::sweep::CaseResult;
use moorlab_page::events::EventWatch;
use moorlab_page::scene::{self, SceneInput, View};

#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// A typed native value as a JavaScript value (objects, not Maps). It
/// passes through a JSON value so that serde-wasm-bindgen's serializer is
/// instantiated once, not once per type: the module stays smaller.
fn to_js<T: serde::Serialize>(value: &T) -> JsValue {
    use serde::Serialize;
    serde_json::to_value(value)
        .ok()
        .and_then(|v| {
            v.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
                .ok()
        })
        .unwrap_or(JsValue::NULL)
}

/// A JavaScript value as JSON (the scenario the form holds).
fn from_js(value: JsValue) -> Result<serde_json::Value, String> {
    serde_wasm_bindgen::from_value(value).map_err(|e| format!("not a scenario: {e}"))
}

/// The preset names.
#[wasm_bindgen]
pub fn presets() -> Vec<String> {
    scenario::preset_names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// A preset's scenario, or null for an unknown name.
#[wasm_bindgen]
pub fn preset(name: &str) -> JsValue {
    to_js(&scenario::preset(name))
}

/// The line types, `[[id, label], …]`, and the nominal diameters they hold
/// over (m), for the forms' line-type picker.
#[wasm_bindgen]
pub fn line_types() -> JsValue {
    let types: Vec<[&str; 2]> = scenario::line_types::MATERIALS
        .iter()
        .map(|(id, label, _)| [*id, *label])
        .collect();
    to_js(&(types, scenario::line_types::NOMINAL_DIAMETERS))
}

/// Line type `id` at nominal diameter `d` (m): `[fields, breaking load
/// (N)]`, the fields a line or section made of it takes
/// (`scenario::line_types::MaterialFields`); or why not.
#[wasm_bindgen]
pub fn line_type(id: &str, d: f64) -> Result<JsValue, String> {
    scenario::line_types::properties_of(id, d).map(|p| to_js(&(p.fields(), p.breaking_load)))
}

/// Every scenario field, for the forms (`scenario::schema::FormField`).
#[wasm_bindgen]
pub fn schema() -> JsValue {
    to_js(&scenario::schema::form_fields())
}

/// The lessons of learn mode ([`scenario::lessons::Lesson`]).
#[wasm_bindgen]
pub fn lessons() -> JsValue {
    to_js(&scenario::lessons::lessons())
}

/// The page's languages, `[[code, name], …]`.
#[wasm_bindgen]
pub fn languages() -> JsValue {
    to_js(&moorlab_page::i18n::LANGUAGES)
}

/// Whether `text` needs no translation (numbers, units, symbols).
#[wasm_bindgen]
pub fn is_inert(text: &str) -> bool {
    moorlab_page::i18n::is_inert(text)
}

/// One language's catalogue ([`moorlab_page::i18n::Catalogue`]); English
/// has none and keeps every string.
#[wasm_bindgen]
pub struct Translator {
    catalogue: Option<moorlab_page::i18n::Catalogue>,
}

#[wasm_bindgen]
impl Translator {
    #[wasm_bindgen(constructor)]
    pub fn new(language: &str) -> Translator {
        Translator {
            catalogue: moorlab_page::i18n::Catalogue::of(language),
        }
    }

    /// `text` in the language, or undefined when the catalogue lacks it.
    pub fn translate(&self, text: &str) -> Option<String> {
        self.catalogue.as_ref()?.translate(text)
    }

    /// Whether `text` is one of the catalogue's translations.
    pub fn is_translation(&self, text: &str) -> bool {
        self.catalogue
            .as_ref()
            .is_some_and(|c| c.is_translation(text))
    }
}

/// The design challenges ([`moorlab::challenge::Challenge`]).
#[wasm_bindgen]
pub fn challenges() -> JsValue {
    to_js(&moorlab::challenge::challenges())
}

fn challenge_of(id: &str) -> Result<moorlab::challenge::Challenge, String> {
    moorlab::challenge::challenge(id).ok_or_else(|| format!("no challenge \"{id}\""))
}

/// Challenge `id`'s storm with the design `values`
/// ([`moorlab::challenge::Design`]).
#[wasm_bindgen]
pub fn challenge_design(id: &str, values: Vec<f64>) -> Result<JsValue, String> {
    Ok(to_js(&challenge_of(id)?.try_design(&values)))
}

/// The verdict on a design of challenge `id` whose run cannot start.
#[wasm_bindgen]
pub fn challenge_cannot_start(
    id: &str,
    scenario: JsValue,
    reason: &str,
) -> Result<JsValue, String> {
    let s = scenario_of(scenario)?;
    Ok(to_js(&challenge_of(id)?.cannot_start(&s, reason)))
}

/// What the page asks of the scenarios it edits ([`Checked`]), and the
/// buoy's coefficient estimates kept from one question to the next (an
/// estimate takes tens of milliseconds; the page asks at every edit).
#[wasm_bindgen]
#[derive(Default)]
pub struct Checker {
    estimates: EstimateCache,
}

#[wasm_bindgen]
impl Checker {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Checker {
        Checker::default()
    }

    /// `scenario` with the number at `path` set to `value` ([`Checked`]:
    /// the new scenario, or why it cannot be).
    pub fn with_value(&mut self, scenario: JsValue, path: &str, value: f64) -> JsValue {
        let changed =
            scenario_of(scenario).and_then(|s| scenario::lessons::with_value(&s, path, value));
        to_js(&match changed {
            Ok(s) => Checked::of_value(
                serde_json::to_value(&s).unwrap_or_default(),
                &mut self.estimates,
            ),
            Err(e) => Checked::refused(Some(e), Vec::new(), Vec::new()),
        })
    }

    /// Checks the scenario the form holds.
    pub fn check(&mut self, scenario: JsValue) -> JsValue {
        to_js(&match from_js(scenario) {
            Ok(v) => Checked::of_value(v, &mut self.estimates),
            Err(e) => Checked::refused(Some(e), Vec::new(), Vec::new()),
        })
    }

    /// Checks a scenario file's text.
    pub fn check_text(&mut self, text: &str) -> JsValue {
        to_js(&Checked::of_text(text, &mut self.estimates))
    }

    /// Decodes a share-link payload (with the scenario when usable).
    pub fn share_decode(&mut self, payload: &str) -> JsValue {
        to_js(&Checked::of_share(payload, &mut self.estimates))
    }
}

/// Size of the module's linear memory (bytes); it grows, never shrinks.
#[wasm_bindgen]
pub fn memory_bytes() -> f64 {
    (core::arch::wasm32::memory_size(0) * 65536) as f64
}

/// A valid scenario as a file holds it (`Scenario::to_json`: a typed
/// line's fields that are its type's left out); empty if it is not one.
#[wasm_bindgen]
pub fn scenario_file(scenario: JsValue) -> String {
    scenario_of(scenario)
        .map(|s| s.to_json())
        .unwrap_or_default()
}

/// The share-link payload of a valid scenario; empty if it is not one.
#[wasm_bindgen]
pub fn share_encode(scenario: JsValue) -> String {
    from_js(scenario)
        .ok()
        .and_then(|v| scenario::parse::from_value(v).ok())
        .filter(|s| moorlab::check::validate(s).is_ok())
        .map(|s| share::encode(&s))
        .unwrap_or_default()
}

/// What reading a MoorDyn file onto a scenario gave.
#[derive(serde::Serialize)]
struct Imported {
    scenario: Option<Scenario>,
    warnings: Vec<String>,
    error: Option<String>,
}

/// Reads a MoorDyn v2 input file onto the scenario `base` (its buoy, sea
/// and solver kept; attachments relative to its static equilibrium), the
/// tension–strain tables it names from `others` (file name → text).
#[wasm_bindgen]
pub fn moordyn_import(text: &str, base: JsValue, others: JsValue) -> JsValue {
    let result = scenario_of(base).and_then(|base| {
        let others: std::collections::HashMap<String, String> =
            serde_wasm_bindgen::from_value(others).map_err(|e| format!("the other files: {e}"))?;
        let pose = moorlab::report::static_report(&base)
            .map(|r| [r.body.x, r.body.z])
            .map_err(|e| e.to_string())?;
        let files = moorlab::moordyn::given_files(&others);
        moorlab::moordyn::import_with(text, &base, pose, &files).map_err(|e| e.to_string())
    });
    to_js(&match result {
        Ok((s, warnings)) => Imported {
            scenario: Some(s),
            warnings,
            error: None,
        },
        Err(e) => Imported {
            scenario: None,
            warnings: Vec::new(),
            error: Some(e),
        },
    })
}

/// A valid scenario from the page, or every reason it is not one.
pub(crate) fn scenario_of(value: JsValue) -> Result<Scenario, String> {
    let s = scenario::parse::from_value(from_js(value)?)?;
    moorlab::check::validate(&s).map_err(|p| p.to_string())?;
    Ok(s)
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map(|p| p.now())
        .unwrap_or(0.0)
}

/// A running simulation.
#[wasm_bindgen]
pub struct Lab {
    sim: Simulation,
    /// Largest tension seen, the top of the colour map (N).
    tension_scale: f64,
    /// The simulated time the page's clock has asked for (s). Steps overshoot
    /// it a little; it is kept apart so that the overshoot never accumulates.
    clock: f64,
    /// A pinned run to compare with.
    reference: Option<Reference>,
    /// What has happened, for the captions.
    events: EventWatch,
    /// Water particles, seeded on first drawing.
    tracers: Option<moorlab_page::tracers::Tracers>,
}

/// A pinned run: its name and what it recorded.
#[wasm_bindgen]
pub struct Reference {
    name: String,
    results: moorlab::results::Results,
}

#[wasm_bindgen]
impl Reference {
    pub fn name(&self) -> String {
        self.name.clone()
    }
}

#[wasm_bindgen]
impl Lab {
    /// Validates the scenario and solves its static equilibrium, the
    /// buoy's blank coefficients estimated through `checker`'s cache; the
    /// error is a message for the page.
    #[wasm_bindgen(constructor)]
    pub fn new(scenario: JsValue, checker: &mut Checker) -> Result<Lab, String> {
        let scenario = scenario_of(scenario)?;
        let sim = Simulation::with_estimates(&scenario, &mut checker.estimates)
            .map_err(|e| e.to_string())?;
        let mut lab = Lab {
            sim,
            tension_scale: 0.0,
            clock: 0.0,
            reference: None,
            events: EventWatch::default(),
            tracers: None,
        };
        lab.update_scale();
        Ok(lab)
    }

    /// The colour map's top ([`scene::tension_scale`]), kept while there
    /// is no tension.
    fn update_scale(&mut self) {
        let r = self.sim.results();
        let tensions = r.lines.iter().map(|l| &l.top_tension[..]);
        if let Some(v) = scene::tension_scale(tensions, self.sim.scenario.solver.output_interval) {
            self.tension_scale = v;
        }
    }

    /// Goes on from the present state with `scenario` when it differs from
    /// the run's only in its waves and current (a lesson's sea controls);
    /// false when it needs a run of its own (from its equilibrium).
    pub fn continue_with(&mut self, scenario: JsValue) -> Result<bool, String> {
        let s = scenario_of(scenario)?;
        if !self.sim.differs_only_in_sea(&s) {
            return Ok(false);
        }
        self.sim.change_sea(&s).map_err(|e| e.to_string())?;
        Ok(true)
    }

    /// Where the buoy may be pulled towards `(x, z)` from where it is, no
    /// line pulled straight ([`scenario::lessons::within_reach`]).
    pub fn within_reach(&mut self, x: f64, z: f64) -> Vec<f64> {
        let g = self.sim.live_frame().body;
        scenario::lessons::within_reach(&self.sim.scenario, [g[0], g[1]], [x, z]).to_vec()
    }

    /// Takes over what `previous` saw worth a caption later (snaps not yet
    /// followed by a calm): this run goes on from it by a learner's change.
    pub fn follow(&mut self, previous: &Lab) {
        self.events = EventWatch::after(&previous.events);
    }

    /// What has happened since the last call ([`moorlab_page::events::Event`]s).
    pub fn events(&mut self) -> JsValue {
        let names: Vec<String> = self
            .sim
            .scenario
            .lines
            .iter()
            .map(|l| l.name.clone())
            .collect();
        to_js(&self.events.update(self.sim.results(), &names))
    }

    /// The scenario the run goes on with (it may have changed its sea).
    pub fn scenario(&self) -> JsValue {
        to_js(&self.sim.scenario)
    }

    /// Moves the clock on by `dt` (s of simulated time) and steps towards
    /// it, spending at most `budget_ms` of wall time; returns the simulated
    /// time reached. A solver that cannot keep up lags at most 0.25 s behind
    /// the clock, so the picture slows down instead of freezing.
    pub fn advance(&mut self, dt: f64, budget_ms: f64) -> f64 {
        let start = now_ms();
        self.clock += dt.max(0.0);
        let target = self.clock;
        let mut steps = 0u32;
        while *self.sim.status() == Status::Running && self.sim.time() < target {
            self.sim.step();
            steps += 1;
            if steps.is_multiple_of(16) && now_ms() - start > budget_ms {
                break;
            }
        }
        self.update_scale();
        if self.sim.time() < self.clock - 0.25 {
            self.clock = self.sim.time() + 0.25;
        }
        self.sim.time()
    }

    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    pub fn duration(&self) -> f64 {
        self.sim.scenario.solver.duration
    }

    pub fn output_interval(&self) -> f64 {
        self.sim.scenario.solver.output_interval
    }

    /// "running", "finished", or the divergence message.
    pub fn status(&self) -> String {
        match self.sim.status() {
            Status::Running => "running".into(),
            Status::Finished => "finished".into(),
            Status::Failed(e) => e.to_string(),
        }
    }

    pub fn failed(&self) -> bool {
        matches!(self.sim.status(), Status::Failed(_))
    }

    pub fn outputs(&self) -> usize {
        self.sim.results().len()
    }

    pub fn tension_scale(&self) -> f64 {
        self.tension_scale
    }

    pub fn line_count(&self) -> usize {
        self.sim.results().lines.len()
    }

    /// The results as CSV, the same columns as the command line's.
    pub fn csv(&self) -> String {
        self.sim.results().to_csv()
    }

    /// The run's figures so far ([`moorlab::results::RunSummary`]) and,
    /// against a pinned run, both runs' figures and their difference.
    pub fn summary(&self) -> JsValue {
        #[derive(serde::Serialize)]
        struct Summary {
            #[serde(flatten)]
            run: moorlab::results::RunSummary,
            comparison: Option<serde_json::Value>,
            time: f64,
        }
        let r = self.sim.results();
        let comparison = self.reference.as_ref().map(|f| {
            let mut c = moorlab::sweep::compare(
                &CaseResult::of(0.0, &f.results, String::new(), 0.0),
                &CaseResult::of(0.0, r, String::new(), 0.0),
            );
            c["name"] = f.name.clone().into();
            c
        });
        to_js(&Summary {
            run: r.run_summary(&self.sim.scenario.lines),
            comparison,
            time: self.sim.time(),
        })
    }

    /// The verdict of challenge `id` on this run so far
    /// ([`moorlab::challenge::Verdict`]).
    pub fn verdict(&self, id: &str) -> Result<JsValue, String> {
        let stopped = match self.sim.status() {
            Status::Failed(e) => Some(e.to_string()),
            _ => None,
        };
        let c = challenge_of(id)?;
        Ok(to_js(&c.verdict(
            &self.sim.scenario,
            self.sim.results(),
            stopped.as_deref(),
        )))
    }

    /// Values of every column at the output nearest to `t` (s), as an
    /// object `{"t [s]", "x [m]", …}` keyed by CSV header.
    pub fn readout(&self, t: f64) -> JsValue {
        let r = self.sim.results();
        let mut map = serde_json::Map::new();
        if r.is_empty() {
            return to_js(&map);
        }
        let i = r.time.partition_point(|&v| v < t).min(r.len() - 1);
        for c in r.columns() {
            map.insert(c.header(), c.values[i].into());
        }
        to_js(&map)
    }

    /// Draws the buoy's x, z and θ on three canvases and each line's
    /// fairlead tension on a fourth, over the last minute (`rolling`) or
    /// the whole run. Returns the time-axis geometry of each
    /// as `[{"left", "right", "t0", "t1"}, …]` for the hover readout.
    pub fn draw_plots(
        &self,
        x: HtmlCanvasElement,
        z: HtmlCanvasElement,
        theta: HtmlCanvasElement,
        tension: HtmlCanvasElement,
        rolling: bool,
        language: &Translator,
    ) -> Result<JsValue, String> {
        let r = self.sim.results();
        let reference = self.reference.as_ref().map(|f| &f.results);
        // The whole run shows the pinned run's whole record too.
        let pinned_end = reference.and_then(|f| f.time.last().copied());
        let now = if rolling {
            self.sim.time()
        } else {
            self.sim.time().max(pinned_end.unwrap_or(0.0))
        };
        let window = scene::plot_window(now, self.duration().max(now), rolling);
        let [px, pz, ptheta, ptension] =
            moorlab_page::plots::run_plots(r, reference, &self.sim.scenario)
                .map(|p| p.translated(language.catalogue.as_ref()));
        let g = [
            plots::draw_time(x, &px, window)?,
            plots::draw_time(z, &pz, window)?,
            plots::draw_time(theta, &ptheta, window)?,
            plots::draw_time(tension, &ptension, window)?,
        ];
        Ok(to_js(&g))
    }

    /// The frame at output `index` (recorded), or the live state if `index`
    /// is past the last output.
    fn frame(&mut self, index: usize) -> Frame {
        let r = self.sim.results();
        if index >= r.len() {
            return self.sim.live_frame();
        }
        Simulation::recorded_frame(r, index)
    }

    /// The mooring as a MoorDyn v2 input file, its coupled points where the
    /// attachments are at the run's static equilibrium.
    pub fn moordyn(&self) -> String {
        let eq = self.sim.equilibrium();
        moorlab::moordyn::export(&self.sim.scenario, [eq[0], eq[1], eq[2]])
    }

    /// The tension–strain tables [`Lab::moordyn`]'s file names, each
    /// `[file name, text]`, to be saved beside it.
    pub fn moordyn_curves(&self) -> JsValue {
        to_js(&moorlab::moordyn::curve_files(&self.sim.scenario))
    }

    /// What the run did that its model does not vouch for: roll past the
    /// hull's limits, a rope past its table
    /// ([`Simulation::validity_warnings`]); empty if nothing.
    pub fn validity_warnings(&self) -> JsValue {
        to_js(&self.sim.validity_warnings())
    }

    /// The stage's height (CSS px) for a stage `width` px wide
    /// ([`scene::stage_height`]).
    pub fn stage_height(&mut self, width: f64, reserve: f64, min: f64, max: f64) -> f64 {
        let e = self.extent();
        scene::stage_height([e[0], e[1], e[2], e[3]], width, reserve, [min, max])
    }

    /// This run, as it stands, to pin as the reference of later runs.
    pub fn snapshot(&self) -> Reference {
        Reference {
            name: self.sim.scenario.name.clone(),
            results: self.sim.results().clone(),
        }
    }

    /// Compare with `reference` from now on: plots overlay it, the summary
    /// gives the differences, the scene draws its mooring as a ghost.
    pub fn set_reference(&mut self, reference: &Reference) {
        self.reference = Some(Reference {
            name: reference.name.clone(),
            results: reference.results.clone(),
        });
    }

    pub fn clear_reference(&mut self) {
        self.reference = None;
    }

    /// The live points of line `line`, flattened `[x0, z0, x1, z1, …]` (m).
    pub fn points(&mut self, line: usize) -> Vec<f64> {
        self.sim
            .live_frame()
            .lines
            .get(line)
            .map(|l| l.points.iter().flatten().copied().collect())
            .unwrap_or_default()
    }

    /// The buoy's live pose `[x m, z m, θ rad]`.
    pub fn pose(&mut self) -> Vec<f64> {
        self.sim.live_frame().body.to_vec()
    }

    /// The world box the scene should show (m): `[xmin, zmin, xmax, zmax]`.
    pub fn extent(&mut self) -> Vec<f64> {
        let frame = self.sim.live_frame();
        let sys = self.sim.model();
        let crest = scene::crest(&self.sim.scenario.waves);
        scene::extent(
            &frame,
            sys.sea.depth,
            crest,
            [sys.body.diameter, sys.body.height],
        )
        .to_vec()
    }
}

/// The scene: a wgpu surface on a canvas and the view onto the world.
#[wasm_bindgen]
pub struct Scene {
    renderer: render::Renderer,
    view: Option<View>,
    vertices: Vec<scene::Vertex>,
    pixel_ratio: f64,
    /// The irregular sea's memo for the picture's surface and particles.
    memo: SeaMemo,
}

#[wasm_bindgen]
impl Scene {
    /// Opens WebGPU, or WebGL2 if the browser offers no WebGPU adapter.
    pub async fn create(canvas: HtmlCanvasElement) -> Result<Scene, String> {
        let renderer = render::Renderer::new(canvas).await?;
        Ok(Scene {
            renderer,
            view: None,
            vertices: Vec::new(),
            pixel_ratio: 1.0,
            memo: SeaMemo::default(),
        })
    }

    /// "WebGPU" or "WebGL2".
    pub fn backend(&self) -> String {
        self.renderer.backend.into()
    }

    /// The canvas's size in device pixels and the device pixel ratio.
    pub fn resize(&mut self, width: u32, height: u32, pixel_ratio: f64) {
        self.renderer.resize(width, height);
        self.pixel_ratio = pixel_ratio.max(0.5);
        if let Some(v) = self.view.as_mut() {
            v.width = f64::from(width.max(1));
            v.height = f64::from(height.max(1));
        }
    }

    /// Fits the view to a world box `[xmin, zmin, xmax, zmax]`.
    pub fn fit(&mut self, extent: &[f64]) {
        let (w, h) = self.renderer.size();
        if extent.len() == 4 && extent.iter().all(|v| v.is_finite()) {
            self.view = Some(View::fit(
                [extent[0], extent[1]],
                [extent[2], extent[3]],
                f64::from(w),
                f64::from(h),
            ));
        }
    }

    /// Zooms by `factor` about the device pixel (px, py).
    pub fn zoom(&mut self, factor: f64, px: f64, py: f64) {
        if let Some(v) = self.view.as_mut() {
            if factor.is_finite() && factor > 0.0 {
                v.zoom_at(factor, px, py);
            }
        }
    }

    /// Pans by (dx, dy) device pixels.
    pub fn pan(&mut self, dx: f64, dy: f64) {
        if let Some(v) = self.view.as_mut() {
            if dx.is_finite() && dy.is_finite() {
                v.pan(dx, dy);
            }
        }
    }

    /// Device pixel of a world point, `[px, py]` (for labels and tests).
    pub fn pixel(&self, x: f64, z: f64) -> Vec<f64> {
        self.view
            .map(|v| v.pixel(x, z).to_vec())
            .unwrap_or_default()
    }

    /// World point `[x, z]` (m) under a device pixel.
    pub fn world(&self, px: f64, py: f64) -> Vec<f64> {
        self.view
            .map(|v| v.world(px, py).to_vec())
            .unwrap_or_default()
    }

    /// The force arrows of `lab`'s live state in device pixels
    /// ([`moorlab_page::arrows::Arrow`]s): the lines' pulls, weight and buoyancy,
    /// drag, the wave force, as chosen.
    pub fn arrows(
        &self,
        lab: &mut Lab,
        lines: bool,
        weight: bool,
        drag: bool,
        wave: bool,
    ) -> JsValue {
        let Some(view) = self.view else {
            return to_js(&Vec::<moorlab_page::arrows::Arrow>::new());
        };
        let forces = lab.sim.live_forces();
        let scale = moorlab_page::arrows::pixels_per_newton(forces.weight[1], &view);
        let choice = moorlab_page::arrows::Choice {
            lines,
            weight_and_buoyancy: weight,
            drag,
            wave,
        };
        to_js(&moorlab_page::arrows::arrows(&forces, &view, scale, choice))
    }

    /// The water particles of `lab` ([`moorlab_page::tracers`]) carried on to its
    /// time, in device pixels, flattened `[px0, py0, px1, py1, …]`.
    pub fn water(&mut self, lab: &mut Lab) -> Vec<f64> {
        let Some(view) = self.view else {
            return Vec::new();
        };
        let t = lab.sim.time();
        if lab.tracers.is_none() {
            let frame = lab.sim.live_frame();
            let sea = &lab.sim.model().sea;
            let [x0, _, x1, _] = scene::extent(&frame, sea.depth, 0.0, [0.0, 0.0]);
            lab.tracers = Some(moorlab_page::tracers::Tracers::seed(sea, x0, x1, 9, 3, t));
        }
        let sea = &lab.sim.model().sea;
        let Some(tracers) = lab.tracers.as_mut() else {
            return Vec::new();
        };
        tracers.advance(sea, &mut self.memo, t);
        tracers
            .points
            .iter()
            .flat_map(|p| view.pixel(p[0], p[1]))
            .collect()
    }

    /// The scale bar for `target` CSS pixels: `[metres, CSS pixels]`
    /// ([`scene::scale_bar`]).
    pub fn scale_bar(&self, target: f64) -> Vec<f64> {
        let ppm = self.scale() / self.pixel_ratio;
        let (m, px) = scene::scale_bar(ppm, target);
        vec![m, px]
    }

    /// Pixels per metre of the current view.
    pub fn scale(&self) -> f64 {
        self.view.map(|v| v.pixels_per_metre).unwrap_or(1.0)
    }

    /// Draws output `index` of `lab` (or its live state for an index past
    /// the last output).
    pub fn draw(&mut self, lab: &mut Lab, index: usize) -> Result<(), String> {
        if self.view.is_none() {
            let e = lab.extent();
            self.fit(&e);
        }
        let frame = lab.frame(index);
        let ghost = lab
            .reference
            .as_ref()
            .filter(|r| !r.results.is_empty())
            .map(|r| {
                let i = r
                    .results
                    .time
                    .partition_point(|&v| v < frame.t)
                    .min(r.results.len() - 1);
                Simulation::recorded_frame(&r.results, i)
            });
        let view = self.view.expect("fitted above");
        let sys = lab.sim.model();
        let input = SceneInput {
            frame: &frame,
            lines: &sys.lines,
            sea: &sys.sea,
            buoy_diameter: sys.body.diameter,
            buoy_height: sys.body.height,
            buoy_gk: sys.body.gk,
            tension_scale: lab.tension_scale,
            pixel_ratio: self.pixel_ratio,
            ghost: ghost.as_ref(),
        };
        scene::build(&input, &mut self.memo, &view, &mut self.vertices);
        self.renderer.draw(&self.vertices)
    }
}
