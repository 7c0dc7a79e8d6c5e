// The lookdev page: draws the frames the server streams and turns the artist's input into the
// messages of docs/serve.md. All rendering, picking and painting happens on the server; the
// page holds only the view parameters. `window.hds` exposes its state to the browser tests.
'use strict';

const hds = {
  scene: null, frames: 0, relitFrames: 0, lastFrame: null, picked: null, errors: [], saved: null,
  latencies: {},   // message type -> [ms from input event to the frame drawn]
  renderMs: {},    // message type -> [ms the server took to render the frames showing it]
  sent: new Map(), // seq -> {kind, t0}
};
window.hds = hds;

const $ = (id) => document.getElementById(id);
const frameCanvas = $('frame'), overlay = $('overlay');
const ctx = frameCanvas.getContext('2d'), octx = overlay.getContext('2d');
let socket = null, seq = 0, mode = 'orbit', gesture = 0, lightPath = '';
let orbit = null, pendingFrame = null;

function log(text, error) {
  const li = document.createElement('li');
  li.textContent = text;
  if (error) li.className = 'error';
  $('log').prepend(li);
  while ($('log').children.length > 50) $('log').lastChild.remove();
}

function send(message) {
  message.seq = ++seq;
  hds.sent.set(message.seq, { kind: message.type, t0: performance.now() });
  socket.send(JSON.stringify(message));
  return message.seq;
}

function connect() {
  socket = new WebSocket(`ws://${location.host}/ws`);
  socket.binaryType = 'arraybuffer';
  socket.onmessage = (event) => {
    if (typeof event.data !== 'string') return drawFrame(event.data);
    const m = JSON.parse(event.data);
    if (m.type === 'scene') return showScene(m);
    if (m.type === 'frame') return (pendingFrame = m);
    if (m.type === 'picked') {
      hds.sent.delete(m.seq);  // answered: no frame needs to show it
      return showPicked(m);
    }
    if (m.type === 'error') { hds.errors.push(m); return log(m.message, true); }
    if (m.type === 'saved') { hds.saved = m; return log(`saved ${m.layer} and ${m.strokes}`); }
    if (m.type === 'reloaded') {
      hds.reloads = (hds.reloads || 0) + 1;
      return log(`the stage changed on disk: reloaded${m.problems.length ? ' (' + m.problems.join('; ') + ')' : ''}`, m.problems.length > 0);
    }
    if (m.type === 'painted') return log(`stroke ${m.strokes} on ${m.mesh}: ${m.changedVertices} vertices`);
  };
  socket.onclose = () => log('the server closed the connection', true);
}

function drawFrame(buffer) {
  const m = pendingFrame;
  if (!m) return;
  pendingFrame = null;
  if (frameCanvas.width !== m.width) {
    frameCanvas.width = overlay.width = m.width;
    frameCanvas.height = overlay.height = m.height;
  }
  ctx.putImageData(new ImageData(new Uint8ClampedArray(buffer), m.width, m.height), 0, 0);
  hds.frames++;
  hds.lastFrame = m;
  if (m.relit) hds.relitFrames++;
  // The latency of every input this frame is the first to show (interactive frames only).
  if (m.supersample === 1) (hds.renderMs[m.kind] = hds.renderMs[m.kind] || []).push(m.ms);
  if (m.supersample === 1)
    for (const [s, sent] of hds.sent)
      if (s <= m.seq) {
        (hds.latencies[sent.kind] = hds.latencies[sent.kind] || []).push(performance.now() - sent.t0);
        hds.sent.delete(s);
      }
  $('status').textContent = `${m.width}x${m.height} ${m.supersample}x${m.supersample} ` +
    `${m.ms.toFixed(0)} ms ${m.relit ? 'relit' : m.passes.join(',')}`;
  drawGizmo();
}

function showScene(s) {
  hds.scene = s;
  orbit = s.orbit;
  $('stage').textContent = s.stage;
  const cam = $('camera');
  cam.length = 1;
  for (const c of s.cameras) cam.add(new Option(c, c));
  $('lights').innerHTML = '';
  s.lights.forEach((l, i) => {
    const label = document.createElement('label');
    label.innerHTML = `<input type="radio" name="light" value="${l.path}"> ${l.path}`;
    label.firstChild.checked = i === 0;
    label.firstChild.onchange = () => (lightPath = l.path);
    $('lights').append(label);
  });
  lightPath = s.lights.length ? s.lights[0].path : '';
  $('prims').innerHTML = '';
  for (const p of s.prims) {
    const li = document.createElement('li');
    const depth = p.path.split('/').length - 2;
    li.textContent = `${'  '.repeat(depth)}${p.path.split('/').pop()} (${p.type})`;
    li.dataset.path = p.path;
    li.onclick = () => send({ type: 'select', prim: p.path });
    $('prims').append(li);
  }
  const t = $('time');
  t.min = s.time.start; t.max = s.time.end; t.value = s.time.now;
  $('timeLabel').textContent = s.time.now;
}

// --- the view: orbit, pan, zoom -------------------------------------------------------------

function cameraBasis() {  // right, up, back (toward the eye) in world space, Y-up or Z-up
  const y = orbit.yaw * Math.PI / 180, p = orbit.pitch * Math.PI / 180;
  let back = [Math.sin(y) * Math.cos(p), Math.sin(p), Math.cos(y) * Math.cos(p)];
  let up = [-Math.sin(y) * Math.sin(p), Math.cos(p), -Math.cos(y) * Math.sin(p)];
  let right = [Math.cos(y), 0, -Math.sin(y)];
  if (hds.scene.upAxis === 'Z') {
    const z = (v) => [v[0], -v[2], v[1]];
    back = z(back); up = z(up); right = z(right);
  }
  return { right, up, back };
}

function sendView() {
  $('camera').value = '';
  send({ type: 'view', target: orbit.target, yaw: orbit.yaw, pitch: orbit.pitch, distance: orbit.distance });
}

// Canvas pixels (CSS pixels scaled to the frame's own resolution).
function framePoint(event) {
  const r = frameCanvas.getBoundingClientRect();
  return [(event.clientX - r.left) * frameCanvas.width / r.width,
          (event.clientY - r.top) * frameCanvas.height / r.height];
}

// The direction toward the light for a pointer at `p`: a virtual trackball, the hemisphere
// facing the viewer.
function lightDirection(p) {
  const x = p[0] / frameCanvas.width * 2 - 1, y = 1 - p[1] / frameCanvas.height * 2;
  const len = Math.hypot(x, y);
  const [sx, sy] = len > 1 ? [x / len, y / len] : [x, y];
  const sz = Math.sqrt(Math.max(0, 1 - sx * sx - sy * sy));
  const b = cameraBasis();
  return [0, 1, 2].map((i) => b.right[i] * sx + b.up[i] * sy + b.back[i] * sz);
}

let drag = null;
overlay.addEventListener('mousedown', (e) => {
  e.preventDefault();
  const p = framePoint(e);
  drag = { x: e.clientX, y: e.clientY, points: [p], pan: e.shiftKey || e.button === 1 };
  gesture++;
  if (mode === 'select') send({ type: 'pick', x: Math.floor(p[0]), y: Math.floor(p[1]) });
  if (mode === 'light' && lightPath) aimLight(p);
});
window.addEventListener('mousemove', (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX; drag.y = e.clientY;
  const p = framePoint(e);
  if (mode === 'orbit' && orbit) {
    if (drag.pan) {
      const b = cameraBasis(), s = orbit.distance * 0.0015;
      orbit.target = orbit.target.map((v, i) => v - (b.right[i] * dx - b.up[i] * dy) * s);
    } else {
      orbit.yaw -= dx * 0.4;
      orbit.pitch = Math.max(-89, Math.min(89, orbit.pitch + dy * 0.4));
    }
    sendView();
  } else if (mode === 'light' && lightPath) {
    aimLight(p);
  } else if (mode === 'paint') {
    drag.points.push(p);
    octx.fillStyle = 'rgba(255, 200, 0, 0.6)';
    octx.beginPath();
    octx.arc(p[0], p[1], 2, 0, 2 * Math.PI);
    octx.fill();
  }
});
window.addEventListener('mouseup', () => {
  if (drag && mode === 'paint') sendStroke(drag.points);
  drag = null;
});
overlay.addEventListener('wheel', (e) => {
  e.preventDefault();
  if (!orbit) return;
  orbit.distance *= Math.exp(e.deltaY * 0.001);
  sendView();
}, { passive: false });

function aimLight(p) {
  send({ type: 'light', prim: lightPath, direction: lightDirection(p), gesture });
  lastLight = p;
}

function sendStroke(points) {
  const stroke = {
    brush: $('brushKind').value, mode: $('brushMode').value, target: $('brushTarget').value,
    bandWidth: Number($('brushBand').value), magnitude: Number($('brushMagnitude').value),
  };
  if (lightPath) stroke.light = lightPath;
  send({ type: 'stroke', stroke, radiusPixels: Number($('brushRadius').value),
         points: points.map((p) => [Math.floor(p[0]), Math.floor(p[1])]) });
}

// The chosen light's direction as a line from the viewport's centre (the thesis's light
// gizmo), drawn over the frame.
let lastLight = null;
function drawGizmo() {
  octx.clearRect(0, 0, overlay.width, overlay.height);
  if (mode !== 'light' || !lastLight) return;
  const cx = overlay.width / 2, cy = overlay.height / 2;
  octx.strokeStyle = '#ffd54a';
  octx.lineWidth = 2;
  octx.beginPath();
  octx.moveTo(cx, cy);
  octx.lineTo(lastLight[0], lastLight[1]);
  octx.stroke();
  octx.beginPath();
  octx.arc(lastLight[0], lastLight[1], 6, 0, 2 * Math.PI);
  octx.stroke();
}

// --- the material panel ---------------------------------------------------------------------

const toSrgb = (l) => Math.round(255 * (l <= 0.0031308 ? 12.92 * l : 1.055 * Math.pow(l, 1 / 2.4) - 0.055));
const toLinear = (s) => (s <= 0.04045 ? s / 12.92 : Math.pow((s + 0.055) / 1.055, 2.4));
const hex = (rgb) => '#' + rgb.map((v) => Math.max(0, Math.min(255, toSrgb(v))).toString(16).padStart(2, '0')).join('');
const fromHex = (h) => [1, 3, 5].map((i) => toLinear(parseInt(h.substr(i, 2), 16) / 255));

function showPicked(m) {
  hds.picked = m;
  for (const li of $('prims').children) li.classList.toggle('picked', li.dataset.path === m.prim);
  const panel = $('material');
  panel.innerHTML = '';
  $('materialPath').textContent = m.material ? m.material.path : '';
  if (!m.prim) return (panel.innerHTML = '<p class="hint">background</p>');
  if (!m.material || !m.material.path) return (panel.innerHTML = '<p class="hint">no material bound</p>');
  for (const shader of m.material.shaders) {
    const h = document.createElement('h4');
    h.textContent = `${shader.path.split('/').pop()} (${shader.id})`;
    panel.append(h);
    for (const input of shader.inputs) panel.append(control(shader.path, input));
  }
}

// One control per input, by its type: numbers as number fields (a range slider for a lone
// float), a lone bool as a checkbox (the line types), colours as colour pickers (the value is
// linear, the picker sRGB), text as text.
function control(shaderPath, input) {
  const div = document.createElement('div');
  div.className = 'input';
  div.title = input.doc || '';
  div.innerHTML = `<div class="name">${input.name.replace('inputs:', '')}${input.connected ? ' (connected)' : ''}</div>`;
  const v = input.value;
  const set = (value, g) => send({ type: 'set', prim: shaderPath, attribute: input.name, value, gesture: g || 0 });
  const base = input.typeName.replace('[]', '');
  if (v.numbers && (base === 'color3f' || base === 'color3d')) {
    const colours = [];
    for (let i = 0; i + 2 < v.numbers.length; i += 3) colours.push(v.numbers.slice(i, i + 3));
    colours.forEach((c, k) => {
      const picker = document.createElement('input');
      picker.type = 'color';
      picker.value = hex(c);
      picker.dataset.input = input.name;
      picker.dataset.index = k;
      picker.oninput = () => {
        colours[k] = fromHex(picker.value);
        set({ numbers: colours.flat() }, gesture);
      };
      picker.onchange = () => gesture++;
      div.append(picker);
    });
  } else if (v.numbers && base === 'bool' && !v.array) {
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = v.numbers[0] !== 0;
    box.dataset.input = input.name;
    box.onchange = () => set({ numbers: [box.checked ? 1 : 0] });
    div.append(box);
  } else if (v.numbers) {
    const numbers = v.numbers.slice();
    numbers.forEach((n, k) => {
      const field = document.createElement('input');
      field.type = 'number';
      field.step = 'any';
      field.value = n;
      field.dataset.input = input.name;
      field.dataset.index = k;
      field.onchange = () => {
        numbers[k] = Number(field.value);
        set({ numbers });
      };
      div.append(field);
    });
    // Arrays grow and shrink by whole elements (a width curve's points, a ramp's positions):
    // a new element repeats the last one.
    const elementWidth = { float2: 2, float3: 3, double2: 2, double3: 3 }[base] || 1;
    if (v.array) {
      const grow = document.createElement('button');
      grow.textContent = '+';
      grow.className = 'grow';
      grow.dataset.input = input.name;
      // The panel is asked for again, so that it shows the new number of fields.
      const reselect = () => send({ type: 'select', prim: hds.picked.prim });
      grow.onclick = () => {
        const last = numbers.length ? numbers.slice(-elementWidth) : new Array(elementWidth).fill(0);
        set({ numbers: numbers.concat(last) });
        reselect();
      };
      const shrink = document.createElement('button');
      shrink.textContent = '−';
      shrink.className = 'shrink';
      shrink.dataset.input = input.name;
      shrink.disabled = numbers.length === 0;
      shrink.onclick = () => {
        set({ numbers: numbers.slice(0, -elementWidth) });
        reselect();
      };
      div.append(grow, shrink);
    }
    if (numbers.length === 1 && !v.array && base !== 'int' && base !== 'bool') {
      const slider = document.createElement('input');
      slider.type = 'range';
      slider.min = Math.min(0, numbers[0] * 2); slider.max = Math.max(1, numbers[0] * 2); slider.step = 'any';
      slider.value = numbers[0];
      slider.oninput = () => {
        div.querySelector('input[type=number]').value = slider.value;
        set({ numbers: [Number(slider.value)] }, gesture);
      };
      slider.onchange = () => gesture++;
      div.append(slider);
    }
  } else if (v.strings) {
    const field = document.createElement('input');
    field.type = 'text';
    field.value = v.strings.join(', ');
    field.dataset.input = input.name;
    field.onchange = () => set({ strings: v.array ? field.value.split(',').map((s) => s.trim()) : [field.value] });
    div.append(field);
  }
  return div;
}

// --- the rest of the page -------------------------------------------------------------------

for (const b of document.querySelectorAll('button.mode'))
  b.onclick = () => {
    mode = b.dataset.mode;
    for (const o of document.querySelectorAll('button.mode')) o.classList.toggle('active', o === b);
    $('brush').hidden = mode !== 'paint';
    drawGizmo();
  };
$('undo').onclick = () => send({ type: 'undo' });
$('redo').onclick = () => send({ type: 'redo' });
$('save').onclick = () => send({ type: 'save' });
window.addEventListener('keydown', (e) => {
  if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === 'z') send({ type: e.shiftKey ? 'redo' : 'undo' });
});
$('camera').onchange = () => {
  if ($('camera').value) send({ type: 'view', camera: $('camera').value });
  else sendView();
};
$('time').oninput = () => {
  $('timeLabel').textContent = $('time').value;
  send({ type: 'time', time: Number($('time').value) });
};
let playing = null;
$('play').onclick = () => {
  if (playing) { clearInterval(playing); playing = null; $('play').textContent = 'Play'; return; }
  $('play').textContent = 'Stop';
  playing = setInterval(() => {
    const t = $('time');
    t.value = Number(t.value) >= Number(t.max) ? t.min : Number(t.value) + 1;
    t.oninput();
  }, 1000 / 24);
};

connect();
