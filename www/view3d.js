// The 3D view of #view3d: three.js + urdf-loader (vendored by scripts/vendor-page.sh, resolved by the import
// map of index.html). Loaded on demand (dynamic import from classroom.js) so the first equation never waits
// for it. Draws boxes, cylinders and spheres of the URDF; a link with nothing drawable (meshes are never
// fetched: the page has the URDF text only) gets a stand-in capsule from its origin to each child joint (or to
// its centre of mass, a small sphere when neither exists), so every URDF shows a robot. Frames (axes) and
// labels on demand; labels are HTML elements over the canvas, filled with textContent.
// Renders on demand only (a change of joint values, of the camera, of the size): SwiftShader is slow.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';
import { addGround, addLoops, loopJoints, placeLabels, reachSphere } from './view3d_mechanism.js';

const BACKGROUND = 0xeef1f5; // when the host has no background colour (style.css sets --view-bg)
const STAND_IN = 0x8a96a3;

/** A WebGL2 (or WebGL) context can be made here; false where the browser has none. */
export function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch {
    return false;
  }
}

let software = null;
function softwareGL() {
  if (software != null) return software;
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    const ext = gl?.getExtension('WEBGL_debug_renderer_info');
    const name = ext ? gl.getParameter(ext.UNMASKED_RENDERER_WEBGL) : gl?.getParameter(gl.RENDERER);
    software = /swiftshader|llvmpipe|software/i.test(String(name ?? ''));
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
  } catch {
    software = false;
  }
  return software;
}

function capsule(a, b, radius, material) {
  const d = new THREE.Vector3().subVectors(b, a);
  const len = d.length();
  const geo = new THREE.CapsuleGeometry(radius, Math.max(0, len), 4, 12);
  const m = new THREE.Mesh(geo, material);
  m.position.copy(a).addScaledVector(d, 0.5);
  if (len > 1e-9) m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.divideScalar(len));
  m.userData.standIn = true;
  return m;
}

/** The URDF as a Document whose links, joints and materials are named l0, j0, m0 …, with the maps back. */
function safeNames(urdf) {
  const doc = new DOMParser().parseFromString(urdf, 'application/xml');
  const err = doc.querySelector('parsererror');
  if (err) throw new Error(`the URDF is not well-formed XML: ${err.textContent.slice(0, 200)}`);
  const root = doc.documentElement;
  const kids = (e, tag) => [...e.children].filter((c) => c.nodeName === tag);
  const linkIds = new Map();
  const jointIds = new Map();
  const matIds = new Map();
  const linkNames = new Map();
  const jointNames = new Map();
  kids(root, 'link').forEach((l, i) => {
    const n = l.getAttribute('name');
    linkIds.set(n, `l${i}`);
    linkNames.set(`l${i}`, n);
  });
  kids(root, 'joint').forEach((j, i) => {
    const n = j.getAttribute('name');
    jointIds.set(n, `j${i}`);
    jointNames.set(`j${i}`, n);
  });
  let m = 0;
  const matId = (n) => {
    if (!matIds.has(n)) matIds.set(n, `m${m++}`);
    return matIds.get(n);
  };
  for (const l of kids(root, 'link')) l.setAttribute('name', linkIds.get(l.getAttribute('name')));
  for (const j of kids(root, 'joint')) {
    j.setAttribute('name', jointIds.get(j.getAttribute('name')));
    for (const tag of ['parent', 'child']) for (const e of kids(j, tag)) e.setAttribute('link', linkIds.get(e.getAttribute('link')) ?? 'missing');
    for (const e of kids(j, 'mimic')) e.setAttribute('joint', jointIds.get(e.getAttribute('joint')) ?? 'missing');
  }
  for (const e of doc.getElementsByTagName('material')) if (e.hasAttribute('name')) e.setAttribute('name', matId(e.getAttribute('name')));
  // only what the 3D view needs: links, joints, materials (closed-chain elements and others are left out)
  for (const c of [...root.children]) if (!['link', 'joint', 'material'].includes(c.nodeName)) c.remove();
  return { doc, jointNames, linkNames };
}

function tuple(s) {
  const v = String(s ?? '').trim().split(/\s+/).map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? v : null;
}

export class RobotView {
  /**
   * @param {HTMLElement} host  the element that receives the canvas and the label layer
   * @param {string} urdf       the URDF text
   */
  constructor(host, urdf) {
    this.host = host;
    this.frames = false;
    this.pending = false;
    this.disposed = false;
    // a software renderer (SwiftShader: headless, no GPU) draws without antialiasing at pixel ratio 1
    this.software = softwareGL();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software, powerPreference: 'high-performance' });
    this.canvas = this.renderer.domElement;
    this.canvas.setAttribute('aria-label', '3D view of the robot (drag to orbit, wheel to zoom)');
    this.canvas.setAttribute('role', 'img');
    this.canvas.tabIndex = 0;
    this.canvas.classList.add('view3d-canvas');
    this.labels = document.createElement('div');
    this.labels.className = 'labels3d';
    host.append(this.canvas, this.labels);
    this.renderer.setPixelRatio(this.software ? 1 : Math.min(2, window.devicePixelRatio || 1));
    this.scene = new THREE.Scene();
    // the host's background (style.css: --view-bg, light or dark), again when the colour scheme changes
    this.scheme = window.matchMedia?.('(prefers-color-scheme: dark)');
    this.onScheme = () => {
      this.scene.background = this.backgroundColor();
      this.requestRender();
    };
    this.scheme?.addEventListener?.('change', this.onScheme);
    this.scene.background = this.backgroundColor();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 4);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    this.controls = new OrbitControls(this.camera, this.canvas);
    this.controls.addEventListener('change', () => this.requestRender());

    const loader = new URDFLoader();
    loader.parseCollision = false;
    // meshes are never fetched (the page has the URDF text only): their links get stand-ins below
    loader.loadMeshCb = (path, manager, material, done) => done(null);
    // urdf-loader finds elements with selectors built from the names (a quote or a newline in a name breaks
    // them): it gets the URDF with every link, joint and material renamed, and the page keeps the real names
    const { doc, jointNames, linkNames } = safeNames(urdf);
    this.jointId = new Map([...jointNames].map(([id, name]) => [name, id]));
    this.realName = new Map([...jointNames, ...linkNames]);
    this.robot = loader.parse(doc);
    // the page clamps the sliders itself; a closed chain's passive joints may leave [lower, upper] (a rocker
    // past -π after a turn of the crank) and must be drawn where the completion put them
    for (const j of Object.values(this.robot.joints)) j.ignoreLimits = true;
    // URDF is z-up, three.js y-up
    this.root = new THREE.Group();
    this.root.rotation.x = -Math.PI / 2;
    this.root.add(this.robot);
    this.scene.add(this.root);
    this.robot.updateMatrixWorld(true);
    this.addStandIns();
    // a closed chain's loop-closing joints and the ground, so a mechanism is drawn as one
    this.loops = addLoops(this, loopJoints(urdf), capsule);
    this.ground = addGround(this);
    this.addFrames();
    this.selected = null; // the joint whose label always shows (the slider in use)
    this.hovered = null;
    this.canvas.addEventListener('pointermove', (ev) => this.hover(ev));
    this.canvas.addEventListener('pointerleave', () => {
      this.hovered = null;
      this.requestRender();
    });
    this.fit();
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(host);
    this.resize();
  }

  /** The host's computed background colour (the scene's), BACKGROUND when it has none. */
  backgroundColor() {
    const m = /rgba?\((\d+)[,\s]+(\d+)[,\s]+(\d+)/.exec(getComputedStyle(this.host).backgroundColor);
    return m ? new THREE.Color(`rgb(${m[1]}, ${m[2]}, ${m[3]})`) : new THREE.Color(BACKGROUND);
  }

  /** Characteristic length of the robot: the spread of its joint origins (at least 0.1 m). */
  robotSize() {
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    box.expandByPoint(this.robot.getWorldPosition(p));
    for (const j of Object.values(this.robot.joints)) box.expandByPoint(j.getWorldPosition(p));
    const s = box.getSize(new THREE.Vector3());
    return Math.max(0.1, s.x, s.y, s.z);
  }

  addStandIns() {
    this.size = this.robotSize();
    const radius = this.size * 0.025;
    const material = new THREE.MeshPhongMaterial({ color: STAND_IN, shininess: 20 });
    this.standIns = 0;
    for (const link of Object.values(this.robot.links)) {
      const drawn = link.children.some((c) => c.isURDFVisual && c.children.some((m) => m.isMesh));
      if (drawn) continue;
      const o = new THREE.Vector3();
      const ends = link.children.filter((c) => c.isURDFJoint).map((j) => j.position.clone()).filter((v) => v.length() > 1e-6);
      if (!ends.length) {
        // a leaf: towards its centre of mass when the URDF gives one
        const io = link.urdfNode?.querySelector?.(':scope > inertial > origin');
        const com = tuple(io?.getAttribute('xyz'));
        if (com && Math.hypot(...com) > 1e-6) ends.push(new THREE.Vector3(...com));
      }
      const hasMass = !!link.urdfNode?.querySelector?.(':scope > inertial');
      if (!ends.length) {
        if (!hasMass && link === this.robot) continue; // an empty world link
        const s = new THREE.Mesh(new THREE.SphereGeometry(radius * 1.4, 16, 12), material);
        s.userData.standIn = true;
        link.add(s);
        this.standIns++;
        continue;
      }
      for (const e of ends) {
        link.add(capsule(o, e, radius, material));
        this.standIns++;
      }
    }
  }

  addFrames() {
    this.frameObjects = [];
    this.labelItems = [];
    const axesSize = this.size * 0.12;
    const add = (obj, text, kind) => {
      const axes = new THREE.AxesHelper(axesSize);
      axes.visible = this.frames;
      obj.add(axes);
      this.frameObjects.push(axes);
      const label = document.createElement('span');
      label.className = `label3d ${kind}`;
      label.textContent = text; // names from the URDF: text, never HTML
      label.hidden = !this.frames;
      this.labels.append(label);
      this.labelItems.push({ obj, label, kind, name: text });
    };
    const real = (o) => this.realName.get(o.name) ?? o.name;
    for (const j of Object.values(this.robot.joints)) if (j.jointType !== 'fixed') add(j, real(j), 'joint');
    for (const l of Object.values(this.robot.links)) add(l, real(l), 'link');
  }

  setFrames(on) {
    this.frames = !!on;
    for (const a of this.frameObjects) a.visible = this.frames;
    for (const { label } of this.labelItems) label.hidden = !this.frames;
    this.requestRender();
  }

  /** The camera on the robot's reach (every pose fits, not only this one), seen from the front-right above. */
  fit() {
    const { center: c, radius: r } = reachSphere(this);
    // the narrower of the two fields of view (a phone's view is taller than wide), with a small margin
    const aspect = Math.max(1e-3, this.host.clientWidth / Math.max(1, this.host.clientHeight)) || 1;
    const half = THREE.MathUtils.degToRad(this.camera.fov / 2);
    const narrow = Math.min(half, Math.atan(Math.tan(half) * aspect));
    const d = (r / Math.sin(narrow)) * 1.04;
    this.camera.position.copy(c).add(new THREE.Vector3(0.55, 0.45, 0.7).normalize().multiplyScalar(d));
    this.camera.near = d / 100;
    this.camera.far = d * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(c);
    this.controls.update();
  }

  resize() {
    const w = Math.max(1, this.host.clientWidth);
    const h = Math.max(1, this.host.clientHeight);
    this.renderer.setSize(w, h, false);
    const changed = Math.abs(this.camera.aspect - w / h) > 1e-3;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    // the reach is framed for the view's shape: again when it changes (a phone turned, the layout settled)
    if (changed) this.fit();
    this.requestRender();
  }

  /** A floating base's pose ({position, quaternion x y z w} in the world), or null: the robot at the origin. */
  setBase(pose) {
    if (!this.robot) return;
    const [x, y, z] = pose?.position ?? [0, 0, 0];
    const [qx, qy, qz, qw] = pose?.quaternion ?? [0, 0, 0, 1];
    this.robot.position.set(x, y, z);
    this.robot.quaternion.set(qx, qy, qz, qw);
    this.requestRender();
  }

  /** Joint values by URDF joint name (mimic joints follow their joint, urdf-loader does that). */
  setJoints(values) {
    let changed = false;
    for (const [name, v] of Object.entries(values)) {
      const id = this.jointId.get(name);
      if (id && this.robot.joints[id]) changed = this.robot.setJointValue(id, v) || changed;
    }
    if (changed) this.requestRender();
  }

  requestRender() {
    if (this.pending || this.disposed) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      if (!this.disposed) this.render();
    });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.host.dataset.rendered = String((Number(this.host.dataset.rendered) || 0) + 1);
    if (!this.frames) return;
    const w = this.host.clientWidth;
    const h = this.host.clientHeight;
    const p = new THREE.Vector3();
    placeLabels(this.labelItems, (obj) => {
      obj.getWorldPosition(p).project(this.camera);
      return { x: ((p.x + 1) / 2) * w, y: ((1 - p.y) / 2) * h, off: p.z > 1 || Math.abs(p.x) > 1.05 || Math.abs(p.y) > 1.05 };
    }, this.selected, this.hovered);
  }

  /** The joint (URDF name) whose label always shows: the slider in use. */
  select(name) {
    if (this.selected === name) return;
    this.selected = name;
    if (this.frames) this.requestRender();
  }

  /** The pointer over the canvas: the nearest joint within 24 px gets its label. */
  hover(ev) {
    if (!this.frames) return;
    const rect = this.canvas.getBoundingClientRect();
    const x = ev.clientX - rect.left;
    const y = ev.clientY - rect.top;
    const p = new THREE.Vector3();
    let best = null;
    let bestD = 24;
    for (const it of this.labelItems) {
      if (it.kind !== 'joint') continue;
      it.obj.getWorldPosition(p).project(this.camera);
      const d = Math.hypot(((p.x + 1) / 2) * rect.width - x, ((1 - p.y) / 2) * rect.height - y);
      if (d < bestD) {
        bestD = d;
        best = it.name;
      }
    }
    if (best !== this.hovered) {
      this.hovered = best;
      this.requestRender();
    }
  }

  /** Test hooks: the distance between the two anchors of each loop-closing joint (0 when the loop is closed),
   * and the current pose's bounding box corners in normalized device coordinates (inside [-1, 1]: in view). */
  loopGaps() {
    this.root.updateMatrixWorld(true);
    return this.loops.map((l) => ({ name: l.name, gap: l.a.getWorldPosition(new THREE.Vector3()).distanceTo(l.b.getWorldPosition(new THREE.Vector3())) }));
  }

  poseCorners() {
    this.root.updateMatrixWorld(true);
    this.camera.updateMatrixWorld(true);
    const out = [];
    const p = new THREE.Vector3();
    this.robot.traverse((o) => {
      if (!o.isMesh || o.userData.ground) return;
      const pos = o.geometry.attributes.position;
      for (let k = 0; k < pos.count; k += Math.max(1, Math.floor(pos.count / 64))) {
        p.fromBufferAttribute(pos, k).applyMatrix4(o.matrixWorld).project(this.camera);
        out.push([p.x, p.y]);
      }
    });
    return out;
  }

  /** A point given in a link's frame (URDF link name, metres), in the scene: a test hook (the loops close). */
  linkPoint(linkName, xyz) {
    const id = [...this.realName].find(([i, n]) => n === linkName && this.robot.links[i])?.[0];
    const link = id && this.robot.links[id];
    if (!link) return null;
    link.updateMatrixWorld(true);
    const p = link.localToWorld(new THREE.Vector3(...xyz));
    return [p.x, p.y, p.z];
  }

  /** Render now, count the pixels that differ from the background and hash them all (a test hook: no
   * preserveDrawingBuffer). */
  sample() {
    this.render();
    const c = this.canvas;
    const k = document.createElement('canvas');
    k.width = c.width;
    k.height = c.height;
    const g = k.getContext('2d');
    g.drawImage(c, 0, 0);
    const px = g.getImageData(0, 0, k.width, k.height).data;
    const bg = this.scene.background;
    const b = [bg.r * 255, bg.g * 255, bg.b * 255];
    let diff = 0;
    let hash = 0x811c9dc5; // FNV-1a of the pixels: tells a changed picture from the same one
    for (let i = 0; i < px.length; i += 4) {
      if (Math.abs(px[i] - b[0]) + Math.abs(px[i + 1] - b[1]) + Math.abs(px[i + 2] - b[2]) > 30) diff++;
      hash = Math.imul(hash ^ (px[i] | (px[i + 1] << 8) | (px[i + 2] << 16)), 16777619) >>> 0;
    }
    return { diff, hash, total: px.length / 4, width: k.width, height: k.height };
  }

  dispose() {
    this.disposed = true;
    this.scheme?.removeEventListener?.('change', this.onScheme);
    this.resizeObserver.disconnect();
    this.controls.dispose();
    this.scene.traverse((o) => {
      o.geometry?.dispose?.();
    });
    this.renderer.dispose();
    this.renderer.forceContextLoss?.();
    this.canvas.remove();
    this.labels.remove();
  }
}
