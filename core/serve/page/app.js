// The operations page of `uavmarl serve` (core/serve/API.md): fetches the state, then
// follows the server-sent events (a whole state, or a delta per simulated step) and
// redraws. Plain JavaScript, no library and no network access beyond this server.
// SVG elements carry stable ids and data attributes (uav-3, clinic-0, task-17) so tests
// can read the drawing from the DOM.
"use strict";

const CELL_PX = 24;
const SVG_NS = "http://www.w3.org/2000/svg";
const params = new URLSearchParams(window.location.search);
const token = params.get("token");
let state = null;

// ---- HTTP ------------------------------------------------------------------------------

async function post(path, body) {
  const headers = { "Content-Type": "application/json" };
  if (token) headers["Authorization"] = "Bearer " + token;
  const response = await fetch(path, { method: "POST", headers, body: JSON.stringify(body) });
  const answer = await response.json();
  if (!response.ok) throw new Error(answer.error || response.statusText);
  return answer;
}

async function fetchState() {
  const response = await fetch("/api/state", { cache: "no-store" });
  state = await response.json();
  drawAll();
}

function showMessage(text, isError) {
  const p = document.getElementById("message");
  p.textContent = text;
  p.className = isError ? "error" : "";
}

async function control(body) {
  try {
    await post("/api/control", body);
    await fetchState();
  } catch (e) {
    showMessage(e.message, true);
  }
}

// ---- geometry --------------------------------------------------------------------------

// Cell (0, 0) is the south-west corner and y grows to the north (core/env/RULES.md).
function px(cell) {
  return [cell[0] * CELL_PX + CELL_PX / 2, (state.grid.height - 1 - cell[1]) * CELL_PX + CELL_PX / 2];
}

function el(name, attributes, parent) {
  const node = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attributes)) node.setAttribute(k, String(v));
  if (parent) parent.appendChild(node);
  return node;
}

function clear(id) {
  const node = document.getElementById(id);
  while (node.firstChild) node.removeChild(node.firstChild);
  return node;
}

// ---- drawing ---------------------------------------------------------------------------

function drawGrid() {
  const svg = document.getElementById("map");
  const w = state.grid.width * CELL_PX;
  const h = state.grid.height * CELL_PX;
  svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
  svg.dataset.width = state.grid.width;
  svg.dataset.height = state.grid.height;
  const layer = clear("grid-layer");
  for (let x = 0; x <= state.grid.width; ++x)
    el("line", { x1: x * CELL_PX, y1: 0, x2: x * CELL_PX, y2: h, class: "grid-line" }, layer);
  for (let y = 0; y <= state.grid.height; ++y)
    el("line", { x1: 0, y1: y * CELL_PX, x2: w, y2: y * CELL_PX, class: "grid-line" }, layer);
}

function drawFacilities() {
  const layer = clear("facility-layer");
  const labels = clear("label-layer");
  for (const f of state.facilities) {
    const [x, y] = px(f.cell);
    const g = el("g", {
      id: `${f.kind}-${f.index}`, class: `facility ${f.kind}`, "data-kind": f.kind,
      "data-name": f.name, "data-cell": f.cell.join(","),
    }, layer);
    if (f.kind === "depot") {
      el("rect", { x: x - 9, y: y - 9, width: 18, height: 18, rx: 3 }, g);
    } else {
      el("circle", { cx: x, cy: y, r: 8 }, g);
    }
    const title = el("title", {}, g);
    title.textContent = `${f.name} (${f.kind}) at ${f.lat.toFixed(5)}, ${f.lon.toFixed(5)}`;
    const label = el("text", { x: x + 11, y: y - 6, class: "facility-label", "data-for": g.id }, labels);
    label.textContent = f.name;
    if (f.kind === "clinic") {
      const inv = el("text", { x: x + 11, y: y + 6, class: "inventory-label", id: `inventory-${f.index}` }, labels);
      inv.textContent = `stock ${f.inventory.toFixed(1)}`;
    }
  }
}

function drawTasks() {
  const routes = clear("task-route-layer");
  const layer = clear("task-layer");
  const perClinic = new Map();
  for (const t of state.tasks) {
    const key = t.target.name;
    const slot = perClinic.get(key) || 0;
    perClinic.set(key, slot + 1);
    const [tx, ty] = px(t.target.cell);
    if (t.status === "pending") {
      const [sx, sy] = px(t.source.cell);
      el("line", { x1: sx, y1: sy, x2: tx, y2: ty, class: `task-route urgency-${t.urgency}` }, routes);
    }
    const g = el("g", {
      id: `task-${t.id}`, class: `task urgency-${t.urgency} ${t.status}`, "data-urgency": t.urgency,
      "data-status": t.status, "data-remaining": t.remaining_steps, "data-target": t.target.name,
    }, layer);
    const bx = tx - 11 + slot * 16;
    const by = ty + 10;
    el("rect", { x: bx, y: by, width: 15, height: 12, rx: 2 }, g);
    const text = el("text", { x: bx + 7.5, y: by + 6 }, g);
    text.textContent = t.remaining_steps;
    const title = el("title", {}, g);
    title.textContent = `task ${t.id}: ${t.urgency} to ${t.target.name}, ${t.remaining_steps} steps left, ${t.status}`;
  }
  const body = clear("task-list");
  for (const t of state.tasks) {
    const row = document.createElement("tr");
    row.className = t.urgency;
    row.id = `task-row-${t.id}`;
    const seconds = Math.round(t.remaining_steps * state.step_s);
    const holder = t.holder === null ? t.status : `${t.status} by UAV ${t.holder}`;
    for (const value of [t.id, t.target.name, t.urgency, `${t.remaining_steps} (${seconds} s)`, holder]) {
      const td = document.createElement("td");
      td.textContent = value;
      row.appendChild(td);
    }
    body.appendChild(row);
  }
  document.getElementById("task-count").textContent = `(${state.tasks.length} / ${state.max_active})`;
}

// UAVs that share a cell are spread on a small ring around it, so each stays visible.
function uavOffsets() {
  const byCell = new Map();
  for (const u of state.uavs) {
    const key = u.cell.join(",");
    if (!byCell.has(key)) byCell.set(key, []);
    byCell.get(key).push(u.id);
  }
  const offsets = new Map();
  for (const ids of byCell.values()) {
    ids.forEach((id, k) => {
      if (ids.length === 1) { offsets.set(id, [0, 0]); return; }
      const angle = (2 * Math.PI * k) / ids.length - Math.PI / 2;
      offsets.set(id, [7 * Math.cos(angle), 7 * Math.sin(angle)]);
    });
  }
  return offsets;
}

function drawUavs() {
  const trails = clear("trail-layer");
  const targets = clear("target-layer");
  const layer = clear("uav-layer");
  const offsets = uavOffsets();
  for (const u of state.uavs) {
    if (u.trail.length > 1) {
      el("polyline", { id: `trail-${u.id}`, class: "trail", points: u.trail.map((c) => px(c).join(",")).join(" ") }, trails);
    }
    const [cx, cy] = px(u.cell);
    const [dx, dy] = offsets.get(u.id);
    const [x, y] = [cx + dx, cy + dy];
    if (u.target) {
      const [gx, gy] = px(u.target);
      el("line", { id: `target-line-${u.id}`, class: "target-line", x1: x, y1: y, x2: gx, y2: gy }, targets);
    }
    const classes = ["uav"];
    if (u.task !== null) classes.push("holding");
    if (u.grounded) classes.push("grounded");
    const g = el("g", {
      id: `uav-${u.id}`, class: classes.join(" "), "data-cell": u.cell.join(","),
      "data-payload": u.payload, "data-task": u.task === null ? "" : u.task,
      "data-battery": u.battery_fraction.toFixed(3),
    }, layer);
    el("circle", { cx: x, cy: y, r: 7 }, g);
    const label = el("text", { x, y }, g);
    label.textContent = u.id;
    const payload = el("text", { x: x + 9, y: y + 9, class: "payload" }, g);
    payload.textContent = u.payload;
    const title = el("title", {}, g);
    title.textContent = `UAV ${u.id} at (${u.cell}) ${u.lat.toFixed(5)}, ${u.lon.toFixed(5)}; payload ` +
      `${u.payload}/${u.payload_max}, battery ${(100 * u.battery_fraction).toFixed(0)}%` +
      (u.task === null ? "" : `, holding task ${u.task}`);
  }
}

const METRIC_ROWS = [
  ["mission time (s)", (s) => s.mission_time_s.toFixed(0)],
  ["delivered", (s) => s.metrics.delivered],
  ["delivered on time", (s) => s.metrics.delivered_on_time],
  ["on time, critical", (s) => `${s.metrics.on_time_critical} / ${s.metrics.created_critical}`],
  ["on time, urgent", (s) => `${s.metrics.on_time_urgent} / ${s.metrics.created_urgent}`],
  ["on time, standard", (s) => `${s.metrics.on_time_standard} / ${s.metrics.created_standard}`],
  ["expired", (s) => s.metrics.expired],
  ["deaths", (s) => s.metrics.deaths],
  ["tasks created", (s) => s.metrics.tasks_created],
  ["conflicts", (s) => s.metrics.conflicts],
  ["distance (km)", (s) => s.metrics.distance_km.toFixed(1)],
  ["energy (Wh)", (s) => s.metrics.energy_wh.toFixed(0)],
  ["episode return", (s) => s.metrics.episode_return.toFixed(1)],
];

function drawPanel() {
  document.getElementById("mode").textContent = state.mode;
  document.getElementById("clock").textContent = `step ${state.step} / ${state.max_steps}`;
  document.getElementById("episode-label").textContent = `episode ${state.episode}, seed ${state.seed}`;
  const status = document.getElementById("status");
  const word = state.done ? "done" : state.paused ? "paused" : "running";
  status.textContent = word;
  status.className = `badge ${word}`;
  const body = clear("metrics-body");
  for (const [name, value] of METRIC_ROWS) {
    const row = document.createElement("tr");
    const a = document.createElement("td");
    a.textContent = name;
    const b = document.createElement("td");
    b.className = "num";
    b.textContent = value(state);
    b.dataset.metric = name;
    row.append(a, b);
    body.appendChild(row);
  }
  const speed = document.getElementById("speed");
  const pace = String(state.steps_per_second);
  if (![...speed.options].some((o) => o.value === pace)) {
    const option = document.createElement("option");
    option.textContent = pace;
    speed.appendChild(option);
  }
  if (document.activeElement !== speed) speed.value = pace;
  const replay = state.replay;
  document.getElementById("timeline").hidden = !replay;
  document.getElementById("request-form-section").hidden = !!replay;
  document.getElementById("btn-reset").hidden = !!replay;
  document.getElementById("btn-resume").textContent = replay ? "Play" : "Resume";
  if (replay) {
    const seek = document.getElementById("seek");
    seek.max = replay.steps;
    if (document.activeElement !== seek) seek.value = replay.position;
    document.getElementById("seek-label").textContent = `${replay.position} / ${replay.steps}`;
    document.getElementById("replay-policy").textContent = `${replay.policy}, ${replay.file}`;
    document.getElementById("episode").value = String(replay.episode);
  }
}

function fillClinics() {
  const select = document.getElementById("clinic");
  if (select.options.length) return;
  for (const f of state.facilities) {
    if (f.kind !== "clinic") continue;
    const option = document.createElement("option");
    option.value = f.name;
    option.textContent = f.name;
    select.appendChild(option);
  }
}

function drawDynamic() {
  drawTasks();
  drawUavs();
  drawPanel();
  for (const f of state.facilities) {
    const inv = f.kind === "clinic" && document.getElementById(`inventory-${f.index}`);
    if (inv) inv.textContent = `stock ${f.inventory.toFixed(1)}`;
  }
  document.body.dataset.step = state.step;
  document.body.dataset.mode = state.mode;
}

function drawAll() {
  drawGrid();
  drawFacilities();
  fillClinics();
  drawDynamic();
}

// ---- events ----------------------------------------------------------------------------

function applyDelta(delta) {
  for (const [key, value] of Object.entries(delta)) {
    if (key === "uavs") {
      for (const u of value) state.uavs[u.id] = u;
    } else if (key === "inventory") {
      let c = 0;
      for (const f of state.facilities) if (f.kind === "clinic") f.inventory = value[c++];
    } else if (key === "metrics") {
      Object.assign(state.metrics, value);
    } else {
      state[key] = value;
    }
  }
}

// Follows the stream; with LIMIT, closes it after that many events (a headless browser
// waits for open requests, so a test asks for a bounded stream).
function follow(limit) {
  const connection = document.getElementById("connection");
  const events = new EventSource("/api/events");
  let received = 0;
  const counted = () => {
    document.body.dataset.events = ++received;
    if (limit && received >= limit) {
      events.close();
      connection.textContent = "closed";
      connection.className = "badge";
    }
  };
  events.addEventListener("open", () => { connection.textContent = "live"; connection.className = "badge online"; });
  events.addEventListener("error", () => {
    if (events.readyState !== EventSource.CLOSED) { connection.textContent = "reconnecting"; connection.className = "badge"; }
  });
  events.addEventListener("state", (e) => { state = JSON.parse(e.data); drawAll(); counted(); });
  events.addEventListener("step", (e) => {
    if (!state) return;
    applyDelta(JSON.parse(e.data));
    drawDynamic();
    counted();
  });
}

// ---- controls --------------------------------------------------------------------------

function wire() {
  document.getElementById("btn-pause").addEventListener("click", () => control({ action: "pause" }));
  document.getElementById("btn-resume").addEventListener("click", () =>
    control({ action: state && state.replay ? "play" : "resume" }));
  document.getElementById("btn-step").addEventListener("click", () => control({ action: "step", steps: 1 }));
  document.getElementById("btn-reset").addEventListener("click", () => control({ action: "reset" }));
  document.getElementById("speed").addEventListener("change", (e) =>
    control({ action: "speed", steps_per_second: Number(e.target.value) }));
  document.getElementById("seek").addEventListener("change", (e) =>
    control({ action: "seek", step: Number(e.target.value) }));
  document.getElementById("episode").addEventListener("change", (e) =>
    control({ action: "episode", episode: Number(e.target.value) }));
  document.getElementById("request-form").addEventListener("submit", async (e) => {
    e.preventDefault();
    const clinic = document.getElementById("clinic").value;
    const urgency = document.getElementById("urgency").value;
    try {
      const answer = await post("/api/requests", { clinic, urgency });
      showMessage(`task ${answer.id}: ${urgency} to ${clinic}, due at step ${answer.deadline_step}`, false);
      await fetchState();
    } catch (err) {
      showMessage(err.message, true);
    }
  });
}

async function loadReplayIndex() {
  const response = await fetch("/api/replay");
  if (!response.ok) return;
  const index = await response.json();
  const select = document.getElementById("episode");
  for (const e of index.episodes) {
    const option = document.createElement("option");
    option.value = String(e.episode);
    option.textContent = `${e.episode} (${e.steps} steps)`;
    select.appendChild(option);
  }
}

// ?episode=E&step=T (replay): pause there first, so a link or a test shows one moment.
// ?events=off: draw once without following the stream; ?events=N: follow N events.
async function start() {
  wire();
  await fetchState();
  if (state.mode === "replay") {
    await loadReplayIndex();
    if (params.has("episode")) await control({ action: "episode", episode: Number(params.get("episode")) });
    if (params.has("step")) {
      await control({ action: "pause" });
      await control({ action: "seek", step: Number(params.get("step")) });
    }
  }
  document.body.dataset.ready = "1";
  document.body.dataset.firstStep = state.step;
  const events = params.get("events");
  if (events !== "off") follow(events ? Number(events) : 0);
}

start().catch((e) => showMessage(String(e), true));
