// Chapter 17's rocket designer, live: six controls (each an <input> whose data-option
// names the WaterRocket keyword it sets), the shown results (data-result, data-value in
// SI at full precision) and three charts (thrust, height, apex against fill) that redraw
// as a control moves.  The figure's design, ranges and fixed parameters come from the
// chapter's code (a JSON block in the page); its words from the page's own text (the
// list in .rb-live-labels, translated with the rest of the page).
import { fly } from "./flight.js";

const uPlot = window.uPlot;

function labelsOf(root) {
  // each item of the labels list: `key` followed by its words
  const out = {};
  const list = root.ownerDocument.querySelector(".rb-live-labels");
  for (const li of list ? list.querySelectorAll("li") : []) {
    const code = li.querySelector("code");
    if (!code) continue;
    const key = code.textContent.trim();
    const text = li.textContent.replace(code.textContent, "").replace(/^\s*[:：]\s*/, "");
    out[key] = text.trim();
  }
  return out;
}

function toSI(c, shown) {
  return c.diameter ? Math.PI * (shown * c.scale) ** 2 / 4 : shown * c.scale + c.offset;
}

function fromSI(c, si) {
  return c.diameter ? Math.sqrt(4 * si / Math.PI) / c.scale : (si - c.offset) / c.scale;
}

function get(flight, key) {
  const [event, field] = key.split(".");
  return flight[event] ? flight[event][field] : NaN;
}

function chart(parent, title, xLabel, yLabel, series, width) {
  const opts = {
    title, width, height: 230,
    scales: { x: { time: false } },
    axes: [{ label: xLabel }, { label: yLabel }],
    series: [{}, ...series],
    legend: { show: true, live: false },
    cursor: { drag: { x: false, y: false } },
  };
  return new uPlot(opts, [[0, 1], ...series.map(() => [null, null])], parent);
}

function build(root) {
  const config = JSON.parse(root.querySelector("script[type='application/json']")
    .textContent);
  const words = labelsOf(root);
  const say = (key, fallback) => words[key] || fallback;
  const body = root.querySelector(".rb-live-body");
  const panel = document.createElement("div");
  panel.className = "rb-live-controls";
  const inputs = [];
  for (const c of config.controls) {
    const row = document.createElement("label");
    row.className = "rb-live-control";
    const name = document.createElement("span");
    name.textContent = say(c.option, c.label) + (c.unit ? ` [${c.unit}]` : "");
    const input = document.createElement("input");
    Object.assign(input, { type: "range", min: c.low, max: c.high, step: c.step });
    input.dataset.option = c.option;
    const start = Math.min(Math.max(fromSI(c, config.opening[c.option]), c.low), c.high);
    input.value = String(start);
    const shown = document.createElement("output");
    row.append(name, input, shown);
    panel.append(row);
    inputs.push({ c, input, shown });
  }
  const results = document.createElement("p");
  results.className = "rb-live-results";
  const resultSpans = config.results.map(res => {
    const span = document.createElement("span");
    span.dataset.result = res.key;
    results.append(span);
    return { res, span };
  });
  const note = document.createElement("p");
  note.className = "rb-live-note";
  const charts = document.createElement("div");
  charts.className = "rb-live-charts";
  body.append(panel, results, note, charts);
  const width = Math.max(240, Math.min(340, (body.clientWidth || 900) / 3 - 12));
  const pair = [{ label: say("series.now", "your design"), stroke: "#1f77b4", width: 2,
                  spanGaps: true },
                { label: say("series.opening", "opening design"), stroke: "#aaaaaa",
                  width: 1.5, spanGaps: true }];
  const thrust = chart(charts, say("chart.thrust", "thrust"), say("axis.time", "t [s]"),
                       say("axis.thrust", "thrust [N]"), pair, width);
  const height = chart(charts, say("chart.height", "height"), say("axis.time", "t [s]"),
                       say("axis.height", "height [m]"), pair, width);
  const curve = chart(charts, say("chart.apex", "apex against fill"),
                      say("axis.fill", "water fraction"), say("axis.apex", "apex [m]"),
                      [pair[0], pair[1],
                       { label: say("series.fill", "your fill"), stroke: "#000000",
                         points: { show: true, size: 9, fill: "#000000" }, width: 0 }],
                      width);

  const options = () => {
    const o = { ...config.base };
    for (const { c, input } of inputs) o[c.option] = toSI(c, Number(input.value));
    return o;
  };
  const apexes = o => config.fills.map(fill => {
    try {
      return fly({ ...o, fill }, { until: "apex" }).apex.height;
    } catch (e) {
      return null;                            // a design the model refuses: a gap
    }
  });
  const powered = f => {
    const n = f.series.phase.findIndex(p => p === "coast");
    const end = n < 0 ? f.series.t.length : n + 1;
    return [f.series.t.slice(0, end), f.series.thrust.slice(0, end)];
  };
  const join = (a, b) => uPlot.join([a, b]);
  const opening = { ...config.base, ...config.opening };
  const first = fly(opening);
  const firstCurve = apexes(opening);

  function redraw() {
    const o = options();
    for (const { c, input, shown } of inputs) {
      shown.textContent = Number(input.value).toFixed(c.digits);
    }
    let f;
    try {
      f = fly(o);
      note.textContent = "";
    } catch (e) {
      note.textContent = e.message;
      root.dataset.error = e.message;
      return;
    }
    delete root.dataset.error;
    for (const { res, span } of resultSpans) {
      const value = get(f, res.key);
      span.dataset.value = String(value);
      span.textContent = `${say(res.key, res.key)}: ` +
        (Number.isFinite(value) ? (value * res.scale).toFixed(res.digits) : "–") +
        (res.unit ? ` ${res.unit}` : "");
    }
    if (!f.liftoff) note.textContent = say("note.pad", "the rocket stays on the pad");
    thrust.setData(join(powered(f), powered(first)));
    height.setData(join([f.series.t, f.series.height], [first.series.t,
                                                        first.series.height]));
    const now = apexes(o);
    const mark = config.fills.map(() => null);
    const at = { ...o };
    let k = config.fills.findIndex(fl => fl > at.fill);   // x stays sorted
    if (k < 0) k = config.fills.length;
    const xs = [...config.fills];
    const marked = [...now];
    // the student's own fill, exactly, as a point on the curve's x axis
    xs.splice(k, 0, at.fill);
    marked.splice(k, 0, null);
    const openingCurve = [...firstCurve];
    openingCurve.splice(k, 0, null);
    mark.splice(k, 0, get(f, "apex.height"));
    curve.setData([xs, marked, openingCurve, mark]);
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
  redraw();
  document.body.classList.add("rb-live-ready");
}

for (const root of document.querySelectorAll(".rb-live[data-figure='designer']")) {
  build(root);
}
