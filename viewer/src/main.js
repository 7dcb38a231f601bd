// The spdeshape viewer: one HTML file with the mesh and its fields embedded (spdeshape view).
// Field selector, colour map and range, landmarks, a movable cutting plane for tet meshes
// (the section is recomputed from the tets, the field interpolated linearly on it), and
// picking (click a vertex: its index and every field's value). URL hash:
// #field=NAME&colormap=MAP&cut=x|y|z&at=0..1000 (the plane across the bounding box).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

// The colour maps (sRGB anchors, 0..255) and the grey of missing values come with the page,
// from crates/render/src/colormap.rs and raster.rs: one copy, the renderer's.
let ANCHORS = {};
let NO_VALUE = 0.78;

function colour(map, t, out, o) {
  const a = ANCHORS[map];
  if (!(t >= 0)) t = 0;
  if (t > 1) t = 1;
  const x = t * (a.length - 1);
  const i = Math.min(Math.floor(x), a.length - 2);
  const f = x - i;
  // the anchors are sRGB; three.js lights and blends in linear RGB
  for (let k = 0; k < 3; k++) out[o + k] = linear(a[i][k] * (1 - f) + a[i + 1][k] * f);
}

function linear(c) {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}

function decode(s, Type) {
  const bin = atob(s);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

const $ = (id) => document.getElementById(id);
const status = (s) => {
  $('status').textContent = s;
  document.body.dataset.status = s.startsWith('error') ? 'error' : s;
};

function main() {
  const data = JSON.parse($('spdeshape-data').textContent);
  ANCHORS = Object.fromEntries(
    Object.entries(data.colormaps).map(([k, v]) => [k, v.map((c) => c.map((x) => x / 255))]),
  );
  NO_VALUE = data.no_value;
  const pos = decode(data.vertices, Float32Array);
  const tris = decode(data.triangles, Uint32Array);
  const tets = data.tets ? decode(data.tets, Uint32Array) : null;
  const n = pos.length / 3;
  const fields = data.fields.map((f) => ({ ...f, values: decode(f.values, Float32Array) }));
  const landmarks = data.landmarks || [];

  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(0xffffff);
  renderer.localClippingEnabled = true;
  $('canvas').appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.add(new THREE.AmbientLight(0xffffff, 1.1));
  const geom = new THREE.BufferGeometry();
  geom.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geom.setIndex(new THREE.BufferAttribute(tris, 1));
  geom.computeVertexNormals();
  geom.computeBoundingSphere();
  geom.computeBoundingBox();
  const colours = new Float32Array(3 * n);
  geom.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  const plane = new THREE.Plane(new THREE.Vector3(-1, 0, 0), 0);
  const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
  const surface = new THREE.Mesh(geom, material);
  scene.add(surface);
  const sectionGeom = new THREE.BufferGeometry();
  const section = new THREE.Mesh(sectionGeom, new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide }));
  section.visible = false;
  scene.add(section);

  const bs = geom.boundingSphere;
  const camera = new THREE.PerspectiveCamera(30, window.innerWidth / window.innerHeight, bs.radius / 100, bs.radius * 100);
  const side = bs.center.x < 0 ? -1 : 1; // lateral view of a hemisphere, as `render`
  camera.position.set(bs.center.x + side * bs.radius * 3.9, bs.center.y, bs.center.z);
  camera.up.set(0, 0, 1);
  camera.lookAt(bs.center);
  const light = new THREE.DirectionalLight(0xffffff, 2.0);
  camera.add(light);
  scene.add(camera);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(bs.center);
  controls.update();

  // landmarks: spheres coloured by order, red first, yellow last
  const lmGroup = new THREE.Group();
  const sph = new THREE.SphereGeometry(bs.radius * 0.024, 16, 12);
  landmarks.forEach((v, i) => {
    const t = landmarks.length > 1 ? i / (landmarks.length - 1) : 0;
    const c = new THREE.Color().setRGB(0.86, 0.08 + 0.8 * t, 0.08, THREE.SRGBColorSpace);
    const m = new THREE.Mesh(sph, new THREE.MeshLambertMaterial({ color: c }));
    m.position.set(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
    lmGroup.add(m);
  });
  scene.add(lmGroup);

  const state = { field: fields.length ? 0 : -1, map: 'viridis', lo: 0, hi: 1 };
  const fieldSel = $('field');
  fields.forEach((f, i) => fieldSel.add(new Option(f.name, String(i))));
  if (!fields.length) fieldSel.add(new Option('(no field)', '-1'));
  const mapSel = $('colormap');
  Object.keys(ANCHORS).forEach((m) => mapSel.add(new Option(m, m)));

  function value(i) {
    return state.field < 0 ? NaN : fields[state.field].values[i];
  }
  function paint(buf, vals) {
    const span = state.hi - state.lo || 1;
    for (let i = 0; i < vals.length; i++) {
      const v = vals[i];
      if (Number.isFinite(v)) colour(state.map, (v - state.lo) / span, buf, 3 * i);
      else buf[3 * i] = buf[3 * i + 1] = buf[3 * i + 2] = linear(NO_VALUE);
    }
  }
  let sectionValues = new Float32Array(0);
  function recolour() {
    const vals = state.field < 0 ? new Float32Array(n).fill(NaN) : fields[state.field].values;
    paint(colours, vals);
    geom.attributes.color.needsUpdate = true;
    if (section.visible) {
      paint(sectionGeom.attributes.color.array, sectionValues);
      sectionGeom.attributes.color.needsUpdate = true;
    }
    const bar = $('bar');
    const ctx = bar.getContext('2d');
    for (let x = 0; x < bar.width; x++) {
      const c = [0, 0, 0];
      colour(state.map, x / (bar.width - 1), c, 0);
      const srgb = c.map((q) => (q <= 0.0031308 ? 12.92 * q : 1.055 * Math.pow(q, 1 / 2.4) - 0.055));
      ctx.fillStyle = `rgb(${srgb.map((q) => Math.round(q * 255)).join(',')})`;
      ctx.fillRect(x, 0, 1, bar.height);
    }
    $('lo').value = String(+state.lo.toPrecision(5));
    $('hi').value = String(+state.hi.toPrecision(5));
  }
  function selectField(i, resetRange = true) {
    state.field = i;
    fieldSel.value = String(i);
    if (resetRange && i >= 0) {
      state.lo = fields[i].min;
      state.hi = fields[i].max > fields[i].min ? fields[i].max : fields[i].min + 1;
    }
    recolour();
  }

  // the cutting plane (tet meshes): keep x <= c (or y, z), close the cut by the section
  const box = geom.boundingBox;
  function cut() {
    if (!tets || !$('cut').checked) {
      material.clippingPlanes = [];
      material.needsUpdate = true;
      section.visible = false;
      return;
    }
    const k = { x: 0, y: 1, z: 2 }[$('axis').value];
    const lo = box.min.getComponent(k);
    const hi = box.max.getComponent(k);
    const c = lo + (hi - lo) * (+$('at').value / 1000);
    const normal = [0, 0, 0];
    normal[k] = 1;
    plane.normal.set(-normal[0], -normal[1], -normal[2]);
    plane.constant = c;
    material.clippingPlanes = [plane];
    material.needsUpdate = true;
    const out = [];
    const field = state.field < 0 ? null : fields[state.field].values;
    const allV = fields.map(() => []);
    const d = new Float64Array(4);
    const E = [[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]];
    for (let t = 0; t < tets.length; t += 4) {
      let below = 0;
      for (let j = 0; j < 4; j++) {
        d[j] = pos[3 * tets[t + j] + k] - c;
        if (d[j] < 0) below++;
      }
      if (below === 0 || below === 4) continue;
      const pts = [];
      for (const [a, b] of E) {
        if (d[a] < 0 !== d[b] < 0) {
          const s = d[a] / (d[a] - d[b]);
          const ia = tets[t + a];
          const ib = tets[t + b];
          const p = [0, 1, 2].map((q) => pos[3 * ia + q] + s * (pos[3 * ib + q] - pos[3 * ia + q]));
          const vals = fields.map((f) => f.values[ia] + s * (f.values[ib] - f.values[ia]));
          pts.push({ p, vals });
        }
      }
      if (pts.length === 4) {
        const cx = [0, 1, 2].map((q) => (pts[0].p[q] + pts[1].p[q] + pts[2].p[q] + pts[3].p[q]) / 4);
        const u = (k + 1) % 3;
        const w = (k + 2) % 3;
        pts.sort((A, B) => Math.atan2(A.p[w] - cx[w], A.p[u] - cx[u]) - Math.atan2(B.p[w] - cx[w], B.p[u] - cx[u]));
      }
      const tri = pts.length === 4 ? [0, 1, 2, 0, 2, 3] : [0, 1, 2];
      for (const j of tri) {
        out.push(...pts[j].p);
        pts[j].vals.forEach((v, fi) => allV[fi].push(v));
      }
    }
    const arr = new Float32Array(out);
    sectionGeom.setAttribute('position', new THREE.BufferAttribute(arr, 3));
    sectionGeom.setAttribute('color', new THREE.BufferAttribute(new Float32Array(arr.length), 3));
    sectionGeom.setIndex(null);
    sectionGeom.computeVertexNormals();
    section.userData.values = allV.map((v) => new Float32Array(v));
    sectionValues = field ? section.userData.values[state.field] : new Float32Array(arr.length / 3).fill(NaN);
    section.visible = true;
    paint(sectionGeom.attributes.color.array, sectionValues);
    sectionGeom.attributes.color.needsUpdate = true;
  }
  if (!tets) $('cutbox').style.display = 'none';

  fieldSel.addEventListener('change', () => {
    selectField(+fieldSel.value);
    if (section.visible && section.userData.values) {
      sectionValues = state.field < 0 ? sectionValues.fill(NaN) : section.userData.values[state.field];
      recolour();
    }
  });
  mapSel.addEventListener('change', () => {
    state.map = mapSel.value;
    recolour();
  });
  for (const id of ['lo', 'hi']) {
    $(id).addEventListener('change', () => {
      const v = parseFloat($(id).value);
      if (Number.isFinite(v)) state[id] = v;
      recolour();
    });
  }
  $('reset').addEventListener('click', () => selectField(state.field));
  $('landmarks').addEventListener('change', () => (lmGroup.visible = $('landmarks').checked));
  if (!landmarks.length) $('lmbox').style.display = 'none';
  for (const id of ['cut', 'axis', 'at']) $(id).addEventListener('input', cut);

  // picking: a click (not a drag) on the surface names the nearest vertex of the hit face
  const ray = new THREE.Raycaster();
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;
    const r = renderer.domElement.getBoundingClientRect();
    ray.setFromCamera(new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1), camera);
    const hit = ray.intersectObject(surface)[0];
    if (!hit) return;
    const f = [hit.face.a, hit.face.b, hit.face.c];
    let best = f[0];
    let bd = Infinity;
    for (const v of f) {
      const dd = hit.point.distanceToSquared(new THREE.Vector3(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]));
      if (dd < bd) {
        bd = dd;
        best = v;
      }
    }
    const xyz = [0, 1, 2].map((q) => pos[3 * best + q].toFixed(3)).join(', ');
    const vals = fields.map((fl) => `${fl.name} = ${fl.values[best].toPrecision(6)}`).join('; ');
    $('info').textContent = `vertex ${best} (${xyz})${vals ? ': ' + vals : ''}`;
    $('info').dataset.vertex = String(best);
  });

  function fromHash() {
    const h = new URLSearchParams(location.hash.slice(1));
    const name = h.get('field');
    if (name !== null) {
      const i = fields.findIndex((f) => f.name === name);
      if (i >= 0) selectField(i);
      else status(`error: no field ${name}`);
    }
    const axis = h.get('cut');
    if (tets && axis && ['x', 'y', 'z'].includes(axis)) {
      $('cut').checked = true;
      $('axis').value = axis;
      const at = parseFloat(h.get('at') || '500');
      if (Number.isFinite(at)) $('at').value = String(at);
      cut();
    }
    const m = h.get('colormap');
    if (m && ANCHORS[m]) {
      state.map = m;
      mapSel.value = m;
      recolour();
    }
  }
  window.addEventListener('hashchange', fromHash);
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  selectField(state.field);
  fromHash();
  let first = true;
  renderer.setAnimationLoop(() => {
    controls.update();
    renderer.render(scene, camera);
    if (first) {
      first = false;
      if (document.body.dataset.status !== 'error') status('loaded');
    }
  });
}

try {
  main();
} catch (e) {
  status(`error: ${e && e.message ? e.message : e}`);
}
