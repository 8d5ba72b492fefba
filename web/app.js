// Moorlab's page: forms, controls and the animation loop. The solver, the
// scene and the plots are Rust (wasm); this script only edits scenarios,
// drives the clock and moves data between the two.

const FIELDS = [
  ["Environment", "environment.gravity", "Gravity", "m/s²", { min: 0.1, max: 100 }],
  ["Environment", "environment.water_density", "Water density", "kg/m³", { min: 1, max: 2000 }],
  ["Environment", "environment.depth", "Water depth", "m", { min: 0.5, max: 10000 }],
  ["Environment", "environment.seabed.stiffness", "Seabed stiffness per mass", "N/m", { min: 0 }],
  ["Environment", "environment.seabed.damping", "Seabed damping", "N·s/m", { min: 0 }],
  ["Environment", "environment.seabed.friction", "Seabed friction coefficient", "–", { min: 0, max: 10 }],
  ["Environment", "environment.seabed.friction_speed", "Friction smoothing speed", "m/s", { min: 1e-6, max: 10 }],
  ["Waves", "waves.kind", "Waves", "", { options: [["none", "none (still water)"], ["stokes2", "regular Stokes 2nd order"], ["jonswap", "irregular: JONSWAP spectrum"], ["pierson-moskowitz", "irregular: Pierson–Moskowitz spectrum"]] }],
  ["Waves", "waves.height", "Wave height H", "m", { min: 0, max: 100 }],
  ["Waves", "waves.period", "Period T (blank if λ given)", "s", { optional: true, min: 0.5, max: 100 }],
  ["Waves", "waves.wavelength", "Wavelength λ (blank if T given)", "m", { optional: true, min: 0.5, max: 10000 }],
  ["Waves", "waves.phase", "Phase φ", "rad", {}],
  ["Waves", "waves.direction", "Direction", "", { options: [["+x", "towards +x"], ["-x", "towards −x"]] }],
  ["Waves", "waves.ramp_time", "Ramp-in time", "s", { min: 0 }],
  ["Waves", "waves.significant_height", "Irregular: significant height Hs", "m", { min: 0, max: 50 }],
  ["Waves", "waves.peak_period", "Irregular: peak period Tp", "s", { min: 1, max: 40 }],
  ["Waves", "waves.gamma", "JONSWAP peak factor γ", "–", { min: 1, max: 10 }],
  ["Waves", "waves.seed", "Irregular: random seed", "–", { min: 0, max: 9007199254740991, step: 1 }],
  ["Waves", "waves.components", "Irregular: components", "–", { min: 1, max: 500, step: 1 }],
  ["Current", "current.kind", "Current", "", { options: [["uniform", "uniform"], ["profile", "profile over depth"]] }],
  ["Current", "current.speed", "Uniform speed (+x)", "m/s", { min: -10, max: 10 }],
  ["Current", "current.profile", "Profile: z [m] : speed [m/s]; …", "", { profile: true }],
  ["Buoy", "buoy.diameter", "Diameter D", "m", { min: 0.01, max: 1000 }],
  ["Buoy", "buoy.height", "Height h", "m", { min: 0.01, max: 1000 }],
  ["Buoy", "buoy.mass", "Mass M0", "kg", { min: 0 }],
  ["Buoy", "buoy.inertia", "Inertia I3 (blank: solid)", "kg·m²", { optional: true, min: 0 }],
  ["Buoy", "buoy.gk", "GK, G above base (blank: h/2)", "m", { optional: true, min: 0 }],
  ["Buoy", "buoy.metacentric_height", "GM (blank: from draft)", "m", { optional: true }],
  ["Buoy", "buoy.drag_sway", "Drag coefficient, sway", "–", { min: 0, max: 100 }],
  ["Buoy", "buoy.drag_heave", "Drag coefficient, heave", "–", { min: 0, max: 100 }],
  ["Buoy", "buoy.added_mass[0][0]", "Added mass Axx", "kg", {}],
  ["Buoy", "buoy.added_mass[0][1]", "Added mass Axz", "kg", {}],
  ["Buoy", "buoy.added_mass[1][0]", "Added mass Azx", "kg", {}],
  ["Buoy", "buoy.added_mass[1][1]", "Added mass Azz", "kg", {}],
  ["Buoy", "buoy.added_inertia", "Added rotational inertia", "kg·m²", { min: 0 }],
  ["Buoy", "buoy.heave_damping", "Heave damping ch", "N·s/m", { min: 0 }],
  ["Buoy", "buoy.roll_damping", "Roll damping cr", "N·m·s/rad", { min: 0 }],
  ["Buoy", "buoy.position.x", "Position x (first guess)", "m", {}],
  ["Buoy", "buoy.position.z", "Position z (blank: floating)", "m", { optional: true }],
  ["Buoy", "buoy.position.theta", "Roll θ", "rad", { min: -3.1416, max: 3.1416 }],
  ["Buoy", "buoy.motion.kind", "Motion", "", { options: [["free", "free (3 DOF)"], ["prescribed", "prescribed"]] }],
  ["Buoy", "buoy.motion.amplitude[0]", "Prescribed surge amplitude", "m", {}],
  ["Buoy", "buoy.motion.amplitude[1]", "Prescribed heave amplitude", "m", {}],
  ["Buoy", "buoy.motion.amplitude[2]", "Prescribed roll amplitude", "rad", {}],
  ["Buoy", "buoy.motion.period", "Prescribed period", "s", { min: 0.1 }],
  ["Buoy", "buoy.motion.phase", "Prescribed phase", "rad", {}],
  ["Solver", "solver.duration", "Duration", "s", { min: 0, max: 86400 }],
  ["Solver", "solver.output_interval", "Output interval", "s", { min: 0.0001, max: 3600 }],
  ["Solver", "solver.rtol", "Relative tolerance", "–", { min: 1e-13, max: 0.1 }],
  ["Solver", "solver.atol", "Absolute tolerance", "–", { min: 1e-13, max: 1 }],
  ["Solver", "solver.max_step", "Largest step", "s", { min: 1e-6, max: 100 }],
  ["Solver", "solver.start", "Start from", "", { options: [["equilibrium", "static equilibrium"], ["offset", "equilibrium + offset"], ["position", "the buoy's position"]] }],
  ["Solver", "solver.offset[0]", "Offset x", "m", {}],
  ["Solver", "solver.offset[1]", "Offset z", "m", {}],
  ["Solver", "solver.offset[2]", "Offset θ", "rad", {}],
];

const LINE_COLUMNS = [
  ["name", "Name", "", { text: true }],
  ["attachment[0]", "Attach p1", "m", {}],
  ["attachment[1]", "Attach p2", "m", {}],
  ["anchor[0]", "Anchor x", "m", {}],
  ["anchor[1]", "Anchor z", "m", {}],
  ["length", "Length", "m", { min: 0 }],
  ["diameter", "Diameter", "m", { min: 0 }],
  ["mass_per_length", "Mass/length", "kg/m", { min: 0 }],
  ["modulus", "Modulus E", "Pa", { min: 0 }],
  ["masses", "Masses", "–", { min: 1, max: 1000, step: 1 }],
  ["damping.kind", "Damping", "", { options: [["ratio", "ratio ζ"], ["coefficient", "cs N·s/m"]] }],
  ["damping.value", "Damping value", "", { min: 0 }],
  ["cdn", "Cdn", "–", { min: 0 }],
  ["cdt", "Cdt", "–", { min: 0 }],
  ["can", "Can", "–", { min: 0 }],
  ["cat", "Cat", "–", { min: 0 }],
  ["anchor_motion.amplitude[0]", "Anchor ax", "m", {}],
  ["anchor_motion.amplitude[1]", "Anchor az", "m", {}],
  ["anchor_motion.period", "Anchor period", "s", { min: 0.1 }],
  ["breaking_load", "Breaking load (blank: none)", "N", { optional: true, min: 0 }],
  ["break_time", "Break at (blank: never)", "s", { optional: true, min: 0 }],
];

const SESSION_KEY = "moorlab.session";
const MAX_SESSION = 512 * 1024;
const MAX_FILE = 256 * 1024;

const $ = (id) => document.getElementById(id);

function pathParts(path) {
  return path.replace(/\[(\d+)\]/g, ".$1").split(".").map((p) => (/^\d+$/.test(p) ? Number(p) : p));
}
function getPath(obj, path) {
  return pathParts(path).reduce((o, k) => (o == null ? undefined : o[k]), obj);
}
function setPath(obj, path, value) {
  const parts = pathParts(path);
  let o = obj;
  for (let i = 0; i < parts.length - 1; i++) {
    if (o[parts[i]] == null) o[parts[i]] = typeof parts[i + 1] === "number" ? [] : {};
    o = o[parts[i]];
  }
  o[parts[parts.length - 1]] = value;
}

const idOf = (path) => "f-" + path.replace(/[^a-z0-9]+/gi, "-");
const fmt = (v, d = 1) => (Number.isFinite(v) ? v.toFixed(d) : "–");

/** A select for fields with options, otherwise a text input (numbers are parsed by the page). */
function makeInput(opts) {
  if (opts.options) {
    const select = document.createElement("select");
    for (const [v, t] of opts.options) {
      const o = document.createElement("option");
      o.value = v;
      o.textContent = t;
      select.append(o);
    }
    return select;
  }
  const input = document.createElement("input");
  input.type = "text";
  input.inputMode = opts.text || opts.profile ? "text" : "decimal";
  input.autocomplete = "off";
  input.spellcheck = false;
  return input;
}

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement("a");
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

class App {
  constructor(wasm) {
    this.wasm = wasm;
    this.lab = null;
    this.scene = null;
    this.scenario = null; // the running, valid scenario
    this.draft = null; // what the form shows
    this.localErrors = new Map(); // path -> message from parsing the input itself
    this.playing = false;
    this.viewIndex = null; // null: live
    this.lastFrame = null;
    this.lastPlots = 0;
    this.plotGeometry = [];
    this.frameTimes = [];
    this.speedFactor = 0;
    this.stats = { firstFrameMs: null, frames: 0 };
    this.dirty = true; // redraw the scene on the next frame even if paused
    window.moorlab = this; // for tests and the curious
  }

  async start() {
    this.buildFields();
    this.buildLineHeader();
    for (const name of this.wasm.presets()) {
      const o = document.createElement("option");
      o.value = name;
      o.textContent = name;
      $("preset").append(o);
    }
    this.bindControls();
    try {
      this.scene = await this.wasm.Scene.create($("scene"));
      $("backend").textContent = this.scene.backend();
    } catch (e) {
      this.showMessage(`Cannot draw the scene: ${e}. The simulation and plots still work.`);
    }
    // A share link wins; otherwise the last session (running scenario and
    // unapplied edits) comes back; otherwise the default preset.
    const linked = this.scenarioFromLink();
    const saved = linked ? null : this.restoreSession();
    const initial = linked ?? saved?.scenario ?? this.wasm.preset("report-appendix-b");
    if (!this.load(initial, !linked && !saved) && saved) this.load(this.wasm.preset("report-appendix-b"), true);
    if (saved?.draft) {
      this.draft = saved.draft;
      this.fillForm();
    }
    new ResizeObserver(() => this.resize()).observe($("scene"));
    this.resize();
    this.playing = true;
    this.updatePlay();
    requestAnimationFrame((t) => this.tick(t));
  }

  scenarioFromLink() {
    const m = location.hash.match(/^#s=(.*)$/s);
    if (!m) return null;
    // Decoded, parsed and validated by the solver (src/scenario/share.rs).
    const r = JSON.parse(this.wasm.share_decode(m[1]));
    if (r.ok) return r.json;
    const why = r.error ?? r.problems.map((p) => `${p.path} = ${p.value}: ${p.message}`).join("; ");
    this.showMessage(`The share link could not be used (${why}); the default scenario is loaded instead.`);
    return null;
  }

  /** The last session from local storage, validated; null if none or unusable. */
  restoreSession() {
    try {
      const text = localStorage.getItem(SESSION_KEY);
      if (!text || text.length > MAX_SESSION) return null;
      const saved = JSON.parse(text);
      if (typeof saved?.scenario !== "string" || !JSON.parse(this.wasm.check(saved.scenario)).ok) return null;
      const draft = typeof saved.draft === "string" ? JSON.parse(saved.draft) : null;
      return { scenario: saved.scenario, draft: draft && typeof draft === "object" && Array.isArray(draft.lines) ? draft : null };
    } catch {
      return null;
    }
  }

  saveSession() {
    try {
      localStorage.setItem(SESSION_KEY, JSON.stringify({ scenario: JSON.stringify(this.scenario), draft: JSON.stringify(this.draft) }));
    } catch {
      // Storage full or disabled: the page works on without it.
    }
  }

  // --- the scenario form -------------------------------------------------

  buildFields() {
    const groups = new Map();
    for (const [group, path, label, unit, opts] of FIELDS) {
      if (!groups.has(group)) {
        const fs = document.createElement("fieldset");
        const lg = document.createElement("legend");
        lg.textContent = group;
        fs.append(lg);
        $("fields").append(fs);
        groups.set(group, fs);
      }
      const div = document.createElement("div");
      div.className = "field";
      const id = idOf(path);
      const lab = document.createElement("label");
      lab.htmlFor = id;
      lab.textContent = unit && unit !== "–" ? `${label} [${unit}]` : label;
      const input = makeInput(opts);
      input.id = id;
      input.dataset.path = path;
      input.setAttribute("aria-describedby", id + "-err");
      if (opts.min != null || opts.max != null) {
        input.title = `${opts.min ?? "−∞"} to ${opts.max ?? "∞"}${unit && unit !== "–" ? " " + unit : ""}${opts.optional ? "; blank: automatic" : ""}`;
      }
      const err = document.createElement("span");
      err.className = "error";
      err.id = id + "-err";
      div.append(lab, input, err);
      groups.get(group).append(div);
      input.addEventListener("input", () => this.edit(path, input.value, opts));
      input.addEventListener("change", () => this.edit(path, input.value, opts));
    }
  }

  buildLineHeader() {
    const tr = document.createElement("tr");
    for (const [, label, unit] of LINE_COLUMNS) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = unit && unit !== "–" ? `${label} [${unit}]` : label;
      tr.append(th);
    }
    const th = document.createElement("th");
    th.textContent = "";
    tr.append(th);
    $("lines").tHead.append(tr);
    $("addline").addEventListener("click", () => {
      const lines = this.draft.lines;
      const copy = structuredClone(lines[lines.length - 1] ?? JSON.parse(this.wasm.preset("report-test")).lines[0]);
      copy.name = `line ${lines.length + 1}`;
      lines.push(copy);
      this.fillLines();
      this.recheck();
    });
  }

  fillLines() {
    const body = $("lines").tBodies[0];
    body.replaceChildren();
    this.draft.lines.forEach((line, i) => {
      const tr = document.createElement("tr");
      for (const [key, label, unit, opts] of LINE_COLUMNS) {
        const td = document.createElement("td");
        const path = `lines[${i}].${key}`;
        const input = makeInput(opts);
        input.id = idOf(path);
        input.dataset.path = path;
        input.setAttribute("aria-label", `Line ${i + 1} ${label}${unit && unit !== "–" ? ` [${unit}]` : ""}`);
        const v = getPath(line, key);
        input.value = v ?? "";
        input.addEventListener("input", () => this.edit(path, input.value, opts));
        input.addEventListener("change", () => this.edit(path, input.value, opts));
        td.append(input);
        tr.append(td);
      }
      const td = document.createElement("td");
      const dup = document.createElement("button");
      dup.type = "button";
      dup.textContent = "Duplicate";
      dup.setAttribute("aria-label", `Duplicate line ${i + 1}`);
      dup.addEventListener("click", () => {
        const c = structuredClone(this.draft.lines[i]);
        c.name = `${c.name || "line"} copy`;
        this.draft.lines.splice(i + 1, 0, c);
        this.fillLines();
        this.recheck();
      });
      const rm = document.createElement("button");
      rm.type = "button";
      rm.textContent = "Remove";
      rm.setAttribute("aria-label", `Remove line ${i + 1}`);
      rm.addEventListener("click", () => {
        this.draft.lines.splice(i, 1);
        for (const k of [...this.localErrors.keys()]) if (k.startsWith("lines[")) this.localErrors.delete(k);
        this.fillLines();
        this.recheck();
      });
      const err = document.createElement("div");
      err.className = "error-cell";
      err.id = `line-${i}-err`;
      td.append(dup, rm, err);
      tr.append(td);
      body.append(tr);
    });
  }

  fillForm() {
    for (const [, path, , , opts] of FIELDS) {
      const input = $(idOf(path));
      const v = getPath(this.draft, path);
      if (opts.profile) input.value = (v ?? []).map((p) => `${p.z}:${p.speed}`).join("; ");
      else input.value = v ?? "";
    }
    this.localErrors.clear();
    this.fillLines();
    this.recheck();
  }

  edit(path, text, opts) {
    const t = text.trim();
    this.localErrors.delete(path);
    if (opts.options || opts.text) {
      setPath(this.draft, path, text);
    } else if (opts.profile) {
      const pts = [];
      let bad = false;
      for (const part of t.split(";").map((s) => s.trim()).filter(Boolean)) {
        const m = part.match(/^(\S+)\s*:\s*(\S+)$/);
        const z = m ? Number(m[1]) : NaN;
        const u = m ? Number(m[2]) : NaN;
        if (!Number.isFinite(z) || !Number.isFinite(u)) bad = true;
        else pts.push({ z, speed: u });
      }
      if (bad) this.localErrors.set(path, "write each point as z:speed, separated by ;");
      else setPath(this.draft, path, pts);
    } else if (t === "" && opts.optional) {
      setPath(this.draft, path, null);
    } else {
      const v = t === "" ? NaN : Number(t);
      if (!Number.isFinite(v)) {
        this.localErrors.set(path, t === "" ? "enter a number" : `"${t}" is not a finite number`);
      } else if (opts.step === 1 && (!Number.isInteger(v) || v < (opts.min ?? 0) || v > (opts.max ?? 1e9))) {
        this.localErrors.set(path, `must be a whole number from ${opts.min ?? 0} to ${opts.max ?? 1e9}`);
      } else {
        setPath(this.draft, path, v);
      }
    }
    this.recheck();
  }

  recheck() {
    const json = JSON.stringify(this.draft);
    const r = JSON.parse(this.wasm.check(json));
    const messages = new Map(this.localErrors);
    for (const p of r.problems) if (!messages.has(p.path)) messages.set(p.path, `${p.message} (now ${p.value})`);
    document.querySelectorAll("[data-path]").forEach((el) => {
      const msg = messages.get(el.dataset.path);
      el.setAttribute("aria-invalid", msg ? "true" : "false");
      const err = $(el.id + "-err");
      if (err) err.textContent = msg ?? "";
    });
    // Problems with no input of their own (e.g. "lines", "buoy.added_mass").
    this.draft.lines.forEach((_, i) => {
      const cell = $(`line-${i}-err`);
      if (cell) cell.textContent = [...messages].filter(([k]) => k.startsWith(`lines[${i}].`)).map(([k, m]) => `${k.split(".").slice(1).join(".")}: ${m}`).join("\n");
    });
    const loose = [...messages].filter(([k]) => !document.querySelector(`[data-path="${CSS.escape(k)}"]`) && !/^lines\[\d+\]\./.test(k));
    const state = $("formstate");
    const count = messages.size + (r.error ? 1 : 0);
    state.className = count ? "bad" : "";
    state.textContent = count
      ? `${count} problem${count > 1 ? "s" : ""}: fix ${count > 1 ? "them" : "it"} to apply. ${loose.map(([k, m]) => `${k}: ${m}`).join(" ")}${r.error ?? ""}`
      : r.warnings.length
        ? `Valid, with warnings: ${r.warnings.join(" ")}`
        : json === JSON.stringify(this.scenario) ? "The form shows the running scenario." : "Valid: apply to restart with these changes.";
    $("apply").disabled = count > 0;
    this.draftOk = count === 0;
    if (this.scenario) this.saveSession();
    return this.draftOk;
  }

  // --- running ------------------------------------------------------------

  load(json, fromPreset = false) {
    let lab;
    try {
      lab = new this.wasm.Lab(json);
    } catch (e) {
      this.showMessage(`Could not start this scenario: ${e}`);
      return false;
    }
    this.lab?.free();
    this.lab = lab;
    if (this.refSnap) lab.set_reference(this.refSnap);
    this.scenario = JSON.parse(json);
    this.draft = structuredClone(this.scenario);
    if (fromPreset && this.scenario.name) $("preset").value = this.scenario.name;
    this.viewIndex = null;
    this.fillForm();
    this.fillSweepFields();
    this.hideMessage();
    if (this.scene) {
      this.scene.fit(this.lab.extent());
      this.resize();
    }
    this.lastPlots = 0;
    this.dirty = true;
    this.plotsStale = true;
    return true;
  }

  apply() {
    if (!this.recheck()) return;
    if (this.load(JSON.stringify(this.draft))) {
      this.playing = true;
      this.updatePlay();
    }
  }

  resize() {
    if (!this.scene) return;
    const c = $("scene");
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(c.clientWidth * dpr));
    const h = Math.max(1, Math.round(c.clientHeight * dpr));
    c.width = w;
    c.height = h;
    this.scene.resize(w, h, dpr);
    this.dirty = true;
    if (this.lab && !this.fitted) {
      this.scene.fit(this.lab.extent());
      this.fitted = true;
    }
  }

  bindControls() {
    $("play").addEventListener("click", () => {
      this.playing = !this.playing;
      if (this.playing) this.viewIndex = null;
      this.updatePlay();
    });
    $("step").addEventListener("click", () => {
      this.playing = false;
      this.viewIndex = null;
      this.lab?.advance(this.lab.output_interval(), 500);
      this.dirty = true;
      this.plotsStale = true;
      this.updatePlay();
    });
    $("reset").addEventListener("click", () => {
      if (this.scenario) this.load(JSON.stringify(this.scenario));
      this.playing = false;
      this.updatePlay();
    });
    $("preset").addEventListener("change", () => {
      this.load(this.wasm.preset($("preset").value), true);
      this.playing = true;
      this.updatePlay();
    });
    $("scrub").addEventListener("input", () => {
      this.playing = false;
      const i = Number($("scrub").value);
      this.viewIndex = i >= this.lab.outputs() - 1 ? null : i;
      this.dirty = true;
      this.updatePlay();
    });
    $("form").addEventListener("submit", (e) => {
      e.preventDefault();
      this.apply();
    });
    $("dlcsv").addEventListener("click", () => this.lab && download(`${this.scenario.name || "moorlab"}-results.csv`, "text/csv", this.lab.csv()));
    $("sweep-run").addEventListener("click", () => this.startSweep());
    $("dlmoordyn").addEventListener("click", () => this.lab && download(`${this.scenario.name || "moorlab"}.dat`, "text/plain", this.lab.moordyn()));
    $("loadmoordyn").addEventListener("change", async (e) => {
      const file = e.target.files[0];
      e.target.value = "";
      if (!file) return;
      if (file.size > MAX_FILE) return this.showMessage(`${file.name} is larger than the limit of ${MAX_FILE / 1024} KiB.`);
      const r = JSON.parse(this.wasm.moordyn_import(await file.text(), JSON.stringify(this.scenario)));
      if (!r.ok) return this.showMessage(`${file.name} was not loaded: ${r.error}`);
      if (this.load(r.json) && r.warnings.length) this.showMessage(`${file.name} loaded onto the current buoy and sea. Note: ${r.warnings.join("; ")}`);
    });
    $("pin").addEventListener("click", () => {
      this.refSnap?.free();
      this.refSnap = this.lab.snapshot();
      this.lab.set_reference(this.refSnap);
      $("unpin").disabled = false;
      this.dirty = true;
      this.plotsStale = true;
    });
    $("unpin").addEventListener("click", () => {
      this.refSnap?.free();
      this.refSnap = null;
      this.lab.clear_reference();
      $("unpin").disabled = true;
      $("comparison").textContent = "";
      this.dirty = true;
      this.plotsStale = true;
    });
    $("curve-restoring").addEventListener("click", () => this.curve("restoring"));
    $("curve-excursion").addEventListener("click", () => this.curve("excursion"));
    $("sweep-cancel").addEventListener("click", () => this.stopSweep("Sweep cancelled."));
    $("sweep-csv").addEventListener("click", () => this.sweepCsv && download(`${this.scenario.name || "moorlab"}-sweep.csv`, "text/csv", this.sweepCsv));
    $("dljson").addEventListener("click", () => download(`${this.scenario.name || "moorlab"}.json`, "application/json", JSON.stringify(this.scenario, null, 2)));
    $("load").addEventListener("change", async (e) => {
      const file = e.target.files[0];
      e.target.value = "";
      if (!file) return;
      if (file.size > MAX_FILE) return this.showMessage(`${file.name} is larger than the limit of ${MAX_FILE / 1024} KiB.`);
      const text = await file.text();
      const r = JSON.parse(this.wasm.check(text));
      if (!r.ok) {
        const list = r.error ?? r.problems.map((p) => `${p.path} = ${p.value}: ${p.message}`).join("; ");
        return this.showMessage(`${file.name} was not loaded: ${list}`);
      }
      this.load(text);
    });
    $("share").addEventListener("click", async () => {
      const link = `${location.origin}${location.pathname}#s=${this.wasm.share_encode(JSON.stringify(this.scenario))}`;
      history.replaceState(null, "", link);
      try {
        await navigator.clipboard.writeText(link);
        $("sharestate").textContent = "Link copied; it is also in the address bar.";
      } catch {
        $("sharestate").textContent = "The link is in the address bar.";
      }
    });
    // Zoom and pan: wheel, drag, pinch.
    const c = $("scene");
    const pointers = new Map();
    let pinch = 0;
    c.addEventListener("wheel", (e) => {
      e.preventDefault();
      const dpr = window.devicePixelRatio || 1;
      this.scene?.zoom(Math.exp(-e.deltaY * 0.0015), e.offsetX * dpr, e.offsetY * dpr);
      this.dirty = true;
    }, { passive: false });
    c.addEventListener("pointerdown", (e) => {
      c.setPointerCapture(e.pointerId);
      pointers.set(e.pointerId, [e.offsetX, e.offsetY]);
    });
    c.addEventListener("pointermove", (e) => {
      if (!pointers.has(e.pointerId) || !this.scene) return;
      const dpr = window.devicePixelRatio || 1;
      const [px, py] = pointers.get(e.pointerId);
      pointers.set(e.pointerId, [e.offsetX, e.offsetY]);
      this.dirty = true;
      if (pointers.size === 1) {
        this.scene.pan((e.offsetX - px) * dpr, (e.offsetY - py) * dpr);
      } else if (pointers.size === 2) {
        const [a, b] = [...pointers.values()];
        const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
        if (pinch > 0) this.scene.zoom(d / pinch, ((a[0] + b[0]) / 2) * dpr, ((a[1] + b[1]) / 2) * dpr);
        pinch = d;
      }
    });
    const up = (e) => {
      pointers.delete(e.pointerId);
      if (pointers.size < 2) pinch = 0;
    };
    c.addEventListener("pointerup", up);
    c.addEventListener("pointercancel", up);
    c.addEventListener("dblclick", () => {
      if (this.scene && this.lab) this.scene.fit(this.lab.extent());
      this.dirty = true;
    });
    // Hover readout on the plots.
    const names = [["x [m]"], ["z [m]"], ["theta [rad]"], null];
    ["plot-x", "plot-z", "plot-theta", "plot-tension"].forEach((id, k) => {
      const canvas = $(id);
      canvas.addEventListener("mousemove", (e) => {
        const g = this.plotGeometry[k];
        if (!g || !this.lab) return;
        const px = (e.offsetX * canvas.width) / canvas.clientWidth;
        if (px < g.left || px > g.right) return this.hideReadout();
        const t = g.t0 + ((px - g.left) / (g.right - g.left)) * (g.t1 - g.t0);
        const r = JSON.parse(this.lab.readout(t));
        const keys = names[k] ?? Object.keys(r).filter((n) => /fairlead_force/.test(n));
        const lines = [`t = ${fmt(r["t [s]"], 2)} s`, ...keys.map((n) => (/force/.test(n) ? `${n.replace("_fairlead_force [N]", "")}: ${fmt(r[n] / 1000, 1)} kN` : `${n}: ${fmt(r[n], 3)}`))];
        const box = $("readout");
        box.textContent = lines.join("\n");
        box.hidden = false;
        const host = canvas.parentElement.getBoundingClientRect();
        const plots = $("readout").parentElement.getBoundingClientRect();
        box.style.left = `${host.left - plots.left + e.offsetX + 12}px`;
        box.style.top = `${host.top - plots.top + e.offsetY + 12}px`;
      });
      canvas.addEventListener("mouseleave", () => this.hideReadout());
    });
    document.addEventListener("keydown", (e) => {
      if (e.target.closest("input, select, textarea")) return;
      if (e.key === " ") {
        e.preventDefault();
        $("play").click();
      }
    });
  }

  hideReadout() {
    $("readout").hidden = true;
  }

  updatePlay() {
    this.plotsStale = true; // one more plot after any change of state
    $("play").textContent = this.playing ? "‖ Pause" : "▶ Play";
    $("play").setAttribute("aria-label", this.playing ? "Pause" : "Play");
    $("play").setAttribute("aria-pressed", String(this.playing));
  }

  showMessage(text) {
    const m = $("message");
    m.textContent = text;
    m.hidden = false;
  }

  hideMessage() {
    $("message").hidden = true;
  }

  tick(now) {
    requestAnimationFrame((t) => this.tick(t));
    if (!this.lab) return;
    const dt = this.lastFrame == null ? 0 : Math.min((now - this.lastFrame) / 1000, 0.1);
    this.lastFrame = now;
    const t0 = performance.now();
    if (this.playing && this.viewIndex == null) {
      const speed = $("speed").value;
      const before = this.lab.time();
      if (speed === "max") this.lab.advance(1e9, 12);
      else this.lab.advance(Number(speed) * dt, 12);
      const gained = this.lab.time() - before;
      if (dt > 0) this.speedFactor = 0.9 * this.speedFactor + 0.1 * (gained / dt);
      if (this.lab.status() !== "running") {
        this.playing = false;
        this.updatePlay();
        if (this.lab.failed()) this.showMessage(this.lab.status());
      }
    }
    const solveMs = performance.now() - t0;
    this.tickSweep();
    const outputs = this.lab.outputs();
    const scrub = $("scrub");
    scrub.max = String(Math.max(0, outputs - 1));
    if (this.viewIndex == null) scrub.value = scrub.max;
    // A paused, untouched scene is not redrawn: it holds still and costs nothing.
    if (this.scene && (this.playing || this.dirty)) {
      this.dirty = false;
      try {
        this.scene.draw(this.lab, this.viewIndex ?? 1e9);
      } catch (e) {
        this.showMessage(`Drawing failed: ${e}`);
      }
      if (this.stats.firstFrameMs == null) this.stats.firstFrameMs = performance.now();
    }
    this.stats.frames++;
    const drawMs = performance.now() - t0 - solveMs;
    this.frameTimes.push({ dt: dt * 1000, solveMs, drawMs, plotMs: this.plotMs ?? 0 });
    if (this.frameTimes.length > 120) this.frameTimes.shift();
    const t = this.viewIndex == null ? this.lab.time() : this.viewIndex * this.lab.output_interval();
    $("clock").textContent = `t = ${fmt(t, 1)} s`;
    const scale = this.lab.tension_scale();
    $("legendmax").textContent = `${fmt(scale / 1000, 0)} kN`;
    this.updateScaleBar();
    if (now - this.lastPlots > 250 && (this.playing || this.plotsStale !== false)) {
      this.plotsStale = false;
      this.lastPlots = now;
      const p0 = performance.now();
      this.drawPlots();
      this.plotMs = performance.now() - p0;
    }
    const fps = this.frameTimes.length > 1 ? 1000 / (this.frameTimes.reduce((a, f) => a + f.dt, 0) / this.frameTimes.length) : 0;
    const state = this.lab.failed() ? "stopped: diverged" : this.lab.status() === "finished" ? "finished" : "ready";
    $("status").textContent = `t = ${fmt(this.lab.time(), 1)} / ${fmt(this.lab.duration(), 0)} s · ${this.playing ? `${fmt(this.speedFactor, 1)}× real time` : "paused"} · solver ${state} · ${fmt(fps, 0)} fps`;
  }

  updateScaleBar() {
    if (!this.scene) return;
    const dpr = window.devicePixelRatio || 1;
    const pxPerM = this.scene.scale() / dpr;
    const target = 100 / pxPerM;
    const e = 10 ** Math.floor(Math.log10(target));
    const len = [1, 2, 5, 10].map((m) => m * e).find((v) => v >= target * 0.6) ?? e * 10;
    document.querySelector("#scalebar .bar-line").style.width = `${len * pxPerM}px`;
    $("scalelabel").textContent = `${len >= 1 ? len : len.toPrecision(1)} m`;
  }

  /** The numeric fields a sweep can vary: the form's, and each line column for every line or one. */
  fillSweepFields() {
    const select = $("sweep-param");
    const keep = select.value;
    select.replaceChildren();
    const add = (path, label) => {
      const o = document.createElement("option");
      o.value = path;
      o.textContent = label;
      select.append(o);
    };
    for (const [key, label, unit, opts] of LINE_COLUMNS) {
      if (opts.options || opts.text) continue;
      const u = unit && unit !== "–" ? ` [${unit}]` : "";
      add(`lines[*].${key}`, `every line: ${label}${u}`);
      this.scenario.lines.forEach((_, i) => add(`lines[${i}].${key}`, `line ${i + 1}: ${label}${u}`));
    }
    for (const [group, path, label, unit, opts] of FIELDS) {
      if (opts.options || opts.profile) continue;
      add(path, `${group}: ${label}${unit && unit !== "–" ? ` [${unit}]` : ""}`);
    }
    if ([...select.options].some((o) => o.value === keep)) select.value = keep;
    else select.value = "lines[*].length";
  }

  /** Draws a quasi-static curve of the running scenario; a bad input or a failed solve is a message. */
  curve(kind) {
    const num = (id) => ($(id).value.trim() === "" ? NaN : Number($(id).value));
    const steps = num("curve-steps");
    const t0 = performance.now();
    try {
      if (!Number.isInteger(steps)) throw new Error(`Points: "${$("curve-steps").value}" must be a whole number from 2 to 200`);
      const json = JSON.stringify(this.scenario);
      let points;
      if (kind === "restoring") {
        points = JSON.parse(this.wasm.draw_restoring($("plot-restoring"), json, num("curve-from"), num("curve-to"), steps));
      } else {
        const line = num("curve-line");
        if (!Number.isInteger(line) || line < 1 || line > this.scenario.lines.length) throw new Error(`Line: "${$("curve-line").value}" must be a whole number from 1 to ${this.scenario.lines.length}`);
        points = JSON.parse(this.wasm.draw_excursion($("plot-excursion"), json, line - 1, steps));
      }
      $("curve-state").textContent = `${points.length} static solves in ${((performance.now() - t0) / 1000).toFixed(2)} s.`;
    } catch (e) {
      $("curve-state").textContent = `${e.message ?? e}`;
    }
  }

  startSweep() {
    this.stopSweep();
    const num = (id) => Number($(id).value.trim() === "" ? NaN : $(id).value);
    const steps = num("sweep-steps");
    try {
      if (!Number.isInteger(steps)) throw new Error(`Cases: "${$("sweep-steps").value}" must be a whole number from 1 to 200`);
      this.sweep = new this.wasm.SweepRun(JSON.stringify(this.scenario), $("sweep-param").value, num("sweep-from"), num("sweep-to"), steps, num("sweep-after"));
    } catch (e) {
      $("sweep-state").textContent = `${e.message ?? e}`;
      return;
    }
    this.sweepCsv = null;
    $("sweep-csv").disabled = true;
    $("sweep-cancel").disabled = false;
    $("sweep-state").textContent = `Running ${this.sweep.cases()} cases…`;
  }

  stopSweep(message) {
    if (this.sweep) {
      this.sweep.free();
      this.sweep = null;
    }
    $("sweep-cancel").disabled = true;
    if (message) $("sweep-state").textContent = message;
  }

  /** A slice of the sweep, each frame, within its own time budget. */
  tickSweep() {
    if (!this.sweep) return;
    const p = this.sweep.advance(8);
    $("sweep-progress").value = p;
    const done = this.sweep.cases_done();
    if (done !== this.sweepShown) {
      this.sweepShown = done;
      try {
        this.sweep.draw($("plot-sweep"));
        this.sweep.draw_motion($("plot-sweep-motion"));
      } catch (e) {
        console.warn("sweep plot:", e);
      }
    }
    if (this.sweep.done()) {
      this.sweepCsv = this.sweep.csv();
      const failed = JSON.parse(this.sweep.table()).filter((c) => c.error).length;
      $("sweep-csv").disabled = false;
      this.stopSweep(`${done} cases done${failed ? `, ${failed} stopped early or could not start (see the CSV)` : ""}.`);
    } else {
      $("sweep-state").textContent = `Case ${Math.min(done + 1, this.sweep.cases())} of ${this.sweep.cases()}…`;
    }
  }

  drawPlots() {
    try {
      this.plotGeometry = JSON.parse(this.lab.draw_plots($("plot-x"), $("plot-z"), $("plot-theta"), $("plot-tension")));
    } catch (e) {
      console.warn("plots:", e);
    }
    const s = JSON.parse(this.lab.summary());
    const body = $("summary").tBodies[0];
    body.replaceChildren();
    s.lines.forEach((l, i) => {
      const tr = document.createElement("tr");
      const name = this.scenario.lines[i]?.name || `line ${i + 1}`;
      const kn = (v) => fmt(v / 1000);
      const t = l.top_tension ?? {};
      const safety = l.safety_factor == null ? "–" : fmt(l.safety_factor, 2);
      const broke = l.broke ? `${fmt(l.broke.time, 2)} s, segment ${l.broke.segment} (${l.broke.cause === "overload" ? "overload" : "cut"})` : "–";
      for (const v of [name, kn(t.max), kn(t.min), kn(t.mean), kn(t.std), kn(t.peak_third), String(l.seabed_nodes_max), safety, broke]) {
        const td = document.createElement("td");
        td.textContent = v;
        tr.append(td);
      }
      body.append(tr);
    });
    const c = s.comparison;
    if (c) {
      const kn = (v) => `${v >= 0 ? "+" : "−"}${fmt(Math.abs(v) / 1000)} kN`;
      const pct = (d, r) => (Number.isFinite(d / r) ? ` (${d >= 0 ? "+" : "−"}${fmt(Math.abs((100 * d) / r))}%)` : "");
      const parts = c.difference.max_tension.map((d, i) => `line ${i + 1} max tension ${kn(d)}${pct(d, c.reference.max_tension[i])}, mean ${kn(c.difference.mean_tension[i])}`);
      parts.push(`largest offset ${c.difference.max_offset >= 0 ? "+" : "−"}${fmt(Math.abs(c.difference.max_offset), 2)} m`, `heave range ${c.difference.heave_range >= 0 ? "+" : "−"}${fmt(Math.abs(c.difference.heave_range), 2)} m`);
      $("comparison").textContent = `Against the pinned run "${c.name}" (grey in the plots, pale in the scene): ${parts.join("; ")}.`;
    }
    $("motion").textContent = `Largest offset from the start: ${fmt(s.max_offset, 2)} m · heave range: ${fmt(s.heave_range, 2)} m · roll ${fmt(s.roll?.min, 3)} to ${fmt(s.roll?.max, 3)} rad`;
  }
}

function boot() {
  new App(window.wasmBindings).start().catch((e) => {
    const m = document.getElementById("message");
    m.textContent = `Moorlab could not start: ${e}`;
    m.hidden = false;
  });
}
if (window.wasmBindings) boot();
else addEventListener("TrunkApplicationStarted", boot, { once: true });
