// The editor's cone set: singular vertices of the served mesh with their valences, the
// Gauss–Bonnet balance Σ(4 − k) + Σ_boundary(2 − k) = 4χ in units of π/2 (docs/design.md §4), and
// the undo/redo history of edits.

/// One prescribed singular vertex: a vertex of the served mesh and its valence k.
export interface Cone {
  vertex: number;
  valence: number;
  boundary: boolean;
}

/// The Gauss–Bonnet totals of a cone set, in units of π/2.
export interface Balance {
  prescribed: number;
  required: number;
}

/// Σ(4 − k) over interior cones plus Σ(2 − k) over boundary corners, against `required` = 4χ.
export function balanceOf(cones: Cone[], required: number): Balance {
  let prescribed = 0;
  for (const c of cones) prescribed += (c.boundary ? 2 : 4) - c.valence;
  return { prescribed, required };
}

/// The balance in words with the fix it needs ("add 2 units of valence below 4 …").
export function balanceText(b: Balance): string {
  const totals = `prescribed ${b.prescribed}, required 4χ = ${b.required}, in units of π/2`;
  const missing = b.required - b.prescribed;
  if (missing === 0) return `Gauss–Bonnet holds (${totals})`;
  const units = (n: number) => `${n} unit${n === 1 ? '' : 's'}`;
  if (missing > 0)
    return `Gauss–Bonnet fails (${totals}): add ${units(missing)} of valence below 4 ` +
           `(e.g. ${missing} cone${missing === 1 ? '' : 's'} of valence 3) or remove cones of valence above 4`;
  return `Gauss–Bonnet fails (${totals}): add ${units(-missing)} of valence above 4 ` +
         `(e.g. ${-missing} cone${missing === -1 ? '' : 's'} of valence 5) or remove cones of valence below 4`;
}

/// The cone spec the server reads (vertices of the served mesh; corners always listed).
export function specOf(cones: Cone[]): string {
  const entry = (c: Cone) => ({ vertex: c.vertex, valence: c.valence });
  return JSON.stringify({ cones: cones.filter((c) => !c.boundary).map(entry),
                          corners: cones.filter((c) => c.boundary).map(entry) });
}

/// The current cone set with undo and redo: every edit replaces the set and can be undone.
export class ConeHistory {
  private past: Cone[][] = [];
  private future: Cone[][] = [];

  constructor(private current: Cone[]) {}

  /// The current cones, sorted by vertex.
  get cones(): Cone[] { return this.current; }

  /// Replaces the set (one undo step); does nothing when `next` equals the current set.
  apply(next: Cone[]): boolean {
    const sorted = [...next].sort((a, b) => a.vertex - b.vertex);
    if (JSON.stringify(sorted) === JSON.stringify(this.current)) return false;
    this.past.push(this.current);
    this.future = [];
    this.current = sorted;
    return true;
  }

  undo(): boolean { return this.step(this.past, this.future); }
  redo(): boolean { return this.step(this.future, this.past); }
  canUndo(): boolean { return this.past.length > 0; }
  canRedo(): boolean { return this.future.length > 0; }

  private step(from: Cone[][], to: Cone[][]): boolean {
    const next = from.pop();
    if (!next) return false;
    to.push(this.current);
    this.current = next;
    return true;
  }
}

/// The set with a cone of `valence` at `vertex` (replacing any cone there).
export function withCone(cones: Cone[], vertex: number, valence: number, boundary: boolean): Cone[] {
  return [...cones.filter((c) => c.vertex !== vertex), { vertex, valence, boundary }];
}

/// The set without the cone at `vertex`.
export function withoutCone(cones: Cone[], vertex: number): Cone[] {
  return cones.filter((c) => c.vertex !== vertex);
}
