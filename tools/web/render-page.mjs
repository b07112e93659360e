// Runs inside headless Chromium (served by render.mjs). Loads one glTF/GLB at a time with three's
// GLTFLoader + DRACOLoader + MeshoptDecoder (EXT_meshopt_compression), renders it from fixed views and hands back a PNG and the raw pixels of
// each view. The camera is framed once, on the reference file, and reused unchanged for the others
// so that a test file that moved, shrank or lost parts shows up as differing pixels.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

// Unit directions from the target to the camera: front (glTF faces +Z), back three-quarter, then
// more sides for callers that ask for more views.
const VIEW_DIRECTIONS = [
  [0, 0.25, 1],
  [-0.8, 0.5, -1],
  [1, 0.2, 0],
  [-1, 0.2, 0],
  [0, 1, 0.001],
  [0.6, -0.6, 0.6],
];
const FOV_DEG = 40;

let renderer = null;
let loader = null;

function setup(size) {
  if (renderer) return;
  const canvas = document.createElement('canvas');
  canvas.width = size;
  canvas.height = size;
  document.body.appendChild(canvas);
  // alpha: a cleared pixel keeps alpha 0 and anything drawn raises it, which tells background
  // from geometry exactly, even where the model itself is black.
  renderer = new THREE.WebGLRenderer({
    canvas, antialias: false, alpha: true, preserveDrawingBuffer: true, powerPreference: 'low-power',
  });
  renderer.setPixelRatio(1);
  renderer.setSize(size, size, false);
  renderer.setClearColor(0x000000, 0);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  const draco = new DRACOLoader();
  draco.setDecoderPath('/three/examples/jsm/libs/draco/');
  loader = new GLTFLoader();
  loader.setDRACOLoader(draco);
  loader.setMeshoptDecoder(MeshoptDecoder);
}

function stats(root) {
  let meshes = 0;
  let textured = 0;
  let triangles = 0;
  root.traverse((o) => {
    if (!o.isMesh) return;
    meshes += 1;
    const mats = Array.isArray(o.material) ? o.material : [o.material];
    if (mats.some((m) => m && m.map && m.map.image)) textured += 1;
    const g = o.geometry;
    const n = g.index ? g.index.count : g.attributes.position ? g.attributes.position.count : 0;
    triangles += Math.floor(n / 3);
  });
  return { meshes, textured_meshes: textured, triangles };
}

function frameFor(box, views) {
  const center = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-6);
  // Distance at which the bounding sphere fits the vertical field of view, with a margin.
  const distance = (radius / Math.sin(THREE.MathUtils.degToRad(FOV_DEG / 2))) * 1.1;
  const cams = [];
  for (let k = 0; k < views; k++) {
    const d = new THREE.Vector3(...VIEW_DIRECTIONS[k]).normalize();
    const pos = center.clone().addScaledVector(d, distance);
    cams.push({ position: pos.toArray(), target: center.toArray() });
  }
  return { cams, near: Math.max(distance - radius * 2, distance * 0.01), far: distance + radius * 2 };
}

function toBase64(bytes) {
  let s = '';
  const chunk = 0x8000;
  for (let i = 0; i < bytes.length; i += chunk) {
    s += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
  }
  return btoa(s);
}

function dispose(root) {
  root.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    const mats = o.material ? (Array.isArray(o.material) ? o.material : [o.material]) : [];
    for (const m of mats) {
      for (const v of Object.values(m)) if (v && v.isTexture) v.dispose();
      m.dispose();
    }
  });
}

// url: where the page server serves the file. frame: the reference's framing, or null to frame
// on this file. time: null, or seconds into the first animation to pose the model at. Resolves to
// stats, world bounding box, the framing used, the animation's track count and per-view images.
window.renderModel = async function renderModel(url, frame, size, views, time) {
  setup(size);
  const gltf = await loader.loadAsync(url);
  const root = gltf.scene || (gltf.scenes && gltf.scenes[0]);
  if (!root) throw new Error(`${url}: no scene`);
  const scene = new THREE.Scene();
  scene.add(root);
  let tracks = 0;
  if (time !== null && time !== undefined && gltf.animations.length) {
    // A skin's joints need not be in any scene (BrainStem's are not): such parentless nodes join
    // the scene (identity, so their worlds stay), where the mixer finds them and the scene's matrix
    // update reaches them.
    const nodes = gltf.parser.json.nodes || [];
    for (let i = 0; i < nodes.length; i++) {
      const node = await gltf.parser.getDependency('node', i);
      if (node && !node.parent) scene.add(node);
    }
    const mixer = new THREE.AnimationMixer(scene);
    // Played once and held at its end, so the clip's last time shows its last pose, not its first.
    const action = mixer.clipAction(gltf.animations[0]);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    mixer.setTime(time);
    tracks = gltf.animations[0].tracks.length;
  }
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(root, true);
  const info = stats(root);
  if (!frame) {
    if (box.isEmpty()) throw new Error(`${url}: reference has no geometry to frame the camera on`);
    frame = frameFor(box, views);
  }

  const camera = new THREE.PerspectiveCamera(FOV_DEG, 1, frame.near, frame.far);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.2));
  // The key light rides with the camera (up-left of it) so every view is lit the same way.
  const key = new THREE.DirectionalLight(0xffffff, 2.0);
  key.position.set(-0.5, 1, 1);
  key.target.position.set(0, 0, -1);
  camera.add(key);
  camera.add(key.target);

  const gl = renderer.getContext();
  const out2d = document.createElement('canvas');
  out2d.width = size;
  out2d.height = size;
  const ctx = out2d.getContext('2d');
  const images = [];
  for (const cam of frame.cams) {
    camera.position.fromArray(cam.position);
    camera.up.set(0, 1, 0);
    camera.lookAt(new THREE.Vector3().fromArray(cam.target));
    camera.updateMatrixWorld(true);
    renderer.render(scene, camera);
    const pixels = new Uint8Array(size * size * 4);
    gl.readPixels(0, 0, size, size, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    // The PNG shows the model on opaque black; the alpha channel stays in the pixel readback.
    ctx.fillStyle = '#000';
    ctx.fillRect(0, 0, size, size);
    ctx.drawImage(renderer.domElement, 0, 0);
    const png = out2d.toDataURL('image/png').replace(/^data:image\/png;base64,/, '');
    images.push({ png, pixels: toBase64(pixels) });
  }

  scene.remove(root);
  dispose(root);
  renderer.renderLists.dispose();
  return {
    ...info,
    animation_tracks: tracks,
    bbox: box.isEmpty() ? null : { min: box.min.toArray(), max: box.max.toArray() },
    frame,
    images,
  };
};

window.renderPageReady = true;
