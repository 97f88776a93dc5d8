// fwdkin view: the page. The server (the fwdkin library) computes every
// pose; this file only draws them. Names from model files are set with
// textContent, never as HTML.
import * as THREE from './three.bundle.js';

const $ = (id) => document.getElementById(id);
const el = (tag, text) => {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  return e;
};

const state = {
  model: null,
  q: [],
  deg: false,
  frame: 0,
  relative: -1, // -1: world
  triads: new Set(),
  pose: null,
  size: 1,
  floor: 0,
  pending: 0,
  requestId: 0,
};

// ---------------------------------------------------------------------------
// Data from the server

async function getJson(url) {
  const r = await fetch(url);
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || `${url}: HTTP ${r.status}`);
  return body;
}

// Warnings: the first few in view, the rest folded (a robot may miss dozens of meshes).
function addWarning(text) {
  const list = $('warnings');
  const shown = list.querySelectorAll(':scope > li').length;
  if (shown < 3) {
    list.appendChild(el('li', text));
    return;
  }
  let more = $('more-warnings');
  if (!more) {
    more = el('details');
    more.id = 'more-warnings';
    more.appendChild(el('summary'));
    more.appendChild(el('ul'));
    const item = el('li');
    item.className = 'more';
    item.appendChild(more);
    list.appendChild(item);
  }
  more.querySelector('ul').appendChild(el('li', text));
  const n = more.querySelectorAll('ul > li').length;
  more.querySelector('summary').textContent = `${n} more warning${n > 1 ? 's' : ''}`;
}

function readUrl(model) {
  const p = new URLSearchParams(location.search);
  const q = new Array(model.variables.length).fill(0);
  if (p.get('q')) {
    p.get('q').split(',').forEach((t, i) => {
      const v = Number(t);
      if (i < q.length && Number.isFinite(v)) q[i] = v;
    });
  }
  state.q = q;
  state.deg = p.get('deg') === '1';
  const find = (name) => model.frames.findIndex((f) => f.name === name);
  const ee = model.end_effectors.length ? model.end_effectors[0] : model.frames.length - 1;
  state.frame = p.has('frame') && find(p.get('frame')) >= 0 ? find(p.get('frame')) : Math.max(ee, 0);
  state.relative = p.has('relative_to') ? find(p.get('relative_to')) : -1;
}

function writeUrl() {
  const p = new URLSearchParams();
  if (state.q.some((v) => v !== 0)) p.set('q', state.q.map(String).join(','));
  if (state.deg) p.set('deg', '1');
  const frames = state.model.frames;
  if (frames[state.frame]) p.set('frame', frames[state.frame].name);
  if (state.relative >= 0) p.set('relative_to', frames[state.relative].name);
  const search = p.toString();
  history.replaceState(null, '', search ? `?${search}` : location.pathname);
}

// ---------------------------------------------------------------------------
// Controls

const isAngle = (i) => state.model.variables[i].angular;
const toUser = (i, v) => (state.deg && isAngle(i) ? (v * 180) / Math.PI : v);
const toSi = (i, v) => (state.deg && isAngle(i) ? (v * Math.PI) / 180 : v);
const round = (v) => Number(v.toPrecision(12));

function buildSliders() {
  const box = $('sliders');
  box.replaceChildren();
  const vars = state.model.variables;
  $('no-joints').hidden = vars.length > 0;
  vars.forEach((v, i) => {
    const row = el('div');
    row.className = 'slider';
    const [lo, hi] = v.slider;
    const unit = v.angular ? (state.deg ? '°' : 'rad') : 'm';
    const short = (x) => Number(toUser(i, x).toFixed(4));
    const label = el('label', `${v.name} [${short(lo)}, ${short(hi)}] ${unit}`);
    label.htmlFor = `q${i}`;
    const range = el('input');
    Object.assign(range, { type: 'range', id: `q${i}` });
    const num = el('input');
    num.type = 'number';
    num.setAttribute('aria-label', `${v.name} value`);
    for (const input of [range, num]) {
      input.min = String(toUser(i, lo));
      input.max = String(toUser(i, hi));
      input.step = String((toUser(i, hi) - toUser(i, lo)) / 1000);
      input.value = String(round(toUser(i, state.q[i])));
      input.dataset.index = String(i);
    }
    num.step = 'any';
    range.addEventListener('input', () => {
      state.q[i] = toSi(i, Number(range.value));
      num.value = String(round(toUser(i, state.q[i])));
      update();
    });
    num.addEventListener('change', () => {
      const v2 = Number(num.value);
      if (!Number.isFinite(v2)) return;
      state.q[i] = toSi(i, v2);
      range.value = String(toUser(i, state.q[i]));
      update();
    });
    row.append(label, range, num);
    box.appendChild(row);
  });
}

function buildFrameControls() {
  const frames = state.model.frames;
  const sel = $('frame');
  const rel = $('relative');
  const list = $('frames');
  sel.replaceChildren();
  rel.replaceChildren();
  const world = el('option', 'world');
  world.value = '-1';
  rel.appendChild(world);
  frames.forEach((f, i) => {
    const o = el('option', f.name);
    o.value = String(i);
    sel.appendChild(o);
    rel.appendChild(o.cloneNode(true));
  });
  sel.value = String(state.frame);
  rel.value = String(state.relative);
  sel.addEventListener('change', () => {
    state.frame = Number(sel.value);
    // The frame read out is drawn.
    state.triads.add(state.frame);
    const box = list.querySelector(`input[data-frame="${state.frame}"]`);
    if (box) box.checked = true;
    syncTriads();
    update();
  });
  rel.addEventListener('change', () => {
    state.relative = Number(rel.value);
    update();
  });

  list.replaceChildren();
  frames.forEach((f, i) => {
    const label = el('label');
    const box = el('input');
    box.type = 'checkbox';
    box.checked = state.triads.has(i);
    box.dataset.frame = String(i);
    box.addEventListener('change', () => {
      if (box.checked) state.triads.add(i);
      else state.triads.delete(i);
      syncTriads();
    });
    label.append(box, document.createTextNode(` ${f.name}`));
    list.appendChild(label);
  });
  $('all-triads').checked = state.triads.size === frames.length;
  $('all-triads').addEventListener('change', (e) => {
    state.triads = e.target.checked ? new Set(frames.map((_, i) => i)) : new Set();
    list.querySelectorAll('input').forEach((b) => (b.checked = e.target.checked));
    syncTriads();
  });
  $('names').addEventListener('change', () => scene.draw());
}

function numberCell(tag, v, display) {
  const c = el(tag, display === undefined ? v.toFixed(6) : display);
  c.dataset.value = String(v);
  return c;
}

function table(caption, headers, rows) {
  const t = el('table');
  t.appendChild(el('caption', caption));
  if (headers) {
    const tr = el('tr');
    headers.forEach((h) => tr.appendChild(el('th', h)));
    t.appendChild(tr);
  }
  rows.forEach((r) => {
    const tr = el('tr');
    r.forEach((c) => tr.appendChild(c));
    t.appendChild(tr);
  });
  return t;
}

function showReadout(r) {
  const box = $('readout');
  box.replaceChildren();
  if (!r) return;
  const title = `${r.relative_to}_T_${r.frame}`;
  const m = table(`${title} (4×4)`, null, r.matrix.map((row) => row.map((v) => numberCell('td', v))));
  m.id = 'readout-matrix';
  const pq = el('div');
  pq.append(
    table('position (m)', ['x', 'y', 'z'], [r.p.map((v) => numberCell('td', v))]),
    table('quaternion', ['w', 'x', 'y', 'z'], [r.quat.map((v) => numberCell('td', v))]),
  );
  pq.id = 'readout-quat';
  const deg = state.deg;
  const angle = (v) => numberCell('td', v, (deg ? (v * 180) / Math.PI : v).toFixed(deg ? 4 : 6));
  const rpy = table(
    `RPY, R = Rz(yaw) Ry(pitch) Rx(roll) (${deg ? 'degrees' : 'rad'})${r.rpy_singular ? ' — pitch = ±90°: not unique' : ''}`,
    ['roll', 'pitch', 'yaw'],
    [r.rpy.map(angle)],
  );
  rpy.id = 'readout-rpy';
  box.append(m, pq, rpy);
}

// ---------------------------------------------------------------------------
// Updating: one request at a time, the newest q wins.

let inFlight = false;
let again = false;

async function update() {
  if (inFlight) {
    again = true;
    return;
  }
  inFlight = true;
  document.body.dataset.busy = '1';
  try {
    do {
      again = false;
      const frames = state.model.frames;
      const p = new URLSearchParams({ q: state.q.map(String).join(',') });
      if (frames[state.frame]) p.set('frame', frames[state.frame].name);
      if (state.relative >= 0) p.set('relative_to', frames[state.relative].name);
      const pose = await getJson(`api/pose?${p}`);
      state.pose = pose;
      state.requestId += 1;
      showReadout(pose.readout);
      scene.apply(pose);
      writeUrl();
    } while (again);
  } catch (e) {
    addWarning(String(e.message || e));
  } finally {
    inFlight = false;
    document.body.dataset.busy = '0';
    document.body.dataset.updates = String(state.requestId);
  }
}

// ---------------------------------------------------------------------------
// The 3-D scene

function rowMajor(m16) {
  const m = new THREE.Matrix4();
  m.set(...m16);
  return m;
}

function colour(rgba, fallback = [0.7, 0.7, 0.72, 1]) {
  const [r, g, b, a] = rgba || fallback;
  return new THREE.MeshStandardMaterial({
    color: new THREE.Color(r, g, b),
    opacity: a,
    transparent: a < 1,
    metalness: 0.1,
    roughness: 0.6,
  });
}

function cylinderBetween(mesh, a, b, radius) {
  const d = new THREE.Vector3().subVectors(b, a);
  const len = d.length();
  mesh.visible = len > 1e-9;
  if (!mesh.visible) return;
  mesh.position.copy(a).addScaledVector(d, 0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
  mesh.scale.set(radius, len, radius);
}

class Scene3d {
  constructor(canvas) {
    THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.controls = new THREE.OrbitControls(this.camera, canvas);
    this.controls.addEventListener('change', () => this.draw());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, 1.5, 4);
    this.scene.add(sun);
    this.robot = new THREE.Group();
    this.scene.add(this.robot);
    this.links = [];
    this.triads = [];
    this.skeleton = new THREE.Group();
    this.axes = new THREE.Group();
    this.scene.add(this.skeleton, this.axes);
    this.unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 16);
    this.labels = [];
    this.workspace = null;
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
  }

  build(model) {
    const size = state.size;
    // A grid in metres: 0.1 m cells for small robots, 1 m beyond 3 m.
    const step = size > 3 ? 1 : 0.1;
    const cells = Math.max(10, Math.ceil((size * 3) / step / 2) * 2);
    const grid = new THREE.GridHelper(cells * step, cells, 0xb0b0b0, 0xd6d6d6);
    grid.rotation.x = Math.PI / 2;
    // On the ground: under the lowest frame at q = 0 (a humanoid's soles), else at z = 0.
    grid.position.z = Math.min(0, state.floor);
    this.scene.add(grid);
    $('grid-step').textContent = `${step} m cells`;

    const loaders = {
      stl: new THREE.STLLoader(),
      obj: new THREE.OBJLoader(),
      dae: new THREE.ColladaLoader(),
    };
    model.links.forEach((link) => {
      const g = new THREE.Group();
      g.matrixAutoUpdate = false;
      g.name = link.name;
      link.visuals.forEach((v) => g.add(this.visual(model, v, loaders)));
      this.robot.add(g);
      this.links.push(g);
    });
    // Skeleton models (no visuals) show the skeleton and joint axes by default.
    $('skeleton').checked = !model.has_visuals;
    $('skeleton').addEventListener('change', () => {
      this.skeleton.visible = this.axes.visible = $('skeleton').checked;
      this.draw();
    });
    this.skeleton.visible = this.axes.visible = !model.has_visuals;
    const jointMaterial = colour([0.55, 0.6, 0.68, 1]);
    this.segments = [];
    const segmentCount = model.joints.length * 2 + model.frames.length;
    for (let i = 0; i < segmentCount; i++) {
      const m = new THREE.Mesh(this.unitCylinder, jointMaterial);
      this.skeleton.add(m);
      this.segments.push(m);
    }
    this.jointAxes = model.joints.map((j) => {
      if (j.type === 'prismatic') {
        const rail = new THREE.Mesh(this.unitCylinder, colour([0.95, 0.55, 0.1, 1]));
        this.axes.add(rail);
        return { kind: 'rail', obj: rail };
      }
      if (j.type === 'fixed' || j.type === 'floating') return null;
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0xd08000);
      this.axes.add(arrow);
      return { kind: 'arrow', obj: arrow };
    });
    const many = model.frames.length > 30;
    const length = size * (many ? 0.04 : 0.08);
    model.frames.forEach((f) => {
      const t = this.triad(length);
      t.matrixAutoUpdate = false;
      this.scene.add(t);
      this.triads.push(t);
      const label = el('div', f.name);
      $('labels-layer').appendChild(label);
      this.labels.push(label);
    });
    syncTriads();
  }

  triad(length) {
    const g = new THREE.Group();
    const r = length * 0.04;
    [
      [0xe53935, new THREE.Vector3(1, 0, 0)],
      [0x43a047, new THREE.Vector3(0, 1, 0)],
      [0x1e88e5, new THREE.Vector3(0, 0, 1)],
    ].forEach(([c, dir]) => {
      const m = new THREE.Mesh(this.unitCylinder, new THREE.MeshBasicMaterial({ color: c }));
      cylinderBetween(m, new THREE.Vector3(), dir.clone().multiplyScalar(length), r);
      g.add(m);
    });
    return g;
  }

  visual(model, v, loaders) {
    const s = v.shape;
    const holder = new THREE.Group();
    holder.matrixAutoUpdate = false;
    holder.matrix.copy(rowMajor(v.origin));
    const material = colour(v.rgba);
    if (s.type === 'box') {
      holder.add(new THREE.Mesh(new THREE.BoxGeometry(...s.size), material));
    } else if (s.type === 'sphere') {
      holder.add(new THREE.Mesh(new THREE.SphereGeometry(s.radius, 32, 16), material));
    } else if (s.type === 'cylinder') {
      const geom = new THREE.CylinderGeometry(s.radius, s.radius, s.length, 32);
      geom.rotateX(Math.PI / 2); // three's cylinders run along y, URDF's along z
      holder.add(new THREE.Mesh(geom, material));
    } else if (s.type === 'mesh') {
      this.mesh(model, s, v.rgba, holder, loaders);
    }
    return holder;
  }

  placeholder(holder) {
    const a = state.size * 0.03;
    const m = new THREE.Mesh(
      new THREE.BoxGeometry(a, a, a),
      new THREE.MeshBasicMaterial({ color: 0xff00ff, wireframe: true }),
    );
    m.name = 'placeholder';
    holder.add(m);
  }

  mesh(model, s, rgba, holder, loaders) {
    const info = s.mesh === null ? null : model.meshes[s.mesh];
    if (!info || !info.file) {
      this.placeholder(holder);
      return;
    }
    const url = `mesh/${s.mesh}/${encodeURIComponent(info.file)}`;
    const scaled = new THREE.Group();
    scaled.scale.set(...s.scale);
    holder.add(scaled);
    const override = rgba ? colour(rgba) : null;
    const paint = (obj, fallback) => {
      obj.traverse((o) => {
        if (!o.isMesh) return;
        o.material = override || fallback(o.material);
        // Files without normals would draw black: flat normals per face.
        if (!o.geometry.attributes.normal) {
          if (o.geometry.index) o.geometry = o.geometry.toNonIndexed();
          o.geometry.computeVertexNormals();
        }
      });
    };
    state.pending += 1;
    document.body.dataset.meshesPending = String(state.pending);
    const done = () => {
      state.pending -= 1;
      document.body.dataset.meshesPending = String(state.pending);
      this.draw();
    };
    const failed = (e) => {
      addWarning(`mesh ${info.url}: cannot be read (${(e && e.message) || 'parse error'}); placeholder shown`);
      this.placeholder(holder);
      done();
    };
    const loader = loaders[info.format];
    try {
      loader.load(
        url,
        (result) => {
          try {
            if (info.format === 'stl') {
              result.computeVertexNormals();
              scaled.add(new THREE.Mesh(result, override || colour(null)));
            } else if (info.format === 'obj') {
              paint(result, () => colour(null));
              scaled.add(result);
            } else {
              // COLLADA: ROS uses the vertex data in the link frame as is;
              // three's loader would turn Z_UP files to y-up.
              result.scene.rotation.set(0, 0, 0);
              paint(result.scene, (m) => m);
              scaled.add(result.scene);
            }
            done();
          } catch (e) {
            failed(e);
          }
        },
        undefined,
        failed,
      );
    } catch (e) {
      failed(e);
    }
  }

  apply(pose) {
    pose.links.forEach((m, i) => this.links[i].matrix.copy(rowMajor(m)));
    pose.frames.forEach((m, i) => this.triads[i].matrix.copy(rowMajor(m)));
    const model = state.model;
    const linkOrigin = (i) => new THREE.Vector3(pose.links[i][3], pose.links[i][7], pose.links[i][11]);
    const radius = state.size * 0.012;
    let k = 0;
    model.joints.forEach((j, i) => {
      const o = new THREE.Vector3(...pose.joints[i].origin);
      cylinderBetween(this.segments[k++], linkOrigin(j.parent_link), o, radius);
      cylinderBetween(this.segments[k++], o, linkOrigin(j.child_link), radius);
      const axis = this.jointAxes[i];
      const dir = pose.joints[i].axis;
      if (axis && dir) {
        const d = new THREE.Vector3(...dir);
        const len = state.size * (model.joints.length > 20 ? 0.05 : 0.12);
        if (axis.kind === 'arrow') {
          axis.obj.position.copy(o);
          axis.obj.setDirection(d);
          axis.obj.setLength(len, len * 0.3, len * 0.15);
        } else {
          const a = o.clone().addScaledVector(d, -len);
          cylinderBetween(axis.obj, a, o.clone().addScaledVector(d, len), radius * 0.6);
        }
      }
    });
    model.frames.forEach((f, i) => {
      const p = new THREE.Vector3(pose.frames[i][3], pose.frames[i][7], pose.frames[i][11]);
      cylinderBetween(this.segments[k++], linkOrigin(f.link), p, radius);
    });
    this.draw();
  }

  fit() {
    // The box of what is drawn: Box3.setFromObject would count hidden parts too.
    this.scene.updateMatrixWorld();
    const box = new THREE.Box3();
    for (const group of [this.robot, this.skeleton, this.axes]) {
      group.traverseVisible((o) => {
        if (!o.geometry || o.name === 'placeholder') return;
        if (!o.geometry.boundingBox) o.geometry.computeBoundingBox();
        box.union(o.geometry.boundingBox.clone().applyMatrix4(o.matrixWorld));
      });
    }
    if (state.pose) {
      state.pose.frames.forEach((m) => box.expandByPoint(new THREE.Vector3(m[3], m[7], m[11])));
    }
    if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const r = Math.max(sphere.radius, 0.05);
    const dist = r / Math.sin((this.camera.fov * Math.PI) / 360);
    const dir = new THREE.Vector3(1.1, 1.0, 0.65).normalize();
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(dir, dist * 1.15);
    this.camera.near = dist / 100;
    this.camera.far = dist * 100;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.draw();
  }

  showWorkspace(points) {
    if (this.workspace) {
      this.scene.remove(this.workspace);
      this.workspace.geometry.dispose();
      this.workspace = null;
    }
    if (points) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
      const m = new THREE.PointsMaterial({ color: 0x7b1fa2, size: state.size * 0.006, transparent: true, opacity: 0.5 });
      this.workspace = new THREE.Points(g, m);
      this.scene.add(this.workspace);
    }
    this.draw();
  }

  resize() {
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (!w || !h) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.draw();
  }

  draw() {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      this.renderer.render(this.scene, this.camera);
      this.placeLabels();
      document.body.dataset.drawn = String(state.requestId);
    });
  }

  placeLabels() {
    const show = $('names').checked;
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    // Frames at one point (link6 and tool) share one label: "link6, tool".
    const at = new Map();
    this.triads.forEach((t, i) => {
      const label = this.labels[i];
      label.textContent = state.model.frames[i].name;
      // The selected frame keeps its name even with names off.
      if (!(show || i === state.frame) || !t.visible || !state.pose) {
        label.style.display = 'none';
        return;
      }
      const m = state.pose.frames[i];
      const p = new THREE.Vector3(m[3], m[7], m[11]).project(this.camera);
      if (p.z > 1) {
        label.style.display = 'none';
        return;
      }
      const x = ((p.x + 1) / 2) * w;
      const y = ((1 - p.y) / 2) * h;
      const key = `${Math.round(x / 4)},${Math.round(y / 4)}`;
      const first = at.get(key);
      if (first) {
        first.textContent += `, ${state.model.frames[i].name}`;
        label.style.display = 'none';
        return;
      }
      at.set(key, label);
      label.style.display = '';
      label.style.left = `${x}px`;
      label.style.top = `${y}px`;
    });
  }
}

// ---------------------------------------------------------------------------
// Without WebGL: a 2-D side view (x–z) of joints and frames.

class Scene2d {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    const note = $('fallback');
    note.hidden = false;
    note.textContent =
      'WebGL is not available in this browser, so this is the 2-D fallback: a side view (x–z plane) ' +
      'of the joint origins and frames, without meshes. Sliders and pose readouts work as usual.';
    document.body.dataset.renderer = '2d';
    new ResizeObserver(() => this.draw()).observe(canvas.parentElement);
  }
  build() {
    // The 2-D view always draws the skeleton.
    $('skeleton').checked = true;
    $('skeleton').disabled = true;
  }
  fit() {
    this.draw();
  }
  showWorkspace(points) {
    this.points = points;
    this.draw();
  }
  apply() {
    this.draw();
  }
  draw() {
    const c = this.canvas;
    c.width = c.clientWidth;
    c.height = c.clientHeight;
    const ctx = this.ctx;
    ctx.fillStyle = '#f4f5f7';
    ctx.fillRect(0, 0, c.width, c.height);
    const pose = state.pose;
    document.body.dataset.drawn = String(state.requestId);
    if (!pose) return;
    const pts = pose.frames.map((m) => [m[3], m[11]]).concat(pose.joints.map((j) => [j.origin[0], j.origin[2]]));
    const xs = pts.map((p) => p[0]);
    const zs = pts.map((p) => p[1]);
    const span = Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...zs) - Math.min(...zs), 0.1) * 1.3;
    const scale = Math.min(c.width, c.height) / span;
    const cx = (Math.max(...xs) + Math.min(...xs)) / 2;
    const cz = (Math.max(...zs) + Math.min(...zs)) / 2;
    const sx = (x) => c.width / 2 + (x - cx) * scale;
    const sz = (z) => c.height / 2 - (z - cz) * scale;
    ctx.strokeStyle = '#8a96a8';
    ctx.lineWidth = 3;
    const link = (i) => [pose.links[i][3], pose.links[i][11]];
    state.model.joints.forEach((j, i) => {
      const o = [pose.joints[i].origin[0], pose.joints[i].origin[2]];
      ctx.beginPath();
      ctx.moveTo(sx(link(j.parent_link)[0]), sz(link(j.parent_link)[1]));
      ctx.lineTo(sx(o[0]), sz(o[1]));
      ctx.lineTo(sx(link(j.child_link)[0]), sz(link(j.child_link)[1]));
      ctx.stroke();
    });
    ctx.fillStyle = '#222';
    ctx.font = '11px sans-serif';
    // Frames at one point share one label, as in 3-D.
    const labels = new Map();
    pose.frames.forEach((m, i) => {
      ctx.beginPath();
      ctx.arc(sx(m[3]), sz(m[11]), 3, 0, 2 * Math.PI);
      ctx.fill();
      if (!state.triads.has(i) || !($('names').checked || i === state.frame)) return;
      const key = `${Math.round(sx(m[3]) / 4)},${Math.round(sz(m[11]) / 4)}`;
      const names = labels.get(key) || { x: sx(m[3]), y: sz(m[11]), names: [] };
      names.names.push(state.model.frames[i].name);
      labels.set(key, names);
    });
    labels.forEach((l) => ctx.fillText(l.names.join(', '), l.x + 5, l.y - 5));
    if (this.points) {
      ctx.fillStyle = 'rgba(123,31,162,0.3)';
      for (let i = 0; i < this.points.length; i += 3) ctx.fillRect(sx(this.points[i]), sz(this.points[i + 2]), 1, 1);
    }
  }
}

function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(c.getContext('webgl2') || c.getContext('webgl'));
  } catch {
    return false;
  }
}

let scene = null;

function syncTriads() {
  if (scene && scene.triads) scene.triads.forEach((t, i) => (t.visible = state.triads.has(i)));
  $('all-triads').checked = state.triads.size === state.model.frames.length;
  if (scene) scene.draw();
}

// A robot's size from its frames at q = 0: sizes triads, the grid, the skeleton.
function robotSize(pose) {
  const box = new THREE.Box3();
  pose.frames.forEach((m) => box.expandByPoint(new THREE.Vector3(m[3], m[7], m[11])));
  pose.joints.forEach((j) => box.expandByPoint(new THREE.Vector3(...j.origin)));
  state.floor = box.isEmpty() ? 0 : box.min.z;
  const d = box.isEmpty() ? 1 : box.getSize(new THREE.Vector3()).length();
  return Math.min(Math.max(d, 0.2), 50);
}

async function main() {
  const model = await getJson('api/model');
  state.model = model;
  document.title = `${model.title} — fwdkin view`;
  $('title').textContent = model.title;
  model.meshes.forEach((m) => m.warning && addWarning(m.warning));
  readUrl(model);
  $('deg').checked = state.deg;
  // Triads: every frame on a small robot; the end effectors on a big tree.
  const all = model.frames.map((_, i) => i);
  const big = model.frames.length > 30;
  state.triads = new Set(big ? [0, ...model.end_effectors, state.frame] : all);
  // On a big tree names would pile up: only the selected frame's, until asked.
  $('names').checked = !big;
  state.size = robotSize(await getJson('api/pose'));

  const canvas = $('canvas');
  if (webglAvailable()) {
    scene = new Scene3d(canvas);
    document.body.dataset.renderer = 'webgl';
  } else {
    scene = new Scene2d(canvas);
  }
  buildSliders();
  buildFrameControls();
  scene.build(model);
  $('deg').addEventListener('change', () => {
    state.deg = $('deg').checked;
    buildSliders();
    update();
  });
  $('reset').addEventListener('click', () => {
    state.q = state.q.map(() => 0);
    buildSliders();
    update();
  });
  $('fit').addEventListener('click', () => scene.fit());
  $('workspace').addEventListener('click', async () => {
    const button = $('workspace');
    const status = $('ws-status');
    if (button.dataset.shown === '1') {
      scene.showWorkspace(null);
      button.dataset.shown = '0';
      button.textContent = 'Show workspace';
      status.textContent = '';
      return;
    }
    const frame = model.frames[state.frame].name;
    status.textContent = 'sampling…';
    try {
      const ws = await getJson(`api/workspace?${new URLSearchParams({ frame, samples: '20000' })}`);
      scene.showWorkspace(ws.points);
      button.dataset.shown = '1';
      button.textContent = 'Hide workspace';
      status.textContent = `${ws.samples} samples of ${ws.frame}, max reach ${ws.max_reach.toFixed(3)} m`;
    } catch (e) {
      status.textContent = String(e.message || e);
    }
  });
  await update();
  scene.fit();
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  addWarning(`cannot show the model: ${e.message || e}`);
  document.body.dataset.ready = 'error';
});
