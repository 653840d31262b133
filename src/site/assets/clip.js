// mocapkf browse: the clip page's player. Loads play/<slug>.js (a script, so it works from
// file://) and draws the original motion and a method's reconstruction as stick figures.
(function () {
  "use strict";
  window.MKF_UNPACK = unpack;  // for the browser test
  if (window.MKF_POSES) drawStrips(window.MKF_POSES);
  if (window.MKF_CURVE) drawCurve(window.MKF_CURVE);
  var root = document.getElementById("player");
  if (!root || !root.getAttribute("data-play")) return;
  var script = document.createElement("script");
  script.src = root.getAttribute("data-play");
  script.onload = function () { start(window.MKF_PLAY); };
  script.onerror = function () {
    var p = document.createElement("p");
    p.className = "flag";
    p.textContent = "Playback data could not be loaded (" + script.src + ").";
    root.insertBefore(p, root.firstChild);
  };
  document.head.appendChild(script);

  // The feature curve of MKF_CURVE, laid out as report::feature_curve_svg lays out `mocapkf
  // plot`'s: the smoothed curve, its candidates (circles), the first method's key frames
  // (asterisks), the axes in file frames, a legend, and a row of ticks per method.
  function niceStep(span, count) {
    if (!(span > 0)) return 1;
    var raw = span / count, magnitude = Math.pow(10, Math.floor(Math.log10(raw))), r = raw / magnitude;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * magnitude;
  }
  function drawCurve(C) {
    var canvas = document.getElementById("curve");
    if (!canvas) return;
    var frames = [], values = [], f = 0, v = 0;
    C.frame_gaps.forEach(function (g) { f += g; frames.push(f); });
    C.values.forEach(function (d) { v += d; values.push(v * C.step); });
    var marks = C.marks, rows = marks.length > 1 ? marks.length : 0, W = 960, mainH = 300, rowH = 16;
    var rowsTop = 60 + mainH + 44, H = rowsTop + (rows ? rows * rowH + 14 : 0) + 20;
    var dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(W * dpr);
    canvas.height = Math.round(H * dpr);
    canvas.style.width = W + "px";
    canvas.style.height = H + "px";
    canvas.setAttribute("data-candidates", C.candidates.length);  // for tests
    var g = canvas.getContext("2d");
    g.scale(dpr, dpr);
    g.fillStyle = "#fff";
    g.fillRect(0, 0, W, H);
    var last = Math.max(1, frames[frames.length - 1]), lo = Infinity, hi = -Infinity;
    values.forEach(function (x) { lo = Math.min(lo, x); hi = Math.max(hi, x); });
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    var pad = 0.06 * (hi - lo);
    lo -= pad;
    hi += pad;
    var left = 70, top = 60, width = W - 100, height = mainH, font = "system-ui, -apple-system, 'Segoe UI', sans-serif";
    function px(fr) { return left + fr / last * width; }
    function py(val) { return top + height - (val - lo) / (hi - lo) * height; }
    function valueAt(fr) {  // linear between samples
      var a = 0, b = frames.length - 1;
      if (fr <= frames[0]) return values[0];
      if (fr >= frames[b]) return values[b];
      while (b - a > 1) { var mid = (a + b) >> 1; if (frames[mid] <= fr) a = mid; else b = mid; }
      var w = (fr - frames[a]) / (frames[b] - frames[a]);
      return values[a] * (1 - w) + values[b] * w;
    }
    function text(s, x, y, size, align, colour) {
      g.font = size + "px " + font;
      g.textAlign = align;
      g.fillStyle = colour || "#000";
      g.fillText(s, x, y);
    }
    function line(x0, y0, x1, y1, colour, lw) {
      g.beginPath();
      g.moveTo(x0, y0);
      g.lineTo(x1, y1);
      g.strokeStyle = colour;
      g.lineWidth = lw || 1;
      g.stroke();
    }
    function asterisk(x, y, r, colour) {
      for (var i = 0; i < 3; ++i) {
        var a = i * Math.PI / 3 + Math.PI / 2;
        line(x - r * Math.cos(a), y - r * Math.sin(a), x + r * Math.cos(a), y + r * Math.sin(a), colour, 1.8);
      }
    }
    function circle(x, y, colour, lw) {
      g.beginPath();
      g.arc(x, y, 5, 0, 2 * Math.PI);
      g.strokeStyle = colour;
      g.lineWidth = lw;
      g.stroke();
    }
    var primary = marks.length ? marks[0] : null, keyColour = primary ? primary.colour : "#d62728";
    var k = primary ? primary.frames.length : 0, n = C.analysed_frames;
    text((primary ? primary.method + ": " + k + " key frames of " + n + " (" + (n > 0 ? 100 * k / n : 0).toFixed(2) +
          " %), " : "") + C.candidates.length + " candidates; PC1 explains " + (100 * C.explained_variance).toFixed(1) +
         " %", W / 2, 44, 12, "center", "#555");
    g.strokeStyle = "#444";
    g.lineWidth = 1;
    g.strokeRect(left, top, width, height);
    var xs = niceStep(last, 10);
    for (var t = 0; t <= last + 1e-9; t += xs) {
      line(px(t), top + height, px(t), top + height + 4, "#444");
      text(String(Math.round(t) + C.first_frame), px(t), top + height + 16, 11, "center");
    }
    text((C.first_frame > 0 ? "file frame (" : "frame (") + C.fps.toFixed(0) + " fps; " + (last / C.fps).toFixed(2) +
         " s)", left + width / 2, top + height + 32, 12, "center");
    var ys = niceStep(hi - lo, 5);
    for (var y = Math.ceil(lo / ys) * ys; y <= hi + 1e-12; y += ys) {
      line(left - 4, py(y), left, py(y), "#444");
      text(y.toFixed(ys < 0.1 ? 2 : 1), left - 7, py(y) + 4, 11, "right");
    }
    g.save();
    g.translate(18, top + height / 2);
    g.rotate(-Math.PI / 2);
    text("feature curve c(t)", 0, 0, 12, "center");
    g.restore();
    g.beginPath();
    frames.forEach(function (fr, i) { if (i) g.lineTo(px(fr), py(values[i])); else g.moveTo(px(fr), py(values[i])); });
    g.strokeStyle = "#1f77b4";
    g.lineWidth = 1.8;
    g.stroke();
    C.candidates.forEach(function (fr) { circle(px(fr), py(valueAt(fr)), "#1f3fb4", 1.4); });
    if (primary) primary.frames.forEach(function (fr) { asterisk(px(fr), py(valueAt(fr)), 6, keyColour); });
    var lx = left + width - 190, ly = top + 12;  // the legend, top right inside the panel
    g.fillStyle = "rgba(255,255,255,0.85)";
    g.fillRect(lx - 8, ly - 4, 190, 58);
    g.strokeStyle = "#ccc";
    g.lineWidth = 1;
    g.strokeRect(lx - 8, ly - 4, 190, 58);
    line(lx, ly + 8, lx + 22, ly + 8, "#1f77b4", 1.8);
    text("Lowess-smoothed curve", lx + 30, ly + 12, 12, "left");
    circle(lx + 11, ly + 24, "#1f3fb4", 1);
    text("candidates (extrema)", lx + 30, ly + 28, 12, "left");
    asterisk(lx + 11, ly + 40, 6, keyColour);
    text("key frames" + (primary ? " (" + primary.method + ")" : ""), lx + 30, ly + 44, 12, "left");
    for (var r = 0; r < rows; ++r) {  // where each method put its key frames, on the same axis
      var m = marks[r], ry = rowsTop + r * rowH;
      text(m.method, left - 7, ry + 11, 11, "right", m.colour);
      line(left, ry + 7, left + width, ry + 7, "#eee");
      m.frames.forEach(function (fr) { line(px(fr), ry + 1, px(fr), ry + 13, m.colour, 2); });
    }
  }

  // The key poses of MKF_POSES (analysis::pack_poses: bone vectors, each coordinate's series in
  // turn, linear prediction) as joint positions, one Int32Array row of 3J values per pose.
  function decodePoses(D) {
    var J = D.parents.length, W = 3 * J, P = D.frames.length;
    var v = unpack(D.poses, P * W, 1, null, true), order = [], depth = [];
    for (var j = 0; j < J; j++) {  // parents before children, as pack_poses orders them
      var d = 0, p = D.parents[j];
      while (p >= 0 && d <= J) { p = D.parents[p]; d++; }
      depth.push(d);
      order.push(j);
    }
    order.sort(function (a, b) { return depth[a] - depth[b] || a - b; });
    var poses = [];
    for (var k = 0; k < P; k++) {
      var row = new Int32Array(W);
      order.forEach(function (j) {
        var parent = D.parents[j];
        for (var c = 0; c < 3; c++) row[3 * j + c] = v[(3 * j + c) * P + k] + (parent >= 0 ? row[3 * parent + c] : 0);
      });
      poses.push(row);
    }
    return poses;
  }

  // Each .strip: exactly its method's key poses (data-frames, analysed frames), labelled with
  // the file frame and time, drawn as in report::key_poses_svg: one camera and one floor (the
  // lowest point of any pose of the clip) for every strip, each figure centred on its root. A
  // long strip scrolls as a timeline; only the figures in view are drawn.
  function drawStrips(D) {
    var poses = decodePoses(D), J = D.parents.length, U = D.units_per_height, index = {};
    D.frames.forEach(function (f, i) { index[f] = i; });
    var floor = Infinity, top = -Infinity;
    poses.forEach(function (row) {
      for (var j = 0; j < J; j++) { floor = Math.min(floor, row[3 * j + 1]); top = Math.max(top, row[3 * j + 1]); }
    });
    var cell = 96, labelH = 30, margin = 10, scale = cell * 0.85 / Math.max(U, top - floor);
    var ax = D.camera[0], az = D.camera[1], dpr = window.devicePixelRatio || 1;
    document.querySelectorAll(".strip").forEach(function (strip) {
      var figures = [];
      (strip.getAttribute("data-frames") || "").split(" ").forEach(function (t) {
        if (t === "" || !(Number(t) in index)) return;
        var fileFrame = Number(t) + D.first_frame;
        figures.push({ pose: poses[index[Number(t)]], label: fileFrame + " · " + (fileFrame / D.fps).toFixed(2) + " s" });
      });
      strip.setAttribute("data-labels", figures.map(function (f) { return f.label; }).join("|"));  // for tests
      strip.setAttribute("data-figures", String(figures.length));
      var view = strip.querySelector(".strip-view"), track = strip.querySelector(".track");
      var canvas = strip.querySelector("canvas"), colour = strip.getAttribute("data-colour") || "#333";
      var fullW = figures.length * cell + 2 * margin, fullH = cell + labelH;
      track.style.width = fullW + "px";
      track.style.height = fullH + "px";
      function draw() {
        var w = Math.min(fullW, view.clientWidth || fullW), left = Math.min(view.scrollLeft, fullW - w);
        if (canvas.width !== Math.round(w * dpr)) {
          canvas.width = Math.round(w * dpr);
          canvas.height = Math.round(fullH * dpr);
          canvas.style.width = w + "px";
          canvas.style.height = fullH + "px";
        }
        var ctx = canvas.getContext("2d");
        ctx.setTransform(dpr, 0, 0, dpr, -left * dpr, 0);
        ctx.clearRect(left, 0, w, fullH);
        var first = Math.max(0, Math.floor((left - margin) / cell)), last = Math.min(figures.length - 1, Math.floor((left + w - margin) / cell));
        ctx.font = "11px system-ui, sans-serif";
        ctx.textAlign = "center";
        ctx.lineCap = "round";
        for (var i = first; i <= last; i++) {
          var row = figures[i].pose, ox = margin + i * cell + cell / 2, oy = cell;
          var cx = ax * row[0] + az * row[2];
          ctx.strokeStyle = "#ccc";
          ctx.lineWidth = 1;
          ctx.beginPath();
          ctx.moveTo(ox - cell / 2 + 6, oy);
          ctx.lineTo(ox + cell / 2 - 6, oy);
          ctx.stroke();
          ctx.strokeStyle = colour;
          ctx.lineWidth = Math.max(1, cell / 60);
          ctx.beginPath();
          for (var j = 0; j < J; j++) {
            var p = D.parents[j];
            if (p < 0) continue;
            ctx.moveTo(ox + (ax * row[3 * p] + az * row[3 * p + 2] - cx) * scale, oy - (row[3 * p + 1] - floor) * scale);
            ctx.lineTo(ox + (ax * row[3 * j] + az * row[3 * j + 2] - cx) * scale, oy - (row[3 * j + 1] - floor) * scale);
          }
          ctx.stroke();
          ctx.fillStyle = "#444";
          ctx.fillText(figures[i].label, ox, oy + 17);
        }
        strip.setAttribute("data-drawn", figures.length ? first + "-" + last : "");
      }
      var pending = false;
      function redraw() {
        if (pending) return;
        pending = true;
        window.requestAnimationFrame(function () { pending = false; draw(); });
      }
      view.addEventListener("scroll", redraw);
      window.addEventListener("resize", redraw);
      draw();
    });
  }

  // The inverse of analysis::pack_positions (src/analysis/pack.hpp): `count` values in rows of
  // `width`, each predicted from the two rows before it (minus `reference`, when given), the
  // zigzag residuals bit-packed in blocks of 16 behind a 5-bit width. `wide`: values are not
  // int16 (bone vectors), so they come back as an Int32Array.
  function unpack(b64, count, width, reference, wide) {
    var bin = atob(b64), at = 0, buffer = 0, filled = 0, x = new Int32Array(count);
    function get(bits) {
      while (filled < bits) {
        if (at >= bin.length) throw new Error("playback data ends early");
        buffer |= bin.charCodeAt(at++) << filled;
        filled += 8;
      }
      var v = bits === 0 ? 0 : buffer & ((1 << bits) - 1);
      buffer >>>= bits;
      filled -= bits;
      return v;
    }
    for (var start = 0; start < count; start += 16) {
      var bits = get(5), end = Math.min(count, start + 16);
      for (var i = start; i < end; i++) {
        var z = get(bits), r = (z >>> 1) ^ -(z & 1);
        x[i] = r + (i < width ? 0 : i < 2 * width ? x[i - width] : 2 * x[i - width] - x[i - 2 * width]);
      }
    }
    if (wide) return x;
    var out = new Int16Array(count);
    for (var k = 0; k < count; k++) out[k] = x[k] + (reference ? reference[k] : 0);
    return out;
  }

  // Every stream of play/<slug>.js decoded: the original motion, each method's rebuild with its
  // own interpolation, and the same keys rebuilt with the other one (linear ↔ cubic).
  function decode(P) {
    var W = 3 * P.parents.length, N = P.frames;
    var original = unpack(P.original, N * W, W), rebuilt = {}, other = {}, refs = P.refs || {};
    // Each stream alone, or against the original or (the other curve) the method's own rebuild.
    function reference(kind, m) {
      var r = (refs[kind] || {})[m] || "original";
      return r === "none" ? null : r === "rebuilt" ? rebuilt[m] : original;
    }
    for (var m in P.rebuilt) rebuilt[m] = unpack(P.rebuilt[m], N * W, W, reference("rebuilt", m));
    for (var o in P.other || {}) other[o] = unpack(P.other[o], N * W, W, reference("other", o));
    return { original: original, rebuilt: rebuilt, other: other };
  }

  // The canvas and how a pose is drawn on it: one scale for the whole clip (the tallest extent
  // above the lowest point fills 80 %), seen from the clip's camera. A pose is drawn at a
  // position t between two stored samples (playing faster than the samples come) by linear
  // interpolation of the joint positions, so a player of few samples a second moves smoothly.
  function makeStage(P, canvas, original) {
    var J = P.parents.length, W = 3 * J, N = P.frames, ax = P.camera[0], az = P.camera[1], ctx = canvas.getContext("2d");
    var lo = Infinity, hi = -Infinity;
    for (var i = 1; i < original.length; i += 3) { lo = Math.min(lo, original[i]); hi = Math.max(hi, original[i]); }
    var scale = canvas.height * 0.8 / Math.max(P.units_per_height, hi - lo);
    var floorY = canvas.height - 30;
    function at(d, t, k) {  // coordinate k of sample position t (the last sample is not blended into the first)
      var a = Math.floor(t), w = t - a;
      if (w <= 0 || a + 1 >= N) return d[a * W + k];
      return d[a * W + k] + w * (d[(a + 1) * W + k] - d[a * W + k]);
    }
    function sx(d, t, j) { return ax * at(d, t, 3 * j) + az * at(d, t, 3 * j + 2); }
    function figure(d, t, cx, centre, colour) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = 3;
      ctx.lineCap = "round";
      ctx.beginPath();
      for (var j = 0; j < J; j++) {
        var p = P.parents[j];
        if (p < 0) continue;
        ctx.moveTo(cx + (sx(d, t, p) - centre) * scale, floorY - (at(d, t, 3 * p + 1) - lo) * scale);
        ctx.lineTo(cx + (sx(d, t, j) - centre) * scale, floorY - (at(d, t, 3 * j + 1) - lo) * scale);
      }
      ctx.stroke();
    }
    function ground(x0, x1, centre, cx) {
      ctx.strokeStyle = "#c9c9c4";
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(x0, floorY); ctx.lineTo(x1, floorY);
      // Ticks every half skeleton height, fixed in the world: they scroll as the clip travels.
      var step = P.units_per_height / 2;
      var first = Math.floor((centre - (cx - x0) / scale) / step) * step;
      for (var w = first; (w - centre) * scale + cx <= x1; w += step) {
        var x = (w - centre) * scale + cx;
        if (x >= x0) { ctx.moveTo(x, floorY); ctx.lineTo(x, floorY + 6); }
      }
      ctx.stroke();
    }
    return { ctx: ctx, sx: sx, figure: figure, ground: ground };
  }

  // Mean joint distance between a rebuild and the original at sample t, in skeleton heights.
  function frameError(P, original, d, t) {
    var J = P.parents.length, W = 3 * J, sum = 0;
    for (var j = 0; j < J; j++) {
      var dx = d[t * W + 3 * j] - original[t * W + 3 * j], dy = d[t * W + 3 * j + 1] - original[t * W + 3 * j + 1],
          dz = d[t * W + 3 * j + 2] - original[t * W + 3 * j + 2];
      sum += Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
    return sum / J / P.units_per_height;
  }

  function drawTimeline(P, timeline, keys, colour) {
    timeline.textContent = "";
    keys.forEach(function (k) {
      var i = document.createElement("i");
      i.style.left = (100 * (k / P.step) / Math.max(1, P.frames - 1)) + "%";
      i.style.background = colour;
      timeline.appendChild(i);
    });
    var b = document.createElement("b");
    b.id = "cursor";
    timeline.appendChild(b);
  }

  function start(P) {
    var N = P.frames, streams = decode(P), original = streams.original;
    var canvas = document.getElementById("stage"), stage = makeStage(P, canvas, original), ctx = stage.ctx;
    var playButton = document.getElementById("play"), scrub = document.getElementById("scrub");
    var counter = document.getElementById("frame"), errorText = document.getElementById("error");
    // No method menu when the site's player carries the original only (--player-methods none).
    var methodSelect = document.getElementById("method"), speedSelect = document.getElementById("speed");
    var interpSelect = document.getElementById("interp");
    var overlay = document.getElementById("overlay"), timeline = document.getElementById("timeline");
    var colours = {};
    document.querySelectorAll(".strip").forEach(function (s) {
      var sw = s.querySelector(".swatch");
      if (sw) colours[s.getAttribute("data-method")] = sw.style.background;
    });
    scrub.max = N - 1;
    var frame = 0, playing = false, last = 0, position = 0;

    // The rebuild shown: the method's own interpolation, or the other one at the same keys.
    function shown() {
      if (!methodSelect) return { method: "", data: null, interp: "" };
      var method = methodSelect.value, own = (P.interp || {})[method] || "linear";
      var useOther = interpSelect && interpSelect.value === "other" && streams.other[method];
      return { method: method, data: useOther ? streams.other[method] : streams.rebuilt[method],
               interp: useOther ? P.other_interp[method] : own };
    }
    // Draws the poses at `position` (a sample, or between two while playing); the counter, the
    // error and the slider show the sample at or before it.
    function draw() {
      var s = shown(), d = s.data, colour = colours[s.method] || "#d62728";
      ctx.clearRect(0, 0, canvas.width, canvas.height);
      var centre = stage.sx(original, position, 0);
      if (overlay.checked) {
        stage.ground(0, canvas.width, centre, canvas.width / 2);
        stage.figure(original, position, canvas.width / 2, centre, "rgba(51,51,51,0.85)");
        if (d) stage.figure(d, position, canvas.width / 2, centre, colour);
      } else {
        var half = canvas.width / 2;
        stage.ground(10, half - 10, centre, half / 2);
        stage.ground(half + 10, canvas.width - 10, centre, half + half / 2);
        stage.figure(original, position, half / 2, centre, "#333");
        if (d) stage.figure(d, position, half + half / 2, centre, colour);
        ctx.fillStyle = "#6b7280";
        ctx.font = "13px system-ui, sans-serif";
        ctx.fillText("original", 16, 22);
        if (d) ctx.fillText(s.method + " (rebuilt from key frames, " + s.interp + ")", half + 16, 22);
      }
      var fileFrame = P.first_frame + frame * P.step;
      counter.textContent = "frame " + fileFrame + " · " + (fileFrame / (P.fps * P.step)).toFixed(2) + " s";
      counter.setAttribute("data-frame", String(frame));
      if (d) {
        var e = frameError(P, original, d, frame);
        errorText.textContent = "error " + (100 * e).toFixed(2) + " % of height" +
            (P.cm_per_height > 0 ? " · " + (e * P.cm_per_height).toFixed(1) + " cm" : "");
      }
      scrub.value = frame;
      var cursor = document.getElementById("cursor");
      if (cursor) cursor.style.left = (100 * frame / Math.max(1, N - 1)) + "%";
    }
    function tick(now) {
      if (!playing) return;
      var dt = last ? (now - last) / 1000 : 0;
      last = now;
      position = (position + dt * P.fps * Number(speedSelect.value)) % N;
      frame = Math.floor(position);
      draw();
      window.requestAnimationFrame(tick);
    }
    // The interpolation choices of the selected method: its own (as indexed) and the other one.
    function fillInterp(method) {
      if (!interpSelect) return;
      interpSelect.textContent = "";
      var own = document.createElement("option");
      own.value = "own";
      own.textContent = ((P.interp || {})[method] || "linear") + " (as indexed)";
      interpSelect.appendChild(own);
      if (streams.other[method]) {
        var other = document.createElement("option");
        other.value = "other";
        other.textContent = P.other_interp[method];
        interpSelect.appendChild(other);
      }
    }
    playButton.addEventListener("click", function () {
      playing = !playing;
      playButton.textContent = playing ? "❚❚ pause" : "▶ play";
      last = 0;
      position = frame;
      if (playing) window.requestAnimationFrame(tick);
    });
    scrub.addEventListener("input", function () { frame = Number(scrub.value); position = frame; draw(); });
    function selectMethod() {
      var method = methodSelect.value;
      drawTimeline(P, timeline, P.keys[method] || [], colours[method] || "#d62728");
      fillInterp(method);
      document.getElementById("rebuilt-swatch").style.background = colours[method] || "#d62728";
      document.getElementById("rebuilt-name").textContent = method + " rebuilt";
      draw();
    }
    if (interpSelect) interpSelect.addEventListener("change", draw);
    overlay.addEventListener("change", draw);
    if (methodSelect) {
      methodSelect.addEventListener("change", selectMethod);
      selectMethod();
    } else {
      drawTimeline(P, timeline, [], "#d62728");
      draw();
    }
    // For the browser tests: show the poses at a sample position, as playing does.
    window.MKF_PLAYER = { seek: function (t) { position = Math.max(0, Math.min(N - 1, t)); frame = Math.floor(position); draw(); } };
    root.setAttribute("data-ready", "true");
  }
})();
