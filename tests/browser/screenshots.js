// Writes the screenshots of docs/browse/ from a browse site: the library page and one clip page
// with its player on METHOD (default budget) at the middle of the clip.
// Usage: node screenshots.js SITE_DIR CLIP_SLUG OUT_DIR [METHOD]   (not a test; see docs/browse.md)
"use strict";
const os = require("node:os");
const fs = require("node:fs");
const path = require("node:path");
const { launch } = require("./chromium");

(async () => {
  const [site, slug, out, method = "budget"] = process.argv.slice(2);
  if (!site || !slug || !out) {
    console.error("usage: node screenshots.js SITE_DIR CLIP_SLUG OUT_DIR");
    process.exit(2);
  }
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "mocapkf-shots-"));
  const browser = await launch(profile);
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1280, height: 900 });
    await page.goto("file://" + path.resolve(site, "index.html"), { waitUntil: "load" });
    await page.waitForSelector("#rows a.row");
    await page.screenshot({ path: path.join(out, "library.png") });
    await page.goto("file://" + path.resolve(site, "clips", slug + ".html"), { waitUntil: "load" });
    await page.waitForFunction(() => Number(document.getElementById("scrub").max) > 0);
    await page.evaluate((m) => {
      const select = document.getElementById("method");
      if ([...select.options].some((o) => o.value === m)) {
        select.value = m;
        select.dispatchEvent(new Event("change"));
      }
      const scrub = document.getElementById("scrub");
      scrub.value = String(Math.round(Number(scrub.max) / 2));
      scrub.dispatchEvent(new Event("input"));
    }, method);
    await page.screenshot({ path: path.join(out, "clip.png"), fullPage: true });
  } finally {
    await browser.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
})().catch((e) => {
  console.error(e.message);
  process.exit(1);
});
