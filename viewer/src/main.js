// MotionPyramid trajectory viewer: builds the page (canvas, controls, channel plot, error box),
// loads embedded trajectories or files from the picker / drag-and-drop, and plays them.
import * as THREE from 'three';
import { parseTrajectory } from './trajectory.js';
import { Actor, makeStage } from './scene.js';
import { ChannelPlot } from './plot.js';

const SPACING = 1.5;  // m between side-by-side actors (and between the columns of a grid)
const ROW_SPACING = 2.5;  // m between the rows of a grid

// The grid's column count: `mpyr view --columns N` writes <meta name="mpyr-columns" content="N">;
// without it every trajectory is a row of its envs.
function pageColumns() {
  const meta = document.querySelector('meta[name="mpyr-columns"]');
  const n = meta ? Number(meta.getAttribute('content')) : 0;
  return Number.isInteger(n) && n > 0 ? n : 0;
}

const css = `
body { margin: 0; font: 13px system-ui, sans-serif; background: #f4f4f2; color: #222; }
#mpyr-main { display: flex; flex-direction: column; height: 100vh; }
#mpyr-canvas { flex: 1; min-height: 200px; width: 100%; display: block; }
#mpyr-controls { display: flex; gap: 10px; align-items: center; padding: 6px 10px; background: #fff; border-top: 1px solid #ccc; flex-wrap: wrap; }
#mpyr-slider { flex: 1; min-width: 200px; }
#mpyr-plot { height: 110px; width: 100%; display: block; background: #fff; border-top: 1px solid #ddd; }
#mpyr-error { display: none; padding: 10px 14px; background: #fde8e8; color: #8a1010; border-bottom: 1px solid #e0a0a0; white-space: pre-wrap; font-family: monospace; }
#mpyr-drop { position: fixed; inset: 0; display: none; align-items: center; justify-content: center; background: rgba(40,80,160,.25); font-size: 24px; pointer-events: none; }
#mpyr-info { color: #555; }
#mpyr-view { position: relative; flex: 1; min-height: 200px; display: flex; }
#mpyr-labels { position: absolute; inset: 0; pointer-events: none; overflow: hidden; }
.mpyr-label { position: absolute; transform: translate(-50%, -100%); font-size: 11px; background: rgba(255,255,255,.75); padding: 0 3px; border-radius: 2px; white-space: nowrap; }
`;

function element(tag, attributes = {}, text = '') {
  const e = document.createElement(tag);
  Object.entries(attributes).forEach(([k, v]) => e.setAttribute(k, v));
  if (text) e.textContent = text;
  return e;
}

function buildPage() {
  document.head.appendChild(element('style', {}, css));
  const main = element('div', { id: 'mpyr-main' });
  const error = element('div', { id: 'mpyr-error', role: 'alert' });
  const canvas = element('canvas', { id: 'mpyr-canvas' });
  const controls = element('div', { id: 'mpyr-controls' });
  const play = element('button', { id: 'mpyr-play' }, 'Play');
  const slider = element('input', { id: 'mpyr-slider', type: 'range', min: '0', max: '0', value: '0', step: '1' });
  const time = element('span', { id: 'mpyr-time' }, 't = 0.00 s');
  const speed = element('select', { id: 'mpyr-speed' });
  for (const s of ['0.25', '0.5', '1', '2', '4']) speed.appendChild(element('option', s === '1' ? { value: s, selected: '' } : { value: s }, `${s}x`));
  const layout = element('select', { id: 'mpyr-layout' });
  const grid = pageColumns() > 0;
  layout.appendChild(element('option', grid ? { value: 'side' } : { value: 'side', selected: '' }, 'side by side'));
  layout.appendChild(element('option', grid ? { value: 'grid', selected: '' } : { value: 'grid' }, 'grid'));
  layout.appendChild(element('option', { value: 'overlay' }, 'overlaid'));
  const followLabel = element('label', {}, ' follow root');
  const follow = element('input', { id: 'mpyr-follow', type: 'checkbox', checked: '' });
  followLabel.prepend(follow);
  const open = element('input', { id: 'mpyr-file', type: 'file', multiple: '', accept: '.traj' });
  const info = element('span', { id: 'mpyr-info' });
  controls.append(play, slider, time, speed, layout, followLabel, open, info);
  const plot = element('canvas', { id: 'mpyr-plot' });
  const view = element('div', { id: 'mpyr-view' });
  const labels = element('div', { id: 'mpyr-labels' });
  view.append(canvas, labels);
  main.append(error, view, controls, plot);
  const drop = element('div', { id: 'mpyr-drop' }, 'Drop .traj files');
  document.body.append(main, drop);
  return { error, canvas, labels, play, slider, time, speed, layout, follow, open, info, plot, drop };
}

function base64Bytes(text) {
  const binary = atob(text.replace(/\s+/g, ''));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

function start() {
  const ui = buildPage();
  const state = { actors: [], trajectories: [], time: 0, playing: false, duration: 0, dt: 1 / 30, last: null };
  window.__mpyr = state;  // for the browser tests and the console
  state.status = 'loading';

  const showError = (message) => {
    ui.error.textContent = message;
    ui.error.style.display = message ? 'block' : 'none';
  };

  let stage;
  try {
    stage = makeStage(ui.canvas);
  } catch (e) {
    showError(`This browser cannot draw WebGL, so the 3D view is unavailable: ${e.message}`);
    state.status = 'error';
    return;
  }
  const plot = new ChannelPlot(ui.plot);

  // Actor i's place: a row along -y (side by side), rows of `columns` actors along +x stacked
  // away from the camera along +y (grid: --columns, or each trajectory a row of its envs), or all
  // at the origin (overlaid).
  const arrange = () => {
    const mode = ui.layout.value;
    const columns = pageColumns();
    let row = 0, column = 0, previous = null;
    state.actors.forEach((a, i) => {
      if (mode === 'grid') {
        if (columns > 0) { row = Math.floor(i / columns); column = i % columns; }
        else if (previous !== null && a.traj !== previous) { row += 1; column = 0; }
        previous = a.traj;
        a.shift.set(column * SPACING, row * ROW_SPACING, 0);
        a.gridCell = [row, column];
        if (columns === 0) column += 1;
      } else {
        a.shift.set(0, mode === 'side' ? -i * SPACING : 0, 0);
        a.gridCell = [0, mode === 'side' ? i : 0];
      }
    });
    ui.labels.replaceChildren(...state.actors.map((a) => element('div', { class: 'mpyr-label' }, a.traj.envLabels[a.env] || '')));
    state.cells = state.actors.map((a) => a.gridCell);
  };

  const setTrajectories = (trajectories) => {
    state.actors.forEach((a) => [...a.bodies, ...a.ghosts.flat(), ...a.objects].forEach((m) => stage.scene.remove(m)));
    state.trajectories = trajectories;
    state.actors = [];
    for (const t of trajectories) for (let e = 0; e < t.envCount; e++) state.actors.push(new Actor(t, e, stage.scene));
    arrange();
    state.dt = Math.min(...trajectories.map((t) => t.frameDt || 1 / 30));
    state.duration = Math.max(...trajectories.map((t) => (t.frameCount - 1) * (t.frameDt || 1 / 30)));
    ui.slider.max = String(Math.round(state.duration / state.dt));
    ui.slider.value = '0';
    state.time = 0;
    ui.info.textContent = trajectories.map((t) => `${t.name} (v${t.version}, ${t.envCount} envs, ${t.frameCount} frames${t.label ? ', ' + t.label : ''})`).join('; ');
    plot.setTrajectories(trajectories);
    state.status = 'ready';
    render();
  };

  const load = (named) => {
    // named: [{name, bytes}]. One bad file keeps what was shown and says why.
    try {
      setTrajectories(named.map(({ name, bytes }) => parseTrajectory(bytes, name)));
      showError('');
    } catch (e) {
      showError(`Cannot open trajectory: ${e.message}`);
      state.status = 'error';
    }
  };

  function render() {
    const w = ui.canvas.clientWidth, h = ui.canvas.clientHeight;
    if (ui.canvas.width !== w || ui.canvas.height !== h) {
      stage.renderer.setSize(w, h, false);
      stage.camera.aspect = w / Math.max(1, h);
      stage.camera.updateProjectionMatrix();
    }
    let frame = 0;
    state.actors.forEach((a, i) => { const f = a.update(state.time); if (i === 0) frame = f; });
    if (state.actors.length) {
      const center = new THREE.Vector3();
      state.actors.forEach((a) => center.add(a.rootPosition(ui.follow.checked ? state.time : 0)));
      center.divideScalar(state.actors.length);
      center.z = 0.85;
      const rows = Math.max(...state.cells.map((c) => c[0])), columns = Math.max(...state.cells.map((c) => c[1]));
      const distance = 3.6 + Math.max(SPACING * columns, ROW_SPACING * rows);
      if (ui.layout.value === 'grid')  // from the front, high enough to see every row
        stage.camera.position.set(center.x, center.y - 0.95 * distance, 0.85 + 0.5 * distance);
      else
        stage.camera.position.set(center.x + 0.5 * distance, center.y - 0.866 * distance, 0.85 + 0.18 * distance);
      stage.camera.lookAt(center);
      stage.sun.target.position.copy(center);
      stage.sun.position.set(center.x + 3, center.y - 4, 8);
    }
    stage.renderer.render(stage.scene, stage.camera);
    state.actors.forEach((a, i) => {
      const label = ui.labels.children[i];
      if (!label || !label.textContent) return;
      const p = a.rootPosition(state.time);
      p.z += 0.95;
      p.project(stage.camera);
      label.style.display = p.z < 1 ? 'block' : 'none';
      label.style.left = `${((p.x + 1) / 2) * w}px`;
      label.style.top = `${((1 - p.y) / 2) * h}px`;
    });
    ui.time.textContent = `t = ${state.time.toFixed(2)} s  frame ${frame}`;
    plot.draw(state.time);
    state.frame = frame;
  }
  state.render = render;

  ui.slider.addEventListener('input', () => { state.time = Number(ui.slider.value) * state.dt; render(); });
  ui.play.addEventListener('click', () => {
    state.playing = !state.playing;
    ui.play.textContent = state.playing ? 'Pause' : 'Play';
    state.last = null;
    if (state.playing && state.time >= state.duration) state.time = 0;
  });
  ui.layout.addEventListener('change', () => { arrange(); render(); });
  ui.follow.addEventListener('change', render);
  window.addEventListener('resize', render);
  const loadFiles = async (files) => load(await Promise.all([...files].map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) }))));
  ui.open.addEventListener('change', () => loadFiles(ui.open.files));
  window.addEventListener('dragover', (e) => { e.preventDefault(); ui.drop.style.display = 'flex'; });
  window.addEventListener('dragleave', () => { ui.drop.style.display = 'none'; });
  window.addEventListener('drop', (e) => { e.preventDefault(); ui.drop.style.display = 'none'; loadFiles(e.dataTransfer.files); });

  const tick = (now) => {
    if (state.playing && state.actors.length) {
      if (state.last !== null) {
        state.time += ((now - state.last) / 1000) * Number(ui.speed.value);
        if (state.time > state.duration) state.time = 0;
        ui.slider.value = String(Math.round(state.time / state.dt));
      }
      state.last = now;
      render();
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);

  const embedded = [...document.querySelectorAll('script[type="application/x-mpyr-trajectory"]')];
  if (embedded.length) {
    try {
      load(embedded.map((s) => ({ name: s.dataset.name || 'embedded trajectory', bytes: base64Bytes(s.textContent) })));
    } catch (e) {
      showError(`Cannot decode embedded trajectory: ${e.message}`);
      state.status = 'error';
    }
  } else {
    state.status = 'empty';
    ui.info.textContent = 'Open or drop a .traj file (written by mpyr sim --record FILE).';
    render();
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start);
else start();
