// The system Chromium, headless, through puppeteer-core: one launch for the browser tests and
// the benchmark scripts (no browser download; CHROMIUM overrides /usr/bin/chromium).
"use strict";
const puppeteer = require("puppeteer-core");

function launch(profileDir) {
  return puppeteer.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
           "--disable-sync", "--no-first-run", `--user-data-dir=${profileDir}`],
  });
}

module.exports = { launch };
