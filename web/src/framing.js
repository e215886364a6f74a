// Camera placement that frames a bounding box.
import * as THREE from 'three';

/// Points `camera` at the centre of box {min, max} from the nearest distance at which all eight
/// corners are inside the view (10% margin); a flat box (planar domain) is seen from +z, a solid
/// one from an oblique direction. Returns the box's diagonal.
export function frameBox(camera, controls, box) {
  const min = new THREE.Vector3().fromArray(box.min), max = new THREE.Vector3().fromArray(box.max);
  const centre = min.clone().add(max).multiplyScalar(0.5);
  const diagonal = Math.max(max.distanceTo(min), 1e-12);
  const flat = max.z - min.z <= 1e-6 * diagonal;
  const back = flat ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(0.6, 0.45, 1).normalize();
  const right = new THREE.Vector3(0, 1, 0).cross(back).normalize();
  const up = back.clone().cross(right);
  const tanY = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)), tanX = tanY * camera.aspect;
  let distance = 0;
  const corner = new THREE.Vector3();
  for (let i = 0; i < 8; ++i) {
    corner.set(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z).sub(centre);
    const toward = corner.dot(back);
    distance = Math.max(distance, toward + Math.abs(corner.dot(right)) / tanX, toward + Math.abs(corner.dot(up)) / tanY);
  }
  distance *= 1.1;
  camera.position.copy(centre).addScaledVector(back, distance);
  camera.up.set(0, 1, 0);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
  return diagonal;
}
