// The clip page player's achieved frame rate in the system Chromium: after pressing play,
// requestAnimationFrame callbacks and distinct motion frames drawn over a few seconds.
// Usage: node play_fps.js URL [SECONDS] [RUNS]   (scripts/bench_browse.sh runs it; not a test)
"use strict";
const os = require("node:os");
const fs = require("node:fs");
const path = require("node:path");
const { launch } = require("./chromium");

(async () => {
  const [url, secondsArg, runsArg] = process.argv.slice(2);
  const seconds = Number(secondsArg || 3), runs = Number(runsArg || 3);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "mocapkf-fps-"));
  const browser = await launch(profile);
  const results = [];
  for (let i = 0; i < runs; i++) {
    const page = await browser.newPage();
    await page.goto(url, { waitUntil: "load" });
    await page.waitForSelector("#player[data-ready=true]");
    await page.click("#play");
    results.push(await page.evaluate((s) => new Promise((resolve) => {
      const counter = document.getElementById("frame"), fps = window.MKF_PLAY.fps;
      let callbacks = 0, drawn = 0, last = counter.dataset.frame;
      const t0 = performance.now();
      function tick(now) {
        callbacks++;
        if (counter.dataset.frame !== last) drawn++, last = counter.dataset.frame;
        if (now - t0 < s * 1000) requestAnimationFrame(tick);
        else resolve({ raf_fps: callbacks / ((now - t0) / 1000), drawn_fps: drawn / ((now - t0) / 1000), data_fps: fps });
      }
      requestAnimationFrame(tick);
    }), seconds));
    await page.close();
  }
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
  const med = (k) => results.map((r) => r[k]).sort((a, b) => a - b)[Math.floor(results.length / 2)];
  console.log(JSON.stringify({ url, runs, seconds, raf_fps: +med("raf_fps").toFixed(1), drawn_fps: +med("drawn_fps").toFixed(1),
                               data_fps: results[0].data_fps }));
})();
