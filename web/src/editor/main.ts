// The editor page of `ricciquad serve` (docs/cli.md): edit cones on the served surface and see the
// quads of the quad pipeline recomputed in the background whenever Gauss–Bonnet holds. Exposes
// window.editor for the browser test (tests/browser/editor.test.mjs).
import { automaticCones, compute, download, fetchInput, progress, type InputInfo } from './api';
import { balanceOf, balanceText, ConeHistory, specOf, withCone, withoutCone, type Cone } from './cones';
import { EditorPanel } from './panel';
import { EditorView } from './view';

const CLICK_PIXELS = 4;    // a pointer that moved less than this between down and up clicked
const CONE_PIXELS = 10;    // a click this close to a drawn cone is on the cone
const RECOMPUTE_DELAY_MS = 150;

class Editor {
  private readonly history: ConeHistory;
  private selected: number | null = null;
  private request = 0;                       // id of the newest computation; older answers are ignored
  private abort: AbortController | null = null;
  private timer: number | undefined;
  private started = 0;
  quads: number | null = null;               // the shown result's quad count
  singular: Cone[] = [];                     // the shown result's cones

  constructor(private readonly info: InputInfo, private readonly view: EditorView, private readonly panel: EditorPanel) {
    this.history = new ConeHistory([...info.cones].sort((a, b) => a.vertex - b.vertex));
  }

  get cones(): Cone[] { return this.history.cones; }
  get spec(): string { return specOf(this.cones); }

  /// Redraws cones, list and balance; starts a computation when the balance holds.
  changed(recompute = true): void {
    const b = balanceOf(this.cones, this.info.required);
    const holds = b.prescribed === b.required;
    this.panel.showBalance(balanceText(b), holds);
    this.panel.showCones(this.cones, this.selected, this.history.canUndo(), this.history.canRedo());
    this.view.showCones(this.cones, this.selected);
    if (!recompute) return;
    this.cancel();
    if (!holds) {
      this.panel.showStatus('idle', 'waiting for Gauss–Bonnet to hold');
      return;
    }
    this.panel.showError('');
    this.panel.showStatus('computing', 'computing…');   // at once: the shown result is stale from now on
    this.timer = window.setTimeout(() => this.run(), RECOMPUTE_DELAY_MS);
  }

  /// Applies an edit (one undo step).
  edit(next: Cone[]): void {
    if (this.history.apply(next)) this.changed();
  }

  private cancel(): void {
    window.clearTimeout(this.timer);
    this.abort?.abort();
    this.abort = null;
    this.request += 1;
  }

  private async run(): Promise<void> {
    const id = this.request, controller = new AbortController();
    this.abort = controller;
    this.started = performance.now();
    void this.poll(id);
    try {
      const result = await compute(this.spec, controller.signal);
      if (id !== this.request) return;   // an edit came in meanwhile
      if (result.ok) {
        this.quads = result.quads ?? null;
        this.singular = result.cones ?? [];
        this.view.showResult(result.scene ?? null);
        const h = result.holonomy;
        this.panel.showStatus('done', `${result.quads} quads, ${result.singular} singular vertices ` +
                                      `(${(result.seconds ?? 0).toFixed(2)} s)` +
                                      (h ? `; holonomy: rotation error ${h.rotation_error_before.toExponential(1)} → ` +
                                           `${h.rotation_error_after.toExponential(1)} rad` : ''));
        this.panel.showError('');
      } else if (result.kind !== 'superseded') {
        this.fail(result.error || 'the computation failed');
      }
    } catch (error) {
      if (id === this.request && (error as Error).name !== 'AbortError') this.fail((error as Error).message);
    }
  }

  /// Shows a stage's refusal in words and selects the cone it names, if any.
  private fail(message: string): void {
    this.view.showResult(null);
    this.quads = null;
    this.panel.showStatus('failed', 'no quads for these cones');
    const named = /vertex (\d+)/.exec(message);
    if (named && this.cones.some((c) => c.vertex === Number(named[1]))) {
      this.selected = Number(named[1]);
      this.changed(false);
    }
    this.panel.showError(message);
  }

  /// Shows the server's current stage while computation `id` runs.
  private async poll(id: number): Promise<void> {
    while (id === this.request && this.abort) {
      await new Promise((resolve) => setTimeout(resolve, 250));
      if (id !== this.request || !this.abort) return;
      try {
        const p = await progress();
        if (id === this.request && this.abort && p.busy)
          this.panel.showStatus('computing', `computing… ${p.stage} (${((performance.now() - this.started) / 1000).toFixed(1)} s)`);
      } catch {
        return;
      }
    }
  }

  select(vertex: number | null): void {
    this.selected = vertex;
    this.changed(false);
  }

  /// A click on the surface at vertex v: selects the cone there or near, else adds one.
  click(x: number, y: number): void {
    const near = this.cones.find((c) => this.view.near(c.vertex, x, y, CONE_PIXELS));
    if (near) return this.select(near.vertex);
    const v = this.view.pick(x, y);
    if (v === null) return this.select(null);
    const boundary = this.info.boundary[v] === 1;
    const valence = Number((boundary ? this.panel.boundaryValence : this.panel.interiorValence).value);
    this.selected = v;
    this.edit(withCone(this.cones, v, valence, boundary));
  }

  /// Moves the cone at `from` to the vertex under (x, y), when that is free and of the same kind.
  drop(from: number, x: number, y: number): void {
    const to = this.view.pick(x, y);
    const cone = this.cones.find((c) => c.vertex === from);
    if (to === null || !cone || to === from || this.cones.some((c) => c.vertex === to)) return;
    if ((this.info.boundary[to] === 1) !== cone.boundary) {
      this.panel.showError(cone.boundary ? 'a boundary corner moves along the boundary only'
                                         : 'an interior cone cannot move onto the boundary; add a corner there instead');
      return;
    }
    this.selected = to;
    this.edit(withCone(withoutCone(this.cones, from), to, cone.valence, cone.boundary));
  }

  remove(vertex: number): void {
    if (this.selected === vertex) this.selected = null;
    this.edit(withoutCone(this.cones, vertex));
  }

  /// Deletes the selected cone, if any.
  removeSelected(): void {
    if (this.selected !== null) this.remove(this.selected);
  }

  setValence(vertex: number, valence: number): void {
    const cone = this.cones.find((c) => c.vertex === vertex);
    if (cone) this.edit(withCone(this.cones, vertex, valence, cone.boundary));
  }

  undo(): void { if (this.history.undo()) this.changed(); }
  redo(): void { if (this.history.redo()) this.changed(); }

  async automatic(): Promise<void> {
    this.panel.showStatus('computing', 'placing automatic cones…');
    const result = await automaticCones();
    if (!result.ok) return this.fail(result.error || 'automatic cones failed');
    this.selected = null;
    this.edit(result.cones ?? []);
  }

  async save(what: 'spec' | 'mesh' | 'report', format: string): Promise<void> {
    const route = what === 'mesh' ? `api/export/mesh?format=${encodeURIComponent(format)}` : `api/export/${what}`;
    try {
      await download(route, this.spec);
    } catch (error) {
      this.panel.showError((error as Error).message);
    }
  }
}

/// Wires pointer and keyboard input: a click adds or selects, a drag that starts on a cone moves it,
/// any other drag orbits.
function listen(editor: Editor, view: EditorView): void {
  const canvas = view.renderer.domElement;
  let down: { x: number; y: number; cone: number | null } | null = null;
  canvas.addEventListener('pointerdown', (e) => {
    const cone = editor.cones.find((c) => view.near(c.vertex, e.clientX, e.clientY, CONE_PIXELS));
    down = { x: e.clientX, y: e.clientY, cone: cone ? cone.vertex : null };
    view.setOrbit(!cone);
  });
  canvas.addEventListener('pointerup', (e) => {
    if (!down) return;
    const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y) >= CLICK_PIXELS;
    if (!moved) editor.click(e.clientX, e.clientY);
    else if (down.cone !== null) editor.drop(down.cone, e.clientX, e.clientY);
    down = null;
    view.setOrbit(true);
  });
  window.addEventListener('keydown', (e) => {
    const key = e.key.toLowerCase();
    if ((e.ctrlKey || e.metaKey) && key === 'z') {
      e.preventDefault();
      if (e.shiftKey) editor.redo(); else editor.undo();
    } else if ((e.ctrlKey || e.metaKey) && key === 'y') {
      e.preventDefault();
      editor.redo();
    } else if ((key === 'delete' || key === 'backspace') && !(e.target instanceof HTMLSelectElement)) {
      editor.removeSelected();
    }
  });
}

async function main(): Promise<void> {
  const info = await fetchInput();
  const view = new EditorView(document.getElementById('view') as HTMLElement, info.scene);
  let editor: Editor;
  const panel = new EditorPanel(document.getElementById('panel') as HTMLElement, info.name, {
    automatic: () => void editor.automatic(),
    undo: () => editor.undo(),
    redo: () => editor.redo(),
    remove: (v) => editor.remove(v),
    select: (v) => editor.select(v),
    setValence: (v, k) => editor.setValence(v, k),
    layer: (name, on) => view.setLayer(name, on),
    download: (what, format) => void editor.save(what, format),
  }, () => view.redraw());
  editor = new Editor(info, view, panel);
  listen(editor, view);
  (window as unknown as { editor: unknown }).editor = { editor, view, pixelOf: (v: number) => view.pixelOf(v) };
  editor.changed();
}

main().catch((error: Error) => {
  const message = document.createElement('pre');
  message.className = 'failed';
  message.textContent = 'The editor could not start: ' + error.message;
  document.body.append(message);
  console.error(error);
});
