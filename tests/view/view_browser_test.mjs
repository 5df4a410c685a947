// The page of `battswarm view` in a real headless Chromium (Debian's, driven by puppeteer-core):
// a short real run made by the real binary, its page loaded offline, screenshots checked against
// trajectory.bin (read here, independently of the page), the scrubber's r against
// timeseries.csv, and a clicked robot's battery against the trajectory.
// Usage: node view_browser_test.mjs BINARY SOURCE_DIR NPM_DIR WORK_DIR
//        node view_browser_test.mjs --measure PAGE.html NPM_DIR   (size and load time of a page)
//        node view_browser_test.mjs --screenshot PAGE.html NPM_DIR OUT.png [ROBOT]   (the README's picture)
// Exit 77 (ctest: skipped) with the reason when Chromium, puppeteer-core or three.js is missing.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import test from 'node:test';
import zlib from 'node:zlib';

const CHROMIUM = process.env.BATTSWARM_CHROMIUM || '/usr/bin/chromium';
// platform notes: SwiftShader WebGL 2 headless; --no-sandbox because the tests may run as root
const CHROMIUM_ARGS = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1280,800'];

function skip(why) {
  console.log(`SKIP: ${why}`);
  process.exit(77);
}

function loadPuppeteer(npmDir) {
  if (!fs.existsSync(CHROMIUM)) skip(`no Chromium at ${CHROMIUM} (scripts/install-deps.sh installs Debian's chromium)`);
  try {
    return createRequire(path.join(path.resolve(npmDir), 'package.json'))('puppeteer-core');
  } catch (e) {
    skip(`no puppeteer-core in ${npmDir}/node_modules (the build runs npm ci there when npm is found): ${e.message}`);
  }
}

// --- trajectory.bin, read here from docs/formats.md: the page must agree with the file ---
function readTrajectory(file) {
  const b = fs.readFileSync(file);
  assert.equal(b.toString('latin1', 0, 7), 'BSWTRAJ');
  const robots = b.readUInt32LE(12), methodLen = b.readUInt16LE(24);
  let off = 26 + methodLen;
  const records = [];
  while (b.readUInt32LE(off) === 0x50414e53) {
    const payload = b.readUInt32LE(off + 4);
    let p = off + 8;
    const rec = { tick: Number(b.readBigInt64LE(p)), time: b.readDoubleLE(p + 8), r: b.readInt32LE(p + 16), alive: b.readInt32LE(p + 20) };
    const R = b.readUInt32LE(p + 32), Q = b.readUInt32LE(p + 36);
    p += 40;
    rec.robots = [];
    for (let i = 0; i < R; ++i, p += 26)
      rec.robots.push({ x: b.readFloatLE(p), y: b.readFloatLE(p + 4), state: b.readUInt8(p + 20), carrying: b.readUInt8(p + 21) & 1,
                        battery: b.readUInt16LE(p + 22) / 65535 });
    rec.resources = [];
    for (let j = 0; j < Q; ++j, p += 13) rec.resources.push({ x: b.readFloatLE(p), y: b.readFloatLE(p + 4) });
    records.push(rec);
    off += 8 + payload + 4;
  }
  assert.equal(b.readUInt32LE(off), 0x454e4f44, 'end record after the records');
  assert.equal(records[0].robots.length, robots);
  return records;
}

function readCsv(file) {
  const [head, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const names = head.split(',');
  return rows.map((line) => Object.fromEntries(line.split(',').map((v, i) => [names[i], v])));
}

// the state colours from their one definition, sim/state_palette.h
function readPalette(sourceDir) {
  const h = fs.readFileSync(path.join(sourceDir, 'sim/state_palette.h'), 'utf8');
  const named = {};
  for (const m of h.matchAll(/(k\w+)\{0x([0-9A-Fa-f]{2}), 0x([0-9A-Fa-f]{2}), 0x([0-9A-Fa-f]{2})\}/g))
    named[m[1]] = [m[2], m[3], m[4]].map((x) => parseInt(x, 16));
  const list = h.slice(h.indexOf('kStateColors'));
  const order = [...list.slice(0, list.indexOf('};')).matchAll(/okabe_ito_srgb::(k\w+)/g)].map((m) => named[m[1]]);
  assert.equal(order.length, 7, 'seven state colours in sim/state_palette.h');
  return order;
}

// --- a PNG screenshot's pixels (8-bit RGB or RGBA, as Chromium writes them) ---
function decodePng(buf) {
  let off = 8, width = 0, height = 0, channels = 0;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off), type = buf.toString('latin1', off + 4, off + 8), data = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0), height = data.readUInt32BE(4);
      assert.equal(data[8], 8, 'an 8-bit PNG');
      channels = { 2: 3, 6: 4 }[data[9]];
      assert.ok(channels, `PNG colour type ${data[9]}`);
    } else if (type === 'IDAT') idat.push(data);
    off += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat)), stride = width * channels, px = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)], src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? px[y * stride + x - channels] : 0, b = y ? px[(y - 1) * stride + x] : 0,
            c = x >= channels && y ? px[(y - 1) * stride + x - channels] : 0;
      let v = src[x];
      if (f === 1) v += a;
      else if (f === 2) v += b;
      else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      px[y * stride + x] = v & 255;
    }
  }
  return { width, height, at: (x, y) => { const i = Math.round(y) * stride + Math.round(x) * channels; return [px[i], px[i + 1], px[i + 2]]; } };
}

const colourDistance = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

async function openPage(puppeteer, file) {
  const browser = await puppeteer.launch({ executablePath: CHROMIUM, headless: true, args: CHROMIUM_ARGS });
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800, deviceScaleFactor: 1 });
  const problems = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warn') problems.push(`console ${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  // offline: anything but the file itself and data/blob URLs is refused and counted
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const u = r.url();
    if (u.startsWith('file:') || u.startsWith('data:') || u.startsWith('blob:')) r.continue();
    else requests.push(u), r.abort();
  });
  const t0 = Date.now();
  await page.goto('file://' + path.resolve(file), { waitUntil: 'load', timeout: 120000 });
  await page.waitForFunction(() => window.battswarmView, { timeout: 120000 });
  const loadMs = Date.now() - t0;
  return { browser, page, problems, requests, loadMs };
}

if (process.argv[2] === '--measure') {
  const [, , , file, npmDir] = process.argv;
  const { browser, page, problems, loadMs } = await openPage(loadPuppeteer(npmDir), file);
  const v = await page.evaluate(() => ({ frames: battswarmView.frames, robots: battswarmView.meta.robots.length, script: battswarmView.loadMs }));
  console.log(`${file}: ${(fs.statSync(file).size / 1e6).toFixed(2)} MB, ${v.robots} robots, ${v.frames} samples, ` +
              `loaded in ${loadMs} ms (script ${v.script.toFixed(0)} ms)${problems.length ? '; ' + problems.join('; ') : ''}`);
  await browser.close();
  process.exit(problems.length ? 1 : 0);
}

// the README's picture: the demo run halfway, one robot followed with its panel and trail
if (process.argv[2] === '--screenshot') {
  const [, , , file, npmDir, out, id] = process.argv;
  const { browser, page, problems } = await openPage(loadPuppeteer(npmDir), file);
  await page.setViewport({ width: 1200, height: 700, deviceScaleFactor: 1 });
  await page.evaluate((id) => {
    const v = battswarmView;
    document.getElementById('follow').checked = false;
    v.overview();
    v.camera.position.lerp(v.controls.target, 0.35);  // closer than the overview: robots show
    v.controls.update();
    v.seek(v.frames / 2), v.select(id), v.render();
  }, +(id || 0));
  await page.screenshot({ path: out });
  await browser.close();
  process.exit(problems.length ? 1 : 0);
}

const [, , binary, sourceDir, npmDir, workDir] = process.argv;
const puppeteer = loadPuppeteer(npmDir);
if (!/three\.js \d/.test(execFileSync(binary, ['--version'], { encoding: 'utf8' })))
  skip('this battswarm was built without three.js (no npm at build time)');
fs.rmSync(workDir, { recursive: true, force: true });
fs.mkdirSync(workDir, { recursive: true });
const run = path.join(workDir, 'run'), html = path.join(workDir, 'run.html');
// a short real run: the demo's 16 robots for 300 s, long enough that rounds end and states mix
execFileSync(binary, ['run', path.join(sourceDir, 'configs/demo.yaml'), '-o', run, '--quiet', 'stop.time_limit_s=300',
                      'render.video=false', 'render.frames_at_s=[]', 'render.stride_s=0.5'], { stdio: 'inherit' });
const printed = execFileSync(binary, ['view', run, '-o', html], { encoding: 'utf8' });
const traj = readTrajectory(path.join(run, 'trajectory.bin'));
const series = readCsv(path.join(run, 'timeseries.csv'));
const palette = readPalette(sourceDir);

test('view prints what it wrote and the page states its size', () => {
  const size = fs.statSync(html).size;
  assert.match(printed, new RegExp(`^${html.replace(/[.*+?^${}()|[\]\\/]/g, '\\$&')}: ${(size / 1e6).toFixed(1)} MB, 16 robots, ${traj.length} of ${traj.length} samples \\(every 0\\.5 s\\), three\\.js \\d`));
  const text = fs.readFileSync(html, 'utf8');
  assert.match(text, new RegExp(`"page_bytes":" *${size}"`), 'the size the page states is its size');
  assert.doesNotMatch(text, /<script[^>]+src=|<link[^>]+href=|https?:\/\/(?!www\.w3\.org)[a-z]/i, 'nothing loaded from elsewhere');
});

test('the page in Chromium: offline, no errors, robots drawn where trajectory.bin puts them, in their colours', async () => {
  const { browser, page, problems, requests, loadMs } = await openPage(puppeteer, html);
  try {
    console.log(`# loaded ${(fs.statSync(html).size / 1e6).toFixed(2)} MB in ${loadMs} ms`);
    const meta = await page.evaluate(() => battswarmView.meta);
    assert.equal(meta.frames, traj.length);
    assert.deepEqual(meta.palette, palette, 'the page has the palette of sim/state_palette.h');
    // the top view at one key
    await page.keyboard.press('t');
    const capZ = await page.evaluate(() => battswarmView.capHeight);
    const rr = meta.robot_radius, rs = meta.resource_size, ar = meta.arena;
    // the nest lamp (a sphere of 0.08 m above the nest centre) hides what is under it in perspective
    const lamp = await page.evaluate((x, y, z) => battswarmView.project(x, y, z), ar.nest_x, ar.nest_y, ar.light_height);
    const lampEdge = await page.evaluate((x, y, z) => battswarmView.project(x, y, z), ar.nest_x + 0.08, ar.nest_y, ar.light_height);
    const lampPx = Math.hypot(lampEdge[0] - lamp[0], lampEdge[1] - lamp[1]) + 2;
    let checked = 0;
    for (const f of [0, Math.floor(traj.length / 2), traj.length - 1]) {
      await page.evaluate((f) => { battswarmView.seek(f); battswarmView.render(); }, f);
      assert.equal(await page.evaluate(() => battswarmView.time()), traj[f].time);
      const shot = await page.screenshot({ type: 'png', path: path.join(workDir, `frame_${f}.png`) });
      const img = decodePng(shot);
      const rec = traj[f];
      const states = new Set();
      for (const [id, b] of rec.robots.entries()) {
        // a carried or nearby cube may cover the disc's centre: those robots are not judged
        if (b.carrying || rec.resources.some((q) => Math.hypot(q.x - b.x, q.y - b.y) < rr + rs)) continue;
        const [px, py] = await page.evaluate((x, y, z) => battswarmView.project(x, y, z), b.x, b.y, capZ);
        if (Math.hypot(px - lamp[0], py - lamp[1]) <= lampPx) continue;
        const got = img.at(px, py);
        assert.ok(colourDistance(got, palette[b.state]) <= 12,
                  `t=${rec.time} s robot ${id} at (${b.x.toFixed(3)}, ${b.y.toFixed(3)}) -> pixel (${px.toFixed(1)}, ${py.toFixed(1)}): ` +
                  `got rgb(${got}), expected its state ${b.state}'s rgb(${palette[b.state]})`);
        states.add(b.state), ++checked;
      }
      // the floor far from every robot and cube is not drawn in a state's colour
      const free = [[6, 1], [6, 5], [4, 1.5], [8, 4.5]].find(([x, y]) => rec.robots.every((b) => Math.hypot(b.x - x, b.y - y) > 0.3) &&
                                                              rec.resources.every((q) => Math.hypot(q.x - x, q.y - y) > 0.3));
      const [fx, fy] = await page.evaluate((x, y) => battswarmView.project(x, y, 0), ...free);
      for (const c of palette) assert.ok(colourDistance(img.at(fx, fy), c) > 30, `floor at (${free}) drawn rgb(${img.at(fx, fy)})`);
      if (f > 0) assert.ok(states.size >= 1);
    }
    assert.ok(checked >= 30, `robots judged in the three screenshots: ${checked}`);
    assert.deepEqual(problems, [], 'no console errors');
    assert.deepEqual(requests, [], 'no network requests');
  } finally {
    await browser.close();
  }
});

test('scrubbing to a time shows the r of timeseries.csv; a clicked robot shows its battery', async () => {
  const { browser, page, problems } = await openPage(puppeteer, html);
  try {
    await page.evaluate(() => battswarmView.topView());
    // drag the scrubber like a user: a click at 70% of its width
    const box = await (await page.$('#scrub')).boundingBox();
    await page.mouse.click(box.x + 0.7 * box.width, box.y + box.height / 2);
    let f = await page.evaluate(() => battswarmView.frame());
    assert.ok(Math.abs(f - 0.7 * (traj.length - 1)) < 0.05 * traj.length, `frame ${f} after a click at 70%`);
    // samples are every 0.5 s, timeseries.csv's rows every second: step to a sample it has
    const ticks = new Set(series.map((r) => +r.tick));
    for (let n = 0; n < 2 && !ticks.has(traj[f].tick); ++n) {
      await page.keyboard.press('ArrowRight');
      f = await page.evaluate(() => battswarmView.frame());
    }
    const hud = await page.evaluate(() => battswarmView.hud());
    const t = traj[f].time;
    const row = series.filter((r) => +r.time_s <= t + 1e-9).pop();
    assert.equal(+row.tick, traj[f].tick, `timeseries.csv has a row at the sample's tick ${traj[f].tick}`);
    assert.equal(hud.r, row.resources_collected, `r shown at t=${t} s`);
    assert.equal(hud.r, String(traj[f].r));
    assert.equal(hud.time, t.toFixed(1) + ' s');
    assert.equal(hud.energy_in, (+row.energy_in).toFixed(4));
    assert.equal(hud.alive, `${traj[f].alive} / 16`);
    assert.ok(traj[f].r > 0, 'the run collected something by then');

    // click the robot that stands furthest from the others
    const rec = traj[f];
    const lonely = rec.robots.map((b, id) => [id, Math.min(...rec.robots.map((o, j) => (j === id ? 1e9 : Math.hypot(o.x - b.x, o.y - b.y))))])
      .sort((a, b) => b[1] - a[1])[0][0];
    const capZ = await page.evaluate(() => battswarmView.capHeight);
    const [px, py] = await page.evaluate((x, y, z) => battswarmView.project(x, y, z), rec.robots[lonely].x, rec.robots[lonely].y, capZ);
    await page.mouse.click(px, py);
    assert.equal(await page.evaluate(() => battswarmView.selected()), lonely, `clicked robot ${lonely}`);
    const panel = await page.evaluate(() => battswarmView.panel());
    assert.equal(panel.battery, rec.robots[lonely].battery.toFixed(4), `robot ${lonely}'s battery at t=${t} s`);
    const rounds = readCsv(path.join(run, 'rounds.csv')).filter((r) => +r.robot === lonely);
    assert.equal(panel.rounds, rounds.length, 'its rounds from rounds.csv');
    // step one frame: the panel follows the trajectory
    await page.keyboard.press('ArrowRight');
    assert.equal(await page.evaluate(() => battswarmView.frame()), f + 1);
    assert.equal((await page.evaluate(() => battswarmView.panel())).battery, traj[f + 1].robots[lonely].battery.toFixed(4));
    // typing an id follows that robot
    await page.click('#robot-id', { clickCount: 3 });
    await page.keyboard.type('3');
    await page.keyboard.press('Enter');
    assert.equal(await page.evaluate(() => battswarmView.selected()), 3);
    assert.equal((await page.evaluate(() => battswarmView.panel())).battery, traj[f + 1].robots[3].battery.toFixed(4));
    await page.screenshot({ path: path.join(workDir, 'inspect.png') });

    // the wheel zooms: the camera comes closer to its target
    const distance = () => page.evaluate(() => battswarmView.camera.position.distanceTo(battswarmView.controls.target));
    const far = await distance();
    await page.mouse.move(400, 300);
    await page.mouse.wheel({ deltaY: -400 });
    assert.ok((await distance()) < far * 0.95, 'the wheel zooms in');
    // play runs the timeline forward (at 1000x the 300 s run takes 0.3 s; at 100x, 3 s); pause stops it
    await page.select('#speed', '100');
    await page.evaluate(() => battswarmView.seek(0));
    await page.click('#play');
    await page.waitForFunction(() => battswarmView.frame() >= 10, { timeout: 20000 });
    await page.click('#play');
    const played = await page.evaluate(() => battswarmView.frame());
    assert.ok(played < traj.length - 1, `paused before the end (frame ${played})`);
    await new Promise((done) => setTimeout(done, 300));
    assert.equal(await page.evaluate(() => battswarmView.frame()), played, 'paused');
    assert.deepEqual(problems, [], 'no console errors');
  } finally {
    await browser.close();
  }
});
