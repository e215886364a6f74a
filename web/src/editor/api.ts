// The server's JSON API (`ricciquad serve`, docs/cli.md): the served input, computations that a
// newer edit cancels, automatic cones, progress and downloads.
import type { Cone } from './cones';

/// The scene arrays as html_scene_json writes them (the viewer's format).
export interface Scene {
  surface: { vertices: number[]; faces: number[]; uv?: number[] };
  checker_size?: number;
  cones?: { position: number[]; valence: number; boundary: boolean }[];
  skeleton?: number[][];
  quads?: { vertices: number[]; faces: number[] };
}

/// GET /api/input.
export interface InputInfo {
  name: string;
  from_domain: boolean;
  euler: number;
  required: number;
  boundary: number[];
  cones: Cone[];
  scene: Scene;
}

/// A computed quad mesh, or the refusal of a stage.
export interface ComputeResult {
  ok: boolean;
  kind?: string;    // on failure: "input", "numerical", "request", "superseded", …
  error?: string;
  quads?: number;
  singular?: number;
  cones?: Cone[];
  summary?: string;
  holonomy?: { rotation_error_before: number; rotation_error_after: number;
               alignment_error_before: number; alignment_error_after: number };
  seconds?: number;
  scene?: Scene;
}

async function json<T>(response: Response): Promise<T> {
  const text = await response.text();
  try {
    return JSON.parse(text) as T;
  } catch {
    throw new Error(`the server answered ${response.status} with something that is not JSON: ${text.slice(0, 200)}`);
  }
}

/// The served input.
export async function fetchInput(): Promise<InputInfo> {
  const response = await fetch('api/input');
  if (!response.ok) throw new Error(`loading the input failed (${response.status})`);
  return json<InputInfo>(response);
}

/// The quad pipeline on `spec`; rejects with an AbortError when `signal` aborts.
export async function compute(spec: string, signal: AbortSignal): Promise<ComputeResult> {
  return json<ComputeResult>(await fetch('api/compute', { method: 'POST', body: spec, signal }));
}

/// Automatic cones of the served input.
export async function automaticCones(): Promise<ComputeResult> {
  return json<ComputeResult>(await fetch('api/auto', { method: 'POST', body: '{}' }));
}

/// The running computation's last stage ("" when idle).
export async function progress(): Promise<{ busy: boolean; stage: string }> {
  return json(await fetch('api/progress'));
}

/// POSTs `spec` to an export route and saves the answer under the name the server gives.
export async function download(route: string, spec: string): Promise<void> {
  const response = await fetch(route, { method: 'POST', body: spec });
  if (!response.ok) {
    const failure = await json<ComputeResult>(response);
    throw new Error(failure.error || `export failed (${response.status})`);
  }
  const name = /filename="([^"]+)"/.exec(response.headers.get('Content-Disposition') || '')?.[1] || 'ricciquad-export';
  const link = document.createElement('a');
  link.href = URL.createObjectURL(await response.blob());
  link.download = name;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}
