// The surface layer: the triangle mesh with smooth normals and the checkerboard of its
// seamless map (the paper's quartic differential "visualized by checker board", Chen et al. 2017).
import * as THREE from 'three';

const CHECKER_LIGHT = '#f0f0f0', CHECKER_DARK = '#6f8fc4', PLAIN = '#c8c8c8';

/// Area-weighted vertex normals of a flat positions / faces pair (angle-free, as in most viewers).
export function vertexNormals(positions, faces) {
  const normals = new Float32Array(positions.length);
  const a = new THREE.Vector3(), b = new THREE.Vector3(), c = new THREE.Vector3();
  for (let f = 0; f < faces.length; f += 3) {
    a.fromArray(positions, 3 * faces[f]);
    b.fromArray(positions, 3 * faces[f + 1]).sub(a);
    c.fromArray(positions, 3 * faces[f + 2]).sub(a);
    b.cross(c);   // twice the face area times its unit normal
    for (let k = 0; k < 3; ++k) {
      const v = 3 * faces[f + k];
      normals[v] += b.x; normals[v + 1] += b.y; normals[v + 2] += b.z;
    }
  }
  for (let v = 0; v < normals.length; v += 3) {
    const n = Math.hypot(normals[v], normals[v + 1], normals[v + 2]) || 1;
    normals[v] /= n; normals[v + 1] /= n; normals[v + 2] /= n;
  }
  return normals;
}

/// A repeating 2×2 checker texture: one repeat is two squares wide.
function checkerTexture(document) {
  const size = 64, canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const context = canvas.getContext('2d');
  context.fillStyle = CHECKER_LIGHT;
  context.fillRect(0, 0, size, size);
  context.fillStyle = CHECKER_DARK;
  context.fillRect(0, 0, size / 2, size / 2);
  context.fillRect(size / 2, size / 2, size / 2, size / 2);
  const texture = new THREE.CanvasTexture(canvas);
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.magFilter = THREE.NearestFilter;
  texture.colorSpace = THREE.SRGBColorSpace;
  return texture;
}

/// Non-indexed geometry, one vertex per corner, so the per-corner uv of a cut map is kept;
/// uv is scaled by 1/(2·checker_size) so one checker square is checker_size wide.
function cornerGeometry(surface, checkerSize) {
  const { vertices, faces, uv } = surface;
  const normals = vertexNormals(vertices, faces);
  const corners = faces.length;
  const position = new Float32Array(3 * corners), normal = new Float32Array(3 * corners);
  for (let c = 0; c < corners; ++c)
    for (let k = 0; k < 3; ++k) {
      position[3 * c + k] = vertices[3 * faces[c] + k];
      normal[3 * c + k] = normals[3 * faces[c] + k];
    }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(position, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
  if (uv) {
    const scale = 1 / (2 * checkerSize), texcoord = new Float32Array(2 * corners);
    for (let i = 0; i < texcoord.length; ++i) texcoord[i] = uv[i] * scale;
    geometry.setAttribute('uv', new THREE.BufferAttribute(texcoord, 2));
  }
  return geometry;
}

/// The surface mesh and a switch between its checkerboard and plain material.
export function surfaceLayer(document, scene) {
  const geometry = cornerGeometry(scene.surface, scene.checker_size);
  const options = { side: THREE.DoubleSide, roughness: 0.85, metalness: 0,
                    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 };
  const plain = new THREE.MeshStandardMaterial({ ...options, color: PLAIN });
  const checker = scene.surface.uv
    ? new THREE.MeshStandardMaterial({ ...options, map: checkerTexture(document) })
    : null;
  const mesh = new THREE.Mesh(geometry, checker || plain);
  const showCheckerboard = (on) => { mesh.material = on && checker ? checker : plain; };
  return { mesh, showCheckerboard };
}
