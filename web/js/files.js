// Files and links: the session kept in local storage, share links,
// scenario and MoorDyn files loaded and downloaded.

import { $, download } from "./util.js";

const SESSION_KEY = "moorlab.session";
const MAX_SESSION = 512 * 1024;
const MAX_FILE = 256 * 1024;

export const files = {
  scenarioFromLink() {
    const m = location.hash.match(/^#s=(.*)$/s);
    if (!m) return null;
    // Decoded, parsed and validated by the solver (src/scenario/share.rs).
    const r = this.checker.share_decode(m[1]);
    if (r.ok) return r.scenario;
    const why = r.error ?? r.problems.map((p) => `${p.path} = ${p.value}: ${p.message}`).join("; ");
    this.showMessage(`The share link could not be used (${why}); the default scenario is loaded instead.`);
    return null;
  },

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
  },

  saveSession() {
    try {
      localStorage.setItem(SESSION_KEY, JSON.stringify({ scenario: JSON.stringify(this.scenario), draft: JSON.stringify(this.draft) }));
    } catch {
      // Storage full or disabled: the page works on without it.
    }
  },

  /** Downloads (results CSV, MoorDyn file, scenario JSON), loading a scenario or a MoorDyn file, and the share link. */
  bindFiles() {
    $("dlcsv").addEventListener("click", () => this.lab && download(`${this.scenario.name || "moorlab"}-results.csv`, "text/csv", this.lab.csv()));
    $("dlmoordyn").addEventListener("click", () => {
      if (!this.lab) return;
      download(`${this.scenario.name || "moorlab"}.dat`, "text/plain", this.lab.moordyn());
      // Its tension–strain tables, which MoorDyn reads from files beside it.
      for (const [name, text] of this.lab.moordyn_curves()) download(name, "text/plain", text);
    });
    $("loadmoordyn").addEventListener("change", async (e) => {
      const files = [...e.target.files];
      e.target.value = "";
      if (!files.length) return;
      const big = files.find((f) => f.size > MAX_FILE);
      if (big) return this.showMessage(`${big.name} is larger than the limit of ${MAX_FILE / 1024} KiB.`);
      const texts = await Promise.all(files.map((f) => f.text()));
      // The MoorDyn file is the one with a LINE TYPES section; the others, the tension–strain tables it names.
      const main = Math.max(0, texts.findIndex((t) => /^-+.*(LINE TYPES|LINE DICTIONARY)/im.test(t)));
      const file = files[main];
      const others = Object.fromEntries(files.map((f, i) => [f.name, texts[i]]).filter((_, i) => i !== main));
      const r = this.wasm.moordyn_import(texts[main], this.scenario, others);
      if (!r.scenario) return this.showMessage(`${file.name} was not loaded: ${r.error}`);
      if (this.load(r.scenario) && r.warnings.length) this.showMessage(`${file.name} loaded onto the current buoy and sea. Note: ${r.warnings.join("; ")}`);
    });
    $("dljson").addEventListener("click", () => download(`${this.scenario.name || "moorlab"}.json`, "application/json", this.wasm.scenario_file(this.scenario) || JSON.stringify(this.scenario, null, 2)));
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
  },
};
