// Browser tests of `mocapkf browse`: indexes a copy of tests/data, writes the site and drives the
// system Chromium (headless, through puppeteer-core) over it, from file:// and from a local
// HTTP server. Usage: node browse.test.js MOCAPKF_BINARY TEST_DATA_DIR
"use strict";
const assert = require("node:assert/strict");
const { execFileSync, spawn, spawnSync } = require("node:child_process");
const fs = require("node:fs");
const net = require("node:net");
const os = require("node:os");
const path = require("node:path");
const { launch } = require("./chromium");

const [binary, dataDir] = process.argv.slice(2);
if (!binary || !dataDir) {
  console.error("usage: node browse.test.js MOCAPKF_BINARY TEST_DATA_DIR");
  process.exit(2);
}
const work = fs.mkdtempSync(path.join(os.tmpdir(), "mocapkf-browse-"));
const library = path.join(work, "library");
const db = path.join(work, "index.sqlite");
const children = [];

function mocapkf(args, okCodes = [0]) {
  const r = spawnSync(binary, args, { encoding: "utf8" });
  if (!okCodes.includes(r.status)) throw new Error(`mocapkf ${args.join(" ")} exited ${r.status}: ${r.stderr}`);
  return r.stdout;
}
const json = (args) => JSON.parse(mocapkf([...args, "--json"]));

async function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, "127.0.0.1", () => { const { port } = s.address(); s.close(() => resolve(port)); });
    s.on("error", reject);
  });
}

async function waitForServer(url) {
  for (let i = 0; i < 100; i++) {
    try { const r = await fetch(url); if (r.ok) return; } catch (e) { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  throw new Error(`no HTTP server at ${url}`);
}

// Opens `url` and records every console error, uncaught exception and failed request.
async function visit(browser, url, errors) {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(`${url}: console: ${m.text()}`); });
  page.on("pageerror", (e) => errors.push(`${url}: ${e.message}`));
  page.on("requestfailed", (r) => errors.push(`${url}: request failed: ${r.url()}`));
  await page.goto(url, { waitUntil: "load" });
  return page;
}

const tests = [];
const test = (name, fn) => tests.push({ name, fn });

let browser, site, siteDefault, siteMoved, siteLight, siteBare, clips, summary, clipDetail, siteBytes;
const fileUrl = (dir, rel) => "file://" + path.join(dir, rel);

test("library page lists every indexed clip; per-type counts match query --summary", async () => {
  const errors = [];
  const page = await visit(browser, fileUrl(site, "index.html"), errors);
  const shown = await page.evaluate(() => window.MKF_VIEW.shown());
  assert.deepEqual([...shown].sort(), clips.map((c) => c.path).sort());
  const count = await page.$eval("#count", (e) => e.textContent);
  assert.equal(count, `${clips.length} of ${clips.length} clips`);
  const options = await page.$$eval("#type option[data-count]", (os) => os.map((o) => [o.value, Number(o.dataset.count)]));
  const expected = {};
  for (const row of summary.by_type) expected[row.motion_type] = row.clips;  // equal for every method of a type
  assert.deepEqual(Object.fromEntries(options), expected);
  // The virtual list renders only what is in view, and the rest on scroll.
  const lastPath = await page.evaluate(() => {
    const v = document.getElementById("viewport");
    v.scrollTop = v.scrollHeight;
    v.dispatchEvent(new Event("scroll"));
    return new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => {
      const rows = document.querySelectorAll("#rows a.row");
      r(rows[rows.length - 1].dataset.slug);
    })));
  });
  assert.ok(lastPath.length > 0);
  const chartPanels = await page.$$eval("#chart .panel", (ps) => ps.length);
  assert.equal(chartPanels, Object.keys(expected).length);
  // Each panel is headed by its type and clip count, as `query --summary` counts them ("1 clip").
  const headings = await page.$$eval("#chart .panel h4", (hs) => hs.map((h) => h.textContent));
  assert.deepEqual(headings.sort(), Object.entries(expected).map(([t, n]) => `${t} · ${n} clip${n === 1 ? "" : "s"}`).sort());
  // The footer: the bytes browse --json reported, per clip and by part.
  const [footerBytes, footerText] = await page.$eval("#site-bytes", (e) => [Number(e.dataset.bytes), e.textContent]);
  assert.equal(footerBytes, siteBytes.bytes);
  const kb = (n) => (n / 1000).toFixed(1) + " KB";
  assert.ok(footerText.includes(`${kb(siteBytes.bytes / clips.length)} per clip`), footerText);
  assert.ok(footerText.includes(`playback ${kb(siteBytes.parts.play / clips.length)}`), footerText);
  assert.equal(siteBytes.bytes_per_clip, Math.floor(siteBytes.bytes / clips.length));
  const failures = await page.$$eval("#failures .failure", (fs) => fs.length);
  assert.equal(failures, json(["query", "--failures", "--db", db]).length);
  assert.deepEqual(errors, []);
  await page.close();
});

test("type filter shows only that type; description search finds what query --search finds", async () => {
  const errors = [];
  const page = await visit(browser, fileUrl(site, "index.html"), errors);
  const type = summary.by_type.map((r) => r.motion_type).find((t) => t !== "unknown");
  await page.select("#type", type);
  const types = await page.$$eval("#rows a.row", (rs) => rs.map((r) => r.dataset.type));
  assert.ok(types.length > 0);
  assert.ok(types.every((t) => t === type), `rows of other types under ${type}: ${types}`);
  const shownOfType = await page.evaluate(() => window.MKF_VIEW.shown());
  assert.deepEqual(shownOfType.sort(), clips.filter((c) => c.motion_type === type).map((c) => c.path).sort());
  await page.select("#type", "");
  for (const query of ["walk", "jump*", "01_01", "kick normal"]) {
    await page.$eval("#search", (e) => { e.value = ""; });
    await page.type("#search", query);
    await new Promise((r) => setTimeout(r, 250));
    const shown = await page.evaluate(() => window.MKF_VIEW.shown());
    const expected = json(["query", "--search", query, "--db", db]).map((c) => c.path);
    assert.deepEqual([...shown].sort(), expected.sort(), `search '${query}'`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

// The key-pose strips, drawn by clip.js on canvases from the page's packed poses: exactly K
// figures per method, labelled with the file frame and time of each key frame; one camera (the
// player's); each figure on the floor line; a strip wider than the page draws only the figures
// in view, and the last ones when scrolled to the end.
async function checkStrips(page) {
  const strips = await page.$$eval(".strip", (ss) => ss.map((s) => ({
    method: s.dataset.method, k: Number(s.dataset.k), figures: Number(s.dataset.figures), labels: s.dataset.labels.split("|") })));
  assert.equal(strips.length, clipDetail.methods.length);
  const fps = clipDetail.fps;
  for (const { method, k, figures, labels } of strips) {
    const m = clipDetail.methods.find((x) => x.method === method);
    assert.equal(k, m.k, method);
    assert.equal(figures, m.k, `${method}: ${figures} stick figures, K = ${m.k}`);
    assert.deepEqual(labels, m.keyframes_in_file.map((f) => `${f} · ${(f / fps).toFixed(2)} s`), method);
  }
  const camera = await page.evaluate(() => window.MKF_POSES.camera);
  const playerCamera = await page.$eval("#player", (p) => [Number(p.dataset.camAx), Number(p.dataset.camAz)]);
  assert.deepEqual(camera.map((v) => v.toFixed(4)), playerCamera.map((v) => v.toFixed(4)), "one camera");
  // Floor line and figure: under the first figure, the canvas row of the floor is grey (#ccc)
  // and the cell above it holds the figure (opaque pixels that are not the floor's).
  const pixels = await page.$eval(".strip canvas", (c) => {
    const ctx = c.getContext("2d"), dpr = c.width / c.clientWidth;
    const floor = ctx.getImageData(Math.round(18 * dpr), Math.round(96 * dpr), 1, 1).data;
    const cell = ctx.getImageData(Math.round(10 * dpr), 0, Math.round(96 * dpr), Math.round(90 * dpr)).data;
    let coloured = 0;
    for (let i = 0; i < cell.length; i += 4) if (cell[i + 3] > 200 && cell[i] !== 204) coloured++;
    return { floor: Array.from(floor), coloured };
  });
  // #ccc, half covered (a 1 px line on a pixel edge): the colour within rounding, some alpha.
  assert.ok(pixels.floor.slice(0, 3).every((v) => Math.abs(v - 204) <= 2) && pixels.floor[3] > 0,
            `floor line under the first figure: ${pixels.floor}`);
  assert.ok(pixels.coloured > 20, `the first figure is drawn (${pixels.coloured} coloured pixels)`);
  const longest = strips.reduce((a, b) => (b.figures > a.figures ? b : a));
  const drawn = await page.evaluate((method) => new Promise((resolve) => {
    const strip = document.querySelector(`.strip[data-method="${method}"]`), view = strip.querySelector(".strip-view");
    const before = strip.dataset.drawn;
    view.scrollLeft = view.scrollWidth;
    view.dispatchEvent(new Event("scroll"));
    requestAnimationFrame(() => requestAnimationFrame(() => resolve([before, strip.dataset.drawn, view.scrollWidth > view.clientWidth])));
  }), longest.method);
  const [lo0, hi0] = drawn[0].split("-").map(Number), [, hi1] = drawn[1].split("-").map(Number);
  assert.equal(lo0, 0, "the strip starts at its first figure");
  assert.equal(hi1, longest.figures - 1, "scrolled to the end, the last figure is drawn");
  if (drawn[2]) assert.ok(hi0 < longest.figures - 1, `only the figures in view are drawn (${drawn[0]} of ${longest.figures})`);
}

async function checkClipPage(base, errors, expectPlayer) {
  const page = await visit(browser, base + "/clips/" + clipDetail.slug + ".html", errors);
  await checkStrips(page);
  // The feature curve, drawn on its canvas from the page's MKF_CURVE: candidates, and ink of the
  // curve's colour (#1f77b4) inside the plot.
  const [candidates, curveInk] = await page.$eval("canvas#curve", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let ink = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 31) < 40 && Math.abs(d[i + 1] - 119) < 40 && d[i + 2] > 140) ++ink;
    return [Number(c.dataset.candidates), ink];
  });
  assert.ok(candidates > 0, "curve with candidates");
  assert.ok(curveInk > 100, `the curve is drawn (${curveInk} pixels of its colour)`);
  assert.equal((await page.$("#stage")) !== null, expectPlayer);
  assert.equal((await page.$("#no-playback")) !== null, !expectPlayer);
  return page;
}

test("clip page: K stick figures per method strip; player advances on play and scrub", async () => {
  const errors = [];
  const page = await checkClipPage("file://" + site, errors, true);
  await page.waitForSelector("#player[data-ready=true]");
  // The page's decoder reads the bits site_test encodes by hand (site::pack_positions).
  assert.deepEqual(await page.evaluate(() => [Array.from(window.MKF_UNPACK("wyw=", 3, 1)),
                                              Array.from(window.MKF_UNPACK("ww==", 1, 1, new Int16Array([7])))]),
                   [[3, 5, 4], [10]]);
  const frameOf = () => page.$eval("#frame", (e) => [Number(e.dataset.frame), e.textContent]);
  const pixels = () => page.$eval("#stage", (c) => c.toDataURL());
  const [f0] = await frameOf();
  const p0 = await pixels();
  await page.click("#play");
  await new Promise((r) => setTimeout(r, 700));
  await page.click("#play");  // pause
  const [f1, text1] = await frameOf();
  assert.notEqual(f1, f0, "frame counter advanced on play");
  assert.match(text1, /^frame \d+/);
  assert.notEqual(await pixels(), p0, "canvas changed on play");
  const p1 = await pixels();
  await page.$eval("#scrub", (s) => { s.value = String(Math.floor(Number(s.max) / 2)); s.dispatchEvent(new Event("input")); });
  const [f2] = await frameOf();
  assert.notEqual(f2, f1, "frame counter moved on scrub");
  assert.notEqual(await pixels(), p1, "canvas changed on scrub");
  assert.match(await page.$eval("#error", (e) => e.textContent), /error \d+\.\d+ %/);
  // The curves switch: the method's own interpolation as indexed, or the other curve at the same keys.
  const method = await page.$eval("#method", (s) => s.value);
  const own = clipDetail.methods.find((m) => m.method === method).params.interp || "linear";
  const choices = await page.$$eval("#interp option", (os) => os.map((o) => [o.value, o.textContent]));
  assert.deepEqual(choices, [["own", `${own} (as indexed)`], ["other", own === "cubic" ? "linear" : "cubic"]]);
  const ownError = await page.$eval("#error", (e) => e.textContent), p2 = await pixels();
  await page.select("#interp", "other");
  assert.notEqual(await page.$eval("#error", (e) => e.textContent), ownError, "the other curve's error at this frame");
  assert.notEqual(await pixels(), p2, "the other curve is drawn");
  await page.select("#interp", "own");
  assert.equal(await page.$eval("#error", (e) => e.textContent), ownError);
  assert.deepEqual(errors, []);
  await page.close();
});

// Plays, scrubs and returns the page (the frame counter and the canvas change).
async function checkPlays(page) {
  await page.waitForSelector("#player[data-ready=true]");
  const frameOf = () => page.$eval("#frame", (e) => Number(e.dataset.frame));
  const pixels = () => page.$eval("#stage", (c) => c.toDataURL());
  const f0 = await frameOf(), p0 = await pixels();
  await page.click("#play");
  await new Promise((r) => setTimeout(r, 700));
  await page.click("#play");  // pause
  assert.notEqual(await frameOf(), f0, "frame counter advanced on play");
  assert.notEqual(await pixels(), p0, "canvas changed on play");
  const f1 = await frameOf();
  await page.$eval("#scrub", (s) => { s.value = String(Math.floor(Number(s.max) / 2)); s.dispatchEvent(new Event("input")); });
  assert.notEqual(await frameOf(), f1, "frame counter moved on scrub");
}

test("the default player: budget alone, with the curves switch; plays; no console error", async () => {
  const errors = [];
  const page = await checkClipPage("file://" + siteDefault, errors, true);
  await checkPlays(page);
  assert.deepEqual(await page.$$eval("#method option", (os) => os.map((o) => o.value)), ["budget"]);
  const own = clipDetail.methods.find((m) => m.method === "budget").params.interp || "linear";
  assert.deepEqual(await page.$$eval("#interp option", (os) => os.map((o) => [o.value, o.textContent])),
                   [["own", `${own} (as indexed)`], ["other", own === "cubic" ? "linear" : "cubic"]]);
  const pixels = () => page.$eval("#stage", (c) => c.toDataURL());
  const ownError = await page.$eval("#error", (e) => e.textContent), p0 = await pixels();
  assert.match(ownError, /error \d+\.\d+ %/);
  await page.select("#interp", "other");
  assert.notEqual(await page.$eval("#error", (e) => e.textContent), ownError, "the other curve's error at this frame");
  assert.notEqual(await pixels(), p0, "the other curve is drawn");
  await page.select("#interp", "own");
  assert.equal(await page.$eval("#error", (e) => e.textContent), ownError);
  // Between two samples the figures are drawn at linearly interpolated positions; the counter
  // and the error stay the earlier sample's.
  const at = (t) => page.evaluate((t) => {
    window.MKF_PLAYER.seek(t);
    return [document.getElementById("stage").toDataURL(), document.getElementById("frame").dataset.frame,
            document.getElementById("error").textContent];
  }, t);
  const [p5, f5, e5] = await at(5), [p6] = await at(6), [p55, f55, e55] = await at(5.5);
  assert.equal(f55, f5);
  assert.equal(e55, e5);
  assert.notEqual(p55, p5, "half way to the next sample the figures have moved");
  assert.notEqual(p55, p6, "but not all the way");
  assert.match(await page.$eval("#player-scope", (e) => e.textContent),
               /carries the rebuilds of budget only \(--player-methods all carries every method\)/);
  assert.equal(await page.$$eval(".strip", (ss) => ss.length), clipDetail.methods.length);
  assert.deepEqual(errors, []);
  await page.close();
});

test("a light player (--player-methods budget --player-curves own): one method, no curves switch, plays", async () => {
  const errors = [];
  const page = await checkClipPage("file://" + siteLight, errors, true);
  await checkPlays(page);
  assert.deepEqual(await page.$$eval("#method option", (os) => os.map((o) => o.value)), ["budget"]);
  assert.equal(await page.$("#interp"), null, "no curves switch");
  assert.match(await page.$eval("#error", (e) => e.textContent), /error \d+\.\d+ %/);
  assert.match(await page.$eval("#player-scope", (e) => e.textContent), /carries the rebuilds of budget only/);
  // The strips and the methods table still show every method.
  assert.equal(await page.$$eval(".strip", (ss) => ss.length), clipDetail.methods.length);
  assert.deepEqual(errors, []);
  await page.close();
});

test("a bare player (--player-methods none): the original alone, no method menu, plays", async () => {
  const errors = [];
  const page = await checkClipPage("file://" + siteBare, errors, true);
  await checkPlays(page);
  assert.equal(await page.$("#method"), null);
  assert.equal(await page.$("#interp"), null);
  assert.equal(await page.$eval("#error", (e) => e.textContent), "");
  assert.match(await page.$eval("#player-scope", (e) => e.textContent), /original motion only/);
  assert.deepEqual(errors, []);
  await page.close();
});

test("two clips of one trial differ by their file; the summary keeps the method order; 1400 px needs no sideways scroll", async () => {
  const errors = [];
  const page = await visit(browser, fileUrl(site, "index.html"), errors);
  await page.setViewport({ width: 1400, height: 900 });
  // 01_01 is both an AMC and a BVH in tests/data: the file column tells them apart.
  await page.type("#search", "01_01");
  await new Promise((r) => setTimeout(r, 250));
  const files = await page.$$eval("#rows a.row", (rs) => rs.map((r) => [r.dataset.trial, r.querySelector(".f").textContent]));
  const expected = clips.filter((c) => c.trial === "01_01").map((c) => ["01_01", c.path]);
  assert.ok(expected.length >= 2, "tests/data holds 01_01 twice");
  assert.deepEqual(files.filter(([t]) => t === "01_01").sort(), expected.sort());
  // Within each motion type the table lists methods in the order of the panels' legend (the CLI's).
  const legend = await page.evaluate(() => window.MKF_LIBRARY.methods.map((m) => m.name));
  const rows = await page.$$eval("#summary tbody tr", (rs) => rs.map((r) => [r.dataset.type, r.dataset.method]));
  const byType = {};
  for (const [type, method] of rows) (byType[type] = byType[type] || []).push(method);
  for (const [type, methods] of Object.entries(byType))
    assert.deepEqual(methods, legend.filter((m) => methods.includes(m)), `method order under ${type}`);
  const cliOrder = summary.all_types.map((r) => r.method);
  assert.deepEqual(byType.all, cliOrder, "the overall rows as query --summary lists them");
  // Nothing wider than the window at 1400 px, the clip list included.
  const overflow = await page.evaluate(() => {
    const list = document.getElementById("list");
    return [document.documentElement.scrollWidth, list.scrollWidth - list.clientWidth];
  });
  assert.ok(overflow[0] <= 1400, `library page is ${overflow[0]} px wide at 1400`);
  assert.ok(overflow[1] <= 0, `clip list overflows by ${overflow[1]} px`);
  await page.close();
  const clipPage = await visit(browser, fileUrl(site, "clips/" + clipDetail.slug + ".html"), errors);
  await clipPage.setViewport({ width: 1400, height: 900 });
  const clipWidth = await clipPage.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(clipWidth <= 1400, `clip page is ${clipWidth} px wide at 1400`);
  await clipPage.close();
  // A library of one clip says "1 clip".
  const oneLib = path.join(work, "one"), oneDb = path.join(work, "one.sqlite"), oneSite = path.join(work, "site-one");
  fs.mkdirSync(oneLib);
  fs.copyFileSync(path.join(library + "-moved", clipDetail.path), path.join(oneLib, path.basename(clipDetail.path)));
  mocapkf(["index", oneLib, "--db", oneDb]);
  mocapkf(["browse", "--db", oneDb, "--out", oneSite]);
  const one = await visit(browser, fileUrl(oneSite, "index.html"), errors);
  const texts = await one.evaluate(() => [document.querySelector("header.top .muted").textContent,
                                          document.getElementById("lead").textContent,
                                          document.getElementById("count").textContent]);
  assert.match(texts[0], / · 1 clip$/);
  assert.match(texts[1], /^1 clip · \d+ s · 1 motion type · /);
  assert.equal(texts[2], "1 of 1 clip");
  await one.close();
  assert.deepEqual(errors, []);
});

test("no console errors from an HTTP server", async () => {
  const port = await freePort();
  const server = spawn("python3", ["-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", site],
                       { stdio: "ignore" });
  children.push(server);
  try {
    const base = `http://127.0.0.1:${port}`;
    await waitForServer(base + "/index.html");
    const errors = [];
    const lib = await visit(browser, base + "/index.html", errors);
    assert.equal(await lib.$eval("#count", (e) => e.textContent), `${clips.length} of ${clips.length} clips`);
    await lib.close();
    const page = await checkClipPage(base, errors, true);
    await page.waitForSelector("#player[data-ready=true]");
    await page.close();
    assert.deepEqual(errors, []);
  } finally {
    server.kill();
  }
});

test("library folder moved away: everything but playback renders", async () => {
  const errors = [];
  const lib = await visit(browser, fileUrl(siteMoved, "index.html"), errors);
  assert.deepEqual((await lib.evaluate(() => window.MKF_VIEW.shown())).sort(), clips.map((c) => c.path).sort());
  assert.ok((await lib.$$("#chart .panel")).length > 0);
  await lib.close();
  const page = await checkClipPage("file://" + siteMoved, errors, false);
  assert.match(await page.$eval("#no-playback", (e) => e.textContent), /not there/);
  await page.close();
  assert.deepEqual(errors, []);
});

test("a source file changed since indexing is flagged, and not played", async () => {
  const errors = [];
  const page = await visit(browser, fileUrl(siteMoved, "clips/" + clipDetail.slug + ".html"), errors);
  assert.equal(await page.$("#source-changed"), null);
  await page.close();
  const changedSite = path.join(work, "site-changed");
  const file = path.join(library + "-moved", clipDetail.path);
  fs.appendFileSync(file, "\n");
  mocapkf(["browse", "--db", db, "--out", changedSite, "--library", library + "-moved"]);
  const p2 = await visit(browser, fileUrl(changedSite, "clips/" + clipDetail.slug + ".html"), errors);
  assert.notEqual(await p2.$("#source-changed"), null);
  assert.equal(await p2.$("#stage"), null);
  await p2.close();
  assert.deepEqual(errors, []);
});

(async () => {
  let failed = 0;
  try {
    fs.cpSync(dataDir, library, { recursive: true });
    mocapkf(["index", library, "--db", db], [0, 3]);
    clips = json(["query", "--db", db]);
    summary = json(["query", "--summary", "--db", db]);
    const target = clips.find((c) => c.trial === "01_01" && c.format === "bvh") || clips[0];
    clipDetail = json(["show", target.path, "--db", db]);
    if (Array.isArray(clipDetail)) clipDetail = clipDetail[0];
    site = path.join(work, "site");
    // The full player (every method, both curves) for the checks that switch methods.
    const full = ["--player-methods", "all", "--playback-fps", "30"];
    const report = JSON.parse(mocapkf(["browse", "--db", db, "--out", site, ...full, "--json"]));
    assert.equal(report.pages, clips.length);
    const again = JSON.parse(mocapkf(["browse", "--db", db, "--out", site, ...full, "--json"]));
    assert.equal(again.written, 0, "a re-run rewrites no unchanged page");
    siteBytes = again;
    const lib = fs.readFileSync(path.join(site, "data", "library.js"), "utf8");
    const data = JSON.parse(lib.replace(/^window\.MKF_LIBRARY = /, "").replace(/;\s*$/, ""));
    clipDetail.slug = data.clips.find((r) => r[6] === target.path)[0];
    siteDefault = path.join(work, "site-default");
    const byDefault = json(["browse", "--db", db, "--out", siteDefault]);
    assert.deepEqual(byDefault.player_methods, ["budget"]);
    assert.ok(byDefault.parts.play < again.parts.play / 2, `play/ ${byDefault.parts.play} against ${again.parts.play}`);
    assert.equal(json(["browse", "--db", db, "--out", siteDefault]).written, 0, "a re-run of the default writes nothing");
    siteLight = path.join(work, "site-light");
    const light = json(["browse", "--db", db, "--out", siteLight, "--player-methods", "budget", "--player-curves", "own"]);
    assert.ok(light.parts.play < again.parts.play / 3, `play/ ${light.parts.play} against ${again.parts.play}`);
    siteBare = path.join(work, "site-bare");
    mocapkf(["browse", "--db", db, "--out", siteBare, "--player-methods", "none"]);
    fs.renameSync(library, library + "-moved");
    siteMoved = path.join(work, "site-moved");
    // Sources not found: the site is still written, and browse exits 1 naming each missing file.
    const moved = JSON.parse(mocapkf(["browse", "--db", db, "--out", siteMoved, "--json"], [1]));
    assert.equal(moved.playable, 0);
    browser = await launch(path.join(work, "chromium-profile"));
    for (const t of tests) {
      try {
        await t.fn();
        console.log(`ok   ${t.name}`);
      } catch (e) {
        failed++;
        console.log(`FAIL ${t.name}\n${e.stack}`);
      }
    }
  } catch (e) {
    failed++;
    console.log(`FAIL setup\n${e.stack}`);
  } finally {
    if (browser) await browser.close();
    for (const c of children) if (c.exitCode === null) c.kill();
    if (!failed) fs.rmSync(work, { recursive: true, force: true });
    else console.log(`kept ${work} for inspection`);
  }
  console.log(failed ? `${failed} of ${tests.length} browser tests failed` : `all ${tests.length} browser tests passed`);
  process.exit(failed ? 1 : 0);
})();
