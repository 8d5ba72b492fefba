// Browser tests of the page in headless Chromium, on both graphics paths:
// WebGL2 (GPU disabled: ANGLE on SwiftShader) and WebGPU (SwiftShader Vulkan).
// Serves ../dist (built by `trunk build`) on a loopback port.
import { test, describe, before, after } from "node:test";
import assert from "node:assert/strict";
import { createServer } from "node:http";
import { readFile, mkdir, writeFile } from "node:fs/promises";
import { extname, join, normalize } from "node:path";
import { fileURLToPath } from "node:url";
import { execFileSync } from "node:child_process";
import { createHash } from "node:crypto";
import { existsSync, readdirSync } from "node:fs";
import { brotliCompressSync, gzipSync } from "node:zlib";
import { chromium } from "playwright-core";
import { PNG } from "pngjs";

const here = fileURLToPath(new URL(".", import.meta.url));
const dist = join(here, "..", "..", "dist");
const artifacts = join(here, "..", "test-results");
const TYPES = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".css": "text/css" };

// Tests wait on events and on simulated time, never on the clock: a wait
// that lasts this long has hung (a loaded machine is slow, not wrong).
const HANG = 5 * 60 * 1000;

const COMMON = ["--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync"];
const MODES = {
  webgl: { args: [...COMMON, "--disable-gpu"], backend: "WebGL2" },
  webgpu: { args: [...COMMON, "--enable-unsafe-webgpu", "--use-angle=swiftshader", "--enable-features=Vulkan", "--use-vulkan=swiftshader"], backend: "WebGPU" },
};

let server;
let base;
const requests = [];
const gzipped = new Map();
/** Bodies served instead of dist/'s files, by path: a new build being served. */
const served = new Map();
before(async () => {
  server = createServer(async (req, res) => {
    requests.push(req.url);
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname)).replace(/^(\.\.[/\\])+/, "");
    const file = join(dist, path.endsWith("/") ? path + "index.html" : path);
    try {
      const body = served.get(path) ?? (await readFile(file));
      const headers = { "content-type": TYPES[extname(file)] ?? "application/octet-stream" };
      // Compressed, as any real host serves it (gzip at its default level).
      if (/\bgzip\b/.test(req.headers["accept-encoding"] ?? "")) {
        headers["content-encoding"] = "gzip";
        res.writeHead(200, headers);
        if (served.has(path)) res.end(gzipSync(body));
        else {
          if (!gzipped.has(file)) gzipped.set(file, gzipSync(body));
          res.end(gzipped.get(file));
        }
      } else {
        res.writeHead(200, headers);
        res.end(body);
      }
    } catch {
      res.writeHead(404);
      res.end();
    }
  });
  await new Promise((r) => server.listen(0, "127.0.0.1", r));
  base = `http://127.0.0.1:${server.address().port}/`;
  await mkdir(artifacts, { recursive: true });
});
after(() => server?.close());

function pixel(png, x, y) {
  const i = (Math.round(y) * png.width + Math.round(x)) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}
/** Fraction of pixels whose colour differs between two screenshots. */
function changed(a, b) {
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (a.data[i] !== b.data[i] || a.data[i + 1] !== b.data[i + 1] || a.data[i + 2] !== b.data[i + 2]) n++;
  }
  return n / (a.width * a.height);
}
/** Pixels of a screenshot that are neither grey nor white: a plot's curves. */
function colouredPixels(png) {
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) if (Math.abs(png.data[i] - png.data[i + 2]) > 60) n++;
  return n;
}
/** Waits until the page's frame loop has run `n` more times. */
async function frames(page, n = 3) {
  const f0 = await page.evaluate(() => moorlab.stats.frames);
  await page.waitForFunction((f) => moorlab.stats.frames >= f, f0 + n);
}
/** Waits until the plots and the summary have been drawn since the last change of state. */
const plotted = (page) => page.waitForFunction(() => moorlab.plotsStale === false);
/** Waits until the simulation has run `dt` seconds further (simulated time). */
async function simulated(page, dt) {
  const t0 = await page.evaluate(() => moorlab.lab.time());
  await page.waitForFunction((t) => moorlab.lab.time() > t, t0 + dt);
}
const isBlueWater = ([r, g, b]) => b > 80 && b > r + 40 && b > g;
const isSand = ([r, g, b]) => r > 150 && r > b + 40 && g > 110;
const isSky = ([r, g, b]) => b > 200 && g > 180 && r > 140;
const isBuoy = ([r, g, b]) => r > 200 && g > 150 && b < 100;

test("the page's module is at most 1.2 MB gzipped", async () => {
  const name = readdirSync(dist).find((f) => f.endsWith(".wasm"));
  const raw = await readFile(join(dist, name));
  // Measured as the README says, with GNU gzip at its default level.
  const gz = execFileSync("gzip", ["-c", join(dist, name)], { maxBuffer: 1 << 26 }).length;
  console.log(`wasm module: ${raw.length} bytes, ${gz} gzipped (gzip -c), ${brotliCompressSync(raw).length} with brotli`);
  assert.ok(gz <= 1_200_000, `${gz} bytes gzipped: more than 1.2 MB`);
});

// The visitor's figure: a first visit over a 10 Mbit/s link with 40 ms of
// latency (Chrome DevTools Protocol), nothing cached, the files served
// gzipped. Printed, not asserted: speed is the benchmarks' to judge.
for (const cfg of Object.values(MODES)) {
  test(`first moving frame on a 10 Mbit/s, 40 ms network (${cfg.backend})`, async () => {
    const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: cfg.args });
    try {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      page.setDefaultTimeout(HANG);
      const cdp = await page.context().newCDPSession(page);
      await cdp.send("Network.enable");
      await cdp.send("Network.setCacheDisabled", { cacheDisabled: true });
      const bytesPerSecond = 10e6 / 8;
      await cdp.send("Network.emulateNetworkConditions", { offline: false, latency: 40, downloadThroughput: bytesPerSecond, uploadThroughput: bytesPerSecond });
      let transferred = 0;
      cdp.on("Network.loadingFinished", (e) => (transferred += e.encodedDataLength));
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
      const first = await page.evaluate(() => moorlab.stats.firstFrameMs);
      const t0 = await page.evaluate(() => moorlab.lab.time());
      await page.waitForFunction((t0) => moorlab.lab.time() > t0, t0);
      console.log(`${cfg.backend}: first frame ${first.toFixed(0)} ms after navigation on a 10 Mbit/s, 40 ms link (target: 2000 ms), ${(transferred / 1e6).toFixed(2)} MB transferred`);
      assert.ok(Number.isFinite(first) && first > 0, `first frame at ${first} ms`);
    } finally {
      await browser.close();
    }
  });
}

// Classroom Wi-Fi fails: after one visit the page opens with the network
// gone (web/sw.js), and online it still asks the server for the page, so a
// new version is used once served.
test("after one visit the page opens moving offline; online it takes a new version as soon as it is served, and keeps that one offline", async () => {
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: MODES.webgl.args });
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    page.setDefaultTimeout(HANG);
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(base);
    await page.waitForFunction(() => window.moorlab?.lab && moorlab.stats.firstFrameMs != null);
    // Installed (the page and every file it names kept) and in control.
    await page.evaluate(() => navigator.serviceWorker.ready);
    await page.waitForFunction(() => navigator.serviceWorker.controller != null);
    await context.setOffline(true);
    await page.reload();
    await page.waitForFunction(() => window.moorlab?.lab && moorlab.stats.firstFrameMs != null);
    const t0 = await page.evaluate(() => moorlab.lab.time());
    await page.waitForFunction((t0) => moorlab.lab.time() > t0, t0);
    await context.setOffline(false);
    const before = requests.filter((r) => r === "/").length;
    // A new version is served: the next visit online shows it…
    const html = await readFile(join(dist, "index.html"), "utf8");
    served.set("/", Buffer.from(html.replace("<h1>Moorlab</h1>", "<h1>Moorlab, new build</h1>")));
    const heading = () => page.evaluate(() => document.querySelector("h1").textContent);
    try {
      await page.reload();
      await page.waitForFunction(() => window.moorlab?.lab && moorlab.stats.firstFrameMs != null);
      assert.ok(requests.filter((r) => r === "/").length > before, "online, the page is asked of the server again");
      assert.equal(await heading(), "Moorlab, new build");
      // …and with the network gone again, the copy kept is the new one.
      await context.setOffline(true);
      await page.reload();
      await page.waitForFunction(() => window.moorlab?.lab && moorlab.stats.firstFrameMs != null);
      assert.equal(await heading(), "Moorlab, new build");
      await context.setOffline(false);
    } finally {
      served.clear();
    }
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
  }
});

for (const [mode, cfg] of Object.entries(MODES)) {
  describe(`page on ${cfg.backend}`, () => {
    let browser;
    let page;
    const errors = [];
    const foreign = [];
    before(async () => {
      browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: cfg.args });
      page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, acceptDownloads: true });
      page.setDefaultTimeout(HANG);
      page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
      page.on("pageerror", (e) => errors.push(e.message));
      page.on("request", (r) => !r.url().startsWith(base) && !/^(data|blob):/.test(r.url()) && foreign.push(r.url()));
      // This suite is the engineer's page: expert mode (learn mode has its own suite).
      await page.addInitScript(() => localStorage.getItem("moorlab.mode") || localStorage.setItem("moorlab.mode", "expert"));
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
    });
    after(async () => browser?.close());

    const pause = () => page.evaluate(() => { moorlab.playing = false; moorlab.updatePlay(); });
    const play = () => page.evaluate(() => { moorlab.playing = true; moorlab.viewIndex = null; moorlab.updatePlay(); });
    const shot = async () => PNG.sync.read(await page.locator("#scene").screenshot());
    const usePreset = async (name) => {
      await page.selectOption("#preset", name);
      await page.waitForFunction((name) => moorlab.scenario.name === name, name);
    };

    test("loads without console errors, on the expected backend", async () => {
      assert.equal(await page.textContent("#backend"), cfg.backend);
      const first = await page.evaluate(() => moorlab.stats.firstFrameMs);
      console.log(`${cfg.backend}: first frame drawn ${first.toFixed(0)} ms after navigation`);
      assert.deepEqual(errors, []);
      assert.deepEqual(foreign, [], "only the page's own files are requested");
      assert.ok(requests.length > 0);
    });

    test("the Content-Security-Policy allows only the page's own resources, and holds", async () => {
      const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
      const directives = Object.fromEntries(csp.split(";").map((d) => d.trim().split(/\s+/)).map(([k, ...v]) => [k, v]));
      assert.deepEqual(directives["default-src"], ["'self'"]);
      assert.deepEqual(directives["style-src"], ["'self'"]);
      // plotters' text measuring span, its exact styles: the plots' two text
      // sizes, 13 and 16 CSS px, at 1, 2 or 3 canvas pixels per CSS pixel
      // (crates/page/src/plots.rs; index.html).
      const styleHash = (css) => `'sha256-${createHash("sha256").update(css).digest("base64")}'`;
      const span = (px) => `display: inline-block; font-family:sans-serif; font-style:normal; font-size: ${px}px; position: fixed; top: 100%`;
      const sizes = [1, 2, 3].flatMap((scale) => [13 * scale, 16 * scale]);
      assert.deepEqual(directives["style-src-attr"], ["'unsafe-hashes'", ...sizes.map((px) => styleHash(span(px)))]);
      assert.deepEqual(directives["object-src"], ["'none'"]);
      const script = directives["script-src"];
      assert.deepEqual(script.slice(0, 2), ["'self'", "'wasm-unsafe-eval'"]);
      assert.ok(script.slice(2).every((v) => /^'sha256-[A-Za-z0-9+/]+=*'$/.test(v)), `only hashes besides: ${script}`);
      assert.ok(!csp.includes("unsafe-inline") && !csp.includes("'unsafe-eval'") && !csp.includes("*"), csp);
      // The policy is in force: an injected inline script, an inline style
      // element or attribute and a foreign image are all refused, and say so.
      // (eval cannot be tried from here: the test's own evaluation is exempt.)
      const refused = await page.evaluate(async () => {
        const seen = [];
        const listener = (e) => seen.push(e.violatedDirective);
        document.addEventListener("securitypolicyviolation", listener);
        window.__injected = false;
        const s = document.createElement("script");
        s.textContent = "window.__injected = true";
        document.body.append(s);
        const st = document.createElement("style");
        st.textContent = "body { background: red }";
        document.head.append(st);
        const div = document.createElement("div");
        document.body.append(div);
        div.setAttribute("style", "color: red");
        const img = new Image();
        img.src = "http://example.invalid/x.png";
        // The reports arrive as events: wait for all four (a hang fails the test).
        const hung = performance.now() + 120000;
        while (!["script-src-elem", "style-src-elem", "style-src-attr", "img-src"].every((d) => seen.includes(d)) && performance.now() < hung) await new Promise((r) => setTimeout(r, 20));
        document.removeEventListener("securitypolicyviolation", listener);
        const attr = getComputedStyle(div).color;
        [st, s, div].forEach((e) => e.remove());
        return { injected: window.__injected, background: getComputedStyle(document.body).backgroundColor, attr, seen };
      });
      assert.equal(refused.injected, false, "inline script blocked");
      assert.notEqual(refused.background, "rgb(255, 0, 0)", "style element blocked");
      assert.notEqual(refused.attr, "rgb(255, 0, 0)", "style attribute blocked");
      for (const d of ["script-src-elem", "style-src-elem", "style-src-attr", "img-src"]) assert.ok(refused.seen.includes(d), `${d} violation reported: ${refused.seen}`);
      assert.deepEqual(errors.filter((e) => !/Content Security Policy/.test(e)), []);
      errors.length = 0;
    });

    test("the canvas shows sky, sea, seabed, buoy and lines where they are", async () => {
      await pause();
      await frames(page);
      const png = await shot();
      const at = (x, z) => page.evaluate(([x, z]) => moorlab.scene.pixel(x, z), [x, z]);
      const [gx, gz] = await page.evaluate(() => moorlab.lab.pose());
      const depth = await page.evaluate(() => moorlab.scenario.environment.depth);
      const [bx, by] = await at(gx, gz - 1.5); // inside the hull, below G
      assert.ok(isBuoy(pixel(png, bx, by)), `buoy at (${bx}, ${by}): ${pixel(png, bx, by)}`);
      const [wx, wy] = await at(gx - 30, depth * 0.5);
      assert.ok(isBlueWater(pixel(png, wx, wy)), `water: ${pixel(png, wx, wy)}`);
      const [sx, sy] = await at(gx - 30, -1.0);
      assert.ok(isSand(pixel(png, sx, sy)), `seabed: ${pixel(png, sx, sy)}`);
      const [kx, ky] = await at(gx - 30, depth + 6);
      assert.ok(isSky(pixel(png, kx, ky)), `sky: ${pixel(png, kx, ky)}`);
      // A lumped mass in the middle of line 1 is drawn dark, not water.
      const pts = await page.evaluate(() => moorlab.lab.points(0));
      const k = 2 * Math.floor(pts.length / 4);
      const [nx, ny] = await at(pts[k], pts[k + 1]);
      const c = pixel(png, nx, ny);
      assert.ok(!isBlueWater(c) && c[0] + c[1] + c[2] < 200, `line 1 mass at (${nx}, ${ny}): ${c}`);
      await writeFile(join(artifacts, `scene-${mode}.png`), PNG.sync.write(png));
      await page.screenshot({ path: join(artifacts, `page-${mode}.png`), fullPage: true });
    });

    test("the picture moves while playing and stops on pause", async () => {
      await play();
      const a = await shot();
      await simulated(page, 0.5);
      await frames(page);
      const b = await shot();
      const moving = changed(a, b);
      assert.ok(moving > 0.005, `playing: the frames differ (${(moving * 100).toFixed(2)}% of pixels)`);
      await pause();
      // Let the last playing frame reach the screen, even on a loaded machine.
      await frames(page, 10);
      const c = await shot();
      await frames(page, 10);
      const d = await shot();
      // The overlays' anti-aliased corners over the canvas may flicker by a
      // pixel or two in software compositing; the scene itself must not move.
      const still = changed(c, d);
      if (still > 0) {
        await writeFile(join(artifacts, `paused-a-${mode}.png`), PNG.sync.write(c));
        await writeFile(join(artifacts, `paused-b-${mode}.png`), PNG.sync.write(d));
      }
      assert.ok(still < 0.0001, `paused: the picture holds still (${(still * 100).toFixed(3)}% of pixels changed; both frames saved in test-results)`);
    });

    test("a bad value shows its error beside the field and the run goes on", async () => {
      await play();
      const t0 = await page.evaluate(() => moorlab.lab.time());
      await page.fill("#f-environment-depth", "abc");
      assert.match(await page.textContent("#f-environment-depth-err"), /not a finite number/);
      assert.equal(await page.getAttribute("#f-environment-depth", "aria-invalid"), "true");
      assert.ok(await page.isDisabled("#apply"));
      await page.fill("#f-buoy-mass", "-5");
      assert.match(await page.textContent("#f-buoy-mass-err"), /must be >= 1e-100 kg/);
      // The last good scenario keeps running (a hang fails here).
      await page.waitForFunction((t0) => moorlab.lab.time() > t0, t0);
      await page.fill("#f-environment-depth", "50");
      await page.fill("#f-buoy-mass", "300000");
      assert.equal(await page.textContent("#f-environment-depth-err"), "");
      assert.ok(!(await page.isDisabled("#apply")));
    });

    test("editing a field and applying changes the results", async () => {
      const before = await page.evaluate(() => moorlab.lab.readout(0)["x [m]"]);
      await page.fill("#f-lines-0-length", "64");
      await page.click("#apply");
      const after = await page.evaluate(() => moorlab.lab.readout(0)["x [m]"]);
      assert.equal(await page.evaluate(() => moorlab.scenario.lines[0].length), 64);
      assert.ok(Math.abs(after - before) > 0.1, `a longer line moves the equilibrium: ${before} → ${after} m`);
    });

    test("a blank hydrodynamic coefficient shows its estimate and runs with it (issue #14)", async () => {
      const id = "#f-buoy-added-mass-1-1-";
      await page.fill(id, "");
      const shown = await page.getAttribute(id, "placeholder");
      const value = Number(shown.replace("estimated ", ""));
      console.log(`blank heave added mass: the form shows "${shown}"`);
      assert.ok(value > 3e5 && value < 5e5, `the report's buoy's heave added mass is estimated near 4e5 kg: ${shown}`);
      await page.click("#apply");
      assert.equal(await page.evaluate(() => moorlab.scenario.buoy.added_mass[1][1]), null);
      await page.fill(id, "0");
      assert.equal(await page.getAttribute(id, "placeholder"), "", "a given value shows no estimate");
      await page.click("#apply");
      assert.equal(await page.evaluate(() => moorlab.scenario.buoy.added_mass[1][1]), 0);
    });

    test("reset starts again from t = 0", async () => {
      await play();
      await page.waitForFunction(() => moorlab.lab.time() > 0.5);
      await page.click("#reset");
      assert.equal(await page.evaluate(() => moorlab.lab.time()), 0);
    });

    test("the CSV download has the command line's header and rows", async () => {
      await play();
      await page.waitForFunction(() => moorlab.lab.outputs() > 5);
      const [download] = await Promise.all([page.waitForEvent("download"), page.click("#dlcsv")]);
      const text = await readFile(await download.path(), "utf8");
      const rows = text.trim().split("\n");
      assert.match(rows[0], /^t \[s\],x \[m\],z \[m\],theta \[rad\],line1_top_tension \[N\]/);
      assert.ok(rows.length > 5);
      assert.ok(rows.slice(1).every((r) => r.split(",").every((v) => Number.isFinite(Number(v)))), "every value is a finite number");
    });

    test("a share link restores the scenario", async () => {
      await page.click("#share");
      const url = page.url();
      assert.match(url, /#s=[A-Za-z0-9_-]+$/);
      const other = await browser.newPage();
      other.setDefaultTimeout(HANG);
      await other.goto(url);
      await other.waitForFunction(() => window.moorlab?.lab);
      const length = await other.evaluate(() => moorlab.scenario.lines[0].length);
      assert.equal(length, 64);
      assert.equal(await other.inputValue("#f-lines-0-length"), "64");
      // Broken links: each a message naming what is wrong, and the default scenario.
      const payload = url.split("#s=")[1];
      const broken = [
        ["@@not-a-link", /'@' at position 0/],
        [payload.slice(0, payload.length - (payload.length % 4) - 3), /cut short or garbled/],
        [payload.slice(0, (payload.length >> 1) & ~3), /not a valid scenario file/],
        ["A".repeat(49153), /more than the limit of 49152/],
        [Buffer.from('{"solver": {"duration": -5}}').toString("base64url"), /solver\.duration/],
        ["", /the link is empty/],
      ];
      const defaultName = await other.evaluate(() => window.wasmBindings.preset("report-appendix-b").name);
      for (const [bad, why] of broken) {
        await other.goto(base + "#s=" + bad);
        await other.reload();
        await other.waitForFunction(() => window.moorlab?.lab);
        const message = await other.textContent("#message");
        assert.match(message, /share link could not be used/, bad.slice(0, 40));
        assert.match(message, why, bad.slice(0, 40));
        assert.equal(await other.evaluate(() => moorlab.scenario.name), defaultName);
      }
      await other.close();
    });

    test("wasm against native speed on the MoorDyn comparison line (measured, not asserted)", async () => {
      const native = join(here, "..", "..", "target", "release", "examples", "heave_line");
      const runs = await page.evaluate(() => {
        const s = window.wasmBindings.preset("report-test");
        s.current.speed = 0;
        s.buoy.motion = { kind: "prescribed", amplitude: [0, 1.5, 0], period: 7, phase: 0 };
        s.buoy.position = { x: 28.8873, z: 50.3312, theta: 0 };
        s.solver.output_interval = 0.05;
        const out = [];
        for (const integrator of ["auto", "dopri5", "rosenbrock"]) {
          s.solver.integrator = integrator;
          s.solver.rtol = s.solver.atol = integrator === "rosenbrock" ? 1e-4 : 1e-6;
          const walls = [];
          for (let i = 0; i < 3; i++) {
            const t0 = performance.now();
            const lab = new window.wasmBindings.Lab(s, new window.wasmBindings.Checker());
            lab.advance(300, 1e9);
            walls.push((performance.now() - t0) / 1000);
            if (lab.time() < 300) throw new Error(`stopped at ${lab.time()}: ${lab.status()}`);
            lab.free();
          }
          walls.sort((a, b) => a - b);
          out.push({ integrator, wall: walls[1] });
        }
        return out;
      });
      for (const r of runs) {
        let line = `${cfg.backend} page, ${r.integrator}: 300 s of the heave line in ${r.wall.toFixed(3)} s of wasm`;
        if (existsSync(native)) {
          const tol = r.integrator === "rosenbrock" ? "0.0001" : "0.000001";
          const args = ["3", "10", "1", "300", r.integrator, tol];
          const n = JSON.parse(execFileSync(native, args, { encoding: "utf8" }));
          line += `; native ${n.wall_seconds.toFixed(3)} s; wasm/native ${(r.wall / n.wall_seconds).toFixed(2)}`;
        }
        console.log(line);
        assert.ok(r.wall > 0);
      }
    });

    test("8 lines of 100 masses against real time in the page (measured, not asserted)", async () => {
      const runs = await page.evaluate(() => {
        const s = window.wasmBindings.preset("report-test");
        s.current.speed = 0;
        s.buoy.motion = { kind: "prescribed", amplitude: [0, 1.5, 0], period: 7, phase: 0 };
        s.buoy.position = { x: 28.8873, z: 50.3312, theta: 0 };
        s.lines[0].masses = 100;
        s.lines = Array.from({ length: 8 }, () => structuredClone(s.lines[0]));
        s.solver.output_interval = 0.05;
        const out = [];
        for (const [integrator, tol, seconds] of [["auto", 1e-6, 20], ["dopri5", 1e-6, 5], ["rosenbrock", 1e-4, 20]]) {
          Object.assign(s.solver, { integrator, rtol: tol, atol: tol, duration: seconds });
          const lab = new window.wasmBindings.Lab(s, new window.wasmBindings.Checker());
          const t0 = performance.now();
          lab.advance(seconds, 1e9);
          const wall = (performance.now() - t0) / 1000;
          out.push({ integrator, tol, seconds: lab.time(), wall });
          lab.free();
        }
        return out;
      });
      for (const r of runs) {
        console.log(`${cfg.backend} page, 8 × 100 masses, ${r.integrator} ${r.tol}: ${r.seconds.toFixed(1)} s simulated in ${r.wall.toFixed(2)} s, ${(r.seconds / r.wall).toFixed(1)}× real time`);
        assert.ok(r.wall > 0);
      }
    });

    test("unapplied edits survive a reload and a bad file load", async () => {
      await page.fill("#f-environment-depth", "55");
      await page.setInputFiles("#load", { name: "broken.json", mimeType: "application/json", buffer: Buffer.from('{"buoy": {"mass": -1}}') });
      await page.waitForFunction(() => !document.querySelector("#message").hidden);
      assert.match(await page.textContent("#message"), /broken\.json was not loaded: buoy\.mass = -1: must be >= 1e-100 kg/);
      assert.equal(await page.inputValue("#f-environment-depth"), "55", "the bad file changed nothing");
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab);
      assert.equal(await page.inputValue("#f-environment-depth"), "55", "the edit came back after the reload");
      assert.equal(await page.evaluate(() => moorlab.scenario.environment.depth), 50, "the running scenario is the last applied one");
      assert.equal(await page.evaluate(() => moorlab.scenario.lines[0].length), 64);
      await page.fill("#f-environment-depth", "50");
    });

    test("the forms hold every schema field exactly once, with its limits, and hide what does not matter", async () => {
      const r = await page.evaluate(() => {
        const fields = window.wasmBindings.schema();
        const lines = moorlab.draft.lines.length;
        const count = (path) => document.querySelectorAll(`[data-path="${CSS.escape(path)}"]`).length;
        const wrong = [];
        for (const f of fields) {
          // A line's sections' and points' fields: one input per item the draft has.
          const key = { Section: "sections", Point: "points" }[f.group];
          const items = (i) => [...(moorlab.draft.lines[i][key] ?? []).keys()];
          const paths =
            f.group === "Line"
              ? [...Array(lines).keys()].map((i) => f.path.replace("[*]", `[${i}]`))
              : key
                ? [...Array(lines).keys()].flatMap((i) => items(i).map((j) => f.path.replace("[*]", `[${i}]`).replace("[*]", `[${j}]`)))
                : [f.path];
          for (const p of paths) {
            if (count(p) !== 1) wrong.push(`${p}: ${count(p)} inputs`);
            const el = document.querySelector(`[data-path="${CSS.escape(p)}"]`);
            const lim = f.kind.number ? [f.kind.number.min, f.kind.number.max].map((l) => (typeof l === "object" ? l.at ?? l.beyond : null)).filter((v) => v != null) : [];
            for (const v of lim) if (el && !el.title.includes(String(v))) wrong.push(`${p}: its tooltip "${el.title}" lacks the limit ${v}`);
          }
        }
        const extra = [...document.querySelectorAll("#fields [data-path], #lines [data-path]")].filter((el) => !fields.some((f) => el.dataset.path === f.path || el.dataset.path.replace(/^lines\[\d+\]/, "lines[*]").replace(/\.(sections|points)\[\d+\]/, ".$1[*]") === f.path)).map((el) => el.dataset.path);
        const shown = (p) => document.getElementById("f-" + p.replace(/[^a-z0-9]+/gi, "-") + "-row")?.hidden === false;
        return { wrong, extra, fields: fields.length, gamma: shown("waves.gamma"), height: shown("waves.height"), integrator: count("solver.integrator"), phase: count("lines[0].anchor_motion.phase") };
      });
      console.log(`${cfg.backend}: ${r.fields} schema fields, each with one input`);
      assert.deepEqual(r.wrong, []);
      assert.deepEqual(r.extra, []);
      assert.equal(r.integrator, 1);
      assert.equal(r.phase, 1);
      // Appendix B is a regular wave: JONSWAP's γ is hidden, the height shown.
      assert.equal(r.gamma, false);
      assert.equal(r.height, true);
      await page.selectOption("#f-waves-kind", "jonswap");
      try {
        assert.equal(await page.isVisible("#f-waves-gamma"), true);
        assert.equal(await page.isVisible("#f-waves-height"), false);
      } finally {
        await page.selectOption("#f-waves-kind", "stokes2");
      }
    });

    test("a line is given a rope section and a float in the forms; applied, the float is drawn on it", async () => {
      await usePreset("report-appendix-b");
      await page.click("#line-0-parts summary");
      await page.click('button[aria-label="Add a section to line 1"]');
      await page.fill("#f-lines-0-sections-0-length", "30");
      // The section made of 160 mm polyester from the line-type tables; a diameter past them is refused.
      await page.selectOption("#line-0-material", "polyester");
      await page.selectOption("#line-0-fill-target", "0");
      await page.fill("#line-0-nominal", "0.9");
      await page.click('button[aria-label="Fill a section of line 1 from its line type"]');
      assert.match(await page.textContent("#line-0-line-type-note"), /the line types hold from 0\.016 m to 0\.25 m/);
      await page.fill("#line-0-nominal", "0.16");
      await page.click('button[aria-label="Fill a section of line 1 from its line type"]');
      await page.waitForFunction(() => /minimum breaking load 7885 kN/.test(document.getElementById("line-0-line-type-note").textContent));
      assert.equal(Number(await page.inputValue("#f-lines-0-sections-0-mass-per-length")).toFixed(2), "17.38");
      assert.equal(await page.inputValue("#f-lines-0-sections-0-length"), "30", "the length stays");
      // The polyester stiffens by a tension–strain table: a point not written strain:tension is told at once, a
      // table not from 0:0 by the solver, both beside the field.
      const table = "#f-lines-0-sections-0-tension-strain";
      await page.fill(table, "0:0; 0.01");
      assert.equal(await page.getAttribute(table, "aria-invalid"), "true");
      assert.match(await page.textContent("#line-0-err"), /sections\[0\]\.tension_strain: write each point as strain:tension/);
      await page.fill(table, "0:5; 0.01:2e5");
      assert.equal(await page.getAttribute(table, "aria-invalid"), "true");
      assert.match(await page.textContent("#line-0-err"), /sections\[0\]\.tension_strain\[0\]: the table starts at 0:0/);
      assert.ok(await page.isDisabled("#apply"));
      await page.fill(table, "0:0; 0.01:2e5; 0.03:9e5");
      assert.equal(await page.getAttribute(table, "aria-invalid"), "false");
      assert.equal(await page.textContent("#line-0-err"), "");
      await page.click('button[aria-label="Add a float to line 1"]');
      assert.equal(await page.inputValue("#f-lines-0-points-0-at"), "54", "the float at 60% of the 90 m line");
      await page.click("#apply");
      await page.waitForFunction(() => moorlab.scenario.lines[0].sections?.length === 1 && moorlab.scenario.lines[0].points?.length === 1);
      await page.waitForFunction(() => !moorlab.lab.failed() && moorlab.lab.time() > 0.5);
      await pause();
      const line = await page.evaluate(() => moorlab.scenario.lines[0]);
      assert.deepEqual([line.sections[0].length, line.sections[0].mass_per_length.toFixed(2), line.points[0].volume], [30, "17.38", 3]);
      assert.deepEqual(line.sections[0].tension_strain, [
        { strain: 0, tension: 0 },
        { strain: 0.01, tension: 2e5 },
        { strain: 0.03, tension: 9e5 },
      ]);
      // Exported, the MoorDyn file names the table, downloaded beside it as MoorDyn reads it.
      const named = (end) => page.waitForEvent("download", { predicate: (d) => d.suggestedFilename().endsWith(end) });
      // The section keeps its line type; saved, the file leaves out the fields that are the type's, keeps the rest.
      assert.deepEqual([line.sections[0].line_type, line.sections[0].nominal_diameter], ["polyester", 0.16]);
      const [saved] = await Promise.all([named(".json"), page.click("#dljson")]);
      const savedSection = JSON.parse(await readFile(await saved.path(), "utf8")).lines[0].sections[0];
      assert.deepEqual([savedSection.line_type, savedSection.length, "mass_per_length" in savedSection, "diameter" in savedSection], ["polyester", 30, false, false]);
      const [mooring, curve] = await Promise.all([named("appendix-b.dat"), named("_tension_strain.dat"), page.click("#dlmoordyn")]);
      const [mooringText, curveText] = await Promise.all([mooring, curve].map(async (d) => readFile(await d.path(), "utf8")));
      assert.equal(curveText.split("\n").slice(3).join(";"), "0 0;0.01 200000;0.03 900000");
      assert.ok(mooringText.includes(curve.suggestedFilename()), "the MoorDyn file names its table");
      // Chosen together, the two files load back: the table comes with its section; without it, the file says which it lacks.
      const file = (d, text) => ({ name: d.suggestedFilename(), mimeType: "text/plain", buffer: Buffer.from(text) });
      await page.evaluate(() => (window.before = moorlab.scenario));
      await page.setInputFiles("#loadmoordyn", [file(curve, curveText), file(mooring, mooringText)]);
      await page.waitForFunction(() => moorlab.scenario !== window.before);
      // (The float cuts the chain below the rope in two: the rope comes back as the line's third section.)
      const back = await page.evaluate(() => moorlab.scenario.lines[0].sections.map((s) => s.tension_strain));
      assert.deepEqual(back, [null, line.sections[0].tension_strain]);
      await page.setInputFiles("#loadmoordyn", [file(mooring, mooringText)]);
      await page.waitForFunction(() => /was not loaded/.test(document.querySelector("#message").textContent));
      assert.match(await page.textContent("#message"), /"type1s2_tension_strain\.dat" is not among the files given: choose it together with the MoorDyn file/);
      // The float (orange, not the buoy's yellow) sits on one of the line's points.
      const png = await shot();
      const pts = await page.evaluate(() => moorlab.lab.points(0));
      let orange = 0;
      for (let k = 2; k + 1 < pts.length - 2; k += 2) {
        const [px, py] = await page.evaluate(([x, z]) => moorlab.scene.pixel(x, z), [pts[k], pts[k + 1]]);
        const [r, g, b] = pixel(png, px, py);
        if (r > 200 && g > 80 && g < 150 && b < 70) orange++;
      }
      assert.ok(orange >= 1, "the float is drawn on the line");
      await page.selectOption("#preset", "report-appendix-b");
      await page.waitForFunction(() => !moorlab.lab.failed() && !moorlab.scenario.lines[0].sections);
    });

    test("every numeric field rejects what it must and the run goes on", async () => {
      await play();
      const t0 = await page.evaluate(() => moorlab.lab.time());
      const bad = ["", "abc", "NaN", "Infinity", "1e999", "-1e308", "-5", "0", "1e12"];
      // Every numeric field the form shows (those that matter under the current choices).
      const fields = await page.evaluate(() => [...document.querySelectorAll("#fields input[data-path], #lines input[data-path]")].filter((i) => i.inputMode === "decimal" && i.checkVisibility() && !i.disabled).map((i) => i.id));
      let tried = 0;
      let rejected = 0;
      for (const id of fields) {
        const before = await page.inputValue("#" + id);
        for (const value of bad) {
          await page.fill("#" + id, value);
          tried++;
          const [shown, ok] = await page.evaluate((id) => {
            const el = document.getElementById(id);
            const err = document.getElementById(id + "-err") ?? el.closest("tr").querySelector(".error-cell");
            return [el.getAttribute("aria-invalid") === "true" && err.textContent.length > 0, moorlab.draftOk];
          }, id);
          // A value is either accepted (the whole draft valid) or shown as wrong beside its field.
          assert.ok(shown || ok, `${id} = "${value}": neither accepted nor explained`);
          if (shown) rejected++;
          if (["abc", "NaN", "Infinity", "1e999"].includes(value)) assert.ok(shown, `${id} = "${value}" must be rejected`);
        }
        await page.fill("#" + id, before);
      }
      console.log(`${cfg.backend}: ${tried} bad values tried on ${fields.length} numeric fields, ${rejected} rejected with a message`);
      assert.ok(await page.evaluate(() => moorlab.draftOk), "restored fields make the form valid again");
      assert.ok((await page.evaluate(() => moorlab.lab.time())) > t0, "the last good scenario ran on throughout");
      assert.deepEqual(errors, []);
    });

    test("a scenario that cannot start, or that diverges, loses no edit and shows why", async () => {
      await usePreset("report-test");
      const massBefore = await page.evaluate(() => moorlab.scenario.buoy.mass);
      // Twice what the whole hull displaces: no static equilibrium exists.
      const heavy = String(await page.evaluate(() => 2 * Math.PI / 4 * moorlab.scenario.buoy.diameter ** 2 * moorlab.scenario.buoy.height * moorlab.scenario.environment.water_density));
      await page.fill("#f-buoy-mass", heavy);
      await page.click("#apply");
      await page.waitForFunction(() => !document.querySelector("#message").hidden);
      // The static solver names the reason: its weight against its full displacement.
      assert.match(await page.textContent("#message"), /Could not start this scenario: the buoy cannot float: it weighs .* MN but displaces only .* MN fully submerged/);
      assert.equal(await page.inputValue("#f-buoy-mass"), heavy, "the edit is still in the form");
      assert.equal(await page.evaluate(() => moorlab.scenario.buoy.mass), massBefore, "the last good scenario still runs");
      // Held at a position for the start, then released: it sinks, and the run stops saying so.
      await page.selectOption("#f-solver-start", "position");
      await page.fill("#f-buoy-position-z", "50");
      await page.selectOption("#speed", "max");
      await play();
      await page.click("#apply");
      await page.waitForFunction(() => moorlab.lab.failed());
      await page.selectOption("#speed", "1");
      assert.match(await page.textContent("#message"), /the buoy's hull reached into the seabed.*lower buoy\.mass/);
      assert.equal(await page.inputValue("#f-buoy-mass"), heavy, "the edit survives the failed run");
      const shown = await page.evaluate(() => ["status", "clock", "readout", "summary"].map((id) => document.getElementById(id).textContent).join(" "));
      assert.ok(!/NaN|Infinity/.test(shown), shown);
      await page.selectOption("#preset", "report-appendix-b");
      await page.waitForFunction(() => moorlab.scenario.name === "report-appendix-b" && !moorlab.lab.failed());
    });

    test("a line given a breaking load breaks, is drawn broken, and the summary says when and its safety factor", async () => {
      await usePreset("report-appendix-b");
      await page.fill("#f-lines-0-breaking-load", "200000");
      await page.selectOption("#speed", "max");
      await play();
      await page.click("#apply");
      await page.waitForFunction(() => moorlab.lab.time() > 15);
      await page.selectOption("#speed", "1");
      await pause();
      await plotted(page);
      const row = await page.evaluate(() => [...document.querySelector("#summary tbody tr").cells].map((c) => c.textContent));
      assert.match(row[8], /^\d+\.\d\d s, segment \d+ \(overload\)$/, row.join(" | "));
      assert.ok(Number(row[7]) <= 1.0, `safety factor ${row[7]}`);
      const other = await page.evaluate(() => [...document.querySelectorAll("#summary tbody tr")[1].cells].map((c) => c.textContent));
      assert.equal(other[8], "–", "line 2 holds");
      // The broken segment's ends are marked red in the scene. Segment N joins points N−1 and N; which segment
      // overloads first depends on how the page's steps fell, so the test reads it from the summary. The end at
      // the fairlead can lie under the buoy, so one red end suffices.
      const segment = Number(row[8].match(/segment (\d+)/)[1]);
      const png = await shot();
      const pts = await page.evaluate(() => moorlab.lab.points(0));
      const ends = [];
      for (const k of [segment - 1, segment]) {
        const [px, py] = await page.evaluate(([x, z]) => moorlab.scene.pixel(x, z), [pts[2 * k], pts[2 * k + 1]]);
        ends.push(pixel(png, px, py));
      }
      const red = ([r, g, b]) => r > 150 && g < 90 && b < 90;
      assert.ok(ends.some(red), `a red mark at segment ${segment}'s ends: ${ends.map((c) => c.join(",")).join(" and ")}`);
      await page.selectOption("#preset", "report-appendix-b");
      await page.waitForFunction(() => !moorlab.lab.failed());
    });

    test("a sweep runs its cases with a progress bar, plots them, downloads them as CSV, and can be cancelled", async () => {
      await usePreset("report-appendix-b");
      await page.fill("#f-solver-duration", "30");
      await page.click("#apply");
      await page.waitForFunction(() => moorlab.scenario.solver.duration === 30);
      await page.selectOption("#sweep-param", "lines[*].length");
      await page.fill("#sweep-from", "55");
      await page.fill("#sweep-to", "70");
      await page.fill("#sweep-steps", "4");
      await page.fill("#sweep-after", "10");
      // The cases run in Web Workers while the running scenario goes on moving.
      await play();
      const t0 = Date.now();
      const sim0 = await page.evaluate(() => moorlab.lab.time());
      await page.click("#sweep-run");
      await page.waitForFunction(() => /4 cases done/.test(document.getElementById("sweep-state").textContent));
      const wall = (Date.now() - t0) / 1000;
      const state = await page.textContent("#sweep-state");
      assert.match(state, /^4 cases done in [1-4] workers\.$/);
      assert.ok((await page.evaluate(() => moorlab.lab.time())) > sim0, "the scene ran on");
      console.log(`${cfg.backend}: a 4-case sweep of 30 s runs took ${wall.toFixed(1)} s in the page (${state})`);
      assert.equal(await page.evaluate(() => document.getElementById("sweep-progress").value), 1);
      const [download] = await Promise.all([page.waitForEvent("download"), page.click("#sweep-csv")]);
      const csv = (await readFile(await download.path(), "utf8")).trim().split("\n");
      assert.equal(csv.length, 5, csv.join("\n"));
      assert.match(csv[0], /^lines\[\*\]\.length,line 1 max top tension \[N\],line 1 mean top tension \[N\],line 2 max/);
      assert.deepEqual(csv.slice(1).map((r) => Number(r.split(",")[0])), [55, 60, 65, 70]);
      // The mean tension of line 1 falls as the lines lengthen (as natively).
      const means = csv.slice(1).map((r) => Number(r.split(",")[2]));
      assert.ok(means.every((m, i) => i === 0 || m < means[i - 1]), `means ${means}`);
      // The plot is drawn (not blank).
      for (const id of ["#plot-sweep", "#plot-sweep-motion"]) {
        const coloured = colouredPixels(PNG.sync.read(await page.locator(id).screenshot()));
        assert.ok(coloured > 200, `coloured pixels in ${id}: ${coloured}`);
      }
      // A bad range is refused with its reason; a running sweep can be cancelled.
      await page.fill("#sweep-steps", "0");
      await page.click("#sweep-run");
      assert.match(await page.textContent("#sweep-state"), /steps = 0: must be between 1 and 200/);
      await page.fill("#sweep-steps", "50");
      await page.click("#sweep-run");
      await page.click("#sweep-cancel");
      assert.equal(await page.textContent("#sweep-state"), "Sweep cancelled.");
      assert.deepEqual(errors, []);
      await page.selectOption("#preset", "report-appendix-b");
    });

    test("the quasi-static curves are drawn, and bad inputs say why", async () => {
      await usePreset("report-appendix-b");
      const coloured = async (id) => colouredPixels(PNG.sync.read(await page.locator(id).screenshot()));
      await page.click("#curve-restoring");
      assert.match(await page.textContent("#curve-state"), /^21 static solves in \d+\.\d\d s\.$/);
      console.log(`${cfg.backend} restoring curve: ${await page.textContent("#curve-state")}`);
      assert.ok((await coloured("#plot-restoring")) > 200);
      await page.fill("#curve-line", "2");
      await page.click("#curve-excursion");
      assert.match(await page.textContent("#curve-state"), /^21 static solves/);
      assert.ok((await coloured("#plot-excursion")) > 200);
      await page.fill("#curve-steps", "1");
      await page.click("#curve-restoring");
      assert.match(await page.textContent("#curve-state"), /steps = 1: must be between 2 and 200/);
      await page.fill("#curve-steps", "21");
      await page.fill("#curve-line", "7");
      await page.click("#curve-excursion");
      assert.match(await page.textContent("#curve-state"), /Line: "7" must be a whole number from 1 to 2/);
      assert.deepEqual(errors, []);
    });

    test("a pinned run is overlaid in the plots, drawn as a ghost, and the summary gives the differences", async () => {
      await usePreset("report-appendix-b");
      await page.fill("#f-solver-duration", "20");
      await page.selectOption("#speed", "max");
      await play();
      await page.click("#apply");
      await page.waitForFunction(() => moorlab.lab.status() === "finished");
      await page.click("#pin");
      // Longer lines, the same sea.
      await page.fill("#f-lines-0-length", "64");
      await page.fill("#f-lines-1-length", "64");
      await play();
      await page.click("#apply");
      await page.waitForFunction(() => moorlab.lab.status() === "finished");
      await page.selectOption("#speed", "1");
      await page.waitForFunction(() => /Against the pinned run/.test(document.getElementById("comparison").textContent));
      const text = await page.textContent("#comparison");
      assert.match(text, /^Against the pinned run "report-appendix-b" \(grey in the plots, pale in the scene\): line 1 max tension [+−]\d+\.\d kN \([+−]\d+\.\d%\), mean [+−]\d+\.\d kN; line 2 .*; largest offset [+−]\d+\.\d\d m; heave range [+−]\d+\.\d\d m\.$/, text);
      assert.match(text, /line 1 max tension [+−][\d.]+ kN \([+−][\d.]+%\), mean −/, "longer lines: lower mean tension on line 1");
      // Grey reference curves in the tension plot.
      const png = PNG.sync.read(await page.locator("#plot-tension").screenshot());
      let grey = 0;
      for (let i = 0; i < png.data.length; i += 4) if (png.data[i] === 150 && png.data[i + 1] === 150 && png.data[i + 2] === 150) grey++;
      assert.ok(grey > 50, `grey reference pixels: ${grey}`);
      await page.click("#unpin");
      assert.equal(await page.textContent("#comparison"), "");
      assert.deepEqual(errors, []);
      await page.selectOption("#preset", "report-appendix-b");
    });

    test("the plots' text is at least 12 CSS px at any width, a plot can be enlarged, and the preset box names what runs", async () => {
      await usePreset("report-appendix-b");
      assert.equal(await page.inputValue("#preset"), "report-appendix-b");
      await play();
      const ids = ["plot-x", "plot-z", "plot-theta", "plot-tension"];
      // Plot text in CSS px: its size in canvas pixels (from the drawing) over the canvas's pixels per CSS px.
      const textPx = () =>
        page.evaluate((ids) => moorlab.plotGeometry.map((g, k) => (g.text_px * document.getElementById(ids[k]).clientWidth) / document.getElementById(ids[k]).width), ids);
      await page.waitForFunction(() => moorlab.plotGeometry.length === 4 && moorlab.lab.outputs() > 3);
      for (const px of await textPx()) assert.ok(px >= 12, `plot text at ${px.toFixed(1)} CSS px`);
      const narrow = await page.evaluate(() => document.getElementById("plot-tension").clientWidth);
      const button = page.locator(".plot:has(#plot-tension) button.enlarge");
      assert.equal(await button.getAttribute("aria-pressed"), "false");
      await button.click();
      assert.equal(await button.getAttribute("aria-pressed"), "true");
      // Redrawn at its new width, the text the same size.
      await page.waitForFunction((w) => {
        const c = document.getElementById("plot-tension");
        return c.clientWidth > 1.5 * w && Math.abs(c.width - c.clientWidth * Math.round(devicePixelRatio)) <= 1 && moorlab.plotGeometry[3]?.right > w;
      }, narrow);
      for (const px of await textPx()) assert.ok(px >= 12, `enlarged, plot text at ${px.toFixed(1)} CSS px`);
      await button.click();
      assert.equal(await button.getAttribute("aria-pressed"), "false");
      // A scenario that is not the preset as it was: the box says so.
      await page.evaluate(() => {
        const s = structuredClone(moorlab.scenario);
        s.waves.height = 1.5;
        moorlab.load(s);
      });
      assert.match(await page.evaluate(() => document.getElementById("preset").selectedOptions[0].textContent), /report-appendix-b \(loaded or edited\)/);
      await usePreset("report-appendix-b");
      assert.equal(await page.inputValue("#preset"), "report-appendix-b");
      assert.deepEqual(errors, []);
    });

    test("the mooring goes out as a MoorDyn v2 file and comes back; a file out of scope says which line", async () => {
      await usePreset("report-appendix-b");
      const [download] = await Promise.all([page.waitForEvent("download"), page.click("#dlmoordyn")]);
      const text = await readFile(await download.path(), "utf8");
      assert.match(text, /^-+ MoorDyn Input File -+\n/);
      assert.match(text, /\n1 {2}type1 {2}1 {2}2 {2}60 {2}11 {2}-\n2 {2}type2 {2}3 {2}4 {2}60 {2}11 {2}-\n/);
      // Out of the plane: refused, naming the file's line; nothing changes.
      const lines = text.split("\n");
      const row = lines.findIndex((l) => l.startsWith("1  Fixed"));
      lines[row] = lines[row].replace("  0.0  ", "  5.0  ");
      const before = await page.evaluate(() => JSON.stringify(moorlab.scenario));
      await page.setInputFiles("#loadmoordyn", { name: "tilted.dat", mimeType: "text/plain", buffer: Buffer.from(lines.join("\n")) });
      await page.waitForFunction(() => !document.querySelector("#message").hidden);
      assert.match(await page.textContent("#message"), new RegExp(`tilted\\.dat was not loaded: line ${row + 1}: point 1 has Y = 5 m: Moorlab is two-dimensional`));
      assert.equal(await page.evaluate(() => JSON.stringify(moorlab.scenario)), before);
      // The file as written loads back: the same lines.
      await page.setInputFiles("#loadmoordyn", { name: "back.dat", mimeType: "text/plain", buffer: Buffer.from(text) });
      await page.waitForFunction(() => moorlab.scenario.lines[0].name === "line 1");
      const back = await page.evaluate(() => moorlab.scenario.lines.map((l) => [l.length, l.masses, l.anchor[0], l.anchor[1]]));
      assert.deepEqual(back, [[60, 10, 0, 0], [60, 10, 20, 0]]);
      await page.selectOption("#preset", "report-appendix-b");
    });

    test("an irregular sea heaves the buoy, is flagged when too steep, and its summary has the random-sea figures", async () => {
      await usePreset("jonswap-sea");
      assert.equal(await page.inputValue("#f-waves-kind"), "jonswap");
      // The buoy heaves in it: its z ranges over more than a metre in a minute.
      await page.selectOption("#speed", "max");
      await play();
      await page.waitForFunction(() => moorlab.lab.time() > 60);
      await page.selectOption("#speed", "1");
      await pause();
      await plotted(page);
      const heave = await page.evaluate(() => moorlab.lab.summary().heave_range);
      assert.ok(heave > 1.0, `heave range ${heave} m`);
      const row = await page.evaluate(() => [...document.querySelector("#summary tbody tr").cells].map((c) => c.textContent));
      const [max, , mean, sigma, third] = row.slice(1, 6).map(Number);
      assert.ok(sigma > 0 && third > mean && third <= max, `σ ${sigma}, highest third ${third}, mean ${mean}, max ${max}`);
      // Steeper than 1/15: valid, with the warning shown.
      await page.fill("#f-waves-significant-height", "8");
      await page.fill("#f-waves-peak-period", "6");
      assert.match(await page.textContent("#formstate"), /Valid, with warnings: peak steepness 2πHs\/\(gTp²\) = 0\.142\d exceeds 1\/15/);
      await usePreset("report-appendix-b");
    });

    test("frame time while playing each preset (measured, not asserted)", async () => {
      for (const name of await page.evaluate(() => [...document.querySelectorAll("#preset option:not([disabled])")].map((o) => o.value))) {
        await page.selectOption("#preset", name);
        await play();
        await page.waitForTimeout(3000);
        const s = await page.evaluate(() => {
          const f = moorlab.frameTimes.slice(-60);
          const mean = (k) => f.reduce((a, x) => a + x[k], 0) / f.length;
          return { frame: mean("dt"), solve: mean("solveMs"), draw: mean("drawMs"), plots: moorlab.plotMs ?? 0, speed: moorlab.speedFactor };
        });
        console.log(`${cfg.backend} ${name}: frame ${s.frame.toFixed(1)} ms (${(1000 / s.frame).toFixed(0)} fps); per frame: solver ${s.solve.toFixed(1)} ms, scene build+submit ${s.draw.toFixed(1)} ms; plots ${s.plots.toFixed(1)} ms every 250 ms; ${s.speed.toFixed(2)}× real time`);
      }
      assert.deepEqual(errors, []);
    });
  });

  // Learn mode, as a first-time visitor meets it: a fresh browser, no storage.
  describe(`learn mode on ${cfg.backend}`, () => {
    let browser;
    let page;
    const errors = [];
    before(async () => {
      browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: cfg.args });
    });
    after(async () => browser?.close());
    const open = async (viewport = { width: 1280, height: 800 }) => {
      await page?.close();
      page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
      page.setDefaultTimeout(HANG);
      page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
      page.on("pageerror", (e) => errors.push(e.message));
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
    };
    /** Page coordinates of a world point (m) on the scene. */
    const onScreen = (x, z) => page.evaluate(([x, z]) => {
      const r = document.getElementById("scene").getBoundingClientRect();
      const [px, py] = moorlab.scene.pixel(x, z);
      return [r.left + px / devicePixelRatio, r.top + py / devicePixelRatio];
    }, [x, z]);
    const topTension = () => page.evaluate(() => moorlab.lab.summary().lines.map((l) => l.top_tension?.max ?? 0));

    test("a first visit opens a lesson, moving, with at most six controls; screenshots at desktop and phone widths", async () => {
      await open();
      const s = await page.evaluate(() => ({ mode: moorlab.mode, name: moorlab.scenario.name, controls: document.querySelectorAll("#sliders input[type=range]").length, form: document.getElementById("fields").checkVisibility(), t: moorlab.lab.time() }));
      assert.equal(s.mode, "learn");
      assert.match(s.name, /lesson/);
      assert.ok(s.controls >= 1 && s.controls <= 6, `${s.controls} controls`);
      assert.equal(s.form, false, "the expert form is one click away, not shown");
      // It opens moving (a hang fails here).
      await page.waitForFunction((t) => moorlab.lab.time() > t, s.t);
      await page.screenshot({ path: join(artifacts, `learn-desktop-${mode}.png`) });
      await page.setViewportSize({ width: 390, height: 844 });
      await frames(page);
      // The whole mooring fits the phone's width: both anchors are on the canvas.
      const fits = await page.evaluate(() => {
        const c = document.getElementById("scene");
        return [...Array(moorlab.lab.line_count()).keys()].every((i) => {
          const p = moorlab.lab.points(i);
          const [px] = moorlab.scene.pixel(p[p.length - 2], p[p.length - 1]);
          return px >= 0 && px <= c.width;
        });
      });
      assert.ok(fits, "both anchors are in view at 390 px");
      await page.screenshot({ path: join(artifacts, `learn-phone-${mode}.png`) });
      console.log(`${cfg.backend}: learn-mode screenshots in web/test-results/learn-desktop-${mode}.png and learn-phone-${mode}.png`);
      // Expert mode is remembered across a reload.
      await page.setViewportSize({ width: 1280, height: 800 });
      await page.click("#mode-expert");
      await page.reload();
      await page.waitForFunction(() => window.moorlab?.lab);
      assert.equal(await page.evaluate(() => moorlab.mode), "expert");
      assert.ok(await page.isVisible("#fields"));
      await page.click("#mode-learn");
    });

    test("a first-visit check: three interactions at most, no typing, and a line goes slack and the page says so", async () => {
      await open();
      // One interaction: the wave-height slider pushed to its end with the pointer.
      const box = await page.locator("#control-waves-height").boundingBox();
      await page.mouse.click(box.x + box.width - 2, box.y + box.height / 2);
      const caption = await page.waitForSelector(".caption[data-kind=slack]");
      const text = await caption.textContent();
      console.log(`${cfg.backend}: after 1 interaction, at t = ${(await page.evaluate(() => moorlab.lab.time())).toFixed(1)} s: "${text}"`);
      assert.match(text, /went slack/);
      assert.deepEqual(errors, []);
    });

    test("moving the wave-height control raises the peak tension within 5 s of the run (a second at 5× speed), without a restart", async () => {
      await open();
      await page.waitForFunction(() => moorlab.lab.time() > 12);
      // At 5× speed: a second of the page is more than half the wave's
      // period, so the first crest of the higher sea has come whatever the
      // phase it met the buoy at (at 1× it comes within half a period).
      // Where the machine cannot keep 5× (WebGPU's software adapter on a
      // loaded machine), the same 5 s of the run take longer: that is
      // measured and printed, not asserted.
      await page.selectOption("#speed", "5");
      const before = Math.max(...(await topTension()));
      const t0 = await page.evaluate(() => moorlab.lab.time());
      const wall = Date.now();
      await page.fill("#control-waves-height", "6");
      await page.waitForFunction((t0) => moorlab.lab.time() >= t0 + 5, t0);
      const seconds = (Date.now() - wall) / 1000;
      const after = Math.max(...(await topTension()));
      const t1 = await page.evaluate(() => moorlab.lab.time());
      console.log(`${cfg.backend}: wave height 1 → 6 m: peak top tension ${(before / 1e3).toFixed(1)} → ${(after / 1e3).toFixed(1)} kN in ${seconds.toFixed(1)} s of the page (t ${t0.toFixed(1)} → ${t1.toFixed(1)} s)`);
      assert.ok(t1 > t0, "the run went on: no restart");
      assert.ok(after > 1.1 * before, `peak ${before} → ${after} N`);
      assert.equal(await page.evaluate(() => moorlab.scenario.waves.height), 6);
      await page.selectOption("#speed", "1");
    });

    test("dragging the buoy displaces it, and let go it springs back", async () => {
      await open();
      await page.click("#play");
      await page.waitForFunction(() => !moorlab.playing);
      const [x0, z0] = await page.evaluate(() => moorlab.lab.pose());
      const [px, py] = await onScreen(x0, z0);
      const [qx, qy] = await onScreen(x0 + 12, z0);
      await page.mouse.move(px, py);
      await page.mouse.down();
      await page.mouse.move((px + qx) / 2, py, { steps: 3 });
      await page.mouse.move(qx, qy, { steps: 3 });
      await frames(page);
      await page.mouse.up();
      const [x1] = await page.evaluate(() => moorlab.lab.pose());
      // Held where it was let go — or where the west chain would be pulled straight.
      assert.ok(x1 > x0 + 4 && x1 < x0 + 12.5, `held at x = ${x1}, dragged to ${x0 + 12}`);
      assert.ok(await page.evaluate(() => moorlab.playing), "let go, it plays");
      await page.selectOption("#speed", "5");
      // It swings back: within 40 s of release it has come at least halfway home.
      await page.waitForFunction(([x0, x1]) => Math.abs(moorlab.lab.pose()[0] - x0) < 0.5 * Math.abs(x1 - x0) || moorlab.lab.time() > 40, [x0, x1]);
      const [x2] = await page.evaluate(() => moorlab.lab.pose());
      const t2 = await page.evaluate(() => moorlab.lab.time());
      console.log(`${cfg.backend}: buoy dragged from x = ${x0.toFixed(2)} to ${x1.toFixed(2)} m; ${t2.toFixed(1)} s after release at ${x2.toFixed(2)} m`);
      assert.ok(Math.abs(x2 - x0) < 0.5 * Math.abs(x1 - x0), "it came back towards its station");
      // The keyboard moves it too: three presses of → with the scene focused,
      // each a metre from where it was (the run, slowed to 0.1×, goes on
      // between them: each press is measured from just before it).
      await page.selectOption("#speed", "0.1");
      await page.focus("#scene");
      let moved = 0;
      for (let i = 0; i < 3; i++) {
        const [k0] = await page.evaluate(() => moorlab.lab.pose());
        await page.keyboard.press("ArrowRight");
        const [k1] = await page.evaluate(() => moorlab.lab.pose());
        moved += k1 - k0;
      }
      assert.ok(moved > 2.5 && moved < 3.5, `three presses moved it ${moved} m`);
      await page.selectOption("#speed", "1");
    });

    test("an anchor dragged along the seabed moves, and its line with it", async () => {
      await open();
      const p = await page.evaluate(() => moorlab.lab.points(1));
      const [ax, az] = [p[p.length - 2], p[p.length - 1]];
      const [px, py] = await onScreen(ax, az);
      const [qx] = await onScreen(ax + 8, az);
      await page.mouse.move(px, py);
      await page.mouse.down();
      await page.mouse.move(qx, py, { steps: 4 });
      await page.mouse.up();
      const moved = await page.evaluate(() => moorlab.scenario.lines[1].anchor[0]);
      assert.ok(Math.abs(moved - (ax + 8)) < 1, `anchor at ${moved}, dragged to ${ax + 8}`);
    });

    test("force arrows appear where the forces act, as long as the forces, labelled in kN", async () => {
      await open();
      await page.check("#show-weight");
      await page.check("#show-lines");
      await page.click("#play");
      await frames(page);
      const a = await page.evaluate(() => {
        moorlab.dirty = true;
        moorlab.drawArrows();
        const [gx, gz] = moorlab.lab.pose();
        const c = document.getElementById("scene");
        return { arrows: moorlab.arrows, g: moorlab.scene.pixel(gx, gz), side: Math.min(c.width, c.height) };
      });
      const weight = a.arrows.find((x) => x.kind === "weight");
      assert.ok(weight, JSON.stringify(a.arrows.map((x) => x.kind)));
      // At G, straight down, 20% of the canvas's smaller side (the scale the weight sets).
      assert.ok(Math.hypot(weight.from[0] - a.g[0], weight.from[1] - a.g[1]) < 0.5);
      assert.ok(Math.abs(weight.to[1] - weight.from[1] - 0.2 * a.side) < 0.5, JSON.stringify(weight));
      assert.match(weight.label, /^weight 392 kN$/);
      const fairleads = a.arrows.filter((x) => x.kind === "fairlead");
      assert.equal(fairleads.length, 2);
      // The arrow is drawn there: the middle of its shaft is the weight's ink
      // (#14212b) with the arrows on, and the scene's own colour without.
      const mid = [(weight.from[0] + weight.to[0]) / 2, (weight.from[1] + weight.to[1]) / 2];
      const at = async () => pixel(PNG.sync.read(await page.locator("#scene").screenshot()), mid[0], mid[1]);
      const on = await at();
      await page.uncheck("#show-weight");
      await page.uncheck("#show-lines");
      await page.evaluate(() => moorlab.drawArrows());
      const off = await at();
      assert.ok(on.every((v, i) => Math.abs(v - [20, 33, 43][i]) < 25), `shaft pixel ${on}`);
      assert.ok(off.some((v, i) => Math.abs(v - on[i]) > 20), `without arrows ${off}, with ${on}`);
    });

    test("axe-core finds no accessibility violation in either mode", async () => {
      await page?.close();
      // axe is injected as a script: this context alone bypasses the page's CSP.
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, bypassCSP: true });
      page = await context.newPage();
      page.setDefaultTimeout(HANG);
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
      await page.addScriptTag({ path: join(here, "..", "node_modules", "axe-core", "axe.min.js") });
      const audit = () => page.evaluate(async () => (await axe.run(document)).violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`));
      const learn = await audit();
      await page.click("#mode-expert");
      await page.waitForFunction(() => document.getElementById("fields").checkVisibility());
      const expert = await audit();
      console.log(`${cfg.backend}: axe-core ${await page.evaluate(() => axe.version)}: ${learn.length} violations in learn mode, ${expert.length} in expert mode`);
      assert.deepEqual(learn, []);
      assert.deepEqual(expert, []);
      await page.click("#mode-learn");
      await context.close();
      page = null;
    });

    test("#lesson=ID&embed shows just the lesson's scene and controls, sized to its frame", async () => {
      for (const viewport of [{ width: 640, height: 400 }, { width: 360, height: 560 }]) {
        await page?.close();
        page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
        page.setDefaultTimeout(HANG);
        page.on("pageerror", (e) => errors.push(e.message));
        await page.goto(base + "#lesson=storm&embed");
        await page.waitForFunction(() => window.moorlab?.lab && moorlab.stats.firstFrameMs != null);
        const s = await page.evaluate(() => {
          const shown = (sel) => document.querySelector(sel).checkVisibility();
          const scene = document.getElementById("scene").getBoundingClientRect();
          return {
            lesson: moorlab.lesson.id,
            mode: moorlab.mode,
            remembered: localStorage.getItem("moorlab.mode"),
            bar: shown(".bar"),
            plots: shown(".plots"),
            lessons: shown("#lessons"),
            sliders: document.querySelector("#sliders input[type=range]").checkVisibility(),
            scene: [scene.left, scene.top, scene.right, scene.bottom, scene.width * scene.height],
            overflow: [document.documentElement.scrollWidth - innerWidth, document.documentElement.scrollHeight - innerHeight],
          };
        });
        assert.equal(s.lesson, "storm");
        assert.equal(s.mode, "learn");
        assert.equal(s.remembered, null, "an embedded lesson does not set the visitor's mode");
        assert.deepEqual([s.bar, s.plots, s.lessons, s.sliders], [false, false, false, true], JSON.stringify(s));
        const [l, t, r, b, area] = s.scene;
        assert.ok(l >= 0 && t >= 0 && r <= viewport.width && b <= viewport.height, `the scene in the frame: ${s.scene}`);
        assert.ok(area >= 0.3 * viewport.width * viewport.height, `the scene fills much of the frame: ${s.scene}`);
        assert.ok(s.overflow.every((d) => d <= 1), `no page scroll: ${s.overflow}`);
        const t0 = await page.evaluate(() => moorlab.lab.time());
        await page.waitForFunction((t0) => moorlab.lab.time() > t0, t0);
      }
      assert.deepEqual(errors, []);
    });

    test("a lesson link opens that lesson in learn mode, and Reset all restores it", async () => {
      await page?.close();
      page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      page.setDefaultTimeout(HANG);
      await page.goto(base + "#lesson=storm");
      await page.waitForFunction(() => window.moorlab?.lab);
      assert.equal(await page.evaluate(() => moorlab.lesson.id), "storm");
      await page.fill("#control-current-speed", "-0.5");
      await page.waitForFunction(() => moorlab.scenario.current.speed === -0.5);
      await page.click("#reset-all");
      assert.equal(await page.evaluate(() => moorlab.scenario.current.speed), 1);
      assert.equal(await page.inputValue("#control-current-speed"), "1");
    });

    test("Floats tame snap loads: the bare chains snap; given floats, the run restarts on a lazy wave and a caption says the snaps stopped", async () => {
      await page?.close();
      page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      page.setDefaultTimeout(HANG);
      page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
      page.on("pageerror", (e) => errors.push(e.message));
      await page.goto(base + "#lesson=floats");
      await page.waitForFunction(() => window.moorlab?.lab);
      assert.equal(await page.inputValue("#control-float-lift"), "0");
      await page.selectOption("#speed", "5");
      const snap = await page.waitForSelector(".caption[data-kind=snap]");
      const said = await snap.textContent();
      const tSnap = await page.evaluate(() => moorlab.lab.time());
      // From here on, every snap caption is counted.
      await page.evaluate(() => {
        window.snapsAfter = 0;
        new MutationObserver((ms) => {
          for (const m of ms) for (const n of m.addedNodes) if (n.dataset?.kind === "snap") window.snapsAfter++;
        }).observe(document.getElementById("captions"), { childList: true });
      });
      await page.fill("#control-float-lift", "30000");
      await page.waitForFunction(() => moorlab.scenario.lines.every((l) => l.points.every((p) => p.volume > 0)));
      const calm = await page.waitForSelector(".caption[data-kind=calm]");
      // When the run told it (the page's clock may be a frame or more past it).
      const t = Number(await calm.getAttribute("data-t"));
      console.log(`${cfg.backend}: "${said}" at ${tSnap.toFixed(1)} s on bare chains; with 30 kN of floats, "${await calm.textContent()}" at ${t.toFixed(1)} s of the new run`);
      assert.match(await calm.textContent(), /no snap load for 40 s/);
      assert.equal(await page.evaluate(() => window.snapsAfter), 0);
      assert.ok(t >= 40 && t <= 40.2, `the calm told at ${t} s`);
      await page.selectOption("#speed", "1");
      assert.deepEqual(errors, []);
    });

    test("Plots: the whole run spans what has been computed, not the hour the lesson lasts", async () => {
      await open();
      assert.equal(await page.evaluate(() => moorlab.lab.duration()), 3600);
      await page.check("#whole-run");
      await page.selectOption("#speed", "max");
      await page.waitForFunction(() => moorlab.lab.time() > 90);
      await page.selectOption("#speed", "1");
      await page.evaluate(() => (moorlab.plotsStale = true));
      await plotted(page);
      const g = await page.evaluate(() => ({ t: moorlab.lab.time(), axis: moorlab.plotGeometry[1] }));
      assert.equal(g.axis.t0, 0);
      assert.ok(g.axis.t1 >= 90 && g.axis.t1 <= g.t + 1, `the axis ends at ${g.axis.t1} s, the run is at ${g.t} s`);
      await page.uncheck("#whole-run");
    });
  });

  // French: a browser set to French gets the page in French, every string
  // of every screen from the catalogue; the choice is remembered.
  describe(`French on ${cfg.backend}`, () => {
    let browser;
    let context;
    let page;
    const errors = [];
    before(async () => {
      browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: cfg.args });
      // axe is injected as a script: this context alone bypasses the page's CSP.
      context = await browser.newContext({ viewport: { width: 1280, height: 800 }, locale: "fr-FR", bypassCSP: true });
      page = await context.newPage();
      page.setDefaultTimeout(HANG);
      page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
      page.on("pageerror", (e) => errors.push(e.message));
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
      await page.addScriptTag({ path: join(here, "..", "node_modules", "axe-core", "axe.min.js") });
    });
    after(async () => browser?.close());
    const audit = () => page.evaluate(async () => (await axe.run(document)).violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`));
    const text = (id) => page.evaluate((id) => document.getElementById(id).textContent, id);

    test("every screen is in French, with no string missing from the catalogue, and axe-core finds nothing", async () => {
      assert.equal(await page.evaluate(() => document.documentElement.lang), "fr");
      assert.equal(await text("mode-learn"), "Apprendre");
      assert.match(await text("lesson-text"), /Une chaîne pend en courbe/);
      assert.match(await page.evaluate(() => document.title), /la dynamique des ancrages/);
      const violations = { learn: await audit() };
      for (const id of ["snap", "break", "storm", "sag", "floats"]) {
        await page.click(`#lesson-${id}`);
        await page.waitForFunction(() => moorlab.lab.time() > 0.5);
      }
      for (const id of ["show-lines", "show-weight", "show-drag", "show-wave"]) await page.check(`#${id}`);
      await frames(page);
      // Challenge: the lightest design fails, and says so in French.
      await page.click("#mode-challenge");
      await page.evaluate(() => {
        for (const i of document.querySelectorAll("#design-sliders input")) {
          i.value = i.min;
          i.dispatchEvent(new Event("input"));
        }
      });
      await page.waitForFunction(() => moorlab.design[0] === 40 && moorlab.designOk);
      await page.click("#storm-run");
      await page.waitForFunction(() => /pass|fail/.test(document.getElementById("verdict").className));
      const verdict = await page.evaluate(() => document.getElementById("verdict").innerText);
      assert.match(verdict, /Pas cette fois/);
      assert.match(verdict, /À \d+,\d s, la chaîne (est|ouest) a rompu/);
      violations.challenge = await audit();
      // Expert: the forms, a bad value's message, a static curve.
      await page.click("#mode-expert");
      await page.waitForFunction(() => document.getElementById("fields").checkVisibility());
      await page.fill("#f-waves-height", "-1");
      await page.waitForFunction(() => /doit être > 0 m/.test(document.querySelector("#f-waves-height")?.closest(".field")?.textContent ?? ""));
      await page.fill("#f-waves-height", "3");
      await page.click("#curve-restoring");
      await page.waitForFunction(() => /résolutions statiques/.test(document.getElementById("curve-state").textContent));
      await plotted(page);
      violations.expert = await audit();
      const misses = await page.evaluate(() => [...moorlab.misses]);
      console.log(`${cfg.backend}: French: ${misses.length} strings missing from the catalogue; axe-core: ${Object.entries(violations).map(([k, v]) => `${v.length} violations in ${k}`).join(", ")}`);
      assert.deepEqual(misses, []);
      assert.deepEqual(violations, { learn: [], challenge: [], expert: [] });
      await page.screenshot({ path: join(artifacts, `french-expert-${mode}.png`) });
      assert.deepEqual(errors, []);
    });

    test("the language switch is remembered over the browser's language", async () => {
      await page.selectOption("#language", "en");
      assert.equal(await text("mode-learn"), "Learn");
      assert.equal(await page.evaluate(() => document.documentElement.lang), "en");
      await page.reload();
      await page.waitForFunction(() => window.moorlab?.lab);
      assert.equal(await text("mode-learn"), "Learn");
      await page.selectOption("#language", "fr");
      assert.equal(await text("mode-learn"), "Apprendre");
    });
  });

  // Challenge mode: a storm, a goal, three sliders, a verdict and a score.
  describe(`challenge on ${cfg.backend}`, () => {
    let browser;
    let page;
    const errors = [];
    before(async () => {
      browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: cfg.args });
    });
    after(async () => browser?.close());
    const open = async (hash, viewport = { width: 1280, height: 800 }) => {
      await page?.close();
      page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
      page.setDefaultTimeout(HANG);
      page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
      page.on("pageerror", (e) => errors.push(e.message));
      await page.goto(base + hash);
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
    };
    /** Runs the storm; the verdict as shown, and the run's own figures. */
    const storm = async () => {
      await page.click("#storm-run");
      await page.waitForFunction(() => /pass|fail/.test(document.getElementById("verdict").className));
      return page.evaluate(() => ({
        passed: document.getElementById("verdict").classList.contains("pass"),
        text: document.getElementById("verdict").innerText,
        verdict: moorlab.lab.verdict(moorlab.challenge.id),
        summary: moorlab.lab.summary(),
        t: moorlab.lab.time(),
        duration: moorlab.lab.duration(),
      }));
    };

    test("a design link opens it at rest; the storm's verdict names what broke and when, from the run's own figures", async () => {
      await open("#challenge=storm&design=40,16,60");
      const s = await page.evaluate(() => ({
        mode: moorlab.mode,
        t: moorlab.lab.time(),
        playing: moorlab.playing,
        sliders: [...document.querySelectorAll("#design-sliders input[type=range]")].map((i) => Number(i.value)),
        mass: document.getElementById("design-mass").textContent,
        lesson: document.getElementById("learn").checkVisibility(),
        form: document.getElementById("fields").checkVisibility(),
      }));
      assert.equal(s.mode, "challenge");
      assert.deepEqual([s.t, s.playing], [0, false], "the calm before the storm");
      assert.deepEqual(s.sliders, [40, 16, 60]);
      assert.equal(s.mass, "Your mooring: 0.41 t of chain.");
      assert.deepEqual([s.lesson, s.form], [false, false]);
      await page.screenshot({ path: join(artifacts, `challenge-desktop-${mode}.png`) });
      const r = await storm();
      assert.equal(r.passed, false);
      assert.equal(r.t, r.duration, "the storm runs to its end");
      const broke = r.summary.lines.find((l) => l.broke);
      assert.ok(broke, "a chain broke in the run");
      const named = r.verdict.failures.find((f) => f.kind === "broke");
      assert.equal(named.time, broke.broke.time);
      assert.equal(named.line, broke.name);
      assert.match(r.text, new RegExp(`At ${broke.broke.time.toFixed(1)} s the ${broke.name} broke`));
      assert.equal(r.verdict.max_offset, r.summary.max_offset);
      assert.match(r.text, /more than 8 m from its station/);
      await page.screenshot({ path: join(artifacts, `challenge-verdict-${mode}.png`) });
      await page.setViewportSize({ width: 390, height: 844 });
      await frames(page);
      await page.screenshot({ path: join(artifacts, `challenge-phone-${mode}.png`), fullPage: true });
      console.log(`${cfg.backend}: challenge screenshots in web/test-results/challenge-{desktop,verdict,phone}-${mode}.png; verdict: ${r.verdict.text.join(" ")}`);
      assert.deepEqual(errors, []);
    });

    test("the starting design passes; its score is kept as the best, and a slider shows the new design at rest", async () => {
      await open("#challenge=storm");
      const r = await storm();
      assert.equal(r.passed, true, r.text);
      assert.match(r.text, /Score: 16\.17 t/);
      const best = await page.evaluate(() => JSON.parse(localStorage.getItem("moorlab.challenge.storm")));
      assert.deepEqual(best.design, [70, 76, 120]);
      await page.fill("#design-chain-size", "30");
      await page.waitForFunction(() => moorlab.design[1] === 30 && moorlab.lab.time() === 0);
      const after = await page.evaluate(() => ({ mass: document.getElementById("design-mass").textContent, best: document.getElementById("design-best").textContent, verdict: document.getElementById("verdict").textContent, link: moorlab.designLink() }));
      assert.equal(after.mass, "Your mooring: 2.52 t of chain.");
      assert.equal(after.best, "Best on this device: 16.17 t.");
      assert.equal(after.verdict, "", "an old verdict does not stay on a new design");
      assert.match(after.link, /#challenge=storm&design=70,30,120$/);
      assert.deepEqual(errors, []);
    });

    test("a link with a design outside the controls says which and opens the starting design", async () => {
      await open("#challenge=storm&design=70,200,120");
      const s = await page.evaluate(() => ({ message: document.getElementById("message").textContent, design: moorlab.design }));
      assert.match(s.message, /Chain size = 200: must be from 16 to 76 mm/);
      assert.deepEqual(s.design, [70, 76, 120]);
    });

    test("axe-core finds no accessibility violation on the challenge screen, before and after a verdict", async () => {
      await page?.close();
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, bypassCSP: true });
      page = await context.newPage();
      page.setDefaultTimeout(HANG);
      await page.goto(base + "#challenge=storm&design=40,16,60");
      await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
      await page.addScriptTag({ path: join(here, "..", "node_modules", "axe-core", "axe.min.js") });
      const audit = () => page.evaluate(async () => (await axe.run(document)).violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`));
      const before = await audit();
      await storm();
      const after = await audit();
      console.log(`${cfg.backend}: axe-core: ${before.length} violations on the challenge screen, ${after.length} with its verdict`);
      assert.deepEqual(before, []);
      assert.deepEqual(after, []);
      await context.close();
      page = null;
    });
  });
}

// Soak: minutes of play at full speed with resets, edits (good and bad),
// preset changes, pauses and steps, on WebGL2. No console error, no stuck
// or non-finite state, and memory bounded: after garbage collection the JS
// heap ends within 16 MiB of, and the wasm memory within 32 MiB of, what
// they were after the first minute. MOORLAB_SOAK_SECONDS sets the length
// (scripts/test.sh: 600).
const SOAK_SECONDS = Number(process.env.MOORLAB_SOAK_SECONDS ?? 60);
describe("soak", () => {
  test(`${SOAK_SECONDS} s of hard play keeps the page sound and its memory bounded`, { timeout: SOAK_SECONDS * 1000 + HANG }, async () => {
    const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: MODES.webgl.args });
    try {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      page.setDefaultTimeout(HANG);
      const errors = [];
      page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
      page.on("pageerror", (e) => errors.push(e.message));
      // The soak plays the expert page: presets, edits, applies.
      await page.addInitScript(() => localStorage.getItem("moorlab.mode") || localStorage.setItem("moorlab.mode", "expert"));
      await page.goto(base);
      await page.waitForFunction(() => window.moorlab?.lab);
      const cdp = await page.context().newCDPSession(page);
      const memory = async () => {
        await cdp.send("HeapProfiler.collectGarbage");
        const { usedSize } = await cdp.send("Runtime.getHeapUsage");
        return { js: usedSize, wasm: await page.evaluate(() => window.wasmBindings.memory_bytes()) };
      };
      await page.selectOption("#speed", "max");
      const presets = await page.evaluate(() => [...document.querySelectorAll("#preset option:not([disabled])")].map((o) => o.value));
      const fields = ["#f-environment-depth", "#f-waves-height", "#f-buoy-mass", "#f-solver-duration"];
      const values = ["50", "abc", "-1", "1e999", "", "45", "2", "NaN"];
      let seed = 12345;
      const random = (n) => ((seed = (seed * 1103515245 + 12345) % 2147483648) % n);
      const start = Date.now();
      let baseline = null;
      let actions = 0;
      let runs = 0;
      const peak = { js: 0, wasm: 0 };
      while (Date.now() - start < SOAK_SECONDS * 1000) {
        const what = random(10);
        if (what < 2) {
          await page.selectOption("#preset", presets[random(presets.length)]);
          runs++;
        } else if (what < 3) {
          await page.click("#reset");
          runs++;
        } else if (what < 6) {
          const id = fields[random(fields.length)];
          // Only the fields shown: a preset hides what does not matter to it.
          if (await page.locator(id).isVisible()) {
            await page.fill(id, values[random(values.length)]);
            if (await page.evaluate(() => moorlab.draftOk)) {
              await page.click("#apply");
              runs++;
            }
          }
        } else if (what < 7) {
          await page.click("#step");
        } else {
          await page.evaluate(() => { moorlab.playing = true; moorlab.viewIndex = null; moorlab.updatePlay(); });
        }
        actions++;
        await page.waitForTimeout(200 + random(800));
        const state = await page.evaluate(() => ({ t: moorlab.lab.time(), shown: ["status", "clock", "readout", "summary", "scalelabel", "legendmax"].map((id) => document.getElementById(id)?.textContent ?? "").join(" ") }));
        assert.ok(Number.isFinite(state.t), `time is ${state.t}`);
        assert.ok(!/NaN|Infinity/.test(state.shown), `no NaN or Infinity on screen: ${state.shown.slice(0, 200)}`);
        if (baseline == null && Date.now() - start > Math.min(60, SOAK_SECONDS / 3) * 1000) baseline = await memory();
        if (actions % 50 === 0) {
          const m = await memory();
          peak.js = Math.max(peak.js, m.js);
          peak.wasm = Math.max(peak.wasm, m.wasm);
        }
      }
      const end = await memory();
      const mib = (b) => (b / 1048576).toFixed(1);
      console.log(`soak: ${((Date.now() - start) / 1000).toFixed(0)} s, ${actions} actions, ${runs} new runs; JS heap ${mib(baseline.js)} → ${mib(end.js)} MiB (peak ${mib(Math.max(peak.js, end.js))}), wasm memory ${mib(baseline.wasm)} → ${mib(end.wasm)} MiB`);
      assert.deepEqual(errors, []);
      assert.ok(end.js <= baseline.js + 16 * 1048576, `JS heap grew from ${mib(baseline.js)} to ${mib(end.js)} MiB`);
      assert.ok(end.wasm <= baseline.wasm + 32 * 1048576, `wasm memory grew from ${mib(baseline.wasm)} to ${mib(end.wasm)} MiB`);
    } finally {
      await browser.close();
    }
  });
});
