// imubench live: the live lab's page. The student moves the simulated bench (drag on the view, sliders, keys) while
// the firmware runs, and watches the view, the angles, the LCD, the serial monitor and rolling plots. It uses only the
// server's API (GET api/info once, the api/stream events, api/frame.jpg, the POSTs); every URL carries the page's
// token when it has one. Vanilla JavaScript and dygraphs (served by the same server); the strings in French and English.
(function () {
'use strict';

// ---------------------------------------------------------------------------------------------------------------------
// Strings. French typography: a no-break space (\u00a0) before « : », narrow ones (\u202f) before ; ! ? and inside « ».
var STRINGS = {
  en: {
    title: 'imubench — live lab',
    loading: 'Connecting to the server…',
    no_info: 'The server does not answer (%s). Is `imubench live` still running? Trying again…',
    connected: 'connected',
    disconnected: 'disconnected',
    conn_lost: 'Connection to the server lost: reconnecting…',
    status: 't = %s s · real time ×%s',
    slow: 'The machine cannot keep real time: the simulation slows down (×%s).',
    calibrating: 'Calibrating: keep the bench still.',
    refused: 'Refused by the server: %s',
    unreachable: 'The server does not answer: %s',
    close: 'Close',
    target: 'target',
    position: 'position',
    joint_yaw: 'yaw ψ', joint_roll: 'roll φ', joint_pitch: 'pitch θ', joint_x: 'x', joint_y: 'y', joint_z: 'z',
    joint_speed: 'turntable speed',
    drag_rig: 'Drag on the view: left/right turns the yaw, up/down the pitch; with Shift held, up/down the roll.',
    drag_table: 'Drag on the view: left/right turns the board (yaw), up/down slides it along x.',
    drag_motor_bench: 'Drag on the view left/right to change the turntable’s speed.',
    drag_hand: 'Drag on the view: left/right turns the hand (yaw), up/down tilts it (pitch); with Shift held, up/down rolls it. Its position: the x, y, z sliders.',
    drag_wedge: 'The wedge does not move: watch the sensor at rest.',
    keys_rig: 'Keyboard: ←/→ yaw, ↑/↓ pitch, Page Up/Page Down roll; with Shift, smaller steps. A slider you clicked takes the arrows for itself: click the view to give them back.',
    keys_table: 'Keyboard: ←/→ yaw, ↑/↓ x, Page Up/Page Down y; with Shift, smaller steps. A slider you clicked takes the arrows for itself: click the view to give them back.',
    keys_motor_bench: 'Keyboard: ←/→ (or ↑/↓) change the speed; with Shift, smaller steps.',
    keys_hand: 'Keyboard: ←/→ yaw, ↑/↓ pitch, Page Up/Page Down roll; with Shift, smaller steps. A slider you clicked takes the arrows for itself: click the view to give them back.',
    keys_wedge: '',
    hud_angle: 'angles (°)',
    roll: 'roll φ', pitch: 'pitch θ', yaw: 'yaw ψ',
    toggle_hint: 'Click a row of the angles to show or hide it in the plots.',
    truth: 'truth', accel: 'accelerometer', pots: 'potentiometers',
    sketch_printed: 'your sketch (printed)', sketch_truth: 'truth (%s)',
    lcd: 'LCD',
    actions: 'Actions',
    impulse_shake: 'Shake', impulse_tap: 'Tap',
    rest: 'Back to the start',
    record_title: 'Recording',
    record_start: '● Record',
    record_stop: '■ Stop (%s s)',
    record_writing: 'Writing the run…',
    record_dir: 'Run directory',
    record_scenario: 'Scenario',
    record_duration: 'Duration: %s s',
    record_dev: 'Replayed: the truth within %s° of the recording.',
    record_replay: 'Replay it: ',
    serial_monitor: 'Serial monitor',
    serial_plotter: 'Serial Plotter',
    clear: 'Clear',
    serial_paused: 'Autoscroll paused: scroll to the bottom to resume.',
    serial_missed: '… %s earlier lines not shown',
    no_sketch: 'No Arduino sketch runs: the bench’s estimators run on the computer. `imubench live --sketch FOLDER` runs yours on the emulated Uno (LCD, serial monitor, push buttons).',
    plot_roll: 'roll φ [°]', plot_pitch: 'pitch θ [°]', plot_yaw: 'yaw ψ [°]',
    time_s: 'time [s]',
    frame_caption: 'image %s · t = %s s',
    frame_error: 'no image: %s',
    view_off: 'No 3-D view (imubench live --no-view): drag here all the same.',
  },
  fr: {
    title: 'imubench — laboratoire en direct',
    loading: 'Connexion au serveur…',
    no_info: 'Le serveur ne répond pas (%s). `imubench live` tourne-t-il encore\u202f? Nouvel essai…',
    connected: 'connecté',
    disconnected: 'déconnecté',
    conn_lost: 'Connexion au serveur perdue\u00a0: reconnexion…',
    status: 't = %s s · temps réel ×%s',
    slow: 'La machine ne suit pas le temps réel\u00a0: la simulation ralentit (×%s).',
    calibrating: 'Étalonnage en cours\u00a0: ne bougez pas le banc.',
    refused: 'Refusé par le serveur\u00a0: %s',
    unreachable: 'Le serveur ne répond pas\u00a0: %s',
    close: 'Fermer',
    target: 'consigne',
    position: 'position',
    joint_yaw: 'LACET ψ', joint_roll: 'ROULIS φ', joint_pitch: 'TANGAGE θ', joint_x: 'x', joint_y: 'y', joint_z: 'z',
    joint_speed: 'vitesse du plateau',
    drag_rig: 'Faites glisser sur la vue\u00a0: gauche/droite tourne le LACET, haut/bas le TANGAGE\u202f; avec Maj enfoncée, haut/bas le ROULIS.',
    drag_table: 'Faites glisser sur la vue\u00a0: gauche/droite tourne la carte (LACET), haut/bas la fait glisser selon x.',
    drag_motor_bench: 'Faites glisser sur la vue vers la gauche ou la droite pour changer la vitesse du plateau.',
    drag_hand: 'Faites glisser sur la vue\u00a0: gauche/droite tourne la main (LACET), haut/bas l’incline (TANGAGE)\u202f; avec Maj enfoncée, haut/bas la fait rouler (ROULIS). Sa position\u00a0: les curseurs x, y, z.',
    drag_wedge: 'Le coin ne bouge pas\u00a0: observez le capteur au repos.',
    keys_rig: 'Clavier\u00a0: ←/→ LACET, ↑/↓ TANGAGE, Page préc./Page suiv. ROULIS\u202f; avec Maj, des pas plus petits. Un curseur cliqué garde les flèches pour lui\u00a0: cliquez sur la vue pour les lui reprendre.',
    keys_table: 'Clavier\u00a0: ←/→ LACET, ↑/↓ x, Page préc./Page suiv. y\u202f; avec Maj, des pas plus petits. Un curseur cliqué garde les flèches pour lui\u00a0: cliquez sur la vue pour les lui reprendre.',
    keys_motor_bench: 'Clavier\u00a0: ←/→ (ou ↑/↓) changent la vitesse\u202f; avec Maj, des pas plus petits.',
    keys_hand: 'Clavier\u00a0: ←/→ LACET, ↑/↓ TANGAGE, Page préc./Page suiv. ROULIS\u202f; avec Maj, des pas plus petits. Un curseur cliqué garde les flèches pour lui\u00a0: cliquez sur la vue pour les lui reprendre.',
    keys_wedge: '',
    hud_angle: 'angles (°)',
    roll: 'ROULIS φ', pitch: 'TANGAGE θ', yaw: 'LACET ψ',
    toggle_hint: 'Cliquez sur une ligne des angles pour l’afficher ou la masquer dans les courbes.',
    truth: 'vérité', accel: 'accéléromètre', pots: 'potentiomètres',
    sketch_printed: 'votre programme (affiché)', sketch_truth: 'vérité (%s)',
    lcd: 'Écran LCD',
    actions: 'Actions',
    impulse_shake: 'Secouer', impulse_tap: 'Tapoter',
    rest: 'Revenir au départ',
    record_title: 'Enregistrement',
    record_start: '● Enregistrer',
    record_stop: '■ Arrêter (%s s)',
    record_writing: 'Écriture de l’exécution…',
    record_dir: 'Dossier de l’exécution',
    record_scenario: 'Scénario',
    record_duration: 'Durée\u00a0: %s s',
    record_dev: 'Rejoué\u00a0: la vérité à moins de %s° de l’enregistrement.',
    record_replay: 'Pour le rejouer\u00a0: ',
    serial_monitor: 'Moniteur série',
    serial_plotter: 'Traceur série',
    clear: 'Effacer',
    serial_paused: 'Défilement suspendu\u00a0: descendez tout en bas pour le reprendre.',
    serial_missed: '… %s lignes précédentes non affichées',
    no_sketch: 'Aucun programme Arduino ne tourne\u00a0: les estimateurs du banc tournent sur l’ordinateur. `imubench live --sketch DOSSIER` lance le vôtre sur l’Uno émulé (écran LCD, moniteur série, boutons-poussoirs).',
    plot_roll: 'ROULIS φ [°]', plot_pitch: 'TANGAGE θ [°]', plot_yaw: 'LACET ψ [°]',
    time_s: 'temps [s]',
    frame_caption: 'image %s · t = %s s',
    frame_error: 'pas d’image\u00a0: %s',
    view_off: 'Pas de vue 3D (imubench live --no-view)\u00a0: faites glisser ici quand même.',
  },
};
var lang = /^fr\b/i.test(navigator.language || '') ? 'fr' : 'en';

// The string KEY, each %s replaced by the next argument.
function tr(key) {
  var s = STRINGS[lang][key];
  if (s === undefined) s = STRINGS.en[key] !== undefined ? STRINGS.en[key] : key;
  var args = Array.prototype.slice.call(arguments, 1);
  return s.replace(/%s/g, function () { return args.length ? String(args.shift()) : ''; });
}

// A number with DIGITS decimals in the page's language (decimal comma in French), "—" when there is none.
function num(v, digits) {
  if (v === null || v === undefined || typeof v !== 'number' || !isFinite(v)) return '—';
  var s = v.toFixed(digits);
  if (/^-0(\.0+)?$/.test(s)) s = s.slice(1);
  return lang === 'fr' ? s.replace('.', ',') : s;
}
var UNITS = {deg: {suffix: '°', digits: 1}, m: {suffix: '\u00a0m', digits: 3}, 'deg/s': {suffix: '\u00a0°/s', digits: 0}};
function withUnit(v, unit) {
  var u = UNITS[unit] || {suffix: '\u00a0' + unit, digits: 2};
  var s = num(v, u.digits);
  return s === '—' ? s : s + u.suffix;
}

// ---------------------------------------------------------------------------------------------------------------------
// The server. Every URL carries the page's token (imubench live --listen); the POSTs' refusals are shown to the user.
var token = new URLSearchParams(location.search).get('token');
function apiUrl(path, params) {
  var q = new URLSearchParams(params || {});
  if (token) q.set('token', token);
  var s = q.toString();
  return path + (s ? '?' + s : '');
}
function $(id) { return document.getElementById(id); }
function el(tag, attrs, text) {
  var e = document.createElement(tag);
  for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
}

// POST a JSON body; resolves with the reply's JSON, rejects with the server's message (or the network's).
function post(path, body) {
  return fetch(apiUrl(path), {method: 'POST', headers: {'Content-Type': 'application/json'}, body: JSON.stringify(body),
                              cache: 'no-store'})
    .catch(function (e) { throw new Error(tr('unreachable', e.message)); })
    .then(function (r) {
      return r.text().then(function (text) {
        var reply = null;
        try { reply = JSON.parse(text); } catch (e) { /* not JSON: the status says it */ }
        if (!r.ok) throw new Error(tr('refused', (reply && reply.error) || (r.status + ' ' + r.statusText + (text ? ': ' + text : ''))));
        return reply || {};
      });
    });
}
function getJson(path) {
  return fetch(apiUrl(path), {cache: 'no-store'}).then(function (r) {
    if (r.ok) return r.json();
    return r.text().then(function (text) {
      var reply = null;
      try { reply = JSON.parse(text); } catch (e) { /* not JSON */ }
      throw new Error(r.status + ' ' + r.statusText + ((reply && reply.error) || text ? ': ' + ((reply && reply.error) || text) : ''));
    });
  });
}

var errorTimer = null;
function showError(message) {
  $('errors-text').textContent = message;
  $('errors').hidden = false;
  clearTimeout(errorTimer);
  errorTimer = setTimeout(function () { $('errors').hidden = true; }, 12000);
}
function postAndReport(path, body) { return post(path, body).catch(function (e) { showError(e.message); throw e; }); }

// ---------------------------------------------------------------------------------------------------------------------
// The page's state.
var info = null;          // GET api/info
var last = null;          // the latest state from the stream
var targets = {};         // joint -> the target this page believes in (the slider's value)
var localEdit = {};       // joint -> performance.now() of the last local change (the server's targets wait meanwhile)
var slidersHeld = {};     // joint -> true while the pointer holds its slider
var selftest = null;      // #selftest: the latency measurement (below)

function jointInfo(name) {
  for (var k = 0; k < info.joints.length; ++k) if (info.joints[k].name === name) return info.joints[k];
  return null;
}
function clampJoint(j, v) {
  v = Math.min(j.max, Math.max(j.min, v));
  if (j.step > 0) v = j.min + Math.round((v - j.min) / j.step) * j.step;
  return +Math.min(j.max, Math.max(j.min, v)).toFixed(6);
}
function jointLabel(j) {
  if (j.unit === 'deg/s') return tr('joint_speed');
  return STRINGS.en['joint_' + j.name] !== undefined ? tr('joint_' + j.name) : j.name;
}

// Targets go to the server at most ~30 times a second, one request at a time; the last value is always sent.
var sender = {pending: null, inFlight: false, lastSent: -1e9, timer: null, minGapMs: 34};
function setTargets(values) {
  var now = performance.now();
  for (var name in values) {
    var j = jointInfo(name);
    if (!j) continue;
    targets[name] = clampJoint(j, values[name]);
    localEdit[name] = now;
    var s = $('slider-' + name);
    if (s && +s.value !== targets[name]) s.value = targets[name];
    $('target-' + name).textContent = withUnit(targets[name], j.unit);
    sender.pending = sender.pending || {};
    sender.pending[name] = targets[name];
  }
  pump();
}
function pump() {
  if (sender.inFlight || !sender.pending || sender.timer) return;
  var wait = sender.lastSent + sender.minGapMs - performance.now();
  if (wait > 0) {
    sender.timer = setTimeout(function () { sender.timer = null; pump(); }, wait);
    return;
  }
  var joints = sender.pending;
  sender.pending = null;
  sender.inFlight = true;
  sender.lastSent = performance.now();
  postAndReport('api/target', {joints: joints}).catch(function () {}).then(function () {
    sender.inFlight = false;
    if (selftest) selftest.posted(performance.now());
    pump();
  });
}
function nudge(name, delta) {
  var j = jointInfo(name);
  if (!j) return;
  var v = {};
  v[name] = targets[name] + delta;
  setTargets(v);
}
// A key press's step: 5° for an angle, 10 °/s for a speed, a twentieth of the range otherwise.
function keyStep(j) {
  var step = j.unit === 'deg' ? 5 : j.unit === 'deg/s' ? 10 : (j.max - j.min) / 20;
  return Math.max(step, j.step || 0);
}

// ---------------------------------------------------------------------------------------------------------------------
// Moving the bench: the drag on the view and the keys, per setup. A drag sets targets relative to where it started.
// axis -> [joint, units per pixel (null: a 400th of the range)], right and down positive. The view looks at the bench
// from +X0 (X0 toward the viewer, Y0 to the right): what is grabbed follows the mouse. Right turns the near side right
// (+yaw), down tips it down (+pitch), Shift+up lifts the right side (+roll: Y toward Z), down brings the table near (+x).
var DRAG = {
  rig: {x: ['yaw', 0.5], y: ['pitch', 0.5], yShift: ['roll', -0.5]},
  table: {x: ['yaw', 0.5], y: ['x', null]},
  motor_bench: {x: ['yaw', null]},
  hand: {x: ['yaw', 0.5], y: ['pitch', 0.5], yShift: ['roll', -0.5]},  // its x, y, z on the sliders
  wedge: {},
};
var KEYS = {  // key -> [joint, sign]
  rig: {ArrowLeft: ['yaw', -1], ArrowRight: ['yaw', 1], ArrowUp: ['pitch', -1], ArrowDown: ['pitch', 1],
        PageUp: ['roll', 1], PageDown: ['roll', -1]},
  table: {ArrowLeft: ['yaw', -1], ArrowRight: ['yaw', 1], ArrowUp: ['x', -1], ArrowDown: ['x', 1],
          PageUp: ['y', 1], PageDown: ['y', -1]},
  motor_bench: {ArrowLeft: ['yaw', -1], ArrowRight: ['yaw', 1], ArrowUp: ['yaw', 1], ArrowDown: ['yaw', -1]},
  hand: {ArrowLeft: ['yaw', -1], ArrowRight: ['yaw', 1], ArrowUp: ['pitch', -1], ArrowDown: ['pitch', 1],
         PageUp: ['roll', 1], PageDown: ['roll', -1]},
  wedge: {},
};
function setupMap(table) { return table[info.setup] || {}; }
function perPixel(entry) {
  var j = jointInfo(entry[0]);
  return j ? (entry[1] !== null ? entry[1] : (j.max - j.min) / 400) : 0;
}

var drag = null;
function startDrag(e) {
  drag = {x: e.clientX, y: e.clientY, shift: e.shiftKey, from: Object.assign({}, targets), id: e.pointerId};
}
function bindMoving() {
  var box = $('view-box');
  box.addEventListener('pointerdown', function (e) {
    if (e.button !== 0) return;
    box.focus({preventScroll: true});
    startDrag(e);
    box.setPointerCapture(e.pointerId);
    box.classList.add('dragging');
    e.preventDefault();
  });
  box.addEventListener('pointermove', function (e) {
    if (!drag || e.pointerId !== drag.id) return;
    if (e.shiftKey !== drag.shift) startDrag(e);  // Shift pressed or released: the vertical axis changes joint here
    var map = setupMap(DRAG), v = {};
    var xs = map.x, ys = drag.shift && map.yShift ? map.yShift : map.y;
    if (xs && jointInfo(xs[0])) v[xs[0]] = drag.from[xs[0]] + (e.clientX - drag.x) * perPixel(xs);
    if (ys && jointInfo(ys[0])) v[ys[0]] = drag.from[ys[0]] + (e.clientY - drag.y) * perPixel(ys);
    setTargets(v);
  });
  function end(e) {
    if (drag && e.pointerId === drag.id) drag = null;
    box.classList.remove('dragging');
  }
  box.addEventListener('pointerup', end);
  box.addEventListener('pointercancel', end);
  document.addEventListener('keydown', function (e) {
    if (e.ctrlKey || e.altKey || e.metaKey || !info) return;
    var t = e.target;  // a slider, a text field or the serial monitor keeps its own keys
    if (t && (t.tagName === 'INPUT' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable ||
              t.id === 'serial')) return;
    var k = setupMap(KEYS)[e.key];
    if (!k || !jointInfo(k[0])) return;
    e.preventDefault();
    nudge(k[0], k[1] * keyStep(jointInfo(k[0])) * (e.shiftKey ? 0.2 : 1));
  });
}

// One row per joint: its label, the slider (the target), the target's value, the joint's actual value.
function buildSliders() {
  var body = $('slider-rows');
  body.textContent = '';
  info.joints.forEach(function (j) {
    targets[j.name] = j.value;
    var row = el('tr');
    var label = el('label', {'for': 'slider-' + j.name}, jointLabel(j));
    var slider = el('input', {type: 'range', id: 'slider-' + j.name, min: j.min, max: j.max, step: j.step || 'any'});
    slider.value = j.value;
    slider.addEventListener('input', function () {
      var v = {};
      v[j.name] = +slider.value;
      if (selftest) selftest.input(j.name, +slider.value);
      setTargets(v);
    });
    slider.addEventListener('pointerdown', function () { slidersHeld[j.name] = true; });
    ['pointerup', 'pointercancel', 'change', 'blur'].forEach(function (ev) {
      slider.addEventListener(ev, function () { slidersHeld[j.name] = false; });
    });
    row.appendChild(el('th')).appendChild(label);
    row.appendChild(el('td', {'class': 'slider'})).appendChild(slider);
    row.appendChild(el('td', {'class': 'num', id: 'target-' + j.name}, withUnit(j.value, j.unit)));
    row.appendChild(el('td', {'class': 'num actual', id: 'actual-' + j.name}, '—'));
    body.appendChild(row);
  });
  $('sliders').hidden = info.joints.length === 0;
}

// The server's targets win (another page, a restart) unless this page changed the joint in the last half second.
function syncTargets(s) {
  var now = performance.now();
  info.joints.forEach(function (j) {
    var server = s.targets ? s.targets[j.name] : undefined;
    if (typeof server === 'number' && !slidersHeld[j.name] && !(sender.pending && j.name in sender.pending) &&
        !(now - (localEdit[j.name] || -1e9) < 500) && server !== targets[j.name]) {
      targets[j.name] = server;
      $('slider-' + j.name).value = server;
    }
    setText($('target-' + j.name), withUnit(targets[j.name], j.unit));
    setText($('actual-' + j.name), withUnit(s.joints ? s.joints[j.name] : null, j.unit));
  });
}

function setText(e, text) { if (e && e.textContent !== text) e.textContent = text; }
// Text whose `backquoted` parts are commands, shown as code.
function setRich(e, text) {
  e.textContent = '';
  text.split('`').forEach(function (part, k) {
    if (part) e.appendChild(k % 2 ? el('code', {}, part) : document.createTextNode(part));
  });
}

// ---------------------------------------------------------------------------------------------------------------------
// The HUD: a row per source of angles (truth, accelerometer, potentiometers, each estimator), roll / pitch / yaw.
var AXES = ['roll', 'pitch', 'yaw'];
// The potentiometers and the sketch's printed angles (outputs.serial.angles) only while a state has them.
var OPTIONAL_ROWS = {pots: true, sketch: true, 'sketch-truth': true};
function hudRows() {
  var rows = [{id: 'truth', label: tr('truth')}, {id: 'accel', label: tr('accel')}, {id: 'pots', label: tr('pots')},
              {id: 'sketch', label: tr('sketch_printed')}, {id: 'sketch-truth', label: tr('sketch_truth', '…')}];
  info.estimators.forEach(function (name) { rows.push({id: name, label: name, estimator: true}); });
  return rows;
}
function buildHud() {
  var table = $('hud');
  table.textContent = '';
  var head = table.appendChild(el('thead')).appendChild(el('tr'));
  head.appendChild(el('th', {}, tr('hud_angle')));
  AXES.forEach(function (a) { head.appendChild(el('th', {}, tr(a))); });
  var body = table.appendChild(el('tbody'));
  hudRows().forEach(function (r) {
    var row = body.appendChild(el('tr', {id: 'hud-' + r.id, 'class': r.estimator ? 'estimator' : r.id}));
    var th = row.appendChild(el('th', {title: tr('toggle_hint')}));
    if (r.id !== 'sketch-truth') th.addEventListener('click', function () { toggleSource(r.id); });
    th.appendChild(el('i', {'class': 'swatch' + (r.id === 'truth' ? ' dashed' : '')})).style.borderColor = sourceColour(r.id);
    th.appendChild(el('span', {'class': 'label'}, r.label));
    AXES.forEach(function (a) { row.appendChild(el('td', {id: 'hud-' + r.id + '-' + a}, '—')); });
    if (OPTIONAL_ROWS[r.id]) row.hidden = true;  // until a state has them
  });
}
function sourceAngles(s, id) {
  if (id === 'truth') return s.truth;
  if (id === 'accel') return s.accel;
  if (id === 'pots') return s.pots;
  if (id === 'sketch') return s.sketch ? s.sketch.printed : null;
  if (id === 'sketch-truth') return s.sketch ? s.sketch.truth : null;
  return s.estimates ? s.estimates[id] : null;
}
function renderHud(s) {
  if (s.sketch && s.sketch.convention)
    setText(document.querySelector('#hud-sketch-truth .label'), tr('sketch_truth', s.sketch.convention));
  hudRows().forEach(function (r) {
    var a = sourceAngles(s, r.id);
    if (OPTIONAL_ROWS[r.id]) $('hud-' + r.id).hidden = !a;
    AXES.forEach(function (axis) { setText($('hud-' + r.id + '-' + axis), num(a ? a[axis + '_deg'] : null, 1)); });
  });
}

// ---------------------------------------------------------------------------------------------------------------------
// The 16x2 LCD: a cell per character, the backlight's colour behind.
var LCD_COLS = 16;
function buildLcd() {
  var lcd = $('lcd');
  lcd.textContent = '';
  for (var r = 0; r < 2; ++r) {
    var row = lcd.appendChild(el('div', {'class': 'lcd-row'}));
    for (var c = 0; c < LCD_COLS; ++c) row.appendChild(el('span', {'class': 'cell'}, '\u00a0'));
  }
}
function renderLcd(s) {
  var box = $('lcd-box');
  box.hidden = !s.lcd;
  if (!s.lcd) return;
  var rows = $('lcd').children;
  for (var r = 0; r < 2; ++r) {
    var line = Array.from(String(s.lcd[r] || ''));  // by code point; a custom character (0-7) as a block
    for (var c = 0; c < LCD_COLS; ++c) {
      var ch = line[c] === undefined || line[c] === ' ' ? '\u00a0' : line[c] < ' ' ? '\u2588' : line[c];
      setText(rows[r].children[c], ch);
    }
  }
  var rgb = s.lcd_rgb || [0, 0, 0];
  var bg = 'rgb(' + rgb.map(function (v) { return Math.max(28, Math.min(255, v | 0)); }).join(',') + ')';
  var lum = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  var lcd = $('lcd');
  if (lcd.style.backgroundColor !== bg) lcd.style.backgroundColor = bg;
  lcd.classList.toggle('dim', lum < 40);
}

// ---------------------------------------------------------------------------------------------------------------------
// Rolling plots (dygraphs): values pushed with their time; a series appears with its first value; the last WINDOW_S
// seconds are kept and shown. With `wrap` (the yaw), a jump of more than half a turn is drawn as a gap.
var WINDOW_S = 20;
// Twelve colours told apart (the whole catalogue runs at once on the rig), none the accelerometer's grey, the
// potentiometers' brown or the sketch's magenta.
var PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#17becf', '#bcbd22', '#e377c2', '#393b79',
               '#637939', '#7b4173', '#e7969c'];
function RollingPlot(div, legend, options) {
  this.div = div;
  this.legend = legend;
  this.opt = options;      // title, ylabel, maxSeries, colour(label, index), width(label), wrap
  this.labels = [];        // the series' labels, in order of appearance
  this.rows = [];          // [t, v0, v1, …] (null where a series has no value)
  this.graph = null;
  this.dirty = false;
}
RollingPlot.prototype.clear = function () { this.rows = []; this.dirty = true; };
RollingPlot.prototype.touch = function () { this.dirty = true; };
RollingPlot.prototype.push = function (t, values) {
  var label, v, k;
  for (label in values) {  // a new series: a column of nulls before its first value
    v = values[label];
    if (typeof v === 'number' && isFinite(v) && this.labels.indexOf(label) < 0 && this.labels.length < this.opt.maxSeries) {
      this.labels.push(label);
      this.rows.forEach(function (r) { r.push(null); });
    }
  }
  var row = [t];
  for (k = 0; k < this.labels.length; ++k) {
    v = values[this.labels[k]];
    row.push(typeof v === 'number' && isFinite(v) ? v : null);
  }
  var prev = this.rows.length ? this.rows[this.rows.length - 1] : null;
  if (this.opt.wrap && prev) {  // a series jumping by more than half a turn: a gap between the two points
    var gap = null, half = this.opt.wrap / 2;
    for (k = 1; k < row.length; ++k) {
      if (row[k] === null || prev[k] === null || Math.abs(row[k] - prev[k]) <= half) continue;
      if (!gap) gap = row.map(function (x, i) { return i === 0 ? (prev[0] + t) / 2 : x !== null && prev[i] !== null ? (x + prev[i]) / 2 : null; });
      gap[k] = null;
    }
    if (gap) this.rows.push(gap);
  }
  this.rows.push(row);
  var from = t - WINDOW_S - 1, drop = 0;
  while (drop < this.rows.length - 1 && this.rows[drop + 1][0] < from) ++drop;
  if (drop) this.rows.splice(0, drop);
  this.dirty = true;
};
// The y range: the shown values', at least minSpan wide (a still board's noise is not drawn as a storm), with a margin.
RollingPlot.prototype.range = function (from, visible) {
  var lo = Infinity, hi = -Infinity;
  for (var r = 0; r < this.rows.length; ++r) {
    var row = this.rows[r];
    if (row[0] < from) continue;
    for (var k = 1; k < row.length; ++k) {
      var v = row[k];
      if (v === null || !visible[k - 1]) continue;
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
  }
  if (lo > hi) return [-1, 1];
  var min = this.opt.minSpan || 0, mid = (lo + hi) / 2;
  if (hi - lo < min) { lo = mid - min / 2; hi = mid + min / 2; }
  var pad = (hi - lo) * 0.06 || 1;
  return [lo - pad, hi + pad];
};
RollingPlot.prototype.draw = function (tNow) {
  if (!this.dirty || !this.rows.length || !this.labels.length) return;
  this.dirty = false;
  var self = this;
  var span = [Math.max(0, tNow - WINDOW_S), Math.max(WINDOW_S, tNow)];
  var labels = ['t'].concat(this.labels);
  var colors = this.labels.map(function (l, i) { return self.opt.colour(l, i); });
  var series = {};
  this.labels.forEach(function (l) {
    series[l] = {strokeWidth: self.opt.width ? self.opt.width(l) : 1.4, strokePattern: self.opt.dash ? self.opt.dash(l) : null};
  });
  var visible = this.labels.map(function (l) { return !(self.opt.hidden && self.opt.hidden(l)); });
  var o = {labels: labels, colors: colors, series: series, visibility: visible, dateWindow: span,
           valueRange: this.range(span[0], visible)};
  var key = labels.join('\n') + visible.join();
  if (this.legend.dataset.key !== key) {  // the legend: a swatch and a name per series (struck out when hidden)
    this.legend.dataset.key = key;
    this.legend.textContent = '';
    var order = this.labels.map(function (l, i) { return i; });  // the dashed one (the truth) first, drawn last
    order.sort(function (a, b) { return !!(self.opt.dash && self.opt.dash(self.labels[b])) - !!(self.opt.dash && self.opt.dash(self.labels[a])) || a - b; });
    order.forEach(function (i) {
      var l = self.labels[i];
      var item = self.legend.appendChild(el('span', visible[i] ? {} : {'class': 'off'}));
      var dashed = self.opt.dash && self.opt.dash(l);
      item.appendChild(el('i', {'class': 'swatch' + (dashed ? ' dashed' : '')})).style.borderColor = colors[i];
      item.appendChild(document.createTextNode(l));
    });
  }
  if (!this.graph) {
    var f = function (v) { return num(v, Math.abs(v) >= 100 || v === Math.round(v) ? 0 : 1); };
    this.graph = new Dygraph(this.div, this.rows, Object.assign(o, {
      title: this.opt.title, ylabel: this.opt.ylabel, xlabel: tr('time_s'), connectSeparatedPoints: false, animatedZooms: false, interactionModel: {},
      axes: {x: {axisLabelFormatter: f, valueFormatter: function (v) { return num(v, 2); }, pixelsPerLabel: 50},
             y: {axisLabelFormatter: f, valueFormatter: function (v) { return num(v, 1); }, axisLabelWidth: 44,
                 pixelsPerLabel: 18}},
      rightGap: 4}));
  } else {
    o.file = this.rows;
    this.graph.updateOptions(o);
  }
};

var plots = {}, plotter = null;
var hiddenSources = {};  // source id -> true: left out of the plots (a click on its HUD row)
function toggleSource(id) {
  hiddenSources[id] = !hiddenSources[id];
  $('hud-' + id).classList.toggle('off', !!hiddenSources[id]);
  AXES.forEach(function (a) { plots[a].touch(); });
  if (!renderScheduled) {
    renderScheduled = true;
    requestAnimationFrame(render);
  }
}
// Without dygraphs' legend plugin: its legend is ours (above), and the plugin measures an em in the DOM at every draw
// (a forced layout of the whole page, 25 times a second, even with legend: 'never').
function dropDygraphsLegend() {
  if (Dygraph.PLUGINS && Dygraph.Plugins && Dygraph.Plugins.Legend)
    Dygraph.PLUGINS = Dygraph.PLUGINS.filter(function (p) { return p !== Dygraph.Plugins.Legend; });
}
function sourceLabel(id) {
  if (id === 'sketch') return tr('sketch_printed');
  return id === 'truth' || id === 'accel' || id === 'pots' ? tr(id) : id;
}
// Each source's colour, the same in the HUD and the plots.
function sourceColour(id) {
  if (id === 'truth') return '#000000';
  if (id === 'accel') return '#999999';
  if (id === 'pots') return '#a0522d';
  if (id === 'sketch') return '#e6007e';
  if (id === 'sketch-truth') return '#555555';
  var k = info.estimators.indexOf(id);
  return k >= 0 ? PALETTE[k % PALETTE.length] : '#555555';
}
function buildPlots() {
  dropDygraphsLegend();
  var colourOf = {}, idOfLabel = {};
  ['truth', 'accel', 'pots', 'sketch'].concat(info.estimators).forEach(function (id) {
    colourOf[sourceLabel(id)] = sourceColour(id);
    idOfLabel[sourceLabel(id)] = id;
  });
  var angleOptions = function (axis) {
    return {title: tr('plot_' + axis), ylabel: '', maxSeries: 4 + info.estimators.length, wrap: axis === 'yaw' ? 360 : 0,
            colour: function (l) { return colourOf[l] || '#555555'; },
            width: function (l) { return l === tr('truth') ? 2 : 1.4; },
            dash: function (l) { return l === tr('truth') ? [6, 4] : null; },
            hidden: function (l) { return !!hiddenSources[idOfLabel[l]]; }, minSpan: 10};
  };
  AXES.forEach(function (a) { plots[a] = new RollingPlot($('plot-' + a), $('plot-' + a + '-legend'), angleOptions(a)); });
  plotter = new RollingPlot($('plotter'), $('plotter-legend'), {title: '', ylabel: '', maxSeries: 8, wrap: 0,
    colour: function (l, i) { return PALETTE[i % PALETTE.length]; }});
}
function pushPlots(s) {
  AXES.forEach(function (axis) {
    var v = {};
    ['accel', 'pots'].concat(info.estimators, ['sketch', 'truth']).forEach(function (id) {  // the truth last: on top
      var a = sourceAngles(s, id);
      if (a && typeof a[axis + '_deg'] === 'number') v[sourceLabel(id)] = a[axis + '_deg'];
    });
    plots[axis].push(s.t_s, v);
  });
}

// ---------------------------------------------------------------------------------------------------------------------
// The serial monitor: the lines the sketch printed since the last state (the last serial_total - seen of the array),
// appended, at most SERIAL_MAX kept; autoscroll unless the user scrolled up. Their values go to the Serial Plotter.
var SERIAL_MAX = 2000;
var serial = {seen: 0, pending: [], chunks: [], lines: 0, prevT: null};
function ingestSerial(s) {
  var total = typeof s.serial_total === 'number' ? s.serial_total : 0;
  var lines = s.serial || [], values = s.serial_values || [];
  if (total < serial.seen) serial.seen = 0;  // the server started again
  var fresh = total - serial.seen;
  var t0 = serial.prevT === null || serial.prevT > s.t_s ? s.t_s : serial.prevT;
  serial.prevT = s.t_s;
  if (fresh <= 0) return;
  var take = Math.min(fresh, lines.length);
  if (fresh > take) serial.pending.push(tr('serial_missed', fresh - take));
  for (var k = 0; k < take; ++k) {
    var i = lines.length - take + k;
    serial.pending.push(String(lines[i]));
    if (values[i] && typeof values[i] === 'object') plotter.push(t0 + (s.t_s - t0) * (k + 1) / take, values[i]);
  }
  serial.seen = total;
}
// One block element per batch of lines: appending lays out the new block only, not the whole monitor. `atBottom`
// is read at the start of the animation frame, before the frame's writes (no extra layout).
function serialAtBottom() {
  var box = $('serial');
  return box.scrollHeight - box.scrollTop - box.clientHeight < 6;
}
function renderSerial(atBottom) {
  if (!serial.pending.length) return;
  var box = $('serial');
  var n = serial.pending.length;
  var node = el('div', {}, serial.pending.join('\n'));
  serial.pending = [];
  box.appendChild(node);
  serial.chunks.push({node: node, lines: n});
  serial.lines += n;
  while (serial.lines > SERIAL_MAX && serial.chunks.length > 1) {
    var old = serial.chunks.shift();
    box.removeChild(old.node);
    serial.lines -= old.lines;
  }
  if (atBottom) box.scrollTop = 1e9;
  $('serial-paused').hidden = atBottom;
}
function bindSerial() {
  var box = $('serial');
  box.addEventListener('scroll', function () { $('serial-paused').hidden = serialAtBottom(); });
  $('serial-clear').addEventListener('click', function () {
    box.textContent = '';
    serial.chunks = [];
    serial.lines = 0;
    plotter.clear();
    $('serial-paused').hidden = true;
  });
}

// ---------------------------------------------------------------------------------------------------------------------
// The 3-D view: a new frame is fetched when the state's counter passes the one shown and the previous has loaded
// (never two requests at once). fetch() rather than img.src: the frame's number and time come in its headers. A
// server whose states carry no counter gets a request per frame period (info.frame.hz) instead.
var frame = {enabled: true, counted: false, wanted: 0, shown: -1, inFlight: false, retryAt: 0, url: null, incoming: null,
             since: 0, periodMs: 40, loads: [], fetchMs: 0, fetches: 0};  // loads: the last second's (the view's rate)
function wantFrame(n) {
  frame.counted = typeof n === 'number';
  if (frame.counted && n > frame.wanted) frame.wanted = n;
  loadFrame();
}
function loadFrame() {
  var now = performance.now();
  if (!frame.enabled || frame.inFlight || now < frame.retryAt) return;
  var waits = info.frame && info.frame.after;  // the server holds the request until the next frame: ask at once
  if (!waits && (frame.counted ? frame.wanted < 1 || frame.wanted <= frame.shown : now - frame.since < frame.periodMs))
    return;
  frame.inFlight = true;
  frame.since = now;
  var n = frame.wanted;
  // A server that says so answers api/frame.jpg?after=N when the frame after the one shown is encoded.
  var query = info.frame && info.frame.after ? {after: Math.max(frame.shown, 0)} : {n: n};
  fetch(apiUrl('api/frame.jpg', query), {cache: 'no-store'}).then(function (r) {
    if (!r.ok) throw new Error(r.status + ' ' + r.statusText);
    var xf = parseInt(r.headers.get('X-Frame'), 10), ts = parseFloat(r.headers.get('X-Sim-Time'));
    return r.blob().then(function (b) { return {blob: b, n: isFinite(xf) ? Math.max(xf, n) : n, t: ts}; });
  }).then(function (f) {
    if (f.n === frame.shown) {  // the one shown already (polled without a counter): not decoded again
      frame.inFlight = false;
      return;
    }
    frame.incoming = {url: URL.createObjectURL(f.blob), n: f.n, t: f.t};
    $('view').src = frame.incoming.url;
  }).catch(function (e) { frameFailed(e.message); });
}
function frameFailed(message) {
  if (frame.incoming) URL.revokeObjectURL(frame.incoming.url);
  frame.incoming = null;
  frame.inFlight = false;
  frame.retryAt = performance.now() + 500;
  setText($('view-caption'), tr('frame_error', message));
}
function bindView() {
  var img = $('view');
  img.width = info.frame && info.frame.width || 640;
  img.height = info.frame && info.frame.height || 480;
  frame.enabled = !(info.frame && info.frame.enabled === false);
  if (info.frame && info.frame.hz > 0) frame.periodMs = 1000 / info.frame.hz;
  img.hidden = !frame.enabled;
  $('view-off').hidden = frame.enabled;
  setText($('view-off'), tr('view_off'));
  img.addEventListener('load', function () {
    var f = frame.incoming;
    if (!f) return;
    if (frame.url) URL.revokeObjectURL(frame.url);
    frame.url = f.url;
    frame.shown = f.n;
    frame.incoming = null;
    frame.inFlight = false;
    var now = performance.now();
    frame.fetchMs += now - frame.since;
    frame.fetches++;
    frame.loads.push(now);
    while (frame.loads[0] < now - 1000) frame.loads.shift();
    img.dataset.frame = f.n;
    setText($('view-caption'), tr('frame_caption', f.n, num(f.t, 2)));
    if (selftest) selftest.frameLoaded(f.n, f.t, performance.now());
    loadFrame();
  });
  img.addEventListener('error', function () { frameFailed('JPEG'); });
}

// ---------------------------------------------------------------------------------------------------------------------
// Buttons: the sketch's push buttons, the impulses, back to the start, the recording.
function buildButtons() {
  var buttons = $('buttons');
  buttons.textContent = '';
  info.buttons.forEach(function (b) {
    var e = buttons.appendChild(el('button', {type: 'button', id: 'press-' + b.pin}, b.label || ('D' + b.pin)));
    e.addEventListener('click', function () { postAndReport('api/press', {pin: b.pin, hold_s: 0.3}).catch(function () {}); });
  });
  var impulses = $('impulses');
  impulses.textContent = '';
  info.impulses.forEach(function (kind) {
    var label = STRINGS.en['impulse_' + kind] !== undefined ? tr('impulse_' + kind) : kind;
    var e = impulses.appendChild(el('button', {type: 'button', id: 'impulse-' + kind}, label));
    e.addEventListener('click', function () { postAndReport('api/impulse', {kind: kind}).catch(function () {}); });
  });
  var rest = $('rest');
  rest.hidden = info.joints.length === 0;
  rest.addEventListener('click', function () {
    var v = {};
    info.joints.forEach(function (j) { v[j.name] = j.value; });
    setTargets(v);
  });
  $('record').addEventListener('click', toggleRecord);
}
var recording = {busy: false, writing: false};
function toggleRecord() {
  if (recording.busy) return;
  recording.busy = true;
  var stop = !!(last && last.recording);
  recording.writing = stop;
  renderRecord();
  postAndReport('api/record', {action: stop ? 'stop' : 'start'}).then(function (r) {
    if (stop) showRecordResult(r);
    else if (last) last.recording = !!r.recording;
  }).catch(function () {}).then(function () {
    recording.busy = false;
    recording.writing = false;
    renderRecord();
  });
}
function showRecordResult(r) {
  var box = $('record-result');
  box.textContent = '';
  var dl = box.appendChild(el('dl'));
  [['record_dir', r.run_dir], ['record_scenario', r.scenario]].forEach(function (p) {
    if (!p[1]) return;
    dl.appendChild(el('dt', {}, tr(p[0])));
    dl.appendChild(el('dd')).appendChild(el('code', {}, p[1]));
  });
  if (typeof r.duration_s === 'number') box.appendChild(el('p', {}, tr('record_duration', num(r.duration_s, 1))));
  if (typeof r.replay_max_dev_deg === 'number') box.appendChild(el('p', {}, tr('record_dev', num(r.replay_max_dev_deg, 3))));
  if (r.scenario) {
    var p = box.appendChild(el('p', {}, tr('record_replay')));
    p.appendChild(el('code', {}, 'imubench run ' + r.scenario));
  }
}
function renderRecord() {
  var b = $('record');
  var on = !!(last && last.recording);
  b.disabled = recording.writing || !last;
  b.classList.toggle('on', on && !recording.writing);
  setText(b, recording.writing ? tr('record_writing')
             : on ? tr('record_stop', num(typeof last.record_t_s === 'number' ? last.record_t_s : 0, 1)) : tr('record_start'));
}

// ---------------------------------------------------------------------------------------------------------------------
// The status line and the alerts.
var connection = {open: false, everOpen: false, detail: ''};  // detail: why the last attempt failed
function renderStatus(s) {
  var dot = $('st-conn');
  dot.classList.toggle('on', connection.open);
  dot.title = connection.open ? tr('connected') : tr('disconnected');
  if (s) setText($('st-text'), tr('status', num(s.t_s, 1), num(s.realtime_factor, 2)));
  $('alert-conn').hidden = connection.open || !connection.everOpen;
  setText($('alert-conn'), tr('conn_lost') + (connection.detail ? ' (' + connection.detail + ')' : ''));
  if (!s) return;
  $('alert-slow').hidden = s.keeping_up !== false;
  setText($('alert-slow'), tr('slow', num(s.realtime_factor, 2)));
  $('alert-calib').hidden = !s.calibrating;
  setText($('alert-calib'), tr('calibrating'));
  var w = s.warnings || [], list = $('warnings');
  var joined = w.join('\n');
  if (list.dataset.text !== joined) {
    list.dataset.text = joined;
    list.textContent = '';
    w.forEach(function (m) { list.appendChild(el('li', {}, m)); });
  }
  list.hidden = w.length === 0;
}

// ---------------------------------------------------------------------------------------------------------------------
// The stream: a state about 25 times a second. Ingested at once (serial lines, plots' points, the frame's request),
// drawn at the next animation frame. A lost stream is reopened (the browser retries by itself while it can; a closed
// one, or one silent for 3 s, is reopened here after asking api/info again: a server started again with another
// setup reloads the page).
var stream = {source: null, lastMessage: 0, retryMs: 1000, timer: null};
var renderScheduled = false, renderStats = {n: 0, totalMs: 0, maxMs: 0, plotsMs: 0};
var stateTimes = [];  // the last second's arrivals (the stream's rate)
function onState(s) {
  var now = performance.now();
  stateTimes.push(now);
  while (stateTimes[0] < now - 1000) stateTimes.shift();
  if (last && s.t_s < last.t_s - 0.5) {  // time went back: the server started again
    AXES.forEach(function (a) { plots[a].clear(); });
    plotter.clear();
    serial.prevT = null;
  }
  ingestSerial(s);
  pushPlots(s);
  last = s;
  wantFrame(s.frame);
  if (selftest) selftest.state(s, now);
  if (!renderScheduled) {
    renderScheduled = true;
    requestAnimationFrame(render);
  }
}
function render() {
  renderScheduled = false;
  var s = last, t0 = performance.now();
  var serialStuck = serial.pending.length ? serialAtBottom() : true;  // before any write
  renderStatus(s);
  if (s) {
    renderHud(s);
    syncTargets(s);
    renderLcd(s);
    renderSerial(serialStuck);
    renderRecord();
    var t1 = performance.now();
    AXES.forEach(function (a) { plots[a].draw(s.t_s); });
    plotter.draw(s.t_s);
    renderStats.plotsMs += performance.now() - t1;
  }
  var ms = performance.now() - t0;
  renderStats.n++;
  renderStats.totalMs += ms;
  renderStats.maxMs = Math.max(renderStats.maxMs, ms);
  if (selftest) selftest.publish();
}
function connect() {
  var es = new EventSource(apiUrl('api/stream'));
  stream.source = es;
  stream.lastMessage = performance.now();
  es.onmessage = function (e) {
    stream.lastMessage = performance.now();
    stream.retryMs = 1000;
    if (!connection.open) {
      connection.open = connection.everOpen = true;
      renderStatus(last);
    }
    var s;
    try { s = JSON.parse(e.data); } catch (err) { showError('api/stream: ' + err.message); return; }
    onState(s);
  };
  es.onerror = function () {
    connection.open = false;
    renderStatus(last);
    if (es.readyState === EventSource.CLOSED) reconnect();
  };
}
function reconnect() {
  if (stream.timer) return;
  if (stream.source) stream.source.close();
  stream.source = null;
  connection.open = false;
  renderStatus(last);
  stream.timer = setTimeout(function () {
    stream.timer = null;
    getJson('api/info').then(function (again) {
      connection.detail = '';
      if (infoKey(again) !== infoKey(info)) { location.reload(); return; }
      connect();
    }).catch(function (e) {
      connection.detail = e.message;  // e.g. 403: a server started again has another token
      stream.retryMs = Math.min(stream.retryMs * 2, 8000);
      reconnect();
    });
  }, stream.retryMs);
}
function watchStream() {
  setInterval(function () {
    if (stream.source && performance.now() - stream.lastMessage > 3000) reconnect();
  }, 1000);
}
function infoKey(i) {
  return JSON.stringify([i.setup, i.scenario, i.lang, i.sketch, i.estimators, i.buttons, (i.joints || []).map(function (j) {
    return [j.name, j.unit, j.min, j.max];
  })]);
}

// ---------------------------------------------------------------------------------------------------------------------
// Putting the page together once api/info has answered.
function translateStatic() {
  document.documentElement.lang = lang;
  document.title = tr('title');
  Array.prototype.forEach.call(document.querySelectorAll('[data-s]'), function (e) { e.textContent = tr(e.dataset.s); });
  $('errors-close').title = tr('close');
}
function build() {
  lang = info.lang === 'fr' ? 'fr' : 'en';
  translateStatic();
  setText($('scenario'), info.scenario || '');
  if (info.scenario) document.title = tr('title') + ' · ' + info.scenario;
  setText($('description'), info.description || '');
  setText($('drag-help'), STRINGS.en['drag_' + info.setup] !== undefined ? tr('drag_' + info.setup) : '');
  setText($('keys-help'), STRINGS.en['keys_' + info.setup] !== undefined ? tr('keys_' + info.setup) : '');
  $('view-box').classList.toggle('movable', Object.keys(setupMap(DRAG)).length > 0);
  setText($('serial-paused'), tr('serial_paused'));
  setRich($('no-sketch'), tr('no_sketch'));
  setText($('plots-help'), tr('toggle_hint'));
  $('serial-box').hidden = !info.sketch;
  $('no-sketch').hidden = !!info.sketch;
  $('lcd-box').hidden = true;
  buildSliders();
  buildHud();
  buildLcd();
  buildPlots();
  buildButtons();
  bindView();
  bindMoving();
  bindSerial();
  $('errors-close').addEventListener('click', function () { $('errors').hidden = true; });
  renderRecord();
}
function start() {
  translateStatic();
  setText($('st-text'), tr('loading'));
  getJson('api/info').then(function (i) {
    info = i;
    ['joints', 'estimators', 'buttons', 'impulses'].forEach(function (k) { if (!Array.isArray(info[k])) info[k] = []; });
    build();
    connect();
    watchStream();
  }).catch(function (e) {
    setRich($('st-text'), tr('no_info', e.message));
    setTimeout(start, 2000);
  });
}

// ---------------------------------------------------------------------------------------------------------------------
// #selftest: the input-to-screen latency, measured on the page's own events. At a slider's input event (a real one,
// dispatched by the test) the time is taken; then (a) the first state whose joint moved at least 0.5 (° or the joint's
// unit) toward the new target, (b) the first frame image loaded after that state and rendered at its time or later
// (X-Sim-Time: it shows the move; also kept: the first frame loaded after that state, whatever its time). An
// input starts a measurement when none runs and the joint is at rest; the results go into <pre id="selftest"> as JSON.
function Selftest() {
  this.errors = [];
  this.samples = [];
  this.current = null;
  this.states = 0;
  this.missing = [];
  var self = this;
  window.addEventListener('error', function (e) { self.errors.push(String(e.message || e)); });
  window.addEventListener('unhandledrejection', function (e) { self.errors.push('unhandled rejection: ' + String(e.reason)); });
  ['en', 'fr'].forEach(function (a) {
    var b = a === 'en' ? 'fr' : 'en';
    for (var k in STRINGS[a]) if (STRINGS[b][k] === undefined) self.missing.push(b + ':' + k);
  });
}
Selftest.prototype.hud = function () {
  return AXES.map(function (a) { var e = $('hud-truth-' + a); return e ? e.textContent : ''; }).join(' ');
};
Selftest.prototype.input = function (joint, value) {
  // Only from rest: the joint at its target (an input in the middle of a motion would measure nothing).
  if (this.current || !last || !last.joints || typeof last.joints[joint] !== 'number' || !last.targets ||
      Math.abs(last.joints[joint] - last.targets[joint]) > 0.25) return;
  this.current = {joint: joint, t0: performance.now(), v0: last.joints[joint], target: value, hud0: this.hud(),
                  frame0: frame.shown, stateMs: null, stateAt: null, stateFrame: null};
};
Selftest.prototype.posted = function (now) {  // the first POST answered after the input
  if (this.current && this.current.postMs === undefined) this.current.postMs = now - this.current.t0;
};
Selftest.prototype.state = function (s, now) {
  this.states++;
  var c = this.current;
  if (c && now - c.t0 > 5000) {
    this.samples.push({joint: c.joint, timeout: true});
    this.current = null;
    return;
  }
  if (!c || c.stateMs !== null) return;
  var v = s.joints ? s.joints[c.joint] : null, dir = Math.sign(c.target - c.v0);
  if (dir !== 0 && typeof v === 'number' && (v - c.v0) * dir >= 0.5) {
    c.stateMs = now - c.t0;
    c.stateAt = now;
    c.stateFrame = typeof s.frame === 'number' ? s.frame : -1;
    c.stateT = s.t_s;
  }
};
Selftest.prototype.frameLoaded = function (n, t, now) {
  // A frame of that state's time or later (X-Sim-Time), else of its counter or later.
  var c = this.current;
  if (!c || c.stateMs === null || now < c.stateAt) return;
  if (c.anyMs === undefined) c.anyMs = now - c.t0;  // the first frame after that state, whatever its time
  if (isFinite(t) && typeof c.stateT === 'number' ? t < c.stateT - 1e-6 : n < c.stateFrame) return;
  this.samples.push({joint: c.joint, post_ms: c.postMs, state_ms: c.stateMs, screen_ms: now - c.t0, any_frame_ms: c.anyMs,
                    frame_after_state_ms: now - c.stateAt, hud0: c.hud0, frame0: c.frame0});
  this.current = null;
};
Selftest.prototype.publish = function () {
  var ok = this.samples.filter(function (s) { return !s.timeout; });
  function stat(key, f) {
    var v = ok.map(function (s) { return s[key]; }).sort(function (a, b) { return a - b; });
    return v.length ? Math.round(f(v) * 10) / 10 : null;
  }
  var median = function (v) { return v[(v.length - 1) >> 1]; }, max = function (v) { return v[v.length - 1]; };
  var first = ok[0] || {};
  var r = {
    streaming: this.states > 0, states: this.states, samples: ok.length, timeouts: this.samples.length - ok.length,
    state_latency_ms: first.state_ms !== undefined ? Math.round(first.state_ms * 10) / 10 : null,
    screen_latency_ms: first.screen_ms !== undefined ? Math.round(first.screen_ms * 10) / 10 : null,
    state_latency_ms_median: stat('state_ms', median), screen_latency_ms_median: stat('screen_ms', median),
    screen_latency_ms_max: stat('screen_ms', max), post_ms_median: stat('post_ms', median),
    first_frame_after_state_ms_median: stat('any_frame_ms', median),
    frame_after_state_ms_median: stat('frame_after_state_ms', median),
    hud_changed: ok.length > 0 && this.hud() !== first.hud0, frame_changed: ok.length > 0 && frame.shown > first.frame0,
    frame_shown: frame.shown, frames_per_s: frame.loads.length, states_per_s: stateTimes.length,
    frame_fetch_ms_mean: frame.fetches ? Math.round(frame.fetchMs / frame.fetches * 10) / 10 : null, render_ms_mean: renderStats.n ? Math.round(renderStats.totalMs / renderStats.n * 100) / 100 : null,
    render_ms_max: Math.round(renderStats.maxMs * 100) / 100,
    plots_ms_mean: renderStats.n ? Math.round(renderStats.plotsMs / renderStats.n * 100) / 100 : null, errors: this.errors, missing_strings: this.missing,
  };
  r.ok = r.streaming && r.samples > 0 && r.timeouts === 0 && r.hud_changed && r.frame_changed && !r.errors.length &&
         !r.missing_strings.length;
  window.liveSelftest = r;
  var pre = $('selftest');
  pre.hidden = false;
  pre.textContent = JSON.stringify(r);
};

if (location.hash === '#selftest') selftest = new Selftest();
start();
})();
