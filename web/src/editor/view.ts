// The editor's 3D view: the served surface to click on, the computed checkerboard, quads and
// skeleton (the viewer's layers of web/src), the cones being edited, framed to fit the canvas at any
// window shape (framing.js).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { frameBox } from '../framing.js';
import { coneLayer, quadLayer, skeletonLayer } from '../overlays.js';
import { boundingBox } from '../scene_data.js';
import { surfaceLayer } from '../surface.js';
import type { Scene } from './api';
import type { Cone } from './cones';

/// The switchable layers of a computed result.
export type ResultLayer = 'checkerboard' | 'quads' | 'skeleton';

export class EditorView {
  readonly renderer: THREE.WebGLRenderer;
  private readonly camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
  private readonly world = new THREE.Scene();
  private readonly controls: OrbitControls;
  private readonly input: { mesh: THREE.Mesh };
  private readonly box: { min: number[]; max: number[] };
  private readonly diagonal: number;
  private cones: THREE.Object3D | null = null;
  private result: { surface: THREE.Mesh; quads: THREE.Object3D | null; skeleton: THREE.Object3D | null } | null = null;
  private readonly shown: Record<ResultLayer, boolean> = { checkerboard: true, quads: true, skeleton: true };
  private pending = false;
  frames = 0;

  /// A view of `scene`'s surface (the served mesh) filling `container`.
  constructor(private readonly container: HTMLElement, private readonly scene: Scene) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor('#ffffff');
    container.append(this.renderer.domElement);
    const light = new THREE.DirectionalLight('#ffffff', 2.2);
    light.position.set(0.3, 0.5, 1);
    this.camera.add(light);
    this.world.add(this.camera, new THREE.HemisphereLight('#ffffff', '#777777', 1.2));
    this.input = surfaceLayer(document, { surface: scene.surface, checker_size: 1 });
    this.world.add(this.input.mesh);
    this.box = boundingBox(scene.surface.vertices);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.redraw());
    this.diagonal = this.resize();
    new ResizeObserver(() => this.resize()).observe(container);
  }

  /// Fits the canvas to its container and frames the whole model again; returns the box diagonal.
  resize(): number {
    const width = Math.max(this.container.clientWidth, 1), height = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    const diagonal = frameBox(this.camera, this.controls, this.box);
    const lines = this.result?.skeleton as (THREE.Object3D & { setResolution?: (w: number, h: number) => void }) | null;
    lines?.setResolution?.(width, height);
    this.redraw();
    return diagonal;
  }

  /// Draws the edited cones (the viewer's valence colours).
  showCones(cones: Cone[], selected: number | null): void {
    if (this.cones) this.world.remove(this.cones);
    const v = this.scene.surface.vertices;
    const at = (c: Cone) => [v[3 * c.vertex], v[3 * c.vertex + 1], v[3 * c.vertex + 2]];
    this.cones = coneLayer(cones.map((c) => ({ position: at(c), valence: c.valence, boundary: c.boundary })), this.diagonal);
    if (selected !== null) {
      const c = cones.find((k) => k.vertex === selected);
      if (c) {
        const ring = new THREE.Mesh(new THREE.SphereGeometry(0.02 * this.diagonal, 16, 12),
                                    new THREE.MeshBasicMaterial({ color: '#000000', wireframe: true }));
        ring.position.fromArray(at(c));
        this.cones.add(ring);
      }
    }
    this.world.add(this.cones);
    this.redraw();
  }

  /// Shows a computed result (its checkerboard surface, quads and skeleton), or none.
  showResult(scene: Scene | null): void {
    if (this.result) {
      for (const o of [this.result.surface, this.result.quads, this.result.skeleton]) if (o) this.world.remove(o);
      this.result = null;
    }
    if (scene) {
      const surface = surfaceLayer(document, scene).mesh;
      const quads = scene.quads ? quadLayer(scene.quads, 1e-3 * this.diagonal, 0.05) : null;
      const skeleton = scene.skeleton && scene.skeleton.length ? skeletonLayer(scene.skeleton, 2.5) : null;
      this.result = { surface, quads, skeleton };
      for (const o of [surface, quads, skeleton]) if (o) this.world.add(o);
      (skeleton as unknown as { setResolution: (w: number, h: number) => void } | null)
        ?.setResolution(this.container.clientWidth, this.container.clientHeight);
    }
    this.applyLayers();
  }

  /// Shows or hides a result layer.
  setLayer(layer: ResultLayer, on: boolean): void {
    this.shown[layer] = on;
    this.applyLayers();
  }

  private applyLayers(): void {
    this.input.mesh.visible = !this.result || !this.shown.checkerboard;
    if (this.result) {
      this.result.surface.visible = this.shown.checkerboard;
      if (this.result.quads) this.result.quads.visible = this.shown.quads;
      if (this.result.skeleton) this.result.skeleton.visible = this.shown.skeleton;
    }
    this.redraw();
  }

  /// The served vertex nearest to where the surface is under the pixel (x, y) of the canvas, or null.
  pick(x: number, y: number): number | null {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const ndc = new THREE.Vector2(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const hit = ray.intersectObject(this.input.mesh, false)[0];
    if (!hit || hit.faceIndex === undefined || hit.faceIndex === null) return null;
    const { vertices, faces } = this.scene.surface;
    let best = -1, bestDistance = Infinity;
    for (let k = 0; k < 3; ++k) {
      const v = faces[3 * hit.faceIndex + k];
      const d = hit.point.distanceTo(new THREE.Vector3(vertices[3 * v], vertices[3 * v + 1], vertices[3 * v + 2]));
      if (d < bestDistance) [best, bestDistance] = [v, d];
    }
    return best;
  }

  /// The page pixel of served vertex v (for tests and tooltips).
  pixelOf(v: number): [number, number] {
    const p = new THREE.Vector3().fromArray(this.scene.surface.vertices, 3 * v).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return [rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height];
  }

  /// Whether the pixel (x, y) is within `pixels` of the drawn cone at vertex v.
  near(v: number, x: number, y: number, pixels: number): boolean {
    const [px, py] = this.pixelOf(v);
    return Math.hypot(px - x, py - y) <= pixels;
  }

  /// Orbit controls on or off (off while a cone is dragged).
  setOrbit(on: boolean): void { this.controls.enabled = on; }

  redraw(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.renderer.render(this.world, this.camera);
      this.frames += 1;
    });
  }
}
