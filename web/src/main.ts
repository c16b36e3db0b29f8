// Roomwise dashboard: the building map, live robots/doors/stations/tasks over Server-Sent
// Events (GET /events), task submission by clicking the map, and heatmaps of the active
// model's prediction (GET /v1/door-predictions) with its uncertainty beside the ground truth.
// Wire types follow the proto3 JSON mapping of proto/roomwise/v1 (lowerCamelCase, int64 as
// strings, enums by name); see docs/dashboard.md.

// The wire types and their decoders are generated from proto/roomwise/v1 at build time (ts-proto,
// web/build.mjs): every response goes through its message's fromJSON, which fills the defaults
// proto3 JSON leaves out, and tsc checks this file against them.
import type { Point } from '@api/common';
import { Building, ListDoorPredictionsResponse as DoorPredictions } from '@api/environment';
import type { Door, DoorPrediction, Robot } from '@api/environment';
import { DashboardSnapshot as Snapshot } from '@api/dashboard';
import { SubmitChainResponse, Task } from '@api/tasks';

/// /truth.json (the simulator's ground truth, served beside the API; not a proto message).
interface TruthRow { doorId: number; roomId: number; roomKind: string; weekday: number; hour: number; openProbability: number }

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

/// A failed REST call, with the AIP-193 message when the server sent one.
class ApiError extends Error {}

/// Bearer token for a server with auth on (docs/security.md): given once as ?token=..., then
/// kept in localStorage (and taken out of the address bar).
const token: string = (() => {
  const fromUrl = new URLSearchParams(location.search).get('token');
  if (fromUrl) {
    localStorage.setItem('roomwise-token', fromUrl);
    history.replaceState(null, '', location.pathname);
  }
  return fromUrl ?? localStorage.getItem('roomwise-token') ?? '';
})();

/// `decode` turns the JSON body into its message (a generated fromJSON).
async function api<T>(path: string, decode: (json: unknown) => T, init?: RequestInit): Promise<T> {
  const headers = new Headers(init?.headers);
  if (token) headers.set('Authorization', `Bearer ${token}`);
  const res = await fetch(path, { ...init, headers });
  const text = await res.text();
  let body: any = undefined;
  try { body = text ? JSON.parse(text) : undefined; } catch { /* not JSON */ }
  if (!res.ok) {
    const e = body?.error;
    throw new ApiError(e ? `${e.status ?? res.status}: ${e.message}` : `HTTP ${res.status} for ${path}`);
  }
  return decode(body);
}

// ---- state -------------------------------------------------------------------------------
let building: Building | null = null;
let occupancy: HTMLCanvasElement | null = null;  // one pixel per grid cell
let snapshot: Snapshot | null = null;
const clicked: Point[] = [];
/// The active model now: per door its prediction for the current hour and when it is next
/// likely open (GET /v1/door-predictions?hours=1), for the map's ring and the doors table.
let current: DoorPredictions | null = null;
let currentByDoor = new Map<number, DoorPrediction>();
let truth: TruthRow[] | null = null;
/// What the heatmaps show, for the cell readout: door -> hour -> values.
let heatPredicted = new Map<number, Map<number, { p: number; sd: number }>>();
let heatTruth = new Map<string, number>();
let heatModel = '';

// ---- map geometry ------------------------------------------------------------------------
const canvas = $<HTMLCanvasElement>('map');
const ctx = canvas.getContext('2d')!;
const margin = 10;

function scale(): number {
  const b = building!;
  return Math.min((canvas.width - 2 * margin) / (b.width * b.resolution),
                  (canvas.height - 2 * margin) / (b.height * b.resolution));
}
function toCanvas(p: Point): [number, number] {
  const b = building!, s = scale();
  return [margin + (p.x - b.originX) * s, margin + (b.height * b.resolution - (p.y - b.originY)) * s];
}
function toWorld(cx: number, cy: number): Point {
  const b = building!, s = scale();
  return { x: b.originX + (cx - margin) / s, y: b.originY + b.height * b.resolution - (cy - margin) / s };
}

function decodeOccupancy(b: Building): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = b.width; c.height = b.height;
  const g = c.getContext('2d')!;
  const img = g.createImageData(b.width, b.height);
  let i = 0;
  for (let k = 0; k + 1 < b.occupancyRle.length; k += 2) {
    const v = b.occupancyRle[k], n = b.occupancyRle[k + 1];
    const shade = v < 0 ? 205 : v >= 50 ? 40 : 255;
    for (let j = 0; j < n && i < b.width * b.height; ++j, ++i) {
      img.data[4 * i] = img.data[4 * i + 1] = img.data[4 * i + 2] = shade;
      img.data[4 * i + 3] = 255;
    }
  }
  g.putImageData(img, 0, 0);
  return c;
}

// ---- drawing -----------------------------------------------------------------------------
function simNow(): Date | null { return snapshot?.clock ? new Date(snapshot.clock) : null; }
function isoWeekday(d: Date): number { return ((d.getUTCDay() + 6) % 7) + 1; }

function draw() {
  if (!building || !occupancy) return;
  const b = building, s = scale();
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.imageSmoothingEnabled = false;
  const [ox, oy] = toCanvas({ x: b.originX, y: b.originY + b.height * b.resolution });
  ctx.drawImage(occupancy, ox, oy, b.width * b.resolution * s, b.height * b.resolution * s);

  ctx.font = '12px system-ui, sans-serif';
  for (const r of b.rooms) {
    const [x0, y0] = toCanvas({ x: r.xMin, y: r.yMax });
    const [x1, y1] = toCanvas({ x: r.xMax, y: r.yMin });
    ctx.fillStyle = r.kind === 'corridor' ? 'rgba(250,204,21,0.08)' : 'rgba(37,99,235,0.06)';
    ctx.fillRect(x0, y0, x1 - x0, y1 - y0);
    ctx.strokeStyle = 'rgba(37,99,235,0.35)';
    ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
    ctx.fillStyle = '#334155';
    ctx.fillText(r.name, x0 + 4, y0 + 14);
  }

  const doors = snapshot?.doors ?? b.doors;
  for (const d of doors) {
    if (!d.position) continue;
    const [x, y] = toCanvas(d.position);
    const pred = currentByDoor.get(d.id);
    const p = pred?.hours?.[0]?.pOpen ?? (pred?.hours?.length ? 0 : undefined);
    if (p !== undefined) {  // ring: the active model's open probability for the current hour
      ctx.beginPath(); ctx.arc(x, y, 10, -Math.PI / 2, -Math.PI / 2 + 2 * Math.PI * p);
      ctx.strokeStyle = '#7c3aed'; ctx.lineWidth = 3; ctx.stroke();
      ctx.beginPath(); ctx.arc(x, y, 10, 0, 2 * Math.PI);
      ctx.strokeStyle = 'rgba(124,58,237,0.2)'; ctx.lineWidth = 1; ctx.stroke();
    }
    ctx.beginPath(); ctx.arc(x, y, 5, 0, 2 * Math.PI);
    ctx.fillStyle = d.open === undefined ? '#9ca3af' : d.open ? '#16a34a' : '#dc2626';
    ctx.fill();
    if (d.isUsed) { ctx.strokeStyle = '#111827'; ctx.lineWidth = 1.5; ctx.stroke(); }
    // When a door that is not likely open now is next likely to be.
    const next = nextOpenLabel(pred);
    if (next && next !== 'now') {
      ctx.fillStyle = '#7c3aed'; ctx.font = 'bold 10px system-ui, sans-serif';
      ctx.fillText(next, x + 12, y + 12);
    }
  }

  const stations = snapshot?.stations ?? b.stations;
  for (const st of stations) {
    if (!st.position) continue;
    const [x, y] = toCanvas(st.position);
    ctx.fillStyle = st.status === 'STATION_STATUS_FREE' ? '#f59e0b' :
                    st.status === 'STATION_STATUS_RESERVED' ? '#fde68a' : '#ea580c';
    ctx.fillRect(x - 7, y - 7, 14, 14);
    ctx.strokeStyle = '#78350f'; ctx.lineWidth = 1; ctx.strokeRect(x - 7, y - 7, 14, 14);
    ctx.fillStyle = '#78350f'; ctx.font = '10px system-ui, sans-serif';
    ctx.fillText(stationLabel(st.status), x + 9, y + 4);
  }

  // Robots, with a dashed line to the target of the task each one runs.
  const running = new Map((snapshot?.runningTasks?.tasks ?? []).map(t => [t.id, t]));
  let drawnRobots = 0;
  for (const r of snapshot?.robots ?? []) {
    if (!r.pose) continue;
    const [x, y] = toCanvas(r.pose);
    const goal = running.get(r.currentTaskId);
    if (goal?.target) {
      const [gx, gy] = toCanvas(goal.target);
      ctx.setLineDash([4, 4]); ctx.strokeStyle = 'rgba(37,99,235,0.7)'; ctx.lineWidth = 1.5;
      ctx.beginPath(); ctx.moveTo(x, y); ctx.lineTo(gx, gy); ctx.stroke(); ctx.setLineDash([]);
      ctx.beginPath(); ctx.arc(gx, gy, 3, 0, 2 * Math.PI); ctx.fillStyle = '#2563eb'; ctx.fill();
    }
    const radius = Math.max(6, 0.3 * s);
    ctx.beginPath(); ctx.arc(x, y, radius, 0, 2 * Math.PI);
    ctx.fillStyle = r.connected ? '#2563eb' : '#94a3b8'; ctx.fill();
    ctx.beginPath(); ctx.moveTo(x, y);
    ctx.lineTo(x + Math.cos(r.pose.yaw) * radius * 1.8, y - Math.sin(r.pose.yaw) * radius * 1.8);
    ctx.strokeStyle = '#0f172a'; ctx.lineWidth = 2; ctx.stroke();
    ctx.fillStyle = '#0f172a'; ctx.font = 'bold 11px system-ui, sans-serif';
    // Stagger the labels: robots often wait on the same spot (a station, a door).
    ctx.fillText(`${r.id} ${Math.round(r.battery)}%`, x + radius + 3, y - radius + 12 * drawnRobots);
    ++drawnRobots;
  }

  // The points clicked for the next submission.
  clicked.forEach((p, i) => {
    const [x, y] = toCanvas(p);
    if (i > 0) {
      const [px, py] = toCanvas(clicked[i - 1]);
      ctx.strokeStyle = '#db2777'; ctx.lineWidth = 2;
      ctx.beginPath(); ctx.moveTo(px, py); ctx.lineTo(x, y); ctx.stroke();
    }
    ctx.beginPath(); ctx.arc(x, y, 7, 0, 2 * Math.PI); ctx.fillStyle = '#db2777'; ctx.fill();
    ctx.fillStyle = '#fff'; ctx.font = 'bold 10px system-ui, sans-serif';
    ctx.fillText(String(i + 1), x - 3, y + 4);
  });

  canvas.dataset.robots = String(drawnRobots);
  canvas.dataset.doors = String(doors.length);
  canvas.dataset.stations = String(stations.length);
  canvas.dataset.points = String(clicked.length);
}

function stationLabel(s: string): string {
  return ({ STATION_STATUS_FREE: 'free', STATION_STATUS_CHARGING: 'charging',
            STATION_STATUS_CHARGING_FINISHED: 'finished', STATION_STATUS_RESERVED: 'reserved' } as Record<string, string>)[s] ?? s;
}
function statusLabel(s: string): string {
  return s.replace('TASK_STATUS_', '').toLowerCase().replace(/_/g, ' ');
}
function typeLabel(s: string): string {
  return ({ TASK_TYPE_EXECUTE: 'execute', TASK_TYPE_GATHER_ENVIRONMENT_INFO: 'gather',
            TASK_TYPE_CHARGING: 'charging' } as Record<string, string>)[s] ?? s;
}

// ---- tables ------------------------------------------------------------------------------
/// A wire timestamp as the simulated clock's time of day (UTC, HH:MM:SS), as the clock shows it.
function clockTime(iso: string): string { return new Date(iso).toISOString().slice(11, 19); }

function cell(tr: HTMLTableRowElement, text: string, cls?: string) {
  const td = tr.insertCell(); td.textContent = text; if (cls) td.className = cls;
}

/// A robot's id cell: the id, and for a robot with a factsheet (a VDA 5050 vehicle) its
/// manufacturer and series beside it and the rest of the factsheet as the tooltip.
function robotCell(tr: HTMLTableRowElement, r: Robot) {
  const td = tr.insertCell();
  td.textContent = r.id;
  const f = r.factsheet;
  if (!f) return;
  const small = document.createElement('small');
  small.className = 'factsheet';
  small.textContent = ` ${f.manufacturer} ${f.seriesName}`.trimEnd();
  td.append(small);
  const amount = (v: number | undefined, unit: string) => (v === undefined ? '' : ` · max ${v} ${unit}`);
  td.title = `${f.protocol} ${f.protocolVersion} · ${f.manufacturer} ${f.serialNumber}` +
    ` · ${f.seriesName} (${f.agvKinematic}, ${f.agvClass})` +
    amount(f.maxSpeedMps, 'm/s') + amount(f.maxLoadKg, 'kg') +
    (f.supportedActions.length ? ` · actions ${f.supportedActions.join(', ')}` : '');
}

function renderTables() {
  if (!snapshot) return;
  const now = simNow()!;
  $('clock').textContent = `${now.toISOString().replace('T', ' ').slice(0, 19)} UTC · ${snapshot.speed}×`;
  const c = snapshot.taskCounts;
  $('counts').textContent = Object.keys(c).sort().map(k => `${statusLabel(k)} ${c[k]}`).join(' · ');

  const robots = $<HTMLTableElement>('robots').tBodies[0];
  robots.replaceChildren();
  for (const r of snapshot.robots) {
    const tr = robots.insertRow();
    robotCell(tr, r);
    cell(tr, `${r.battery.toFixed(1)} %`);
    cell(tr, r.pose ? `(${r.pose.x.toFixed(1)}, ${r.pose.y.toFixed(1)}) ${(r.pose.yaw * 180 / Math.PI).toFixed(0)}°` : '–');
    cell(tr, r.currentTaskId && r.currentTaskId !== '0' ? `#${r.currentTaskId}` : '–');
    cell(tr, r.connected ? 'connected' : 'offline');
  }
  renderDoors();
  const stations = $<HTMLTableElement>('stations').tBodies[0];
  stations.replaceChildren();
  for (const s of snapshot.stations) {
    const tr = stations.insertRow();
    cell(tr, s.name || String(s.id));
    cell(tr, stationLabel(s.status));
    cell(tr, s.robotId || '–');
    cell(tr, s.robotId ? `${s.batteryLevel.toFixed(0)} %` : '–');
  }

  const filter = $<HTMLSelectElement>('status-filter').value;
  const tasks = $<HTMLTableElement>('tasks');
  const body = tasks.tBodies[0];
  body.replaceChildren();
  const shown = (snapshot.recentTasks?.tasks ?? []).filter(t => !filter || t.status === filter);
  for (const t of shown) {
    const tr = body.insertRow();
    tr.dataset.taskId = t.id;
    cell(tr, t.id);
    cell(tr, typeLabel(t.type));
    cell(tr, statusLabel(t.status), `st-${t.status}`);
    cell(tr, String(t.priority));
    cell(tr, t.target ? `(${t.target.x.toFixed(1)}, ${t.target.y.toFixed(1)})` : '–');
    cell(tr, t.robotId || '–');
    cell(tr, String(t.attempts));
    cell(tr, t.plan ? `${(100 * t.plan.pSuccess).toFixed(0)} %` : '–', 'plan-p');
    cell(tr, t.plan?.plannedStart ? `${clockTime(t.plan.plannedStart)}${t.plan.deferred ? ' (deferred)' : ''}` : '–', 'plan-start');
    cell(tr, t.plan?.eta ? clockTime(t.plan.eta) : '–', 'plan-eta');
    cell(tr, t.deadline ? clockTime(t.deadline) : '–', 'deadline');
    cell(tr, t.lastError, 'err');
  }
  tasks.dataset.rows = String(shown.length);
}

/// A door's next likely open time as the dashboard shows it: "now", "HH:MM" (today, simulated
/// UTC), "Tue HH:MM" (another day), or "" when none within the horizon (or not known yet).
function nextOpenLabel(pred: DoorPrediction | undefined): string {
  if (!pred?.nextLikelyOpen || !current?.now) return '';
  const next = new Date(pred.nextLikelyOpen), now = new Date(current.now);
  if (next.getTime() <= now.getTime()) return 'now';
  const hhmm = next.toISOString().slice(11, 16);
  if (next.toISOString().slice(0, 10) === now.toISOString().slice(0, 10)) return hhmm;
  return `${next.toUTCString().slice(0, 3)} ${hhmm}`;
}

function renderDoors() {
  const table = $<HTMLTableElement>('doors');
  const body = table.tBodies[0];
  body.replaceChildren();
  const rooms = new Map((building?.rooms ?? []).map(r => [r.id, r.name]));
  const doors = [...(snapshot?.doors ?? building?.doors ?? [])].sort((a, b) => a.id - b.id);
  for (const d of doors) {
    const tr = body.insertRow();
    tr.dataset.doorId = String(d.id);
    cell(tr, d.name || String(d.id));
    cell(tr, rooms.get(d.roomId) ?? '–');
    cell(tr, d.open === undefined ? 'never measured'
             : `${d.open ? 'open' : 'closed'}${d.lastUpdate ? ' ' + clockTime(d.lastUpdate) : ''}`);
    const pred = currentByDoor.get(d.id);
    const h = pred?.hours?.[0];
    cell(tr, h ? `${(h.pOpen ?? 0).toFixed(2)} ± ${(h.uncertainty ?? 0).toFixed(2)}` : '–', 'p-now');
    const next = nextOpenLabel(pred);
    const horizon = current ? `${current.horizonHours} h` : 'the horizon';
    cell(tr, next || (pred ? `not within ${horizon}` : '–'),
         next === 'now' ? 'next-now' : next ? 'next-open' : 'next-none');
    const nextCell = tr.cells[tr.cells.length - 1];
    nextCell.title = next ? `next likely open ${next}` : `not likely open within ${horizon}`;
    if (pred?.description) tr.title = pred.description;
  }
  table.dataset.rows = String(doors.length);
  table.dataset.predicted = String(doors.filter(d => currentByDoor.has(d.id)).length);
  $('doors-model').textContent = current ? `(${current.model})` : '';
}

// ---- heatmaps ----------------------------------------------------------------------------
function doorOrder(): Door[] { return [...(building?.doors ?? [])].sort((a, b) => a.id - b.id); }

/// 0 (white) .. 1 (dark green).
function greens(t: number): string {
  return `rgb(${Math.round(255 - 235 * t)},${Math.round(255 - 135 * t)},${Math.round(255 - 200 * t)})`;
}
/// 0 (white) .. 1 (dark orange).
function oranges(t: number): string {
  return `rgb(${Math.round(255 - 61 * t)},${Math.round(255 - 190 * t)},${Math.round(255 - 243 * t)})`;
}
/// The largest uncertainty a model reports: the standard deviation of a uniform p, sqrt(1/12).
const kMaxSd = Math.sqrt(1 / 12);
const kHeatLabel = 70, kHeatCellW = 20, kHeatTop = 16;

function drawHeatmap(c: HTMLCanvasElement, value: (door: number, hour: number) => number | undefined,
                     colour: (t: number) => string = greens, scaleMax = 1) {
  const doors = doorOrder();
  const label = kHeatLabel, cellW = kHeatCellW, cellH = Math.max(8, Math.min(18, Math.floor(400 / Math.max(1, doors.length))));
  c.width = label + 24 * cellW + 2; c.height = 16 + doors.length * cellH + 2;
  const g = c.getContext('2d')!;
  g.clearRect(0, 0, c.width, c.height);
  g.font = '10px system-ui, sans-serif'; g.fillStyle = '#475569';
  for (let h = 0; h < 24; h += 3) g.fillText(String(h), label + h * cellW + 2, 11);
  doors.forEach((d, row) => {
    const y = kHeatTop + row * cellH;
    g.fillStyle = '#475569'; g.fillText((d.name || `door ${d.id}`).slice(0, 11), 2, y + cellH - 3);
    for (let h = 0; h < 24; ++h) {
      const v = value(d.id, h);
      if (v === undefined) { g.fillStyle = '#e5e7eb'; } else {
        g.fillStyle = colour(Math.max(0, Math.min(1, v / scaleMax)));
      }
      g.fillRect(label + h * cellW, y, cellW - 1, cellH - 1);
    }
  });
  c.dataset.doors = String(doors.length);
  c.dataset.cellH = String(cellH);
}

/// The active model's prediction, `query` as GET /v1/door-predictions takes it.
async function loadPredictions(query: string): Promise<DoorPredictions> {
  return api(`/v1/door-predictions?${query}`, DoorPredictions.fromJSON);
}

async function refreshHeatmaps() {
  const weekday = parseInt($<HTMLSelectElement>('weekday').value, 10);
  try {
    const r = await loadPredictions(`weekday=${weekday}`);
    heatModel = r.model;
    heatPredicted = new Map();
    for (const d of r.doors ?? []) {
      const hours = new Map<number, { p: number; sd: number }>();
      for (const h of d.hours ?? []) hours.set(h.hour ?? 0, { p: h.pOpen ?? 0, sd: h.uncertainty ?? 0 });
      heatPredicted.set(d.doorId, hours);
    }
    $('model-name').textContent = r.model;
    drawHeatmap($('heat-predicted'), (d, h) => heatPredicted.get(d)?.get(h)?.p);
    drawHeatmap($('heat-uncertainty'), (d, h) => heatPredicted.get(d)?.get(h)?.sd, oranges, kMaxSd);
  } catch (e) { console.warn('door predictions:', e); }
  if (truth) {
    heatTruth = new Map<string, number>();
    for (const t of truth) if (t.weekday === weekday) heatTruth.set(`${t.doorId}:${t.hour}`, t.openProbability);
    drawHeatmap($('heat-truth'), (d, h) => heatTruth.get(`${d}:${h}`));
  }
}

/// The numbers behind the heatmap cell under the pointer.
function showCell(ev: MouseEvent) {
  const c = ev.currentTarget as HTMLCanvasElement;
  const rect = c.getBoundingClientRect();
  const x = (ev.clientX - rect.left) * (c.width / rect.width);
  const y = (ev.clientY - rect.top) * (c.height / rect.height);
  const cellH = Number(c.dataset.cellH) || 18;
  const hour = Math.floor((x - kHeatLabel) / kHeatCellW), row = Math.floor((y - kHeatTop) / cellH);
  const doors = doorOrder();
  const out = $('heat-cell');
  if (hour < 0 || hour > 23 || row < 0 || row >= doors.length) return;
  const d = doors[row];
  const day = $<HTMLSelectElement>('weekday').selectedOptions[0]?.textContent ?? '';
  const v = heatPredicted.get(d.id)?.get(hour);
  const t = heatTruth.get(`${d.id}:${hour}`);
  const parts = [`${d.name || 'door ' + d.id} · ${day} ${String(hour).padStart(2, '0')}:00–${String(hour).padStart(2, '0')}:59`];
  parts.push(v ? `prediction (${heatModel}) ${v.p.toFixed(2)} ± ${v.sd.toFixed(2)}` : 'no prediction');
  if (truth) parts.push(t === undefined ? 'no truth' : `truth ${t.toFixed(2)}`);
  out.textContent = parts.join(' — ');
  c.title = out.textContent;
}
for (const id of ['heat-predicted', 'heat-uncertainty', 'heat-truth']) $(id).addEventListener('mousemove', showCell);

/// The ring and the doors table: the current hour's prediction and the next likely open times.
async function refreshCurrent() {
  try {
    current = await loadPredictions('hours=1');
    currentByDoor = new Map((current.doors ?? []).map(d => [d.doorId, d]));
    draw();
    renderDoors();
  } catch (e) { console.warn('door predictions:', e); }
}

// ---- live updates ------------------------------------------------------------------------
function connect() {
  const live = $('live');
  // EventSource cannot send headers: the token goes in the query.
  const es = new EventSource(token ? `/events?token=${encodeURIComponent(token)}` : '/events');
  es.onopen = () => { live.textContent = 'live'; live.className = 'live on'; document.body.dataset.live = 'on'; };
  es.onerror = () => { live.textContent = 'reconnecting'; live.className = 'live off'; document.body.dataset.live = 'off'; };
  es.onmessage = (ev) => {
    const first = snapshot === null;
    snapshot = Snapshot.fromJSON(JSON.parse(ev.data));
    if (first) {
      $<HTMLSelectElement>('weekday').value = String(isoWeekday(simNow()!));
      void refreshCurrent();
      void refreshHeatmaps();
    }
    draw();
    renderTables();
  };
}

// ---- task form ---------------------------------------------------------------------------
function setMessage(text: string, kind: 'ok' | 'error' | '') {
  const m = $('form-message'); m.textContent = text; m.className = kind;
}

canvas.addEventListener('click', (ev) => {
  if (!building) return;
  const rect = canvas.getBoundingClientRect();
  const cx = (ev.clientX - rect.left) * (canvas.width / rect.width);
  const cy = (ev.clientY - rect.top) * (canvas.height / rect.height);
  const p = toWorld(cx, cy);
  clicked.push({ x: Math.round(p.x * 100) / 100, y: Math.round(p.y * 100) / 100 });
  $('point-count').textContent = String(clicked.length);
  setMessage('', '');
  draw();
});

$('clear-points').addEventListener('click', () => {
  clicked.length = 0; $('point-count').textContent = '0'; setMessage('', ''); draw();
});

$<HTMLFormElement>('task-form').addEventListener('submit', async (ev) => {
  ev.preventDefault();
  if (clicked.length === 0) { setMessage('click the map to choose at least one point', 'error'); return; }
  const priority = parseInt($<HTMLSelectElement>('priority').value, 10);
  const description = $<HTMLInputElement>('description').value;
  const headers = { 'Content-Type': 'application/json' };
  try {
    let ids: string[];
    if (clicked.length === 1) {
      const t = await api('/v1/tasks', Task.fromJSON, { method: 'POST', headers,
        body: JSON.stringify({ target: clicked[0], priority, description }) });
      ids = [t.id];
    } else {
      const r = await api('/v1/tasks:chain', SubmitChainResponse.fromJSON, { method: 'POST', headers,
        body: JSON.stringify({ points: clicked, priority, description }) });
      ids = r.tasks.map(t => t.id);
    }
    setMessage(`submitted task${ids.length > 1 ? 's' : ''} ${ids.map(i => '#' + i).join(', ')}`, 'ok');
    $('form-message').dataset.taskIds = ids.join(',');
    clicked.length = 0; $('point-count').textContent = '0'; draw();
  } catch (e) {
    setMessage(e instanceof Error ? e.message : String(e), 'error');
  }
});

$('status-filter').addEventListener('change', renderTables);
$('weekday').addEventListener('change', () => void refreshHeatmaps());

// For the browser test (tests/e2e-browser): page coordinates of a building point.
(window as any).roomwise = {
  worldToClient(p: Point): [number, number] | null {
    if (!building) return null;
    const [cx, cy] = toCanvas(p);
    const rect = canvas.getBoundingClientRect();
    return [rect.left + cx * rect.width / canvas.width, rect.top + cy * rect.height / canvas.height];
  },
};

// ---- start -------------------------------------------------------------------------------
async function start() {
  building = await api('/v1/building', Building.fromJSON);
  $('building-name').textContent = building.name;
  // Fit the canvas to the building's aspect ratio.
  const aspect = building.height / building.width;
  canvas.height = Math.round((canvas.width - 2 * margin) * aspect + 2 * margin);
  occupancy = decodeOccupancy(building);
  draw();
  try {
    const t = await api('/truth.json', (json) => json as { rows: TruthRow[] });
    truth = t.rows;
    $('truth-figure').hidden = false;
  } catch { truth = null; /* no ground truth on this server */ }
  void refreshHeatmaps();
  connect();
  void refreshCurrent();
  // Predictions change slowly, next likely open times with the (simulated) clock.
  setInterval(() => { void refreshCurrent(); }, 5000);
  setInterval(() => { void refreshHeatmaps(); }, 15000);
}

start().catch(e => {
  setMessage(`cannot load the building: ${e instanceof Error ? e.message : e}`, 'error');
});
