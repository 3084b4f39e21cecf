// The robot in 3-D (three.js): each body's shapes placed by its recorded pose, the legs tinted by
// their blend, and the overlays the OSMesa frames draw (src/render/robot_scene.cpp) plus the
// ZMP's trail, the scheduler's boundaries, the footprints, pushes and terrain. World z is up.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { poseAt, sampleAt, transformPoint, indexAtOrBefore } from './data.js';
import { gainModeColor, jointColor, convexHull, touchingPoints, footprints, boundarySegments } from './geometry.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

const srgb = (c) => new THREE.Color().setRGB(c[0], c[1], c[2], THREE.SRGBColorSpace);
const ZMP_COLOR = [0.85, 0.10, 0.55], FORCE_COLOR = [0.95, 0.50, 0.10], PUSH_COLOR = [0.85, 0.05, 0.05];

function placed(mesh, p, q) {
  mesh.position.set(p[0], p[1], p[2]);
  if (q) mesh.quaternion.set(q[1], q[2], q[3], q[0]);
  return mesh;
}

/** One body's meshes in its own frame; returns {group, tinted: [{material, sphere}]}. */
function bodyGroup(body) {
  const group = new THREE.Group();
  group.name = body.link;
  const tinted = [];
  const material = (color, sphere) => {
    const m = new THREE.MeshLambertMaterial({ color: srgb(color) });
    if (body.leg >= 0) tinted.push({ material: m, sphere });
    return m;
  };
  for (const b of body.boxes) {
    const g = new THREE.BoxGeometry(2 * b.half[0], 2 * b.half[1], 2 * b.half[2]);
    group.add(placed(new THREE.Mesh(g, material(b.color, false)), b.p, b.q));
  }
  for (const c of body.cylinders) {  // ours run along z, three's along y
    const g = new THREE.CylinderGeometry(c.radius, c.radius, 2 * c.half_length, 24);
    g.rotateX(Math.PI / 2);
    group.add(placed(new THREE.Mesh(g, material(c.color, false)), c.p, c.q));
  }
  for (const s of body.spheres)
    group.add(placed(new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 14), material(s.color, true)), s.c));
  for (const l of body.lines) {
    const g = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(...l.a), new THREE.Vector3(...l.b)]);
    group.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: srgb(l.color) })));
  }
  return { group, tinted };
}

/** Puts points into a line's or mesh's geometry, reusing its buffer (grown by doubling): a frame
 *  allocates nothing. */
function setPoints(object, points) {
  let attr = object.geometry.getAttribute('position');
  if (!attr || attr.count < points.length) {
    object.geometry.dispose();
    object.geometry = new THREE.BufferGeometry();
    attr = new THREE.BufferAttribute(new Float32Array(3 * Math.max(64, 2 * points.length)), 3);
    attr.setUsage(THREE.DynamicDrawUsage);
    object.geometry.setAttribute('position', attr);
  }
  for (let k = 0; k < points.length; k++) attr.setXYZ(k, points[k][0], points[k][1], points[k][2]);
  attr.needsUpdate = true;
  object.geometry.setDrawRange(0, points.length);
  object.geometry.computeBoundingSphere();
}

/** An arrow as the frames draw it (offscreen_renderer.cpp): a shaft of radius r and a cone head
 *  2.2 r wide, along its local z from the tail; set by setArrow. */
function arrow(color, radius = 0.012) {
  const material = new THREE.MeshLambertMaterial({ color: srgb(color) });
  const shaft = new THREE.CylinderGeometry(radius, radius, 1, 12);
  shaft.rotateX(Math.PI / 2);
  shaft.translate(0, 0, 0.5);
  const head = new THREE.ConeGeometry(2.2 * radius, 1, 16);
  head.rotateX(Math.PI / 2);
  head.translate(0, 0, 0.5);
  const a = new THREE.Group();
  a.add(new THREE.Mesh(shaft, material), new THREE.Mesh(head, material));
  a.userData.radius = radius;
  a.visible = false;
  return a;
}
const Z = new THREE.Vector3(0, 0, 1);
function setArrow(a, tail, vec) {
  const len = Math.hypot(vec[0], vec[1], vec[2]);
  if (!(len > 1e-6) || !tail.every(Number.isFinite)) { a.visible = false; return; }
  a.visible = true;
  a.position.set(tail[0], tail[1], tail[2]);
  a.quaternion.setFromUnitVectors(Z, new THREE.Vector3(vec[0] / len, vec[1] / len, vec[2] / len));
  const head = Math.min(0.35 * len, 6 * a.userData.radius);
  const [shaft, cone] = a.children;
  shaft.scale.set(1, 1, len - head);
  cone.scale.set(1, 1, head);
  cone.position.z = len - head;
}

/** The WebGL renderer's name, e.g. "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device ...))". */
function rendererName() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return '';
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  return String(name);
}

export class RobotView {
  /** canvas: where to draw; data: {scene, poses, plots, summary} decoded (main.js). */
  constructor(canvas, data) {
    this.data = data;
    const sc = data.scene;
    // a software rasterizer (SwiftShader, llvmpipe) draws multisampled frames several times slower:
    // there the page gives up antialiasing and high-DPI pixels to keep playing smoothly
    this.gpu = rendererName();
    this.software = /swiftshader|llvmpipe|software/i.test(this.gpu);
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(this.software ? 1 : Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    this.scene.background = srgb([0.86, 0.90, 0.95]);
    // the overlays are drawn over everything, still shaded, as the frames draw them: a second
    // scene rendered after the depth buffer is cleared
    this.overlay = new THREE.Scene();
    for (const sc3 of [this.scene, this.overlay]) {
      sc3.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
      const sun = new THREE.DirectionalLight(0xffffff, 1.6);
      sun.position.set(2, -3, 5);
      sc3.add(sun);
    }
    this.renderer.autoClear = false;

    // the frames' floor: a warm grey plane, a 0.1 m grid with every fifth line darker
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40), new THREE.MeshLambertMaterial({ color: srgb([0.80, 0.79, 0.75]) }));
    floor.name = 'floor';
    this.scene.add(floor);
    for (const [divisions, color] of [[400, [0.68, 0.68, 0.65]], [80, [0.55, 0.55, 0.52]]]) {
      const c = srgb(color);
      const grid = new THREE.GridHelper(40, divisions, c, c);
      grid.rotateX(Math.PI / 2);
      grid.position.z = divisions === 80 ? 0.0007 : 0.0005;
      this.scene.add(grid);
    }
    for (const b of sc.terrain_slabs || []) {
      const m = new THREE.Mesh(new THREE.BoxGeometry(2 * b.half[0], 2 * b.half[1], 2 * b.half[2]),
        new THREE.MeshLambertMaterial({ color: srgb(b.color) }));
      this.scene.add(placed(m, b.p, b.q));
    }

    this.bodies = new Map();
    this.tints = [[], []];
    for (const body of sc.bodies) {
      const { group, tinted } = bodyGroup(body);
      this.scene.add(group);
      this.bodies.set(body.link, group);
      if (body.leg === 0 || body.leg === 1) this.tints[body.leg].push(...tinted);
    }

    // overlays
    this.forces = [arrow(FORCE_COLOR), arrow(FORCE_COLOR)];
    this.forces.forEach((a) => this.overlay.add(a));
    this.pushes = (sc.pushes || []).map(() => { const a = arrow(PUSH_COLOR, 0.018); this.overlay.add(a); return a; });
    const disc = new THREE.CylinderGeometry(0.025, 0.025, 0.006, 24);
    disc.rotateX(Math.PI / 2);
    this.zmp = new THREE.Mesh(disc, new THREE.MeshBasicMaterial({ color: srgb(ZMP_COLOR) }));
    this.zmp.name = 'zmp';
    this.zmp.visible = false;
    this.overlay.add(this.zmp);
    this.trail = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: srgb(ZMP_COLOR) }));
    this.overlay.add(this.trail);
    this.boundaries = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x333a44 }));
    this.overlay.add(this.boundaries);
    this.support = new THREE.Mesh(new THREE.BufferGeometry(),
      new THREE.MeshBasicMaterial({ color: srgb([0.95, 0.78, 0.15]), transparent: true, opacity: 0.45, side: THREE.DoubleSide, depthWrite: false }));
    this.overlay.add(this.support);
    this.prints = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: srgb([0.25, 0.25, 0.30]) }));
    this.overlay.add(this.prints);
    this.footprintList = [[], []];
    const pl = data.plots;
    if (sc.ground && pl.has('l_contact') && pl.has('l_foot_x'))
      this.footprintList = ['l', 'r'].map((s) => footprints(pl.time, pl.column(`${s}_contact`), pl.column(`${s}_foot_x`), pl.column(`${s}_foot_y`)));

    // camera, as the frames place it, then the mouse's
    const cam = sc.camera;
    this.camera = new THREE.PerspectiveCamera(cam.fov_deg, 1, 0.05, 100);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.render());
    this.follow = true;
    const p0 = poseAt(data.poses, sc.pelvis, data.poses.time[0]).p;
    const target = new THREE.Vector3(p0[0], p0[1], p0[2] - cam.target_below_pelvis_m);
    const a = (cam.azimuth_deg * Math.PI) / 180, e = (cam.elevation_deg * Math.PI) / 180;
    this.camera.position.copy(target).add(new THREE.Vector3(Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e)).multiplyScalar(cam.distance_m));
    this.controls.target.copy(target);
    this.controls.update();
    this.t = data.poses.time[0];
  }

  resize(width, height) {
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /** Moves everything to time t. */
  update(t) {
    this.t = t;
    const { scene: sc, poses, plots } = this.data;
    for (const [link, group] of this.bodies) {
      const pose = poseAt(poses, link, t);
      group.position.set(...pose.p);
      group.quaternion.set(pose.q[1], pose.q[2], pose.q[3], pose.q[0]);
    }
    ['l_blend', 'r_blend'].forEach((name, leg) => {
      if (!plots.has(name)) return;
      const c = gainModeColor(sampleAt(plots.time, plots.column(name), t));
      for (const { material, sphere } of this.tints[leg]) material.color.copy(srgb(sphere ? jointColor(c) : c));
    });
    const at = (name) => (poses.has(name) ? sampleAt(poses.time, poses.column(name), t) : NaN);
    const scale = sc.force_scale_m_per_N;
    ['l', 'r'].forEach((s, leg) => {
      const tail = [at(`${s}_cop_x`), at(`${s}_cop_y`), at(`${s}_cop_z`)];
      setArrow(this.forces[leg], tail, [at(`${s}_force_x`), at(`${s}_force_y`), at(`${s}_force_z`)].map((v) => v * scale));
    });
    this.pushes.forEach((a, k) => {
      const head = [at(`push${k}_x`), at(`push${k}_y`), at(`push${k}_z`)];
      const f = [at(`push${k}_fx`), at(`push${k}_fy`), at(`push${k}_fz`)].map((v) => 2 * scale * v);
      setArrow(a, head.map((v, i) => v - f[i]), f);
    });
    const zx = at('zmp_x'), zy = at('zmp_y'), zz = at('zmp_z');
    this.zmp.visible = Number.isFinite(zx) && Number.isFinite(zy);
    if (this.zmp.visible) this.zmp.position.set(zx, zy, (Number.isFinite(zz) ? zz : 0) + 0.003);
    // the last 3 s of the measured ZMP
    const i1 = indexAtOrBefore(poses.time, t), pts = [];
    if (poses.has('zmp_x')) {
      const X = poses.column('zmp_x'), Y = poses.column('zmp_y'), Z = poses.column('zmp_z');
      for (let i = i1; i >= 0 && t - poses.time[i] <= 3; i--)
        if (Number.isFinite(X[i])) pts.push([X[i], Y[i], Z[i] + 0.004]);
    }
    setPoints(this.trail, pts);
    // the scheduler's boundaries in the ZMP frame
    const fraction = this.boundaryFraction();
    const segs = boundarySegments(at('zmp_frame_x'), at('zmp_frame_y'), at('zmp_frame_yaw'), at('zmp_D'), fraction);
    setPoints(this.boundaries, segs.flatMap(([a, b]) => [[a[0], a[1], 0.003], [b[0], b[1], 0.003]]));
    // support polygon: the hull of the sole points on the floor
    const touching = [];
    sc.feet.forEach((foot, leg) => {
      const mask = poses.has(`${'lr'[leg]}_touch`) ? poses.column(`${'lr'[leg]}_touch`)[i1] : 0;
      const pose = poseAt(poses, foot, t);
      for (const p of touchingPoints(mask, sc.sole_points)) touching.push(transformPoint(pose, p));
    });
    const hull = convexHull(touching.map((p) => [p[0], p[1]]));
    const zs = touching.length ? Math.min(...touching.map((p) => p[2])) : 0;
    const tri = [];
    for (let k = 1; k + 1 < hull.length; k++)
      for (const q of [hull[0], hull[k], hull[k + 1]]) tri.push([q[0], q[1], zs + 0.001]);
    setPoints(this.support, tri);
    // footprints left so far
    const [hl, hw] = [0.5 * sc.sole_size_m[0], 0.5 * sc.sole_size_m[1]];
    const fp = [];
    for (const list of this.footprintList)
      for (const f of list) {
        if (f.t > t) break;
        const c = [[f.x - hl, f.y - hw], [f.x + hl, f.y - hw], [f.x + hl, f.y + hw], [f.x - hl, f.y + hw]];
        for (let k = 0; k < 4; k++) fp.push([c[k][0], c[k][1], 0.002], [c[(k + 1) % 4][0], c[(k + 1) % 4][1], 0.002]);
      }
    setPoints(this.prints, fp);
    if (this.follow) {
      const p = poseAt(poses, sc.pelvis, t).p;
      const target = new THREE.Vector3(p[0], p[1], p[2] - sc.camera.target_below_pelvis_m);
      this.camera.position.add(target.clone().sub(this.controls.target));
      this.controls.target.copy(target);
      this.controls.update();
    }
    this.render();
  }

  boundaryFraction() {
    const b = this.data.summary && this.data.summary.zmp_boundaries_m;
    const D = this.data.poses.has('zmp_D') ? this.data.poses.column('zmp_D')[0] : NaN;
    return Array.isArray(b) && b.length === 3 && D > 0 ? b[2] / D : 0.8;
  }

  render() {
    this.renderer.clear();
    this.renderer.render(this.scene, this.camera);
    this.renderer.clearDepth();
    this.renderer.render(this.overlay, this.camera);
  }

  /** Where the scene graph has the pelvis and each sole's centre, in the world (for tests and the page). */
  probe() {
    this.scene.updateMatrixWorld(true);
    const sc = this.data.scene;
    const world = (name, v) => this.bodies.get(name).localToWorld(new THREE.Vector3(...v)).toArray();
    return { t: this.t, pelvis: world(sc.pelvis, [0, 0, 0]), l_sole: world(sc.feet[0], sc.sole_centre), r_sole: world(sc.feet[1], sc.sole_centre) };
  }
}
