// The page as the README's run command serves it: ./scripts/serve.sh (Trunk's
// development server), not the dist/ that page.test.mjs serves itself. Whatever
// that server adds to the page must pass the page's Content-Security-Policy:
// zero console errors.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { mkdtemp, rm } from "node:fs/promises";
import { createServer } from "node:net";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";

const root = join(fileURLToPath(new URL(".", import.meta.url)), "..", "..");
// Waits end on events; one that lasts this long has hung.
const HANG = 5 * 60 * 1000;
const ARGS = ["--no-sandbox", "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update", "--disable-sync", "--disable-gpu"];

/** A loopback port nobody listens on now. */
async function freePort() {
  const probe = createServer();
  await new Promise((r) => probe.listen(0, "127.0.0.1", r));
  const { port } = probe.address();
  await new Promise((r) => probe.close(r));
  return port;
}

let server;
let log = "";
let base;
let dist;
before(async () => {
  // The test command starts the server once (its build is the page every
  // browser test uses) and says where; run alone, this test starts its own.
  if (process.env.MOORLAB_SERVED_URL) {
    base = process.env.MOORLAB_SERVED_URL;
    return;
  }
  const port = await freePort();
  // Its own output folder, so that dist/ (the other tests') is left alone.
  dist = await mkdtemp(join(tmpdir(), "moorlab-serve-"));
  server = spawn("./scripts/serve.sh", ["--port", String(port), "--dist", dist], { cwd: root, detached: true, stdio: ["ignore", "pipe", "pipe"] });
  server.stdout.on("data", (d) => (log += d));
  server.stderr.on("data", (d) => (log += d));
  base = `http://127.0.0.1:${port}/`;
  // The first build compiles the page: minutes on a fresh machine.
  const deadline = Date.now() + 15 * 60 * 1000;
  for (;;) {
    if (server.exitCode !== null) throw new Error(`serve.sh exited (${server.exitCode}):\n${log.slice(-3000)}`);
    try {
      const res = await fetch(base);
      if (res.ok && /moorlab/i.test(await res.text())) break;
    } catch {}
    if (Date.now() > deadline) throw new Error(`serve.sh did not answer in 15 min:\n${log.slice(-3000)}`);
    await new Promise((r) => setTimeout(r, 2000));
  }
}, { timeout: 16 * 60 * 1000 });
after(async () => {
  if (server && server.exitCode === null) process.kill(-server.pid, "SIGTERM");
  if (dist) await rm(dist, { recursive: true, force: true });
});

test("the page served by scripts/serve.sh opens moving with zero console errors", { timeout: 2 * HANG }, async () => {
  const browser = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ARGS });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    page.setDefaultTimeout(HANG);
    const errors = [];
    page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(base);
    await page.waitForFunction(() => window.moorlab?.lab && window.moorlab.stats.firstFrameMs != null);
    // The simulation runs (a hang fails here).
    const t0 = await page.evaluate(() => moorlab.lab.time());
    await page.waitForFunction((t0) => moorlab.lab.time() > t0, t0);
    const inline = await page.$$eval("script:not([src])", (s) => s.length);
    assert.equal(inline, 1, "one inline script: the build's own loader, allowed by hash");
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
  }
});
