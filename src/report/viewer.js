// The animated kinematics view of report.html: side, front and top views of
// the recorded motion on canvas. Ellipsoids are drawn as their exact
// orthographic silhouettes (the ellipse whose quadratic form is the upper 2×2
// block of Qᵀ R diag(a²) Rᵀ Q for the view basis Q), meshes as filled
// triangles, infinite planes seen edge-on as lines. Data: #animation-data.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('animation-data').textContent);
  var n = data.times.length;
  var VIEWS = [
    { id: 'side', u: [1, 0, 0], v: [0, 0, 1], d: [0, 1, 0] },
    { id: 'front', u: [0, 1, 0], v: [0, 0, 1], d: [-1, 0, 0] },
    { id: 'top', u: [1, 0, 0], v: [0, 1, 0], d: [0, 0, -1] }
  ];
  var COLOURS = { body: '#5c82b4', bodyEdge: '#1e325a', surf: '#bebebe', surfEdge: '#8c8c8c',
                  touch: '#eb6e14', touched: '#f5be8c', belt: '#141414', mark: '#e000e0' };
  var MAX_W = 640, MAX_H = 420, MARGIN = 0.12;

  function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  // Quaternion [w, x, y, z] rotating vector p.
  function rotate(q, p) {
    var w = q[0], x = q[1], y = q[2], z = q[3];
    var tx = 2 * (y * p[2] - z * p[1]), ty = 2 * (z * p[0] - x * p[2]), tz = 2 * (x * p[1] - y * p[0]);
    return [p[0] + w * tx + (y * tz - z * ty), p[1] + w * ty + (z * tx - x * tz), p[2] + w * tz + (x * ty - y * tx)];
  }
  function qmul(a, b) {
    return [a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
            a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
            a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
            a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]];
  }
  function conj(q) { return [q[0], -q[1], -q[2], -q[3]]; }
  // Frame pose k at instant i: {t: [x, y, z], q: [w, x, y, z]}.
  function framePose(i, k) {
    var p = data.poses[i], o = 7 * k;
    return { t: [p[o], p[o + 1], p[o + 2]], q: [p[o + 3], p[o + 4], p[o + 5], p[o + 6]] };
  }
  function apply(pose, p) {
    var r = rotate(pose.q, p);
    return [r[0] + pose.t[0], r[1] + pose.t[1], r[2] + pose.t[2]];
  }
  // World centre and rotation of ellipsoid surface s at instant i.
  function ellipsoidPose(s, i) {
    var f = framePose(i, s.frame), l = s.local;
    return { c: apply(f, [l[0], l[1], l[2]]), q: qmul(f.q, [l[3], l[4], l[5], l[6]]) };
  }
  // Silhouette of an ellipsoid in a view: centre, radii and angle (screen units).
  function silhouette(s, i, view) {
    var e = ellipsoidPose(s, i), qi = conj(e.q);
    var ru = rotate(qi, view.u), rv = rotate(qi, view.v), a = s.axes;
    var s11 = 0, s12 = 0, s22 = 0;
    for (var k = 0; k < 3; k++) {
      var a2 = a[k] * a[k];
      s11 += a2 * ru[k] * ru[k]; s12 += a2 * ru[k] * rv[k]; s22 += a2 * rv[k] * rv[k];
    }
    var m = 0.5 * (s11 + s22), r = Math.sqrt(0.25 * (s11 - s22) * (s11 - s22) + s12 * s12);
    return { x: dot(e.c, view.u), y: dot(e.c, view.v), depth: dot(e.c, view.d),
             r1: Math.sqrt(m + r), r2: Math.sqrt(Math.max(m - r, 0)),
             angle: 0.5 * Math.atan2(2 * s12, s11 - s22) };
  }

  // Windows: the bodies' extent over the whole run, plus a margin.
  VIEWS.forEach(function (view) {
    var lo = [Infinity, Infinity], hi = [-Infinity, -Infinity];
    data.surfaces.forEach(function (s) {
      if (!s.body || s.kind !== 'ellipsoid') return;
      for (var i = 0; i < n; i += Math.max(1, Math.floor(n / 100))) {
        var e = silhouette(s, i, view);
        lo = [Math.min(lo[0], e.x - e.r1), Math.min(lo[1], e.y - e.r1)];
        hi = [Math.max(hi[0], e.x + e.r1), Math.max(hi[1], e.y + e.r1)];
      }
    });
    view.lo = [lo[0] - MARGIN, lo[1] - MARGIN];
    view.hi = [hi[0] + MARGIN, hi[1] + MARGIN];
  });
  // One scale (pixels per metre) for all views.
  var scale = Infinity;
  VIEWS.forEach(function (view) {
    scale = Math.min(scale, MAX_W / (view.hi[0] - view.lo[0]), MAX_H / (view.hi[1] - view.lo[1]));
  });
  VIEWS.forEach(function (view) {
    view.canvas = document.getElementById('view-' + view.id);
    view.canvas.width = Math.ceil((view.hi[0] - view.lo[0]) * scale);
    view.canvas.height = Math.ceil((view.hi[1] - view.lo[1]) * scale);
    view.ctx = view.canvas.getContext('2d');
  });
  function px(view, x, y) { return [(x - view.lo[0]) * scale, (view.hi[1] - y) * scale]; }

  function drawView(view, i) {
    var ctx = view.ctx, touching = {};
    data.touching[i].forEach(function (k) { touching[k] = true; });
    ctx.clearRect(0, 0, view.canvas.width, view.canvas.height);
    ctx.lineJoin = 'round';
    // Surfaces that are not bodies.
    data.surfaces.forEach(function (s, k) {
      if (s.body) return;
      var colour = touching[k] ? COLOURS.touched : COLOURS.surf;
      if (s.kind === 'mesh') {
        var f = framePose(i, s.frame), v = s.vertices, t = s.triangles, pts = [];
        for (var j = 0; j < v.length; j += 3) {
          var w = apply(f, [v[j], v[j + 1], v[j + 2]]);
          pts.push(px(view, dot(w, view.u), dot(w, view.v)));
        }
        ctx.fillStyle = colour; ctx.strokeStyle = colour; ctx.lineWidth = 0.6;
        for (j = 0; j < t.length; j += 3) {
          ctx.beginPath();
          ctx.moveTo(pts[t[j]][0], pts[t[j]][1]);
          ctx.lineTo(pts[t[j + 1]][0], pts[t[j + 1]][1]);
          ctx.lineTo(pts[t[j + 2]][0], pts[t[j + 2]][1]);
          ctx.closePath(); ctx.fill(); ctx.stroke();
        }
      } else if (s.kind === 'plane') {
        // Seen edge-on: the line n·s = k on screen.
        if (Math.abs(dot(s.normal, view.d)) > 1e-9) return;
        var nu = dot(s.normal, view.u), nv = dot(s.normal, view.v), kk = dot(s.normal, s.point);
        var a, b;
        if (Math.abs(nv) >= Math.abs(nu)) {
          a = px(view, view.lo[0], (kk - nu * view.lo[0]) / nv); b = px(view, view.hi[0], (kk - nu * view.hi[0]) / nv);
        } else {
          a = px(view, (kk - nv * view.lo[1]) / nu, view.lo[1]); b = px(view, (kk - nv * view.hi[1]) / nu, view.hi[1]);
        }
        ctx.strokeStyle = COLOURS.surfEdge; ctx.lineWidth = 3;
        ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
      } else {
        drawEllipse(ctx, view, silhouette(s, i, view), colour, COLOURS.surfEdge);
      }
    });
    // Bodies, far ones first.
    var bodies = [];
    data.surfaces.forEach(function (s, k) {
      if (s.body && s.kind === 'ellipsoid') bodies.push({ e: silhouette(s, i, view), k: k });
    });
    bodies.sort(function (a, b) { return b.e.depth - a.e.depth; });
    bodies.forEach(function (b) {
      drawEllipse(ctx, view, b.e, touching[b.k] ? COLOURS.touch : COLOURS.body, COLOURS.bodyEdge);
    });
    // Belts.
    ctx.strokeStyle = COLOURS.belt; ctx.lineWidth = 3;
    data.belts[i].forEach(function (b) {
      ctx.beginPath();
      for (var j = 0; j < b.length; j += 3) {
        var p = px(view, b[j] * view.u[0] + b[j + 1] * view.u[1] + b[j + 2] * view.u[2],
                   b[j] * view.v[0] + b[j + 1] * view.v[1] + b[j + 2] * view.v[2]);
        if (j === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
      }
      ctx.stroke();
    });
    // Position sensors: 3 × 3 pixel squares centred on the point.
    var drawn = {};
    ctx.fillStyle = COLOURS.mark;
    for (var m = 0; m < data.marker_names.length; m++) {
      var q = data.markers[i].slice(3 * m, 3 * m + 3), p = px(view, dot(q, view.u), dot(q, view.v));
      var cx = Math.floor(p[0]), cy = Math.floor(p[1]);
      ctx.fillRect(cx - 1, cy - 1, 3, 3);
      drawn[data.marker_names[m]] = [cx + 0.5, cy + 0.5];
    }
    // 0.5 m scale bar.
    var bar = 0.5 * scale, y = view.canvas.height - 10, x1 = view.canvas.width - 10;
    ctx.strokeStyle = '#000'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(x1 - bar, y); ctx.lineTo(x1, y); ctx.stroke();
    ctx.fillStyle = '#000'; ctx.font = '12px sans-serif'; ctx.textAlign = 'center';
    ctx.fillText('0.5 m', x1 - bar / 2, y - 5);
    return drawn;
  }
  function drawEllipse(ctx, view, e, fill, edge) {
    var c = px(view, e.x, e.y);
    ctx.beginPath();
    ctx.ellipse(c[0], c[1], Math.max(e.r1 * scale, 0.5), Math.max(e.r2 * scale, 0.5), -e.angle, 0, 2 * Math.PI);
    ctx.fillStyle = fill; ctx.fill();
    ctx.strokeStyle = edge; ctx.lineWidth = 1; ctx.stroke();
  }

  var slider = document.getElementById('slider'), clock = document.getElementById('clock');
  var play = document.getElementById('play'), rate = document.getElementById('rate');
  var probe = document.getElementById('viewer-probe');
  slider.max = n - 1;
  var current = 0;
  function show(i) {
    current = Math.max(0, Math.min(n - 1, i));
    slider.value = current;
    clock.textContent = (1000 * data.times[current]).toFixed(1) + ' ms';
    var state = { index: current, time: data.times[current], scale: scale, views: {} };
    VIEWS.forEach(function (view) {
      var markers = drawView(view, current), r = view.canvas.getBoundingClientRect();
      state.views[view.id] = { lo: view.lo, hi: view.hi, left: r.left + window.scrollX + 1,
                               top: r.top + window.scrollY + 1, markers: markers };
    });
    probe.textContent = JSON.stringify(state);
  }
  slider.addEventListener('input', function () { show(parseInt(slider.value, 10)); });
  document.getElementById('back').addEventListener('click', function () { show(current - 1); });
  document.getElementById('fwd').addEventListener('click', function () { show(current + 1); });
  // Playback: simulated time advances at the chosen fraction of real time.
  var timer = null, last = 0, simTime = 0;
  function tick(now) {
    simTime += (now - last) / 1000 * parseFloat(rate.value); last = now;
    var i = current;
    while (i < n - 1 && data.times[i + 1] <= simTime) i++;
    show(i);
    if (i === n - 1) stop();
    if (timer !== null) timer = requestAnimationFrame(tick);
  }
  function stop() { if (timer !== null) cancelAnimationFrame(timer); timer = null; play.textContent = 'play'; }
  play.addEventListener('click', function () {
    if (timer !== null) { stop(); return; }
    if (current === n - 1) show(0);
    simTime = data.times[current];
    play.textContent = 'pause'; last = performance.now(); timer = requestAnimationFrame(tick);
  });
  // Jump buttons for the key events.
  var events = document.getElementById('events');
  data.events.forEach(function (ev) {
    var b = document.createElement('button');
    b.textContent = ev[0] + ' ' + (1000 * ev[1]).toFixed(1) + ' ms';
    b.addEventListener('click', function () { show(nearest(ev[1])); });
    events.appendChild(b);
  });
  function nearest(t) {
    var best = 0;
    for (var i = 1; i < n; i++) if (Math.abs(data.times[i] - t) < Math.abs(data.times[best] - t)) best = i;
    return best;
  }
  // `#t=0.0876` in the address opens the view at that time (s), by moving
  // the slider there as a reader would.
  var m = /t=([0-9.eE+-]+)/.exec(window.location.hash);
  show(0);
  if (m) {
    slider.value = nearest(parseFloat(m[1]));
    slider.dispatchEvent(new Event('input'));
  }
})();
