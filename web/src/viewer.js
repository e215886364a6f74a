// The 3D view of a ricciquad result (docs/design.md §11): reads the scene JSON embedded in the page and draws
// the surface with its checkerboard, the cones, the skeleton, the quad mesh and the cross field,
// with orbit controls and a checkbox per layer. Sets window.viewerReady after the first frame and
// counts frames in window.viewerFrames (the browser tests wait on both).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { frameBox } from './framing.js';
import { coneLayer, crossFieldLayer, quadLayer, skeletonLayer } from './overlays.js';
import { addConeLegend, buildPanel } from './panel.js';
import { boundingBox, readSceneData } from './scene_data.js';
import { surfaceLayer } from './surface.js';

const BACKGROUND = '#ffffff';

/// The toggleable layers of `data` that exist, each {name, label, visible, show}.
function buildLayers(data, world, surface, diagonal) {
  const visible = data.layers || {};
  const layers = [];
  const addObject = (name, label, object) => {
    object.visible = visible[name] !== false;
    world.add(object);
    layers.push({ name, label, visible: object.visible, show: (on) => { object.visible = on; }, object });
  };
  if (data.surface.uv) {
    const on = visible.checkerboard !== false;
    surface.showCheckerboard(on);
    layers.push({ name: 'checkerboard', label: 'checkerboard', visible: on, show: surface.showCheckerboard });
  }
  if (data.cross_field) addObject('cross_field', 'cross field', crossFieldLayer(data.surface, data.cross_field, 1500));
  if (data.cones && data.cones.length) addObject('cones', 'cones', coneLayer(data.cones, diagonal));
  if (data.skeleton && data.skeleton.length) addObject('skeleton', 'skeleton', skeletonLayer(data.skeleton, 2.5));
  if (data.quads) addObject('quads', 'quad mesh', quadLayer(data.quads, 1e-3 * diagonal, 0.05));
  return layers;
}

/// Builds the renderer, scene, controls and panel, and draws on demand.
function main() {
  const data = readSceneData(document);
  const renderer = new THREE.WebGLRenderer({ antialias: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.setClearColor(BACKGROUND);
  document.body.append(renderer.domElement);

  const world = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(35, window.innerWidth / window.innerHeight, 0.01, 100);
  const light = new THREE.DirectionalLight('#ffffff', 2.2);
  light.position.set(0.3, 0.5, 1);
  camera.add(light);
  world.add(camera, new THREE.HemisphereLight('#ffffff', '#777777', 1.2));

  const surface = surfaceLayer(document, data);
  world.add(surface.mesh);
  const box = boundingBox(data.surface.vertices);
  const controls = new OrbitControls(camera, renderer.domElement);
  const diagonal = frameBox(camera, controls, box);
  const layers = buildLayers(data, world, surface, diagonal);

  window.viewerFrames = 0;
  let pending = false;
  const draw = () => {
    pending = false;
    renderer.render(world, camera);
    window.viewerFrames += 1;
    window.viewerReady = true;
  };
  const redraw = () => {
    if (!pending) requestAnimationFrame(draw);
    pending = true;
  };
  const resize = () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
    for (const layer of layers) if (layer.object && layer.object.setResolution) layer.object.setResolution(window.innerWidth, window.innerHeight);
    redraw();
  };
  const panel = document.getElementById('panel');
  buildPanel(document, panel, layers, redraw);
  if (data.cones) addConeLegend(document, panel, data.cones);
  controls.addEventListener('change', redraw);
  window.addEventListener('resize', resize);
  resize();
}

try {
  main();
} catch (error) {
  const message = document.createElement('pre');
  message.className = 'viewer-error';
  message.textContent = 'The 3D view could not be drawn: ' + error.message;
  document.body.append(message);
  console.error(error);
}
