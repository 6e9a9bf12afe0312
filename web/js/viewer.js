// The viewer page: the scene and the state from the server drawn by SceneView and Plots, a status
// line, and the controls sent back as "control" messages (docs/protocol.md).
import { Connection } from './connection.js';
import { SceneView } from './scene_view.js';
import { Plots } from './plots.js';

const $ = (id) => document.getElementById(id);
const view = new SceneView($('scene'));
const plots = new Plots($('plots'));

// what the page has seen, for its status line and for the browser tests (tests/web)
const stats = {
  scenes: 0, states: 0, renders: 0, renderFps: 0, stateHz: 0, errors: [], connects: 0,
  last: null, recordings: [],
};
window.kwViewer = { stats, plots, view };

let stateCount = 0, renderCount = 0, rateSince = performance.now();
let latest = null;  // the newest state, drawn at the next animation frame

function setRecordings(names, source) {
  const select = $('recording');
  const key = names.join(',');
  if (select.dataset.key !== key) {
    select.dataset.key = key;
    select.replaceChildren(...names.map((n) => new Option(n, n)));
  }
  // the entry that is playing now: "routine:mixed" -> "mixed", a file -> its name
  const playing = source === 'ws' ? 'live' : (source || '').split(':').pop().split('/').pop();
  if (names.includes(playing)) select.value = playing;
  stats.recordings = names;
}

const connection = new Connection({
  onStatus(connected, detail) {
    $('connection').textContent = detail;
    $('connection').className = connected ? 'good' : 'bad';
    if (connected) stats.connects += 1;
  },
  onMessage(msg) {
    if (msg.type === 'scene') {
      stats.scenes += 1;
      view.setScene(msg);
      setRecordings(msg.recordings || [], msg.source);
    } else if (msg.type === 'state') {
      stats.states += 1;
      stateCount += 1;
      stats.last = msg;
      latest = msg;
      plots.add(msg);
    } else if (msg.type === 'error') {
      stats.errors.push(msg);
      $('reply').textContent = `server: ${msg.code}: ${msg.message}`;
    }
  },
});

// A chooser that shows what the server reports (the game it plays, also one started with
// `kw play --game`; the controller in use): it follows every state, except while the user is
// choosing in it, and after a choice it shows that choice until the server's state agrees (or 3 s
// pass, when the server's value wins again). Being focused is not choosing: a chooser the user
// picked from keeps the focus, and must still follow a game the server changes afterwards.
function serverChooser(select, onChoice) {
  let choosingSince = null;  // the user opened it (pointer or key), not yet chosen or left
  let pending = null, pendingSince = 0;
  const choosing = () => choosingSince !== null && performance.now() - choosingSince < 10000;
  select.addEventListener('pointerdown', () => { choosingSince = performance.now(); });
  select.addEventListener('keydown', () => { choosingSince = performance.now(); });
  select.addEventListener('blur', () => { choosingSince = null; });
  select.addEventListener('change', () => {
    choosingSince = null;
    pending = select.value;
    pendingSince = performance.now();
    onChoice(select.value);
  });
  return {
    show(value) {
      if (pending !== null && (value === pending || performance.now() - pendingSince > 3000)) pending = null;
      if (!choosing() && pending === null && select.value !== value) select.value = value;
    },
  };
}
const gameChooser = serverChooser($('game'), (name) => send('game', { name }));
const controllerChooser = serverChooser($('controller'), (controller) => send('controller', { controller }));

function statusLine(s) {
  const h = s.input_health || {};
  const f = (v, d = 1) => (typeof v === 'number' ? v.toFixed(d) : '—');
  return [
    `t ${f(s.time, 1)} s`,
    `sim ${f(s.fps, 1)} poses/s (×${f(s.realtime_factor, 2)} real time)`,
    `view ${f(stats.renderFps, 0)} fps, state ${f(stats.stateHz, 0)} Hz`,
    `falls ${s.falls}`,
    s.paused ? 'PAUSED' : s.controller,
    `input ${h.source}: ${h.tracking ? 'tracking' : 'not tracking'}, ${h.frames} frames, ` +
      `${h.reused} reused, ${h.rejected} rejected, age ${f(h.age, 2)} s`,
    ...(s.game ? [`${s.game.name}: ` +
      Object.entries(s.game.score).map(([k, v]) => `${k} ${v}`).join(', ')] : []),
  ].join(' · ');
}

function frame() {
  requestAnimationFrame(frame);
  if (latest) {
    view.setState(latest);
    $('status').textContent = statusLine(latest);
    $('pause').textContent = latest.paused ? 'resume' : 'pause';
    controllerChooser.show(latest.controller);
    gameChooser.show(latest.game ? latest.game.name : 'none');  // "none" without a game
    latest = null;
  }
  view.render();
  plots.draw();
  stats.renders += 1;
  renderCount += 1;
  const now = performance.now();
  if (now - rateSince >= 1000) {
    stats.renderFps = (renderCount * 1000) / (now - rateSince);
    stats.stateHz = (stateCount * 1000) / (now - rateSince);
    renderCount = stateCount = 0;
    rateSince = now;
  }
}
requestAnimationFrame(frame);

// controls
function send(command, fields) {
  $('reply').textContent = connection.control(command, fields) ? '' : 'not connected';
}
$('pause').onclick = () => send(stats.last && stats.last.paused ? 'resume' : 'pause');
$('reset').onclick = () => send('reset');
$('push-direction').oninput = (e) => { $('push-direction-out').textContent = `${e.target.value}°`; };
$('push').onclick = () => send('push', {
  direction_deg: Number($('push-direction').value), force_n: Number($('push-force').value),
  duration_s: 0.2,
});
$('recording').onchange = (e) => send('recording', { name: e.target.value });
// boxes and guns: F fires the right gun, D the left (docs/protocol.md, "fire")
window.addEventListener('keydown', (e) => {
  if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
  if (e.key === 'f' || e.key === 'd') send('fire', { hand: e.key === 'f' ? 'right' : 'left' });
});
