// Prints how long the system Chromium takes to load and draw a page of a browse site:
// navigation start to the load event, and to the first rendered list rows / player-ready.
// Usage: node load_time.js URL [RUNS]   (scripts/bench_browse.sh runs it; not a test)
"use strict";
const os = require("node:os");
const fs = require("node:fs");
const path = require("node:path");
const { launch } = require("./chromium");

(async () => {
  const [url, runsArg] = process.argv.slice(2);
  const runs = Number(runsArg || 3);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "mocapkf-load-"));
  const browser = await launch(profile);
  const times = [];
  for (let i = 0; i < runs; i++) {
    const page = await browser.newPage();
    const start = Date.now();
    await page.goto(url, { waitUntil: "load" });
    await page.waitForSelector("#rows a.row, #player");
    times.push(Date.now() - start);
    await page.close();
  }
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
  times.sort((a, b) => a - b);
  console.log(JSON.stringify({ url, runs, ms: times, median_ms: times[Math.floor(times.length / 2)] }));
})();
