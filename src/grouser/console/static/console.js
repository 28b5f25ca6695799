// grouser console page: draws what the server sends (console/scene.py) and sends the operator's
// controls back. No physics here: the page only places the hull, wheels, belts and shoes at the
// poses it is given. World frame ISO 8855 (x forward, y left, z up).
import * as THREE from "three";
import { OrbitControls } from "/static/vendor/OrbitControls.js";

const $ = (id) => document.getElementById(id);
const canvas = $("view");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
const scene3 = new THREE.Scene();
scene3.background = new THREE.Color(0x9fb6c8);
scene3.add(new THREE.HemisphereLight(0xe8f0ff, 0x4a4030, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(-30, -40, 80);
scene3.add(sun);

const cams = {};
for (const name of ["onboard", "chase", "orbit"]) {
  const c = new THREE.PerspectiveCamera(name === "onboard" ? 70 : 50, 1, 0.02, 2000);
  c.up.set(0, 0, 1);
  cams[name] = c;
}
cams.orbit.position.set(-4, -6, 3);
const orbit = new OrbitControls(cams.orbit, canvas);
let camera = "chase";
const world = new THREE.Group();   // everything the scene message builds
scene3.add(world);

const state = { scene: null, frame: null, hull: null, wheels: [], belts: [], shoes: null,
                fps: 0, frames: 0, bytes: 0, messages: 0, errors: 0, ruts: 0, rutMessages: 0,
                rutBytes: 0, frameMessages: 0, frameBytes: 0 };
window.__console = state;          // read by the browser tests

// -- scene ------------------------------------------------------------------------------------
function checker() {
  const c = document.createElement("canvas");
  c.width = c.height = 64;
  const g = c.getContext("2d");
  g.fillStyle = "#8a8f76"; g.fillRect(0, 0, 64, 64);
  g.fillStyle = "#767b63"; g.fillRect(0, 0, 32, 32); g.fillRect(32, 32, 32, 32);
  const t = new THREE.CanvasTexture(c);
  t.wrapS = t.wrapT = THREE.RepeatWrapping;
  t.magFilter = THREE.NearestFilter;
  return t;
}

function meshOf(m, material, walls = false) {
  const g = new THREE.BufferGeometry();
  const v = new Float32Array(m.vertices);
  g.setAttribute("position", new THREE.BufferAttribute(v, 3));
  // 1 m checker squares in x-y on the ground; on walls along them and up.
  const uv = new Float32Array((v.length / 3) * 2);
  for (let i = 0, j = 0; i < v.length; i += 3, j += 2) {
    uv[j] = walls ? v[i] + v[i + 1] : v[i]; uv[j + 1] = walls ? v[i + 2] : v[i + 1];
  }
  g.setAttribute("uv", new THREE.BufferAttribute(uv, 2));
  g.setIndex(m.faces);
  const flat = g.toNonIndexed();
  flat.computeVertexNormals();
  return new THREE.Mesh(flat, material);
}

// Soil ruts: one texel per soil cell of the scene's lattice, the rut depth in mm (RUT_FULL mm
// and deeper: the darkest shade), multiplied into the ground's colour where its world x-y falls.
const RUT_FULL = 60, RUT_COUNTED = 5, rutStrength = { value: 0.75 };
function rutTexture(L) {
  const t = new THREE.DataTexture(new Uint8Array(L.nx * L.ny), L.nx, L.ny, THREE.RedFormat, THREE.UnsignedByteType);
  t.magFilter = t.minFilter = THREE.LinearFilter;
  t.needsUpdate = true;
  t.userData.mm = new Int32Array(L.nx * L.ny);
  return t;
}

function groundMaterial(s) {
  const mat = new THREE.MeshLambertMaterial({ map: checker(), side: THREE.DoubleSide });
  if (!s.ruts) return mat;
  const L = s.ruts, tex = rutTexture(L);
  state.rutTexture = tex;
  mat.onBeforeCompile = (sh) => {
    sh.uniforms.rutMap = { value: tex };
    sh.uniforms.rutStrength = rutStrength;
    sh.uniforms.rutOrigin = { value: new THREE.Vector2(L.x0, L.y0) };
    sh.uniforms.rutSize = { value: new THREE.Vector2(L.nx * L.dx, L.ny * L.dy) };
    sh.vertexShader = sh.vertexShader.replace("#include <common>", "#include <common>\nvarying vec2 vGround;")
      .replace("#include <begin_vertex>", "#include <begin_vertex>\nvGround = (modelMatrix * vec4(position, 1.0)).xy;");
    sh.fragmentShader = sh.fragmentShader
      .replace("#include <common>", "#include <common>\nvarying vec2 vGround;\nuniform sampler2D rutMap;\nuniform vec2 rutOrigin, rutSize;\nuniform float rutStrength;")
      .replace("#include <map_fragment>", `#include <map_fragment>
        vec2 rutUv = (vGround - rutOrigin) / rutSize;
        if (all(greaterThanEqual(rutUv, vec2(0.0))) && all(lessThanEqual(rutUv, vec2(1.0)))) {
          float rut = texture2D(rutMap, rutUv).r;
          diffuseColor.rgb = mix(diffuseColor.rgb, vec3(0.22, 0.17, 0.11), rutStrength * rut);
        }`);
  };
  return mat;
}

function applyRuts(m) {
  const tex = state.rutTexture;
  if (!tex) return;
  const L = state.scene.ruts, data = tex.image.data, mm = tex.userData.mm;
  for (let k = 0; k < m.i.length; k++) {
    const i = m.i[k], j = m.j[k];
    if (i < 0 || j < 0 || i >= L.nx || j >= L.ny) continue;
    const at = j * L.nx + i;
    state.ruts += (m.mm[k] >= RUT_COUNTED) - (mm[at] >= RUT_COUNTED);
    mm[at] = m.mm[k];
    data[at] = Math.max(0, Math.min(255, Math.round((255 * m.mm[k]) / RUT_FULL)));
  }
  tex.needsUpdate = true;
  state.rutMessages++;
}

function buildScene(s) {
  world.clear();
  state.scene = s;
  state.rutTexture = null;
  state.ruts = 0;
  const T = s.terrain, nGround = T.ground === undefined ? T.faces.length / 3 : T.ground;
  const ground = groundMaterial(s);
  world.add(meshOf({ vertices: T.vertices, faces: T.faces.slice(0, 3 * nGround) }, ground));
  // A mesh's walls (scene.py mesh_with_walls): its risers and curb faces, lit by their normals.
  state.walls = null;
  if (3 * nGround < T.faces.length) {
    state.walls = meshOf({ vertices: T.vertices, faces: T.faces.slice(3 * nGround) }, ground, true);
    world.add(state.walls);
  }
  const [x0, x1, y0, y1, z0, z1] = s.hull.box;
  const hull = new THREE.Group();
  // The box spans the wheel centres across; drawn between the tracks so the wheels show.
  const inner = Math.max(0.1 * (y1 - y0), (y1 - y0) - Math.max(...s.wheels.map((w) => w.width)) - 0.02);
  const box = new THREE.Mesh(new THREE.BoxGeometry(x1 - x0, inner, z1 - z0),
                             new THREE.MeshLambertMaterial({ color: 0x7d9160 }));
  box.position.set((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2);
  hull.add(box);
  world.add(hull);
  state.hull = hull;
  const wheelMat = new THREE.MeshLambertMaterial({ color: 0x303438 });
  state.wheels = s.wheels.map((w) => {
    const m = new THREE.Mesh(new THREE.CylinderGeometry(w.radius, w.radius, w.width, 24), wheelMat);
    world.add(m);
    return m;
  });
  state.belts = [];
  state.shoes = null;
  const [rx0, rx1, ry0, ry1] = s.region;
  orbit.target.set((rx0 + rx1) / 2, (ry0 + ry1) / 2, 0);
  state.size = Math.max(x1 - x0, 0.5);
  $("replay").style.display = s.mode === "view" ? "flex" : "none";
  $("controls").style.bottom = s.mode === "view" ? "52px" : "8px";   // above the timeline
  $("controls").querySelector("#pad").style.display = s.mode === "view" ? "none" : "grid";
  $("scene").style.display = s.mode === "view" ? "none" : "";
  if (s.mode === "view") { $("timeline").max = s.duration; }
  const pick = $("scene");
  pick.innerHTML = "";
  for (const n of s.scenes || []) pick.add(new Option(n, n, false, n === s.scenario));
}

// -- frames -----------------------------------------------------------------------------------
const qHull = new THREE.Quaternion();
function ribbon(n) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(new Float32Array(n * 6), 3));
  const idx = [];
  for (let i = 0; i < n; i++) {
    const a = 2 * i, b = 2 * ((i + 1) % n);
    idx.push(a, b, a + 1, b, b + 1, a + 1);
  }
  g.setIndex(idx);
  const m = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color: 0x1a1a1a, side: THREE.DoubleSide }));
  m.frustumCulled = false;
  world.add(m);
  return m;
}

// The massless belt's outline per side: the convex hull (Andrew's monotone chain) of the side's
// wheel circles in the hull's x-z plane, at the side's mean y (the GIF's rule, analysis/animate.py).
const CIRCLE = 20, inv = new THREE.Quaternion(), pw = new THREE.Vector3();
function belts(f) {
  inv.copy(qHull).invert();
  const h = f.hull, out = [];
  for (const side of ["left", "right"]) {
    const pts = [];
    let ySum = 0, n = 0;
    state.scene.wheels.forEach((w, k) => {
      if (w.side !== side) return;
      pw.set(f.wheels[3 * k] - h[0], f.wheels[3 * k + 1] - h[1], f.wheels[3 * k + 2] - h[2]).applyQuaternion(inv);
      ySum += pw.y; n++;
      for (let c = 0; c < CIRCLE; c++) {
        const a = (2 * Math.PI * c) / CIRCLE;
        pts.push([pw.x + w.radius * Math.cos(a), pw.z + w.radius * Math.sin(a)]);
      }
    });
    if (!n) continue;
    pts.sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    const half = (seq) => {
      const r = [];
      for (const p of seq) {
        while (r.length >= 2 && cross(r[r.length - 2], r[r.length - 1], p) <= 0) r.pop();
        r.push(p);
      }
      r.pop();
      return r;
    };
    const ring = half(pts).concat(half(pts.slice().reverse()));
    const y = ySum / n, flat = [];
    for (const [x, z] of ring) {
      pw.set(x, y, z).applyQuaternion(qHull);
      flat.push(pw.x + h[0], pw.y + h[1], pw.z + h[2]);
    }
    out.push(flat);
  }
  return out;
}

function applyFrame(f) {
  state.frame = f;
  const h = f.hull;
  qHull.set(h[4], h[5], h[6], h[3]);
  state.hull.position.set(h[0], h[1], h[2]);
  state.hull.quaternion.copy(qHull);
  for (let k = 0; k < state.wheels.length; k++) {
    state.wheels[k].position.set(f.wheels[3 * k], f.wheels[3 * k + 1], f.wheels[3 * k + 2]);
    state.wheels[k].quaternion.copy(qHull);
  }
  const lateral = new THREE.Vector3(0, 1, 0).applyQuaternion(qHull);
  if (!f.shoes) belts(f).forEach((pts, s) => {
    const n = pts.length / 3;
    if (!state.belts[s] || state.belts[s].userData.n !== n) {
      if (state.belts[s]) world.remove(state.belts[s]);
      state.belts[s] = ribbon(n);
      state.belts[s].userData.n = n;
    }
    const half = 0.5 * state.scene.wheels[0].width;
    const p = state.belts[s].geometry.attributes.position;
    for (let i = 0; i < n; i++) {
      const x = pts[3 * i], y = pts[3 * i + 1], z = pts[3 * i + 2];
      p.setXYZ(2 * i, x + half * lateral.x, y + half * lateral.y, z + half * lateral.z);
      p.setXYZ(2 * i + 1, x - half * lateral.x, y - half * lateral.y, z - half * lateral.z);
    }
    p.needsUpdate = true;
    state.belts[s].geometry.computeVertexNormals();
  });
  if (f.shoes) {
    const n = f.shoes.length / 7;
    if (!state.shoes) {
      const w = state.scene.wheels[0].width;
      state.shoes = new THREE.InstancedMesh(new THREE.BoxGeometry(0.8 * state.size / 25, w, 0.02),
                                            new THREE.MeshLambertMaterial({ color: 0x202020 }), n);
      state.shoes.frustumCulled = false;
      world.add(state.shoes);
    }
    const m = new THREE.Matrix4(), q = new THREE.Quaternion(), one = new THREE.Vector3(1, 1, 1);
    for (let i = 0; i < n; i++) {
      const s = f.shoes.slice(7 * i, 7 * i + 7);
      q.set(s[4], s[5], s[6], s[3]);
      state.shoes.setMatrixAt(i, m.compose(new THREE.Vector3(s[0], s[1], s[2]), q, one));
    }
    state.shoes.instanceMatrix.needsUpdate = true;
  }
  hud(f);
}

const deg = (r) => (r * 180 / Math.PI).toFixed(1);
function hud(f) {
  const d = f.hud, fmt = (v, n = 2) => (v === undefined || v === null ? "–" : Number(v).toFixed(n));
  const lines = [
    `${state.scene.title}  ${state.scene.mode === "view" ? "replay" : "drive"}${d.paused ? "  PAUSED" : ""}`,
    `t        ${fmt(f.t, 2)} s`,
    `speed    ${fmt(d["chassis.speed"])} m/s`,
    `pitch    ${d["chassis.pitch"] === undefined ? "–" : deg(d["chassis.pitch"])}°  roll ${d["chassis.roll"] === undefined ? "–" : deg(d["chassis.roll"])}°`,
    `slip     L ${fmt(d["left.slip"])}  R ${fmt(d["right.slip"])}`,
  ];
  if (d["left.tension"] !== undefined) lines.push(`tension  L ${fmt(d["left.tension"], 0)}  R ${fmt(d["right.tension"], 0)} N`);
  if (state.scene.mode === "view") lines.push(`speed    ×${d.speed}`);
  else lines.push(`RTF      ${fmt(d.rtf, 3)}  overruns ${d.overruns}`,
                  `input    throttle ${fmt(d.throttle)}  steer ${fmt(d.steer)}${d.brake ? "  BRAKE" : ""}`);
  lines.push(`page     ${state.fps.toFixed(0)} fps  camera ${camera}`);
  $("hud").textContent = lines.join("\n");
  if (state.scene.mode === "view" && document.activeElement !== $("timeline")) $("timeline").value = f.t;
  $("play").textContent = d.paused ? "play" : "pause";
  $("pause").textContent = d.paused ? "resume (P)" : "pause (P)";
}

// -- cameras ----------------------------------------------------------------------------------
const v = new THREE.Vector3(), tgt = new THREE.Vector3(), lastCentre = new THREE.Vector3();
function placeCameras() {
  if (!state.hull || !state.frame) return;
  const [x0, x1, , , z0, z1] = state.scene.hull.box, L = x1 - x0;
  const up = new THREE.Vector3(0, 0, 1).applyQuaternion(qHull);
  // Onboard: fixed to the hull at its front top, looking forward and a little down.
  cams.onboard.position.copy(state.hull.localToWorld(v.set(x1 + 0.02 * L, 0, z1 + 0.05 * (z1 - z0))));
  cams.onboard.up.copy(up);
  cams.onboard.lookAt(state.hull.localToWorld(tgt.set(x1 + 4 * L, 0, z1 - 0.6 * L)));
  // Chase: behind and above the hull, level with the world.
  const centre = state.hull.localToWorld(new THREE.Vector3((x0 + x1) / 2, 0, (z0 + z1) / 2));
  const back = state.hull.localToWorld(v.set(x0 - 2.2 * L, 0, z1 + 1.1 * L));
  back.z = Math.max(back.z, centre.z + 0.8 * L);
  cams.chase.position.lerp(back, cams.chase.userData.placed ? 0.2 : 1.0);
  cams.chase.userData.placed = true;
  cams.chase.lookAt(centre);
  // Orbit: the operator turns it; it follows the hull (unless set still by __look).
  if (state.frozen) {
    // stays where __look put it
  } else if (lastCentre.lengthSq() > 0) {
    const d = centre.clone().sub(lastCentre);
    cams.orbit.position.add(d);
    orbit.target.add(d);
  } else {
    orbit.target.copy(centre);
    cams.orbit.position.copy(centre).add(v.set(-2.5 * L, -3 * L, 1.5 * L));
  }
  lastCentre.copy(centre);
  orbit.update();
}

function setCamera(name) {
  camera = name;
  state.frozen = false;
  orbit.enabled = name === "orbit";
  for (const b of document.querySelectorAll("[data-cam]")) b.classList.toggle("on", b.dataset.cam === name);
  $("pipframe").style.display = name === "onboard" ? "none" : "block";
}

// -- rendering --------------------------------------------------------------------------------
let tFps = performance.now(), nFps = 0;
function render(now) {
  requestAnimationFrame(render);
  pollGamepad();
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) renderer.setSize(w, h, false);
  placeCameras();
  const main = cams[camera];
  main.aspect = w / h;
  main.updateProjectionMatrix();
  renderer.setScissorTest(false);
  renderer.setViewport(0, 0, w, h);
  renderer.render(scene3, main);
  if (camera !== "onboard") {        // picture-in-picture: the onboard view, top right
    const pw = Math.round(0.26 * w), ph = Math.round(pw * 3 / 4);
    const px = w - pw - 10, py = h - ph - 10;
    cams.onboard.aspect = pw / ph;
    cams.onboard.updateProjectionMatrix();
    renderer.setScissorTest(true);
    renderer.setScissor(px, py, pw, ph);
    renderer.setViewport(px, py, pw, ph);
    renderer.render(scene3, cams.onboard);
  }
  state.frames++;
  nFps++;
  if (now - tFps > 1000) { state.fps = (1000 * nFps) / (now - tFps); tFps = now; nFps = 0; }
}

// -- connection ---------------------------------------------------------------------------------
let ws;
function send(msg) { if (ws && ws.readyState === 1) ws.send(JSON.stringify(msg)); }
function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onmessage = (ev) => {
    state.bytes += ev.data.length;
    state.messages++;
    const m = JSON.parse(ev.data);
    if (m.type === "scene") buildScene(m);
    else if (m.type === "frame" && state.scene) {
      state.frameMessages++; state.frameBytes += ev.data.length;
      applyFrame(m);
    }
    else if (m.type === "ruts" && state.scene) { state.rutBytes += ev.data.length; applyRuts(m); }
    else if (m.type === "error") { $("msg").textContent = m.message; $("msg").style.display = "block";
                                   setTimeout(() => ($("msg").style.display = "none"), 4000); }
  };
  ws.onclose = () => { $("hud").textContent = "disconnected"; };
}

// -- controls: keyboard, on-screen pad, gamepad -----------------------------------------------------
const held = new Set();
const KEYS = { ArrowUp: "fwd", KeyW: "fwd", ArrowDown: "back", KeyS: "back", ArrowLeft: "left", KeyA: "left",
               ArrowRight: "right", KeyD: "right", Space: "brake" };
let pad = { throttle: 0, steer: 0 }, sent = "";
function pushInput() {
  const throttle = Math.max(-1, Math.min(1, (held.has("fwd") ? 1 : 0) - (held.has("back") ? 1 : 0) + pad.throttle));
  const steer = Math.max(-1, Math.min(1, (held.has("left") ? 1 : 0) - (held.has("right") ? 1 : 0) + pad.steer));
  const msg = { type: "input", throttle, steer, brake: held.has("brake") };
  const text = JSON.stringify(msg);
  if (text !== sent && state.scene && state.scene.mode === "drive") { sent = text; send(msg); }
}
addEventListener("keydown", (e) => {
  if (KEYS[e.code]) { held.add(KEYS[e.code]); pushInput(); e.preventDefault(); return; }
  if (e.repeat) return;
  if (e.code === "KeyC") setCamera({ chase: "onboard", onboard: "orbit", orbit: "chase" }[camera]);
  else if (e.code === "Digit1") setCamera("onboard");
  else if (e.code === "Digit2") setCamera("chase");
  else if (e.code === "Digit3") setCamera("orbit");
  else if (e.code === "KeyP") togglePause();
  else if (e.code === "KeyR") send({ type: "reset" });
});
addEventListener("keyup", (e) => { if (KEYS[e.code]) { held.delete(KEYS[e.code]); pushInput(); } });
addEventListener("blur", () => { held.clear(); pushInput(); });
for (const b of document.querySelectorAll("#pad button")) {
  const k = b.dataset.key;
  b.addEventListener("pointerdown", () => { held.add(k); pushInput(); });
  for (const ev of ["pointerup", "pointerleave"]) b.addEventListener(ev, () => { held.delete(k); pushInput(); });
}
function pollGamepad() {
  const gp = navigator.getGamepads ? [...navigator.getGamepads()].find((g) => g) : null;
  if (!gp) return;
  const dead = (a) => (Math.abs(a) < 0.08 ? 0 : a);
  pad = { throttle: -dead(gp.axes[1] || 0), steer: -dead(gp.axes[0] || 0) };
  if (gp.buttons[0] && gp.buttons[0].pressed) held.add("brake"); else if (gp.buttons[0]) held.delete("brake");
  pushInput();
}
function togglePause() {
  const paused = state.frame && state.frame.hud.paused;
  send({ type: paused ? "resume" : "pause" });
}
for (const b of document.querySelectorAll("[data-cam]")) b.addEventListener("click", () => setCamera(b.dataset.cam));
$("pause").addEventListener("click", togglePause);
$("play").addEventListener("click", togglePause);
$("reset").addEventListener("click", () => send({ type: "reset" }));
$("scene").addEventListener("change", (e) => send({ type: "scene", name: e.target.value }));
$("timeline").addEventListener("input", (e) => send({ type: "seek", time: Number(e.target.value) }));
$("speed").addEventListener("change", (e) => send({ type: "speed", value: Number(e.target.value) }));
window.__setCamera = setCamera;
// Tests: the rut shading's strength (0 draws the ground as if untouched), a world point's pixel.
window.__rutShade = (k) => { rutStrength.value = k; };
window.__project = (p) => {
  const q = new THREE.Vector3(...p).project(cams[camera]);
  return [((q.x + 1) / 2) * canvas.clientWidth, ((1 - q.y) / 2) * canvas.clientHeight];
};
// Tests and screenshots: the orbit camera at a world position, looking at a point.
window.__look = (pos, target) => {
  setCamera("orbit");
  state.frozen = true;
  cams.orbit.position.set(...pos);
  orbit.target.set(...target);
  orbit.update();
};

setCamera("chase");
connect();
requestAnimationFrame(render);
