// The 3D view: the planned robot, ghosts of executed trajectories, contact forces coloured by
// contact mode, friction cones at loaded contacts (along the ground normal), centre of mass and
// centre of pressure, the ground: a grid on every plane, its boxes, its heightfields as meshes and
// its friction patches coloured by mu (with a legend).
// World frame as in the plan: z up, metres. Renders on demand (after a change), not continuously.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

import * as derive from './derive.js';
import { format } from './format.js';

export const MODE_COLORS = { open: '#9a9a9a', stick: '#2e9d4f', slip: '#e4572e' };
const PLAN_COLORS = { base: '#5b6778', link: '#8c97a6', contact: '#37404d' };
export const GHOST_COLORS = ['#2f7fe0', '#9b4dca'];

const Z = new THREE.Vector3(0, 0, 1);
const Y = new THREE.Vector3(0, 1, 0);

function vector(p) {
  return new THREE.Vector3(p[0], p[1], p[2]);
}

function baseQuaternion(q) {
  return new THREE.Quaternion(q[3], q[4], q[5], q[6]);  // x y z w (model/state.hpp)
}

/// Colour of a Coulomb coefficient: blue (slippery, mu <= 0.1) through green to orange (mu >= 1.2).
export function frictionColor(mu) {
  const s = Math.min(Math.max((mu - 0.1) / 1.1, 0), 1);
  return new THREE.Color().setHSL(0.6 - 0.52 * s, 0.7, 0.5);
}

/// The mesh of a heightfield (plan.json layout): one vertex per sample, two triangles per cell.
function heightfieldGeometry(field) {
  const { rows, cols, heights } = field;
  const positions = [];
  for (let r = 0; r < rows; ++r) {
    for (let c = 0; c < cols; ++c) {
      positions.push(field.origin[0] + (c * field.size[0]) / (cols - 1), field.origin[1] + (r * field.size[1]) / (rows - 1), heights[r * cols + c]);
    }
  }
  const index = [];
  for (let r = 0; r + 1 < rows; ++r) {
    for (let c = 0; c + 1 < cols; ++c) {
      const a = r * cols + c;
      index.push(a, a + 1, a + cols + 1, a, a + cols + 1, a + cols);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  return geometry;
}

/// Sizes of the drawing derived from the robot at its first state: the leg length sets the link
/// radius, the arrow scale and the cone height; the base box spans the base's child joints.
function robotDimensions(plan) {
  const base = vector(plan.body_positions[0][0]);
  const toBase = baseQuaternion(plan.q[0]).invert();
  const legLength = Math.max(...plan.contact_positions[0].map((p) => vector(p).distanceTo(base)), 0.05);
  const linkRadius = 0.045 * legLength;
  const box = new THREE.Box3(new THREE.Vector3(), new THREE.Vector3());  // contains the base origin
  plan.robot.bodies.forEach((b, i) => {
    if (b.parent === 0) box.expandByPoint(vector(plan.body_positions[0][i]).sub(base).applyQuaternion(toBase));
  });
  const size = box.getSize(new THREE.Vector3());
  const half = new THREE.Vector3(
    Math.max(size.x / 2 + 1.5 * linkRadius, 2.5 * linkRadius),
    Math.max(size.y / 2 + 1.5 * linkRadius, 2.5 * linkRadius),
    0,
  );
  half.z = Math.max(size.z / 2, 0.6 * Math.min(half.x, half.y));
  return { legLength, linkRadius, baseHalfSize: half, baseCentre: box.getCenter(new THREE.Vector3()) };
}

/// One drawn robot: a box for the base, capsules (cylinder + joint spheres) between body origins
/// and from each contact point's body to its sphere, the contact points as spheres of their radius.
class RobotFigure {
  constructor(scene, robot, dims, colors, opacity) {
    const material = (color) => new THREE.MeshStandardMaterial({
      color, roughness: 0.7, metalness: 0.05, transparent: opacity < 1, opacity, depthWrite: opacity === 1,
    });
    const linkMaterial = material(colors.link);
    this.group = new THREE.Group();
    scene.add(this.group);
    this.dims = dims;
    this.base = new THREE.Mesh(new THREE.BoxGeometry(2 * dims.baseHalfSize.x, 2 * dims.baseHalfSize.y, 2 * dims.baseHalfSize.z),
      material(colors.base));
    this.group.add(this.base);
    const cylinder = new THREE.CylinderGeometry(1, 1, 1, 16);
    const joint = new THREE.SphereGeometry(1.25 * dims.linkRadius, 16, 12);
    // Segments: [from body, to body] for every body with a parent, [contact's body, contact] for every contact point.
    this.segments = [];
    robot.bodies.forEach((b, i) => { if (b.parent >= 0) this.segments.push({ from: b.parent, to: i, contact: false }); });
    robot.contacts.forEach((c, i) => this.segments.push({ from: c.body, to: i, contact: true }));
    for (const s of this.segments) {
      s.mesh = new THREE.Mesh(cylinder, linkMaterial);
      this.group.add(s.mesh);
    }
    this.joints = robot.bodies.map((b, i) => {
      const mesh = new THREE.Mesh(joint, linkMaterial);
      mesh.visible = i > 0;
      this.group.add(mesh);
      return mesh;
    });
    this.contacts = robot.contacts.map((c) => {
      const mesh = new THREE.Mesh(new THREE.SphereGeometry(Math.max(c.radius, 0.25 * dims.linkRadius), 20, 14), material(colors.contact));
      this.group.add(mesh);
      return mesh;
    });
  }

  /// Poses the figure at state k of `trajectory` (plan.json layout).
  setState(trajectory, k) {
    const bodies = trajectory.body_positions[k];
    const contacts = trajectory.contact_positions[k];
    const rotation = baseQuaternion(trajectory.q[k]);
    this.base.quaternion.copy(rotation);
    this.base.position.copy(this.dims.baseCentre).applyQuaternion(rotation).add(vector(bodies[0]));
    this.joints.forEach((mesh, i) => mesh.position.copy(vector(bodies[i])));
    this.contacts.forEach((mesh, i) => mesh.position.copy(vector(contacts[i])));
    const r = this.dims.linkRadius;
    for (const s of this.segments) {
      const a = vector(bodies[s.from]);
      const b = vector(s.contact ? contacts[s.to] : bodies[s.to]);
      const length = a.distanceTo(b);
      s.mesh.visible = length > 1e-4;
      if (!s.mesh.visible) continue;
      s.mesh.position.copy(a).add(b).multiplyScalar(0.5);
      s.mesh.quaternion.setFromUnitVectors(Y, b.clone().sub(a).divideScalar(length));
      s.mesh.scale.set(r, length, r);
    }
  }

  pose() {
    const p = (v) => [v.x, v.y, v.z];
    return {
      base: { position: p(this.base.position), quaternion: [this.base.quaternion.x, this.base.quaternion.y, this.base.quaternion.z, this.base.quaternion.w] },
      contacts: this.contacts.map((m) => p(m.position)),
    };
  }
}

/// Force arrow and friction cone of one contact point.
class ContactFigure {
  constructor(scene, dims) {
    this.arrow = new THREE.ArrowHelper(Z, new THREE.Vector3(), 1, MODE_COLORS.open);
    scene.add(this.arrow);
    // Unit cone, apex at the origin, opening along +z; scaled to radius mu h at height h (set()).
    const geometry = new THREE.ConeGeometry(1, 1, 32, 1, true).rotateX(Math.PI).translate(0, 0.5, 0).rotateX(Math.PI / 2);
    this.coneMaterial = new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.22, side: THREE.DoubleSide, depthWrite: false });
    this.cone = new THREE.Mesh(geometry, this.coneMaterial);
    this.coneHeight = 0.35 * dims.legLength;
    scene.add(this.cone);
    this.forceScale = 1.5 * dims.legLength;  // the robot's weight: an arrow of 1.5 leg lengths
    this.headLength = 0.12 * dims.legLength;
    this.mode = 'open';
  }

  /// contact point (world), force [N], ground normal (unit), mode, weight [N], Coulomb coefficient.
  set(point, force, normal, mode, weight, mu) {
    const f = vector(force);
    const length = (f.length() / weight) * this.forceScale;
    this.arrow.visible = length > 2e-3;
    if (this.arrow.visible) {
      this.arrow.position.copy(point);
      this.arrow.setDirection(f.clone().normalize());
      this.arrow.setLength(length, Math.min(this.headLength, 0.5 * length), Math.min(0.6 * this.headLength, 0.3 * length));
    }
    this.arrow.setColor(MODE_COLORS[mode]);
    this.cone.visible = mode !== 'open';
    this.cone.position.copy(point);
    this.cone.scale.set(mu * this.coneHeight, mu * this.coneHeight, this.coneHeight);
    this.mu = mu;
    this.cone.quaternion.setFromUnitVectors(Z, vector(normal).normalize());
    this.coneMaterial.color.set(MODE_COLORS[mode]);
    this.mode = mode;
  }

  /// What is drawn, read back from the scene: mode, arrow and cone colours, their visibility.
  drawn() {
    const hex = (material) => `#${material.color.getHexString()}`;
    return {
      mode: this.mode,
      arrowColor: hex(this.arrow.line.material),
      coneColor: hex(this.coneMaterial),
      arrowVisible: this.arrow.visible,
      coneVisible: this.cone.visible,
      coneAxis: ((a) => [a.x, a.y, a.z])(Z.clone().applyQuaternion(this.cone.quaternion)),
      coneSlope: this.cone.scale.x / this.cone.scale.z,  // the cone's mu
      mu: this.mu,
    };
  }
}

export class Viewer {
  /// container: element to fill; plan: the plan data; executed: [{name, ...trajectory}] drawn as ghosts.
  constructor(container, plan, executed) {
    this.plan = plan;
    this.executed = executed;
    this.frames = 0;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor('#f4f6f9');
    container.appendChild(this.renderer.domElement);
    this.canvas = this.renderer.domElement;

    const dims = robotDimensions(plan);
    this.weight = plan.robot.mass * 9.81;
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#8d8d8d', 2.2));
    const sun = new THREE.DirectionalLight('#ffffff', 1.6);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    this.addGround(dims);
    this.addTerrain(container);

    this.robot = new RobotFigure(this.scene, plan.robot, dims, PLAN_COLORS, 1);
    this.ghosts = executed.map((trajectory, i) => {
      const color = GHOST_COLORS[i % GHOST_COLORS.length];
      return new RobotFigure(this.scene, plan.robot, dims, { base: color, link: color, contact: color }, 0.3);
    });
    this.contacts = plan.robot.contacts.map(() => new ContactFigure(this.scene, dims));
    this.modes = plan.robot.contacts.map((_, c) => derive.contactModes(plan, c));

    const marker = (color, radius) => {
      const mesh = new THREE.Mesh(new THREE.CircleGeometry(radius, 24), new THREE.MeshBasicMaterial({ color, depthWrite: false }));
      mesh.renderOrder = 1;
      this.scene.add(mesh);
      return mesh;
    };
    this.com = new THREE.Mesh(new THREE.SphereGeometry(dims.linkRadius, 16, 12), new THREE.MeshBasicMaterial({ color: '#111111' }));
    this.scene.add(this.com);
    this.comGround = marker('#111111', 1.2 * dims.linkRadius);
    this.cop = marker('#d6249f', 0.9 * dims.linkRadius);

    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    this.camera.up.copy(Z);
    const start = vector(plan.body_positions[0][0]);
    const reach = 2 * dims.legLength + 2 * dims.baseHalfSize.x;
    this.camera.position.copy(start).add(new THREE.Vector3(0.55 * reach, -1.0 * reach, 0.45 * reach));
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.target.copy(start);
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.update();
    this.follow = true;
    this.followed = start.clone();

    this.needsRender = true;
    new ResizeObserver(() => this.resize(container)).observe(container);
    this.resize(container);
  }

  /// A grid and a floor on every plane of the ground, centred below the base's path.
  addGround(dims) {
    const xs = this.plan.body_positions.map((s) => s[0][0]);
    const ys = this.plan.body_positions.map((s) => s[0][1]);
    const margin = 2 * dims.legLength + 0.5;
    const size = Math.ceil(2 * Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 0) + 2 * margin);
    const cx = Math.round((Math.max(...xs) + Math.min(...xs)) / 2);
    const cy = Math.round((Math.max(...ys) + Math.min(...ys)) / 2);
    for (const plane of this.plan.ground.planes) {
      const normal = vector(plane.normal).normalize();
      const point = vector(plane.point);
      // The point of the plane below (cx, cy) along z (or the plane's own point when it is vertical).
      const centre = Math.abs(normal.z) > 1e-6
        ? new THREE.Vector3(cx, cy, point.z - (normal.x * (cx - point.x) + normal.y * (cy - point.y)) / normal.z)
        : point;
      const group = new THREE.Group();
      group.position.copy(centre);
      group.quaternion.setFromUnitVectors(Z, normal);
      const grid = new THREE.GridHelper(size, Math.round(size / 0.1), '#8a93a0', '#c9ced6');
      grid.rotateX(Math.PI / 2);
      group.add(grid);
      const floor = new THREE.Mesh(new THREE.PlaneGeometry(size, size), new THREE.MeshStandardMaterial({ color: '#e6e9ee', roughness: 1 }));
      floor.position.set(0, 0, -1e-3);
      group.add(floor);
      this.scene.add(group);
    }
  }

  /// The ground's boxes, heightfields and friction patches (each patch a rectangle on the surface
  /// below its centre, coloured by its mu; a legend names the mu of each colour).
  addTerrain(container) {
    const { boxes, heightfields, patches } = this.plan.ground;
    const solid = new THREE.MeshStandardMaterial({ color: '#b7bfcb', roughness: 0.9 });
    const edges = new THREE.LineBasicMaterial({ color: '#6d7684' });
    this.terrain = { boxes: [], heightfields: [], patches: [] };
    for (const box of boxes) {
      const h = box.half_extents;
      const geometry = new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2]);
      const mesh = new THREE.Mesh(geometry, solid);
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry), edges));
      mesh.position.copy(vector(box.centre));
      mesh.rotation.z = box.yaw;
      this.scene.add(mesh);
      this.terrain.boxes.push(mesh);
    }
    for (const field of heightfields) {
      const mesh = new THREE.Mesh(heightfieldGeometry(field),
        new THREE.MeshStandardMaterial({ color: '#c2b59b', roughness: 1, flatShading: true, side: THREE.DoubleSide }));
      this.scene.add(mesh);
      this.terrain.heightfields.push(mesh);
    }
    for (const patch of patches) {
      const size = [patch.max[0] - patch.min[0], patch.max[1] - patch.min[1]];
      const centre = [(patch.min[0] + patch.max[0]) / 2, (patch.min[1] + patch.max[1]) / 2];
      const mesh = new THREE.Mesh(new THREE.PlaneGeometry(size[0], size[1]),
        new THREE.MeshBasicMaterial({ color: frictionColor(patch.mu), transparent: true, opacity: 0.6, depthWrite: false, side: THREE.DoubleSide }));
      mesh.position.set(centre[0], centre[1], derive.surfaceHeight(this.plan.ground, centre[0], centre[1]) + 2e-3);
      mesh.renderOrder = 1;
      mesh.userData.mu = patch.mu;
      this.scene.add(mesh);
      this.terrain.patches.push(mesh);
    }
    this.legend = null;
    if (patches.length === 0) return;
    this.legend = document.createElement('div');
    this.legend.className = 'friction-legend';
    const entry = (mu, label) => {
      const row = document.createElement('div');
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = `#${frictionColor(mu).getHexString()}`;
      row.append(swatch, label);
      this.legend.append(row);
    };
    entry(this.plan.mu, `mu = ${format(this.plan.mu)} (scenario)`);
    for (const mu of [...new Set(patches.map((p) => p.mu))].sort((a, b) => a - b)) entry(mu, `mu = ${format(mu)}`);
    container.append(this.legend);
  }

  resize(container) {
    const width = Math.max(container.clientWidth, 1);
    const height = Math.max(container.clientHeight, 1);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  requestRender() {
    this.needsRender = true;
  }

  /// Shows state k of the plan and the executed trajectories at time t [s].
  setState(k, t) {
    const plan = this.plan;
    this.robot.setState(plan, k);
    this.ghosts.forEach((ghost, i) => ghost.setState(this.executed[i], derive.stateAtTime(this.executed[i], t)));
    const n = derive.stepAtState(k);
    this.contacts.forEach((contact, c) => {
      const normal = vector(plan.contact_normals[n][c]);
      const point = vector(plan.contact_positions[n + 1][c]).addScaledVector(normal, -plan.robot.contacts[c].radius);
      const mu = plan.friction ? plan.friction[n][c] : plan.mu;
      contact.set(point, plan.contact_forces[n][c], plan.contact_normals[n][c], this.modes[c][n], this.weight, mu);
    });
    const com = vector(plan.com_positions[k]);
    this.com.position.copy(com);
    this.comGround.position.set(com.x, com.y, 2e-3);
    const cop = derive.centreOfPressure(plan, n);
    this.cop.visible = cop !== null;
    if (cop) this.cop.position.set(cop[0], cop[1], 3e-3);
    if (this.follow) this.followBase(vector(plan.body_positions[k][0]));
    this.requestRender();
  }

  /// Moves the camera with the base in the ground plane.
  followBase(base) {
    const delta = new THREE.Vector3(base.x - this.followed.x, base.y - this.followed.y, 0);
    this.followed.copy(base);
    this.camera.position.add(delta);
    this.controls.target.add(delta);
    this.controls.update();
  }

  setFollow(on) {
    this.follow = on;
  }

  setGhostsVisible(on) {
    this.ghosts.forEach((g) => { g.group.visible = on; });
    this.requestRender();
  }

  /// Draws if something changed; returns whether it drew.
  render() {
    if (!this.needsRender) return false;
    this.needsRender = false;
    this.renderer.render(this.scene, this.camera);
    this.frames += 1;
    return true;
  }

  drawnPose() {
    return { robot: this.robot.pose(), ghosts: this.ghosts.map((g) => g.pose()) };
  }

  /// The terrain drawn, read back from the scene: boxes {centre, size, yaw}, heightfields
  /// {vertices, triangles, zRange}, patches {centre, size, mu, color}, legend (its lines).
  drawnGround() {
    const p = (v) => [v.x, v.y, v.z];
    return {
      boxes: this.terrain.boxes.map((m) => ({
        centre: p(m.position),
        size: ((b) => p(b.getSize(new THREE.Vector3())))(new THREE.Box3().setFromBufferAttribute(m.geometry.attributes.position)),
        yaw: m.rotation.z,
      })),
      heightfields: this.terrain.heightfields.map((m) => {
        m.geometry.computeBoundingBox();
        const box = m.geometry.boundingBox;
        return { vertices: m.geometry.attributes.position.count, triangles: m.geometry.index.count / 3, zRange: [box.min.z, box.max.z] };
      }),
      patches: this.terrain.patches.map((m) => ({
        centre: p(m.position),
        size: [m.geometry.parameters.width, m.geometry.parameters.height],
        mu: m.userData.mu,
        color: `#${m.material.color.getHexString()}`,
      })),
      legend: this.legend ? [...this.legend.children].map((row) => row.textContent) : [],
    };
  }

  drawnContact(contact) {
    return this.contacts[contact].drawn();
  }
}
