// The live figures of the HTML book: controls (each an <input> whose data-option names
// the WaterRocket keyword it sets), shown results (data-result, with data-value in SI at
// full precision) and charts that redraw as a control moves.  What a figure shows (its
// design, controls, results and charts) comes from the chapter's code as a JSON block in
// the page (rocketbook/teaching/live.py writes it); its words from the page's own text,
// the list in .rb-live-labels, translated with the rest of the page.
import { fly } from "./flight.js";

function wordsOf(doc) {
  // each item of a words list: `key` followed by its words
  const out = {};
  for (const li of doc.querySelectorAll(".rb-live-labels li")) {
    const code = li.querySelector("code");
    if (!code) continue;
    const text = li.textContent.replace(code.textContent, "");
    out[code.textContent.trim()] = text.replace(/^\s*[:：]\s*/, "").trim();
  }
  return out;
}

export function toSI(c, shown) {
  return c.diameter ? Math.PI * (shown * c.scale) ** 2 / 4 : shown * c.scale + c.offset;
}

export function fromSI(c, si) {
  return c.diameter ? Math.sqrt(4 * si / Math.PI) / c.scale : (si - c.offset) / c.scale;
}

function valueOf(flight, key) {
  const [event, field] = key.split(".");
  return flight[event] ? flight[event][field] : NaN;
}

const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"];
const OPENING = "#aaaaaa";

// One chart: its lines, each a design (the controls', the opening one, or either with
// some options set), drawn as a time series of the flight or as a sweep of one option.
// With `phases`, the controls' line is drawn in two colours: the water, then the air.
const WATER = "#1f77b4";
const PULSE = "#ff7f0e";

function makeChart(parent, spec, say, width) {
  const lines = spec.lines.flatMap((line, i) => (spec.phases && !line.opening
    ? [{ label: say("line.water", "water"), stroke: WATER, width: 2 },
       { label: say("line.pulse", "air pulse"), stroke: PULSE, width: 2 }]
    : [{ label: say(`line.${line.key}`, line.label || line.key),
         stroke: line.opening ? OPENING : COLOURS[i % COLOURS.length],
         width: line.opening ? 1.5 : 2, spanGaps: true }]));
  if (spec.sweep && spec.best) {
    lines.push({ label: say("line.best", "the best"), stroke: COLOURS[0], width: 0,
                 points: { show: true, size: 11, width: 2, fill: "#ffffff" } });
  }
  if (spec.sweep && spec.mark) {
    lines.push({ label: say("line.mark", "your choice"), stroke: "#000000", width: 0,
                 points: { show: true, size: 9, fill: "#000000" } });
  }
  const x = spec.sweep ? spec.sweep.option : spec.x;
  // the canvas draws its text in the page's own font (the Japanese edition's CJK face)
  const family = getComputedStyle(parent).fontFamily || "sans-serif";
  const axis = label => ({ label, font: `12px ${family}`, labelFont: `bold 12px ${family}` });
  const opts = {
    title: say(`chart.${spec.key}`, spec.key), width, height: 230,
    scales: { x: { time: false } },
    axes: [axis(say(`axis.${x}`, x)), axis(say(`axis.${spec.y}`, spec.y))],
    series: [{}, ...lines],
    legend: { show: true, live: false },
    cursor: { drag: { x: false, y: false } },
  };
  return new window.uPlot(opts, [[0, 1], ...lines.map(() => [null, null])], parent);
}

// The x-y data of a time-series chart from one flight: [x, y], or with `split` [x, y of
// the water phase, y of the air pulse] (the sample where the water ends in both).
function seriesOf(f, spec, split) {
  const s = f.series;
  let end = s.t.length;
  if (spec.until === "burnout") {
    const k = s.phase.indexOf("coast");
    if (k >= 0) end = k + 1;
  }
  const x = s[spec.x].slice(0, end), y = s[spec.y].slice(0, end);
  if (!split) return [x, y];
  // the first sample of the coast (thrust 0) ends the phase before it
  const was = (i, test) => test(s.phase[i]) || (s.phase[i] === "coast" && test(s.phase[i - 1]));
  const air = phase => phase === "choked" || phase === "subsonic";
  const water = y.map((v, i) => (was(i, ph => ph === "water") ? v : null));
  const pulse = y.map((v, i) => (was(i, air) || air(s.phase[i + 1]) ? v : null));
  return [x, water, pulse];
}

function build(root) {
  const config = JSON.parse(root.querySelector("script[type='application/json']")
    .textContent);
  // the charts name their lines; each line is a design (see live.py's Line)
  for (const spec of config.charts) spec.lines = spec.lines.map(k => config.lines[k]);
  const words = wordsOf(root.ownerDocument);
  const say = (key, fallback) => words[key] || fallback;
  const body = root.querySelector(".rb-live-body");
  const panel = document.createElement("div");
  panel.className = "rb-live-controls";
  const inputs = config.controls.map(c => {
    const row = document.createElement("label");
    row.className = "rb-live-control";
    const name = document.createElement("span");
    name.textContent = say(c.option, c.label) + (c.unit ? ` [${c.unit}]` : "");
    const input = document.createElement("input");
    Object.assign(input, { type: "range", min: c.low, max: c.high, step: c.step });
    input.dataset.option = c.option;
    const start = fromSI(c, config.opening[c.option]);
    input.value = String(Math.min(Math.max(start, c.low), c.high));
    const shown = document.createElement("output");
    row.append(name, input, shown);
    panel.append(row);
    return { c, input, shown };
  });
  const results = document.createElement("p");
  results.className = "rb-live-results";
  const shownResults = config.results.map(res => {
    const span = document.createElement("span");
    span.dataset.result = res.key;
    if (res.line) span.dataset.line = res.line;
    results.append(span);
    return { res, span };
  });
  const note = document.createElement("p");
  note.className = "rb-live-note";
  const charts = document.createElement("div");
  charts.className = "rb-live-charts";
  body.append(panel, results, note, charts);
  // side by side in the page's column (up to three), each at least 200 px wide
  const across = Math.min(config.charts.length, 3);
  const width = Math.max(200, Math.min(config.charts.length > 1 ? 340 : 620,
                                       ((body.clientWidth || 900) - 4) / across - 12));
  const made = config.charts.map(spec => makeChart(charts, spec, say, width));

  const opening = { ...config.base, ...config.opening };
  const current = () => {
    const o = { ...config.base };
    for (const { c, input } of inputs) o[c.option] = toSI(c, Number(input.value));
    return o;
  };
  const designOf = (line, o) => ({ ...(line.opening ? opening : o), ...(line.set || {}) });
  const tryFly = (o, until, series) => {
    try {
      return fly(o, { until, series });
    } catch (e) {
      return null;                            // a design the model refuses: a gap
    }
  };
  // the opening design's lines never change: flown once
  const fixed = new Map();
  const flownOnce = (key, make) => {
    if (!fixed.has(key)) fixed.set(key, make());
    return fixed.get(key);
  };

  function sweep(spec, line, o) {
    const make = () => spec.sweep.values.map(v => {
      const f = tryFly({ ...designOf(line, o), [spec.sweep.option]: v },
                       spec.y.startsWith("apex.") ? "apex" : "landing", false);
      return f ? valueOf(f, spec.y) : null;
    });
    return line.opening || line.fixed ? flownOnce(`${spec.key}/${line.key}`, make) : make();
  }

  function redraw() {
    const o = current();
    for (const { c, input, shown } of inputs) {
      shown.textContent = Number(input.value).toFixed(c.digits);
    }
    const flights = {};
    const flightOf = line => {
      if (!(line.key in flights)) {
        flights[line.key] = line.opening || line.fixed
          ? flownOnce(`flight/${line.key}`, () => fly(designOf(line, o)))
          : fly(designOf(line, o));
      }
      return flights[line.key];
    };
    let main;
    try {
      main = flightOf(config.lines.now);
      for (const spec of config.charts) {
        if (!spec.sweep) spec.lines.forEach(flightOf);
      }
    } catch (e) {
      // a design the model refuses: say so in the page's words, and show no number or
      // curve of the design before it as if it were this one's
      note.textContent = say(`note.${e.key || "refused"}`, e.message);
      root.dataset.error = e.message;
      for (const { res, span } of shownResults) {
        span.dataset.value = "NaN";
        span.textContent = `${say(res.line ? `${res.key}/${res.line}` : res.key, res.key)}: –`;
      }
      made.forEach(u => u.setData([[], ...u.series.slice(1).map(() => [])]));
      root.dataset.redraws = String(Number(root.dataset.redraws || 0) + 1);
      return;
    }
    delete root.dataset.error;
    note.textContent = main.notes.map(k => say(`note.${k}`, k)).join("  ");
    for (const { res, span } of shownResults) {
      const f = res.line ? flightOf(config.lines[res.line]) : main;
      const value = valueOf(f, res.key);
      span.dataset.value = String(value);
      const label = say(res.line ? `${res.key}/${res.line}` : res.key, res.key);
      span.textContent = `${label}: ` +
        (Number.isFinite(value) ? (value * res.scale).toFixed(res.digits) : "–") +
        (res.unit ? ` ${res.unit}` : "");
    }
    config.charts.forEach((spec, n) => {
      if (!spec.sweep) {
        made[n].setData(window.uPlot.join(spec.lines.map(
          l => seriesOf(flightOf(l), spec, spec.phases && !l.opening))));
        return;
      }
      const xs = [...spec.sweep.values];
      const ys = spec.lines.map(l => [...sweep(spec, l, o)]);
      if (spec.best) {                        // the highest point of the controls' line
        const top = ys[0].reduce((k, v, i) => (v !== null && (k < 0 || v > ys[0][k]) ? i : k),
                                 -1);
        ys.push(ys[0].map((v, i) => (i === top ? v : null)));
      }
      if (spec.mark) {
        // the chosen value itself, exactly, as one more x (kept in order)
        const at = o[spec.sweep.option];
        let k = xs.findIndex(v => v > at);
        if (k < 0) k = xs.length;
        xs.splice(k, 0, at);
        ys.forEach(y => y.splice(k, 0, null));
        const mark = xs.map(() => null);
        mark[k] = valueOf(main, spec.y);
        ys.push(mark);
      }
      made[n].setData([xs, ...ys]);
    });
    root.dataset.redraws = String(Number(root.dataset.redraws || 0) + 1);
  }

  let pending = false;
  for (const { input } of inputs) {
    input.addEventListener("input", () => {
      if (pending) return;
      pending = true;
      requestAnimationFrame(() => { pending = false; redraw(); });
    });
  }
  root.rocketbookRedraw = redraw;             // for the browser tests and make bench
  root.rocketbookCharts = made;
  redraw();
  // a font still loading when the canvas first drew its labels: draw them again
  if (document.fonts) document.fonts.ready.then(() => made.forEach(u => u.redraw()));
  document.body.classList.add("rb-live-ready");
}

if (typeof document !== "undefined") {
  for (const root of document.querySelectorAll(".rb-live")) {
    if (!root.dataset.built) {
      root.dataset.built = "yes";
      build(root);
    }
  }
}
