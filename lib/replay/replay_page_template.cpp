#include "replay/replay_page.h"

namespace atb::replay {

// Ground (the vehicle frame) is the scene's frame as it is: x forward, y right, z down, so the
// camera's up is -z. Each segment is a group posed from its row of poses; its ellipsoid, planes
// fixed in it are children. Muscles and belt spans are lines in Ground recomputed every frame
// from the points in their segments, drawn over the bodies (depthTest off) and coloured by force.
const char* const kReplayPageTemplate = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@ - atb replay</title>
<style>
  html, body { margin: 0; height: 100%; font: 13px sans-serif; background: #f4f4f4; overflow: hidden; }
  #view { position: absolute; inset: 0 0 64px 0; }
  #panel { position: absolute; left: 0; right: 0; bottom: 0; height: 64px; padding: 6px 10px;
           box-sizing: border-box; background: #fff; border-top: 1px solid #ccc; }
  #panel .row { display: flex; gap: 10px; align-items: center; margin-bottom: 4px; }
  #time { flex: 1; }
  #readout { font-family: monospace; white-space: pre; }
  #errors { position: absolute; top: 0; left: 0; color: #b00; background: #fff; white-space: pre; }
  #legend { position: absolute; top: 6px; right: 10px; text-align: right; color: #333; }
</style>
<script type="importmap">@IMPORTMAP@</script>
<script id="atb-data" type="application/json">@DATA@</script>
</head>
<body>
<div id="view"></div>
<div id="legend"></div>
<pre id="errors"></pre>
<div id="panel">
  <div class="row">
    <button id="play">play</button>
    <input id="time" type="range" min="0" value="0" step="1">
    <label>speed <select id="speed"><option>0.02</option><option selected>0.1</option><option>0.5</option><option>1</option></select></label>
    <label>view <select id="viewName"><option>front</option><option>side</option><option>top</option></select></label>
    <label>control <select id="control"><option>beside</option><option>overlay</option><option>hidden</option></select></label>
    <label>metric <select id="metric"></select></label>
  </div>
  <div class="row"><span id="readout"></span></div>
</div>
<script>
  window.addEventListener('error', (e) => {
    document.body.dataset.error = String(e.message);
    document.getElementById('errors').textContent += 'error: ' + e.message + '\n';
  });
</script>
<script type="module">
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const data = JSON.parse(document.getElementById('atb-data').textContent);
const params = new URLSearchParams(location.hash.slice(1));
const $ = (id) => document.getElementById(id);
const CONTROL_OFFSET_Y = -1.6;  // m: the control beside the run, on the screen's right in the front view
const FILLS = [0xe0c090, 0x90b0e0, 0xa8d090];

const container = $('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f4);
const camera = new THREE.PerspectiveCamera(30, 1, 0.01, 100);
const hemisphere = new THREE.HemisphereLight(0xffffff, 0x707070, 2.0);
hemisphere.position.set(0, 0, -1);  // up is -z
scene.add(hemisphere);
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(3, -1, -4);
scene.add(sun);
const controls = new OrbitControls(camera, renderer.domElement);

function largest(values) { let m = 0; for (const v of values) if (v > m) m = v; return m; }
const maxMuscle = Math.max(1, ...data.cases.map((c) => largest(Object.values(c.muscles).flat())));
const maxBelt = Math.max(1, ...data.cases.map((c) => largest(Object.values(c.belts).flat(2).filter((v, i) => i % 2 === 1))));
const blue = new THREE.Color(0x2040ff), red = new THREE.Color(0xff0000);
const lightGreen = new THREE.Color(0xb0e0b0), darkGreen = new THREE.Color(0x006000);
const muscleColour = (f, out) => out.copy(blue).lerp(red, Math.min(1, Math.max(0, f / maxMuscle)));
const beltColour = (f, out) => out.copy(lightGreen).lerp(darkGreen, Math.min(1, Math.max(0, f / maxBelt)));
const hasMuscles = data.cases.some((c) => c.geometry.muscles.length > 0);
const hasBelts = data.cases.some((c) => c.geometry.belts.length > 0);
$('legend').textContent = [hasMuscles ? `muscles: blue 0 N to red ${maxMuscle.toFixed(0)} N` : '',
                           hasBelts ? `belt: light to dark green, 0 to ${maxBelt.toFixed(0)} N` : ''].filter((t) => t).join('; ');

// A point fixed in a segment (or the vehicle) at one row, in Ground.
function makeLocator(c) {
  const q = new THREE.Quaternion();
  return (point, row, out) => {
    out.fromArray(point.point);
    const pose = c.segments[point.segment];
    if (!pose) return out;
    const k = 7 * row;
    q.set(pose[k + 4], pose[k + 5], pose[k + 6], pose[k + 3]);
    return out.applyQuaternion(q).add(new THREE.Vector3(pose[k], pose[k + 1], pose[k + 2]));
  };
}

function planeCorners(plane) {
  const p = plane.bounded ? plane.corners : plane.points;
  const v = p.map((x) => new THREE.Vector3().fromArray(x));
  if (plane.bounded) return v;
  const e1 = v[1].clone().sub(v[0]).normalize();
  const n = v[1].clone().sub(v[0]).cross(v[2].clone().sub(v[0]));
  const e2 = n.clone().cross(e1).normalize();
  return [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([a, b]) => v[0].clone().addScaledVector(e1, a).addScaledVector(e2, b));
}

function makePlane(plane, material) {
  const c = planeCorners(plane);
  const geometry = new THREE.BufferGeometry().setFromPoints([c[0], c[1], c[2], c[0], c[2], c[3]]);
  geometry.computeVertexNormals();
  const group = new THREE.Group();
  group.add(new THREE.Mesh(geometry, material));
  group.add(new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(c), new THREE.LineBasicMaterial({ color: 0x909090 })));
  return group;
}

function makeOverlayLine(points) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * points), 3));
  const line = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ depthTest: false, vertexColors: true }));
  geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * points), 3));
  line.renderOrder = 10;
  line.frustumCulled = false;
  return line;
}

class CaseView {
  constructor(c, index) {
    this.c = c;
    this.index = index;
    this.group = new THREE.Group();
    this.locate = makeLocator(c);
    this.holders = {};
    this.materials = [];
    this.meshes = [];
    scene.add(this.group);
    const sphere = new THREE.SphereGeometry(1, 40, 20);
    const planeMaterial = new THREE.MeshStandardMaterial({ color: 0xc8c8c8, transparent: true, opacity: 0.35,
                                                           side: THREE.DoubleSide, depthWrite: false });
    for (const s of c.geometry.segments) {
      const holder = new THREE.Group();
      this.group.add(holder);
      this.holders[s.name] = holder;
      const a = s.ellipsoid.semi_axes;
      if (Math.min(...a) <= 0) continue;
      const highlighted = index === 0 && params.get('highlight') === s.name;
      const material = highlighted ? new THREE.MeshBasicMaterial({ color: 0xff00ff })
                                   : new THREE.MeshStandardMaterial({ color: FILLS[index % 3], roughness: 0.75 });
      if (!highlighted) this.materials.push(material);
      const mesh = new THREE.Mesh(sphere, material);
      mesh.scale.fromArray(a);
      mesh.position.fromArray(s.ellipsoid.center);
      const q = s.ellipsoid.orientation;
      mesh.quaternion.set(q[1], q[2], q[3], q[0]);
      holder.add(mesh);
      this.meshes.push(mesh);
    }
    for (const p of c.geometry.planes) (this.holders[p.segment] || this.group).add(makePlane(p, planeMaterial));
    const musclePoints = c.geometry.muscles.reduce((n, m) => n + 2 * (m.path.length - 1), 0);
    this.muscleLines = makeOverlayLine(Math.max(2, musclePoints));
    const beltPoints = c.geometry.belts.reduce((n, b) => n + 2 * (b.points.length - 1), 0);
    this.beltLines = makeOverlayLine(Math.max(2, beltPoints));
    this.beltLines.material.linewidth = 3;
    this.group.add(this.muscleLines, this.beltLines);
  }

  setLayout(mode) {
    this.group.visible = this.index === 0 || mode !== 'hidden';
    this.group.position.set(0, this.index > 0 && mode === 'beside' ? CONTROL_OFFSET_Y * this.index : 0, 0);
    for (const m of this.materials) {
      m.transparent = this.index > 0 && mode === 'overlay';
      m.opacity = m.transparent ? 0.45 : 1;
    }
  }

  show(row) {
    for (const [name, holder] of Object.entries(this.holders)) {
      const pose = this.c.segments[name], k = 7 * row;
      holder.position.set(pose[k], pose[k + 1], pose[k + 2]);
      holder.quaternion.set(pose[k + 4], pose[k + 5], pose[k + 6], pose[k + 3]);
    }
    const p = new THREE.Vector3(), colour = new THREE.Color();
    const muscles = this.muscleLines.geometry, belts = this.beltLines.geometry;
    let n = 0;
    for (const m of this.c.geometry.muscles) {
      muscleColour(this.c.muscles[m.id][row], colour);
      for (let i = 0; i + 1 < m.path.length; ++i)
        for (const point of [m.path[i], m.path[i + 1]]) {
          muscles.attributes.position.setXYZ(n, ...this.locate(point, row, p).toArray());
          muscles.attributes.color.setXYZ(n++, colour.r, colour.g, colour.b);
        }
    }
    muscles.setDrawRange(0, n);
    n = 0;
    for (const b of this.c.geometry.belts) {
      const values = this.c.belts[b.name], onPath = [];
      for (let k = 0; k < b.points.length; ++k) if (values[k][2 * row] > 0.5) onPath.push(k);
      for (let i = 0; i + 1 < onPath.length; ++i) {
        beltColour(values[onPath[i]][2 * row + 1], colour);
        for (const k of [onPath[i], onPath[i + 1]]) {
          belts.attributes.position.setXYZ(n, ...this.locate(b.points[k], row, p).toArray());
          belts.attributes.color.setXYZ(n++, colour.r, colour.g, colour.b);
        }
      }
    }
    belts.setDrawRange(0, n);
    muscles.attributes.position.needsUpdate = muscles.attributes.color.needsUpdate = true;
    belts.attributes.position.needsUpdate = belts.attributes.color.needsUpdate = true;
  }
}

const views = data.cases.map((c, i) => new CaseView(c, i));
const times = data.cases[0].times;
const slider = $('time');
slider.max = String(times.length - 1);

// The row of `series` (times in s) nearest to t.
function rowAt(t, series = times) {
  let best = 0;
  for (let r = 1; r < series.length; ++r) if (Math.abs(series[r] - t) < Math.abs(series[best] - t)) best = r;
  return best;
}

for (const column of data.metric_columns) $('metric').add(new Option(column, column));

function showRow(row) {
  slider.value = String(row);
  const caseRows = views.map((v) => rowAt(times[row], v.c.times));  // a control may have other times
  views.forEach((v, i) => v.show(caseRows[i]));
  const column = $('metric').value;
  const values = views.filter((v) => v.group.visible).map((v) => {
    const series = v.c.metrics[column];
    const value = series ? series[caseRows[v.index]] : null;
    return `${v.c.name}: ${value === null || value === undefined ? '-' : Number(value).toFixed(3)}`;
  });
  $('readout').textContent = `t = ${(1000 * times[row]).toFixed(1)} ms    ${column}    ${values.join('    ')}`;
}

// The camera looks at the bodies (their ellipsoids) of row 0 along the view, whatever the time
// shown, from far enough to see them fall.
function placeCamera(name) {
  for (const v of views) v.show(0);
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3();
  for (const v of views) if (v.group.visible) for (const m of v.meshes) box.expandByObject(m);
  const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3()).length();
  const distance = 0.6 * size / Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
  const direction = { front: [1, 0, 0], side: [0, 1, 0], top: [0, 0, -1] }[name] || [1, 0, 0];
  camera.up.set(...(name === 'top' ? [1, 0, 0] : [0, 0, -1]));
  camera.position.copy(centre).addScaledVector(new THREE.Vector3(...direction), distance);
  controls.target.copy(centre);
  controls.update();
}

function resize() {
  const w = container.clientWidth, h = container.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
}

function applyLayout() {
  for (const v of views) v.setLayout($('control').value);
  placeCamera($('viewName').value);
  showRow(Number(slider.value));
}

function readHash() {
  const p = new URLSearchParams(location.hash.slice(1));
  if (p.has('view')) $('viewName').value = p.get('view');
  if (p.has('control')) $('control').value = p.get('control');
  if (p.has('metric')) $('metric').value = p.get('metric');
  applyLayout();
  if (p.has('t')) showRow(rowAt(Number(p.get('t'))));
}

let playing = false, last = 0, playTime = 0;
$('play').onclick = () => {
  playing = !playing;
  $('play').textContent = playing ? 'pause' : 'play';
  playTime = times[Number(slider.value)];
  if (playing && Number(slider.value) === times.length - 1) playTime = times[0];
  last = performance.now();
};
slider.oninput = () => showRow(Number(slider.value));
for (const id of ['viewName', 'control']) $(id).onchange = applyLayout;
$('metric').onchange = () => showRow(Number(slider.value));
window.addEventListener('resize', resize);
window.addEventListener('hashchange', readHash);

function frame(now) {
  if (playing) {
    playTime += (now - last) / 1000 * Number($('speed').value);
    if (playTime >= times[times.length - 1]) { playTime = times[times.length - 1]; $('play').click(); }
    showRow(rowAt(playTime));
  }
  last = now;
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
}

resize();
readHash();
renderer.render(scene, camera);
document.body.dataset.status = 'ready';
console.log('atb replay: ready');
requestAnimationFrame(frame);
</script>
</body>
</html>
)HTML";

}  // namespace atb::replay
