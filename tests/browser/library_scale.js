// The library page at 25,000 clips, in the system Chromium. The rows are a real site's rows
// (mocapkf browse over tests/data), repeated with new trial names until there are N; every 100th
// gets the word "needle" in its description, so the counts a filter or a search must give are known.
//   node library_scale.js MOCAPKF_BINARY TEST_DATA_DIR   the ctest (browser.library_25k): asserts
//   node library_scale.js --bench SITE [N] [RUNS]        scripts/bench_browse.sh: prints timings
"use strict";
const assert = require("node:assert/strict");
const { spawnSync } = require("node:child_process");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const { launch } = require("./chromium");

const PREFIX = "window.MKF_LIBRARY = ";

function readLibrary(site) {
  const text = fs.readFileSync(path.join(site, "data", "library.js"), "utf8");
  return JSON.parse(text.slice(PREFIX.length).replace(/;\s*$/, ""));
}

// A site in `dir` showing `n` rows made from `site`'s: its page and assets copied, its thumbnails
// and clip pages linked, data/library.js written anew. Returns what the page must show.
function scaledSite(site, dir, n) {
  const lib = readLibrary(site);
  assert.ok(lib.clips.length > 0, `${site} lists no clips`);
  const rows = [];
  for (let i = 0; i < n; i++) {
    const row = lib.clips[i % lib.clips.length].slice();
    row[1] = "g" + String(i).padStart(5, "0");                           // trial
    if (i % 100 === 7) row[2] = (row[2] ? row[2] + " " : "") + "needle";  // description
    rows.push(row);
  }
  fs.mkdirSync(path.join(dir, "data"), { recursive: true });
  fs.cpSync(path.join(site, "assets"), path.join(dir, "assets"), { recursive: true });
  fs.copyFileSync(path.join(site, "index.html"), path.join(dir, "index.html"));
  fs.copyFileSync(path.join(site, "data", "bytes.js"), path.join(dir, "data", "bytes.js"));  // the footer's (the site's own)
  for (const sub of ["thumbs", "clips", "play"])
    if (fs.existsSync(path.join(site, sub))) fs.symlinkSync(path.resolve(site, sub), path.join(dir, sub));
  fs.writeFileSync(path.join(dir, "data", "library.js"), PREFIX + JSON.stringify({ ...lib, clips: rows }) + ";\n");
  const byType = {};
  for (const r of rows) byType[r[3]] = (byType[r[3]] || 0) + 1;
  const type = Object.keys(byType).sort((a, b) => byType[b] - byType[a])[0];
  const needle = (r) => /(^| )needle$/.test(r[2]);
  return { n, byType, type, needles: rows.filter(needle).length, needlesOfType: rows.filter((r) => r[3] === type && needle(r)).length,
           firstTrial: "g00000", lastTrial: rows[rows.length - 1][1] };
}

const countText = (page) => page.$eval("#count", (e) => e.textContent);
const domRows = (page) => page.$$eval("#rows a.row", (rs) => rs.length);
const frames = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

// Each step's time in the page (ms): what the user waits for, from the event to the list redrawn.
async function session(browser, url, expect, errors) {
  const page = await browser.newPage();
  page.on("console", (m) => { if (m.type() === "error") errors.push(`console: ${m.text()}`); });
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("requestfailed", (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(url, { waitUntil: "load" });
  await page.waitForSelector("#rows a.row");
  const t = { load_ms: await page.evaluate(() => performance.now()) };
  const all = `${expect.n} of ${expect.n} clips`;
  assert.equal(await countText(page), all);
  const bound = await domRows(page);
  assert.ok(bound > 0 && bound <= 100, `${bound} rows in the DOM for ${expect.n} clips: the list is not virtualised`);

  t.filter_ms = await page.evaluate((type) => {
    const s = document.getElementById("type"), t0 = performance.now();
    s.value = type;
    s.dispatchEvent(new Event("change"));
    return performance.now() - t0;
  }, expect.type);
  assert.equal(await countText(page), `${expect.byType[expect.type]} of ${expect.n} clips`);
  assert.ok((await domRows(page)) <= 100);
  assert.deepEqual(await page.$$eval("#rows a.row", (rs) => [...new Set(rs.map((r) => r.dataset.type))]), [expect.type]);

  // Search: the list updates 80 ms after the last key (the page's debounce), included here.
  const search = async (text, want) => {
    const t0 = await page.evaluate((q) => {
      const s = document.getElementById("search");
      s.value = q;
      s.dispatchEvent(new Event("input"));
      return performance.now();
    }, text);
    await page.waitForFunction((w) => document.getElementById("count").textContent === w, { polling: "raf" }, want);
    return (await page.evaluate(() => performance.now())) - t0;
  };
  t.search_ms = await search("needle", `${expect.needlesOfType} of ${expect.n} clips`);
  await page.select("#type", "");
  assert.equal(await countText(page), `${expect.needles} of ${expect.n} clips`);
  await search("", all);

  t.sort_ms = await page.evaluate(() => {
    const h = document.querySelector('#list-head [data-key="trial"]'), t0 = performance.now();
    h.click();  // already sorted by trial, ascending: now descending
    return performance.now() - t0;
  });
  assert.equal(await page.$eval("#rows a.row", (r) => r.dataset.trial), expect.lastTrial);
  await page.click('#list-head [data-key="trial"]');  // ascending again
  assert.equal(await page.$eval("#rows a.row", (r) => r.dataset.trial), expect.firstTrial);

  t.scroll_end_ms = await page.evaluate(() => new Promise((resolve) => {
    const v = document.getElementById("viewport"), t0 = performance.now();
    v.scrollTop = v.scrollHeight;
    requestAnimationFrame(() => requestAnimationFrame(() => resolve(performance.now() - t0)));
  }));
  await frames(page);
  const trials = await page.$$eval("#rows a.row", (rs) => rs.map((r) => r.dataset.trial));
  assert.equal(trials[trials.length - 1], expect.lastTrial, "scrolled to the end, the last trial is drawn");
  assert.ok(trials.length <= 100);
  await page.close();
  return t;
}

function median(xs) { const s = xs.slice().sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; }

(async () => {
  const args = process.argv.slice(2);
  const work = fs.mkdtempSync(path.join(os.tmpdir(), "mocapkf-scale-"));
  let browser, ok = false;
  try {
    let site, n = 25000, runs = 1;
    if (args[0] === "--bench") {
      site = args[1];
      n = Number(args[2] || 25000);
      runs = Number(args[3] || 3);
    } else {
      const [binary, dataDir] = args;
      if (!binary || !dataDir) throw new Error("usage: node library_scale.js MOCAPKF_BINARY TEST_DATA_DIR | --bench SITE [N] [RUNS]");
      const run = (a, okCodes) => {
        const r = spawnSync(binary, a, { encoding: "utf8" });
        if (!okCodes.includes(r.status)) throw new Error(`mocapkf ${a.join(" ")} exited ${r.status}: ${r.stderr}`);
      };
      run(["index", dataDir, "--db", path.join(work, "i.sqlite")], [0, 3]);
      site = path.join(work, "site");
      run(["browse", "--db", path.join(work, "i.sqlite"), "--out", site], [0]);
    }
    const scaled = path.join(work, "scaled");
    const expect = scaledSite(site, scaled, n);
    browser = await launch(path.join(work, "profile"));
    const errors = [], times = [];
    for (let i = 0; i < runs; i++) times.push(await session(browser, "file://" + path.join(scaled, "index.html"), expect, errors));
    assert.deepEqual(errors, []);
    if (args[0] === "--bench") {
      const out = { clips: n, runs };
      for (const k of Object.keys(times[0])) out[k] = Math.round(median(times.map((t) => t[k])));
      console.log(JSON.stringify(out));
    } else {
      console.log(`ok   the library page at ${n} clips: count, ${expect.byType[expect.type]} of type ` +
                  `${expect.type}, ${expect.needles} found by search, sorted both ways, last trial drawn at the end`);
    }
    ok = true;
  } catch (e) {
    console.log(`FAIL ${e.stack}`);
  } finally {
    if (browser) await browser.close();
    if (ok) fs.rmSync(work, { recursive: true, force: true });
    else console.log(`kept ${work} for inspection`);
  }
  process.exit(ok ? 0 : 1);
})();
