// battswarm view: the replay page's script. Reads the run's typed arrays from the page (written
// by viewer/view_page.cpp), draws the arena with three.js and drives the timeline, the chart and
// the robot panel. window.battswarmView is the hook the browser tests read the page through.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const $ = (id) => document.getElementById(id);

function fail(err) {
  const box = $('error');
  box.style.display = 'block';
  box.textContent = 'battswarm view: ' + (err && err.stack ? err.stack : err);
  console.error('battswarm view:', err);
}

// the typed arrays of the blob, by name (meta.arrays: name -> [type, byte offset, length])
function decode(meta, b64) {
  const bin = atob(b64.trim());
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  const types = { f64: Float64Array, f32: Float32Array, i32: Int32Array, u32: Uint32Array, i16: Int16Array, u16: Uint16Array, u8: Uint8Array };
  const out = {};
  for (const [name, [type, off, len]] of Object.entries(meta.arrays)) out[name] = new types[type](bytes.buffer, off, len);
  return { arrays: out, bytes: bytes.length };
}

function fmt(v, digits) { return Number.isFinite(v) ? v.toFixed(digits) : '-'; }

// the largest index i with a[i] <= v (0 when none): a is ascending
function floorIndex(a, v) {
  let lo = 0, hi = a.length - 1;
  if (hi < 0 || v < a[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (a[mid] <= v + 1e-9) lo = mid; else hi = mid - 1;
  }
  return lo;
}

function start() {
  const t0 = performance.now();
  const meta = JSON.parse($('bsv-meta').textContent);
  const { arrays: A, bytes: dataBytes } = decode(meta, $('bsv-data').textContent);
  const F = meta.frames, R = meta.robots.length, ar = meta.arena;
  const idToIndex = new Map(meta.robots.map((id, i) => [id, i]));
  const palette = meta.palette.map(([r, g, b]) => new THREE.Color().setRGB(r / 255, g / 255, b / 255, THREE.SRGBColorSpace));
  const css = (s) => `rgb(${meta.palette[s].join(',')})`;

  // --- the scene: sim coordinates as they are, z up ---
  const stage = $('stage');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  stage.prepend(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xeef0f2);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.02, 200);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  const cx = ar.size_x / 2, cy = ar.size_y / 2;

  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a80, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(cx - 3, cy - 5, 10);
  scene.add(sun);

  const floor = new THREE.Mesh(new THREE.PlaneGeometry(ar.size_x, ar.size_y), new THREE.MeshLambertMaterial({ color: 0xd6d6d0 }));
  floor.position.set(cx, cy, 0);
  scene.add(floor);
  const nest = new THREE.Mesh(new THREE.PlaneGeometry(ar.nest_w, ar.nest_h), new THREE.MeshLambertMaterial({ color: 0xf2e2b8 }));
  nest.position.set(ar.nest_x, ar.nest_y, 0.001);
  scene.add(nest);
  const wallMat = new THREE.MeshLambertMaterial({ color: 0x9a9a96 });
  const wt = ar.wall_thickness, wh = ar.wall_height;
  for (const [w, h, x, y] of [[ar.size_x + 2 * wt, wt, cx, -wt / 2], [ar.size_x + 2 * wt, wt, cx, ar.size_y + wt / 2],
                              [wt, ar.size_y, -wt / 2, cy], [wt, ar.size_y, ar.size_x + wt / 2, cy]]) {
    const wall = new THREE.Mesh(new THREE.BoxGeometry(w, h, wh), wallMat);
    wall.position.set(x, y, wh / 2);
    scene.add(wall);
  }
  // the nest light the robots home on: a lamp and a point light above the nest centre
  const lamp = new THREE.Mesh(new THREE.SphereGeometry(0.08, 16, 12), new THREE.MeshBasicMaterial({ color: 0xfff2a0 }));
  lamp.position.set(ar.nest_x, ar.nest_y, ar.light_height);
  scene.add(lamp);
  const bulb = new THREE.PointLight(0xfff2c0, 1.5, 0, 0);
  bulb.position.copy(lamp.position);
  scene.add(bulb);

  // resources: as many cubes as the fullest sample holds; carried ones ride on their robot
  let maxRes = 0;
  for (let f = 0; f < F; ++f) maxRes = Math.max(maxRes, A.res_off[f + 1] - A.res_off[f]);
  const rs = meta.resource_size;
  const resMesh = new THREE.InstancedMesh(new THREE.BoxGeometry(rs, rs, rs), new THREE.MeshLambertMaterial({ color: 0x8b5a2b }), Math.max(1, maxRes));
  scene.add(resMesh);

  // s-bots: a lit body, an unlit top disc in the state's exact colour, a dark nose for the heading
  const rr = meta.robot_radius, rh = meta.robot_height;
  const body = new THREE.InstancedMesh(new THREE.CylinderGeometry(rr, rr, rh, 24).rotateX(Math.PI / 2).translate(0, 0, rh / 2),
                                       new THREE.MeshLambertMaterial(), R);
  const cap = new THREE.InstancedMesh(new THREE.CircleGeometry(rr * 0.85, 24).translate(0, 0, rh + 0.002),
                                      new THREE.MeshBasicMaterial({ toneMapped: false }), R);
  const nose = new THREE.InstancedMesh(new THREE.BoxGeometry(rr * 0.5, rr * 0.28, 0.01).translate(rr * 0.78, 0, rh + 0.006),
                                       new THREE.MeshBasicMaterial({ color: 0x222222 }), R);
  for (let i = 0; i < R; ++i) body.setColorAt(i, palette[0]), cap.setColorAt(i, palette[0]);
  scene.add(body, cap, nose);
  const ring = new THREE.Mesh(new THREE.RingGeometry(rr * 1.25, rr * 1.55, 32), new THREE.MeshBasicMaterial({ color: 0x111111 }));
  ring.visible = false;
  scene.add(ring);
  const trailGeom = new THREE.BufferGeometry();
  trailGeom.setAttribute('position', new THREE.BufferAttribute(new Float32Array(F * 3), 3));
  const trail = new THREE.Line(trailGeom, new THREE.LineBasicMaterial({ color: 0x0072b2 }));
  trail.frustumCulled = false;
  trail.visible = false;
  scene.add(trail);

  // --- the views ---
  function size() {
    const w = stage.clientWidth, h = stage.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
    dirty = true;
  }
  function topView() {
    const half = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
    const h = 1.08 * Math.max(ar.size_y / 2 / half, ar.size_x / 2 / (half * camera.aspect)) + rh;
    controls.target.set(cx, cy, 0);
    camera.position.set(cx, cy - 1e-4, h);  // a hair south, so that screen up is +y
    controls.update();
    dirty = true;
  }
  function overview() {
    controls.target.set(cx, cy, 0);
    // far enough back that the whole arena is in the frame at the window's aspect
    const half = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
    const d = 1.05 * Math.max(ar.size_x / 2 / (half * camera.aspect), ar.size_y / 2 / half) + 0.4 * ar.size_y;
    camera.position.set(cx, cy - 0.72 * d, 0.72 * d);
    controls.update();
    dirty = true;
  }

  // --- the timeline ---
  let frame = 0, playing = false, simTime = A.t[0], speed = 10, dirty = true, selected = -1;
  const m4 = new THREE.Matrix4(), q = new THREE.Quaternion(), zAxis = new THREE.Vector3(0, 0, 1), v3 = new THREE.Vector3(), one = new THREE.Vector3(1, 1, 1);
  function robot(f, i) {
    const k = f * R + i;
    const s = A.state[k];
    return { x: A.x[k], y: A.y[k], yaw: A.yaw[k] / 32767 * Math.PI, state: s & 15, carrying: !!(s & 16),
             battery: A.battery[k] / 65535, eu: A.eu[k] / 65535 };
  }
  function drawFrame() {
    for (let i = 0; i < R; ++i) {
      const b = robot(frame, i);
      q.setFromAxisAngle(zAxis, b.yaw);
      m4.compose(v3.set(b.x, b.y, 0), q, one);
      body.setMatrixAt(i, m4), cap.setMatrixAt(i, m4), nose.setMatrixAt(i, m4);
      body.setColorAt(i, palette[b.state]), cap.setColorAt(i, palette[b.state]);
    }
    // the instances moved: culling and picking must not use the last sample's bounds
    for (const m of [body, cap, nose]) m.instanceMatrix.needsUpdate = true, m.boundingSphere = null;
    body.instanceColor.needsUpdate = true, cap.instanceColor.needsUpdate = true;
    const r0 = A.res_off[frame], r1 = A.res_off[frame + 1];
    q.identity();
    for (let j = r0; j < r1; ++j) {
      m4.compose(v3.set(A.res_x[j], A.res_y[j], A.res_carried[j] ? rh + rs / 2 : rs / 2), q, one);
      resMesh.setMatrixAt(j - r0, m4);
    }
    resMesh.count = r1 - r0;
    resMesh.instanceMatrix.needsUpdate = true, resMesh.boundingSphere = null;
    if (selected >= 0) {
      const b = robot(frame, selected);
      ring.position.set(b.x, b.y, 0.003);
      ring.visible = true;
      trail.visible = $('trail').checked;
      trailGeom.setDrawRange(0, frame + 1);
      if ($('follow').checked) {
        const dx = b.x - controls.target.x, dy = b.y - controls.target.y;
        controls.target.x += dx, controls.target.y += dy;
        camera.position.x += dx, camera.position.y += dy;
        controls.update();
      }
    } else ring.visible = false, trail.visible = false;
    updateHud();
    updatePanel();
    drawChart();
    $('scrub').value = String(frame);
  }
  function seek(f) {
    frame = Math.max(0, Math.min(F - 1, Math.round(f)));
    simTime = A.t[frame];
    drawFrame();
    dirty = true;
  }
  function seekTime(t) { seek(floorIndex(A.t, t)); }

  // --- the always visible numbers: time, r, robots alive, energy put in ---
  function updateHud() {
    const t = A.t[frame];
    $('hud-time').textContent = fmt(t, 1) + ' s';
    $('hud-r').textContent = String(A.r[frame]);
    $('hud-alive').textContent = A.alive[frame] + ' / ' + meta.swarm_size;
    const row = floorIndex(A.ts_t, t);
    $('hud-ein').textContent = A.ts_t.length ? fmt(A.ts_energy_in[row], 4) : '-';
  }

  // --- the chart: state counts (stacked) and r over the whole run, with the cursor ---
  const chart = $('chart');
  const T = A.ts_t.length, tEnd = T ? A.ts_t[T - 1] : A.t[F - 1], tStart = T ? A.ts_t[0] : A.t[0];
  let chartBase = null;
  function chartX(t, w) { return (t - tStart) / Math.max(1e-9, tEnd - tStart) * w; }
  function drawChartBase(w, h) {
    const c = document.createElement('canvas');
    c.width = w, c.height = h;
    const g = c.getContext('2d');
    g.fillStyle = '#fafafa', g.fillRect(0, 0, w, h);
    const N = meta.swarm_size, rMax = Math.max(1, ...(T ? [A.ts_r[T - 1]] : [1]));
    const cols = Math.min(w, T);
    for (let px = 0; px < cols; ++px) {
      const row = floorIndex(A.ts_t, tStart + (px + 0.5) / cols * (tEnd - tStart));
      let y = h;
      for (let s = 0; s < 7; ++s) {
        const n = A.ts_counts[row * 7 + s];
        if (!n) continue;
        const dh = n / N * h;
        g.fillStyle = css(s);
        const x0 = Math.floor(px * w / cols);
        g.fillRect(x0, y - dh, Math.floor((px + 1) * w / cols) - x0 + 1, dh);
        y -= dh;
      }
    }
    g.strokeStyle = '#000', g.lineWidth = 1.5, g.beginPath();
    for (let px = 0; px < cols; ++px) {
      const row = floorIndex(A.ts_t, tStart + (px + 0.5) / cols * (tEnd - tStart));
      const y = h - 2 - A.ts_r[row] / rMax * (h - 6);
      px ? g.lineTo(px * w / cols, y) : g.moveTo(0, y);
    }
    g.stroke();
    g.fillStyle = '#000', g.font = '11px sans-serif', g.fillText('r (0 to ' + rMax + ')', 4, 12);
    return c;
  }
  function drawChart() {
    const w = Math.max(50, chart.clientWidth), h = chart.height;
    if (chart.width !== w || !chartBase) chart.width = w, chartBase = drawChartBase(w, h);
    const g = chart.getContext('2d');
    g.drawImage(chartBase, 0, 0);
    const x = chartX(A.t[frame], w);
    g.strokeStyle = '#c00', g.lineWidth = 2, g.beginPath(), g.moveTo(x, 0), g.lineTo(x, h), g.stroke();
  }
  function chartSeek(ev) {
    const rect = chart.getBoundingClientRect();
    seekTime(tStart + (ev.clientX - rect.left) / rect.width * (tEnd - tStart));
  }
  chart.addEventListener('pointerdown', (ev) => { chartSeek(ev); chart.setPointerCapture(ev.pointerId); });
  chart.addEventListener('pointermove', (ev) => { if (ev.buttons) chartSeek(ev); });
  $('legend').innerHTML = meta.state_names.map((n, s) => `<span><i class="swatch" style="background:${css(s)}"></i>${n}</span>`).join('') +
    '<span>&#9472; r (resources collected)</span>';

  // --- the robot panel: state, battery, E^L and C over time, its rounds, its trail ---
  let rounds = [];  // the selected robot's rows of rounds.csv
  function roundsOf(id) {
    const out = [];
    for (let j = 0; j < A.rd_robot.length; ++j)
      if (A.rd_robot[j] === id)
        out.push({ round: A.rd_round[j], leave: A.rd_leave[j], ret: A.rd_return[j], ok: A.rd_f[j], dE: A.rd_dE[j],
                   EL0: A.rd_EL_before[j], C0: A.rd_C_before[j], EL1: A.rd_EL_after[j], C1: A.rd_C_after[j] });
    return out.sort((a, b) => a.ret - b.ret);
  }
  // E^L and C at time t: after the last round returned by then, else before the first
  function thresholds(t) {
    let EL = rounds.length ? rounds[0].EL0 : meta.EL_init, C = rounds.length ? rounds[0].C0 : meta.C_init;
    for (const r of rounds) if (r.ret <= t + 1e-9) EL = r.EL1, C = r.C1;
    return { EL, C };
  }
  function select(id) {
    const i = idToIndex.has(id) ? idToIndex.get(id) : -1;
    selected = i;
    $('robot-none').style.display = i < 0 ? '' : 'none';
    $('robot-info').style.display = i < 0 ? 'none' : '';
    if (i < 0) {
      $('robot-none').textContent = Number.isInteger(id) && id >= 0 ? `Robot ${id} is not in this page.` : 'Click a robot or type its id.';
      drawFrame();
      dirty = true;
      return;
    }
    $('robot-id').value = String(id);
    rounds = roundsOf(id);
    const pos = trailGeom.attributes.position.array;
    for (let f = 0; f < F; ++f) pos[3 * f] = A.x[f * R + i], pos[3 * f + 1] = A.y[f * R + i], pos[3 * f + 2] = 0.01;
    trailGeom.attributes.position.needsUpdate = true;
    $('rounds-body').innerHTML = rounds.map((r, n) =>
      `<tr data-n="${n}"><td>${r.round}</td><td>${fmt(r.leave, 1)}</td><td>${fmt(r.ret, 1)}</td><td>${r.ok ? '&#10003;' : '&#10007;'}</td><td>${fmt(r.dE, 4)}</td></tr>`).join('');
    drawRobotChart();
    drawFrame();
    dirty = true;
  }
  let robotChartBase = null;
  function drawRobotChart() {
    const c = $('robot-chart'), w = c.width, h = c.height, i = selected;
    const base = document.createElement('canvas');
    base.width = w, base.height = h;
    const g = base.getContext('2d');
    g.fillStyle = '#fafafa', g.fillRect(0, 0, w, h);
    const t0 = A.t[0], t1 = A.t[F - 1];
    const X = (t) => (t - t0) / Math.max(1e-9, t1 - t0) * w, Y = (v) => h - 2 - v * (h - 4);
    const line = (color, pts, dash) => {
      g.strokeStyle = color, g.setLineDash(dash || []), g.lineWidth = 1.3, g.beginPath();
      pts.forEach(([t, v], n) => (n ? g.lineTo(X(t), Y(v)) : g.moveTo(X(t), Y(v))));
      g.stroke();
    };
    const step = Math.max(1, Math.floor(F / w));
    const bat = [], eu = [];
    for (let f = 0; f < F; f += step) bat.push([A.t[f], A.battery[f * R + i] / 65535]), eu.push([A.t[f], A.eu[f * R + i] / 65535]);
    const steps = (key0, key1, init) => {
      const pts = [[t0, rounds.length ? rounds[0][key0] : init]];
      for (const r of rounds) pts.push([r.ret, pts[pts.length - 1][1]], [r.ret, r[key1]]);
      pts.push([t1, pts[pts.length - 1][1]]);
      return pts.filter(([, v]) => Number.isFinite(v));
    };
    line('#888', eu, [3, 2]);
    line('#0072B2', steps('EL0', 'EL1', meta.EL_init));
    line('#D55E00', steps('C0', 'C1', meta.C_init));
    line('#000', bat);
    robotChartBase = base;
  }
  function updatePanel() {
    if (selected < 0) return;
    const b = robot(frame, selected), t = A.t[frame], th = thresholds(t);
    $('p-state').innerHTML = `<i class="swatch" style="background:${css(b.state)}"></i>${meta.state_names[b.state]}${b.carrying ? ' (carrying)' : ''}`;
    $('p-battery').textContent = fmt(b.battery, 4);
    $('p-eu').textContent = fmt(b.eu, 4);
    $('p-el').textContent = fmt(th.EL, 4);
    $('p-c').textContent = fmt(th.C, 4);
    const done = rounds.filter((r) => r.ret <= t + 1e-9).length;
    $('p-rounds').textContent = `${done} (${rounds.filter((r) => r.ret <= t + 1e-9 && r.ok).length} with a resource)`;
    for (const tr of $('rounds-body').children) {
      const r = rounds[+tr.dataset.n];
      tr.className = r.leave <= t && t < r.ret ? 'now' : '';
    }
    const c = $('robot-chart'), g = c.getContext('2d');
    if (robotChartBase) g.drawImage(robotChartBase, 0, 0);
    const x = (t - A.t[0]) / Math.max(1e-9, A.t[F - 1] - A.t[0]) * c.width;
    g.strokeStyle = '#c00', g.setLineDash([]), g.lineWidth = 1.5, g.beginPath(), g.moveTo(x, 0), g.lineTo(x, c.height), g.stroke();
  }

  // picking: a click (not a drag) on a robot selects it
  const raycaster = new THREE.Raycaster(), ndc = new THREE.Vector2();
  let downAt = null;
  renderer.domElement.addEventListener('pointerdown', (ev) => { downAt = [ev.clientX, ev.clientY]; });
  renderer.domElement.addEventListener('pointerup', (ev) => {
    if (!downAt || Math.hypot(ev.clientX - downAt[0], ev.clientY - downAt[1]) > 4) return;
    const rect = renderer.domElement.getBoundingClientRect();
    ndc.set((ev.clientX - rect.left) / rect.width * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    raycaster.setFromCamera(ndc, camera);
    const hit = raycaster.intersectObjects([cap, body], false)[0];
    if (hit && hit.instanceId !== undefined) select(meta.robots[hit.instanceId]);
  });
  $('robot-id').addEventListener('change', () => select(parseInt($('robot-id').value, 10)));

  // --- controls ---
  const speeds = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000];
  $('speed').innerHTML = speeds.map((s) => `<option value="${s}"${s === speed ? ' selected' : ''}>${s}x</option>`).join('');
  $('speed').addEventListener('change', () => { speed = +$('speed').value; });
  const setPlaying = (p) => {
    playing = p && F > 1;
    if (playing && frame >= F - 1) seek(0);
    $('play').textContent = playing ? 'pause' : 'play';
  };
  $('play').addEventListener('click', () => setPlaying(!playing));
  $('back').addEventListener('click', () => { setPlaying(false); seek(frame - 1); });
  $('fwd').addEventListener('click', () => { setPlaying(false); seek(frame + 1); });
  $('scrub').max = String(F - 1);
  $('scrub').addEventListener('input', () => seek(+$('scrub').value));
  window.addEventListener('keydown', (ev) => {
    if (ev.target instanceof HTMLInputElement && ev.target.type === 'number') return;
    if (ev.key === ' ') setPlaying(!playing);
    else if (ev.key === 'ArrowRight') setPlaying(false), seek(frame + 1);
    else if (ev.key === 'ArrowLeft') setPlaying(false), seek(frame - 1);
    else if (ev.key === 't' || ev.key === 'T') topView();
    else if (ev.key === 'o' || ev.key === 'O') overview();
    else if (ev.key === 'Escape') select(-1);
    else return;
    ev.preventDefault();
  });
  controls.addEventListener('change', () => { dirty = true; });
  window.addEventListener('resize', size);

  // the page's size and what was left out, always shown
  const mb = (n) => (n / 1e6).toFixed(1) + ' MB';
  const pageBytes = parseInt(meta.page_bytes, 10);
  $('foot').textContent = `${meta.title}: ${meta.method}, seed ${meta.seed}, ${R} of ${meta.swarm_size} robots, ${F} samples every ${meta.stride_s} s` +
    ` (trajectory.bin: ${meta.recorded_samples} every ${meta.recorded_stride_s} s) · page ${mb(pageBytes)} (data ${mb(dataBytes)})` +
    ` · three.js ${meta.three} (r${THREE.REVISION}) · battswarm ${meta.battswarm}` + (meta.notes.length ? ' · ' + meta.notes.join('; ') : '');

  let last = performance.now();
  function loop(now) {
    const dt = Math.min(0.25, (now - last) / 1000);
    last = now;
    if (playing) {
      simTime += dt * speed;
      const f = floorIndex(A.t, simTime);
      if (f !== frame) frame = f, drawFrame();
      if (frame >= F - 1) setPlaying(false);
      dirty = true;
    }
    if (dirty) renderer.render(scene, camera), dirty = false;
    requestAnimationFrame(loop);
  }

  size();
  overview();
  seek(0);
  renderer.render(scene, camera);
  requestAnimationFrame(loop);

  // the hook the browser tests read the page through
  window.battswarmView = {
    meta, frames: F, loadMs: performance.now() - t0, pageBytes, dataBytes,
    seek, seekTime, select, topView, overview,
    frame: () => frame,
    time: () => A.t[frame],
    robot: (id) => (idToIndex.has(id) ? robot(frame, idToIndex.get(id)) : null),
    selected: () => (selected < 0 ? null : meta.robots[selected]),
    hud: () => ({ time: $('hud-time').textContent, r: $('hud-r').textContent, alive: $('hud-alive').textContent, energy_in: $('hud-ein').textContent }),
    panel: () => ({ state: $('p-state').textContent, battery: $('p-battery').textContent, EL: $('p-el').textContent, C: $('p-c').textContent,
                    rounds: $('rounds-body').children.length }),
    // world (m) -> CSS pixels in the page
    project(x, y, z) {
      camera.updateMatrixWorld();
      const p = new THREE.Vector3(x, y, z).project(camera), rect = renderer.domElement.getBoundingClientRect();
      return [rect.left + (p.x + 1) / 2 * rect.width, rect.top + (1 - p.y) / 2 * rect.height];
    },
    capHeight: rh + 0.002, camera, controls,
    render: () => { renderer.render(scene, camera); dirty = false; },
  };
}

try {
  start();
} catch (err) {
  fail(err);
}
