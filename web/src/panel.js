// The layer panel: one checkbox per layer the scene has, and the cone colour legend.
import { valenceColour } from './overlays.js';

/// Fills `panel` with a checkbox (id "layer-NAME") per entry of `layers`
/// ({name, label, visible, show(on)}); a change calls show and then `redraw`.
export function buildPanel(document, panel, layers, redraw) {
  for (const layer of layers) {
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.id = 'layer-' + layer.name;
    box.checked = layer.visible;
    box.addEventListener('change', () => { layer.show(box.checked); redraw(); });
    label.append(box, ' ' + layer.label);
    panel.append(label);
  }
}

/// Appends a legend of cone colours for the valences present in `cones`.
export function addConeLegend(document, panel, cones) {
  const valences = [...new Set(cones.map((c) => c.valence))].sort((a, b) => a - b);
  if (valences.length === 0) return;
  const legend = document.createElement('div');
  legend.className = 'legend';
  for (const k of valences) {
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = valenceColour(k);
    legend.append(swatch, 'valence ' + k + ' ');
  }
  panel.append(legend);
}
