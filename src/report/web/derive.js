// What the page derives from the plan data. Pure functions: the 3D view, the plots and the test
// hook all read these, so what is drawn is what the tests check.
//
// Index conventions (plan.json): states k = 0..N at time[k]; steps n = 0..N-1 lead from state n to
// state n + 1. A step's quantities (forces, contact-point velocities, contact modes, torques) are
// shown at the state the step ends in, as the optimizer's metrics do (the centre of pressure of
// step n uses the contact positions of state n + 1). Normal and tangential parts are taken with
// the ground normal of each contact and step (contact_normals).

export const CONTACT_MODES = ['open', 'stick', 'slip'];

/// Index of a contact point given by index or by name (throws on an unknown one).
export function contactIndex(plan, contact) {
  const contacts = plan.robot.contacts;
  const index = typeof contact === 'number' ? contact : contacts.findIndex((c) => c.name === contact);
  if (!Number.isInteger(index) || index < 0 || index >= contacts.length)
    throw new Error(`unknown contact point ${JSON.stringify(contact)} (contacts: ${contacts.map((c) => c.name).join(', ')})`);
  return index;
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/// The part of a 3-vector along the unit normal n and the norm of the rest.
export function normalPart(v, n) {
  return dot(v, n);
}
export function tangentialNorm(v, n) {
  const s = dot(v, n);
  return Math.hypot(v[0] - s * n[0], v[1] - s * n[1], v[2] - s * n[2]);
}

/// The step shown at state k: the one that ended there (state 0 shows the first step).
export function stepAtState(k) {
  return Math.max(k - 1, 0);
}

/// Times at which the steps end: time[n + 1].
export function stepTimes(trajectory) {
  return trajectory.time.slice(1);
}

/// Index of the state of `trajectory` nearest to time t.
export function stateAtTime(trajectory, t) {
  const time = trajectory.time;
  let lo = 0;
  let hi = time.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (time[mid] <= t) lo = mid;
    else hi = mid;
  }
  return t - time[lo] <= time[hi] - t ? lo : hi;
}

/// Contact mode per step ("open" | "stick" | "slip").
export function contactModes(plan, contact) {
  return plan.contact.map((step) => step[contact]);
}

/// Normal ground force per step (along the ground normal at the contact) [N].
export function normalForces(trajectory, contact) {
  return trajectory.contact_forces.map((step, n) => normalPart(step[contact], trajectory.contact_normals[n][contact]));
}

/// Slip speed per step: the norm of the contact-point velocity tangential to the ground while the
/// contact is loaded, null while it is open [m/s].
export function slipSpeeds(plan, contact) {
  return plan.contact_velocities.map((step, n) =>
    plan.contact[n][contact] === 'open' ? null : tangentialNorm(step[contact], plan.contact_normals[n][contact]));
}

/// Signed distance of a sphere (centre, radius) to the ground's planes: to the nearest one [m]
/// (the sphere's height above the ground; on a ground without planes its height above z = 0).
export function groundGap(ground, centre, radius) {
  if (ground.planes.length === 0) return centre[2] - radius;
  const distances = ground.planes.map((p) => dot([centre[0] - p.point[0], centre[1] - p.point[1], centre[2] - p.point[2]], p.normal));
  return Math.min(...distances) - radius;
}

/// Height of the highest ground surface at (x, y) [m]: of the planes that are not vertical, the
/// tops of the boxes covering (x, y) and the heightfields covering it (bilinear between samples);
/// 0 when there is none.
export function surfaceHeight(ground, x, y) {
  const heights = [];
  for (const p of ground.planes) {
    if (Math.abs(p.normal[2]) > 1e-6) heights.push(p.point[2] - (p.normal[0] * (x - p.point[0]) + p.normal[1] * (y - p.point[1])) / p.normal[2]);
  }
  for (const b of ground.boxes) {
    const dx = x - b.centre[0], dy = y - b.centre[1];
    const u = Math.cos(b.yaw) * dx + Math.sin(b.yaw) * dy, v = -Math.sin(b.yaw) * dx + Math.cos(b.yaw) * dy;
    if (Math.abs(u) <= b.half_extents[0] && Math.abs(v) <= b.half_extents[1]) heights.push(b.centre[2] + b.half_extents[2]);
  }
  for (const f of ground.heightfields) {
    const s = ((x - f.origin[0]) / f.size[0]) * (f.cols - 1), t = ((y - f.origin[1]) / f.size[1]) * (f.rows - 1);
    if (s < 0 || t < 0 || s > f.cols - 1 || t > f.rows - 1) continue;
    const c = Math.min(Math.floor(s), f.cols - 2), r = Math.min(Math.floor(t), f.rows - 2);
    const h = (i, j) => f.heights[i * f.cols + j];
    const a = s - c, b = t - r;
    heights.push((1 - b) * ((1 - a) * h(r, c) + a * h(r, c + 1)) + b * ((1 - a) * h(r + 1, c) + a * h(r + 1, c + 1)));
  }
  return heights.length > 0 ? Math.max(...heights) : 0;
}

/// Height of the lowest point of a contact sphere above the ground per state [m].
export function contactHeights(plan, contact) {
  const radius = plan.robot.contacts[contact].radius;
  return plan.contact_positions.map((state) => groundGap(plan.ground, state[contact], radius));
}

/// Centre of pressure of step n on the ground [x, y] (weights: the normal forces), null when no
/// contact is loaded.
export function centreOfPressure(plan, n) {
  let load = 0;
  let x = 0;
  let y = 0;
  plan.contact[n].forEach((mode, c) => {
    if (mode === 'open') return;
    const fn = normalPart(plan.contact_forces[n][c], plan.contact_normals[n][c]);
    const p = plan.contact_positions[n + 1][c];
    load += fn;
    x += fn * p[0];
    y += fn * p[1];
  });
  return load > 0 ? [x / load, y / load] : null;
}

/// Joints grouped by the limb they move: for every contact point the joints on the path from its
/// body to the base not already in an earlier group, then the joints of no limb. Joint j moves
/// body j + 1 (model/model.hpp).
export function jointGroups(robot) {
  const bodies = robot.bodies;
  const taken = new Set();
  const groups = robot.contacts.map((contact) => {
    const joints = [];
    for (let b = contact.body; b > 0; b = bodies[b].parent) if (!taken.has(b - 1)) joints.unshift(b - 1);
    joints.forEach((j) => taken.add(j));
    return { name: contact.name, joints };
  });
  const rest = robot.joints.map((_, j) => j).filter((j) => !taken.has(j));
  if (rest.length > 0) groups.push({ name: 'other', joints: rest });
  return groups.filter((g) => g.joints.length > 0);
}
