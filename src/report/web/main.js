// glissade report: the page. Reads the data embedded by `glissade report` (see
// src/report/report.cpp for its layout), draws the header, the 3D view with its playback controls
// and the plots, and exposes window.glissadeReport for tests (docs/report.md).
import './style.css';

import * as derive from './derive.js';
import { format } from './format.js';
import { PathPlot, TimePlot, joinTables } from './plots.js';
import { GHOST_COLORS, MODE_COLORS, Viewer } from './viewer.js';

const CONTACT_COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22'];
const JOINT_COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b'];
const LIMIT_COLOR = '#555555';
const SPEEDS = [0.1, 0.25, 0.5, 1, 2];

function element(tag, attributes = {}, children = []) {
  const e = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'text') e.textContent = value;
    else e.setAttribute(key, value);
  }
  for (const child of children) e.appendChild(child);
  return e;
}

/// Header entries: [label, value] from the plan and, when present, summary.json.
function headerEntries(data) {
  const plan = data.plan;
  const entries = [
    ['robot', `${plan.robot.name} (${format(plan.robot.mass)} kg)`],
    ['horizon', `${format(plan.knots * plan.dt)} s, ${plan.knots} steps of ${format(plan.dt)} s`],
    ['friction coefficient', format(plan.mu)],
  ];
  const s = data.summary;
  if (!s) return [...entries, ['summary', 'no summary.json']];
  const m = s.metrics ?? {};
  const add = (label, value, show) => { if (value !== undefined && value !== null) entries.push([label, show(value)]); };
  add('status', s.status, String);
  add('iterations', s.iterations, String);
  if (s.initial_cost !== undefined && s.final_cost !== undefined)
    entries.push(['cost', `${format(s.initial_cost)} → ${format(s.final_cost)} (×${format(s.final_cost / s.initial_cost)})`]);
  add('wall time', s.wall_time, (v) => `${format(v)} s`);
  add('iteration rate', s.mean_iteration_rate, (v) => `${format(v)} Hz${s.threads ? `, ${s.threads} thread${s.threads === 1 ? '' : 's'}` : ''}`);
  add('base displacement', m.base_displacement, (v) => `(${v.map((x) => format(x)).join(', ')}) m`);
  add('base yaw', m.base_yaw_deg, (v) => `${format(v)}°`);
  add('lift-offs', m.lift_off_events, (v) => {
    const contacts = (m.contacts ?? []).map((c) => `${c.name} ${c.lift_offs}`).join(', ');
    return `${v.length}${contacts ? ` (${contacts})` : ''}`;
  });
  add('slip distance', m.slip_distance, (v) => `${format(v)} m${m.loaded_slip_distance !== undefined ? ` (loaded ${format(m.loaded_slip_distance)} m)` : ''}`);
  add('sliding contact-steps', m.sliding_foot_steps, (v) => `${v} of ${m.loaded_foot_steps ?? '?'} loaded`);
  add('longest flight', m.longest_flight_steps, (v) => `${v} step${v === 1 ? '' : 's'} with every contact open`);
  add('max cone violation', m.max_cone_violation, (v) => `${format(v)} N`);
  add('max penetration', m.max_penetration, (v) => `${format(1e3 * v)} mm`);
  add('COM–COP deviation', m.com_cop_deviation, (v) => `${format(v)} m s`);
  return entries;
}

function renderHeader(root, data) {
  const plan = data.plan;
  document.title = `glissade report: ${plan.scenario}`;
  root.appendChild(element('h1', { text: plan.scenario }));
  const executed = data.executed.map((e) => `${e.name} (${e.file})`).join(', ');
  root.appendChild(element('p', { class: 'subtitle', text: `glissade motion plan${executed ? `, with executed: ${executed}` : ''}` }));
  root.appendChild(element('dl', { class: 'metrics' }, headerEntries(data).map(([label, value]) =>
    element('div', {}, [element('dt', { text: label }), element('dd', { text: value })]))));
}

/// The page's frames: the plan's state times, continued in steps of the plan's dt until the end of
/// the longest executed trajectory (an MPC run outlasts its first plan). Frame k shows the plan's
/// state min(k, N), held after the plan's end, and every executed trajectory at time[k].
function timeline(plan, executed) {
  const time = [...plan.time];
  const last = time[time.length - 1];
  const end = Math.max(last, ...executed.map((e) => e.time[e.time.length - 1]));
  for (let n = 1; time[time.length - 1] < end - 1e-9; ++n) time.push(last + n * plan.dt);
  return { time };
}

/// Playback of the frames: continuous time while playing, looping at the end.
class Playback {
  constructor(frames) {
    this.frames = frames;
    this.duration = frames.time[frames.time.length - 1];
    this.time = 0;
    this.index = 0;
    this.playing = true;
    this.speed = 1;
  }

  advance(seconds) {
    this.time += seconds * this.speed;
    if (this.time > this.duration) this.time = this.duration > 0 ? this.time % this.duration : 0;
    this.index = derive.stateAtTime(this.frames, this.time);
  }

  seek(index) {
    this.index = Math.min(Math.max(Math.round(index), 0), this.frames.time.length - 1);
    this.time = this.frames.time[this.index];
  }
}

function buildControls(root, data, playback, viewer) {
  const play = element('button', { id: 'play', type: 'button', text: 'Pause' });
  const times = playback.frames.time;
  const slider = element('input', { id: 'time', type: 'range', min: '0', max: String(times.length - 1), step: '1', value: '0' });
  const clock = element('span', { id: 'clock', class: 'clock' });
  const speed = element('select', { id: 'speed', title: 'playback speed' },
    SPEEDS.map((s) => element('option', { value: String(s), text: `${s}×` })));
  speed.value = '1';
  const follow = element('input', { id: 'follow', type: 'checkbox' });
  follow.checked = true;
  const legend = element('span', { class: 'legend' }, derive.CONTACT_MODES.map((mode) =>
    element('span', { class: 'swatch', style: `--color: ${MODE_COLORS[mode]}`, text: mode })));
  const items = [play, slider, clock, element('label', { text: 'speed ' }, [speed]),
    element('label', {}, [follow, document.createTextNode(' follow')]), legend];
  if (data.executed.length > 0) {
    const ghosts = element('input', { id: 'ghosts', type: 'checkbox' });
    ghosts.checked = true;
    ghosts.addEventListener('change', () => viewer.setGhostsVisible(ghosts.checked));
    const names = data.executed.map((e, i) =>
      element('span', { class: 'swatch', style: `--color: ${GHOST_COLORS[i % GHOST_COLORS.length]}`, text: e.name }));
    items.push(element('label', {}, [ghosts, document.createTextNode(' executed '), ...names]));
  }
  items.forEach((item) => root.appendChild(item));
  play.addEventListener('click', () => {
    playback.playing = !playback.playing;
    play.textContent = playback.playing ? 'Pause' : 'Play';
  });
  slider.addEventListener('input', () => {
    playback.seek(Number(slider.value));
    if (playback.playing) play.click();
  });
  speed.addEventListener('change', () => { playback.speed = Number(speed.value); });
  follow.addEventListener('change', () => viewer.setFollow(follow.checked));
  return {
    show(k) {
      slider.value = String(k);
      clock.textContent = `t = ${times[k].toFixed(2)} s / ${playback.duration.toFixed(2)} s`;
    },
  };
}

/// An MPC run (mpc.json): commanded vs executed base velocity in the heading frame, the contact
/// timeline of the executed motion (a bar per contact point while it carries load: the gait that
/// emerged) and the compute time per update against the period.
function mpcPlots(plan, run, time) {
  const m = run.mpc;
  const contacts = plan.robot.contacts;
  if (m.base_twist) {
    const parts = [[0, 'forward', 'm/s'], [1, 'lateral', 'm/s'], [5, 'yaw rate', 'rad/s']];
    time({
      id: 'mpc-base-velocity', title: 'MPC: commanded vs executed base velocity (heading frame)', yLabel: 'v [m/s], ω [rad/s]', x: m.time,
      series: parts.flatMap(([i, label, unit], k) => [
        { label: `${label} [${unit}]`, color: JOINT_COLORS[k % JOINT_COLORS.length], values: m.base_twist.map((t) => t[i]) },
        { label: `${label} commanded`, color: JOINT_COLORS[k % JOINT_COLORS.length], dash: [6, 4], width: 1,
          values: (m.commanded_twist ?? []).map((c) => (c ? c[i] : null)) },
      ]),
    });
  }
  // Loaded: a normal force of at least 1% of the weight, the threshold of the contact modes.
  const open = 0.01 * plan.robot.mass * 9.81;
  time({
    id: 'mpc-contact-timeline', title: 'MPC: contact timeline (loaded contact points, executed)', yLabel: 'contact point', x: derive.stepTimes(run),
    series: contacts.map((c, f) => ({
      label: c.name, color: CONTACT_COLORS[f % CONTACT_COLORS.length], width: 6,
      values: derive.normalForces(run, f).map((force) => (force >= open ? contacts.length - f : null)),
    })),
  });
  time({
    id: 'mpc-compute', title: 'MPC: compute time per update', yLabel: 't [ms]', x: m.time,
    series: [
      { label: 'compute', color: '#1f77b4', values: m.compute_ms },
      { label: `period ${format(1e3 * m.update_period)} ms`, color: LIMIT_COLOR, dash: [4, 4], width: 1, reference: true, values: m.time.map(() => 1e3 * m.update_period) },
    ],
  });
}

function buildPlots(root, data, onSeek) {
  const plan = data.plan;
  const contacts = plan.robot.contacts;
  const states = plan.time;
  const steps = derive.stepTimes(plan);
  const plots = [];
  const time = (spec) => plots.push(new TimePlot(root, { xLabel: 't [s]', time: true, ...spec }, onSeek));

  time({
    id: 'contact-heights', title: 'Contact heights above the ground (Fig. 3)', yLabel: 'height [m]', x: states,
    series: contacts.map((c, i) => ({ label: c.name, color: CONTACT_COLORS[i % CONTACT_COLORS.length], values: derive.contactHeights(plan, i) })),
  });
  if (data.summary) {
    // Iteration 0 is the initial guess (cost 1); history[i] is the cost after iteration i + 1.
    const h = data.summary.history;
    plots.push(new TimePlot(root, {
      id: 'cost', title: 'Cost per iteration, normalized by the initial cost (Fig. 4)', xLabel: 'iteration', yLabel: 'cost / initial', logY: true,
      x: [0, ...h.iteration.map((i) => i + 1)],
      series: [{ label: 'cost', color: '#d62728', values: [1, ...h.normalized_cost].map((c) => (c > 0 ? c : null)) }],
    }));
  }
  contacts.forEach((f, i) => {
    const tables = [[steps, derive.normalForces(plan, i)], ...data.executed.map((e) => [derive.stepTimes(e), derive.normalForces(e, i)])];
    const joined = joinTables(tables);
    time({
      id: `normal-force-${f.name}`, title: `Normal force ${f.name}${data.executed.length ? ': planned vs executed' : ''}`, yLabel: 'F_n [N]',
      x: joined[0],
      series: [
        { label: 'planned', color: CONTACT_COLORS[i % CONTACT_COLORS.length], values: joined[1], spanGaps: true },
        ...data.executed.map((e, k) => ({ label: e.name, color: GHOST_COLORS[k % GHOST_COLORS.length], dash: [6, 4], values: joined[k + 2], spanGaps: true })),
      ],
    });
  });
  time({
    id: 'slip-speed', title: 'Slip speed while loaded', yLabel: '|v_t| [m/s]', x: steps,
    series: contacts.map((f, i) => ({ label: f.name, color: CONTACT_COLORS[i % CONTACT_COLORS.length], values: derive.slipSpeeds(plan, i) })),
  });
  for (const group of derive.jointGroups(plan.robot)) {
    const limits = [...new Set(group.joints.map((j) => plan.robot.effort_limits[j]))];
    time({
      id: `torques-${group.name}`, title: `Joint torques ${group.name} against their limits`, yLabel: 'τ [N m]', x: steps,
      series: [
        ...group.joints.map((j, k) => ({ label: plan.robot.joints[j], color: JOINT_COLORS[k % JOINT_COLORS.length], values: plan.u.map((u) => u[j]) })),
        ...limits.flatMap((l) => [1, -1].map((sign) => ({
          label: `${sign > 0 ? '+' : '−'}limit ${format(l)}`, color: LIMIT_COLOR, dash: [4, 4], width: 1, reference: true, values: steps.map(() => sign * l),
        }))),
      ],
    });
  }
  for (const run of data.executed.filter((e) => e.mpc)) mpcPlots(plan, run, time);
  const cop = steps.map((_, n) => derive.centreOfPressure(plan, n));
  plots.push(new PathPlot(root, {
    id: 'com-cop', title: 'COM vs COP, ground projection (Fig. 7)', xLabel: 'x [m]', yLabel: 'y [m]',
    series: [
      { label: 'COM', color: '#111111', x: plan.com_positions.map((c) => c[0]), y: plan.com_positions.map((c) => c[1]) },
      { label: 'COP', color: '#d6249f', x: cop.map((c) => (c ? c[0] : null)), y: cop.map((c) => (c ? c[1] : null)) },
    ],
  }));
  return plots;
}

function main() {
  const data = JSON.parse(document.getElementById('glissade-data').textContent);
  const plan = data.plan;
  renderHeader(document.getElementById('summary'), data);
  const frames = timeline(plan, data.executed);
  const planState = (k) => Math.min(k, plan.time.length - 1);
  const playback = new Playback(frames);
  const viewer = new Viewer(document.getElementById('scene'), plan, data.executed);
  const controls = buildControls(document.getElementById('controls'), data, playback, viewer);
  const plots = buildPlots(document.getElementById('plots'), data, (t) => {
    playback.seek(derive.stateAtTime(frames, t));
    if (playback.playing) document.getElementById('play').click();
  });
  let shown = -1;
  const show = (k) => {
    shown = k;
    viewer.setState(planState(k), frames.time[k]);
    controls.show(k);
    plots.forEach((p) => p.setTime(frames.time[k]));
  };
  let last = null;
  const frame = (now) => {
    if (playback.playing && last !== null) playback.advance(Math.min((now - last) / 1000, 0.1));
    last = now;
    if (playback.index !== shown) show(playback.index);
    viewer.render();
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
  document.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target === document.body) {
      e.preventDefault();
      document.getElementById('play').click();
    }
  });

  const contact = (c) => derive.contactIndex(plan, c);
  window.glissadeReport = {
    /// Frames drawn by the 3D view (> 0 once the first frame is on screen).
    frames: () => viewer.frames,
    contacts: () => plan.robot.contacts.map((c) => c.name),
    /// Frames of the timeline (the plan's states, then more while an executed trajectory lasts).
    stateCount: () => frames.time.length,
    /// Frame shown (below stateCount(); the plan's state while within the plan) and its time [s].
    state: () => shown,
    time: () => frames.time[shown],
    playing: () => playback.playing,
    /// Contact mode per step of a contact point (name or index), as the page derives and draws it.
    contactModes: (c) => derive.contactModes(plan, contact(c)),
    /// The force arrow and friction cone drawn now at a contact point:
    /// {step, mode, arrowColor, coneColor, arrowVisible, coneVisible, coneAxis}.
    drawnContact: (c) => ({ step: derive.stepAtState(planState(shown)), ...viewer.drawnContact(contact(c)) }),
    /// World positions of the drawn base and contact spheres of the robot and of each ghost.
    drawnPose: () => viewer.drawnPose(),
    /// The terrain drawn: {boxes, heightfields, patches, legend} (Viewer.drawnGround).
    drawnGround: () => viewer.drawnGround(),
    modeColors: () => ({ ...MODE_COLORS }),
    /// Every plot: {id, title, series: [{label, points, reference}]}.
    plots: () => plots.map((p) => p.summary()),
    /// The data of one plot: [{label, x, values}] per series.
    plotData: (id) => plots.find((p) => p.id === id)?.data() ?? null,
  };
}

try {
  main();
} catch (error) {
  document.getElementById('failure').textContent = `This report could not be shown: ${error.message}`;
  throw error;
}
