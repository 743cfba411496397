// The animation of report.html (inlined by report.py): the robot drawn from the log as a
// stick figure in SVG, a time slider, play/pause, speed, and the events on the time axis.
// Query string: ?t=SECONDS shows that time; ?run=NAME picks a trajectory; ?selftest runs the
// checks of tests/browser (the frame draws with finite coordinates, moving the slider
// changes it, no resource was fetched) and writes them as JSON into <pre id="selftest">.
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("monopod-data").textContent);
  var query = new URLSearchParams(window.location.search);
  if (!data) {
    if (query.has("selftest")) report({animation: false});
    return;
  }
  var NS = "http://www.w3.org/2000/svg";
  var scene = document.getElementById("scene");
  var eventsSvg = document.getElementById("events");
  var slider = document.getElementById("slider");
  var timeLabel = document.getElementById("time");
  var playButton = document.getElementById("play");
  var speedSelect = document.getElementById("speed");
  var runSelect = document.getElementById("run");
  var W = 800, H = 420;
  var g = data.geometry;
  var palette = {touchdown: "#1f77b4", liftoff: "#d62728", takeoff: "#d62728", spring_failure: "#9467bd",
                 pole_switch: "#2ca02c"};
  var extraColors = ["#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f", "#17becf", "#bcbd22"];

  function num(v, fallback) { return (typeof v === "number" && isFinite(v)) ? v : fallback; }
  // The robot's size [m]: sets the scale of the scene.
  var size = data.kind === "dip" ? num(g.l1, 0.5) + num(g.l2, 0.5) + num(g.l3, 0.5)
           : data.kind === "frank" ? num(g.l0, 0.5) + 2 * num(g.l1, 0.16) : 1.5;
  var ppm = H / (1.5 * size);  // pixels per metre

  var traj = null, cols = null, frames = 0, camera = 0, forceScale = 0;

  function el(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    (parent || scene).appendChild(e);
    return e;
  }
  function fmt(v) { return (Math.round(v * 100) / 100).toString(); }
  // World (m, y up, camera-centred x) to screen pixels.
  function sx(x) { return fmt(W / 2 + (x - camera) * ppm); }
  function sy(y) { return fmt(H - 0.25 * size * ppm - y * ppm); }
  function line(a, b, cls, width, color) {
    return el("line", {x1: sx(a[0]), y1: sy(a[1]), x2: sx(b[0]), y2: sy(b[1]), "class": cls,
                       stroke: color || "#333", "stroke-width": width, "stroke-linecap": "round"});
  }
  function add(a, b, k) { return [a[0] + k * b[0], a[1] + k * b[1]]; }
  // A spring from a to b: a zigzag of `coils` teeth whose pitch follows the length |b - a|.
  function spring(a, b, width, coils) {
    var d = [b[0] - a[0], b[1] - a[1]], len = Math.hypot(d[0], d[1]) || 1e-9;
    var u = [d[0] / len, d[1] / len], n = [-u[1], u[0]];
    var pts = [a], lead = 0.1;
    for (var i = 0; i <= 2 * coils; i++) {
      var s = lead + (1 - 2 * lead) * i / (2 * coils), side = (i === 0 || i === 2 * coils) ? 0 : (i % 2 ? 1 : -1);
      pts.push(add(add(a, d, s), n, side * width));
    }
    pts.push(b);
    var dstr = pts.map(function (p, i) { return (i ? "L" : "M") + sx(p[0]) + " " + sy(p[1]); }).join(" ");
    return el("path", {d: dstr, "class": "spring", fill: "none", stroke: "#c60", "stroke-width": 2});
  }
  function joint(p, r, cls) {
    return el("circle", {cx: sx(p[0]), cy: sy(p[1]), r: r, "class": cls, fill: "#fff", stroke: "#333",
                         "stroke-width": 2});
  }
  function arrow(p, f) {
    var mag = Math.hypot(f[0], f[1]);
    if (!(mag > 0) || !(forceScale > 0)) return;
    var tip = add(p, f, forceScale);
    line(p, tip, "force", 2.5, "#d00");
    var u = [f[0] / mag, f[1] / mag], n = [-u[1], u[0]], head = 0.04 * size;
    var b1 = add(add(tip, u, -head), n, 0.5 * head), b2 = add(add(tip, u, -head), n, -0.5 * head);
    el("path", {d: "M" + sx(tip[0]) + " " + sy(tip[1]) + " L" + sx(b1[0]) + " " + sy(b1[1]) + " L" + sx(b2[0]) +
                " " + sy(b2[1]) + " Z", "class": "force", fill: "#d00"});
  }
  function ground() {
    line([camera - W / ppm, 0], [camera + W / ppm, 0], "ground", 2, "#555");
    var step = 0.1, first = Math.ceil((camera - W / (2 * ppm)) / step) * step;
    for (var x = first; x < camera + W / (2 * ppm); x += step)  // ticks: the camera follows the robot
      line([x, 0], [x - 0.03 * size, -0.04 * size], "ground-tick", 1, "#999");
  }
  function value(c, i, fallback) { return cols[c] ? num(cols[c][i], fallback) : fallback; }

  // The double inverted pendulum (robots/dip/springy_dip.hpp): foot p, leg e1 = (-sin q1, cos q1),
  // link 1 up to the spring, the spring to link 2's bottom at l1 + q2, hip at l1 + l2 + q2,
  // torso along e3 = (cos(q1 + q3), sin(q1 + q3)).
  function drawDip(i) {
    var p = [value("foot_x", i, 0), value("foot_y", i, 0)];
    var q1 = value("q1", i, 0), q2 = value("q2", i, 0), q3 = value("q3", i, 0);
    var l1 = num(g.l1, 0.5), l2 = num(g.l2, 0.5), l3 = num(g.l3, 0.5), s0 = 0.8 * l1;  // drawn rest length
    var e1 = [-Math.sin(q1), Math.cos(q1)], e3 = [Math.cos(q1 + q3), Math.sin(q1 + q3)];
    var a = add(p, e1, l1 - s0), b = add(p, e1, l1 + q2), h = add(p, e1, l1 + l2 + q2);
    camera = p[0];
    ground();
    line(p, a, "link link1", 5);
    spring(a, b, 0.02 * size, 7);
    line(b, h, "link link2", 5);
    line(h, add(h, e3, l3), "link link3", 7, "#246");
    joint(h, 5, "joint hip");
    joint(p, 4, "joint foot");
    arrow(p, [value("fx", i, 0), value("fy", i, 0)]);
  }
  // FRANK (robots/frank/frank.hpp): e(a) = (sin a, cos a); hip h = p + L e(theta); the main spring,
  // compressed by delta = l0 - L + La + c_main, between the foot's rod and the SEA's screw;
  // the body from the hip along e(phi), its CoM at l1.
  function drawFrank(i) {
    var p = [value("x", i, 0), value("y", i, 0)];
    var th = value("theta", i, 0), ph = value("phi", i, 0), L = value("L", i, 0.5), La = value("La", i, 0);
    var l0 = num(g.l0, 0.5), l1 = num(g.l1, 0.16), c = num(g.c_main, 0);
    var e = [Math.sin(th), Math.cos(th)], eb = [Math.sin(ph), Math.cos(ph)];
    var h = add(p, e, L), delta = l0 - L + La + c, rod = 0.35 * l0, s0 = 0.3 * l0;
    var a = add(p, e, rod), b = add(a, e, Math.max(0.02 * l0, s0 - delta));
    camera = p[0];
    ground();
    line(p, a, "link leg", 5);
    spring(a, b, 0.025 * size, 6);
    line(b, h, "link sea", 3, "#666");
    line(add(h, eb, -0.5 * l1), add(h, eb, 2 * l1), "link body", 10, "#246");
    joint(add(h, eb, l1), 4, "joint body-com");
    joint(h, 5, "joint hip");
    joint(p, 4, "joint foot");
    arrow(p, [value("fx", i, 0), value("fy", i, 0)]);
  }
  // The damped oscillator: a wall, the spring, the mass at x, the force tau on it.
  function drawOscillator(i) {
    var x = value("x", i, 0), wall = -1.0, box = 0.3;
    camera = 0.2;
    ground();
    line([wall, 0], [wall, 0.6], "wall", 4, "#555");
    spring([wall, 0.15], [x - box / 2, 0.15], 0.05, 8);
    el("rect", {x: sx(x - box / 2), y: sy(box), width: fmt(box * ppm), height: fmt(box * ppm), "class": "link mass",
                fill: "#cde", stroke: "#246", "stroke-width": 2});
    arrow([x + box / 2, 0.15], [value("tau", i, 0), 0]);
  }

  function draw(i) {
    while (scene.firstChild) scene.removeChild(scene.firstChild);
    if (data.kind === "dip") drawDip(i);
    else if (data.kind === "frank") drawFrank(i);
    else drawOscillator(i);
    var t = cols.t[i];
    timeLabel.textContent = "t = " + (typeof t === "number" ? t.toFixed(3) : "?") + " s";
    var t0 = cols.t[0], t1 = cols.t[frames - 1], cursor = eventsSvg.querySelector(".cursor");
    if (cursor) {
      var x = fmt(t1 > t0 ? (t - t0) / (t1 - t0) * W : 0);
      cursor.setAttribute("x1", x);
      cursor.setAttribute("x2", x);
    }
  }

  function colorOf(name, seen) {
    if (palette[name.replace(/[ -]/g, "_")]) return palette[name.replace(/[ -]/g, "_")];
    if (!(name in seen)) seen[name] = extraColors[Object.keys(seen).length % extraColors.length];
    return seen[name];
  }
  function drawEvents() {
    while (eventsSvg.firstChild) eventsSvg.removeChild(eventsSvg.firstChild);
    var t0 = cols.t[0], t1 = cols.t[frames - 1], seen = {}, names = {};
    el("line", {x1: 0, y1: 14, x2: W, y2: 14, stroke: "#bbb", "stroke-width": 1}, eventsSvg);
    traj.events.forEach(function (ev) {
      if (!(ev.t >= t0 && ev.t <= t1)) return;
      var x = fmt(t1 > t0 ? (ev.t - t0) / (t1 - t0) * W : 0), c = colorOf(ev.name, seen);
      var m = el("line", {x1: x, y1: 2, x2: x, y2: 26, stroke: c, "stroke-width": 2, "class": "event"}, eventsSvg);
      var title = document.createElementNS(NS, "title");
      title.textContent = ev.name + " at t = " + ev.t + " s";
      m.appendChild(title);
      names[ev.name] = c;
    });
    el("line", {x1: 0, y1: 0, x2: 0, y2: 28, stroke: "#000", "stroke-width": 1, "class": "cursor"}, eventsSvg);
    var legend = document.getElementById("legend");
    legend.textContent = "";
    Object.keys(names).forEach(function (n) {
      var s = document.createElement("span");
      s.style.color = names[n];
      s.style.marginRight = "1em";
      s.textContent = "\u2503 " + n;
      legend.appendChild(s);
    });
    if (!Object.keys(names).length) legend.textContent = "no events in this trajectory";
  }

  function select(k) {
    traj = data.trajectories[k];
    cols = traj.columns;
    frames = cols.t.length;
    var fmax = 0;
    for (var i = 0; i < frames; i++) fmax = Math.max(fmax, Math.hypot(value("fx", i, 0), value("fy", i, 0)),
                                                     Math.abs(value("tau", i, 0)));
    forceScale = fmax > 0 ? 0.5 * size / fmax : 0;  // the largest force: half the robot's size
    slider.max = frames - 1;
    slider.value = 0;
    drawEvents();
    draw(0);
  }
  function frameAt(t) {
    var lo = 0, hi = frames - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (cols.t[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  data.trajectories.forEach(function (tr, k) {
    var o = document.createElement("option");
    o.value = k;
    o.textContent = tr.name;
    runSelect.appendChild(o);
  });
  if (data.trajectories.length < 2) document.getElementById("runlabel").style.display = "none";
  runSelect.addEventListener("change", function () { stop(); select(+runSelect.value); });
  slider.addEventListener("input", function () { draw(+slider.value); });

  var playing = false, simTime = 0, lastWall = 0;
  function stop() { playing = false; playButton.textContent = "play"; }
  function tick(now) {
    if (!playing) return;
    simTime += (now - lastWall) / 1000 * parseFloat(speedSelect.value);
    lastWall = now;
    if (simTime >= cols.t[frames - 1]) { simTime = cols.t[frames - 1]; stop(); }
    var i = frameAt(simTime);
    slider.value = i;
    draw(i);
    if (playing) window.requestAnimationFrame(tick);
  }
  playButton.addEventListener("click", function () {
    if (playing) return stop();
    var i = +slider.value;
    if (i >= frames - 1) i = 0;
    simTime = cols.t[i];
    playing = true;
    playButton.textContent = "pause";
    lastWall = window.performance.now();
    window.requestAnimationFrame(tick);
  });

  var start = 0;
  if (query.has("run")) data.trajectories.forEach(function (tr, k) { if (tr.name === query.get("run")) start = k; });
  runSelect.value = start;
  select(start);
  if (query.has("t")) {
    var i0 = frameAt(parseFloat(query.get("t")));
    slider.value = i0;
    draw(i0);
  }

  if (query.has("selftest")) {
    var drawn = function () {
      return {markup: scene.innerHTML, links: scene.querySelectorAll(".link").length,
              springs: scene.querySelectorAll(".spring").length, grounds: scene.querySelectorAll(".ground").length,
              forces: scene.querySelectorAll(".force").length, label: timeLabel.textContent};
    };
    slider.value = 0;
    slider.dispatchEvent(new Event("input"));
    var a = drawn();
    slider.value = Math.floor(frames / 2);
    slider.dispatchEvent(new Event("input"));
    var b = drawn();
    report({animation: true, kind: data.kind, frames: frames, trajectories: data.trajectories.length,
            events: traj.events.length, event_markers: eventsSvg.querySelectorAll(".event").length,
            links: a.links, springs: a.springs, grounds: a.grounds, forces_mid: b.forces,
            finite: !/NaN|Infinity|undefined/.test(a.markup + b.markup), frame_changed: a.markup !== b.markup,
            label_changed: a.label !== b.label, label_mid: b.label});
  }

  function report(r) {
    var entries = (window.performance.getEntriesByType ? window.performance.getEntriesByType("resource") : []);
    r.fetched = entries.map(function (e) { return e.name; }).filter(function (n) { return n.indexOf("data:") !== 0; });
    var pre = document.createElement("pre");
    pre.id = "selftest";
    pre.textContent = JSON.stringify(r);
    document.body.appendChild(pre);
  }
})();
