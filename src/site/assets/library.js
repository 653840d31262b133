// mocapkf browse: the library page. Reads window.MKF_LIBRARY (data/library.js) and draws the
// per-type comparison, the clip list (virtualised: only the rows in view are in the DOM, so
// 25,000 clips scroll smoothly) and the failures.
(function () {
  "use strict";
  var L = window.MKF_LIBRARY;
  var SVGNS = "http://www.w3.org/2000/svg";
  var ROW_H = 44;
  var methods = L.methods;
  var primary = 0;  // the paper's method when the index has it (methods come paper-first)
  // Clip row layout (see library_data_js): slug, trial, description, type, frames, fps, path, source, per method [k, ratio, mean %, max %]
  var clips = L.clips.map(function (r, i) {
    var m = r.slice(8);
    return { i: i, slug: r[0], trial: r[1] || r[6], description: r[2] || "", type: r[3], frames: r[4], fps: r[5] || 1,
             path: r[6], source: r[7], m: m, seconds: r[4] / (r[5] || 1),
             tokens: [tokenize(r[2] || ""), tokenize(r[3]), tokenize(r[6]), tokenize(r[1] || "")] };
  });

  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function svg(tag, attrs, text) {
    var e = document.createElementNS(SVGNS, tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  function count(n, noun) { return n + " " + noun + (n === 1 ? "" : "s"); }
  // A length of time in the unit that reads best, as the CLI's tables print it (format_span).
  function span(seconds) {
    if (seconds >= 3600 * 0.995) return (seconds / 3600).toFixed(2) + " h";
    if (seconds >= 59.5) return (seconds / 60).toFixed(1) + " min";
    return seconds.toFixed(0) + " s";
  }
  function fmt(v, p) { return v === null || v === undefined ? "–" : Number(v).toFixed(p); }

  // The words FTS5's unicode61 tokenizer sees: runs of letters and digits, lower-cased.
  function tokenize(text) { return String(text).toLowerCase().match(/[\p{L}\p{N}]+/gu) || []; }
  // `mocapkf query --search` semantics: every word must occur (as a phrase of its tokens, in
  // one column); a trailing * makes the last token a prefix.
  function matches(clip, query) {
    for (var w = 0; w < query.length; w++) {
      var word = query[w], found = false;
      for (var c = 0; c < clip.tokens.length && !found; c++) {
        var t = clip.tokens[c];
        for (var s = 0; s + word.tokens.length <= t.length && !found; s++) {
          var ok = true;
          for (var k = 0; k < word.tokens.length && ok; k++) {
            var last = k === word.tokens.length - 1;
            ok = last && word.prefix ? t[s + k].indexOf(word.tokens[k]) === 0 : t[s + k] === word.tokens[k];
          }
          found = ok;
        }
      }
      if (!found) return false;
    }
    return true;
  }
  function parseQuery(text) {
    return text.trim().split(/\s+/).filter(Boolean).map(function (w) {
      return { tokens: tokenize(w), prefix: /\*$/.test(w) };
    }).filter(function (w) { return w.tokens.length > 0; });
  }

  // ---- Summary: lead, small-multiple chart, table ------------------------------------------
  var types = [];
  var countByType = {};
  clips.forEach(function (c) {
    if (!(c.type in countByType)) { countByType[c.type] = 0; types.push(c.type); }
    countByType[c.type]++;
  });
  types.sort();
  var seconds = clips.reduce(function (s, c) { return s + c.seconds; }, 0);
  document.getElementById("lead").textContent = count(clips.length, "clip") + " · " + span(seconds) + " · " +
      count(types.length, "motion type") + " · methods: " + methods.map(function (m) { return (m.label || m.name) + " (" + m.role + ")"; }).join(", ") +
      " · " + count(L.failures.length, "failure");

  function drawChart() {
    var chart = document.getElementById("chart");
    var legend = el("div", { "class": "legend" });
    methods.forEach(function (m) {
      var s = el("span");
      s.appendChild(el("span", { "class": "swatch", style: "background:" + m.colour }));
      s.appendChild(document.createTextNode((m.label || m.name) + " · " + m.role));
      legend.appendChild(s);
    });
    chart.appendChild(legend);
    var max = 0;
    L.summary.forEach(function (r) { if (r.mean_pct > max) max = r.mean_pct; });
    if (!(max > 0)) max = 1;
    var W = 230, barH = 13, labelW = 74;
    types.forEach(function (type) {
      var rows = L.summary.filter(function (r) { return r.type === type; });
      var best = Math.min.apply(null, rows.map(function (r) { return r.mean_pct === null ? Infinity : r.mean_pct; }));
      var panel = el("div", { "class": "panel", "data-type": type });
      panel.appendChild(el("h4", {}, type + " · " + count(countByType[type], "clip")));
      var H = methods.length * (barH + 4) + 4;
      var s = svg("svg", { width: W, height: H, viewBox: "0 0 " + W + " " + H });
      methods.forEach(function (m, i) {
        var r = rows.filter(function (x) { return x.method === m.name; })[0];
        var y = 2 + i * (barH + 4);
        s.appendChild(svg("text", { x: labelW - 4, y: y + barH - 3, "text-anchor": "end", "font-size": 10, fill: "#4b5563" }, m.label || m.name));
        if (!r || r.mean_pct === null) return;
        var w = (W - labelW - 40) * r.mean_pct / max;
        s.appendChild(svg("rect", { x: labelW, y: y, width: Math.max(1, w), height: barH, rx: 2, fill: m.colour,
                                    "fill-opacity": r.mean_pct === best ? 1 : 0.55 }));
        s.appendChild(svg("text", { x: labelW + w + 4, y: y + barH - 3, "font-size": 10, "font-weight": r.mean_pct === best ? 700 : 400,
                                    fill: "#1d2330" }, fmt(r.mean_pct, 2)));
      });
      panel.appendChild(s);
      chart.appendChild(panel);
    });
  }

  function drawTable() {
    var t = document.getElementById("summary");
    var head = ["motion type", "method", "clips", "length", "median ratio %", "mean eq. 2", "mean error %", "max error %", "mean cm", "max cm"];
    var tr = el("tr");
    head.forEach(function (h) { tr.appendChild(el("th", {}, h)); });
    var thead = el("thead"); thead.appendChild(tr); t.appendChild(thead);
    var tbody = el("tbody");
    function add(r, type) {
      var row = el("tr", { "data-type": type, "data-method": r.method });
      var m = methods.filter(function (x) { return x.name === r.method; })[0];
      var first = el("td", {}, type);
      row.appendChild(first);
      var mc = el("td");
      mc.appendChild(el("span", { "class": "swatch", style: "background:" + (m ? m.colour : "#999") }));
      mc.appendChild(document.createTextNode(r.label || r.method));
      row.appendChild(mc);
      row.appendChild(el("td", {}, fmt(r.clips, 0)));
      row.appendChild(el("td", {}, span(r.hours * 3600)));
      [[r.median_ratio, 2], [r.mean_paper, 4], [r.mean_pct, 2], [r.max_pct, 2], [r.mean_cm, 2], [r.max_cm, 2]]
        .forEach(function (v) { row.appendChild(el("td", {}, fmt(v[0], v[1]))); });
      tbody.appendChild(row);
    }
    L.summary.forEach(function (r) { add(r, r.type); });
    L.overall.forEach(function (r) { add(r, "all"); });
    t.appendChild(tbody);
  }

  // ---- Clip list ------------------------------------------------------------------------------
  var columns = [
    { key: "thumb", label: "key poses", sort: null },
    { key: "trial", label: "trial", sort: function (c) { return c.trial; } },
    { key: "description", label: "description", sort: function (c) { return c.description.toLowerCase(); } },
    { key: "type", label: "type", sort: function (c) { return c.type; } },
    { key: "path", label: "file", sort: function (c) { return c.path; } },
    { key: "seconds", label: "length s", sort: function (c) { return c.seconds; }, num: true },
    { key: "k", label: "K", sort: function (c) { return c.m[primary] ? c.m[primary][0] : -1; }, num: true },
    { key: "ratio", label: "ratio %", sort: function (c) { return c.m[primary] ? c.m[primary][1] : -1; }, num: true }
  ];
  methods.forEach(function (m, i) {
    columns.push({ key: "err-" + m.name, label: (m.label || m.name) + " err %", method: i, num: true,
                   sort: function (c) { return c.m[i] && c.m[i][2] !== null ? c.m[i][2] : Infinity; } });
  });
  var state = { type: "", query: [], sort: "trial", asc: true, filtered: clips };
  var list = document.getElementById("list");
  list.style.setProperty("--method-cols", "repeat(" + methods.length + ", 76px)");
  var headRow = document.getElementById("list-head");
  columns.forEach(function (col) {
    var s = el("span", { "data-key": col.key, "class": col.num ? "num" : "" }, col.label);
    if (col.sort) s.addEventListener("click", function () {
      if (state.sort === col.key) state.asc = !state.asc; else { state.sort = col.key; state.asc = true; }
      update();
    });
    headRow.appendChild(s);
  });
  var typeSelect = document.getElementById("type");
  types.forEach(function (t) {
    typeSelect.appendChild(el("option", { value: t, "data-count": countByType[t] }, t + " (" + countByType[t] + ")"));
  });
  var viewport = document.getElementById("viewport"), rowsBox = document.getElementById("rows");

  function rowElement(c) {
    var a = el("a", { "class": "row", href: "clips/" + c.slug + ".html", "data-slug": c.slug, "data-type": c.type, "data-trial": c.trial });
    var img = el("img", { src: "thumbs/" + c.slug + ".svg", alt: "", loading: "lazy" });
    a.appendChild(el("span")).appendChild(img);
    a.appendChild(el("span", { "class": "t" }, c.trial));
    a.appendChild(el("span", { "class": "d", title: c.description }, c.description));
    a.appendChild(el("span", {}, c.type));
    // Two clips of one trial (an AMC and a BVH release) differ only here: the file, from its end.
    a.appendChild(el("span", { "class": "f", title: c.path }, c.path));
    var p = c.m[primary];
    a.appendChild(el("span", { "class": "num" }, c.seconds.toFixed(1)));
    a.appendChild(el("span", { "class": "num" }, p ? p[0] : "–"));
    a.appendChild(el("span", { "class": "num" }, p ? fmt(p[1], 2) : "–"));
    var best = Infinity;
    c.m.forEach(function (v) { if (v && v[2] !== null && v[2] < best) best = v[2]; });
    methods.forEach(function (m, i) {
      var v = c.m[i];
      var s = el("span", { "class": "num" }, v ? fmt(v[2], 2) : "–");
      if (v && v[2] === best && methods.length > 1) { s.style.fontWeight = 700; s.style.color = m.colour; }
      a.appendChild(s);
    });
    return a;
  }

  function render() {
    var n = state.filtered.length;
    rowsBox.style.height = n * ROW_H + "px";
    var first = Math.max(0, Math.floor(viewport.scrollTop / ROW_H) - 5);
    var last = Math.min(n, Math.ceil((viewport.scrollTop + viewport.clientHeight) / ROW_H) + 5);
    rowsBox.textContent = "";
    for (var i = first; i < last; i++) {
      var r = rowElement(state.filtered[i]);
      r.style.top = i * ROW_H + "px";
      rowsBox.appendChild(r);
    }
  }

  function update() {
    var f = clips.filter(function (c) {
      return (!state.type || c.type === state.type) && (state.query.length === 0 || matches(c, state.query));
    });
    var col = columns.filter(function (c) { return c.key === state.sort; })[0];
    var dir = state.asc ? 1 : -1;
    f.sort(function (a, b) {
      var x = col.sort(a), y = col.sort(b);
      return (x < y ? -dir : x > y ? dir : a.i - b.i);
    });
    state.filtered = f;
    Array.prototype.forEach.call(headRow.children, function (s) {
      s.className = (s.getAttribute("data-key") === state.sort ? "sorted" + (state.asc ? " asc" : "") : "") +
                    (columns.filter(function (c) { return c.key === s.getAttribute("data-key"); })[0].num ? " num" : "");
    });
    document.getElementById("count").textContent = f.length + " of " + count(clips.length, "clip");
    viewport.scrollTop = 0;
    render();
  }

  var pending = null;
  document.getElementById("search").addEventListener("input", function (e) {
    clearTimeout(pending);
    var text = e.target.value;
    pending = setTimeout(function () { state.query = parseQuery(text); update(); }, 80);
  });
  typeSelect.addEventListener("change", function (e) { state.type = e.target.value; update(); });
  viewport.addEventListener("scroll", function () { window.requestAnimationFrame(render); });
  window.addEventListener("resize", render);

  // ---- Failures -------------------------------------------------------------------------------
  var failures = document.getElementById("failures");
  if (L.failures.length === 0) failures.appendChild(el("p", { "class": "muted" }, "None: every file was indexed."));
  L.failures.forEach(function (f) {
    failures.appendChild(el("div", { "class": "failure" }, f.error.indexOf(f.path) === 0 ? f.error : f.path + ": " + f.error));
  });

  // ---- Footer: the site's bytes per clip and where they go -------------------------------------
  var bytes = window.MKF_BYTES || {}, names = { clips: "clip pages", play: "playback", thumbs: "thumbnails", data: "library data",
                                       assets: "scripts and style", "index.html": "this page", "site-state.json": "re-run state" };
  var total = 0, parts = [];
  for (var part in bytes) total += bytes[part];
  function kb(n) { return (n / 1000).toFixed(1) + " KB"; }
  var perClip = Math.max(1, clips.length);
  Object.keys(bytes).sort(function (a, b) { return bytes[b] - bytes[a]; }).forEach(function (part) {
    parts.push((names[part] || part) + " " + kb(bytes[part] / perClip));
  });
  var footer = document.getElementById("site-bytes");
  if (footer && total > 0) {
    footer.textContent = "This site: " + (total / 1e6).toFixed(1) + " MB, " + kb(total / perClip) + " per clip (" +
        parts.join(", ") + ").";
    footer.setAttribute("data-bytes", String(total));
  }

  drawChart();
  drawTable();
  update();
  // For scripts and tests: the paths of the clips the list currently shows, in order.
  window.MKF_VIEW = { shown: function () { return state.filtered.map(function (c) { return c.path; }); } };
})();
