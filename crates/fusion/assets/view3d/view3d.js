// The report page's 3-D view: the cloud's subsample and the trajectory, coloured by height,
// intensity, RTK state or the verdict's grade; orbit, pan, zoom, and measure the distance
// between two picked points. Bundled with three.js into view3d.bundle.js by
// scripts/bundle-view3d; the page (crates/fusion/src/page.rs) inlines the bundle, the sample
// (#view3d-data: base64 of gzip, laid out as subsample.rs's `CloudSample::payload` says) and what
// colours it (#view3d-meta, JSON). Coordinates: CRS metres; the scene is the CRS shifted to
// the sample's centre (z up), so float32 keeps a tenth of a millimetre over kilometres.

import {
  BufferAttribute,
  BufferGeometry,
  Color,
  ColorManagement,
  Line,
  LinearSRGBColorSpace,
  LineBasicMaterial,
  Matrix4,
  PerspectiveCamera,
  Points,
  PointsMaterial,
  Scene,
  Vector4,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/// Screen pixels within which a click takes a point.
const PICK_PX = 8;

/// The sample's bytes, unpacked.
async function unpack(base64) {
  const response = await fetch('data:application/octet-stream;base64,' + base64);
  const stream = response.body.pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/// A colour of 0..255 components as three.js's 0..1.
function rgb(c) {
  return [c[0] / 255, c[1] / 255, c[2] / 255];
}

/// The height ramp at t in 0..1, from the stops the pictures use.
function ramp(stops, t) {
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  return [0, 1, 2].map((k) => (stops[i][k] + (stops[i + 1][k] - stops[i][k]) * f) / 255);
}

/// The value at quantile q of a typed array (a copy is sorted).
function quantile(values, q) {
  const sorted = Float64Array.from(values).sort();
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}

function start(root, meta, bytes) {
  const n = meta.count;
  const x = new Int32Array(bytes.buffer, 0, n);
  const y = new Int32Array(bytes.buffer, 4 * n, n);
  const z = new Int32Array(bytes.buffer, 8 * n, n);
  const second = new Uint16Array(bytes.buffer, 12 * n, n);
  const intensity = new Uint8Array(bytes.buffer, 14 * n, n);
  // The scene's origin: the sample's middle, CRS metres.
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  [x, y, z].forEach((a, k) => {
    for (let i = 0; i < n; i++) {
      lo[k] = Math.min(lo[k], a[i]);
      hi[k] = Math.max(hi[k], a[i]);
    }
  });
  const middleMm = [0, 1, 2].map((k) => Math.round((lo[k] + hi[k]) / 2));
  const origin = [0, 1, 2].map((k) => meta.offset_m[k] + middleMm[k] / 1000);
  const position = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    position[3 * i] = (x[i] - middleMm[0]) / 1000;
    position[3 * i + 1] = (y[i] - middleMm[1]) / 1000;
    position[3 * i + 2] = (z[i] - middleMm[2]) / 1000;
  }
  // A point's CRS coordinates, metres, as the file holds them (millimetres).
  const crs = (i) => [
    meta.offset_m[0] + x[i] / 1000,
    meta.offset_m[1] + y[i] / 1000,
    meta.offset_m[2] + z[i] / 1000,
  ];
  const heightLo = quantile(position.filter((_, j) => j % 3 === 2), 0.02);
  const heightHi = Math.max(quantile(position.filter((_, j) => j % 3 === 2), 0.98), heightLo + 1e-3);
  const stateRgb = meta.states.map((s) => rgb(s.rgb));
  const gradeRgb = meta.grades.map((g) => rgb(g.rgb));
  const colourings = {
    height: (i) => ramp(meta.ramp, (position[3 * i + 2] - heightLo) / (heightHi - heightLo)),
    intensity: (i) => {
      const g = (20 + intensity[i] * (235 / 255)) / 255;
      return [g, g, g];
    },
    rtk: (i) => stateRgb[meta.seconds.rtk[second[i]] ?? meta.states.length - 1] ?? [0.5, 0.5, 0.5],
    grade: (i) => gradeRgb[meta.seconds.grade[second[i]] ?? 2],
  };
  const colours = new Float32Array(3 * n);
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(position, 3));
  geometry.setAttribute('color', new BufferAttribute(colours, 3));
  const material = new PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });
  const cloud = new Points(geometry, material);

  const canvas = root.querySelector('canvas');
  // Colours go to the screen as given, the page's sRGB values: the points, the legend's
  // swatches and the PNG views show one red for one state (three.js would take them for linear
  // values and lighten them on output: the fixed green 26,127,55 drew as 90,187,128).
  ColorManagement.enabled = false;
  const renderer = new WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.outputColorSpace = LinearSRGBColorSpace;
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const width = canvas.clientWidth;
  const height = canvas.clientHeight;
  renderer.setSize(width, height, false);
  const scene = new Scene();
  scene.background = new Color(0x101418);
  scene.add(cloud);

  // The trajectory, coloured by RTK state, lifted a little above the ground it runs on.
  const track = meta.track;
  const trackPosition = new Float32Array(3 * track.length);
  const trackColour = new Float32Array(3 * track.length);
  track.forEach((p, i) => {
    for (let k = 0; k < 3; k++) trackPosition[3 * i + k] = p[k] - origin[k];
    trackColour.set(stateRgb[p[3]] ?? [1, 1, 1], 3 * i);
  });
  const trackGeometry = new BufferGeometry();
  trackGeometry.setAttribute('position', new BufferAttribute(trackPosition, 3));
  trackGeometry.setAttribute('color', new BufferAttribute(trackColour, 3));
  const trackLine = new Line(trackGeometry, new LineBasicMaterial({ vertexColors: true }));
  scene.add(trackLine);

  const radius = Math.max(
    1,
    Math.hypot((hi[0] - lo[0]) / 2000, (hi[1] - lo[1]) / 2000, (hi[2] - lo[2]) / 2000),
  );
  const camera = new PerspectiveCamera(50, width / height, radius / 2000, radius * 20);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, canvas);
  const home = () => {
    controls.target.set(0, 0, 0);
    camera.position.set(0, -1.3 * radius, 1.1 * radius);
    controls.update();
  };
  const plan = () => {
    controls.target.set(0, 0, 0);
    camera.position.set(0, -1e-3 * radius, 2.2 * radius);
    controls.update();
  };

  // The two picked points and the line between them.
  const picked = [];
  const marks = new Points(
    new BufferGeometry(),
    new PointsMaterial({ size: 9, sizeAttenuation: false, color: 0xffffff }),
  );
  const between = new Line(new BufferGeometry(), new LineBasicMaterial({ color: 0xffffff }));
  scene.add(marks, between);
  const out = root.querySelector('output');

  let queued = false;
  const render = () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      renderer.render(scene, camera);
    });
  };
  controls.addEventListener('change', render);

  const colourBy = (mode) => {
    const f = colourings[mode];
    for (let i = 0; i < n; i++) colours.set(f(i), 3 * i);
    geometry.attributes.color.needsUpdate = true;
    legend(root.querySelector('.legend'), mode, meta, heightLo + origin[2], heightHi + origin[2]);
    render();
  };

  // The point drawn nearest to (px, py), CSS pixels from the canvas's top left, in whole
  // pixels and within PICK_PX; of several as near, the one nearest the camera (the one seen).
  // -1 if none.
  const project = new Matrix4();
  const v = new Vector4();
  const screenOf = (i) => {
    v.set(position[3 * i], position[3 * i + 1], position[3 * i + 2], 1).applyMatrix4(project);
    if (v.w <= 0) return null;
    return [((v.x / v.w + 1) / 2) * width, ((1 - v.y / v.w) / 2) * height, v.z / v.w];
  };
  const pickAt = (px, py) => {
    camera.updateMatrixWorld();
    project.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    let best = -1;
    let bestPx = PICK_PX;
    let bestDepth = Infinity;
    for (let i = 0; i < n; i++) {
      const s = screenOf(i);
      if (s === null || s[2] < -1 || s[2] > 1) continue;
      const d = Math.floor(Math.hypot(s[0] - px, s[1] - py));
      if (d < bestPx || (d === bestPx && s[2] < bestDepth)) {
        best = i;
        bestPx = d;
        bestDepth = s[2];
      }
    }
    return best;
  };
  const take = (i) => {
    if (i < 0) return;
    if (picked.length === 2) picked.length = 0;
    picked.push(i);
    const at = new Float32Array(picked.flatMap((j) => [...position.subarray(3 * j, 3 * j + 3)]));
    marks.geometry.setAttribute('position', new BufferAttribute(at, 3));
    between.geometry.setAttribute('position', new BufferAttribute(at.slice(), 3));
    between.visible = picked.length === 2;
    const fmt = (p) => p.map((c) => c.toFixed(3)).join(' ');
    const [a, b] = picked.map(crs);
    out.dataset.a = fmt(a);
    if (picked.length === 2) {
      const d = [0, 1, 2].map((k) => b[k] - a[k]);
      const distance = Math.hypot(d[0], d[1], d[2]);
      out.dataset.b = fmt(b);
      out.dataset.distanceM = distance.toFixed(3);
      out.textContent = `A ${fmt(a)}, B ${fmt(b)} (${meta.crs}): ${distance.toFixed(3)} m apart, ${Math.hypot(d[0], d[1]).toFixed(3)} m across, ${d[2].toFixed(3)} m up`;
    } else {
      delete out.dataset.b;
      delete out.dataset.distanceM;
      out.textContent = `A ${fmt(a)} (${meta.crs}); click a second point`;
    }
    render();
  };

  // A click (a press and release less than 4 pixels apart) picks; a drag orbits.
  let down = null;
  canvas.addEventListener('pointerdown', (e) => {
    down = [e.clientX, e.clientY];
  });
  canvas.addEventListener('pointerup', (e) => {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 4) {
      const r = canvas.getBoundingClientRect();
      take(pickAt(e.clientX - r.left, e.clientY - r.top));
    }
    down = null;
  });
  root.querySelector('select').addEventListener('change', (e) => colourBy(e.target.value));
  root.querySelector('input[type=range]').addEventListener('input', (e) => {
    material.size = Number(e.target.value);
    render();
  });
  root.querySelector('.home').addEventListener('click', home);
  root.querySelector('.plan').addEventListener('click', plan);

  // `#colour=height|intensity|rtk|grade` starts in that colouring; `#plan` from above;
  // `#pick=E,N,H;E,N,H` (CRS metres): each is taken to the sample's point nearest it, and
  // picked as a click where that point is drawn would pick (tests and links).
  const asked = /colour=(\w+)/.exec(window.location.hash);
  if (asked && Object.prototype.hasOwnProperty.call(colourings, asked[1])) {
    root.querySelector('select').value = asked[1];
  }
  home();
  colourBy(root.querySelector('select').value);
  if (/plan/.test(window.location.hash)) plan();
  const want = /pick=([^&]*)/.exec(window.location.hash);
  if (want) {
    renderer.render(scene, camera);
    for (const text of want[1].split(';')) {
      const w = text.split(',').map(Number);
      let nearest = -1;
      let nearestD2 = Infinity;
      for (let i = 0; i < n; i++) {
        const p = crs(i);
        const d2 = (p[0] - w[0]) ** 2 + (p[1] - w[1]) ** 2 + (p[2] - w[2]) ** 2;
        if (d2 < nearestD2) {
          nearest = i;
          nearestD2 = d2;
        }
      }
      if (nearest < 0) continue;
      camera.updateMatrixWorld();
      project.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
      const s = screenOf(nearest);
      if (s !== null) take(pickAt(s[0], s[1]));
    }
  }
  renderer.render(scene, camera);
  const r = canvas.getBoundingClientRect();
  root.dataset.canvas = [r.left + window.scrollX, r.top + window.scrollY, r.width, r.height]
    .map(Math.round)
    .join(' ');
  root.dataset.points = String(n);
  root.dataset.state = 'ready';
}

/// The legend of a colouring: a ramp with its ends' values and unit, or swatches.
function legend(box, mode, meta, heightLo, heightHi) {
  box.textContent = '';
  const swatch = (colour, label) => {
    const s = document.createElement('span');
    s.innerHTML = '<i></i>';
    s.firstChild.style.background = `rgb(${colour.join(',')})`;
    s.append(label);
    box.append(s);
  };
  const bar = (css, low, high) => {
    const s = document.createElement('span');
    s.className = 'ramp';
    s.innerHTML = `<b></b><b class="bar"></b><b></b>`;
    s.children[0].textContent = low;
    s.children[1].style.background = css;
    s.children[2].textContent = high;
    box.append(s);
  };
  if (mode === 'height') {
    const stops = meta.ramp.map((c) => `rgb(${c.map(Math.round).join(',')})`).join(',');
    bar(`linear-gradient(to right,${stops})`, `${heightLo.toFixed(1)} m`, `${heightHi.toFixed(1)} m (height, ${meta.crs})`);
  } else if (mode === 'intensity') {
    bar('linear-gradient(to right,rgb(20,20,20),rgb(255,255,255))', '0', '255 (intensity, the sensor\'s)');
  } else if (mode === 'rtk') {
    meta.states.forEach((s) => swatch(s.rgb, s.name));
  } else {
    meta.grades.forEach((g) => swatch(g.rgb, g.name));
  }
}

async function main() {
  const root = document.getElementById('view3d');
  if (!root) return;
  const meta = JSON.parse(document.getElementById('view3d-meta').textContent);
  try {
    const probe = document.createElement('canvas');
    if (!probe.getContext('webgl2')) {
      root.dataset.state = 'no-webgl';
      root.querySelector('output').textContent =
        'This browser offers no WebGL 2, which the 3-D view needs; the pictures below show the cloud.';
      return;
    }
    const bytes = await unpack(document.getElementById('view3d-data').textContent.trim());
    start(root, meta, bytes);
  } catch (e) {
    root.dataset.state = 'failed';
    root.querySelector('output').textContent = `The 3-D view failed: ${e}`;
    throw e;
  }
}

main();
