// The expert form: the schema's fields and the lines' table, each edit
// parsed here and checked by the solver (Checker.check), problems beside
// their fields, irrelevant fields hidden, blank coefficients' estimates shown.

import { $, keyed, setKeyed, withUnit, pathOf, limitsText, idOf, makeInput, inLines, shown, POINT_KEYS } from "./util.js";

/** What "+ Add clump weight" and "+ Add float" put on a line at arc length `at` (m). */
const CLUMP = { name: "clump", mass: 5000, volume: 0.64, cda: 1.0, ca: 1.0 };
const FLOAT = { name: "float", mass: 500, volume: 3.0, cda: 1.5, ca: 0.5 };

export const forms = {
  buildFields() {
    const groups = new Map();
    for (const f of this.fields.filter((f) => !inLines(f))) {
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
  },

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
  },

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
        input.value = shown(f, keyed(line, f.keys));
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
      body.append(tr, this.partsRow(i));
    });
  },

  /** Line i's sections above its first and its clump weights and floats, under its row. */
  partsRow(i) {
    const line = this.draft.lines[i];
    const tr = document.createElement("tr");
    tr.className = "parts";
    const td = document.createElement("td");
    td.colSpan = this.lineFields.length + 1;
    const details = document.createElement("details");
    details.id = `line-${i}-parts`;
    this.openParts ??= new Set();
    details.open = this.openParts.has(i) || (line.sections ?? []).length + (line.points ?? []).length > 0;
    details.addEventListener("toggle", () => (details.open ? this.openParts.add(i) : this.openParts.delete(i)));
    const summary = document.createElement("summary");
    summary.textContent = `Line ${i + 1}: sections, clump weights and floats`;
    const redo = () => {
      this.openParts.add(i);
      this.fillLines();
      this.recheck();
    };
    const list = (key) => (line[key] ??= []);
    const addSection = this.button("+ Add section", `Add a section to line ${i + 1}`, () => {
      const s = list("sections");
      const { name, attachment, anchor, anchor_motion, breaking_load, break_time, sections, points, ...first } = line;
      s.push({ ...structuredClone(s[s.length - 1] ?? first), length: 20, masses: 4 });
      redo();
    });
    const total = () => line.length + (line.sections ?? []).reduce((a, s) => a + s.length, 0);
    const addClump = this.button("+ Add clump weight", `Add a clump weight to line ${i + 1}`, () => {
      list("points").push({ ...CLUMP, at: Number((0.3 * total()).toFixed(1)) });
      redo();
    });
    const addFloat = this.button("+ Add float", `Add a float to line ${i + 1}`, () => {
      list("points").push({ ...FLOAT, at: Number((0.6 * total()).toFixed(1)) });
      redo();
    });
    details.append(
      summary,
      this.lineTypePicker(i, redo),
      this.partTable(i, "sections", this.sectionFields, "Sections above the first, from the anchor up", redo),
      addSection,
      this.partTable(i, "points", this.pointFields, "Clump weights and floats", redo),
      addClump,
      addFloat,
    );
    td.append(details);
    tr.append(td);
    return tr;
  },

  /** Fills one of line i's sections with a line type's properties at a nominal diameter (the solver's tables). */
  lineTypePicker(i, redo) {
    const line = this.draft.lines[i];
    const div = document.createElement("div");
    div.className = "line-type";
    const [types, [dmin, dmax]] = this.wasm.line_types();
    const choose = (label, options) => {
      const sel = document.createElement("select");
      sel.setAttribute("aria-label", label);
      for (const [value, text] of options) {
        const o = document.createElement("option");
        o.value = value;
        o.textContent = text;
        sel.append(o);
      }
      return sel;
    };
    const material = choose(`Line type of line ${i + 1}`, types);
    material.id = `line-${i}-material`;
    const diameter = document.createElement("input");
    diameter.id = `line-${i}-nominal`;
    diameter.inputMode = "decimal";
    diameter.value = "0.076";
    diameter.title = `${dmin} to ${dmax} m`;
    diameter.setAttribute("aria-label", `Nominal diameter of line ${i + 1} [m]`);
    const sections = (line.sections ?? []).map((_, j) => [String(j), `section ${j + 2}`]);
    const target = choose(`Section of line ${i + 1} to fill`, [["-1", "first section (from the anchor)"], ...sections]);
    target.id = `line-${i}-fill-target`;
    // The picker shows the target's own line type, where it names one.
    const targeted = () => (Number(target.value) < 0 ? line : line.sections[Number(target.value)]);
    const showType = () => {
      const t = targeted();
      if (t.line_type != null) material.value = t.line_type;
      if (t.nominal_diameter != null) diameter.value = String(t.nominal_diameter);
    };
    showType();
    target.addEventListener("change", showType);
    const note = document.createElement("span");
    note.className = "line-type-note";
    note.id = `line-${i}-line-type-note`;
    note.setAttribute("aria-live", "polite");
    note.textContent = this.lineTypeNotes?.get(i) ?? "";
    const fill = this.button("Fill from line type", `Fill a section of line ${i + 1} from its line type`, () => {
      let found;
      try {
        found = this.wasm.line_type(material.value, Number(diameter.value.trim() === "" ? NaN : diameter.value));
      } catch (e) {
        note.textContent = String(e);
        return;
      }
      const [fields, breaking] = found;
      Object.assign(targeted(), fields, { line_type: material.value, nominal_diameter: Number(diameter.value) });
      this.lineTypeNotes ??= new Map();
      this.lineTypeNotes.set(i, `minimum breaking load ${Math.round(breaking / 1e3)} kN`);
      redo();
    });
    const label = document.createElement("span");
    label.textContent = "Line type";
    div.append(label, material, diameter, target, fill, note);
    return div;
  },

  button(text, label, onClick) {
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = text;
    b.setAttribute("aria-label", label);
    b.addEventListener("click", onClick);
    return b;
  },

  /** A table of line i's `key` list ("sections" or "points"), one input per field, with its actions. */
  partTable(i, key, fields, caption, redo) {
    const table = document.createElement("table");
    table.className = "part-table";
    table.id = `line-${i}-${key}`;
    table.createCaption().textContent = caption;
    const head = table.createTHead().insertRow();
    for (const f of [...fields, null]) {
      const th = document.createElement("th");
      th.scope = "col";
      th.textContent = f ? withUnit(f.label, f.unit) : "Actions";
      if (f) th.title = limitsText(f);
      head.append(th);
    }
    const body = table.createTBody();
    const items = this.draft.lines[i][key] ?? [];
    const what = key === "sections" ? "section" : "point";
    items.forEach((item, j) => {
      const tr = body.insertRow();
      for (const f of fields) {
        const path = pathOf(f, i, j);
        const input = makeInput(f);
        input.id = idOf(path);
        input.dataset.path = path;
        input.title = limitsText(f);
        input.setAttribute("aria-label", `Line ${i + 1} ${what} ${j + 1} ${withUnit(f.label, f.unit)}`);
        input.value = shown(f, keyed(item, f.keys));
        const keys = ["lines", i, key, j, ...f.keys];
        input.addEventListener("input", () => this.edit(f, path, keys, input.value));
        input.addEventListener("change", () => this.edit(f, path, keys, input.value));
        tr.insertCell().append(input);
      }
      const td = tr.insertCell();
      const move = (to) => {
        items.splice(to, 0, ...items.splice(j, 1));
        redo();
      };
      if (key === "sections") {
        if (j > 0) td.append(this.button("Up", `Move section ${j + 1} of line ${i + 1} up`, () => move(j - 1)));
        if (j < items.length - 1) td.append(this.button("Down", `Move section ${j + 1} of line ${i + 1} down`, () => move(j + 1)));
      }
      td.append(
        this.button("Remove", `Remove ${what} ${j + 1} of line ${i + 1}`, () => {
          items.splice(j, 1);
          for (const k of [...this.localErrors.keys()]) if (k.startsWith(`lines[${i}].${key}[`)) this.localErrors.delete(k);
          redo();
        }),
      );
    });
    return table;
  },

  fillForm() {
    for (const f of this.fields.filter((f) => !inLines(f))) {
      const input = $(idOf(f.path));
      const v = keyed(this.draft, f.keys);
      input.value = shown(f, v);
    }
    this.localErrors.clear();
    this.fillLines();
    this.recheck();
  },

  /** An edit of field `f` at `path` (keys into the draft): parsed here, checked by the solver. */
  edit(f, path, keys, text) {
    const t = text.trim();
    this.localErrors.delete(path);
    if (f.kind.choice || f.kind === "text") {
      setKeyed(this.draft, keys, text);
    } else if (POINT_KEYS[f.kind] && !(t === "" && f.null)) {
      const [ka, kb] = POINT_KEYS[f.kind];
      const pts = [];
      let bad = false;
      for (const part of t.split(";").map((s) => s.trim()).filter(Boolean)) {
        const m = part.match(/^(\S+)\s*:\s*(\S+)$/);
        const a = m ? Number(m[1]) : NaN;
        const b = m ? Number(m[2]) : NaN;
        if (!Number.isFinite(a) || !Number.isFinite(b)) bad = true;
        else pts.push({ [ka]: a, [kb]: b });
      }
      if (bad) this.localErrors.set(path, `write each point as ${ka}:${kb}, separated by ;`);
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
  },

  recheck() {
    const r = this.checker.check(this.draft);
    const messages = new Map(this.localErrors);
    // A value of the wrong type (a negative count, say) is told beside its field.
    if (r.error && r.error_path && !messages.has(r.error_path)) messages.set(r.error_path, r.error.replace(`${r.error_path}: `, ""));
    for (const p of r.problems) if (!messages.has(p.path)) messages.set(p.path, `${p.message} (now ${p.value})`);
    // Only the fields that matter under the current choices are shown.
    const irrelevant = new Set(r.irrelevant);
    // A points field (a profile, a tension–strain table) also tells its points' problems, each with its index.
    const messageOf = (path) => {
      if (messages.has(path)) return messages.get(path);
      const point = [...messages].find(([k]) => k.startsWith(`${path}[`));
      return point && `${point[0].slice(path.length)}: ${point[1]}`;
    };
    document.querySelectorAll("[data-path]").forEach((el) => {
      const msg = messageOf(el.dataset.path);
      el.setAttribute("aria-invalid", msg ? "true" : "false");
      const err = $(el.id + "-err");
      if (err) err.textContent = msg ?? "";
      const row = $(el.id + "-row");
      if (row) row.hidden = irrelevant.has(el.dataset.path);
      else el.disabled = irrelevant.has(el.dataset.path);
    });
    // A blank coefficient shows its estimate (for a valid draft).
    const estimates = new Map((r.estimates ?? []).map((e) => [e.path, e.value]));
    for (const f of this.fields.filter((f) => f.null && !inLines(f))) {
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
  },
};
