// Moorlab's page: forms, controls and the animation loop. The solver, the
// scene and the plots are Rust (wasm); this script only edits scenarios,
// drives the clock and moves data between the two.

const SESSION_KEY = "moorlab.session";
const MODE_KEY = "moorlab.mode";
/** How long a caption stays (ms), and how many at once. */
const CAPTION_MS = 4000;
const MAX_CAPTIONS = 3;
/** Within this many CSS pixels of the buoy or an anchor, a press grabs it. */
const GRAB_PX = 24;
const MAX_SESSION = 512 * 1024;
const MAX_FILE = 256 * 1024;

const $ = (id) => document.getElementById(id);

// Fields come from the solver's schema (src/scenario/schema.rs): each has
// its path, label, unit, kind (number with limits, integer, choice, text,
// profile), what null means and its keys, the path already split, so that
// this script walks a scenario without a path grammar of its own.
const keyed = (obj, keys) => keys.reduce((o, k) => (o == null ? undefined : o[k]), obj);
function setKeyed(obj, keys, value) {
  let o = obj;
  for (let i = 0; i < keys.length - 1; i++) {
    if (o[keys[i]] == null) o[keys[i]] = typeof keys[i + 1] === "number" ? [] : {};
    o = o[keys[i]];
  }
  o[keys[keys.length - 1]] = value;
}
const withUnit = (label, unit) => (unit ? `${label} [${unit}]` : label);
/** The concrete path of a field: a line's field for line i. */
const pathOf = (f, i) => (f.group === "Line" ? f.path.replace("[*]", `[${i}]`) : f.path);
/** "0.1 to 100 m", "> 0 to 1e12 N/m": the schema's limits, for a tooltip. */
function limitsText(f) {
  const k = f.kind;
  const end = (l) => (l === "none" ? null : l.at ?? l.beyond ?? l.field);
  let range = "";
  if (k.number) {
    const [lo, hi] = [end(k.number.min), end(k.number.max)];
    range = lo == null && hi == null ? "any finite number" : `${k.number.min.beyond != null ? "above " : ""}${lo ?? "−∞"} to ${hi ?? "∞"}${f.unit ? " " + f.unit : ""}`;
  } else if (k.integer) range = `a whole number from ${k.integer.min} to ${k.integer.max}`;
  return [f.meaning, range, f.null ? `blank: ${f.null}` : ""].filter(Boolean).join("; ");
}

const idOf = (path) => "f-" + path.replace(/[^a-z0-9]+/gi, "-");
const fmt = (v, d = 1) => (Number.isFinite(v) ? v.toFixed(d) : "–");

/** The unit a control shows its value in: forces in kN, masses in t (1000 kg). */
const shownUnit = (unit) => ({ N: ["kN", 1e3], kg: ["t", 1e3] })[unit] ?? [unit, 1];
/** A control's value in its shown unit. */
function formatValue(v, unit) {
  const x = v / shownUnit(unit)[1];
  return Number.isInteger(x) ? String(x) : x.toFixed(Math.abs(x) < 1 ? 2 : 1);
}

/** A select for a choice, otherwise a text input (numbers are parsed by the page). */
function makeInput(f) {
  if (f.kind.choice) {
    const select = document.createElement("select");
    for (const [v, t] of f.kind.choice.options) {
      const o = document.createElement("option");
      o.value = v;
      o.textContent = t;
      select.append(o);
    }
    return select;
  }
  const input = document.createElement("input");
  input.type = "text";
  input.inputMode = f.kind === "text" || f.kind === "profile" ? "text" : "decimal";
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
    // Checks every edit; keeps the buoy's coefficient estimates between them.
    this.checker = new this.wasm.Checker();
    this.fields = this.wasm.schema();
    this.lineFields = this.fields.filter((f) => f.group === "Line");
    this.buildFields();
    this.buildLineHeader();
    for (const name of this.wasm.presets()) {
      const o = document.createElement("option");
      o.value = name;
      o.textContent = name;
      $("preset").append(o);
    }
    this.bindControls();
    this.lessons = this.wasm.lessons();
    this.buildLearn();
    try {
      this.scene = await this.wasm.Scene.create($("scene"));
      $("backend").textContent = this.scene.backend();
    } catch (e) {
      this.showMessage(`Cannot draw the scene: ${e}. The simulation and plots still work.`);
    }
    // A share link wins; otherwise the last session (running scenario and
    // unapplied edits) comes back; otherwise the default preset.
    // A lesson link (#lesson=ID) opens that lesson in learn mode. The mode
    // is remembered; a first visit is in learn mode, on the first lesson.
    // A share link (#s=…), even a broken one, opens expert mode.
    const lessonLink = location.hash.match(/^#lesson=([a-z]+)$/)?.[1];
    const lesson = this.lessons.find((l) => l.id === lessonLink);
    const hasLink = /^#s=/.test(location.hash);
    let stored = null;
    try {
      stored = localStorage.getItem(MODE_KEY);
    } catch {
      // Storage disabled: a first visit each time.
    }
    const mode = lesson ? "learn" : hasLink ? "expert" : stored ?? "learn";
    const linked = hasLink ? this.scenarioFromLink() : null;
    const saved = linked || mode === "learn" ? null : this.restoreSession();
    this.setMode(mode);
    if (mode === "learn") {
      this.openLesson(lesson ?? this.lessons[0]);
    } else {
      const initial = linked ?? saved?.scenario ?? this.wasm.preset("report-appendix-b");
      if (!this.load(initial, !linked && !saved) && saved) this.load(this.wasm.preset("report-appendix-b"), true);
      if (saved?.draft) {
        this.draft = saved.draft;
        this.fillForm();
      }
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
    const r = this.checker.share_decode(m[1]);
    if (r.ok) return r.scenario;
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
      const checked = typeof saved?.scenario === "string" ? this.checker.check_text(saved.scenario) : null;
      if (!checked?.ok) return null;
      const draft = typeof saved.draft === "string" ? JSON.parse(saved.draft) : null;
      return { scenario: checked.scenario, draft: draft && typeof draft === "object" && Array.isArray(draft.lines) ? draft : null };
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

  // --- learn mode ---------------------------------------------------------

  setMode(mode) {
    this.mode = mode === "expert" ? "expert" : "learn";
    document.body.classList.toggle("learn", this.mode === "learn");
    $("mode-learn").setAttribute("aria-pressed", String(this.mode === "learn"));
    $("mode-expert").setAttribute("aria-pressed", String(this.mode === "expert"));
    try {
      localStorage.setItem(MODE_KEY, this.mode);
    } catch {
      // Storage disabled: the mode is not remembered.
    }
    this.plotsStale = true;
    if (this.mode === "expert" && this.scenario) this.refreshForm();
    requestAnimationFrame(() => this.resize());
  }

  buildLearn() {
    for (const l of this.lessons) {
      const b = document.createElement("button");
      b.type = "button";
      b.id = `lesson-${l.id}`;
      b.textContent = l.title;
      b.setAttribute("aria-pressed", "false");
      b.addEventListener("click", () => this.openLesson(l));
      $("lessons").append(b);
    }
    $("mode-learn").addEventListener("click", () => {
      this.setMode("learn");
      if (!this.lesson) this.openLesson(this.lessons[0]);
    });
    $("mode-expert").addEventListener("click", () => this.setMode("expert"));
    $("reset-all").addEventListener("click", () => {
      for (const id of ["show-lines", "show-weight", "show-drag", "show-wave", "whole-run"]) $(id).checked = false;
      $("show-water").checked = true;
      this.openLesson(this.lesson ?? this.lessons[0]);
    });
    for (const id of ["show-lines", "show-weight", "show-drag", "show-wave"]) $(id).addEventListener("change", () => (this.dirty = true));
    $("whole-run").addEventListener("change", () => (this.plotsStale = true));
  }

  /** Opens a lesson: its scenario from its equilibrium, its controls, playing. */
  openLesson(lesson) {
    this.lesson = lesson;
    for (const l of this.lessons) $(`lesson-${l.id}`).setAttribute("aria-pressed", String(l === lesson));
    $("lesson-text").textContent = lesson.description;
    $("learn-state").textContent = "";
    const box = $("sliders");
    box.replaceChildren();
    for (const c of lesson.controls) {
      const id = `control-${c.path.replace(/[^a-z0-9]+/gi, "-")}`;
      const div = document.createElement("div");
      div.className = "slider";
      const label = document.createElement("label");
      label.htmlFor = id;
      const name = document.createElement("span");
      name.textContent = `${c.label} [${shownUnit(c.unit)[0]}]`;
      const out = document.createElement("output");
      out.id = id + "-value";
      label.append(name, out);
      const input = document.createElement("input");
      input.type = "range";
      input.id = id;
      Object.assign(input, { min: c.min, max: c.max, step: c.step, value: c.value });
      input.dataset.path = c.path;
      const list = document.createElement("datalist");
      list.id = id + "-ticks";
      const ticks = document.createElement("div");
      ticks.className = "ticks";
      ticks.setAttribute("aria-hidden", "true");
      for (const t of c.ticks) {
        const o = document.createElement("option");
        o.value = t;
        list.append(o);
        const span = document.createElement("span");
        span.textContent = formatValue(t, c.unit);
        ticks.append(span);
      }
      input.setAttribute("list", list.id);
      const show = () => {
        out.textContent = formatValue(Number(input.value), c.unit);
        input.setAttribute("aria-valuetext", `${out.textContent} ${shownUnit(c.unit)[0]}`);
      };
      show();
      // Acts while being dragged: the newest value is taken on the next frame.
      input.addEventListener("input", () => {
        show();
        this.pendingControl = { path: c.path, value: Number(input.value) };
      });
      div.append(label, input, list, ticks);
      box.append(div);
    }
    this.load(lesson.scenario);
    this.playing = true;
    this.updatePlay();
  }

  /** A control's new value: the sea changes under the running state; anything else starts again from its equilibrium. */
  applyControl({ path, value }) {
    const r = this.checker.with_value(this.scenario, path, value);
    if (!r.ok) {
      $("learn-state").textContent = r.error ?? r.problems.map((p) => `${p.path}: ${p.message}`).join("; ");
      return;
    }
    $("learn-state").textContent = "";
    let continued = false;
    try {
      continued = this.lab.continue_with(r.scenario);
    } catch (e) {
      $("learn-state").textContent = `${e}`;
      return;
    }
    if (continued) {
      this.scenario = r.scenario;
      this.draft = structuredClone(r.scenario);
    } else if (this.load(r.scenario, false, true)) {
      this.playing = true;
      this.updatePlay();
    }
  }

  /** The object under a CSS pixel of the scene: the buoy, an anchor, or null. */
  grab(cssX, cssY) {
    if (!this.scene || !this.lab || this.mode !== "learn") return null;
    const dpr = window.devicePixelRatio || 1;
    const near = (x, z, r) => {
      const [px, py] = this.scene.pixel(x, z);
      return Math.hypot(px / dpr - cssX, py / dpr - cssY) <= r;
    };
    const [gx, gz] = this.lab.pose();
    const radius = Math.max(GRAB_PX, (this.scenario.buoy.diameter / 2) * (this.scene.scale() / dpr));
    if (near(gx, gz, radius)) return { kind: "buoy" };
    for (let i = 0; i < this.lab.line_count(); i++) {
      const p = this.lab.points(i);
      if (near(p[p.length - 2], p[p.length - 1], GRAB_PX)) return { kind: "anchor", line: i };
    }
    return null;
  }

  /** Moves a grabbed object to a world point: the buoy held there (its lines re-solved), or an anchor along the seabed. */
  moveObject(obj, [x, z]) {
    let next;
    if (obj.kind === "buoy") {
      // As far as the lines reach: a chain may be swung up, not stretched.
      [x, z] = this.lab.within_reach(x, z);
      next = structuredClone(this.scenario);
      next.buoy.position = { x, z: Math.max(z, 0.1), theta: 0 };
      next.solver.start = "position";
      const r = this.checker.check(next);
      if (!r.ok) return;
      next = r.scenario;
    } else {
      const r = this.checker.with_value(this.scenario, `lines[${obj.line}].anchor[0]`, x);
      if (!r.ok) return;
      next = r.scenario;
    }
    const before = this.scenario;
    if (this.load(next, false, true)) {
      // The buoy is released where it was let go; later changes start from equilibrium.
      this.scenario.solver.start = before.solver.start;
      this.scenario.buoy.position = before.buoy.position;
      this.draft = structuredClone(this.scenario);
    }
  }

  /** Captions where the eye is: beside the line they are about, for a few seconds. */
  showEvents(events) {
    const dpr = window.devicePixelRatio || 1;
    for (const e of events) {
      const box = $("captions");
      while (box.children.length >= MAX_CAPTIONS) box.firstChild.remove();
      const c = document.createElement("div");
      c.className = "caption";
      c.dataset.kind = e.kind;
      c.textContent = e.text;
      const p = this.lab.points(e.line);
      const mid = 2 * Math.floor(p.length / 4);
      const [px, py] = this.scene ? this.scene.pixel(p[mid], p[mid + 1]) : [100, 100];
      const w = $("scene").clientWidth;
      c.style.left = `${Math.min(Math.max(px / dpr, 80), w - 80)}px`;
      c.style.top = `${Math.max(py / dpr, 40)}px`;
      box.append(c);
      setTimeout(() => c.classList.add("fading"), CAPTION_MS - 600);
      setTimeout(() => c.remove(), CAPTION_MS);
    }
  }

  /** Force arrows on the overlay, from the solver's forces at the live state. */
  drawArrows() {
    const canvas = $("overlay");
    const scene = $("scene");
    if (canvas.width !== scene.width || canvas.height !== scene.height) {
      canvas.width = scene.width;
      canvas.height = scene.height;
    }
    const ctx = canvas.getContext("2d");
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    const on = ["show-lines", "show-weight", "show-drag", "show-wave"].map((id) => $(id).checked);
    this.arrows = [];
    if (!this.scene || !this.lab || this.viewIndex != null) return;
    const dprW = window.devicePixelRatio || 1;
    if (this.mode === "learn" && $("show-water").checked) {
      // Water particles: each a dot carried by the waves and the current.
      const w = this.scene.water(this.lab);
      ctx.fillStyle = "rgba(255, 255, 255, 0.85)";
      for (let i = 0; i + 1 < w.length; i += 2) {
        ctx.beginPath();
        ctx.arc(w[i], w[i + 1], 3.5 * dprW, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
    if (!on.some(Boolean)) return;
    this.arrows = this.scene.arrows(this.lab, ...on);
    const dpr = window.devicePixelRatio || 1;
    const colours = { fairlead: "#d62728", anchor: "#d62728", weight: "#14212b", buoyancy: "#0b6bcb", drag: "#2ca02c", wave: "#9467bd" };
    ctx.lineWidth = 3 * dpr;
    ctx.font = `${13 * dpr}px sans-serif`;
    for (const a of this.arrows) {
      const [x0, y0] = a.from;
      const [x1, y1] = a.to;
      const ang = Math.atan2(y1 - y0, x1 - x0);
      const head = Math.min(10 * dpr, Math.hypot(x1 - x0, y1 - y0) / 2);
      ctx.strokeStyle = ctx.fillStyle = colours[a.kind];
      ctx.beginPath();
      ctx.moveTo(x0, y0);
      ctx.lineTo(x1, y1);
      ctx.stroke();
      ctx.beginPath();
      ctx.moveTo(x1, y1);
      ctx.lineTo(x1 - head * Math.cos(ang - 0.45), y1 - head * Math.sin(ang - 0.45));
      ctx.lineTo(x1 - head * Math.cos(ang + 0.45), y1 - head * Math.sin(ang + 0.45));
      ctx.fill();
      ctx.fillText(a.label, x1 + 4 * dpr, y1 - 4 * dpr);
    }
  }

  // --- the scenario form -------------------------------------------------

  buildFields() {
    const groups = new Map();
    for (const f of this.fields.filter((f) => f.group !== "Line")) {
      if (!groups.has(f.group)) {
        const fs = document.createElement("fieldset");
        const lg = document.createElement("legend");
        lg.textContent = f.group;
        fs.append(lg);
        $("fields").append(fs);
        groups.set(f.group, fs);
      }
      const div = document.createElement("div");
      div.className = "field";
      const id = idOf(f.path);
      div.id = id + "-row";
      const lab = document.createElement("label");
      lab.htmlFor = id;
      lab.textContent = withUnit(f.label, f.unit);
      const input = makeInput(f);
      input.id = id;
      input.dataset.path = f.path;
      input.setAttribute("aria-describedby", id + "-err");
      input.title = limitsText(f);
      const err = document.createElement("span");
      err.className = "error";
      err.id = id + "-err";
      div.append(lab, input, err);
      groups.get(f.group).append(div);
      input.addEventListener("input", () => this.edit(f, f.path, f.keys, input.value));
      input.addEventListener("change", () => this.edit(f, f.path, f.keys, input.value));
    }
  }

  buildLineHeader() {
    const tr = document.createElement("tr");
    for (const f of this.lineFields) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = withUnit(f.label, f.unit);
      th.title = limitsText(f);
      tr.append(th);
    }
    const th = document.createElement("th");
    th.scope = "col";
    th.textContent = "Line actions";
    tr.append(th);
    $("lines").tHead.append(tr);
    $("addline").addEventListener("click", () => {
      const lines = this.draft.lines;
      const copy = structuredClone(lines[lines.length - 1] ?? this.wasm.preset("report-test").lines[0]);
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
      for (const f of this.lineFields) {
        const td = document.createElement("td");
        const path = pathOf(f, i);
        const input = makeInput(f);
        input.id = idOf(path);
        input.dataset.path = path;
        input.title = limitsText(f);
        input.setAttribute("aria-label", `Line ${i + 1} ${withUnit(f.label, f.unit)}`);
        input.value = keyed(line, f.keys) ?? "";
        input.addEventListener("input", () => this.edit(f, path, ["lines", i, ...f.keys], input.value));
        input.addEventListener("change", () => this.edit(f, path, ["lines", i, ...f.keys], input.value));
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
    for (const f of this.fields.filter((f) => f.group !== "Line")) {
      const input = $(idOf(f.path));
      const v = keyed(this.draft, f.keys);
      if (f.kind === "profile") input.value = (v ?? []).map((p) => `${p.z}:${p.speed}`).join("; ");
      else input.value = v ?? "";
    }
    this.localErrors.clear();
    this.fillLines();
    this.recheck();
  }

  /** An edit of field `f` at `path` (keys into the draft): parsed here, checked by the solver. */
  edit(f, path, keys, text) {
    const t = text.trim();
    this.localErrors.delete(path);
    if (f.kind.choice || f.kind === "text") {
      setKeyed(this.draft, keys, text);
    } else if (f.kind === "profile") {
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
      else setKeyed(this.draft, keys, pts);
    } else if (t === "" && f.null) {
      setKeyed(this.draft, keys, null);
    } else {
      const v = t === "" ? NaN : Number(t);
      if (!Number.isFinite(v)) {
        this.localErrors.set(path, t === "" ? "enter a number" : `"${t}" is not a finite number`);
      } else if (f.kind.integer && !Number.isInteger(v)) {
        this.localErrors.set(path, `must be a whole number from ${f.kind.integer.min} to ${f.kind.integer.max}`);
      } else {
        setKeyed(this.draft, keys, v);
      }
    }
    this.recheck();
  }

  recheck() {
    const r = this.checker.check(this.draft);
    const messages = new Map(this.localErrors);
    // A value of the wrong type (a negative count, say) is told beside its field.
    if (r.error && r.error_path && !messages.has(r.error_path)) messages.set(r.error_path, r.error.replace(`${r.error_path}: `, ""));
    for (const p of r.problems) if (!messages.has(p.path)) messages.set(p.path, `${p.message} (now ${p.value})`);
    // Only the fields that matter under the current choices are shown.
    const irrelevant = new Set(r.irrelevant);
    document.querySelectorAll("[data-path]").forEach((el) => {
      const msg = messages.get(el.dataset.path);
      el.setAttribute("aria-invalid", msg ? "true" : "false");
      const err = $(el.id + "-err");
      if (err) err.textContent = msg ?? "";
      const row = $(el.id + "-row");
      if (row) row.hidden = irrelevant.has(el.dataset.path);
      else el.disabled = irrelevant.has(el.dataset.path);
    });
    // A blank coefficient shows its estimate (for a valid draft).
    const estimates = new Map((r.estimates ?? []).map((e) => [e.path, e.value]));
    for (const f of this.fields.filter((f) => f.null && f.group !== "Line")) {
      const v = estimates.get(f.path);
      $(idOf(f.path)).placeholder = v == null ? "" : `estimated ${Math.abs(v) > 0 && Math.abs(v) < 1e-3 ? v.toExponential(2) : Number(v.toPrecision(3))}`;
    }
    // Problems with no input of their own (e.g. "lines", "buoy.added_mass").
    this.draft.lines.forEach((_, i) => {
      const cell = $(`line-${i}-err`);
      if (cell) cell.textContent = [...messages].filter(([k]) => k.startsWith(`lines[${i}].`)).map(([k, m]) => `${k.split(".").slice(1).join(".")}: ${m}`).join("\n");
    });
    const loose = [...messages].filter(([k]) => !document.querySelector(`[data-path="${CSS.escape(k)}"]`) && !/^lines\[\d+\]\./.test(k));
    const state = $("formstate");
    const count = messages.size + (r.error && !r.error_path ? 1 : 0);
    state.className = count ? "bad" : "";
    state.textContent = count
      ? `${count} problem${count > 1 ? "s" : ""}: fix ${count > 1 ? "them" : "it"} to apply. ${loose.map(([k, m]) => `${k}: ${m}`).join(" ")}${r.error_path ? "" : r.error ?? ""}`
      : r.warnings.length
        ? `Valid, with warnings: ${r.warnings.join(" ")}`
        : JSON.stringify(this.draft) === JSON.stringify(this.scenario) ? "The form shows the running scenario." : "Valid: apply to restart with these changes.";
    $("apply").disabled = count > 0;
    this.draftOk = count === 0;
    if (this.scenario) this.saveSession();
    return this.draftOk;
  }

  // --- running ------------------------------------------------------------

  /**
   * Starts `scenario` (an object) from its equilibrium; false, with a message, if it cannot.
   * `keepView`: the view stays where it is (a control or a drag), not fitted anew.
   */
  load(scenario, fromPreset = false, keepView = false) {
    let lab;
    try {
      lab = new this.wasm.Lab(scenario, this.checker);
    } catch (e) {
      this.showMessage(`Could not start this scenario: ${e}`);
      return false;
    }
    this.lab?.free();
    this.lab = lab;
    if (this.refSnap) lab.set_reference(this.refSnap);
    this.scenario = structuredClone(scenario);
    this.draft = structuredClone(this.scenario);
    if (fromPreset && this.scenario.name) $("preset").value = this.scenario.name;
    this.viewIndex = null;
    // The expert forms are filled when shown: learn mode's controls reload often.
    this.formStale = true;
    if (this.mode !== "learn") this.refreshForm();
    this.hideMessage();
    if (this.scene && !keepView) {
      this.userView = false;
      this.scene.fit(this.lab.extent());
      this.resize();
    }
    this.lastPlots = 0;
    this.dirty = true;
    this.plotsStale = true;
    return true;
  }

  refreshForm() {
    if (!this.formStale) return;
    this.formStale = false;
    this.fillForm();
    this.fillSweepFields();
  }

  apply() {
    if (!this.recheck()) return;
    if (this.load(this.draft)) {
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
    // The whole mooring stays in view as the page's size changes, unless
    // the view was zoomed or panned by hand.
    if (this.lab && !this.userView) this.scene.fit(this.lab.extent());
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
      if (this.scenario) this.load(this.scenario);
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
      const r = this.wasm.moordyn_import(await file.text(), this.scenario);
      if (!r.scenario) return this.showMessage(`${file.name} was not loaded: ${r.error}`);
      if (this.load(r.scenario) && r.warnings.length) this.showMessage(`${file.name} loaded onto the current buoy and sea. Note: ${r.warnings.join("; ")}`);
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
      const r = this.checker.check_text(text);
      if (!r.ok) {
        const list = r.error ?? r.problems.map((p) => `${p.path} = ${p.value}: ${p.message}`).join("; ");
        return this.showMessage(`${file.name} was not loaded: ${list}`);
      }
      this.load(r.scenario);
    });
    $("share").addEventListener("click", async () => {
      const link = `${location.origin}${location.pathname}#s=${this.wasm.share_encode(this.scenario)}`;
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
      this.userView = true;
      this.dirty = true;
    }, { passive: false });
    c.addEventListener("pointerdown", (e) => {
      c.setPointerCapture(e.pointerId);
      // In learn mode the buoy and the anchors can be grabbed; elsewhere a drag pans.
      const obj = pointers.size === 0 ? this.grab(e.offsetX, e.offsetY) : null;
      if (obj) {
        this.dragging = { obj, id: e.pointerId, playing: this.playing };
        this.selected = obj;
        this.playing = false;
        this.updatePlay();
        return;
      }
      pointers.set(e.pointerId, [e.offsetX, e.offsetY]);
    });
    c.addEventListener("pointermove", (e) => {
      if (this.dragging?.id === e.pointerId) {
        const dpr = window.devicePixelRatio || 1;
        this.pendingMove = { obj: this.dragging.obj, at: this.scene.world(e.offsetX * dpr, e.offsetY * dpr) };
        return;
      }
      if (!pointers.has(e.pointerId) || !this.scene) return;
      const dpr = window.devicePixelRatio || 1;
      const [px, py] = pointers.get(e.pointerId);
      pointers.set(e.pointerId, [e.offsetX, e.offsetY]);
      this.dirty = true;
      this.userView = true;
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
      if (this.dragging?.id === e.pointerId) {
        // Let go: the run goes on from where the object was put.
        if (this.pendingMove) this.moveObject(this.pendingMove.obj, this.pendingMove.at);
        this.pendingMove = null;
        this.dragging = null;
        this.playing = true;
        this.viewIndex = null;
        this.updatePlay();
        return;
      }
      pointers.delete(e.pointerId);
      if (pointers.size < 2) pinch = 0;
    };
    c.addEventListener("pointerup", up);
    c.addEventListener("pointercancel", up);
    c.addEventListener("dblclick", () => {
      this.userView = false;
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
        const r = this.lab.readout(t);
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
    // Keyboard: with the scene focused, arrow keys move the selected object
    // (the buoy unless an anchor was picked), 1 m a press, 5 m with Shift.
    c.addEventListener("keydown", (e) => {
      const d = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] }[e.key];
      if (!d || this.mode !== "learn" || !this.lab) return;
      e.preventDefault();
      const obj = this.selected ?? { kind: "buoy" };
      const step = e.shiftKey ? 5 : 1;
      let at;
      if (obj.kind === "buoy") {
        const [x, z] = this.lab.pose();
        at = [x + d[0] * step, z + d[1] * step];
      } else {
        const p = this.lab.points(obj.line);
        at = [p[p.length - 2] + d[0] * step, 0];
      }
      this.moveObject(obj, at);
      this.playing = true;
      this.updatePlay();
    });
    c.addEventListener("click", (e) => {
      const obj = this.grab(e.offsetX, e.offsetY);
      if (obj) this.selected = obj;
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
    if (this.pendingControl) {
      this.applyControl(this.pendingControl);
      this.pendingControl = null;
    }
    if (this.pendingMove) {
      this.moveObject(this.pendingMove.obj, this.pendingMove.at);
      this.pendingMove = null;
    }
    if (this.mode === "learn" && this.lab) this.showEvents(this.lab.events());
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
      this.drawArrows();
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
    const [len, px] = this.scene.scale_bar(100);
    document.querySelector("#scalebar .bar-line").style.width = `${px}px`;
    $("scalelabel").textContent = `${len >= 1 ? len : len.toPrecision(1)} m`;
  }

  /** The numeric fields a sweep can vary: the schema's, and each line's for every line or one. */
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
    // The schema's numeric fields that matter in the running scenario.
    const numeric = (f) => f.kind.number || (f.kind.integer && f.path !== "version");
    const irrelevant = new Set(this.checker.check(this.scenario).irrelevant);
    for (const f of this.lineFields.filter(numeric)) {
      add(f.path, `every line: ${withUnit(f.label, f.unit)}`);
      this.scenario.lines.forEach((_, i) => add(pathOf(f, i), `line ${i + 1}: ${withUnit(f.label, f.unit)}`));
    }
    for (const f of this.fields.filter((f) => f.group !== "Line" && numeric(f) && !irrelevant.has(f.path))) {
      add(f.path, `${f.group}: ${withUnit(f.label, f.unit)}`);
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
      let points;
      if (kind === "restoring") {
        points = this.wasm.draw_restoring($("plot-restoring"), this.scenario, num("curve-from"), num("curve-to"), steps);
      } else {
        const line = num("curve-line");
        if (!Number.isInteger(line) || line < 1 || line > this.scenario.lines.length) throw new Error(`Line: "${$("curve-line").value}" must be a whole number from 1 to ${this.scenario.lines.length}`);
        points = this.wasm.draw_excursion($("plot-excursion"), this.scenario, line - 1, steps);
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
      this.sweep = new this.wasm.SweepRun(this.scenario, $("sweep-param").value, num("sweep-from"), num("sweep-to"), steps, num("sweep-after"));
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
      const failed = this.sweep.table().filter((c) => c.error).length;
      $("sweep-csv").disabled = false;
      this.stopSweep(`${done} cases done${failed ? `, ${failed} stopped early or could not start (see the CSV)` : ""}.`);
    } else {
      $("sweep-state").textContent = `Case ${Math.min(done + 1, this.sweep.cases())} of ${this.sweep.cases()}…`;
    }
  }

  drawPlots() {
    try {
      this.plotGeometry = this.lab.draw_plots($("plot-x"), $("plot-z"), $("plot-theta"), $("plot-tension"), !$("whole-run").checked);
    } catch (e) {
      console.warn("plots:", e);
    }
    const s = this.lab.summary();
    const body = $("summary").tBodies[0];
    body.replaceChildren();
    s.lines.forEach((l, i) => {
      const tr = document.createElement("tr");
      const name = this.scenario.lines[i]?.name || `line ${i + 1}`;
      const kn = (v) => fmt(v / 1000);
      // Extremes, mean and σ between the samples too (a snap falls between the plotted samples).
      const t = { ...l.top_tension, ...l.top_tension_steps };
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
