// Runs inside headless Chromium (served by render_agreement.test.mjs): draws a glTF asset with
// three.js from the cameras jodtune's renderer used, with the lights render/renderer.h documents,
// and hands back each view's raw RGBA pixels (rows from the top). White background with alpha 0:
// drawn pixels have alpha > 0 (opaque ones 255, blended ones their alpha), so coverage is read off
// the same image as the colours.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

let renderer = null;

function setup(width, height) {
  if (!renderer) {
    const canvas = document.createElement('canvas');
    document.body.appendChild(canvas);
    // premultipliedAlpha false: three.js would otherwise premultiply the clear colour to black, and
    // blended surfaces would be composited over black instead of the white background.
    renderer = new THREE.WebGLRenderer({
      canvas, antialias: false, alpha: true, premultipliedAlpha: false, preserveDrawingBuffer: true,
    });
    renderer.setPixelRatio(1);
    renderer.outputColorSpace = THREE.SRGBColorSpace;
    renderer.toneMapping = THREE.NoToneMapping;
    renderer.setClearColor(0xffffff, 0);
  }
  renderer.setSize(width, height, false);
}

function toBase64(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  return btoa(s);
}

// views: [{width, height, camera: {eye, forward, up, tan_half_x, tan_half_y}}] from `jodtune render --json`.
window.renderViews = async function renderViews(url, views) {
  // Tuned files are Draco- or meshopt-compressed: the decoders three.js ships, as a viewer sets them up.
  const loader = new GLTFLoader();
  const draco = new DRACOLoader();
  draco.setDecoderPath('/three/examples/jsm/libs/draco/');
  loader.setDRACOLoader(draco);
  loader.setMeshoptDecoder(MeshoptDecoder);
  const gltf = await loader.loadAsync(url);
  const scene = new THREE.Scene();
  scene.add(gltf.scene);
  scene.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(gltf.scene, true);
  const center = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 1e-6);

  // render/renderer.h: DirectionalLight(0xffffff, 2) at (1, 2, 3) in camera space aimed at the
  // camera's origin; HemisphereLight(0xffffff, 0x444444, 1.5) about the camera's up.
  const camera = new THREE.PerspectiveCamera();
  const key = new THREE.DirectionalLight(0xffffff, 2);
  key.position.set(1, 2, 3);
  camera.add(key);
  camera.add(key.target);
  scene.add(camera);
  const hemisphere = new THREE.HemisphereLight(0xffffff, 0x444444, 1.5);
  scene.add(hemisphere);

  const gl = renderer ? renderer.getContext() : null;
  const out = [];
  for (const v of views) {
    setup(v.width, v.height);
    const c = v.camera;
    const eye = new THREE.Vector3(...c.eye);
    const distance = eye.distanceTo(center);
    camera.fov = THREE.MathUtils.radToDeg(2 * Math.atan(c.tan_half_y));
    camera.aspect = c.tan_half_x / c.tan_half_y;
    camera.near = Math.max(distance - 2 * radius, distance * 0.01);
    camera.far = distance + 2 * radius;
    camera.updateProjectionMatrix();
    camera.position.copy(eye);
    camera.up.set(...c.up);
    camera.lookAt(eye.clone().add(new THREE.Vector3(...c.forward)));
    hemisphere.position.set(...c.up);
    scene.updateMatrixWorld(true);
    renderer.render(scene, camera);
    const context = gl || renderer.getContext();
    const pixels = new Uint8Array(v.width * v.height * 4);
    context.readPixels(0, 0, v.width, v.height, context.RGBA, context.UNSIGNED_BYTE, pixels);
    // WebGL reads rows from the bottom.
    const flipped = new Uint8Array(pixels.length);
    const row = v.width * 4;
    for (let y = 0; y < v.height; y++) flipped.set(pixels.subarray((v.height - 1 - y) * row, (v.height - y) * row), y * row);
    out.push(toBase64(flipped));
  }
  scene.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    for (const m of o.material ? [].concat(o.material) : []) {
      for (const t of Object.values(m)) if (t && t.isTexture) t.dispose();
      m.dispose();
    }
  });
  renderer.renderLists.dispose();
  return out;
};

window.agreementPageReady = true;
