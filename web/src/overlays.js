// The layers drawn over the surface: cones (spheres coloured by valence), the skeleton (red
// separatrices, as in Chen et al. 2017), the quad mesh (dark edges) and the cross field.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { vertexNormals } from './surface.js';

/// Colour of a cone of valence k (the regular valences 2 and 4 are grey, they never occur).
export const VALENCE_COLOURS = { 1: '#7b3294', 2: '#888888', 3: '#1f78b4', 4: '#888888', 5: '#e31a1c',
                                 6: '#ff7f00', 7: '#8c510a', 8: '#01665e' };
/// Colour of a valence with no entry in VALENCE_COLOURS.
export const OTHER_VALENCE_COLOUR = '#000000';

/// The colour of a cone of valence k.
export function valenceColour(k) {
  return VALENCE_COLOURS[k] || OTHER_VALENCE_COLOUR;
}

/// One small sphere per cone, radius a fraction of the bounding-box diagonal.
export function coneLayer(cones, diagonal) {
  const group = new THREE.Group();
  const sphere = new THREE.SphereGeometry(0.012 * diagonal, 16, 12);
  const materials = new Map();
  for (const cone of cones) {
    if (!materials.has(cone.valence))
      materials.set(cone.valence, new THREE.MeshStandardMaterial({ color: valenceColour(cone.valence), roughness: 0.5 }));
    const dot = new THREE.Mesh(sphere, materials.get(cone.valence));
    dot.position.fromArray(cone.position);
    group.add(dot);
  }
  return group;
}

/// The separatrices as fat red line segments (width in pixels; call setResolution on resize).
export function skeletonLayer(polylines, widthPixels) {
  const segments = [];
  for (const line of polylines)
    for (let i = 0; i + 5 < line.length; i += 3) segments.push(...line.slice(i, i + 6));
  const geometry = new LineSegmentsGeometry().setPositions(segments);
  const material = new LineMaterial({ color: '#d7191c', linewidth: widthPixels });
  const lines = new LineSegments2(geometry, material);
  lines.setResolution = (width, height) => material.resolution.set(width, height);
  return lines;
}

/// The quad mesh's edges, each once, pushed off the surface along the quad normals by
/// `offset` + `chordFraction`·(longest edge at the vertex): a straight edge between two points of
/// a curved surface cuts under it by about L²/8R, so longer edges need a larger lift to stay visible.
export function quadLayer(quads, offset, chordFraction) {
  const { vertices, faces } = quads;
  const n = vertices.length / 3;
  const triangles = [], edges = [], longest = new Float32Array(n);
  const seen = new Set();
  for (let q = 0; q < faces.length; q += 4) {
    triangles.push(faces[q], faces[q + 1], faces[q + 2], faces[q], faces[q + 2], faces[q + 3]);
    for (let k = 0; k < 4; ++k) {
      const a = faces[q + k], b = faces[q + (k + 1) % 4];
      const key = Math.min(a, b) * n + Math.max(a, b);
      if (seen.has(key)) continue;
      seen.add(key);
      edges.push(a, b);
      const length = Math.hypot(vertices[3 * a] - vertices[3 * b], vertices[3 * a + 1] - vertices[3 * b + 1],
                                vertices[3 * a + 2] - vertices[3 * b + 2]);
      longest[a] = Math.max(longest[a], length);
      longest[b] = Math.max(longest[b], length);
    }
  }
  const normals = vertexNormals(vertices, triangles);
  const positions = new Float32Array(3 * edges.length);
  edges.forEach((v, i) => {
    const lift = offset + chordFraction * longest[v];
    for (let k = 0; k < 3; ++k) positions[3 * i + k] = vertices[3 * v + k] + lift * normals[3 * v + k];
  });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: '#202020' }));
}

/// Crosses of the cross field the seamless map induces: the face's direction and its quarter
/// turn about the face normal, at about `count` faces spread evenly over the surface (the first
/// face whose centroid falls in each cell of a grid of spacing h = sqrt(area / count)), arms h/3.
export function crossFieldLayer(surface, directions, count) {
  const { vertices, faces } = surface;
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3(), w = new THREE.Vector3();
  const centres = [], normals = [];
  let area = 0;
  for (let f = 0; f < faces.length / 3; ++f) {
    a.fromArray(vertices, 3 * faces[3 * f]);
    b.fromArray(vertices, 3 * faces[3 * f + 1]);
    c.fromArray(vertices, 3 * faces[3 * f + 2]);
    centres.push(a.clone().add(b).add(c).divideScalar(3));
    const normal = b.clone().sub(a).cross(w.subVectors(c, a));
    area += normal.length() / 2;
    normals.push(normal.normalize());
  }
  const h = Math.sqrt(area / count), arm = h / 3;
  const taken = new Set(), positions = [], u = new THREE.Vector3();
  for (let f = 0; f < centres.length; ++f) {
    u.fromArray(directions, 3 * f);
    if (u.lengthSq() === 0) continue;   // a degenerate chart has no direction
    const cell = centres[f].toArray().map((x) => Math.floor(x / h)).join(',');
    if (taken.has(cell)) continue;
    taken.add(cell);
    w.crossVectors(normals[f], u).multiplyScalar(arm);
    u.multiplyScalar(arm);
    const m = centres[f];
    positions.push(m.x - u.x, m.y - u.y, m.z - u.z, m.x + u.x, m.y + u.y, m.z + u.z,
                   m.x - w.x, m.y - w.y, m.z - w.z, m.x + w.x, m.y + w.y, m.z + w.z);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: '#1a9641' }));
}
