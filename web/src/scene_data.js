// Reads the scene that html_view (src/render/html_view.cpp) embeds in the page as JSON.

/// The parsed scene object of <script id="scene" type="application/json">; throws when absent.
export function readSceneData(document) {
  const element = document.getElementById('scene');
  if (!element) throw new Error('ricciquad viewer: the page has no JSON element with id "scene"');
  return JSON.parse(element.textContent);
}

/// The axis-aligned bounding box {min, max} of a flat xyz array.
export function boundingBox(positions) {
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i += 3)
    for (let k = 0; k < 3; ++k) {
      min[k] = Math.min(min[k], positions[i + k]);
      max[k] = Math.max(max[k], positions[i + k]);
    }
  return { min, max };
}
