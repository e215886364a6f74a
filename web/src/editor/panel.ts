// The editor's side panel: balance, valence choice, cone list, result status, layers, downloads.
import { buildPanel } from '../panel.js';
import { valenceColour } from '../overlays.js';
import type { Cone } from './cones';
import type { ResultLayer } from './view';

/// What the panel asks the editor to do.
export interface PanelActions {
  automatic(): void;
  undo(): void;
  redo(): void;
  remove(vertex: number): void;
  select(vertex: number): void;
  setValence(vertex: number, valence: number): void;
  layer(name: ResultLayer, on: boolean): void;
  download(what: 'spec' | 'mesh' | 'report', format: string): void;
}

const INTERIOR_VALENCES = [3, 5, 6, 7, 8, 2];
const BOUNDARY_VALENCES = [1, 3, 4];
const MESH_FORMATS = ['obj', 'off', 'ply', 'msh', 'vtk', 'vtu', 'inp'];

function element<K extends keyof HTMLElementTagNameMap>(tag: K, attributes: Record<string, string> = {},
                                                        text = ''): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function valenceSelect(id: string, valences: number[]): HTMLSelectElement {
  const select = element('select', { id });
  for (const k of valences) select.append(element('option', { value: String(k) }, String(k)));
  return select;
}

export class EditorPanel {
  readonly interiorValence = valenceSelect('valence-interior', INTERIOR_VALENCES);
  readonly boundaryValence = valenceSelect('valence-boundary', BOUNDARY_VALENCES);
  private readonly balance = element('section', { id: 'balance' });
  private readonly list = element('ul', { id: 'cone-list' });
  private readonly selected = element('section', { id: 'selected' });
  private readonly status = element('section', { id: 'status' });
  private readonly error = element('section', { id: 'error', class: 'failed' });
  private readonly undoButton = element('button', { id: 'undo', title: 'Ctrl+Z' }, 'undo');
  private readonly redoButton = element('button', { id: 'redo', title: 'Ctrl+Shift+Z' }, 'redo');

  constructor(panel: HTMLElement, name: string, private readonly actions: PanelActions, redraw: () => void) {
    panel.append(element('h1', {}, 'ricciquad editor — ' + name));
    panel.append(element('section', { class: 'help' },
                         'Click a vertex to add a cone, click a cone to select it, drag it to move it; ' +
                         'Delete removes the selected cone. The quads recompute while Gauss–Bonnet holds.'));
    const valences = element('section');
    valences.append('new cone: valence ', this.interiorValence, ' · on the boundary ', this.boundaryValence);
    const auto = element('button', { id: 'auto' }, 'automatic cones');
    auto.addEventListener('click', () => actions.automatic());
    this.undoButton.addEventListener('click', () => actions.undo());
    this.redoButton.addEventListener('click', () => actions.redo());
    const edits = element('section');
    edits.append(auto, this.undoButton, this.redoButton);
    const layers = element('section', { id: 'layers' });
    buildPanel(document, layers, (['checkerboard', 'quads', 'skeleton'] as ResultLayer[]).map((name) => ({
      name, label: name, visible: true, show: (on: boolean) => actions.layer(name, on),
    })), redraw);
    const downloads = element('section', { id: 'downloads' });
    const format = valenceSelect('mesh-format', []);
    for (const f of MESH_FORMATS) format.append(element('option', { value: f }, '.' + f));
    const button = (id: string, label: string, what: 'spec' | 'mesh' | 'report') => {
      const b = element('button', { id }, label);
      b.addEventListener('click', () => actions.download(what, format.value));
      return b;
    };
    downloads.append('download: ', button('download-spec', 'cone spec', 'spec'), button('download-mesh', 'quad mesh', 'mesh'),
                     format, button('download-report', 'report', 'report'));
    panel.append(this.balance, valences, edits, this.selected, this.list, this.status, this.error, layers, downloads);
  }

  /// Shows the balance text, green when it holds.
  showBalance(text: string, holds: boolean): void {
    this.balance.textContent = text;
    this.balance.className = holds ? 'balanced' : 'unbalanced';
  }

  /// Lists the cones; the selected one gets its valence choice and a delete button.
  showCones(cones: Cone[], selected: number | null, canUndo: boolean, canRedo: boolean): void {
    this.undoButton.disabled = !canUndo;
    this.redoButton.disabled = !canRedo;
    this.list.replaceChildren();
    for (const c of cones) {
      const item = element('li', { 'data-vertex': String(c.vertex), 'data-valence': String(c.valence) });
      if (c.vertex === selected) item.className = 'selected';
      const label = element('span');
      const swatch = element('span', { class: 'swatch' });
      swatch.style.background = valenceColour(c.valence);
      label.append(swatch, `vertex ${c.vertex} · valence ${c.valence}${c.boundary ? ' (corner)' : ''}`);
      label.addEventListener('click', () => this.actions.select(c.vertex));
      const remove = element('button', { class: 'delete', title: 'delete this cone' }, '×');
      remove.addEventListener('click', () => this.actions.remove(c.vertex));
      item.append(label, remove);
      this.list.append(item);
    }
    this.selected.replaceChildren();
    const cone = cones.find((c) => c.vertex === selected);
    if (!cone) return;
    const choice = valenceSelect('selected-valence', cone.boundary ? BOUNDARY_VALENCES : INTERIOR_VALENCES);
    if (![...choice.options].some((o) => o.value === String(cone.valence)))
      choice.append(element('option', { value: String(cone.valence) }, String(cone.valence)));
    choice.value = String(cone.valence);
    choice.addEventListener('change', () => this.actions.setValence(cone.vertex, Number(choice.value)));
    const remove = element('button', { id: 'delete-selected' }, 'delete');
    remove.addEventListener('click', () => this.actions.remove(cone.vertex));
    this.selected.append(`selected: vertex ${cone.vertex}, valence `, choice, ' ', remove);
  }

  /// The computation's state: "computing …", the quad count, or nothing.
  showStatus(state: 'idle' | 'computing' | 'done' | 'failed', text: string): void {
    this.status.dataset.state = state;
    this.status.textContent = text;
  }

  /// An error in words (empty: none).
  showError(text: string): void { this.error.textContent = text; }
}
