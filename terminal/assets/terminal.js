// The guidefleet operator terminal: the queue, the focused request's scene, the fleet.
// It talks to the orchestrator over one WebSocket (/ws): snapshots arrive, commands go
// (docs/terminal.md). No libraries: plain DOM and SVG.
//
// At a thousand robots a snapshot is still small: the queue's counts and its head, the fleet's
// summary and the robots on screen (the page says which with a "view" message as the fleet panel
// scrolls or is filtered). An observation or a scene is sent once; the page keeps what its latest
// snapshot names.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
// Each hand's parts in the end-effector frame, from core/robot_geometry.cc (a test checks that
// they agree): x_min, x_max, y_min, y_max of the palm, the left and right fingers, the forearm.
const HANDS = {
  "prototype": [[-0.110, 0.000, -0.040, 0.040], [-0.050, 0.055, 0.040, 0.070], [-0.050, 0.055, -0.070, -0.040], [-0.620, -0.110, -0.030, 0.030]],
  "compact": [[-0.070, -0.040, -0.055, 0.055], [-0.040, 0.045, 0.040, 0.055], [-0.040, 0.045, -0.055, -0.040], [-0.620, -0.070, -0.030, 0.030]],
  "prototype-deep-grasp": [[-0.150, -0.040, -0.040, 0.040], [-0.090, 0.055, 0.040, 0.070], [-0.090, 0.055, -0.070, -0.040], [-0.620, -0.150, -0.030, 0.030]],
  "compact-shallow-grasp": [[-0.070, 0.000, -0.055, 0.055], [-0.040, 0.045, 0.040, 0.055], [-0.040, 0.045, -0.055, -0.040], [-0.620, -0.070, -0.030, 0.030]],
};
const NUDGE_M = 0.01;

const params = new URLSearchParams(location.search);
// Who this page answers as is the server's to say: the access token it was opened with (kept in
// an HttpOnly cookie) grants an operator's name, told in the hello (docs/terminal.md).
let operatorName = "";

const state = {
  socket: null,
  snapshot: null,
  receivedAt: 0,      // performance.now() when the snapshot arrived
  messageAt: 0,       // performance.now() when the latest message arrived, before parsing
  focusedId: null,
  selected: null,     // object name
  target: null,       // {x, y}
  reach: false,       // "reach the goal" staged
  staged: null,       // the request's suggestion as staged: {reach} or {object, x, y}; null if none
  watch: false,       // this page only watches
  claimRefused: new Set(),
  reported: new Set(),  // request ids whose drawing we reported
  seen: new Set(),      // request ids this page has listed (a new one in the background alerts)
  sceneKey: null,       // what the scene panel shows now
  seq: 0,
  observations: new Map(),  // request id -> observation, as sent once
  scenes: new Map(),        // robot id + " " + job id -> the job's scene, as sent once
  view: { show: "all", robot: "", first: 0, count: 24 },  // what the fleet panel asks to see
  viewSent: "",             // the last view sent, as JSON
  viewTimer: null,
  tiles: new Map(),         // robot id -> {tile, svg, drawn, said}: the tiles on screen
  queueKey: null,           // what the queue panel's rows say now (renderQueue)
  fleetKey: null,           // what the fleet's summary says now (renderFleetSummary)
  // When the page first showed each request, counted or listed (the latest ARRIVALS_KEPT): what
  // bench/fleet-load reads as "shown". Each is [on screen, snapshot made, snapshot received], ms
  // since the epoch (made by the orchestrator's clock, the others by the page's).
  arrivals: new Map(),
  drawnPending: [], drawnTimer: null, drawnLast: 0,
};
const ARRIVALS_KEPT = 5000;
const TILE_H = 252, TILE_GAP = 8, ROW_H = TILE_H + TILE_GAP;
const DRAWN_EVERY_MS = 100;  // at most ten "drawn" reports a second, under the command rate
window.guidefleet = { arrivals: () => Object.fromEntries(state.arrivals) };
// The sizes drawing needs, kept up to date by a ResizeObserver: reading them from the layout on
// every snapshot would force a layout of the whole page each time.
const layout = { sceneWidth: 0, sceneHeight: 0, listWidth: 0, listHeight: 0 };

const $ = (id) => document.getElementById(id);

function el(tag, attrs, parent) {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

function html(tag, cls, text, parent) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}

function fmt(x, digits = 2) { return Number(x).toFixed(digits); }

// ---- connection -------------------------------------------------------------------------

function connect() {
  const url = (location.protocol === "https:" ? "wss://" : "ws://") + location.host +
    "/ws" + (params.get("watch") === "1" ? "?watch=1" : "");
  const socket = new WebSocket(url);
  state.socket = socket;
  socket.onopen = () => {
    $("connection").textContent = "connected";
    $("connection").className = "";
    state.viewSent = "";
    sendView();
  };
  socket.onclose = () => {
    $("connection").textContent =
      "disconnected, retrying… (if guidefleet restarted, open the new address it printed)";
    $("connection").className = "bad";
    setTimeout(connect, 1000);
  };
  socket.onmessage = (event) => {
    state.messageAt = performance.now();
    const message = JSON.parse(event.data);
    if (message.type === "hello") onHello(message);
    else if (message.type === "snapshot") onSnapshot(message);
    else if (message.type === "result") onResult(message);
  };
}

function onHello(hello) {
  operatorName = hello.operator;
  state.watch = hello.watch;
  document.body.classList.toggle("watching", state.watch);
  $("operator").textContent = state.watch ? "watching (the synthetic operator answers)"
    : "operator " + operatorName;
}

function send(command) {
  if (!state.socket || state.socket.readyState !== WebSocket.OPEN) {
    showMessage("not connected to the orchestrator; the command was not sent", true);
    return false;
  }
  command.seq = ++state.seq;
  state.socket.send(JSON.stringify(command));
  return true;
}

function onResult(r) {
  if (r.ok) {
    if (r.op === "answer") { showMessage("sent to " + robotOf(r.request_id), false); clearAction(); }
    return;
  }
  if (r.op === "claim") {
    state.claimRefused.add(r.request_id);
    if (state.focusedId === r.request_id) { state.focusedId = null; render(); }
    return;
  }
  showMessage("refused: " + r.error, true);
}

function robotOf(requestId) {
  const r = (state.snapshot?.requests || []).find((q) => q.request_id === requestId);
  return r ? r.robot_id : requestId;
}

// ---- snapshot and focus -----------------------------------------------------------------

// What the snapshot left out the page holds from before; it keeps what this snapshot names. A
// snapshot without the fleet's part (sent between the fleet's frames) keeps the last one's.
function resolveHeld(snapshot) {
  if (!("robots" in snapshot)) {
    const last = state.snapshot;
    snapshot.robots = last ? last.robots : [];
    if (last && last.view) snapshot.view = last.view;
    if (last && last.fleet) snapshot.fleet = last.fleet;
  }
  const observations = new Map(), scenes = new Map();
  for (const r of snapshot.requests) {
    if (!("observation" in r)) r.observation = state.observations.get(r.request_id) ?? null;
    if (r.observation !== null) observations.set(r.request_id, r.observation);
  }
  for (const t of snapshot.robots) {
    const key = t.robot_id + " " + t.job_id;
    if (!("scene" in t)) t.scene = state.scenes.get(key) ?? null;
    if (t.scene !== null) scenes.set(key, t.scene);
  }
  state.observations = observations;
  state.scenes = scenes;
}

function onSnapshot(snapshot) {
  resolveHeld(snapshot);
  // The focused request left the queue without our answer: say why.
  const was = state.focusedId;
  if (!state.watch && was && !snapshot.requests.some((r) => r.request_id === was)) {
    const gone = (snapshot.closed || []).find((r) => r.request_id === was);
    if (gone && !(gone.state === "answered" && gone.operator === operatorName)) {
      showMessage(`${gone.robot_id}'s request was ${gone.state}: ${gone.reason}`, true);
    }
  }
  alertIfNew(snapshot);
  state.snapshot = snapshot;
  state.receivedAt = performance.now();
  const received = performance.timeOrigin + state.messageAt;  // before it was parsed
  // A refused claim stands while another operator holds the request; once it is claimed or gone,
  // forget it, so that a request whose claim lapsed can be taken again.
  for (const id of [...state.claimRefused]) {
    const r = snapshot.requests.find((q) => q.request_id === id);
    if (!r || r.state === "claimed") state.claimRefused.delete(id);
  }
  render();
  // Once it is on screen: note when each new request was first shown (counted, or listed), and
  // report the listed ones as drawn.
  requestAnimationFrame(() => {
    const at = performance.timeOrigin + performance.now();
    for (const id of [...(snapshot.arrived || []), ...snapshot.requests.map((r) => r.request_id)]) {
      if (state.arrivals.has(id)) continue;
      state.arrivals.set(id, [at, snapshot.now_ms, received]);
      if (state.arrivals.size > ARRIVALS_KEPT) state.arrivals.delete(state.arrivals.keys().next().value);
    }
    const fresh = snapshot.requests.map((r) => r.request_id).filter((id) => !state.reported.has(id));
    fresh.forEach((id) => state.reported.add(id));
    reportDrawn(fresh);
  });
}

// Sends what was drawn at once, unless a report went less than DRAWN_EVERY_MS ago: then with the
// next one.
function reportDrawn(ids) {
  state.drawnPending.push(...ids);
  if (state.drawnPending.length === 0 || state.drawnTimer) return;
  const wait = Math.max(0, state.drawnLast + DRAWN_EVERY_MS - performance.now());
  state.drawnTimer = setTimeout(() => {
    state.drawnTimer = null;
    state.drawnLast = performance.now();
    const batch = state.drawnPending.splice(0, 500);
    if (batch.length > 0) send({ op: "drawn", request_ids: batch });
    if (state.drawnPending.length > 0) reportDrawn([]);
  }, wait);
}

// While the page is in the background, a new request shows in the tab's title and, if the operator
// ticked "sound", beeps; the title comes back when the page does.
const BASE_TITLE = document.title;
function alertIfNew(snapshot) {
  // A new request anywhere in the queue (`arrived`), or one listed for the first time.
  const fresh = [...(snapshot.arrived || []), ...snapshot.requests.map((r) => r.request_id)]
    .filter((id) => !state.seen.has(id));
  fresh.forEach((id) => state.seen.add(id));
  if (state.seen.size > ARRIVALS_KEPT) state.seen = new Set(fresh);
  if (document.hidden && fresh.length > 0 && !state.watch) {
    const open = snapshot.queue ? snapshot.queue.open : snapshot.requests.length;
    document.title = `(${open}) ${fresh[0].split("/")[0]} asks · ${BASE_TITLE}`;
    if ($("sound").checked) beep();
  }
  if (!document.hidden) document.title = BASE_TITLE;
}
document.addEventListener("visibilitychange", () => { if (!document.hidden) document.title = BASE_TITLE; });

function beep() {
  try {
    const audio = new (window.AudioContext || window.webkitAudioContext)();
    const tone = audio.createOscillator();
    tone.frequency.value = 880;
    tone.connect(audio.destination);
    tone.start();
    tone.stop(audio.currentTime + 0.15);
  } catch (e) { /* no audio: the title still says it */ }
}

// The operator takes request `id` out of the policy's order: the one held now goes back ("later"),
// the chosen one is claimed and focused with its suggestion staged.
function take(id) {
  const requests = state.snapshot?.requests || [];
  const r = requests.find((q) => q.request_id === id);
  if (!r || state.watch || id === state.focusedId) return;
  if (r.state === "claimed" && r.operator !== operatorName) {
    showMessage(`${r.robot_id}'s request is being answered by ${r.operator}`, true);
    return;
  }
  const current = focused();
  if (current && current.state === "claimed" && current.operator === operatorName)
    send({ op: "later", request_id: current.request_id });
  clearAction();
  state.focusedId = id;
  state.claimRefused.delete(id);
  stageSuggestion(r);
  if (r.state !== "claimed") send({ op: "claim", request_id: id });
  showMessage("", false);
  render();
}

function mine(r) {
  return (r.state === "claimed" && r.operator === operatorName) ||
    ((r.state === "pending" || r.state === "shown") && !state.claimRefused.has(r.request_id));
}

function focused() {
  return (state.snapshot?.requests || []).find((r) => r.request_id === state.focusedId) || null;
}

// Keeps the focus on a request this operator holds or can take: ours first, else the head.
function updateFocus() {
  const requests = state.snapshot?.requests || [];
  if (state.watch) {  // show what is being answered, else the head; claim nothing
    const next = requests.find((r) => r.state === "claimed") || requests[0] || null;
    state.focusedId = next ? next.request_id : null;
    return;
  }
  const current = focused();
  if (current && mine(current)) return;
  const held = requests.find((r) => r.state === "claimed" && r.operator === operatorName);
  const next = held || requests.find(mine) || null;
  const moved = (next?.request_id || null) !== state.focusedId;
  if (moved) clearAction();
  state.focusedId = next ? next.request_id : null;
  if (moved && next) stageSuggestion(next);
  if (next && next.state !== "claimed") send({ op: "claim", request_id: next.request_id });
}

// ---- geometry ---------------------------------------------------------------------------

// A view of the shelf from above with its open side at the bottom: world (x, y) -> screen (u, v).
function makeView(shelf, widthPx, heightPx, marginPx) {
  const side = shelf.open_side;
  const axes = {
    x_min: (x, y) => [-y, -x], x_max: (x, y) => [y, x],
    y_min: (x, y) => [x, -y], y_max: (x, y) => [-x, y],
  }[side] || ((x, y) => [-y, -x]);
  const inverse = {
    x_min: (u, v) => [-v, -u], x_max: (u, v) => [v, u],
    y_min: (u, v) => [u, -v], y_max: (u, v) => [-v, -u],
  }[side] || ((u, v) => [-v, -u]);
  const t = shelf.wall_thickness || 0.01;
  const corners = [[shelf.x_min - t, shelf.y_min - t], [shelf.x_max + t, shelf.y_max + t]]
    .map(([x, y]) => axes(x, y));
  const u0 = Math.min(corners[0][0], corners[1][0]), u1 = Math.max(corners[0][0], corners[1][0]);
  const v0 = Math.min(corners[0][1], corners[1][1]);
  let v1 = Math.max(corners[0][1], corners[1][1]);
  v1 += 0.12;  // room for the hand in front of the open side
  const scale = Math.min((widthPx - 2 * marginPx) / (u1 - u0), (heightPx - 2 * marginPx) / (v1 - v0));
  const du = (widthPx - scale * (u1 - u0)) / 2, dv = (heightPx - scale * (v1 - v0)) / 2;
  return {
    scale,
    toScreen(x, y) { const [u, v] = axes(x, y); return [du + (u - u0) * scale, dv + (v - v0) * scale]; },
    toWorld(px, py) { return inverse((px - du) / scale + u0, (py - dv) / scale + v0); },
  };
}

function inside(shelf, x, y) {
  return x >= shelf.x_min && x <= shelf.x_max && y >= shelf.y_min && y <= shelf.y_max;
}

function polygon(view, points) {
  return points.map(([x, y]) => view.toScreen(x, y).map((c) => fmt(c, 1)).join(",")).join(" ");
}

function rectangle(view, cx, cy, yaw, x0, x1, y0, y1) {
  const c = Math.cos(yaw), s = Math.sin(yaw);
  return polygon(view, [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map(
    ([px, py]) => [cx + c * px - s * py, cy + s * px + c * py]));
}

// Draws the shelf, the objects at `poses` (name -> {x, y, yaw}), the gripper at `robot`.
function drawScene(svg, scene, poses, robot, options) {
  // A tile passes its size: reading it from the layout for every tile would force a layout each.
  const box = options.width ? { width: options.width, height: options.height } : svg.getBoundingClientRect();
  const w = box.width || 400, h = box.height || 300;
  svg.setAttribute("viewBox", `0 0 ${w} ${h}`);
  svg.replaceChildren();
  const shelf = scene.shelf;
  const view = makeView(shelf, w, h, options.small ? 4 : 14);
  const t = shelf.wall_thickness || 0.01;
  el("polygon", { points: polygon(view, [[shelf.x_min, shelf.y_min], [shelf.x_max, shelf.y_min],
    [shelf.x_max, shelf.y_max], [shelf.x_min, shelf.y_max]]), fill: "#fbf7ef", stroke: "none" }, svg);
  const walls = {
    x_min: [[shelf.x_min - t, shelf.x_min, shelf.y_min - t, shelf.y_max + t]],
    x_max: [[shelf.x_max, shelf.x_max + t, shelf.y_min - t, shelf.y_max + t]],
    y_min: [[shelf.x_min - t, shelf.x_max + t, shelf.y_min - t, shelf.y_min]],
    y_max: [[shelf.x_min - t, shelf.x_max + t, shelf.y_max, shelf.y_max + t]],
  };
  const open = {  // the open side, dashed
    x_min: [[shelf.x_min, shelf.y_min], [shelf.x_min, shelf.y_max]],
    x_max: [[shelf.x_max, shelf.y_min], [shelf.x_max, shelf.y_max]],
    y_min: [[shelf.x_min, shelf.y_min], [shelf.x_max, shelf.y_min]],
    y_max: [[shelf.x_min, shelf.y_max], [shelf.x_max, shelf.y_max]],
  }[shelf.open_side];
  if (open) {
    const [[ax, ay], [bx, by]] = open.map(([x, y]) => view.toScreen(x, y));
    el("line", { x1: fmt(ax, 1), y1: fmt(ay, 1), x2: fmt(bx, 1), y2: fmt(by, 1), stroke: "#9aa1ae",
      "stroke-width": 1.5, "stroke-dasharray": "6 5", "pointer-events": "none" }, svg);
  }
  for (const [side, rects] of Object.entries(walls)) {
    if (side === shelf.open_side) continue;
    for (const [x0, x1, y0, y1] of rects) {
      el("polygon", { points: rectangle(view, 0, 0, 0, x0, x1, y0, y1), fill: "#5b6272" }, svg);
    }
  }
  for (const o of scene.objects) {
    const pose = poses[o.name] || o;
    const g = el("g", { class: "object" + (o.goal ? " goal" : "") + (options.selected === o.name ? " selected" : ""),
      "data-name": o.name }, svg);
    const fill = o.goal ? "#22a35a" : "#93b4e8", stroke = o.goal ? "#14703c" : "#3b5b93";
    if (o.shape === "box") {
      el("polygon", { class: "body", points: rectangle(view, pose.x, pose.y, pose.yaw || 0,
        -o.size_x / 2, o.size_x / 2, -o.size_y / 2, o.size_y / 2), fill, stroke, "stroke-width": 1.5 }, g);
    } else {
      const [cx, cy] = view.toScreen(pose.x, pose.y);
      el("circle", { class: "body", cx: fmt(cx, 1), cy: fmt(cy, 1), r: fmt(o.radius * view.scale, 1),
        fill, stroke, "stroke-width": 1.5 }, g);
    }
    if (!options.small) {
      const [lx, ly] = view.toScreen(pose.x, pose.y);
      const label = el("text", { class: "label", x: fmt(lx, 1), y: fmt(ly + 4, 1), "text-anchor": "middle",
        fill: o.goal ? "#fff" : "#1d2330" }, g);
      label.textContent = o.name;
    }
  }
  if (robot) {
    for (const [x0, x1, y0, y1] of HANDS[scene.robot.hand] || HANDS.prototype) {
      el("polygon", { points: rectangle(view, robot.x, robot.y, robot.yaw, x0, x1, y0, y1),
        fill: "#f59e0b", stroke: "#92400e", "stroke-width": 1, "pointer-events": "none" }, svg);
    }
  }
  if (options.target) {
    const [cx, cy] = view.toScreen(options.target.x, options.target.y);
    const from = options.selected && poses[options.selected];
    if (from) {
      const [fx, fy] = view.toScreen(from.x, from.y);
      el("line", { x1: fmt(fx, 1), y1: fmt(fy, 1), x2: fmt(cx, 1), y2: fmt(cy, 1), stroke: "#d97706",
        "stroke-width": 2, "pointer-events": "none" }, svg);
    }
    el("circle", { class: "target", cx: fmt(cx, 1), cy: fmt(cy, 1),
      r: fmt(options.diameter / 2 * view.scale, 1) }, svg);
  }
  return view;
}

// ---- rendering --------------------------------------------------------------------------

function render() {
  updateFocus();
  renderHeader();
  renderQueue();
  renderScene();
  renderFleet();
}

function renderHeader() {
  const select = $("policy");
  const snapshot = state.snapshot;
  if (!snapshot) return;
  if (select.options.length !== snapshot.policies.length) {
    select.replaceChildren(...snapshot.policies.map((p) => new Option(p, p)));
  }
  if (document.activeElement !== select) select.value = snapshot.policy;
}

function elapsed() { return (performance.now() - state.receivedAt) / 1000; }

// The rows the queue panel lists, in service order: every request an operator can take that the
// snapshot carries (the head), and of those being answered by others only the first few.
const THEIRS_LISTED = 3;
function listedRequests() {
  const requests = state.snapshot?.requests || [];
  let theirs = 0;
  return requests.filter((r) => {
    if (!(r.state === "claimed" && r.operator !== operatorName)) return true;
    return theirs++ < THEIRS_LISTED;
  });
}

// Sets an element's text, class or style only when it differs: the page draws dozens of
// snapshots a second, and an unchanged write still costs the browser a style pass.
function setText(node, text) { if (node.textContent !== text) node.textContent = text; }
function setClass(node, cls) { if (node.className !== cls) node.className = cls; }
function setStyle(node, name, value) { if (node.style[name] !== value) node.style[name] = value; }

// The queue panel: its counts and its rows, rebuilt only when what they say changed.
function renderQueue() {
  const list = $("queue");
  const snapshot = state.snapshot;
  const requests = snapshot?.requests || [];
  const counts = snapshot?.queue || { open: requests.length, claimable: 0, claimed: 0, deferred: 0, ahead: 0 };
  setText($("queue-count"), counts.open ? `(${counts.open})` : "");
  const parts = [];
  if (counts.claimable) parts.push(`${counts.claimable} waiting for an operator`);
  if (counts.claimed) parts.push(`${counts.claimed} being answered`);
  if (counts.deferred) parts.push(`${counts.deferred} put off`);
  if (counts.ahead) parts.push(`${counts.ahead} asking ahead`);
  setText($("queue-summary"), parts.join(" · "));
  // What each row says, then the rows, if that differs from what is on screen.
  const dt = elapsed();
  const rows = listedRequests().map((r) => {
    const theirs = r.state === "claimed" && r.operator !== operatorName;
    const wait = r.waiting_s + dt;
    const left = r.time_left_s - (r.budget_runs_while_waiting ? dt : 0);
    const notes = [[`${fmt(Math.max(0, left), 0)} s of budget left · ${r.actions_so_far} actions` +
      (r.last_outcome ? ` · last: ${r.last_outcome}` : ""), "meta"]];
    if (r.observation && r.observation.expected_after)
      notes.push([`asks ahead: after ${r.observation.expected_after}`, "meta ahead"]);
    if (r.observation && r.observation.replaces) notes.push([r.observation.replaces, "meta"]);
    if (theirs) notes.push([`being answered by ${r.operator}`, "meta"]);
    else if (r.deferred) notes.push(["deferred (later)", "meta"]);
    return {
      id: r.request_id, robot: r.robot_id, theirs, mine: r.state === "claimed" && !theirs,
      claimable: r.state !== "claimed", cls: (r.request_id === state.focusedId ? "focused" : "") + (theirs ? " theirs" : ""),
      wait: `waiting ${fmt(wait, 0)} s`, long: wait > 30, notes,
    };
  });
  const moreTheirs = counts.claimed - rows.filter((r) => r.theirs).length - rows.filter((r) => r.mine).length;
  const moreWaiting = counts.claimable - rows.filter((r) => r.claimable).length;
  const key = JSON.stringify([requests.length === 0, rows, moreTheirs, moreWaiting]);
  if (key === state.queueKey) return;
  state.queueKey = key;
  list.replaceChildren();
  if (requests.length === 0) { html("li", "empty", "No robot is waiting.", list); return; }
  for (const row of rows) {
    const li = html("li", row.cls, undefined, list);
    li.dataset.id = row.id;
    li.onclick = () => take(row.id);
    const top = html("div", "top", undefined, li);
    html("span", "robot", row.robot, top);
    html("span", "wait" + (row.long ? " long" : ""), row.wait, top);
    for (const [text, cls] of row.notes) html("div", cls, text, li);
  }
  if (moreWaiting > 0) html("li", "more", `… and ${moreWaiting} more waiting`, list);
  if (moreTheirs > 0) html("li", "more", `… and ${moreTheirs} more being answered by others`, list);
}

function currentPoses(request) {
  const poses = {};
  for (const o of request.observation.objects) poses[o.name] = o;
  return poses;
}

function renderScene() {
  const r = focused();
  const svg = $("scene");
  const buttons = ["send", "reach", "later", "cancel"].map($);
  if (!r || !r.observation) {
    $("scene-title").textContent = "No request waiting";
    $("scene-info").textContent = "";
    $("action").textContent = "";
    svg.replaceChildren();
    state.sceneKey = null;
    buttons.forEach((b) => { b.disabled = true; });
    return;
  }
  buttons.forEach((b) => { b.disabled = state.watch; });
  // Redraw only when what is drawn changed: a click must not land on a replaced element.
  const box = { width: layout.sceneWidth, height: layout.sceneHeight };
  const key = JSON.stringify([r.request_id, state.selected, state.target, state.reach, box.width, box.height]);
  if (key === state.sceneKey) return;
  state.sceneKey = key;
  // A look-ahead shows the scene the robot expects after its current action, not the one now.
  const ahead = r.observation.expected_after;
  $("scene-title").textContent = ahead
    ? `${r.robot_id} asks ahead: the scene expected after ${ahead}`
    : `${r.robot_id} asks for an action` + (r.observation.replaces ? ` (${r.observation.replaces})` : "");
  $("scene-info").textContent = `${r.observation.scene.name} · request ${r.request_id} · ` +
    `${r.actions_so_far} actions so far` + (r.last_outcome ? ` · last: ${r.last_outcome}` : "");
  const view = drawScene(svg, r.observation.scene, currentPoses(r), r.observation.robot, {
    selected: state.selected, target: state.target, diameter: state.snapshot.target_diameter_m,
    width: box.width, height: box.height,
  });
  svg.onclick = state.watch ? null : (event) => onSceneClick(event, r, view);
  $("action").textContent = describeAction();
}

function describeAction() {
  if (state.watch) return "Watching: the synthetic operator answers; this page's token does not answer.";
  if (basis() === "suggestion") {
    const s = state.staged;
    const what = s.reach ? "reach for the goal"
      : `push ${s.object} to (${fmt(s.x)}, ${fmt(s.y)})`;
    return `Suggested: ${what} — Enter to accept, or change it` + (s.note ? ` (${s.note})` : "");
  }
  if (state.reach) return "Reach for the goal — Enter to send";
  if (state.selected && state.target)
    return `Push ${state.selected} to (${fmt(state.target.x)}, ${fmt(state.target.y)}) — Enter to send`;
  if (state.selected) return `Push ${state.selected}: click where it should go`;
  return "Click an object to push, or the goal to reach for it.";
}

// The fleet panel: the summary, the filters, and tiles for the robots on screen only. The list
// scrolls over its full height; the page asks for the robots the scroll shows (sendView).
function renderFleet() {
  const snapshot = state.snapshot;
  if (!snapshot) return;
  renderFleetSummary(snapshot);
  renderTiles(snapshot);
}

function renderFleetSummary(snapshot) {
  const f = snapshot.fleet || { robots: snapshot.robots.length, lost: 0, faulted: 0, waiting: 0, by_state: {} };
  const v = snapshot.view || { first: 0, matching: snapshot.robots.length };
  const key = JSON.stringify([f, v, snapshot.robots.length, state.view.show, state.view.robot]);
  if (key === state.fleetKey) return;  // as drawn
  state.fleetKey = key;
  $("fleet-count").textContent = f.robots ? `(${f.robots})` : "";
  const summary = $("fleet-summary");
  summary.replaceChildren();
  const add = (cls, text) => { html("span", cls, text, summary); html("span", "", " · ", summary); };
  if (f.faulted) add("faulted", `${f.faulted} faulted`);  // faults first: what needs a person
  if (f.lost) add("lost", `${f.lost} lost`);
  if (f.waiting) add("waiting", `${f.waiting} waiting`);
  for (const [name, n] of Object.entries(f.by_state || {})) {
    if (name !== "waiting" && name !== "speculating") add("", `${n} ${name}`);
  }
  if (summary.lastChild) summary.lastChild.remove();
  const counts = { all: f.robots, waiting: f.waiting, faulted: f.faulted, lost: f.lost };
  for (const b of document.querySelectorAll("#fleet-filters button")) {
    b.textContent = `${b.dataset.show} (${counts[b.dataset.show] ?? 0})`;
    b.classList.toggle("active", b.dataset.show === state.view.show);
  }
  const shown = snapshot.robots.length;
  const what = state.view.show === "all" ? "" : ` ${state.view.show}`;
  const of = state.view.robot ? ` matching "${state.view.robot}"` : "";
  $("fleet-range").textContent = v.matching === 0 ? `no${what} robots${of}`
    : `${v.first + 1}-${v.first + shown} of ${v.matching}${what} robots${of}`;
}

function tileWidth() {
  return Math.max(120, (layout.listWidth - TILE_GAP) / 2);
}

function renderTiles(snapshot) {
  const fleet = $("fleet");
  const v = snapshot.view || { first: 0, matching: snapshot.robots.length };
  setStyle(fleet, "height", `${Math.ceil(v.matching / 2) * ROW_H}px`);
  const waiting = {};
  for (const r of snapshot.requests) waiting[r.robot_id] = r;
  const focus = focused();
  const dt = elapsed();
  const width = tileWidth();
  const keep = new Set();
  snapshot.robots.forEach((robot, i) => {
    keep.add(robot.robot_id);
    let t = state.tiles.get(robot.robot_id);
    if (!t) {
      const tile = html("div", "tile", undefined, fleet);
      tile.dataset.robot = robot.robot_id;
      t = { tile, text: html("div", "", undefined, tile), svg: el("svg", { "data-robot": robot.robot_id }), foot: null, drawn: "", said: "" };
      tile.appendChild(t.svg);
      t.foot = html("div", "", undefined, tile);
      state.tiles.set(robot.robot_id, t);
    }
    const at = v.first + i;
    setStyle(t.tile, "top", `${Math.floor(at / 2) * ROW_H}px`);
    setStyle(t.tile, "left", at % 2 ? `${width + TILE_GAP}px` : "0px");
    setStyle(t.tile, "width", `${width}px`);
    setClass(t.tile, "tile" + (waiting[robot.robot_id] || robot.state === "waiting" ? " asking" : "") +
      (focus && focus.robot_id === robot.robot_id ? " focused" : "") + (robot.alive ? "" : " lost") +
      (robot.fault ? " faulted" : ""));
    // While it waits, a robot reports nothing: its time used comes from its request.
    const request = waiting[robot.robot_id];
    const usedS = request && request.budget_runs_while_waiting
      ? robot.budget_s - (request.time_left_s - dt) : robot.used_s;
    // The words are rewritten only when what they say changed (the time used, in whole seconds).
    const said = JSON.stringify([robot.robot_id, robot.backend, robot.alive, robot.state, robot.phase,
      robot.fault, fmt(usedS, 0), robot.budget_s, robot.actions, robot.last_action]);
    if (said !== t.said) {
      t.said = said;
      sayTile(t, robot, usedS);
    }
    drawTile(t, robot, width - 14);
  });
  for (const [id, t] of state.tiles) {
    if (!keep.has(id)) { t.tile.remove(); state.tiles.delete(id); }
  }
}

// A tile's words: the robot, its state, its fault, its time used and its latest action.
function sayTile(t, robot, usedS) {
  t.text.replaceChildren();
  html("span", "name", robot.robot_id + (robot.backend && robot.backend !== "sim" ? ` (${robot.backend})` : ""), t.text);
  html("span", "state", robot.alive ? (robot.state + (robot.phase ? ": " + robot.phase : "")) : "lost", t.text);
  // A real robot's fault (stale motion capture, emergency stop): what the operator must fix.
  if (robot.fault) html("div", "fault", robot.fault, t.text);
  t.foot.replaceChildren();
  const bar = html("div", "bar", undefined, t.foot);
  const used = robot.budget_s > 0 ? Math.min(1, usedS / robot.budget_s) : 0;
  html("div", "", undefined, bar).style.width = `${fmt(100 * used, 1)}%`;
  html("div", "meta", `${fmt(usedS, 0)} / ${fmt(robot.budget_s, 0)} s used · ${robot.actions} actions`, t.foot);
  const last = robot.last_action;
  if (last) {
    const outcome = last.outcome || "";
    const what = last.object ? `${last.object} → (${fmt(last.x)}, ${fmt(last.y)})` : "reach";
    // A reach has no outcome of its own: the run's result says how it ended.
    html("div", "meta " + (outcome === "succeeded" ? "outcome-succeeded" : outcome ? "outcome-failed" : ""),
      `last: ${what}` + (outcome ? `: ${outcome}` : ""), t.foot);
  }
}

// A tile's picture, redrawn only when what it shows changed.
function drawTile(t, robot, svgWidth) {
  const drawn = JSON.stringify([robot.job_id, robot.pose ? robot.pose.at_ms : 0, !!robot.scene, svgWidth]);
  if (drawn === t.drawn) return;
  t.drawn = drawn;
  if (!robot.scene) { t.svg.replaceChildren(); return; }
  const poses = {};
  if (robot.pose) robot.scene.objects.forEach((o, k) => {
    const xy = robot.pose.objects[k];
    if (xy) poses[o.name] = { x: xy[0], y: xy[1], yaw: o.yaw };
  });
  drawScene(t.svg, robot.scene, poses, robot.pose ? robot.pose.robot : robot.scene.robot,
    { small: true, width: svgWidth, height: 150 });
}

// Asks for the robots the fleet list shows now (after the scroll settles, or at once).
function sendView(soon) {
  const list = $("fleet-list");
  const firstRow = Math.floor(list.scrollTop / ROW_H);
  const rows = Math.ceil(layout.listHeight / ROW_H) + 1;
  state.view.first = firstRow * 2;
  state.view.count = Math.min(200, Math.max(2, rows * 2));
  const text = JSON.stringify(state.view);
  if (text === state.viewSent) return;
  clearTimeout(state.viewTimer);
  state.viewTimer = setTimeout(() => {
    if (!state.socket || state.socket.readyState !== WebSocket.OPEN) return;
    state.viewSent = text;
    state.socket.send(JSON.stringify({ op: "view", ...state.view }));
  }, soon ? 80 : 0);
}

function setShow(show) {
  state.view.show = show;
  $("fleet-list").scrollTop = 0;
  sendView(false);
  if (state.snapshot) renderFleetSummary(state.snapshot);
}

// ---- operator actions -------------------------------------------------------------------

function showMessage(text, error) {
  const m = $("message");
  m.textContent = text;
  m.className = error ? "error" : "ok";
}

function clearAction() {
  state.selected = null;
  state.target = null;
  state.reach = false;
  state.staged = null;
}

// Stages the request's suggested action, if it carries one: Enter sends it as it is.
function stageSuggestion(r) {
  const s = r.observation && r.observation.suggestion;
  if (!s) return;
  if (s.action === "reach") {
    state.reach = true;
    state.staged = { reach: true, note: s.note };
  } else {
    state.selected = s.object;
    state.target = { x: s.x, y: s.y };
    state.staged = { reach: false, object: s.object, x: s.x, y: s.y, note: s.note };
  }
}

// How what is staged now relates to the suggestion: "suggestion", "changed", "own", or null when
// the request carried none.
function basis() {
  const s = state.staged;
  if (!s) return null;
  if (s.reach) return state.reach ? "suggestion" : "own";
  if (state.reach || state.selected !== s.object) return "own";
  const same = state.target && state.target.x === s.x && state.target.y === s.y;
  return same ? "suggestion" : "changed";
}

function objectAt(event) {
  const g = event.target.closest && event.target.closest(".object");
  return g ? g.dataset.name : null;
}

function onSceneClick(event, request, view) {
  const scene = request.observation.scene;
  const name = objectAt(event);
  if (name) {
    const object = scene.objects.find((o) => o.name === name);
    if (object.goal) { stageReach(); return; }
    state.selected = name;
    state.reach = false;
    state.target = null;
    showMessage("", false);
    renderScene();
    return;
  }
  if (!state.selected) { showMessage("select an object to push first (click it, or press Tab)", true); return; }
  const box = $("scene").getBoundingClientRect();
  const [x, y] = view.toWorld(event.clientX - box.left, event.clientY - box.top);
  placeTarget(scene, x, y);
}

function placeTarget(scene, x, y) {
  const s = scene.shelf;
  if (!inside(s, x, y)) {
    showMessage(`the target (${fmt(x)}, ${fmt(y)}) is outside the shelf: x must be within ` +
      `[${fmt(s.x_min)}, ${fmt(s.x_max)}] and y within [${fmt(s.y_min)}, ${fmt(s.y_max)}]`, true);
    return;
  }
  state.target = { x, y };
  showMessage("", false);
  renderScene();
}

function stageReach() {
  if (!focused()) return;
  const staged = state.staged;  // a staged suggestion still counts: this is "own" or the same
  clearAction();
  state.staged = staged;
  state.reach = true;
  showMessage("", false);
  renderScene();
}

function sendAction() {
  const r = focused();
  if (!r) return;
  const b = basis();
  const withBasis = (command) => (b ? { ...command, basis: b } : command);
  if (state.reach) {
    send(withBasis({ op: "answer", request_id: r.request_id, reach: true }));
    return;
  }
  if (!state.selected) { showMessage("nothing to send: select an object and a target, or reach (R)", true); return; }
  if (!state.target) { showMessage(`choose where ${state.selected} should go: click a point on the shelf`, true); return; }
  const scene = r.observation.scene;
  const object = scene.objects.find((o) => o.name === state.selected);
  if (!object || object.goal) { showMessage(`${state.selected} cannot be pushed: it is the goal`, true); return; }
  if (!inside(scene.shelf, state.target.x, state.target.y)) { showMessage("the target is outside the shelf", true); return; }
  send(withBasis({ op: "answer", request_id: r.request_id, object: state.selected, x: state.target.x,
    y: state.target.y }));
}

function later() {
  const r = focused();
  if (!r) return;
  send({ op: "later", request_id: r.request_id });
  state.claimRefused.add(r.request_id);  // not again until the queue changes
  setTimeout(() => state.claimRefused.delete(r.request_id), 1000);
  state.focusedId = null;
  clearAction();
  render();
}

function cycleObject(step) {
  const r = focused();
  if (!r) return;
  const movable = r.observation.scene.objects.filter((o) => !o.goal).map((o) => o.name);
  if (movable.length === 0) return;
  const at = movable.indexOf(state.selected);
  state.selected = movable[(at + step + movable.length) % movable.length];
  state.reach = false;
  state.target = null;
  renderScene();
}

function nudge(dx, dy) {
  const r = focused();
  if (!r || !state.selected) return;
  const poses = currentPoses(r);
  const from = state.target || poses[state.selected];
  placeTarget(r.observation.scene, from.x + dx, from.y + dy);
}

// Arrow keys move the target on screen: up is into the shelf.
function arrowDelta(key, step, shelf) {
  const screen = { ArrowUp: [0, -1], ArrowDown: [0, 1], ArrowLeft: [-1, 0], ArrowRight: [1, 0] }[key];
  const view = makeView(shelf, 100, 100, 0);
  const [x0, y0] = view.toWorld(50, 50);
  const [x1, y1] = view.toWorld(50 + screen[0], 50 + screen[1]);
  const n = Math.hypot(x1 - x0, y1 - y0);
  return [(x1 - x0) / n * step, (y1 - y0) / n * step];
}

document.addEventListener("keydown", (event) => {
  if (event.target.tagName === "SELECT" || event.target.tagName === "INPUT" || state.watch) return;
  const r = focused();
  switch (event.key) {
    case "Enter": sendAction(); break;
    case "Escape": {  // clears the action; a suggestion it replaced still counts (basis "own")
      const staged = state.staged;
      clearAction();
      state.staged = staged;
      showMessage("", false);
      renderScene();
      break;
    }
    case "r": case "R": stageReach(); break;
    case "l": case "L": later(); break;
    case "Tab": cycleObject(event.shiftKey ? -1 : 1); break;
    case "1": case "2": case "3": case "4": case "5": case "6": case "7": case "8": case "9": {
      const nth = listedRequests()[Number(event.key) - 1];
      if (nth) take(nth.request_id);
      break;
    }
    case "P":
      if (state.snapshot) {
        const p = state.snapshot.policies;
        send({ op: "policy", name: p[(p.indexOf(state.snapshot.policy) + 1) % p.length] });
      }
      break;
    case "ArrowUp": case "ArrowDown": case "ArrowLeft": case "ArrowRight":
      if (!r) return;
      nudge(...arrowDelta(event.key, event.shiftKey ? 5 * NUDGE_M : NUDGE_M, r.observation.scene.shelf));
      break;
    default: return;
  }
  event.preventDefault();
});

$("send").onclick = sendAction;
$("reach").onclick = stageReach;
$("later").onclick = later;
$("cancel").onclick = () => { clearAction(); showMessage("", false); renderScene(); };
$("policy").onchange = (event) => send({ op: "policy", name: event.target.value });
const resized = new ResizeObserver((entries) => {
  for (const e of entries) {
    const box = e.contentRect;
    if (e.target.id === "scene") { layout.sceneWidth = box.width; layout.sceneHeight = box.height; }
    else { layout.listWidth = box.width; layout.listHeight = box.height; }
  }
  render();
  sendView(true);
});
resized.observe($("scene"));
resized.observe($("fleet-list"));
for (const id of ["scene", "fleet-list"]) {
  const box = $(id).getBoundingClientRect();  // once, before the first snapshot
  if (id === "scene") { layout.sceneWidth = box.width; layout.sceneHeight = box.height; }
  else { layout.listWidth = box.width; layout.listHeight = box.height; }
}
$("fleet-list").addEventListener("scroll", () => sendView(true), { passive: true });
for (const b of document.querySelectorAll("#fleet-filters button")) b.onclick = () => setShow(b.dataset.show);
$("robot-filter").addEventListener("input", (event) => {
  state.view.robot = event.target.value.replace(/[^A-Za-z0-9_./-]/g, "").slice(0, 64);
  $("fleet-list").scrollTop = 0;
  sendView(true);
});
setInterval(() => { renderQueue(); renderFleet(); }, 500);  // live waiting and used times

connect();
