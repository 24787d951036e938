/* gearlab datatips: hover a curve, marker or line of a figure for its values; drag over a chart to zoom
   into that rectangle, double-click or "Reset zoom" to go back. No network, no storage; the figures'
   SVG and the printed page are as without it (zoom is reset for printing). Each chart panel is a
   <g class="data"> naming its axes (data-x, data-y: "lo hi log px0 px1", data-xl, data-yl: labels);
   each curve, marker set or line in it is a <g class="series" data-name>. */
(function () {
  "use strict";
  var NS = "http://www.w3.org/2000/svg";
  var tip = document.createElement("div");
  tip.className = "gl-tip";
  tip.setAttribute("role", "status");
  tip.hidden = true;
  document.body.appendChild(tip);
  function axis(g, k) {
    var a = (g.getAttribute("data-" + k) || "").split(" ").map(Number);
    return a.length === 5 && a.every(isFinite) ? { lo: a[0], hi: a[1], log: a[2] === 1, p0: a[3], p1: a[4] } : null;
  }
  function value(a, p) {
    var u0 = a.log ? Math.log10(a.lo) : a.lo, u1 = a.log ? Math.log10(a.hi) : a.hi;
    var u = u0 + (p - a.p0) / (a.p1 - a.p0) * (u1 - u0);
    return a.log ? Math.pow(10, u) : u;
  }
  function fmt(v) {
    if (!isFinite(v)) return "–";
    var m = Math.abs(v);
    var s = m !== 0 && (m >= 1e6 || m < 1e-3) ? v.toExponential(3) : String(+v.toPrecision(5));
    return s.replace("-", "−");
  }
  function user(svg, x, y) {
    var m = svg.getScreenCTM();
    if (!m) return null;
    var p = svg.createSVGPoint();
    p.x = x;
    p.y = y;
    return p.matrixTransform(m.inverse());
  }
  function panels(svg) {
    return Array.prototype.map.call(svg.querySelectorAll("g.data"), function (g) {
      return { g: g, x: axis(g, "x"), y: axis(g, "y") };
    }).filter(function (p) { return p.x && p.y; });
  }
  /* Whether q is in the panel's frame (or within a pixel of it: a curve drawn along the edge). */
  function inside(p, q) {
    return q.x >= Math.min(p.x.p0, p.x.p1) - 1 && q.x <= Math.max(p.x.p0, p.x.p1) + 1 &&
      q.y >= Math.min(p.y.p0, p.y.p1) - 1 && q.y <= Math.max(p.y.p0, p.y.p1) + 1;
  }
  var cache = new WeakMap();
  function nearOnSegment(a, b, q) {
    var dx = b[0] - a[0], dy = b[1] - a[1], l = dx * dx + dy * dy;
    var t = l > 0 ? Math.max(0, Math.min(1, ((q.x - a[0]) * dx + (q.y - a[1]) * dy) / l)) : 0;
    return [a[0] + t * dx, a[1] + t * dy];
  }
  /* The nearest drawn point to q among the panel's series: a polyline's vertex, a marker's centre, the
     nearest point of a straight line. */
  function nearest(p, q) {
    var best = null, bd = Infinity;
    function consider(pt, name) {
      var d = Math.hypot(pt[0] - q.x, pt[1] - q.y);
      if (d < bd) { bd = d; best = { at: pt, name: name }; }
    }
    p.g.querySelectorAll("g.series").forEach(function (s) {
      var name = s.getAttribute("data-name") || "";
      s.querySelectorAll("polyline, circle, path[data-c], line").forEach(function (el) {
        var t = el.tagName.toLowerCase();
        if (t === "polyline") {
          var v = cache.get(el);
          if (!v) {
            v = el.getAttribute("points").trim().split(/\s+/).map(function (c) { return c.split(",").map(Number); });
            cache.set(el, v);
          }
          v.forEach(function (c) { consider(c, name); });
        } else if (t === "circle") {
          consider([+el.getAttribute("cx"), +el.getAttribute("cy")], name);
        } else if (t === "path") {
          consider(el.getAttribute("data-c").split(",").map(Number), name);
        } else {
          var a = ["x1", "y1"].map(function (k) { return +el.getAttribute(k); });
          var b = ["x2", "y2"].map(function (k) { return +el.getAttribute(k); });
          consider(nearOnSegment(a, b, q), name);
        }
      });
    });
    return best && { at: best.at, name: best.name, d: bd };
  }
  function label(svg, p, k) {
    var l = p.g.getAttribute("data-" + k + "l");
    if (l) return l;
    var all = svg.querySelectorAll("g.data[data-" + k + "l]:not([data-" + k + "l=''])");
    return all.length ? all[all.length - 1].getAttribute("data-" + k + "l") : k;
  }
  function line(text, cls) {
    var d = document.createElement("div");
    if (cls) d.className = cls;
    d.textContent = text;
    tip.appendChild(d);
  }
  function show(svg, e) {
    var q = user(svg, e.clientX, e.clientY), m = svg.getScreenCTM();
    var p = q && panels(svg).filter(function (p) { return inside(p, q); })[0];
    if (!p) { tip.hidden = true; return; }
    var hit = nearest(p, q), reach = 12 / (m.a || 1);
    while (tip.firstChild) tip.removeChild(tip.firstChild);
    var at = [q.x, q.y], dot = svg.querySelector("circle.gl-dot");
    if (hit && hit.d <= reach) {
      at = hit.at;
      if (hit.name) line(hit.name, "gl-name");
      if (!dot) {
        dot = document.createElementNS(NS, "circle");
        dot.setAttribute("class", "gl-dot");
        dot.setAttribute("r", "4");
        svg.appendChild(dot);
      }
      dot.setAttribute("cx", at[0]);
      dot.setAttribute("cy", at[1]);
    } else {
      if (dot) dot.remove();
      line("cursor", "gl-muted");
    }
    line(label(svg, p, "x") + ": " + fmt(value(p.x, at[0])));
    line(label(svg, p, "y") + ": " + fmt(value(p.y, at[1])));
    place(e);
  }
  function place(e) {
    tip.hidden = false;
    var w = tip.offsetWidth, h = tip.offsetHeight;
    var x = e.clientX + 14, y = e.clientY + 14;
    if (x + w > window.innerWidth - 4) x = Math.max(4, e.clientX - w - 14);
    if (y + h > window.innerHeight - 4) y = Math.max(4, e.clientY - h - 14);
    tip.style.left = x + "px";
    tip.style.top = y + "px";
  }
  function reset(svg) {
    var v = svg.getAttribute("data-viewbox");
    if (v) svg.setAttribute("viewBox", v);
    svg.classList.remove("gl-zoomed");
    var b = svg.parentNode.querySelector(".gl-reset");
    if (b) b.remove();
  }
  function zoom(svg, a, b) {
    if (!svg.getAttribute("data-viewbox")) svg.setAttribute("data-viewbox", svg.getAttribute("viewBox"));
    var x = Math.min(a.x, b.x), y = Math.min(a.y, b.y), w = Math.abs(a.x - b.x), h = Math.abs(a.y - b.y);
    svg.setAttribute("viewBox", [x, y, w, h].map(function (v) { return v.toFixed(2); }).join(" "));
    svg.classList.add("gl-zoomed");
    if (!svg.parentNode.querySelector(".gl-reset")) {
      var r = document.createElement("button");
      r.type = "button";
      r.className = "gl-reset";
      r.textContent = "Reset zoom";
      r.addEventListener("click", function () { reset(svg); });
      svg.parentNode.insertBefore(r, svg);
    }
  }
  document.querySelectorAll("figure svg.chart").forEach(function (svg) {
    var t = svg.querySelector("title");
    if (t) { svg.setAttribute("aria-label", t.textContent); t.remove(); }
    var start = null, box = null;
    svg.addEventListener("pointermove", function (e) {
      if (start && box) {
        var q = user(svg, e.clientX, e.clientY);
        if (!q) return;
        box.setAttribute("x", Math.min(start.x, q.x));
        box.setAttribute("y", Math.min(start.y, q.y));
        box.setAttribute("width", Math.abs(q.x - start.x));
        box.setAttribute("height", Math.abs(q.y - start.y));
      }
      show(svg, e);
    });
    svg.addEventListener("pointerleave", function () {
      tip.hidden = true;
      var dot = svg.querySelector("circle.gl-dot");
      if (dot) dot.remove();
    });
    svg.addEventListener("pointerdown", function (e) {
      if (e.pointerType !== "mouse" || e.button !== 0) return;
      var q = user(svg, e.clientX, e.clientY);
      if (!q || !panels(svg).some(function (p) { return inside(p, q); })) return;
      e.preventDefault();
      start = q;
      box = document.createElementNS(NS, "rect");
      box.setAttribute("class", "gl-box");
      svg.appendChild(box);
      try { svg.setPointerCapture(e.pointerId); } catch (_) { /* a pointer the page did not see go down */ }
    });
    svg.addEventListener("pointerup", function (e) {
      if (!start) return;
      var q = user(svg, e.clientX, e.clientY);
      var m = svg.getScreenCTM();
      if (q && m && Math.abs(q.x - start.x) * m.a > 8 && Math.abs(q.y - start.y) * m.d > 8) zoom(svg, start, q);
      if (box) box.remove();
      start = box = null;
    });
    svg.addEventListener("dblclick", function () { reset(svg); });
  });
  /* A matrix names each cell (row × column: value). */
  document.querySelectorAll("figure svg.matrix").forEach(function (svg) {
    var t = svg.querySelector("title");
    if (t) { svg.setAttribute("aria-label", t.textContent); t.remove(); }
    svg.addEventListener("pointermove", function (e) {
      var c = e.target.closest && e.target.closest("[data-tip]");
      if (!c) { tip.hidden = true; return; }
      while (tip.firstChild) tip.removeChild(tip.firstChild);
      line(c.getAttribute("data-tip"));
      place(e);
    });
    svg.addEventListener("pointerleave", function () { tip.hidden = true; });
  });
  document.addEventListener("keydown", function (e) {
    if (e.key === "Escape") document.querySelectorAll("svg.gl-zoomed").forEach(reset);
  });
  window.addEventListener("beforeprint", function () {
    tip.hidden = true;
    document.querySelectorAll("svg.gl-zoomed").forEach(reset);
  });
})();
