// The supervisor page: shows the pending decision and the knowledge, sends the person's
// answers, and follows every change the server publishes (docs/api.md).
'use strict';

const token = new URLSearchParams(location.search).get('token');
const $ = (id) => document.getElementById(id);
const colors = ['#2f5da8', '#c2571a', '#1b7f3b', '#8a3ffc', '#b3261e', '#5d6677'];
let state = null;        // the last /api/state
let shown = null;        // the object on screen: {id, figures, percept, values, text}
let busy = false;

function withToken(path) {
  if (!token) return path;
  return path + (path.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(token);
}

async function call(method, path, body, type) {
  const options = { method, headers: {} };
  if (body !== undefined) {
    options.body = body;
    if (type) options.headers['Content-Type'] = type;
  }
  const response = await fetch(withToken(path), options);
  const text = await response.text();
  let json = null;
  try { json = text ? JSON.parse(text) : null; } catch (e) { json = null; }
  if (!response.ok) throw new Error((json && json.error) || `HTTP ${response.status}`);
  return json;
}

function say(text, info) {
  $('message').textContent = text || '';
  $('message').className = info ? 'info' : '';
}

function element(tag, attributes, ...children) {
  const node = document.createElement(tag);
  Object.entries(attributes || {}).forEach(([k, v]) => node.setAttribute(k, v));
  children.forEach((c) => node.append(c));
  return node;
}

function renderFigures() {
  const box = $('figures');
  box.replaceChildren();
  if (!shown || !shown.figures.length) return;
  const captions = { photo: 'photo', silhouette: 'silhouette', quarters: 'quartered box',
                     shape: 'rectangle and circle', scene: 'the objects, in the order they come' };
  for (const name of shown.figures) {
    const img = element('img', { src: withToken(`/api/objects/${shown.id}/${name}.png`),
                                 alt: `${captions[name]} of the object`, id: `figure-${name}` });
    box.append(element('figure', {}, img, element('figcaption', {}, captions[name])));
  }
}

function renderBars() {
  const box = $('bars');
  box.replaceChildren();
  if (!shown || !state) return;
  let offset = 0;
  for (const feature of state.features) {
    const group = element('div', { class: 'bar-group' }, element('h3', {}, feature.name));
    for (const characteristic of feature.characteristics) {
      const value = shown.values[offset++];
      const fill = element('div', { class: 'fill', style: `width:${(value * 100).toFixed(1)}%` });
      group.append(element('div', { class: 'bar' }, element('span', {}, characteristic),
                           element('div', { class: 'track' }, fill),
                           element('span', {}, `${Math.round(value * 100)}%`)));
    }
    box.append(group);
  }
}

// One object of a picture of several: which, and how many wait (serve --all-objects).
function renderScene() {
  const scene = state && state.pending && state.pending.scene;
  $('scene').hidden = !scene;
  if (!scene) return;
  const more = scene.waiting ? `; ${scene.waiting} more to come` : '';
  $('scene').textContent = `Object ${scene.object} of ${scene.objects} in this picture${more}.`;
}

// Marking the perceived color wrong (serve --corrections): the object is kept under the right
// one for the next adaptation of the models.
function renderCorrection() {
  const pending = state && state.pending;
  const form = $('color-form');
  form.hidden = !(pending && pending.colors);
  if (form.hidden) return;
  const choice = $('color-choice');
  if (choice.dataset.decision !== pending.id) {
    // The models' colors to pick from; any other name is a new color (docs/perception.md, P15).
    $('color-names').replaceChildren(...pending.colors.map((c) => element('option', { value: c })));
    choice.dataset.decision = pending.id;
    choice.value = pending.corrected_color || '';
  }
  $('correct-color').disabled = busy;
  $('color-kept').textContent = pending.corrected_color
    ? `kept as ${pending.corrected_color} in ${state.corrections}` : '';
}

function correctColor() {
  if (!state || !state.pending) return;
  const id = state.pending.id;
  const color = $('color-choice').value.trim();
  return run(async () => {
    const done = await call('POST', `/api/objects/${id}/color`, JSON.stringify({ color }),
                            'application/json');
    // With serve --adapt-into the models adapt as soon as the picture is answered.
    const when = state.adapts ? 'the models adapt to it once this picture is answered'
      : `hybridcat train --adapt --photos ${done.labels} adds it`;
    say(done.new
      ? `Kept as ${done.color}, a color the models do not know: ${when}`
      : state.adapts ? `Kept as ${done.color}: ${when}`
        : `Kept as ${done.color} for the next adaptation: hybridcat train --adapt --photos ${done.labels}`, true);
  });
}

function renderAnswers() {
  const box = $('answers');
  box.replaceChildren();
  if (!state) return;
  const pending = state.pending;
  const add = (label, reward, cls, key) => {
    const button = element('button', { type: 'button', 'data-reward': reward, class: cls || '',
                                       title: key ? `key ${key}` : '' }, label);
    button.disabled = !pending || busy;
    button.addEventListener('click', () => answer(reward));
    box.append(button);
  };
  add('+ right', '+', 'good', '+');
  // A graded reward (docs/algorithm.md, D53): the learner keeps looking for a better action.
  add('½ good, not the best', '0.5', 'fair', 'h');
  add('− wrong', '-', 'bad', '-');
  add('neutral', '0', '', 'n');
  state.actions.forEach((name, i) => add(`${i + 1}: it was ${name}`, name, '', String(i + 1)));
  const undo = element('button', { type: 'button', id: 'undo', title: 'key u' }, 'undo');
  undo.disabled = busy || state.episodes === 0;
  undo.addEventListener('click', undoLast);
  box.append(undo);
}

function renderHistory(history) {
  const body = $('history').querySelector('tbody');
  body.replaceChildren();
  for (const e of history.episodes.slice(-50).reverse()) {
    const reward = element('td', { class: e.reward }, e.reward);
    body.append(element('tr', { 'data-episode': e.id }, element('td', {}, String(e.id)),
                        element('td', {}, e.source), element('td', {}, e.performed),
                        element('td', {}, e.decision.rule), reward));
  }
  renderWeights(history.weights);
}

function renderWeights(points) {
  const svg = $('weights');
  const legend = $('weights-legend');
  svg.replaceChildren();
  legend.replaceChildren();
  if (!state) return;
  const names = Object.keys(state.weights);
  const series = points.length ? points : [{ episode: 0, weights: state.weights }];
  const max = Math.max(1e-9, ...series.flatMap((p) => names.map((n) => p.weights[n])));
  const ns = 'http://www.w3.org/2000/svg';
  const x = (i) => 10 + (series.length === 1 ? 190 : (380 * i) / (series.length - 1));
  const y = (v) => 150 - (140 * v) / max;
  names.forEach((name, k) => {
    const line = document.createElementNS(ns, 'polyline');
    line.setAttribute('points', series.map((p, i) => `${x(i)},${y(p.weights[name])}`).join(' '));
    line.setAttribute('fill', 'none');
    line.setAttribute('stroke', colors[k % colors.length]);
    line.setAttribute('stroke-width', '2');
    svg.append(line);
    const value = state.weights[name].toFixed(3);
    legend.append(element('span', { style: `color:${colors[k % colors.length]}` }, `${name} ${value}`));
  });
}

async function renderGraph() {
  try {
    const response = await fetch(withToken(`/api/graph.svg?v=${state.version}`));
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const text = await response.text();
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    $('graph').replaceChildren(document.importNode(doc.documentElement, true));
  } catch (e) {
    $('graph').textContent = `The graph cannot be drawn: ${e.message}`;
  }
}

async function refresh() {
  try {
    state = await call('GET', '/api/state');
    const history = await call('GET', '/api/history');
    const pending = state.pending;
    if (pending && (!shown || shown.id !== pending.id)) {
      shown = { id: pending.id, figures: pending.figures, values: pending.values };
    }
    $('camera').hidden = !state.camera;
    $('counts').textContent =
      `task ${state.task} · ${state.episodes} episodes · ${state.categories} categories`;
    if (pending) {
      $('decision').textContent = `${pending.source}: ${pending.decision.action} — ${pending.explanation}`;
    } else if (history.episodes.length) {
      const e = history.episodes[history.episodes.length - 1];
      $('decision').textContent = `Stored episode ${e.id}: ${e.source} → ${e.performed}, ${e.reward}. Give the next object.`;
    } else {
      $('decision').textContent = 'No object yet: give one above.';
    }
    // What perception was unsure of: other regions, or an outline of several objects.
    const warnings = (pending && pending.percept && pending.percept.warnings) || [];
    $('warnings').textContent = warnings.length ? `Note: ${warnings.join('; ')}.` : '';
    renderFigures();
    renderScene();
    renderBars();
    renderCorrection();
    renderAnswers();
    renderHistory(history);
    await renderGraph();
  } catch (e) {
    say(e.message);
  }
}

async function run(work) {
  if (busy) return;
  busy = true;
  renderAnswers();
  try {
    await work();
  } catch (e) {
    say(e.message);
  } finally {
    busy = false;
    await refresh();
  }
}

function answer(reward) {
  if (!state || !state.pending) return;
  const id = state.pending.id;
  return run(async () => {
    const done = await call('POST', `/api/objects/${id}/reward`, JSON.stringify({ reward }),
                            'application/json');
    let adapted = '';
    if (done.adapted && done.adapted.error) {
      adapted = ` The models could not adapt: ${done.adapted.error}`;
    } else if (done.adapted) {
      const colors = done.adapted.new_colors.length
        ? `; new colors: ${done.adapted.new_colors.join(', ')}` : '';
      adapted = ` The models adapted to ${done.adapted.pictures} corrected picture(s)${colors}.`;
    }
    say(`Stored episode ${done.episode.id}${done.events}.${adapted}`, true);
  });
}

function undoLast() {
  return run(async () => {
    const done = await call('POST', '/api/undo');
    shown = null;
    say(`Undid the last step; ${done.episodes} episodes remain.`, true);
  });
}

function upload(file) {
  if (!file) return;
  const form = new FormData();
  form.append('image', file, file.name);
  return run(async () => {
    say('');
    await call('POST', '/api/objects', form);
  });
}

$('file').addEventListener('change', (e) => { upload(e.target.files[0]); e.target.value = ''; });
const drop = $('drop');
drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
drop.addEventListener('dragleave', () => drop.classList.remove('over'));
drop.addEventListener('drop', (e) => {
  e.preventDefault();
  drop.classList.remove('over');
  upload(e.dataTransfer.files[0]);
});
$('camera').addEventListener('click', () => run(async () => {
  say('');
  await call('POST', '/api/camera');
}));
$('color-form').addEventListener('submit', (e) => { e.preventDefault(); correctColor(); });
$('values-form').addEventListener('submit', (e) => {
  e.preventDefault();
  const values = $('values').value.split(/[\s,;]+/).filter((v) => v !== '').map(Number);
  run(async () => {
    say('');
    await call('POST', '/api/objects', JSON.stringify({ values, source: 'typed' }), 'application/json');
    $('values').value = '';
  });
});
document.addEventListener('keydown', (e) => {
  if (['INPUT', 'SELECT'].includes(e.target.tagName) || e.ctrlKey || e.metaKey || e.altKey || !state) return;
  if (e.key === '+' || e.key === '=') answer('+');
  else if (e.key === '-') answer('-');
  else if (e.key === 'n') answer('0');
  else if (e.key === 'h') answer('0.5');
  else if (e.key === 'u') undoLast();
  else if (/^[1-9]$/.test(e.key) && Number(e.key) <= state.actions.length) {
    answer(state.actions[Number(e.key) - 1]);
  } else return;
  e.preventDefault();
});

function listen() {
  const events = new EventSource(withToken('/api/events'));
  events.onopen = () => { $('status').textContent = 'live'; refresh(); };
  events.onmessage = () => refresh();
  events.onerror = () => { $('status').textContent = 'reconnecting…'; };
}

listen();
refresh();
