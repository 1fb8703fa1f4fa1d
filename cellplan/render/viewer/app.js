/* cellplan cycle viewer: the cell's glTF (inlined) played over the simulated run. Contract: #t=SECONDS opens at that
   time, paused; <body data-ready="1"> once the first frame is drawn; data-duration is the run's length (s). */
(function () {
  "use strict";
  var C = window.CELLPLAN3, THREE = C.THREE;
  var data = JSON.parse(document.getElementById("cellplan-data").textContent);
  var body = document.body;
  body.dataset.duration = String(data.duration);
  var view = document.getElementById("view");

  function el(tag, attrs, parent) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) { if (k === "text") e.textContent = attrs[k]; else e.setAttribute(k, attrs[k]); }
    if (parent) parent.appendChild(e);
    return e;
  }
  var panel = el("div", {id: "panel"}, body), tip = el("div", {id: "tip"}, body), bar = el("div", {id: "bar"}, body);
  var playBtn = el("button", {text: "play", title: "play / pause (space)"}, bar);
  var periodBtn = el("button", {text: "steady period", title: "loop one steady cycle period"}, bar);
  var allBtn = el("button", {text: "whole run", title: "play the whole run"}, bar);
  var track = el("div", {id: "track"}, bar);
  var slider = el("input", {id: "slider", type: "range", min: "0", max: String(data.duration), step: "0.001", value: "0"}, track);
  var marks = el("div", {id: "marks"}, track);
  var timeLbl = el("div", {id: "time"}, bar);
  if (!data.period) periodBtn.disabled = true;

  // --- three.js scene, Z up (the cell's world frame, metres)
  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  view.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f4f2);
  var camera = new THREE.PerspectiveCamera(45, 1, 0.01, 500);
  camera.up.set(0, 0, 1);
  var controls = new C.OrbitControls(camera, renderer.domElement);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  var sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(4, -6, 10);
  scene.add(sun);

  function resize() {
    var w = view.clientWidth || 800, h = view.clientHeight || 600;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + "px"; renderer.domElement.style.height = h + "px";
    camera.aspect = w / h; camera.updateProjectionMatrix();
    draw();
  }

  var mixer = null, shown = 0, playing = false, loop = [0, data.duration], named = [], markers = [];
  var contactMat = new THREE.MeshBasicMaterial({color: 0xdd0000});

  function draw() { renderer.render(scene, camera); }

  function fmt(t) { return t.toFixed(3) + " s"; }

  function entryAt(lane, t) {
    var best = null;
    for (var i = 0; i < data.entries.length; i++) {
      var e = data.entries[i];
      if (e[0] === lane && e[5] <= t && t < e[6]) { if (!best || e[3] !== "wait") best = e; }
    }
    return best;
  }

  function esc(s) { return String(s).replace(/[&<>"]/g, function (c) { return {"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;"}[c]; }); }

  function updatePanel(t) {
    var h = "<h1>" + esc(data.cell || "cell") + "</h1>";
    h += "<div>t = " + fmt(t) + (data.cycle_time ? " &middot; cycle " + data.cycle_time.toFixed(3) + " s" : "") +
      (data.takt ? " &middot; takt " + data.takt.toFixed(3) + " s" : "") + "</div><table>";
    data.robots.forEach(function (r) {
      var e = entryAt(r, t);
      var what = !e ? "stands still" : e[3] === "wait" ? '<span class="wait">waits: ' + esc(e[7] || e[2]) + "</span>"
        : esc(e[2]) + (e[1] ? " &middot; task " + esc(e[1]) : "") + " &middot; unit " + e[4];
      h += "<tr><td><b>" + esc(r) + "</b></td><td>" + what + "</td></tr>";
    });
    h += "</table>";
    var cs = data.closest;
    if (cs) {
      var k = Math.round((t - cs.t0) / cs.step);
      if (k >= 0 && k < cs.mm.length && cs.pair[k] >= 0) {
        var p = cs.pairs[cs.pair[k]];
        h += "<div>closest: " + esc(p[0]) + " &harr; " + esc(p[1]) + " " + cs.mm[k].toFixed(1) + " mm</div>";
      }
    }
    var near = data.contacts.filter(function (c) { return Math.abs(c.t - t) < 0.5; });
    near.forEach(function (c) {
      h += '<div class="bad">' + (c.kind === "zone" ? "zone entry" : "contact") + " at " + fmt(c.t) + ": " +
        esc(c.a) + " &harr; " + esc(c.b) + "</div>";
    });
    if (data.contacts.length && !near.length) h += "<div>" + data.contacts.length + " contact(s) marked on the timeline</div>";
    if (data.mode === "certified") h += "<div>" + (data.certified ? "certified collision-free" : "not certified") + "</div>";
    panel.innerHTML = h;
  }

  function show(t) {
    shown = Math.max(0, Math.min(data.duration, t));
    if (mixer) mixer.setTime(shown);
    markers.forEach(function (m) { var d = Math.abs(m.userData.t - shown); m.scale.setScalar(d < 0.5 ? 1.6 : 0.8); });
    slider.value = String(shown);
    timeLbl.textContent = fmt(shown) + " / " + data.duration.toFixed(1) + " s";
    updatePanel(shown);
    draw();
  }

  function setPlaying(p) { playing = p; playBtn.textContent = p ? "pause" : "play"; last = null; }
  var last = null;
  function tick(now) {
    if (playing) {
      if (last !== null) {
        var t = shown + (now - last) / 1000;
        if (t > loop[1] || t < loop[0]) t = loop[0];
        show(t);
      }
      last = now;
    }
    requestAnimationFrame(tick);
  }

  function hashTime() {
    var m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(location.hash || "");
    return m ? parseFloat(m[1]) : null;
  }

  // timeline marks over the slider's span (the whole run, or one steady period): the period, contacts, seconds
  function layoutMarks() {
    var lo = loop[0], span = Math.max(loop[1] - loop[0], 1e-9);
    function at(t) { return (100 * (t - lo) / span) + "%"; }
    marks.innerHTML = "";
    if (data.period) {
      var ps = el("span", {"class": "period", title: "steady period"}, marks);
      ps.style.left = at(Math.max(data.period[0], lo));
      ps.style.width = (100 * (Math.min(data.period[1], loop[1]) - Math.max(data.period[0], lo)) / span) + "%";
    }
    data.contacts.forEach(function (c) {
      if (c.t < lo || c.t > loop[1]) return;
      var s = el("span", {title: (c.kind === "zone" ? "zone entry " : "contact ") + c.a + " / " + c.b + " at " + fmt(c.t)}, marks);
      s.style.left = at(c.t);
      s.addEventListener("click", function () { setPlaying(false); show(c.t); });
    });
    var step = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000].filter(function (x) { return span / x <= 10; })[0] || 1000;
    for (var t = Math.ceil(lo / step) * step; t <= loop[1] + 1e-9; t += step) {
      var k = el("i", {"class": "tick", text: String(+t.toFixed(1))}, marks);
      k.style.left = at(t);
    }
    slider.min = String(lo); slider.max = String(loop[1]);
  }
  layoutMarks();

  playBtn.addEventListener("click", function () { setPlaying(!playing); });
  periodBtn.addEventListener("click", function () { loop = data.period.slice(); layoutMarks(); show(loop[0]); setPlaying(true); });
  allBtn.addEventListener("click", function () { loop = [0, data.duration]; layoutMarks(); show(shown); setPlaying(true); });
  slider.addEventListener("input", function () { setPlaying(false); show(parseFloat(slider.value)); });
  window.addEventListener("keydown", function (e) { if (e.code === "Space") { setPlaying(!playing); e.preventDefault(); } });
  window.addEventListener("hashchange", function () { var t = hashTime(); if (t !== null) { setPlaying(false); show(t); } });
  window.addEventListener("resize", resize);
  controls.addEventListener("change", draw);

  var ray = new THREE.Raycaster(), mouse = new THREE.Vector2();
  renderer.domElement.addEventListener("mousemove", function (ev) {
    var r = renderer.domElement.getBoundingClientRect();
    mouse.x = ((ev.clientX - r.left) / r.width) * 2 - 1;
    mouse.y = -((ev.clientY - r.top) / r.height) * 2 + 1;
    ray.setFromCamera(mouse, camera);
    var hit = ray.intersectObjects(named, true).filter(function (h) { return h.object.visible && h.object.getWorldScale(new THREE.Vector3()).x > 0; })[0];
    var o = hit && hit.object;
    while (o && !(o.userData && o.userData.name)) o = o.parent;
    if (o) { tip.style.display = "block"; tip.textContent = o.userData.name; tip.style.left = (ev.clientX + 12) + "px"; tip.style.top = (ev.clientY + 8) + "px"; }
    else tip.style.display = "none";
  });

  function b64(s) {
    var bin = atob(s), out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out.buffer;
  }

  new C.GLTFLoader().parse(b64(document.getElementById("cellplan-glb").textContent.trim()), "", function (gltf) {
    var root = gltf.scene, lambert = {};
    scene.add(root);
    root.traverse(function (o) {
      if (o.isMesh) {  // Lambert: a cheaper shader than glTF's PBR (software rendering draws it in time)
        var m = o.material, lm = lambert[m.uuid];
        if (!lm) {
          lm = lambert[m.uuid] = new THREE.MeshLambertMaterial({color: m.color, opacity: m.opacity, flatShading: true,
            transparent: m.transparent, side: m.side, depthWrite: !m.transparent});
        }
        o.material = lm;
        if (lm.transparent) o.renderOrder = 2;
      }
      if (o.userData && o.userData.name) named.push(o);
    });
    if (gltf.animations.length) {
      mixer = new THREE.AnimationMixer(root);
      mixer.clipAction(gltf.animations[0]).play();
      mixer.setTime(0);
    }
    data.contacts.forEach(function (c) {
      if (!c.point) return;
      var m = new THREE.Mesh(new THREE.SphereGeometry(0.02, 16, 12), contactMat);
      m.position.set(c.point[0], c.point[1], c.point[2]);
      m.userData = {t: c.t, name: (c.kind === "zone" ? "zone entry " : "contact ") + c.a + " / " + c.b + " at " + fmt(c.t)};
      scene.add(m); markers.push(m); named.push(m);
    });
    var box = new THREE.Box3().setFromObject(root);
    var size = box.getSize(new THREE.Vector3()), centre = box.getCenter(new THREE.Vector3());
    var span = Math.max(size.x, size.y, size.z, 1);
    var grid = new THREE.GridHelper(Math.ceil(span * 2), Math.ceil(span * 2), 0xaaaaaa, 0xdddddd);
    grid.rotation.x = Math.PI / 2; grid.position.set(centre.x, centre.y, 0);
    scene.add(grid);
    var floor = new THREE.Mesh(new THREE.PlaneGeometry(span * 2, span * 2), new THREE.MeshStandardMaterial({color: 0xe6e6e1}));
    floor.position.set(centre.x, centre.y, -0.002); floor.userData = {name: "floor"};
    scene.add(floor);
    controls.target.copy(centre);
    camera.position.set(centre.x + span * 0.65, centre.y - span * 0.95, centre.z + span * 0.7);
    controls.update();
    // for tests and scripts: the shown time, and the screen rectangle (CSS px) of the bodies whose names start with
    // a prefix ("left/": a robot's links, gripper and parts)
    window.cellplanViewer = {
      time: function () { return shown; },
      screenBox: function (prefix) {
        var b = new THREE.Box3();
        root.updateMatrixWorld(true);
        named.forEach(function (o) {
          if (String(o.userData.name).indexOf(prefix) === 0) b.expandByObject(o);
        });
        if (b.isEmpty()) return null;
        var r = renderer.domElement.getBoundingClientRect(), xs = [], ys = [];
        for (var i = 0; i < 8; i++) {
          var v = new THREE.Vector3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z).project(camera);
          xs.push(r.left + (v.x + 1) / 2 * r.width); ys.push(r.top + (1 - v.y) / 2 * r.height);
        }
        return [Math.min.apply(null, xs), Math.min.apply(null, ys), Math.max.apply(null, xs), Math.max.apply(null, ys)];
      }
    };
    var t0 = hashTime();
    resize();
    show(t0 === null ? 0 : t0);
    requestAnimationFrame(function () {
      draw();
      body.dataset.readyMs = String(Math.round(performance.now()));  // since the navigation started
      body.dataset.ready = "1";
      if (t0 === null) setPlaying(true);
      requestAnimationFrame(tick);
    });
  }, function (err) {
    panel.textContent = "cannot read the cell's geometry: " + err;
    body.dataset.ready = "error";
  });
})();
