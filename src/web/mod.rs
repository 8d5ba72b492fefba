//! The page's bindings (wasm32 only): thin wasm-bindgen wrappers around the
//! core — [`Lab`] runs a simulation within a per-frame time budget and
//! exports its results, [`Scene`] draws it with wgpu, the plot functions draw
//! the time series with plotters. The page's script (`web/app.js`) owns the
//! forms and the controls; it sees the solver only through these.

mod plots;
mod render;
mod sweep;

use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::physics::system::sea_of;
use crate::results::Stats;
use crate::scenario::{self, share, Scenario, ScenarioError};
use crate::scene::{self, SceneInput, View};
use crate::simulation::{Frame, Simulation, Status};
use crate::sweep::CaseResult;

/// Largest scenario text accepted from the page (bytes).
pub const MAX_SCENARIO_BYTES: usize = 256 * 1024;

#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The preset names.
#[wasm_bindgen]
pub fn presets() -> Vec<String> {
    scenario::preset_names()
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// A preset's scenario JSON, or an empty string for an unknown name.
#[wasm_bindgen]
pub fn preset(name: &str) -> String {
    scenario::preset(name)
        .map(|s| s.to_json())
        .unwrap_or_default()
}

/// Size of the module's linear memory (bytes); it grows, never shrinks.
#[wasm_bindgen]
pub fn memory_bytes() -> f64 {
    (core::arch::wasm32::memory_size(0) * 65536) as f64
}

/// The answer of [`check`] and [`share_decode`] for a failed parse or validation.
fn refusal(error: Option<String>, problems: &[scenario::Problem]) -> String {
    let problems: Vec<_> = problems
        .iter()
        .map(|p| serde_json::json!({"path": p.path, "value": p.value, "message": p.message}))
        .collect();
    serde_json::json!({"ok": false, "error": error, "problems": problems, "warnings": []})
        .to_string()
}

/// Checks a scenario: `{"ok": bool, "error": text or null, "problems":
/// [{"path", "value", "message"}], "warnings": [text]}`.
#[wasm_bindgen]
pub fn check(json: &str) -> String {
    if json.len() > MAX_SCENARIO_BYTES {
        return refusal(
            Some(format!(
                "the scenario is larger than {MAX_SCENARIO_BYTES} bytes"
            )),
            &[],
        );
    }
    match Scenario::from_json(json) {
        Ok(s) => {
            let sea = sea_of(&s);
            let warnings: Vec<String> = sea
                .wave
                .map(|w| w.validity_warnings(sea.gravity))
                .unwrap_or_default();
            serde_json::json!({"ok": true, "error": null, "problems": [], "warnings": warnings})
                .to_string()
        }
        Err(ScenarioError::Parse(e)) => refusal(Some(e), &[]),
        Err(ScenarioError::Invalid(p)) => refusal(None, &p.0),
    }
}

/// Reads a MoorDyn v2 input file onto the scenario `base_json` (its buoy,
/// sea and solver kept; attachments relative to its static equilibrium):
/// `{"ok", "json", "warnings", "error"}`.
#[wasm_bindgen]
pub fn moordyn_import(text: &str, base_json: &str) -> String {
    let result = Scenario::from_json(base_json)
        .map_err(|e| e.to_string())
        .and_then(|base| {
            let pose = crate::report::static_report(&base)
                .map(|r| [r.body.x, r.body.z])
                .map_err(|e| e.to_string())?;
            crate::moordyn::import(text, &base, pose).map_err(|e| e.to_string())
        });
    match result {
        Ok((s, warnings)) => serde_json::json!({"ok": true, "json": s.to_json(), "warnings": warnings, "error": null}).to_string(),
        Err(e) => serde_json::json!({"ok": false, "json": null, "warnings": [], "error": e}).to_string(),
    }
}

/// The share-link payload of a (valid) scenario JSON; empty if it is not one.
#[wasm_bindgen]
pub fn share_encode(json: &str) -> String {
    Scenario::from_json(json)
        .map(|s| share::encode(&s))
        .unwrap_or_default()
}

/// Decodes a share-link payload: as [`check`], plus `"json"`, the
/// scenario, when it is usable.
#[wasm_bindgen]
pub fn share_decode(payload: &str) -> String {
    match share::decode(payload) {
        Ok(s) => serde_json::json!({"ok": true, "json": s.to_json(), "error": null, "problems": [], "warnings": []}).to_string(),
        Err(share::ShareError::Scenario(ScenarioError::Invalid(p))) => refusal(None, &p.0),
        Err(e) => refusal(Some(e.to_string()), &[]),
    }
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
    wall_ms: f64,
    /// The simulated time the page's clock has asked for (s). Steps overshoot
    /// it a little; it is kept apart so that the overshoot never accumulates.
    clock: f64,
    /// A pinned run to compare with.
    reference: Option<Reference>,
}

/// A pinned run: its name and what it recorded.
#[wasm_bindgen]
pub struct Reference {
    name: String,
    results: crate::results::Results,
}

#[wasm_bindgen]
impl Reference {
    pub fn name(&self) -> String {
        self.name.clone()
    }
}

#[wasm_bindgen]
impl Lab {
    /// Validates the scenario and solves its static equilibrium; the error
    /// is a message for the page.
    #[wasm_bindgen(constructor)]
    pub fn new(json: &str) -> Result<Lab, String> {
        if json.len() > MAX_SCENARIO_BYTES {
            return Err(format!(
                "the scenario is larger than {MAX_SCENARIO_BYTES} bytes"
            ));
        }
        let scenario = Scenario::from_json(json).map_err(|e| e.to_string())?;
        let sim = Simulation::new(&scenario).map_err(|e| e.to_string())?;
        let mut lab = Lab {
            sim,
            tension_scale: 0.0,
            wall_ms: 0.0,
            clock: 0.0,
            reference: None,
        };
        lab.update_scale();
        Ok(lab)
    }

    /// The colour map spans the largest top tension of the last 30 s,
    /// rounded up to 1, 2 or 5 × 10^k N so the legend reads cleanly (a
    /// start-up snap does not wash out the colours for the rest of the run).
    fn update_scale(&mut self) {
        let r = self.sim.results();
        let window = (30.0 / self.sim.scenario.solver.output_interval).ceil() as usize;
        let from = r.len().saturating_sub(window.max(1));
        let peak = r
            .lines
            .iter()
            .flat_map(|l| l.top_tension[from..].iter())
            .fold(0.0f64, |a, &v| a.max(v));
        if peak > 0.0 && peak.is_finite() {
            let e = 10f64.powf(peak.log10().floor());
            let m = [1.0, 2.0, 5.0, 10.0]
                .into_iter()
                .find(|m| m * e >= peak)
                .unwrap_or(10.0);
            self.tension_scale = m * e;
        }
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
            if steps % 16 == 0 && now_ms() - start > budget_ms {
                break;
            }
        }
        self.wall_ms += now_ms() - start;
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

    /// Wall time spent stepping (ms).
    pub fn wall_ms(&self) -> f64 {
        self.wall_ms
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

    pub fn steps(&self) -> f64 {
        self.sim.work().0 as f64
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

    /// Per line: max, min, mean top tension and fairlead force; max offset,
    /// heave range, most masses on the seabed — as JSON.
    pub fn summary(&self) -> String {
        let r = self.sim.results();
        let stats = |v: &[f64]| {
            Stats::of(v).map(|s| serde_json::json!({"min": s.min, "max": s.max, "mean": s.mean, "std": s.std, "peak_third": s.peak_third}))
        };
        let x0 = r.body[0].first().copied().unwrap_or(0.0);
        let safety = r.line_summaries(&self.sim.scenario.lines);
        let lines: Vec<_> = r
            .lines
            .iter()
            .zip(safety)
            .map(|(l, safety)| {
                serde_json::json!({
                    "top_tension": stats(&l.top_tension),
                    "fairlead_force": stats(&l.fairlead[2]),
                    "seabed_nodes_max": l.seabed_nodes.iter().fold(0.0f64, |a, &v| a.max(v)),
                    "slack_segments_max": l.slack_segments.iter().fold(0.0f64, |a, &v| a.max(v)),
                    "max_tension": safety["max_tension"],
                    "safety_factor": safety["safety_factor"],
                    "broke": safety["broke"],
                })
            })
            .collect();
        let offset = r.body[0].iter().fold(0.0f64, |a, &v| a.max((v - x0).abs()));
        let z = Stats::of(&r.body[1]);
        // Against a pinned run: both runs' figures and this one's minus the reference's.
        let comparison = self.reference.as_ref().map(|f| {
            let mut c = crate::sweep::compare(
                &CaseResult::of(0.0, &f.results, String::new(), 0.0),
                &CaseResult::of(0.0, r, String::new(), 0.0),
            );
            c["name"] = f.name.clone().into();
            c
        });
        serde_json::json!({
            "comparison": comparison,
            "lines": lines,
            "max_offset": offset,
            "heave_range": z.map(|s| s.max - s.min),
            "roll": stats(&r.body[2]),
            "time": self.sim.time(),
        })
        .to_string()
    }

    /// Values of every column at the output nearest to `t` (s), as JSON
    /// `{"t", "x", …}` keyed by CSV header.
    pub fn readout(&self, t: f64) -> String {
        let r = self.sim.results();
        if r.is_empty() {
            return "{}".into();
        }
        let i = r.time.partition_point(|&v| v < t).min(r.len() - 1);
        let mut map = serde_json::Map::new();
        for c in r.columns() {
            map.insert(c.header(), c.values[i].into());
        }
        serde_json::Value::Object(map).to_string()
    }

    /// Draws the buoy's x, z and θ on three canvases and each line's
    /// fairlead tension on a fourth. Returns the time-axis geometry of each
    /// as JSON `[{"left", "right", "t0", "t1"}, …]` for the hover readout.
    pub fn draw_plots(
        &self,
        x: HtmlCanvasElement,
        z: HtmlCanvasElement,
        theta: HtmlCanvasElement,
        tension: HtmlCanvasElement,
    ) -> Result<String, String> {
        let r = self.sim.results();
        let reference = self.reference.as_ref().map(|f| &f.results);
        let d = self.duration().max(
            reference
                .and_then(|f| f.time.last().copied())
                .unwrap_or(0.0),
        );
        const REF: plots::RGBColor = plots::RGBColor(150, 150, 150);
        // A curve of this run and, under it, the same one of the reference.
        let body = |k: usize, label: &str, c: usize| {
            let mut v = vec![];
            if let Some(f) = reference {
                v.push((format!("{label} (ref)"), f.body[k].clone(), REF, true));
            }
            v.push((
                label.to_string(),
                r.body[k].clone(),
                plots::PALETTE[c],
                false,
            ));
            v
        };
        let mut tensions = vec![];
        if let Some(f) = reference {
            for (i, l) in f.lines.iter().enumerate() {
                tensions.push((
                    format!("line {} (ref)", i + 1),
                    l.fairlead[2]
                        .iter()
                        .map(|v| v / 1000.0)
                        .collect::<Vec<f64>>(),
                    REF,
                    true,
                ));
            }
        }
        for (i, l) in r.lines.iter().enumerate() {
            tensions.push((
                format!("line {}", i + 1),
                l.fairlead[2].iter().map(|v| v / 1000.0).collect(),
                plots::PALETTE[i % plots::PALETTE.len()],
                false,
            ));
        }
        let draw = |canvas: HtmlCanvasElement,
                    title: &str,
                    unit: &str,
                    series: &[(String, Vec<f64>, plots::RGBColor, bool)]| {
            let curves: Vec<plots::Curve> = series
                .iter()
                .map(|(label, v, colour, is_ref)| plots::Curve {
                    label: label.clone(),
                    values: v,
                    colour: *colour,
                    times: is_ref.then(|| &reference.expect("a reference").time[..]),
                })
                .collect();
            plots::draw(canvas, title, unit, &r.time, &curves, d)
        };
        let g = [
            draw(x, "Buoy x", "x [m]", &body(0, "x", 0))?,
            draw(z, "Buoy z", "z [m]", &body(1, "z", 1))?,
            draw(theta, "Buoy roll θ", "θ [rad]", &body(2, "θ", 2))?,
            draw(tension, "Fairlead tension", "T [kN]", &tensions)?,
        ];
        Ok(serde_json::to_string(&g.iter().map(|g| serde_json::json!({"left": g.left, "right": g.right, "t0": g.t0, "t1": g.t1})).collect::<Vec<_>>()).unwrap_or_default())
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
        crate::moordyn::export(&self.sim.scenario, [eq[0], eq[1], eq[2]])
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
        let f = self.sim.live_frame();
        let depth = self.sim.system().sea.depth;
        let (mut lo, mut hi) = ([f.body[0], 0.0], [f.body[0], depth]);
        for l in &f.lines {
            for p in &l.points {
                lo[0] = lo[0].min(p[0]);
                hi[0] = hi[0].max(p[0]);
            }
        }
        let b = &self.sim.system().body;
        let pad = b.diameter.max(0.1 * (hi[0] - lo[0]));
        vec![
            lo[0] - pad,
            -0.08 * depth,
            hi[0] + pad,
            depth + b.height.max(0.15 * depth),
        ]
    }
}

/// The scene: a wgpu surface on a canvas and the view onto the world.
#[wasm_bindgen]
pub struct Scene {
    renderer: render::Renderer,
    view: Option<View>,
    vertices: Vec<scene::Vertex>,
    pixel_ratio: f64,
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
        let sys = lab.sim.system();
        let input = SceneInput {
            frame: &frame,
            sea: &sys.sea,
            buoy_diameter: sys.body.diameter,
            buoy_height: sys.body.height,
            buoy_gk: sys.body.gk,
            tension_scale: lab.tension_scale,
            pixel_ratio: self.pixel_ratio,
            ghost: ghost.as_ref(),
        };
        scene::build(&input, &view, &mut self.vertices);
        self.renderer.draw(&self.vertices)
    }
}
