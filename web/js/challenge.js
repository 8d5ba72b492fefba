// Challenge mode: a storm and a goal; the class designs the mooring with a
// few sliders (shown at rest as they move), runs the storm, and gets the
// solver's verdict (src/challenge.rs) with the mooring's mass as its
// score. The best passing design is kept on this device; a link carries a
// design so that a class can compare.

import { $, makeSlider } from "./util.js";

/** localStorage key of a challenge's best passing design. */
const BEST_KEY = (id) => `moorlab.challenge.${id}`;

const tonnes = (kg) => `${(kg / 1000).toFixed(2)} t`;

export const challenge = {
  buildChallenge() {
    this.challenges = this.wasm.challenges();
    $("mode-challenge").addEventListener("click", () => {
      this.setMode("challenge");
      this.openChallenge(this.challenge ?? this.challenges[0]);
    });
    $("storm-run").addEventListener("click", () => this.runStorm());
    $("design-share").addEventListener("click", () => this.shareDesign());
  },

  /** Opens a challenge with `values` (the starting design if none), at rest. */
  openChallenge(ch, values) {
    this.challenge = ch;
    this.design = values ?? ch.controls.map((c) => c.value);
    $("challenge-title").textContent = ch.title;
    $("challenge-goal").textContent = ch.goal;
    const box = $("design-sliders");
    box.replaceChildren();
    ch.controls.forEach((c, i) => {
      box.append(
        makeSlider(c, this.design[i], (value) => {
          this.design[i] = value;
          this.pendingDesign = true;
        }, "design"),
      );
    });
    this.showBest();
    this.showDesign();
  },

  /** The design as it stands: its mooring at rest in the calm before the storm, and its mass. */
  showDesign() {
    const ch = this.challenge;
    const d = this.wasm.challenge_design(ch.id, this.design);
    this.stormRunning = false;
    this.designOk = false;
    this.showVerdict(null);
    if (!d.ok) {
      $("design-mass").textContent = d.error;
      return false;
    }
    $("design-mass").textContent = `Your mooring: ${tonnes(d.mass)} of chain.`;
    this.playing = false;
    this.updatePlay();
    if (!this.load(d.scenario, false, Boolean(this.lab && this.scenario?.name === d.scenario.name))) {
      // The message says why; the verdict says it in the challenge's terms.
      this.hideMessage();
      this.showVerdict(this.wasm.challenge_cannot_start(ch.id, d.scenario, this.startError ?? ""));
      return false;
    }
    this.designOk = true;
    this.station = this.lab.pose()[0];
    return true;
  },

  /** Runs the storm from the design's rest, as fast as the machine goes. */
  runStorm() {
    if (this.stormRunning) return;
    if (!this.designOk || this.lab.time() > 0) {
      if (!this.showDesign()) return;
    }
    this.showVerdict(null);
    $("verdict").textContent = "The storm is on…";
    this.stormRunning = true;
    this.playing = true;
    this.updatePlay();
  },

  /** Each frame: a moved slider shows its design; a storm that has ended (run or played) gets its verdict, once. */
  tickChallenge() {
    if (this.pendingDesign) {
      this.pendingDesign = false;
      this.showDesign();
    }
    if (this.stormRunning && this.lab.status() === "running") {
      $("verdict").textContent = `The storm is on: ${Math.floor(this.lab.time())} s of ${this.lab.duration()} s.`;
    }
    if (!this.designOk || !this.lab || this.lab.status() === "running" || this.judged === this.lab) return;
    this.stormRunning = false;
    this.judged = this.lab;
    this.showVerdict(this.lab.verdict(this.challenge.id));
  },

  /** Writes a verdict (or clears it), and keeps a passing design that beats the best. */
  showVerdict(v) {
    const box = $("verdict");
    box.replaceChildren();
    box.className = "verdict";
    if (!v) return;
    box.classList.add(v.passed ? "pass" : "fail");
    const head = document.createElement("p");
    head.className = "score";
    head.textContent = v.passed ? `✔ Passed. Score: ${tonnes(v.mass)} of chain.` : "✘ Not this time.";
    box.append(head);
    for (const t of v.text) {
      const p = document.createElement("p");
      p.textContent = t;
      box.append(p);
    }
    if (v.passed) {
      const best = this.best();
      if (!best || v.mass < best.mass) {
        try {
          localStorage.setItem(BEST_KEY(this.challenge.id), JSON.stringify({ mass: v.mass, design: this.design }));
        } catch {
          // Storage disabled: the best is not kept.
        }
        const p = document.createElement("p");
        p.textContent = best ? `A new best on this device (it was ${tonnes(best.mass)}).` : "Your first passing design: lighter ones are out there.";
        box.append(p);
      }
      this.showBest();
    }
  },

  /** The goal on the scene: where the buoy must stay, either side of its station. */
  drawStation(ctx) {
    if (this.mode !== "challenge" || !this.designOk || this.station == null) return;
    const dpr = window.devicePixelRatio || 1;
    const depth = this.scenario.environment.depth;
    const limit = this.challenge.max_offset;
    ctx.save();
    ctx.strokeStyle = ctx.fillStyle = "rgba(255, 255, 255, 0.9)";
    ctx.lineWidth = 2 * dpr;
    ctx.setLineDash([6 * dpr, 5 * dpr]);
    ctx.font = `${13 * dpr}px sans-serif`;
    ctx.textAlign = "center";
    for (const side of [-1, 1]) {
      const [x, top] = this.scene.pixel(this.station + side * limit, depth + 6);
      const [, bottom] = this.scene.pixel(this.station + side * limit, depth - 8);
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, bottom);
      ctx.stroke();
      ctx.fillText(`${side < 0 ? "−" : "+"}${limit} m`, x, bottom + 15 * dpr);
    }
    ctx.restore();
  },

  /** The best passing design kept on this device, if any. */
  best() {
    try {
      const b = JSON.parse(localStorage.getItem(BEST_KEY(this.challenge.id)) ?? "null");
      return Number.isFinite(b?.mass) ? b : null;
    } catch {
      return null;
    }
  },

  showBest() {
    const b = this.best();
    $("design-best").textContent = b ? `Best on this device: ${tonnes(b.mass)}.` : "";
  },

  /** `#challenge=ID&design=a,b,c`: this challenge, this design. */
  designLink() {
    return `${location.origin}${location.pathname}#challenge=${this.challenge.id}&design=${this.design.join(",")}`;
  },

  async shareDesign() {
    const url = this.designLink();
    try {
      await navigator.clipboard.writeText(url);
      $("verdict").textContent = "Link copied: it opens this design.";
    } catch {
      $("verdict").textContent = url;
    }
  },

  /** The challenge and design a link names; null if it names none. */
  challengeFromLink() {
    const m = location.hash.match(/^#challenge=([a-z]+)(?:&design=([-0-9.,e]+))?$/);
    if (!m) return null;
    const ch = this.challenges.find((c) => c.id === m[1]) ?? this.challenges[0];
    const values = m[2]?.split(",").map(Number);
    if (values && !this.wasm.challenge_design(ch.id, values).ok) {
      return { ch, values: null, error: this.wasm.challenge_design(ch.id, values).error };
    }
    return { ch, values };
  },
};
