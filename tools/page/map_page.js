// drft map explorer: draws the behaviour maps embedded in this page (script#drft-data) and the
// trajectory of a chosen cell. Plain JavaScript, no network, no eval, no inline handlers; every
// string from the data is shown through textContent, never as markup.
"use strict";
(function () {
  const SVG = "http://www.w3.org/2000/svg";
  const data = JSON.parse(document.getElementById("drft-data").textContent);
  const maps = data.maps;

  // Cell codes (campaign CellCode) and how each is drawn.
  const OUTCOMES = {
    "0": { name: "ricochet", colour: "#ffffff", pattern: null },
    "1": { name: "roll_out", colour: "#ff8c00", pattern: "stripes" },
    "2": { name: "full_stop", colour: "#000000", pattern: null },
    "3": { name: "unresolved", colour: "#dc1414", pattern: "cross" },
    "4": { name: "failed", colour: "#dc1414", pattern: "cross" },
    "5": { name: "mixed (positions disagree)", colour: "#969696", pattern: "dots" },
    "9": { name: "unknown", colour: "#999999", pattern: null },
  };
  const SERIES = ["#1565c0", "#2e7d32", "#8e24aa", "#c62828", "#00838f", "#6d4c41"];
  const DASHES = ["", "7 4", "2 3", "10 3 2 3", "4 4"];
  const M = { left: 50, right: 10, top: 8, bottom: 42 };  // panel margins [css px]

  const el = (tag, attrs, text) => {
    const e = document.createElement(tag);
    if (attrs) for (const k of Object.keys(attrs)) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const sv = (tag, attrs) => {
    const e = document.createElementNS(SVG, tag);
    if (attrs) for (const k of Object.keys(attrs)) e.setAttribute(k, String(attrs[k]));
    return e;
  };
  const fmt = (v, d) => (v === null || v === undefined || !isFinite(v) ? "n/a" : Number(v).toFixed(d));
  const sig = (v) => (v === null || v === undefined || !isFinite(v) ? "n/a" : Number(v).toPrecision(4));
  const cap = (s) => (s ? s.charAt(0).toUpperCase() + s.slice(1) : s);
  const gravityName = (g) => (g.label ? cap(g.label) : "g = " + sig(g.g) + " m/s²");

  // ---- patterns -------------------------------------------------------------------------------
  const patternCache = {};
  function pattern(ctx, kind) {
    if (!kind) return null;
    const key = kind;
    if (!patternCache[key]) {
      const c = document.createElement("canvas");
      c.width = c.height = 8;
      const g = c.getContext("2d");
      if (kind === "stripes") {
        g.strokeStyle = "rgba(0,0,0,0.55)"; g.lineWidth = 1.3;
        g.beginPath(); g.moveTo(0, 8); g.lineTo(8, 0); g.moveTo(-2, 2); g.lineTo(2, -2); g.moveTo(6, 10); g.lineTo(10, 6); g.stroke();
      } else if (kind === "cross") {
        g.strokeStyle = "rgba(255,255,255,0.9)"; g.lineWidth = 1.2;
        g.beginPath(); g.moveTo(0, 0); g.lineTo(8, 8); g.moveTo(8, 0); g.lineTo(0, 8); g.stroke();
      } else if (kind === "dots") {
        g.fillStyle = "#000"; g.fillRect(3, 3, 2, 2);
      }
      patternCache[key] = c;
    }
    return ctx.createPattern(patternCache[key], "repeat");
  }
  let usePatterns = true;

  // ---- which cells of two maps match (DEM beside DRFT) ------------------------------------------
  function nearestIndex(values, v) {
    let best = 0;
    for (let k = 1; k < values.length; ++k) if (Math.abs(values[k] - v) < Math.abs(values[best] - v)) best = k;
    return best;
  }
  function axisTolerance(values) {
    return values.length > 1 ? 0.5 * Math.abs(values[1] - values[0]) : 1e-6 * Math.max(1, Math.abs(values[0]));
  }
  // Cell (g, ia, jf) of map `a` in map `b`, or null.
  function counterpart(a, b, g, ia, jf) {
    const gv = a.gravities[g].g;
    const gb = b.gravities.findIndex((x) => Math.abs(x.g - gv) <= 1e-6 * Math.max(1, gv));
    if (gb < 0) return null;
    const fr = a.froude[jf], an = a.angle_deg[ia];
    const jb = nearestIndex(b.froude, fr), ib = nearestIndex(b.angle_deg, an);
    if (Math.abs(b.froude[jb] - fr) > axisTolerance(b.froude) + 1e-9) return null;
    if (Math.abs(b.angle_deg[ib] - an) > axisTolerance(b.angle_deg) + 1e-9) return null;
    return { g: gb, ia: ib, jf: jb };
  }
  const demIndex = maps.findIndex((m) => m.kind === "dem");
  const drftIndex = maps.findIndex((m) => m.kind === "drft");
  const comparing = demIndex >= 0 && drftIndex >= 0;
  const decided = (c) => c === "0" || c === "1" || c === "2";
  // disagreement[mapIndex][g] = Set of cell indices whose outcome differs from the other kind's.
  const disagreement = maps.map((m) => m.gravities.map(() => new Set()));
  let comparedCells = 0, disagreeingCells = 0;
  if (comparing) {
    const a = maps[demIndex], b = maps[drftIndex];
    for (let g = 0; g < a.gravities.length; ++g) {
      for (let ia = 0; ia < a.angle_deg.length; ++ia) {
        for (let jf = 0; jf < a.froude.length; ++jf) {
          const o = counterpart(a, b, g, ia, jf);
          if (!o) continue;
          const ca = a.cells[g].code[ia * a.froude.length + jf];
          const cb = b.cells[o.g].code[o.ia * b.froude.length + o.jf];
          if (!decided(ca) || !decided(cb)) continue;
          ++comparedCells;
          if (ca !== cb) {
            ++disagreeingCells;
            disagreement[demIndex][g].add(ia * a.froude.length + jf);
            disagreement[drftIndex][o.g].add(o.ia * b.froude.length + o.jf);
          }
        }
      }
    }
  }
  let showDisagreement = comparing;

  // ---- panels ---------------------------------------------------------------------------------
  const panels = [];  // {map, mi, g, canvas, w, h, focus: {ia, jf}}

  function niceStep(span) {
    const raw = span / 5, p = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= raw) return m * p;
    return 10 * p;
  }
  function axisTicks(values) {
    const lo = values[0], hi = values[values.length - 1];
    const step = niceStep(Math.max(hi - lo, 1e-9)), out = [];
    for (let t = Math.ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) out.push(Math.abs(t) < 1e-12 ? 0 : t);
    return out;
  }
  // Fraction along an axis of value v: grid point k of n is the centre of the k-th of n bands.
  function axisFrac(values, v) {
    const n = values.length, step = n > 1 ? (values[n - 1] - values[0]) / (n - 1) : 1;
    return (v - (values[0] - 0.5 * step)) / (step * n);
  }

  function panelSize() {
    const avail = Math.min(document.getElementById("maps").clientWidth || window.innerWidth, window.innerWidth - 16);
    const n = Math.max(...maps.map((m) => m.gravities.length));
    const per = Math.floor((avail - 12 * (n - 1)) / n);
    const w = per >= 260 ? Math.min(440, per) : Math.min(440, avail);  // too narrow: one panel per row
    return { w, h: Math.round(w * 0.82) };
  }

  function drawPanel(p) {
    const m = p.map, nf = m.froude.length, na = m.angle_deg.length;
    const dpr = window.devicePixelRatio || 1;
    const c = p.canvas, ctx = c.getContext("2d");
    c.width = Math.round(p.w * dpr); c.height = Math.round(p.h * dpr);
    c.style.width = p.w + "px"; c.style.height = p.h + "px";
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, p.w, p.h);
    const pw = p.w - M.left - M.right, ph = p.h - M.top - M.bottom;
    p.plot = { x: M.left, y: M.top, w: pw, h: ph };
    const codes = m.cells[p.g].code;
    const xs = (j) => Math.round(M.left + (j * pw) / nf), ys = (i) => Math.round(M.top + ph - (i * ph) / na);
    // The cells as an image of one pixel per cell (made once per panel), scaled without smoothing.
    if (!p.image) {
      const img = document.createElement("canvas");
      img.width = nf; img.height = na;
      const ictx = img.getContext("2d"), px = ictx.createImageData(nf, na);
      const rgb = {};
      for (const k of Object.keys(OUTCOMES)) {
        const h = OUTCOMES[k].colour;
        rgb[k] = [parseInt(h.slice(1, 3), 16), parseInt(h.slice(3, 5), 16), parseInt(h.slice(5, 7), 16)];
      }
      for (let i = 0; i < na; ++i) {
        for (let j = 0; j < nf; ++j) {
          const c = rgb[codes[i * nf + j]] || rgb["9"], q = 4 * ((na - 1 - i) * nf + j);
          px.data[q] = c[0]; px.data[q + 1] = c[1]; px.data[q + 2] = c[2]; px.data[q + 3] = 255;
        }
      }
      ictx.putImageData(px, 0, 0);
      p.image = img;
    }
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(p.image, M.left, M.top, pw, ph);
    if (usePatterns) {  // runs of patterned cells along each row
      for (let i = 0; i < na; ++i) {
        const y0 = ys(i + 1), y1 = ys(i);
        for (let j = 0; j < nf;) {
          const code = codes[i * nf + j], o = OUTCOMES[code] || OUTCOMES["9"];
          let e = j + 1;
          while (e < nf && codes[i * nf + e] === code) ++e;
          if (o.pattern) { ctx.fillStyle = pattern(ctx, o.pattern); ctx.fillRect(xs(j), y0, xs(e) - xs(j), y1 - y0); }
          j = e;
        }
      }
    }
    if (showDisagreement && disagreement[p.mi][p.g].size) {
      ctx.strokeStyle = "#00b0ff"; ctx.lineWidth = 2;
      for (const k of disagreement[p.mi][p.g]) {
        const i = Math.floor(k / nf), j = k % nf;
        ctx.strokeRect(xs(j) + 1, ys(i + 1) + 1, xs(j + 1) - xs(j) - 2, ys(i) - ys(i + 1) - 2);
      }
    }
    ctx.strokeStyle = "#000"; ctx.lineWidth = 1; ctx.strokeRect(M.left + 0.5, M.top + 0.5, pw, ph);
    ctx.fillStyle = "#000"; ctx.font = "12px system-ui, sans-serif";
    ctx.textAlign = "center"; ctx.textBaseline = "top";
    for (const t of axisTicks(m.froude)) {
      const x = M.left + axisFrac(m.froude, t) * pw;
      ctx.beginPath(); ctx.moveTo(x, M.top + ph); ctx.lineTo(x, M.top + ph + 5); ctx.stroke();
      ctx.fillText(String(+t.toFixed(6)), x, M.top + ph + 7);
    }
    ctx.fillText("Froude number Fr = v / √(gR)", M.left + pw / 2, M.top + ph + 24);
    ctx.textAlign = "right"; ctx.textBaseline = "middle";
    for (const t of axisTicks(m.angle_deg)) {
      const y = M.top + ph - axisFrac(m.angle_deg, t) * ph;
      ctx.beginPath(); ctx.moveTo(M.left - 5, y); ctx.lineTo(M.left, y); ctx.stroke();
      ctx.fillText(String(+t.toFixed(6)), M.left - 7, y);
    }
    ctx.save(); ctx.translate(12, M.top + ph / 2); ctx.rotate(-Math.PI / 2);
    ctx.textAlign = "center"; ctx.fillText("launch angle [deg]", 0, 0); ctx.restore();
    const mark = (cell, colour, width) => {
      if (!cell) return;
      ctx.strokeStyle = colour; ctx.lineWidth = width;
      const x0 = xs(cell.jf), x1 = xs(cell.jf + 1), y0 = ys(cell.ia + 1), y1 = ys(cell.ia);
      ctx.strokeRect(x0 - 1, y0 - 1, x1 - x0 + 2, y1 - y0 + 2);
    };
    if (selected && selected.mi === p.mi) mark({ ia: selected.ia, jf: selected.jf }, "#e91e63", 2.5);
    if (document.activeElement === c && p.focus) mark(p.focus, "#1565c0", 2);
  }

  function cellAt(p, clientX, clientY) {
    const r = p.canvas.getBoundingClientRect();
    const x = clientX - r.left, y = clientY - r.top, q = p.plot;
    if (!q || x < q.x || x >= q.x + q.w || y < q.y || y >= q.y + q.h) return null;
    const m = p.map;
    const jf = Math.min(m.froude.length - 1, Math.floor(((x - q.x) / q.w) * m.froude.length));
    const ia = Math.min(m.angle_deg.length - 1, Math.floor(((q.y + q.h - y) / q.h) * m.angle_deg.length));
    return { ia, jf };
  }
  function cellCentre(p, ia, jf) {
    const r = p.canvas.getBoundingClientRect(), q = p.plot, m = p.map;
    return { x: r.left + q.x + ((jf + 0.5) * q.w) / m.froude.length, y: r.top + q.y + q.h - ((ia + 0.5) * q.h) / m.angle_deg.length };
  }

  // ---- the text of a cell ---------------------------------------------------------------------
  function cellLines(mi, g, ia, jf) {
    const m = maps[mi], k = ia * m.froude.length + jf, cell = m.cells[g];
    const fr = m.froude[jf];
    const lines = [];
    lines.push((m.kind === "dem" ? "DEM" : "DRFT") + " · " + gravityName(m.gravities[g]) + " (g = " + sig(m.gravities[g].g) + " m/s²)");
    lines.push("Fr " + fmt(fr, 3) + ", launch angle " + fmt(m.angle_deg[ia], 2) + " deg");
    lines.push("speed: " + m.gravities.map((x) => gravityName(x) + " " + fmt(fr * Math.sqrt(x.g * m.radius_m), 3) + " m/s").join(", "));
    cell.pos.forEach((p, r) => {
      const o = OUTCOMES[p.code[k]] || OUTCOMES["9"];
      const pre = cell.pos.length > 1 ? "position " + r + ": " : "";
      lines.push(pre + "outcome " + o.name + ", max depth " + fmt(p.depth[k], 3) + " R, end time " + fmt(p.end[k], 2) + " √(R/g)");
    });
    if (cell.pos.length > 1) lines.push("cell: " + (OUTCOMES[cell.code[k]] || OUTCOMES["9"]).name);
    if (comparing) {
      const oi = mi === demIndex ? drftIndex : demIndex, o = counterpart(m, maps[oi], g, ia, jf);
      if (o) {
        const om = maps[oi];
        lines.push((om.kind === "dem" ? "DEM" : "DRFT") + " here: " + (OUTCOMES[om.cells[o.g].code[o.ia * om.froude.length + o.jf]] || OUTCOMES["9"]).name);
      }
    }
    return lines;
  }

  const tooltip = document.getElementById("tooltip");
  function showTooltip(p, cell, x, y) {
    tooltip.textContent = cellLines(p.mi, p.g, cell.ia, cell.jf).join("\n");
    tooltip.hidden = false;
    const tw = tooltip.offsetWidth, th = tooltip.offsetHeight;
    let left = x + 14, top = y + 14;
    if (left + tw > window.innerWidth - 4) left = Math.max(4, x - tw - 14);
    if (top + th > window.innerHeight - 4) top = Math.max(4, y - th - 14);
    tooltip.style.left = left + "px"; tooltip.style.top = top + "px";
  }
  const hideTooltip = () => { tooltip.hidden = true; };

  // ---- trajectories ---------------------------------------------------------------------------
  let selected = null;  // {mi, g, ia, jf}

  // The stored path of case (g, position) at cell (ia, jf) of map m, or the nearest stored cell's.
  function pathOf(m, g, pos, ia, jf) {
    const P = m.paths;
    if (!P || !P.sets || !P.sets.length) return null;
    const s = P.stride, nfs = Math.ceil(m.froude.length / s);
    const ias = Math.min(Math.round(ia / s), Math.floor((m.angle_deg.length - 1) / s));
    const jfs = Math.min(Math.round(jf / s), Math.floor((m.froude.length - 1) / s));
    const set = P.sets[P.froude_exact ? 0 : g];
    if (!set || !set[pos]) return null;
    const path = set[pos][ias * nfs + jfs];
    return path ? { path, ia: ias * s, jf: jfs * s, exact: ias * s === ia && jfs * s === jf } : null;
  }

  function plotSvg(kind, series, title) {
    // kind "xz": z/R (down) against x/R; kind "dt": depth of the lowest point / R against scaled time.
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    const ext = (x, y) => { x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); };
    for (const s of series) {
      const p = s.path;
      for (let k = 0; k < p.t.length; ++k) kind === "xz" ? ext(p.x[k], p.z[k]) : ext(p.t[k], p.z[k] + 1);
      if (kind === "xz" && p.m) { ext(p.m[1] - 1, p.m[2] - 2); ext(p.m[1] + 1, p.m[2]); }
    }
    if (!isFinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
    if (kind === "xz") { y0 = Math.min(y0, -1.5); y1 = Math.max(y1, 0.5); }
    else { y0 = Math.min(y0, 0); }
    const padx = 0.04 * (x1 - x0 || 1), pady = 0.06 * (y1 - y0 || 1);
    x0 -= padx; x1 += padx; y0 -= pady; y1 += pady;
    const W = 600, L = 52, R = 12, T = 24, B = 40, pw = W - L - R;
    let ph = 236, sx = pw / (x1 - x0), sy = ph / (y1 - y0);
    if (kind === "xz") {  // equal scales, so the disc is round; the height follows the path's extent
      const s = Math.min(sx, 320 / (y1 - y0));
      sx = sy = s;
      ph = Math.max(120, (y1 - y0) * s);
      y1 = y0 + ph / s;
    }
    const H = T + ph + B;
    const X = (x) => L + (x - x0) * sx, Y = (z) => T + (z - y0) * sy;  // z down
    const svg = sv("svg", { viewBox: "0 0 " + W + " " + H, role: "img", "aria-label": title, "data-kind": kind });
    const t = sv("text", { x: L, y: 15 }); t.textContent = title; svg.appendChild(t);
    const clipId = "clip-" + kind;
    const defs = sv("defs"), cp = sv("clipPath", { id: clipId });
    cp.appendChild(sv("rect", { x: L, y: T, width: pw, height: ph })); defs.appendChild(cp); svg.appendChild(defs);
    svg.appendChild(sv("rect", { x: L, y: T, width: pw, height: ph, fill: "none", stroke: "#888" }));
    const g = sv("g", { "clip-path": "url(#" + clipId + ")" });
    svg.appendChild(g);
    const surfaceY = kind === "xz" ? 0 : 0;
    g.appendChild(sv("rect", { x: L, y: Y(surfaceY), width: pw, height: Math.max(0, T + ph - Y(surfaceY)), fill: "#f3e9d2" }));
    g.appendChild(sv("line", { x1: L, x2: L + pw, y1: Y(surfaceY), y2: Y(surfaceY), stroke: "#8d6e63", "stroke-width": 1.5, class: "surface" }));
    const xt = axisTicks([x0, x1]), yt = axisTicks([y0, y1]);
    for (const v of xt) {
      svg.appendChild(sv("line", { x1: X(v), x2: X(v), y1: T + ph, y2: T + ph + 4, stroke: "#000" }));
      const e = sv("text", { x: X(v), y: T + ph + 16, "text-anchor": "middle" }); e.textContent = String(+v.toFixed(4)); svg.appendChild(e);
    }
    for (const v of yt) {
      if (Y(v) < T - 1 || Y(v) > T + ph + 1) continue;
      svg.appendChild(sv("line", { x1: L - 4, x2: L, y1: Y(v), y2: Y(v), stroke: "#000" }));
      const e = sv("text", { x: L - 6, y: Y(v) + 4, "text-anchor": "end" }); e.textContent = String(+v.toFixed(4)); svg.appendChild(e);
    }
    const xl = sv("text", { x: L + pw / 2, y: H - 6, "text-anchor": "middle" });
    xl.textContent = kind === "xz" ? "x / R" : "t / √(R/g)"; svg.appendChild(xl);
    const yl = sv("text", { x: 14, y: T + ph / 2, "text-anchor": "middle", transform: "rotate(-90 14 " + (T + ph / 2) + ")" });
    yl.textContent = kind === "xz" ? "z / R (down)" : "depth of lowest point / R"; svg.appendChild(yl);
    series.forEach((s, n) => {
      const p = s.path, pts = [];
      for (let k = 0; k < p.t.length; ++k) {
        const xv = kind === "xz" ? p.x[k] : p.t[k], yv = kind === "xz" ? p.z[k] : p.z[k] + 1;
        pts.push(X(xv).toFixed(1) + "," + Y(yv).toFixed(1));
      }
      const line = sv("polyline", {
        points: pts.join(" "), fill: "none", stroke: s.colour, "stroke-width": s.width || 2,
        "stroke-dasharray": s.dash || "", class: "traj", "data-series": s.label, "data-points": p.t.length,
        "data-map": s.mi, "data-gravity": s.g, "data-position": s.pos,
      });
      g.appendChild(line);
      if (p.m) {
        if (kind === "xz") {
          g.appendChild(sv("circle", { cx: X(p.m[1]), cy: Y(p.m[2] - 1), r: sx, fill: "none", stroke: s.colour,
            "stroke-width": 1.2, "stroke-dasharray": s.dash || "", class: "disc" }));
        } else {
          g.appendChild(sv("circle", { cx: X(p.m[0]), cy: Y(p.m[2]), r: 3, fill: s.colour, class: "maxdepth" }));
        }
      }
    });
    return svg;
  }

  function showDetail(mi, g, ia, jf) {
    selected = { mi, g, ia, jf };
    const m = maps[mi];
    const series = [];
    const notes = [];
    const addMap = (mj, cell, width, labelPrefix) => {
      const mm = maps[mj];
      mm.gravities.forEach((gr, gi) => {
        for (let pos = 0; pos < mm.positions; ++pos) {
          const r = pathOf(mm, gi, pos, cell.ia, cell.jf);
          if (!r) continue;
          if (!r.exact && gi === 0 && pos === 0) {
            notes.push(labelPrefix + "trajectories are stored for every " + mm.paths.stride + "th cell: showing the nearest stored one, Fr " +
              fmt(mm.froude[r.jf], 3) + ", " + fmt(mm.angle_deg[r.ia], 2) + " deg.");
          }
          series.push({
            path: r.path, mi: mj, g: gi, pos,
            label: labelPrefix + gravityName(gr) + (mm.positions > 1 ? ", position " + pos : ""),
            colour: mm.kind === "drft" && comparing ? "#000" : SERIES[gi % SERIES.length],
            dash: mm.positions > 1 ? DASHES[pos % DASHES.length] : DASHES[gi % DASHES.length],
            width: width,
          });
        }
      });
    };
    addMap(mi, { ia, jf }, 2.2, comparing ? (m.kind === "dem" ? "DEM " : "DRFT ") : "");
    if (comparing) {
      const oi = mi === demIndex ? drftIndex : demIndex, o = counterpart(m, maps[oi], g, ia, jf);
      if (o) addMap(oi, o, 1.2, maps[oi].kind === "dem" ? "DEM " : "DRFT ");
    }
    document.getElementById("detail-title").textContent = "Trajectories at Fr " + fmt(m.froude[jf], 3) + ", " + fmt(m.angle_deg[ia], 2) + " deg";
    if (m.paths && m.paths.froude_exact) notes.push("Froude-exact DRFT map: one set of scaled trajectories serves every gravity, so the curves of the gravities lie on each other (time in units of √(R/g)).");
    if (!series.length) notes.push("No trajectory is stored for this cell.");
    document.getElementById("detail-note").textContent = notes.join(" ");
    const plots = document.getElementById("plots");
    plots.replaceChildren();
    if (series.length) {
      for (const kind of ["xz", "dt"]) {
        const box = el("div", { class: "plot" });
        box.appendChild(plotSvg(kind, series, kind === "xz" ? "Path of the centre, disc at max depth" : "Depth against scaled time"));
        plots.appendChild(box);
      }
      const leg = el("div", { class: "series-legend" });
      for (const s of series) {
        const item = el("span", { class: "swatch" });
        const icon = sv("svg", { width: 30, height: 10 });
        icon.appendChild(sv("line", { x1: 0, x2: 30, y1: 5, y2: 5, stroke: s.colour, "stroke-width": 2, "stroke-dasharray": s.dash || "" }));
        item.appendChild(icon); item.appendChild(document.createTextNode(s.label + " (" + s.path.t.length + " points)"));
        leg.appendChild(item);
      }
      plots.appendChild(leg);
    }
    document.getElementById("status").textContent = cellLines(mi, g, ia, jf).join(". ");
    redraw();
  }

  // ---- page assembly --------------------------------------------------------------------------
  function buildLegend() {
    const leg = document.getElementById("legend");
    leg.replaceChildren();
    const used = new Set();
    for (const m of maps) for (const c of m.cells) for (const ch of c.code) used.add(ch === "4" ? "3" : ch);
    for (const code of ["2", "1", "0", "3", "5"]) {
      if (!used.has(code) && code !== "2" && code !== "1" && code !== "0") continue;
      const o = OUTCOMES[code];
      const item = el("span", { class: "swatch" });
      const c = el("canvas", { width: 18, height: 14, "aria-hidden": "true" });
      const ctx = c.getContext("2d");
      ctx.fillStyle = o.colour; ctx.fillRect(0, 0, 18, 14);
      if (usePatterns && o.pattern) { ctx.fillStyle = pattern(ctx, o.pattern); ctx.fillRect(0, 0, 18, 14); }
      item.appendChild(c);
      item.appendChild(document.createTextNode(code === "3" ? "unresolved / failed" : o.name));
      leg.appendChild(item);
    }
    if (comparing) {
      const item = el("span", { class: "swatch" });
      const c = el("canvas", { width: 18, height: 14, "aria-hidden": "true" });
      const ctx = c.getContext("2d"); ctx.strokeStyle = "#00b0ff"; ctx.lineWidth = 2; ctx.strokeRect(1, 1, 16, 12);
      item.appendChild(c); item.appendChild(document.createTextNode("DEM and DRFT disagree"));
      leg.appendChild(item);
    }
  }

  function buildStats() {
    const box = document.getElementById("stats");
    box.replaceChildren(el("h2", null, "Area fractions and agreement"));
    maps.forEach((m) => {
      box.appendChild(el("h3", null, (m.kind === "dem" ? "DEM map" : "DRFT map") + ": " + m.source));
      const t = el("table");
      const head = el("tr");
      for (const h of ["gravity", "ricochet", "roll_out", "full_stop", "unresolved / failed", "mixed", "roll_out / ricochet"]) head.appendChild(el("th", null, h));
      t.appendChild(head);
      for (const g of m.gravities) {
        const f = g.fractions || {}, tr = el("tr");
        const pct = (v) => (v === undefined || v === null ? "n/a" : (100 * v).toFixed(1) + " %");
        const bad = (f.unresolved || 0) + (f.failed || 0);
        for (const v of [gravityName(g), pct(f.ricochet), pct(f.roll_out), pct(f.full_stop), pct(bad), pct(f.mixed || 0),
          g.ratio === null || g.ratio === undefined ? "n/a" : Number(g.ratio).toFixed(3)]) tr.appendChild(el("td", null, v));
        t.appendChild(tr);
      }
      const scroller = el("div", { class: "table-box" });
      scroller.appendChild(t);
      box.appendChild(scroller);
      if (m.gravities.length > 1 && m.agreement !== null && m.agreement !== undefined) {
        box.appendChild(el("p", null, "Cross-gravity agreement (same outcome at every gravity): " + (100 * m.agreement).toFixed(2) + " % of cells."));
      }
    });
    if (comparing) {
      box.appendChild(el("p", null, "DEM against DRFT: " + disagreeingCells + " of " + comparedCells +
        " decided cells disagree (" + (comparedCells ? (100 * disagreeingCells / comparedCells).toFixed(1) : "0") + " %)."));
    }
  }

  function buildAbout() {
    const box = document.getElementById("about");
    box.replaceChildren(el("h2", null, "About this page"));
    maps.forEach((m) => {
      const p = el("p", { class: "note" });
      p.textContent = (m.kind === "dem" ? "DEM" : "DRFT") + " map from " + m.source + "; medium: " + (m.medium || "n/a") +
        (m.description ? "; description: " + m.description : "") + "; " + m.angle_deg.length + " angles x " + m.froude.length +
        " Fr x " + m.gravities.length + " gravities" + (m.positions > 1 ? " x " + m.positions + " positions" : "") +
        "; R = " + sig(m.radius_m) + " m." + (m.paths ? " " + m.paths.note : "");
      box.appendChild(p);
    });
    box.appendChild(el("p", { class: "note" }, "Written by " + (data.generator || "drft") + ". The page works offline; it loads nothing."));
  }

  function buildPanels() {
    const root = document.getElementById("maps");
    root.replaceChildren();
    panels.length = 0;
    const size = panelSize();
    const sel = document.getElementById("gravity-select").value;
    maps.forEach((m, mi) => {
      const block = el("div", { class: "map-block" });
      block.appendChild(el("h2", null, m.heading));
      const row = el("div", { class: "panels" });
      m.gravities.forEach((gr, g) => {
        if (sel !== "all" && Math.abs(Number(sel) - gr.g) > 1e-6 * Math.max(1, gr.g)) return;
        const box = el("div", { class: "panel" });
        box.appendChild(el("div", { class: "panel-title" }, gravityName(gr) + "   g = " + sig(gr.g) + " m/s²"));
        const c = el("canvas", { tabindex: "0", role: "grid", "aria-label": m.heading + ", " + gravityName(gr) + ": arrow keys move between cells, Enter draws the trajectory",
          "data-map": mi, "data-gravity": g });
        box.appendChild(c);
        row.appendChild(box);
        const p = { map: m, mi, g, canvas: c, w: size.w, h: size.h, focus: null };
        panels.push(p);
        c.addEventListener("mousemove", (e) => {
          const cell = cellAt(p, e.clientX, e.clientY);
          if (cell) showTooltip(p, cell, e.clientX, e.clientY); else hideTooltip();
        });
        c.addEventListener("mouseleave", hideTooltip);
        c.addEventListener("click", (e) => {
          const cell = cellAt(p, e.clientX, e.clientY);
          if (cell) { p.focus = cell; showDetail(mi, g, cell.ia, cell.jf); }
        });
        let pointerFocus = false;  // focus from a click: the pointer, not the keyboard, picks the cell
        c.addEventListener("mousedown", () => { pointerFocus = true; });
        c.addEventListener("focus", () => {
          if (pointerFocus) { pointerFocus = false; return; }
          if (!p.focus) p.focus = { ia: m.angle_deg.length - 1, jf: 0 };
          drawPanel(p); focusTooltip(p);
        });
        c.addEventListener("blur", () => { drawPanel(p); hideTooltip(); });
        c.addEventListener("keydown", (e) => {
          const f = p.focus || { ia: 0, jf: 0 };
          const moves = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [1, 0], ArrowDown: [-1, 0] };
          if (moves[e.key]) {
            const step = e.shiftKey ? 5 : 1;
            p.focus = {
              ia: Math.max(0, Math.min(m.angle_deg.length - 1, f.ia + moves[e.key][0] * step)),
              jf: Math.max(0, Math.min(m.froude.length - 1, f.jf + moves[e.key][1] * step)),
            };
            e.preventDefault(); drawPanel(p); focusTooltip(p);
          } else if (e.key === "Enter" || e.key === " ") {
            e.preventDefault(); showDetail(mi, g, f.ia, f.jf);
          } else if (e.key === "Escape") hideTooltip();
        });
      });
      block.appendChild(row);
      root.appendChild(block);
    });
    redraw();
  }
  function focusTooltip(p) {
    const c = cellCentre(p, p.focus.ia, p.focus.jf);
    showTooltip(p, p.focus, c.x, c.y);
    document.getElementById("status").textContent = cellLines(p.mi, p.g, p.focus.ia, p.focus.jf).join(". ");
  }
  function redraw() { for (const p of panels) drawPanel(p); }

  function init() {
    const first = maps[0];
    document.title = (maps.length > 1 ? "DEM and DRFT maps" : first.heading) + " — drft map explorer";
    document.getElementById("title").textContent = maps.length > 1 ? "Behaviour maps: DEM beside DRFT" : first.heading;
    document.getElementById("subtitle").textContent = maps.map((m) => (m.kind === "dem" ? "DEM" : "DRFT") + ": " + m.source +
      (m.medium ? " (medium " + m.medium + ")" : "")).join(" · ");
    const select = document.getElementById("gravity-select");
    const seen = [];
    for (const m of maps) for (const g of m.gravities) {
      if (seen.some((v) => Math.abs(v - g.g) <= 1e-6 * Math.max(1, g.g))) continue;
      seen.push(g.g);
      select.appendChild(el("option", { value: String(g.g) }, gravityName(g)));
    }
    select.addEventListener("change", buildPanels);
    const pat = document.getElementById("patterns");
    pat.addEventListener("change", () => { usePatterns = pat.checked; buildLegend(); redraw(); });
    if (comparing) {
      document.getElementById("disagree-label").hidden = false;
      const d = document.getElementById("disagree");
      d.addEventListener("change", () => { showDisagreement = d.checked; redraw(); });
      document.getElementById("disagree-count").textContent = disagreeingCells + " of " + comparedCells + " cells disagree";
    }
    buildLegend(); buildStats(); buildAbout(); buildPanels();
    let pending = 0;
    window.addEventListener("resize", () => { clearTimeout(pending); pending = setTimeout(buildPanels, 120); });
  }

  // For tests and scripts: where a cell is on screen, and selecting one.
  window.drftExplorer = {
    maps: maps.length,
    cellCentre(mi, g, ia, jf) {
      const p = panels.find((q) => q.mi === mi && q.g === g);
      return p ? cellCentre(p, ia, jf) : null;
    },
    select: showDetail,
    disagreeing: () => disagreeingCells,
  };
  init();
  window.drftExplorer.readyMs = performance.now();  // since navigation started
})();
