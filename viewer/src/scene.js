// three.js scene of trajectories: one group of meshes per (trajectory, env) for the body geoms,
// the extra objects and the reference ghosts, posed per frame from the trajectory's arrays.
import * as THREE from 'three';
import { poseOffset } from './trajectory.js';

const GHOST_COLOR = 0x5a96eb;

function geometryFor(type, size) {
  if (type === 'sphere') return new THREE.SphereGeometry(size[0], 20, 14);
  if (type === 'capsule') {
    // three's capsule runs along y; trajectory capsules run along local z.
    return new THREE.CapsuleGeometry(size[0], 2 * size[1], 6, 16).rotateX(Math.PI / 2);
  }
  if (type === 'box') return new THREE.BoxGeometry(2 * size[0], 2 * size[1], 2 * size[2]);
  return null;
}

function material(rgba, ghost) {
  if (ghost) return new THREE.MeshLambertMaterial({ color: GHOST_COLOR, transparent: true, opacity: 0.35, depthWrite: false });
  return new THREE.MeshLambertMaterial({ color: new THREE.Color(rgba[0], rgba[1], rgba[2]),
    transparent: rgba[3] < 1, opacity: rgba[3] });
}

function setPose(object, array, offset, shift) {
  object.position.set(array[offset] + shift.x, array[offset + 1] + shift.y, array[offset + 2]);
  object.quaternion.set(array[offset + 4], array[offset + 5], array[offset + 6], array[offset + 3]).normalize();
}

// Meshes of one skeleton: a group per body holding its geoms at their body-frame poses.
function skeleton(traj, ghost) {
  const bodies = traj.bodies.map(() => new THREE.Group());
  for (const g of traj.geoms) {
    if (g.body === 0) continue;  // world geoms (the floor plane) are replaced by the viewer's floor
    const geometry = geometryFor(g.type, g.size);
    if (!geometry) continue;
    const mesh = new THREE.Mesh(geometry, material(g.rgba, ghost));
    mesh.position.set(...g.pos);
    mesh.quaternion.set(g.quat[1], g.quat[2], g.quat[3], g.quat[0]);
    mesh.castShadow = !ghost;
    bodies[g.body].add(mesh);
  }
  return bodies;
}

export class Actor {
  // One env of one trajectory, drawn at a lateral `shift` (m) for side-by-side layouts.
  constructor(traj, env, scene) {
    this.traj = traj;
    this.env = env;
    this.shift = new THREE.Vector3();
    this.bodies = skeleton(traj, false);
    this.ghosts = traj.references.map(() => skeleton(traj, true));
    this.objects = traj.objects.map((o) => new THREE.Mesh(geometryFor(o.type, o.size), material(o.rgba, false)));
    for (const group of [this.bodies, ...this.ghosts, this.objects]) group.forEach((m) => scene.add(m));
    this.root = traj.bodies.findIndex((b, i) => i > 0 && b.parent === 0);
    if (this.root < 0) this.root = 0;
  }

  frameAt(time) {
    return Math.max(0, Math.min(this.traj.frameCount - 1, Math.round(time / (this.traj.frameDt || 1))));
  }

  update(time) {
    const f = this.frameAt(time);
    const t = this.traj;
    this.bodies.forEach((g, b) => setPose(g, t.poses, poseOffset(t, f, this.env, b), this.shift));
    this.ghosts.forEach((ghost, r) => ghost.forEach((g, b) => setPose(g, t.references[r].poses, poseOffset(t, f, this.env, b), this.shift)));
    this.objects.forEach((m, o) => setPose(m, t.objects[o].poses, (f * t.envCount + this.env) * 7, this.shift));
    return f;
  }

  rootPosition(time) {
    const o = poseOffset(this.traj, this.frameAt(time), this.env, this.root);
    return new THREE.Vector3(this.traj.poses[o] + this.shift.x, this.traj.poses[o + 1] + this.shift.y, this.traj.poses[o + 2]);
  }
}

export function makeStage(canvas) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.shadowMap.enabled = true;
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xe2e9f1);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x808070, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(3, -4, 8);
  sun.castShadow = true;
  scene.add(sun, sun.target);
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(200, 200), new THREE.MeshLambertMaterial({ color: 0xc4c4bc }));
  floor.receiveShadow = true;
  scene.add(floor);
  const grid = new THREE.GridHelper(200, 200, 0x808080, 0x9a9a94);
  grid.rotateX(Math.PI / 2);
  grid.position.z = 0.001;
  scene.add(grid);
  return { renderer, scene, camera, sun };
}
