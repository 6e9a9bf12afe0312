// The viewer and the webcam page in a real browser (issue 6): Debian's chromium driven by
// playwright-core, against `kinectwalker play --serve` started here.
//   node tests/web/browser_test.mjs --binary BUILD/src/app/kinectwalker [--screenshot FILE.png]
//                                   [--only viewer|webcam]
// Exits 0 when every check passed, 1 on a failure, 77 (ctest's SKIP) when chromium or the
// npm packages are missing. Each check prints one line: ok / FAIL, what it measured.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, '../..');
const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1] && !all[i + 1].startsWith('--') ? all[i + 1] : true]);
  return acc;
}, []));
const CHROMIUM = process.env.KW_CHROMIUM || '/usr/bin/chromium';
const VIDEO = path.join(root, 'tests/data/web/person_arms.mjpeg');

function skip(why) {
  console.log(`SKIP: ${why}`);
  process.exit(77);
}
if (!fs.existsSync(CHROMIUM)) skip(`${CHROMIUM} is missing (apt-get install chromium, or ./kw test installs it)`);
if (!fs.existsSync(path.join(root, 'node_modules/playwright-core')))
  skip('node_modules/playwright-core is missing (./kw sets it up with npm ci)');
if (!fs.existsSync(path.join(root, 'web/vendor/versions.json')))
  skip('web/vendor is missing (./kw sets it up with tools/web/vendor.sh)');
const binary = args.binary || path.join(root, 'build/src/app/kinectwalker');
if (!fs.existsSync(binary)) { console.log(`FAIL: no ${binary}`); process.exit(1); }
const { chromium } = await import(path.join(root, 'node_modules/playwright-core/index.mjs'));

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
async function until(what, fn, timeoutMs = 15000) {
  const t0 = Date.now();
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}`);
    await sleep(100);
  }
}

// `kinectwalker play ...`; resolves with {proc, url} once it serves
function startServer(playArgs) {
  return new Promise((resolve, reject) => {
    const proc = spawn(binary, ['play', ...playArgs], { stdio: ['ignore', 'pipe', 'pipe'] });
    let err = '';
    proc.stdout.on('data', () => {});
    proc.stderr.on('data', (d) => {
      err += d;
      const m = err.match(/\[kw\] serving (http:\/\/\S+)/);
      if (m && !proc.url) { proc.url = m[1]; resolve(proc); }
    });
    proc.on('exit', (code) => { if (!proc.url) reject(new Error(`play exited ${code}: ${err}`)); });
  });
}
function stop(proc) {
  return new Promise((r) => { if (proc.exitCode !== null) return r(); proc.on('exit', r); proc.kill('SIGTERM'); });
}

async function launch(extra = []) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'kw-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, headless: true, viewport: { width: 1280, height: 720 },
    args: ['--headless', '--no-sandbox', '--enable-unsafe-swiftshader', '--disable-gpu', '--disable-quic',
      '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync', ...extra],
  });
  context.profile = profile;
  return context;
}
async function close(context) {
  await context.close();
  fs.rmSync(context.profile, { recursive: true, force: true });
}
function watchConsole(page, into) {
  page.on('console', (m) => { if (m.type() === 'error') into.push(m.text()); });
  page.on('pageerror', (e) => into.push(e.message));
}

// the 3-D canvas's pixels as rendered now, with the character shown or hidden; the camera stays
// where it is between the two, so the difference is the character alone
const grabCharacterMask = () => {
  const { view } = window.kwViewer;
  const gl = view.renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const grab = () => {
    view.renderer.render(view.scene, view.camera);
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  };
  const withIt = grab();
  view.character.visible = false;
  const without = grab();
  view.character.visible = true;
  const mask = new Uint8Array(w * h);
  let count = 0;
  for (let i = 0; i < w * h; ++i) {
    const d = Math.abs(withIt[4 * i] - without[4 * i]) + Math.abs(withIt[4 * i + 1] - without[4 * i + 1]) +
      Math.abs(withIt[4 * i + 2] - without[4 * i + 2]);
    if (d > 30) { mask[i] = 1; count += 1; }
  }
  // where the character stands: the middle third of the view
  let middle = 0;
  for (let y = Math.floor(h / 3); y < (2 * h) / 3; ++y)
    for (let x = Math.floor(w / 3); x < (2 * w) / 3; ++x) middle += mask[y * w + x];
  return { w, h, count, middle, mask: Array.from(mask) };
};

async function viewerChecks() {
  // the mixed routine, looped, paced in real time; a smoke table so the controller switch can act
  const table = await smokeTable();
  const server = await startServer(['--input', 'routine:mixed', '--loop', '--serve', '127.0.0.1:0',
    ...(table ? ['--params', table] : [])]);
  const port = new URL(server.url).port;
  const context = await launch();
  const page = await context.newPage();
  const errors = [];
  watchConsole(page, errors);
  const t0 = Date.now();
  await page.goto(server.url);
  await until('the first states', () => page.evaluate(() => window.kwViewer && window.kwViewer.stats.states > 20 &&
    window.kwViewer.stats.scenes > 0));
  check(true, `page loaded and connected, states streaming (${Date.now() - t0} ms)`);

  // the character is drawn where it stands, and moves
  await sleep(300);
  const a = await page.evaluate(grabCharacterMask);
  check(a.middle > 500, `the character is drawn: ${a.count} pixels differ from the empty scene, ${a.middle} in the middle third`);
  await sleep(700);
  const b = await page.evaluate(grabCharacterMask);
  let moved = 0;
  for (let i = 0; i < a.mask.length; ++i) moved += a.mask[i] !== b.mask[i];
  check(moved > 200, `its pixels move while it walks: ${moved} pixels changed between frames 0.7 s apart`);

  // 60 Hz state, frame rate
  const rates = await page.evaluate(() => ({ fps: window.kwViewer.stats.renderFps, hz: window.kwViewer.stats.stateHz,
    sim: window.kwViewer.stats.last.fps, rtf: window.kwViewer.stats.last.realtime_factor }));
  // the server sends two states per 30 Hz frame (cli.play_serves_states counts them exactly) and
  // keeps only the newest for a client that reads slowly; what reaches a page busy drawing with
  // SwiftShader varies with the machine's load (28–61 Hz measured here, 30.6 Hz at 4 frames/s in
  // a fresh clone beside other tests). A page drawing 15 frames/s or more must see more states
  // than poses; a starved one must still get a live stream, at least one state per two poses
  const wanted = rates.fps >= 15 ? 1.1 * rates.sim : 0.5 * rates.sim;
  check(rates.hz > wanted && rates.sim > 10,
    `states arrive at ${rates.hz.toFixed(1)} Hz for ${rates.sim} poses/s (realtime factor ${rates.rtf}); ` +
    `the page draws ${rates.fps.toFixed(1)} frames/s (SwiftShader; wanted more than ${wanted.toFixed(1)} Hz)`);

  // the plots update
  const plotHash = () => page.evaluate(() => {
    const c = document.getElementById('plots');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 7) h = (h * 31 + d[i]) >>> 0;
    return { h, draws: window.kwViewer.plots.draws, n: window.kwViewer.plots.samples.length };
  });
  const p1 = await plotHash();
  await sleep(500);
  const p2 = await plotHash();
  check(p1.h !== p2.h && p2.draws > p1.draws && p2.n > 30, `the plots update (${p2.draws - p1.draws} redraws in 0.5 s, ${p2.n} samples)`);

  // reset: the biped starts over on the walk (its simulation time starts again)
  const last = () => page.evaluate(() => window.kwViewer.stats.last);
  // a fall also starts the time over: wait until the walk has run a while
  await until('a walk of 2 s', async () => (await last()).time > 2.0, 15000).catch(() => null);
  const before = (await last()).time;
  await page.click('#reset');
  const after = await until('the reset', async () => { const s = await last(); return s.time < before - 0.5 && s; }, 5000)
    .catch(() => null);
  check(after !== null, `reset: the server's simulation time went from ${before.toFixed(2)} s back to ${after ? after.time.toFixed(2) : '?'} s`);

  // the controller switch
  const c0 = (await last()).controller;
  await page.selectOption('#controller', c0 === 'baseline' ? 'parameterized' : 'baseline');
  const c1 = await until('the controller switch', async () => { const s = await last(); return s.controller !== c0 && s.controller; }, 5000)
    .catch(() => null);
  check(c1 !== null, `controller switch: the server reports ${c0} -> ${c1}${table ? '' : ' (no table: cannot switch)'}`);
  if (args.screenshot) {
    await sleep(4000);  // some seconds of plots
    await page.screenshot({ path: args.screenshot });
    console.log(`     screenshot: ${args.screenshot}`);
  }

  // pause and resume
  await page.click('#pause');
  const paused = await until('pause', async () => (await last()).paused, 5000).catch(() => false);
  const t1 = (await last()).time;
  await sleep(400);
  const t2 = (await last()).time;
  await page.click('#pause');
  const resumed = await until('resume', async () => !(await last()).paused, 5000).catch(() => false);
  check(paused && t1 === t2 && resumed, `pause holds the simulation at ${t1} s while states keep coming; resume`);

  // push, game and recording messages are accepted (no error back)
  await page.fill('#push-force', '120');
  await page.click('#push');
  check(await page.inputValue('#game') === 'none' && !(await last()).game,
    `the game chooser shows none while no game is played (${await page.inputValue('#game')})`);
  await page.selectOption('#game', 'stones');
  const stones = await until('the game switch', async () => (await last()).game &&
    (await last()).game.name === 'stones', 5000).catch(() => false);
  check(stones && await page.inputValue('#game') === 'stones',
    `game chooser: the server now plays ${stones ? 'stones' : (await last()).game}, the chooser shows ${await page.inputValue('#game')}`);
  await page.selectOption('#recording', 'wave');
  const src = await until('the recording switch', async () => /wave/.test((await last()).input_health.source) &&
    (await last()).input_health.source, 5000).catch(() => null);
  check(src !== null, `recording chooser: the server now plays ${src}`);

  // the server restarts: the page reconnects by itself. The game chooser keeps the focus of a
  // choice made in it (focused is not choosing: it must still follow the server, below)
  await page.focus('#game');
  await stop(server);
  await sleep(500);
  const again = await startServer(['--input', 'routine:stand', '--loop', '--game', 'boxes',
    '--serve', `127.0.0.1:${port}`]);
  const reconnected = await until('the reconnect', () => page.evaluate(() => window.kwViewer.stats.connects >= 2 &&
    window.kwViewer.stats.last.input_health.source.includes('stand')), 15000).catch(() => false);
  check(reconnected, 'the page reconnects after a server restart and shows the new stream');
  // the game chooser shows the game the server plays (started with --game, not chosen here),
  // although it has had the focus all along
  const focused = await page.evaluate(() => document.activeElement.id);
  const chooser = await until('the game chooser', async () => (await page.inputValue('#game')) === 'boxes',
    5000).catch(() => false);
  check(chooser, `the game chooser shows the server's game (${await page.inputValue('#game')}; focus on #${focused})`);
  await stop(again);
  const serverErrors = await page.evaluate(() => window.kwViewer.stats.errors);
  check(serverErrors.length === 0, `no error replies from the server (${JSON.stringify(serverErrors).slice(0, 200)})`);
  // the reconnect's refused WebSocket attempts are the browser's network log, not the page's errors
  const pageErrors = errors.filter((e) => !/WebSocket connection .* failed|ERR_CONNECTION_REFUSED/.test(e));
  check(pageErrors.length === 0, `no console errors (${pageErrors.slice(0, 3).join(' | ')})`);
  await close(context);
}

// a 3-point parameter table (./kw optimize --grid smoke), made once per build; null if that fails
async function smokeTable() {
  const out = path.join(path.dirname(binary), 'browser_test_smoke_table.json');
  if (fs.existsSync(out)) return out;
  const r = spawnSync(binary, ['optimize', '--grid', 'smoke', '--out', out, '--threads', '2'], { encoding: 'utf8' });
  if (r.status !== 0) { console.log(`     (no smoke table: ${r.stderr.slice(-300)})`); return null; }
  return out;
}

// the angle (deg) of the right upper arm relative to the chest, from a state
function armAngleDeg(state, index) {
  const q = (i) => state.bodies.quat[i];
  const [aw, ax, ay, az] = q(index.chest), [bw, bx, by, bz] = q(index.arm);
  const dot = Math.abs(aw * bw + ax * bx + ay * by + az * bz);
  return (2 * Math.acos(Math.min(1, dot)) * 180) / Math.PI;
}

async function webcamChecks() {
  if (!fs.existsSync(VIDEO)) { check(false, `the test video ${VIDEO} is missing`); return; }
  const server = await startServer(['--input', 'ws', '--serve', '127.0.0.1:0', '--seconds', '240']);
  const context = await launch(['--use-fake-device-for-media-stream', '--use-fake-ui-for-media-stream',
    `--use-file-for-fake-video-capture=${VIDEO}`]);
  const viewer = await context.newPage();
  await viewer.goto(server.url);
  await until('the viewer', () => viewer.evaluate(() => window.kwViewer && window.kwViewer.stats.states > 10 &&
    window.kwViewer.stats.scenes > 0));
  const index = await viewer.evaluate(() => {
    const names = JSON.parse(window.kwViewer.view.sceneKey).map((b) => b.name);
    return { chest: names.indexOf('chest'), arm: names.indexOf('upper_arm_r') };
  });
  // the arm while the biped only walks (no person yet)
  const walking = [];
  for (let i = 0; i < 10; ++i) {
    walking.push(armAngleDeg(await viewer.evaluate(() => window.kwViewer.stats.last), index));
    await sleep(100);
  }
  const page = await context.newPage();
  const errors = [];
  watchConsole(page, errors);
  const t0 = Date.now();
  await page.goto(`${server.url}webcam.html`);
  await until('pose messages', () => page.evaluate(() => window.kwWebcam.stats.sent >= 30), 60000)
    .catch(() => null);
  const w = await page.evaluate(() => window.kwWebcam.stats);
  check(w.sent >= 30, `webcam page: ${w.frames} camera frames, ${w.poses} with a pose, ${w.sent} pose messages sent ` +
    `in ${((Date.now() - t0) / 1000).toFixed(1)} s; ${w.msPerFrame.toFixed(0)} ms per frame, ` +
    `${(1000 / w.msPerFrame).toFixed(1)} poses/s (BlazePose ${w.model} at ${w.input} px, ${w.backend})`);
  // the server takes them: calibrated, then the person's arms on the biped
  const copying = await until('the biped copying', () => viewer.evaluate(() => {
    const s = window.kwViewer.stats.last;
    return s.input_health.frames > 30 && s.input.present && s.input_health.tracking && s;
  }), 30000).catch(() => null);
  check(copying !== null, `the server receives them: ${copying ? copying.input_health.frames : 0} input frames, tracking`);
  // over the video's arm raise (it loops every 7.2 s): the largest change from the walking arm
  const mean = (v) => v.reduce((sum, x) => sum + x, 0) / v.length;
  const walkingMean = mean(walking);
  let largest = 0;
  for (let i = 0; i < 40 && largest < 60; ++i) {
    const s = await viewer.evaluate(() => window.kwViewer.stats.last);
    largest = Math.max(largest, Math.abs(armAngleDeg(s, index) - walkingMean));
    await sleep(100);
  }
  check(largest > 45, `the biped's right arm follows the video: ${walkingMean.toFixed(0)} deg from the chest ` +
    `while walking, up to ${largest.toFixed(0)} deg away from that while copying`);
  // the page's own choice of model after its first frames (the lite one where the full one runs
  // under 15 poses/s)
  const chosen = await until('the model chosen', () => page.evaluate(() =>
    window.kwWebcam.stats.frames >= 60 && window.kwWebcam.stats), 30000).catch(() => null);
  check(chosen !== null, `webcam page, its model chosen: BlazePose ${chosen ? chosen.model : '?'}, ` +
    `${chosen ? (1000 / chosen.msPerFrame).toFixed(1) : '?'} poses/s over its last frames`);
  await page.close();
  // what the lighter settings cost: their joint angles against the full model's at the camera's
  // own size on the same frames, and the rate of that full setting
  const settings = async (query, done) => {
    const p = await context.newPage();
    watchConsole(p, errors);
    await p.goto(`${server.url}webcam.html?${query}`);
    const st = await until(query, () => p.evaluate(done), 90000).catch(() => null);
    await p.close();
    return st;
  };
  for (const query of ['model=lite&compare=full']) {
    const st = await settings(query, () =>
      (window.kwWebcam.stats.quality?.frames ?? 0) >= 40 && window.kwWebcam.stats);
    const q = st && st.quality;
    const joints = q ? Object.entries(q.perJoint).map(([k, v]) => `${k} ${v.toFixed(1)}`).join(', ') : '';
    check(q !== null, `BlazePose ${st ? st.model : '?'} at ${st ? st.input : '?'} px against full at the camera's size on ` +
      `the same ${q ? q.frames : 0} frames: joint angles ${q ? q.meanDeg.toFixed(1) : '?'} deg apart on ` +
      `average (${joints})`);
  }
  for (const query of ['model=full', 'model=lite', 'model=full&threads=0', 'model=lite&threads=0']) {
    const f = await settings(query, () => window.kwWebcam.stats.frames >= 30 &&
      window.kwWebcam.stats.msPerFrame > 0 && window.kwWebcam.stats);
    check(f !== null, `BlazePose ${f ? f.model : '?'}: ${f ? f.msPerFrame.toFixed(0) : '?'} ms per frame, ` +
      `${f ? (1000 / f.msPerFrame).toFixed(1) : '?'} poses/s (${f ? f.backend : ''})`);
  }
  const pageErrors = errors.filter((e) => !/WebSocket connection .* failed/.test(e));
  check(pageErrors.length === 0, `webcam page: no console errors (${pageErrors.slice(0, 3).join(' | ')})`);
  await close(context);
  await stop(server);
}

const t0 = Date.now();
try {
  if (args.only !== 'webcam') await viewerChecks();
  if (args.only !== 'viewer') await webcamChecks();
} catch (e) {
  check(false, e.stack || String(e));
}
console.log(`${failures ? 'FAILED' : 'passed'} in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
process.exit(failures ? 1 : 0);
